"""The static map layers: batched graphics items that stay fast at 50k points / 60k curves.

Never one item per element. Each layer is one QGraphicsItem that paints many elements:

* `CurveLayer` — every curve of one style as a few cached QPainterPaths: curves are grouped
  into spatial tiles (only tiles in view are drawn) and sampled at several levels of detail
  (the coarsest level whose segments are still ~2 px on screen is drawn).
* `ArrowLayer` — direction arrows at curve mid-points, built per frame in device pixels for
  the curves in view that are long enough on screen (decimated by zoom, capped).
* `PointLayer` — one per point class: a pyqtgraph ScatterPlotItem with the class symbol when
  few points are in view, a single ``drawPoints`` call of dots when many are.
* `LabelLayer` — point ids (and names, closer in) painted as text for the points in view, only
  below a count threshold, with a greedy overlap filter; never one text item per point.
* `AreaLayer` — one per area kind: a single QPainterPath of all its polygons, names painted at
  their centres when the area is big enough on screen.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt, QTimer
from PySide6.QtGui import (
    QBrush, QColor, QFont, QFontMetricsF, QImage, QPainter, QPainterPath, QPen, QPixmap, QPixmapCache,
    QPolygonF, QStaticText, QTransform,
)
from PySide6.QtWidgets import QGraphicsItem
from pyqtgraph.graphicsItems.ScatterPlotItem import renderSymbol

from kctool.maps import Area, ExamineArea, MapGeometry
from kctool.maps.geometry import ARC, BEZIER
from kctool.ui.map import style

EMPTY = QRectF()


def colour(spec: str) -> QColor:
    """``#rrggbb`` or ``#rrggbbaa`` (CSS order; Qt itself would read 8 digits as ARGB)."""
    return pg.mkColor(spec)


def cosmetic_pen(spec: str, width: float = 1.0, *, dashed: bool = False) -> QPen:
    pen = QPen(colour(spec))
    pen.setCosmetic(True)
    pen.setWidthF(width)
    pen.setCapStyle(Qt.PenCapStyle.RoundCap)
    pen.setJoinStyle(Qt.PenJoinStyle.RoundJoin)
    if dashed:
        pen.setCapStyle(Qt.PenCapStyle.FlatCap)
        pen.setDashPattern([4.0, 3.0])
    return pen


def device_scale(painter: QPainter) -> float:
    """Device pixels per map metre of the painter's current transform (aspect is locked)."""
    t = painter.transform()
    return math.sqrt(abs(t.m11() * t.m22() - t.m12() * t.m21())) or 1.0


#: half the device-pixel box a vehicle and its text box keep free of point labels
RESERVED_W, RESERVED_H = 150.0, 28.0
#: how far (device px) a vehicle moves before the labels are thinned again around it: the label
#: layer is cached, a pose update does not repaint it below this (the grid cell of the thinning)
RESERVED_STEP_PX = 16.0


def to_device(painter: QPainter, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = painter.transform()
    return (t.m11() * x + t.m21() * y + t.dx(), t.m12() * x + t.m22() * y + t.dy())


def _columns(xy: np.ndarray | None) -> np.ndarray | None:
    """(n, 2) positions stored column by column: ``xy[:, 0]`` is then a contiguous array, and the
    per-frame tests on it (`rect_mask`, `to_device`) run ~3× faster than on every other float."""
    return None if xy is None else np.asfortranarray(xy)


def rect_mask(x: np.ndarray, y: np.ndarray, rect: QRectF | None, margin: float = 0.0) -> np.ndarray:
    if rect is None:
        return np.ones(x.shape, dtype=bool)
    return ((x >= rect.left() - margin) & (x <= rect.right() + margin)
            & (y >= rect.top() - margin) & (y <= rect.bottom() + margin))


def path_from_arrays(x: np.ndarray, y: np.ndarray, connect: np.ndarray) -> QPainterPath:
    if x.size == 0:
        return QPainterPath()
    return pg.arrayToQPath(x, y, connect=connect, finiteCheck=False)


def _box(x: np.ndarray, y: np.ndarray, margin: float = 0.0) -> QRectF:
    if x.size == 0:
        return QRectF()
    x0, x1, y0, y1 = float(x.min()), float(x.max()), float(y.min()), float(y.max())
    return QRectF(x0 - margin, y0 - margin, x1 - x0 + 2 * margin, y1 - y0 + 2 * margin)


#: Room for the layers' cached pixmaps (KiB): one viewport-sized ARGB image per layer shown,
#: ~12 layers of a full-HD canvas. Past it Qt drops caches and layers paint again (never wrong).
PIXMAP_CACHE_KIB = 96 * 1024


#: relative change of the view's scale below which a range change is a pan (a pan's range is
#: shifted, its width computed again: the scale differs in the last bits)
SAME_SCALE = 1e-9
#: a pan moves a layer drawn whole by blitting its cache at whole pixels, up to half a pixel from
#: where drawing would put it; this long (ms) after the last pan it is drawn again at the exact
#: place (a moving map is never wrong by more than half a pixel, a resting one not at all)
REALIGN_MS = 150
SUBPIXEL = 0.02  #: px: closer than this to where it was drawn is exact


def _same_linear(a: tuple[float, ...] | None, b: tuple[float, ...] | None) -> bool:
    """The same scale and rotation, to `SAME_SCALE`."""
    if a is None or b is None:
        return False
    return all(abs(x - y) <= SAME_SCALE * max(abs(x), abs(y), 1e-12) for x, y in zip(a, b))


class MapLayer(pg.GraphicsObject):
    """Base: a bounding rect set with the data, nothing drawn outside it.

    The map does not change while a vehicle moves over it, so each layer is drawn once per view
    transform into a device-pixel cache (Qt's DeviceCoordinateCache) and a repaint under the
    vehicle, its label or its trail only blits the exposed part. The cache is dropped when the
    data or colours change (`update()`) and when the view is zoomed or resized, so what shows is
    always drawn for the current view.

    A pan keeps the cache when it holds the whole layer (`whole_in_cache`: the layer at this
    scale is not much larger than the view, e.g. the whole map in view): the layer was then drawn
    whole, not culled to the view, and a layer whose drawing depends only on the scale
    (`SCALE_ONLY`) is the same picture moved — Qt blits it at the new place, at whole pixels;
    `REALIGN_MS` after a pan by a fraction of a pixel it is drawn again exactly where it belongs.
    Otherwise a pan draws the layer again, for the part in view.

    While the view moves otherwise (a zoom, a pan zoomed in) the layer has no cache: it is drawn
    straight to the view, as it would be drawn every frame anyway, without a viewport-sized pixmap
    to fill and blit each time; `REALIGN_MS` after the last change it is cached again.
    """

    #: the drawing depends on the view's scale only, not on where the view is (false for the
    #: labels: their overlap filter hangs from the view's corner)
    SCALE_ONLY = True
    #: device pixels the layer draws beyond its map rect: to the right, and above and below (the
    #: labels' boxes beside their points; Qt clips a cached layer to its bounding rect)
    MARGIN_PX = (0.0, 0.0)

    def __init__(self) -> None:
        super().__init__()
        self._rect = QRectF()  #: what the layer draws in (map m)
        self._bounds = QRectF()  #: `_rect` padded to whole device pixels (`_pad_to_pixels`)
        #: the linear part of the transform the layer was last drawn whole with (None: culled)
        self._whole_at: tuple[float, float, float, float] | None = None
        self._whole_frac = (0.0, 0.0)  #: and the fraction of a pixel it was drawn at
        self._last_linear: tuple[float, float, float, float] | None = None  #: at the last view change
        if QPixmapCache.cacheLimit() < PIXMAP_CACHE_KIB:
            QPixmapCache.setCacheLimit(PIXMAP_CACHE_KIB)
        self.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)

    def viewTransformChanged(self) -> None:  # noqa: N802 - pyqtgraph hook
        # redraw the whole layer for the new view: the level of detail, the labels' overlap
        # filter and the culling to the view depend on it — except for a pan over a layer drawn
        # whole, whose cached pixmap Qt moves
        super().viewTransformChanged()
        t = self._device_transform()
        lin = None if t is None else (t.m11(), t.m12(), t.m21(), t.m22())
        zoomed = not _same_linear(lin, self._last_linear)
        self._last_linear = lin
        if not zoomed and self._whole_at is not None and self.SCALE_ONLY and self.whole_in_cache():
            if t is not None and self._off_pixel(t):  # moved by a fraction of a pixel: exact once at rest
                self._rest_timer().start()
            return
        self._whole_at = None  # until a paint draws it whole again
        self._pad_to_pixels()
        # in motion, drawn straight to the view: a cache made for one frame costs a fill and a
        # blit of its pixmap for nothing; but a pan at a scale where the layer is drawn whole
        # keeps (or makes) the cache, which the next frames move
        keep = not zoomed and self.SCALE_ONLY and self._fits_cache()
        self._set_cached(keep)
        if not keep:
            self._rest_timer().start()
        self.update()

    def _set_cached(self, on: bool) -> None:
        mode = QGraphicsItem.CacheMode.DeviceCoordinateCache if on else QGraphicsItem.CacheMode.NoCache
        if self.cacheMode() is not mode:
            self.setCacheMode(mode)

    def _device_transform(self) -> QTransform | None:
        """Item → viewport pixels, None while the item is in no view."""
        view = self.getViewWidget()
        return None if view is None else self.deviceTransform(view.viewportTransform())

    def _off_pixel(self, t: QTransform) -> bool:
        """Is the cache, moved to where `t` puts the layer, off by a fraction of a pixel? (Qt
        blits it at whole pixels: up to half a pixel from where drawing it would put it.)"""
        fx, fy = self._whole_frac
        return any(abs((a - b + 0.5) % 1.0 - 0.5) > SUBPIXEL for a, b in ((t.dx(), fx), (t.dy(), fy)))

    def _rest_timer(self) -> QTimer:
        """Fires `REALIGN_MS` after the last change of the view (restarted by each)."""
        timer = getattr(self, "_rest", None)
        if timer is None:
            timer = self._rest = QTimer()
            timer.setSingleShot(True)
            timer.setInterval(REALIGN_MS)
            timer.timeout.connect(self._on_rest)
        return timer

    def _on_rest(self) -> None:
        """The view rests: cached again (so that a vehicle moving over it only blits), and drawn
        again where a pan left it a fraction of a pixel off."""
        if self.cacheMode() is not QGraphicsItem.CacheMode.DeviceCoordinateCache:
            self._set_cached(True)
            self.update()  # the cache filled now, not under the next vehicle that moves
            return
        t = self._device_transform()
        if self._whole_at is not None and t is not None and self._off_pixel(t):
            self.update()

    def whole_in_cache(self) -> bool:
        """Does Qt's device cache hold the whole layer, not only the part in view? Qt's rule
        (QGraphicsScenePrivate::drawItemHelper): the cache covers the item's whole device rect
        unless the item is partly outside the view and 20 % wider or taller than it."""
        return self.cacheMode() is QGraphicsItem.CacheMode.DeviceCoordinateCache and self._fits_cache()

    def _fits_cache(self) -> bool:
        """Would Qt's device cache hold the whole layer (`whole_in_cache`, the cache on or not)?"""
        view, t = self.getViewWidget(), self._device_transform()
        if view is None or t is None or not t.isAffine() or t.m12() or t.m21():
            return False
        dev = t.mapRect(self._bounds).toRect().adjusted(-1, -1, 1, 1)
        box = view.viewport().rect()
        return box.contains(dev) or not (box.width() * 1.2 < dev.width() or box.height() * 1.2 < dev.height())

    def cull_rect(self, p: QPainter) -> QRectF | None:
        """What a paint draws (map rect; None: everything): the whole layer when the cache holds
        all of it (a pan then only moves it), else the part in view. Call once per paint."""
        if self.SCALE_ONLY and self.whole_in_cache():
            t = p.transform()
            self._whole_at = (t.m11(), t.m12(), t.m21(), t.m22())
            d = self._device_transform() or t  # where on the view it was drawn, to the fraction of a pixel
            self._whole_frac = (d.dx() % 1.0, d.dy() % 1.0)
            return None
        self._whole_at = None
        return self.viewRect()

    def boundingRect(self) -> QRectF:  # noqa: N802 - Qt override
        return self._bounds

    def _set_rect(self, rect: QRectF) -> None:
        self.prepareGeometryChange()
        self._rect = QRectF(rect)
        self._bounds = QRectF(rect)
        self._pad_to_pixels()
        self.update()

    def _pad_to_pixels(self) -> None:
        """Widen the bounding rect to a whole number of device pixels at the view's scale. Qt
        sizes the device cache from the rect rounded to pixels, and a rect a fractional number
        of pixels wide rounds to one pixel more or less depending on where it lies: the cache
        would be made anew (the layer drawn again) every other frame of a pan."""
        t = self._device_transform()
        rect = QRectF(self._rect)
        if t is not None and not rect.isEmpty() and not t.m12() and not t.m21() and t.m11() and t.m22():
            sx, sy = abs(t.m11()), abs(t.m22())
            right, tall = self.MARGIN_PX
            rect.adjust(0.0, -tall / sy, right / sx, tall / sy)
            w, h = rect.width() * sx, rect.height() * sy
            rect.adjust(0.0, 0.0, (math.ceil(w) - w) / sx, (math.ceil(h) - h) / sy)
        if rect != self._bounds:
            self.prepareGeometryChange()
            self._bounds = rect


# -- curves -------------------------------------------------------------------------------------
@dataclass
class _Tile:
    rect: QRectF
    path: QPainterPath
    vertices: int


@dataclass(eq=False)
class CurveTiles:
    """The curves of one `CurveLayer` grouped into spatial tiles, with the tiles tessellated so
    far per level of detail (step → tile number → tile) and the whole-map path per level."""

    geo: MapGeometry | None
    mask: np.ndarray
    tile_curves: list[np.ndarray]  # curve indices per tile
    tile_rects: list[QRectF]
    rect: QRectF
    built: dict[float, dict[int, _Tile]] = field(default_factory=dict)
    whole: dict[float, _Tile] = field(default_factory=dict)

    def tile(self, step: float, k: int) -> _Tile:
        """Tile `k` tessellated at `step` (built once, then kept)."""
        built = self.built.setdefault(step, {})
        tile = built.get(k)
        if tile is None:
            assert self.geo is not None
            px = self.geo.sample(self.tile_curves[k], step)
            conn = px.connect.copy()
            if conn.size:
                conn[-1] = False
            tile = built[k] = _Tile(self.tile_rects[k], path_from_arrays(px.x, px.y, conn), len(px.x))
        return tile

    def level(self, step: float) -> list[_Tile]:
        if self.geo is None:
            return []
        return [self.tile(step, k) for k in range(len(self.tile_curves))]

    def whole_path(self, step: float) -> _Tile:
        whole = self.whole.get(step)
        if whole is None:
            path = QPainterPath()
            vertices = 0
            for t in self.level(step):
                path.addPath(t.path)
                vertices += t.vertices
            whole = self.whole[step] = _Tile(self.rect, path, vertices)
        return whole


class CurveLayer(MapLayer):
    """The curves selected by a mask, one pen (e.g. normal, or red dashed for forbidden).

    Curves are grouped into spatial tiles; each (tile, level of detail) is tessellated into one
    QPainterPath the first time a frame shows it, then reused: entering a finer scale band
    costs the tiles in view, once. A frame builds at most `BUILD_MS` of new tiles; tiles left
    for later are drawn from a coarser level already built and refined on the next frame, so
    the first zoom-in does not stall on tessellation.
    """

    #: Sampling steps (m) of the levels of detail, coarse to fine.
    LEVELS = (2.0, 0.5, 0.12, 0.03)
    #: Target segment length on screen (px); the coarsest level at or below it is drawn.
    SEGMENT_PX = 2.5
    CURVES_PER_TILE = 250
    #: Up to this many vertices in a frame: wider lines. Qt's raster engine strokes cosmetic
    #: pens of width 1 (aliased or antialiased) in a fast path; wider ones go through the
    #: general stroker at ~13 µs a vertex (measured: 10k vertices 130 ms at 1.3 px, 0.3 ms at 1 px).
    FINE_VERTICES = 1_500
    #: New tessellation per frame (ms); the rest waits for the next frame.
    BUILD_MS = 6.0
    #: The levels a map loaded from a file has tessellated in the worker thread (`prepare`): the
    #: ones a whole-map view of a large map draws, so its first frame builds no tile
    PREBUILT = (2.0, 0.5)

    def __init__(self, colour_spec: str, *, dashed: bool = False) -> None:
        super().__init__()
        self._colour = colour_spec
        self._dashed = dashed
        self._tiles = CurveTiles(None, np.zeros(0, dtype=bool), [], [], QRectF())
        self._geo: MapGeometry | None = None
        self._mask = self._tiles.mask
        self._tile_curves: list[np.ndarray] = []  # curve indices per tile
        self._tile_rects: list[QRectF] = []
        self._built: dict[float, dict[int, _Tile]] = self._tiles.built  # level → tile number → tile
        self._whole: dict[float, _Tile] = self._tiles.whole
        self._refine_pending = False
        self.last_level: float | None = None
        self.last_vertices = 0

    @property
    def count(self) -> int:
        return int(self._mask.sum())

    def set_colour(self, colour_spec: str) -> None:
        self._colour = colour_spec
        self.update()

    def set_curves(self, geo: MapGeometry | None, mask: np.ndarray | None = None) -> None:
        """Draw the curves of `geo` where `mask` (bool per curve) is true."""
        self.set_tiles(self.prepare(geo, mask))

    @classmethod
    def prepare(cls, geo: MapGeometry | None, mask: np.ndarray | None = None,
                levels: tuple[float, ...] = ()) -> CurveTiles:
        """What `set_tiles` shows: the curves where `mask` is true grouped into spatial tiles,
        and the tiles (and the whole-map path) of `levels` tessellated now. No widget is
        touched: a worker thread builds it for a large map (QPainterPath is reentrant)."""
        if geo is None or len(geo.curves) == 0:
            return CurveTiles(geo, np.zeros(0, dtype=bool), [], [], QRectF())
        coarse = geo.paths(cls.LEVELS[0])
        n = len(geo.curves)
        mask = np.ones(n, dtype=bool) if mask is None else np.asarray(mask, dtype=bool).copy()
        finite = np.isfinite(coarse.x) & np.isfinite(coarse.y)
        bad = np.unique(coarse.curve_index[~finite])
        mask[bad] = False  # a curve with a missing end point cannot be drawn
        first, last = coarse.offsets[:-1], coarse.offsets[1:] - 1
        mx = (coarse.x[first] + coarse.x[last]) / 2
        my = (coarse.y[first] + coarse.y[last]) / 2
        sel = mask[coarse.curve_index]
        if not sel.any():
            return CurveTiles(geo, mask, [], [], QRectF())
        box = _box(coarse.x[sel], coarse.y[sel], margin=1.0)
        side = max(1, math.ceil(math.sqrt(max(1, int(mask.sum()) // cls.CURVES_PER_TILE))))
        with np.errstate(invalid="ignore"):
            ix = np.clip(((mx - box.left()) / max(box.width(), 1e-9) * side).astype(np.int64), 0, side - 1)
            iy = np.clip(((my - box.top()) / max(box.height(), 1e-9) * side).astype(np.int64), 0, side - 1)
        tile_of_curve = np.where(mask, ix * side + iy, -1)
        order = np.argsort(tile_of_curve, kind="stable")
        order = order[tile_of_curve[order] >= 0]
        keys = tile_of_curve[order]
        cuts = np.flatnonzero(np.diff(keys)) + 1
        tile_curves = np.split(order, cuts)
        # a tile's extent from its coarse samples (+ the finer levels' deviation, at most ~0.5 m)
        pt_tile = tile_of_curve[coarse.curve_index]
        rects = [_box(coarse.x[m], coarse.y[m], 0.5)
                 for m in ((pt_tile == tile_of_curve[curves[0]]) & finite for curves in tile_curves)]
        tiles = CurveTiles(geo, mask, tile_curves, rects, box)
        for step in levels:
            tiles.whole_path(step)
        return tiles

    def set_tiles(self, tiles: CurveTiles) -> None:
        """Show curves grouped by `prepare` (cheap: the work was done there)."""
        self._geo, self._mask = tiles.geo, tiles.mask
        self._tile_curves, self._tile_rects = tiles.tile_curves, tiles.tile_rects
        self._built, self._whole = tiles.built, tiles.whole
        self._tiles = tiles
        self._set_rect(tiles.rect)

    def _tile(self, step: float, k: int) -> _Tile:
        """Tile `k` tessellated at `step` (built once, then kept)."""
        return self._tiles.tile(step, k)

    def _level(self, step: float) -> list[_Tile]:
        """Every tile at `step`, built now if needed (the whole-map frames and tests use it)."""
        return self._tiles.level(step)

    def _whole_path(self, step: float) -> _Tile:
        """The whole level as one path: zoomed out, one drawPath beats a hundred."""
        return self._tiles.whole_path(step)

    def _fallback(self, step: float, k: int) -> _Tile | None:
        """Tile `k` at the nearest coarser level already built, if any."""
        for s in reversed(self.LEVELS[: self.LEVELS.index(step)]):
            tile = self._built.get(s, {}).get(k)
            if tile is not None:
                return tile
        return None

    def level_for(self, scale: float) -> float:
        want = self.SEGMENT_PX / max(scale, 1e-9)
        for step in self.LEVELS:
            if step <= want:
                return step
        return self.LEVELS[-1]

    def _tiles_for_frame(self, step: float, view: QRectF | None) -> list[_Tile]:
        visible = [k for k, r in enumerate(self._tile_rects) if view is None or r.intersects(view)]
        if len(visible) > 8 and len(visible) > len(self._tile_rects) // 2:
            return [self._whole_path(step)]
        built = self._built.get(step, {})
        deadline = time.perf_counter() + self.BUILD_MS / 1000.0
        out, later, fresh = [], False, 0
        for k in visible:
            tile = built.get(k)
            if tile is None:
                coarser = self._fallback(step, k)
                # at least one new tile a frame, so refining always gets there
                if coarser is None or not fresh or time.perf_counter() < deadline:
                    tile = self._tile(step, k)
                    fresh += 1
                else:
                    tile, later = coarser, True
            out.append(tile)
        if later and not self._refine_pending:  # refine once the event loop is free
            self._refine_pending = True
            QTimer.singleShot(0, self._refine)
        return out

    def _refine(self) -> None:
        self._refine_pending = False
        self.update()

    def paint(self, p: QPainter, *args: object) -> None:
        if self._geo is None or not self._mask.any():
            return
        scale = device_scale(p)
        step = self.level_for(scale)
        tiles = self._tiles_for_frame(step, self.cull_rect(p))
        vertices = int(sum(t.vertices for t in tiles))
        self.last_level, self.last_vertices = step, vertices
        # One-pixel lines, antialiased, always (the fast path); wider ones only for a frame
        # with few vertices (see FINE_VERTICES).
        fine = vertices <= self.FINE_VERTICES
        width = min(3.0, max(1.3, 0.06 * scale)) if fine else 1.0
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        pen = cosmetic_pen(self._colour, width, dashed=self._dashed)
        if not fine:
            pen.setCapStyle(Qt.PenCapStyle.FlatCap)
        p.setPen(pen)
        p.setBrush(Qt.BrushStyle.NoBrush)
        for t in tiles:
            p.drawPath(t.path)


# -- direction arrows ---------------------------------------------------------------------------
@dataclass(eq=False)
class ArrowData:
    """What an `ArrowLayer` draws from: per curve its length, whether it is forbidden, the
    position and travel direction halfway along it, whether that is drawable, and whether the
    reverse curve exists (its arrow then goes on its right)."""

    geo: MapGeometry | None
    lengths: np.ndarray
    forbidden: np.ndarray
    mid: np.ndarray | None  # (k, 2)
    dir: np.ndarray | None  # (k, 2) unit travel direction
    ok: np.ndarray
    twoway: np.ndarray
    rect: QRectF


def _midpoints(geo: MapGeometry) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Position and travel direction halfway along every curve, and which are drawable, in
    closed form per kind (line, cubic Bézier at t = ½, arc at half its sweep): no tessellation,
    so the first frame that shows arrows does not wait for one."""
    p = geo.control
    mid = (p[:, 0] + p[:, 3]) / 2
    d = p[:, 3] - p[:, 0]
    bz = geo.kind == BEZIER
    mid[bz] = (p[bz, 0] + 3 * p[bz, 1] + 3 * p[bz, 2] + p[bz, 3]) / 8
    d[bz] = p[bz, 3] + p[bz, 2] - p[bz, 1] - p[bz, 0]  # B'(½), up to a factor ¾
    arc = (geo.kind == ARC) & np.isfinite(geo.center).all(axis=1) & (geo.radius > 0)
    ang = geo.start_angle[arc] + geo.sweep[arc] / 2
    mid[arc] = geo.center[arc] + geo.radius[arc, None] * np.stack([np.cos(ang), np.sin(ang)], 1)
    d[arc] = np.sign(geo.sweep[arc])[:, None] * np.stack([-np.sin(ang), np.cos(ang)], 1)
    norm = np.hypot(d[:, 0], d[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        d = d / norm[:, None]
    return mid, d, np.isfinite(mid).all(axis=1) & np.isfinite(d).all(axis=1) & (norm > 0)


class ArrowLayer(MapLayer):
    """An arrowhead at the middle of each curve long enough on screen, pointing start → end."""

    def __init__(self, colour_spec: str, forbidden_spec: str) -> None:
        super().__init__()
        self._colours = (colour_spec, forbidden_spec)
        self._mid: np.ndarray | None = None  # (k, 2)
        self._dir: np.ndarray | None = None  # (k, 2) unit travel direction
        self._len = np.zeros(0)
        self._forbidden = np.zeros(0, dtype=bool)
        self._ok = np.zeros(0, dtype=bool)
        self._twoway = np.zeros(0, dtype=bool)
        self._geo: MapGeometry | None = None
        self.last_count = 0

    def set_colours(self, colour_spec: str, forbidden_spec: str) -> None:
        self._colours = (colour_spec, forbidden_spec)
        self.update()

    def set_curves(self, geo: MapGeometry | None, forbidden: np.ndarray | None = None) -> None:
        self.set_arrows(self.prepare(geo, forbidden))

    @staticmethod
    def prepare(geo: MapGeometry | None, forbidden: np.ndarray | None = None) -> ArrowData:
        """What `set_arrows` shows (~tens of ms for 60k curves: at load, in the loader's worker
        thread for a file, never in the first frame with arrows); touches no widget."""
        if geo is None or not len(geo.curves):
            return ArrowData(geo, np.zeros(0), np.zeros(0, dtype=bool), None, None,
                             np.zeros(0, dtype=bool), np.zeros(0, dtype=bool), QRectF())
        lengths = np.nan_to_num(np.asarray(geo.lengths, dtype=float))
        n = len(lengths)
        forbidden = np.zeros(n, dtype=bool) if forbidden is None else np.asarray(forbidden, bool)
        coarse = geo.paths(CurveLayer.LEVELS[0])
        ok = np.isfinite(coarse.x) & np.isfinite(coarse.y)
        mid, d, drawable = _midpoints(geo)
        return ArrowData(geo, lengths, forbidden, mid, d, drawable, _reversed_exists(geo.curves),
                         _box(coarse.x[ok], coarse.y[ok], margin=1.0))

    def set_arrows(self, data: ArrowData) -> None:
        self._geo, self._len, self._forbidden = data.geo, data.lengths, data.forbidden
        self._mid, self._dir, self._ok, self._twoway = _columns(data.mid), data.dir, data.ok, data.twoway
        self._set_rect(data.rect)

    def paint(self, p: QPainter, *args: object) -> None:
        self.last_count = 0
        if self._geo is None or not self._len.size:
            return
        scale = device_scale(p)
        long_enough = self._len * scale >= style.ARROW_MIN_PX
        if not long_enough.any():
            return
        if self._mid is None or self._dir is None:
            return
        view = self.cull_rect(p)
        sel = long_enough & self._ok & rect_mask(self._mid[:, 0], self._mid[:, 1], view, 1.0)
        idx = np.nonzero(sel)[0]
        if idx.size > style.ARROW_MAX:
            idx = idx[:: math.ceil(idx.size / style.ARROW_MAX)]
        if not idx.size:
            return
        self.last_count = int(idx.size)
        mx, my = to_device(p, self._mid[idx, 0], self._mid[idx, 1])
        t = p.transform()
        ux = t.m11() * self._dir[idx, 0] + t.m21() * self._dir[idx, 1]
        uy = t.m12() * self._dir[idx, 0] + t.m22() * self._dir[idx, 1]
        un = np.hypot(ux, uy)
        ux, uy = ux / un, uy / un
        vx, vy = -uy, ux  # the right of travel on screen (device y points down)
        size = float(np.clip(4.0 + 0.12 * scale, 7.0, 13.0))
        L, W = size, size * 0.78  # noqa: N806 - length and width of the head
        side = np.where(self._twoway[idx], W * 0.62, 0.0)
        mx, my = mx + vx * side, my + vy * side
        pts = np.empty((idx.size, 5, 2))
        pts[:, 0] = np.stack([mx + ux * L * 0.55, my + uy * L * 0.55], 1)
        pts[:, 1] = np.stack([mx - ux * L * 0.45 + vx * W / 2, my - uy * L * 0.45 + vy * W / 2], 1)
        pts[:, 2] = np.stack([mx - ux * L * 0.18, my - uy * L * 0.18], 1)
        pts[:, 3] = np.stack([mx - ux * L * 0.45 - vx * W / 2, my - uy * L * 0.45 - vy * W / 2], 1)
        pts[:, 4] = pts[:, 0]
        conn = np.ones((idx.size, 5), dtype=bool)
        conn[:, 4] = False
        forb = self._forbidden[idx]
        p.save()
        p.resetTransform()
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setPen(Qt.PenStyle.NoPen)
        for which, spec in ((~forb, self._colours[0]), (forb, self._colours[1])):
            if which.any():
                q = pts[which].reshape(-1, 2)
                p.setBrush(QBrush(colour(spec)))
                p.drawPath(path_from_arrays(q[:, 0], q[:, 1], conn[which].ravel()))
        p.restore()


def _reversed_exists(curves) -> np.ndarray:  # noqa: ANN001 - a tuple of Curve
    """Per curve: does a curve from its end to its start exist? (a two-way road is two curves
    over one line: their arrows go side by side, each on its right, not on top of each other)"""
    k = len(curves)
    s = np.fromiter((c.start.point_id for c in curves), dtype=np.int64, count=k)
    e = np.fromiter((c.end.point_id for c in curves), dtype=np.int64, count=k)
    if not k:
        return np.zeros(0, dtype=bool)
    lo = min(int(s.min()), int(e.min()))
    span = max(int(s.max()), int(e.max())) - lo + 1
    if span >= 1 << 31:  # ids too spread for one int64 key: compare pairs as Python tuples
        fwd = set(zip(s.tolist(), e.tolist()))
        return np.fromiter(((b, a) in fwd for a, b in zip(s.tolist(), e.tolist())), dtype=bool, count=k)
    s, e = s - lo, e - lo
    return np.isin(e * span + s, s * span + e)


# -- points -------------------------------------------------------------------------------------
def _fragments():  # noqa: ANN202
    """pyqtgraph's array of QPainter.PixmapFragment (what its ScatterPlotItem draws with), or
    None where this pyqtgraph has none."""
    try:
        from pyqtgraph.Qt.internals import PrimitiveArray
    except ImportError:
        return None
    return PrimitiveArray(QPainter.PixmapFragment, 10)


class PointLayer(MapLayer):
    """The points of one class. Symbols while at most `style.DOTS_ABOVE` are in view, else dots.

    Symbols are one pre-rendered sprite stamped at each point in view with a single
    ``drawPixmapFragments`` call (no per-point item: switching from dots to symbols costs
    nothing but that frame's stamps). `update_lod(view_rect)` is called by the view on every
    range change.
    """

    def __init__(self, symbol: str, size: float, fill: str, outline: str) -> None:
        super().__init__()
        self._symbol, self._size, self._fill, self._outline = symbol, size, fill, outline
        self.xy = np.zeros((0, 2))
        self._sprite: QPixmap | None = None
        self._sprite_dpr = 0.0
        self._frags = _fragments()
        self.mode = "symbols"

    @property
    def count(self) -> int:
        return len(self.xy)

    def set_points(self, xy: np.ndarray) -> None:
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self.xy = _columns(xy[np.isfinite(xy).all(axis=1)])
        self.mode = ""
        self._set_rect(_box(self.xy[:, 0], self.xy[:, 1], 0.5) if len(self.xy) else QRectF())

    def in_view(self, rect: QRectF | None) -> int:
        if not len(self.xy):
            return 0
        return int(rect_mask(self.xy[:, 0], self.xy[:, 1], rect).sum())

    def update_lod(self, rect: QRectF | None) -> None:
        mode = "dots" if self.in_view(rect) > style.DOTS_ABOVE else "symbols"
        if mode != self.mode:
            self.mode = mode
            self.update()

    def _sprite_for(self, dpr: float) -> QPixmap:
        if self._sprite is None or self._sprite_dpr != dpr:
            img = renderSymbol(self._symbol, self._size, pg.mkPen(colour(self._outline), width=1.2),
                               pg.mkBrush(colour(self._fill)), dpr=dpr)
            self._sprite, self._sprite_dpr = QPixmap.fromImage(img), dpr
        return self._sprite

    def _paint_symbols(self, p: QPainter) -> None:
        dev = p.device()
        dpr = float(dev.devicePixelRatioF()) if dev is not None else 1.0
        margin = self._size / max(device_scale(p), 1e-9)
        sel = rect_mask(self.xy[:, 0], self.xy[:, 1], self.cull_rect(p), margin)
        if not sel.any():
            return
        dx, dy = to_device(p, self.xy[sel, 0], self.xy[sel, 1])
        sprite = self._sprite_for(dpr)
        p.save()
        p.resetTransform()
        if self._frags is not None:
            self._frags.resize(len(dx))
            f = self._frags.ndarray()
            f[:, 0], f[:, 1] = dx, dy
            f[:, 2:6] = (0, 0, sprite.width(), sprite.height())
            f[:, 6:10] = (1 / dpr, 1 / dpr, 0.0, 1.0)
            p.drawPixmapFragments(*self._frags.drawargs(), sprite)
        else:  # no batched fragments in this pyqtgraph: one drawPixmap a point
            w, h = sprite.width() / dpr, sprite.height() / dpr
            for x, y in zip(dx.tolist(), dy.tolist()):
                p.drawPixmap(QPointF(x - w / 2, y - h / 2), sprite)
        p.restore()

    def paint(self, p: QPainter, *args: object) -> None:
        if not len(self.xy) or self.mode not in ("dots", "symbols"):
            return
        if self.mode == "symbols":
            self._paint_symbols(p)
            return
        self.cull_rect(p)  # the dots cover the painter's device: the whole layer when it is cached whole
        # Many points: rasterise them with numpy into one image the size of the viewport.
        # (QPainter.drawPoints with a pen wider than 1 px costs ~10 ms for 50k points; this
        # is ~2 ms.)
        vp = p.viewport()
        w, h = vp.width(), vp.height()
        if w <= 0 or h <= 0:
            return
        size = int(np.clip(round(device_scale(p) * 0.7), 2, 4))
        dx, dy = to_device(p, self.xy[:, 0], self.xy[:, 1])
        ix = np.floor(dx - vp.x()).astype(np.int64) - size // 2
        iy = np.floor(dy - vp.y()).astype(np.int64) - size // 2
        keep = (ix > -size) & (ix < w) & (iy > -size) & (iy < h)
        ix, iy = ix[keep], iy[keep]
        buf = np.zeros((h, w), dtype=np.uint32)
        argb = np.uint32(colour(self._fill).rgba() | 0xFF000000)
        for oy in range(size):
            yy = iy + oy
            for ox in range(size):
                xx = ix + ox
                ok = (xx >= 0) & (xx < w) & (yy >= 0) & (yy < h)
                buf[yy[ok], xx[ok]] = argb
        img = QImage(buf.data, w, h, w * 4, QImage.Format.Format_ARGB32_Premultiplied)
        p.save()
        p.resetTransform()
        p.drawImage(vp.x(), vp.y(), img)
        p.restore()
        del img, buf


# -- labels -------------------------------------------------------------------------------------
def _label_font(point_size: float = 8.0, bold: bool = False) -> QFont:
    font = QFont()
    font.setPointSizeF(point_size)
    font.setBold(bold)
    font.setStyleHint(QFont.StyleHint.SansSerif)
    return font


def _device_boxes(p: QPainter, boxes: list) -> list[tuple[float, float, float, float]]:
    """(x, y, left, top, right, bottom) boxes (a map anchor, device px around it) in device px."""
    if not boxes:
        return []
    bx, by = to_device(p, np.array([b[0] for b in boxes]), np.array([b[1] for b in boxes]))
    return [(x + b[2], y + b[3], x + b[4], y + b[5]) for x, y, b in zip(bx.tolist(), by.tolist(), boxes)]


def _take_boxes(taken: set, boxes: list, gx: float, gy: float, cell: float) -> None:
    for x0, y0, x1, y1 in boxes:
        for cx in range(int((x0 - gx) // cell), int((x1 - gx) // cell) + 1):
            for cy in range(int((y0 - gy) // cell), int((y1 - gy) // cell) + 1):
                taken.add((cx, cy))


class LabelLayer(MapLayer):
    """Point ids (and names when closer in) beside the points in view, only when few are."""

    SCALE_ONLY = False  # the overlap filter and the count threshold depend on the view
    #: a label's box starts 6 px right of its point and rises ~20 px above it; an id with a name
    #: is up to ~250 px wide (a longer name is cut where the layer ends)
    MARGIN_PX = (260.0, 28.0)

    def __init__(self, text_spec: str, back_spec: str) -> None:
        super().__init__()
        self._text, self._back = text_spec, back_spec
        self.xy = np.zeros((0, 2))
        self.ids: list[str] = []
        self.names: list[str] = []
        #: map positions that outrank point labels (the vehicles): no point label is drawn over one
        #: of them or its text box (priority thinning: vehicle first, then points)
        self.reserved: list[tuple[float, float]] = []
        #: exact boxes that outrank point labels: (x, y, left, top, right, bottom), a map anchor and
        #: a box around it in device px (y down) — the vehicles' bodies and text boxes on the side
        #: they are drawn, the picked targets' flags; where given, they replace the bands around
        #: `reserved`
        self.reserved_boxes: list[tuple[float, float, float, float, float, float]] = []
        #: ids of points labelled first (the picked targets: vehicle, picks, then points), and the
        #: boxes their marks (flags) keep free of the other points' labels, as `reserved_boxes`
        self.first_ids: set[str] = set()
        self.pick_boxes: list[tuple[float, float, float, float, float, float]] = []
        self._font = _label_font(8.0)
        self._metrics = QFontMetricsF(self._font)
        self._pen = QPen(colour(text_spec))
        self._static: dict[tuple[int, bool], tuple[QStaticText, float]] = {}
        self.last_count = 0
        self.last_rects: dict[str, QRectF] = {}

    def set_colours(self, text_spec: str, back_spec: str) -> None:
        self._text, self._back = text_spec, back_spec
        self._pen = QPen(colour(text_spec))
        self.update()

    @property
    def reserved(self) -> list[tuple[float, float]]:
        return self._reserved

    @reserved.setter
    def reserved(self, points: list[tuple[float, float]]) -> None:
        """Set on every pose update: the labels are drawn again (from their cache otherwise)
        only once a vehicle is `RESERVED_STEP_PX` from where the last drawing kept free."""
        self._reserved = points = list(points)
        drawn = getattr(self, "_reserved_drawn", None)
        if drawn is None:  # not drawn yet
            return
        scale = self._drawn_scale
        if len(points) != len(drawn) or any(math.hypot(x - a, y - b) * scale >= RESERVED_STEP_PX
                                             for (x, y), (a, b) in zip(points, drawn)):
            self._reserved_drawn = None  # one update until the next paint
            self.update()

    def set_points(self, xy: np.ndarray, ids: list[str], names: list[str]) -> None:
        self.xy = _columns(np.asarray(xy, dtype=float).reshape(-1, 2))
        self.ids, self.names = ids, names
        self._static.clear()
        ok = np.isfinite(self.xy).all(axis=1)
        self._set_rect(_box(self.xy[ok, 0], self.xy[ok, 1], 3.0) if ok.any() else QRectF())

    def visible_indices(self, rect: QRectF | None) -> np.ndarray | None:
        """Indices of the points to label in `rect`, or None when too many are in view."""
        if not len(self.xy):
            return None
        idx = np.nonzero(rect_mask(self.xy[:, 0], self.xy[:, 1], rect))[0]
        return idx if idx.size <= style.LABEL_MAX_POINTS else None

    def paint(self, p: QPainter, *args: object) -> None:
        """The labels of the points in view, thinned by priority on one overlap grid (vehicles'
        boxes, then picks, then points): one function because the grid, the reserved boxes and
        the per-label loop share their state and it runs on every label frame."""
        self.last_count = 0
        #: the labels the last paint drew: point id → box in device px from the view's corner
        self.last_rects: dict[str, QRectF] = {}
        self._reserved_drawn, self._drawn_scale = list(self._reserved), device_scale(p)
        idx = self.visible_indices(self.viewRect())
        if idx is None or not idx.size:
            return
        with_names = idx.size <= style.NAME_MAX_POINTS
        dx, dy = to_device(p, self.xy[idx, 0], self.xy[idx, 1])
        # the overlap grid hangs from the view's corner, not the device's origin: drawn into
        # the layer's cache (another origin) or straight on the canvas, the same labels win
        view = self.viewRect()
        gx, gy = (0.0, 0.0) if view is None else (float(v) for v in to_device(p, np.array(view.left()),
                                                                               np.array(view.top())))
        reserved: list[tuple[float, float]] = []
        # a reserved vehicle with its exact boxes keeps those free, one without the band either side
        anchors = {(float(x), float(y)) for x, y in self.reserved}
        own = [b for b in self.reserved_boxes if (b[0], b[1]) in anchors]
        boxed = {(b[0], b[1]) for b in own}
        banded = [r for r in self.reserved if (float(r[0]), float(r[1])) not in boxed]
        if banded:  # in device pixels, before the transform is reset
            rx, ry = to_device(p, np.array([r[0] for r in banded]), np.array([r[1] for r in banded]))
            reserved = list(zip(rx.tolist(), ry.tolist()))
        boxes, picks = _device_boxes(p, own), _device_boxes(p, self.pick_boxes)
        p.save()
        p.resetTransform()
        p.setFont(self._font)
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setRenderHint(QPainter.RenderHint.TextAntialiasing, True)
        taken: set[tuple[int, int]] = set()
        cell = 16.0  # overlap filter: a label claims the grid cells its box touches
        for x, y in reserved:  # the vehicles and their text boxes (either side of the marker) come first
            for cx in range(int((x - gx - RESERVED_W) // cell), int((x - gx + RESERVED_W) // cell) + 1):
                for cy in range(int((y - gy - RESERVED_H) // cell), int((y - gy + RESERVED_H) // cell) + 1):
                    taken.add((cx, cy))
        _take_boxes(taken, boxes, gx, gy, cell)
        back = QBrush(colour(self._back))
        p.setPen(QPen(colour(self._text)))
        p.setBrush(back)
        h = self._metrics.height()
        cache = self._static
        order = list(zip(idx.tolist(), dx.tolist(), dy.tolist()))
        if self.first_ids:  # the picked targets' labels before the other points'
            order.sort(key=lambda e: self.ids[e[0]] not in self.first_ids)
        for i, x, y in order:
            if picks and self.ids[i] not in self.first_ids:  # the picks' labels are placed: their flags next
                _take_boxes(taken, picks, gx, gy, cell)
                picks = []
            key = (i, with_names)
            entry = cache.get(key)
            if entry is None:
                text = self.ids[i]
                if with_names and self.names[i] and self.names[i] != self.ids[i]:  # not "290 290"
                    text = f"{text} {self.names[i]}"
                st = QStaticText(text)
                st.prepare(QTransform(), self._font)
                entry = cache[key] = (st, self._metrics.horizontalAdvance(text) + 6)
            st, w = entry
            left, top = x + 6, y - h - 4
            c0, c1 = int((left - gx) // cell), int((left - gx + w) // cell)
            r0, r1 = int((top - gy) // cell), int((top - gy + h + 2) // cell)
            cells = [(cx, cy) for cx in range(c0, c1 + 1) for cy in range(r0, r1 + 1)]
            if any(c in taken for c in cells):
                continue
            taken.update(cells)
            p.setPen(Qt.PenStyle.NoPen)
            p.drawRoundedRect(QRectF(left, top, w, h + 2), 3, 3)
            p.setPen(self._pen)
            p.drawStaticText(QPointF(left + 3, top + 1), st)
            self.last_count += 1
            self.last_rects[self.ids[i]] = QRectF(left - gx, top - gy, w, h + 2)
        p.restore()


# -- areas --------------------------------------------------------------------------------------
@dataclass(eq=False)
class AreaShapes:
    """The areas of one kind as an `AreaLayer` draws them: one path of the areas whose ban is
    on, one of the open ones, and (name, left, top, width, height) per named area."""

    solid: QPainterPath
    open: QPainterPath
    names: list[tuple[str, float, float, float, float]]
    count: int


class AreaLayer(MapLayer):
    """All areas of one kind: translucent fill, outline, name at the centre when it fits.

    A maintenance (examine) area whose ban is off (``examine_open``) is drawn dashed and paler.
    """

    def __init__(self, fill_spec: str, outline_spec: str, text_spec: str,
                 back_spec: str = style.DARK.label_back) -> None:
        super().__init__()
        self._fill, self._outline, self._text = fill_spec, outline_spec, text_spec
        self._back = back_spec
        self._solid = QPainterPath()
        self._open = QPainterPath()
        self._names: list[tuple[str, float, float, float, float]] = []  # name, cx, cy, w, h
        self._font = _label_font(9.0, bold=True)
        self._metrics = QFontMetricsF(self._font)
        self.count = 0

    def set_text_colours(self, text_spec: str, back_spec: str) -> None:
        self._text, self._back = text_spec, back_spec
        self.update()

    def set_areas(self, areas: tuple[Area, ...] | list[Area]) -> None:
        self.set_shapes(self.prepare(areas))

    @staticmethod
    def prepare(areas: tuple[Area, ...] | list[Area]) -> AreaShapes:
        """The outlines and names `set_shapes` draws; touches no widget (a worker may build it)."""
        solid, open_ = QPainterPath(), QPainterPath()
        names = []
        count = 0
        for a in areas:
            if len(a.vertices) < 3:
                continue
            v = np.asarray(a.vertices, dtype=float)
            if not np.isfinite(v).all():
                continue
            poly = QPolygonF([QPointF(float(x), float(y)) for x, y in v])
            target = open_ if isinstance(a, ExamineArea) and not a.closed else solid
            target.addPolygon(poly)
            target.closeSubpath()
            count += 1
            if a.name:
                x0, y0 = v.min(axis=0)
                x1, y1 = v.max(axis=0)
                names.append((a.name, float(x0), float(y1), float(x1 - x0), float(y1 - y0)))
        return AreaShapes(solid, open_, names, count)

    def set_shapes(self, shapes: AreaShapes) -> None:
        self._solid, self._open, self._names, self.count = shapes.solid, shapes.open, shapes.names, shapes.count
        self._set_rect(shapes.solid.boundingRect().united(shapes.open.boundingRect()).adjusted(-1, -1, 1, 1))

    def paint(self, p: QPainter, *args: object) -> None:
        if not self.count:
            return
        view = self.cull_rect(p)
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setPen(cosmetic_pen(self._outline, 1.4))
        p.setBrush(QBrush(colour(self._fill)))
        p.drawPath(self._solid)
        if not self._open.isEmpty():
            faint = colour(self._fill)
            faint.setAlphaF(faint.alphaF() * 0.4)
            p.setPen(cosmetic_pen(self._outline, 1.2, dashed=True))
            p.setBrush(QBrush(faint))
            p.drawPath(self._open)
        if not self._names:
            return
        scale = device_scale(p)
        t = p.transform()
        p.save()
        p.resetTransform()
        p.setFont(self._font)
        outline = colour(self._outline)
        outline.setAlpha(255)
        ink = outline.lighter(135) if colour(self._text).lightness() > 128 else outline.darker(150)
        back = QBrush(colour(self._back))
        # Names go inside the top-left corner, where they do not sit on the roads an area
        # is usually drawn around.
        for name, left, top, w, h in self._names:
            if view is not None and not view.intersects(QRectF(left, top - h, w, h)):
                continue
            tw = self._metrics.horizontalAdvance(name)
            if w * scale < tw + 14 or h * scale < self._metrics.height() + 10:
                continue
            c = t.map(QPointF(left, top))
            r = QRectF(c.x() + 4, c.y() + 4, tw + 8, self._metrics.height() + 2)
            p.setPen(Qt.PenStyle.NoPen)
            p.setBrush(back)
            p.drawRoundedRect(r, 3, 3)
            p.setPen(ink)
            p.drawText(r, Qt.AlignmentFlag.AlignCenter, name)
        p.restore()
