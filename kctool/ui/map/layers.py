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
from dataclasses import dataclass

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import (
    QBrush, QColor, QFont, QFontMetricsF, QImage, QPainter, QPainterPath, QPen, QPolygonF, QStaticText,
    QTransform,
)

from kctool.maps import Area, ExamineArea, MapGeometry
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


def to_device(painter: QPainter, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = painter.transform()
    return (t.m11() * x + t.m21() * y + t.dx(), t.m12() * x + t.m22() * y + t.dy())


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


class MapLayer(pg.GraphicsObject):
    """Base: a bounding rect set with the data, nothing drawn outside it."""

    def __init__(self) -> None:
        super().__init__()
        self._rect = QRectF()

    def boundingRect(self) -> QRectF:  # noqa: N802 - Qt override
        return self._rect

    def _set_rect(self, rect: QRectF) -> None:
        self.prepareGeometryChange()
        self._rect = QRectF(rect)
        self.update()


# -- curves -------------------------------------------------------------------------------------
@dataclass
class _Tile:
    rect: QRectF
    path: QPainterPath
    vertices: int


class CurveLayer(MapLayer):
    """The curves selected by a mask, one pen (e.g. normal, or red dashed for forbidden)."""

    #: Sampling steps (m) of the levels of detail, coarse to fine.
    LEVELS = (2.0, 0.5, 0.12, 0.03)
    #: Target segment length on screen (px); the coarsest level at or below it is drawn.
    SEGMENT_PX = 2.5
    CURVES_PER_TILE = 600
    #: Up to this many vertices in a frame: antialiased, wider lines.
    FINE_VERTICES = 12_000

    def __init__(self, colour_spec: str, *, dashed: bool = False) -> None:
        super().__init__()
        self._colour = colour_spec
        self._dashed = dashed
        self._geo: MapGeometry | None = None
        self._mask = np.zeros(0, dtype=bool)
        self._levels: dict[float, list[_Tile]] = {}
        self._whole: dict[float, _Tile] = {}
        self._tile_of_curve = np.zeros(0, dtype=np.int64)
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
        self._geo = geo
        self._levels.clear()
        self._whole.clear()
        if geo is None or len(geo.site.curves) == 0:
            self._mask = np.zeros(0, dtype=bool)
            self._set_rect(QRectF())
            return
        coarse = geo.paths(self.LEVELS[0])
        n = len(geo.site.curves)
        mask = np.ones(n, dtype=bool) if mask is None else np.asarray(mask, dtype=bool).copy()
        finite = np.isfinite(coarse.x) & np.isfinite(coarse.y)
        bad = np.unique(coarse.curve_index[~finite])
        mask[bad] = False  # a curve with a missing end point cannot be drawn
        self._mask = mask
        first, last = coarse.offsets[:-1], coarse.offsets[1:] - 1
        mx = (coarse.x[first] + coarse.x[last]) / 2
        my = (coarse.y[first] + coarse.y[last]) / 2
        sel = mask[coarse.curve_index]
        if not sel.any():
            self._set_rect(QRectF())
            return
        box = _box(coarse.x[sel], coarse.y[sel], margin=1.0)
        side = max(1, math.ceil(math.sqrt(max(1, int(mask.sum()) // self.CURVES_PER_TILE))))
        with np.errstate(invalid="ignore"):
            ix = np.clip(((mx - box.left()) / max(box.width(), 1e-9) * side).astype(np.int64), 0, side - 1)
            iy = np.clip(((my - box.top()) / max(box.height(), 1e-9) * side).astype(np.int64), 0, side - 1)
        self._tile_of_curve = np.where(mask, ix * side + iy, -1)
        self._set_rect(box)

    def _level(self, step: float) -> list[_Tile]:
        tiles = self._levels.get(step)
        if tiles is not None or self._geo is None:
            return tiles or []
        px = self._geo.paths(step)
        sel = self._mask[px.curve_index]
        tile = self._tile_of_curve[px.curve_index[sel]]
        order = np.argsort(tile, kind="stable")
        x, y = px.x[sel][order], px.y[sel][order]
        conn = px.connect[sel][order]
        tile = tile[order]
        tiles = []
        bounds = np.searchsorted(tile, np.unique(tile))
        edges = list(bounds) + [len(tile)]
        for a, b in zip(edges, edges[1:]):
            tx, ty, tc = x[a:b], y[a:b], conn[a:b].copy()
            tc[-1] = False
            tiles.append(_Tile(_box(tx, ty, 0.5), path_from_arrays(tx, ty, tc), b - a))
        self._levels[step] = tiles
        # The whole level as one path too: zoomed out, one drawPath beats a hundred.
        self._whole[step] = _Tile(self._rect, path_from_arrays(x, y, conn), len(x))
        return tiles

    def level_for(self, scale: float) -> float:
        want = self.SEGMENT_PX / max(scale, 1e-9)
        for step in self.LEVELS:
            if step <= want:
                return step
        return self.LEVELS[-1]

    def paint(self, p: QPainter, *args: object) -> None:
        if self._geo is None or not self._mask.any():
            return
        scale = device_scale(p)
        step = self.level_for(scale)
        view = self.viewRect()
        every = self._level(step)
        tiles = [t for t in every if view is None or t.rect.intersects(view)]
        if len(tiles) > 8 and len(tiles) > len(every) // 2:
            tiles = [self._whole[step]]
        vertices = int(sum(t.vertices for t in tiles))
        self.last_level, self.last_vertices = step, vertices
        # Qt's raster engine has a fast path only for aliased one-pixel cosmetic pens; wider
        # or antialiased lines go through the general stroker, ~50x slower. Only a frame with
        # few vertices gets the nicer pen.
        fine = vertices <= self.FINE_VERTICES
        width = min(3.0, max(1.3, 0.06 * scale)) if fine else 1.0
        p.setRenderHint(QPainter.RenderHint.Antialiasing, bool(fine))
        pen = cosmetic_pen(self._colour, width, dashed=self._dashed)
        if not fine:
            pen.setCapStyle(Qt.PenCapStyle.FlatCap)
        p.setPen(pen)
        p.setBrush(Qt.BrushStyle.NoBrush)
        for t in tiles:
            p.drawPath(t.path)


# -- direction arrows ---------------------------------------------------------------------------
class ArrowLayer(MapLayer):
    """An arrowhead at the middle of each curve long enough on screen, pointing start → end."""

    SAMPLING = 0.12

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
        self._geo = geo
        self._mid = self._dir = None
        if geo is None or not len(geo.site.curves):
            self._len = np.zeros(0)
            self._set_rect(QRectF())
            return
        self._len = np.nan_to_num(np.asarray(geo.lengths, dtype=float))
        n = len(self._len)
        self._forbidden = np.zeros(n, dtype=bool) if forbidden is None else np.asarray(forbidden, bool)
        coarse = geo.paths(CurveLayer.LEVELS[0])
        ok = np.isfinite(coarse.x) & np.isfinite(coarse.y)
        self._set_rect(_box(coarse.x[ok], coarse.y[ok], margin=1.0))

    def _midpoints(self) -> None:
        """Position and direction halfway along every curve, from the sampled polylines."""
        assert self._geo is not None
        px = self._geo.paths(self.SAMPLING)
        n = px.offsets[1:] - px.offsets[:-1]
        j0 = px.offsets[:-1] + (n - 1) // 2
        j1 = np.minimum(j0 + 1, px.offsets[1:] - 1)
        x0, y0, x1, y1 = px.x[j0], px.y[j0], px.x[j1], px.y[j1]
        odd = (n - 1) % 2 == 1  # an odd number of segments: the middle is inside segment j0
        mid = np.stack([np.where(odd, (x0 + x1) / 2, x0), np.where(odd, (y0 + y1) / 2, y0)], 1)
        d = np.stack([x1 - x0, y1 - y0], axis=1)
        norm = np.hypot(d[:, 0], d[:, 1])
        with np.errstate(invalid="ignore", divide="ignore"):
            d = d / norm[:, None]
        self._mid, self._dir = mid, d
        self._ok = np.isfinite(mid).all(axis=1) & np.isfinite(d).all(axis=1) & (norm > 0)
        # A two-way road is two curves over one line: their arrows go side by side (each on
        # its right), not on top of each other.
        ends = self._geo.site.curves_by_ends
        self._twoway = np.fromiter(((c.end_id, c.start_id) in ends for c in self._geo.site.curves),
                                   dtype=bool, count=len(self._geo.site.curves))

    def paint(self, p: QPainter, *args: object) -> None:
        self.last_count = 0
        if self._geo is None or not self._len.size:
            return
        scale = device_scale(p)
        long_enough = self._len * scale >= style.ARROW_MIN_PX
        if not long_enough.any():
            return
        if self._mid is None:
            self._midpoints()
        assert self._mid is not None and self._dir is not None
        view = self.viewRect()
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


# -- points -------------------------------------------------------------------------------------
class _PassiveScatter(pg.ScatterPlotItem):
    """A scatter that leaves clicks and hovers to the view box (picking is done there)."""

    def mouseClickEvent(self, ev) -> None:  # noqa: N802, ANN001 - pyqtgraph hook
        ev.ignore()

    def hoverEvent(self, ev) -> None:  # noqa: N802, ANN001
        pass


class PointLayer(MapLayer):
    """The points of one class. Symbols while at most `style.DOTS_ABOVE` are in view, else dots.

    `update_lod(view_rect)` is called by the view on every range change (not from paint, since
    switching the child scatter on and off schedules repaints).
    """

    def __init__(self, symbol: str, size: float, fill: str, outline: str) -> None:
        super().__init__()
        self._symbol, self._size, self._fill, self._outline = symbol, size, fill, outline
        self.xy = np.zeros((0, 2))
        self._poly = QPolygonF()
        self._scatter: _PassiveScatter | None = None
        self.mode = "symbols"

    @property
    def count(self) -> int:
        return len(self.xy)

    def set_points(self, xy: np.ndarray) -> None:
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self.xy = xy[np.isfinite(xy).all(axis=1)]
        self._poly = pg.functions.create_qpolygonf(len(self.xy))
        if len(self.xy):
            pg.functions.ndarray_from_qpolygonf(self._poly)[:] = self.xy
        if self._scatter is not None:
            self._scatter.setParentItem(None)
            if self._scatter.scene() is not None:
                self._scatter.scene().removeItem(self._scatter)
            self._scatter = None
        self.mode = ""
        self._set_rect(_box(self.xy[:, 0], self.xy[:, 1], 0.5) if len(self.xy) else QRectF())

    def _ensure_scatter(self) -> _PassiveScatter:
        if self._scatter is None:
            self._scatter = _PassiveScatter(
                x=self.xy[:, 0], y=self.xy[:, 1], symbol=self._symbol, size=self._size,
                brush=pg.mkBrush(colour(self._fill)), pen=pg.mkPen(colour(self._outline), width=1.2),
                pxMode=True, antialias=True, useCache=True)
            self._scatter.setParentItem(self)
        return self._scatter

    def in_view(self, rect: QRectF | None) -> int:
        if not len(self.xy):
            return 0
        return int(rect_mask(self.xy[:, 0], self.xy[:, 1], rect).sum())

    def update_lod(self, rect: QRectF | None) -> None:
        mode = "dots" if self.in_view(rect) > style.DOTS_ABOVE else "symbols"
        if mode == self.mode:
            return
        self.mode = mode
        if mode == "symbols" and len(self.xy):
            self._ensure_scatter().setVisible(True)
        elif self._scatter is not None:
            self._scatter.setVisible(False)
        self.update()

    def paint(self, p: QPainter, *args: object) -> None:
        if self.mode != "dots" or not len(self.xy):
            return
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


class LabelLayer(MapLayer):
    """Point ids (and names when closer in) beside the points in view, only when few are."""

    def __init__(self, text_spec: str, back_spec: str) -> None:
        super().__init__()
        self._text, self._back = text_spec, back_spec
        self.xy = np.zeros((0, 2))
        self.ids: list[str] = []
        self.names: list[str] = []
        self._font = _label_font(8.0)
        self._metrics = QFontMetricsF(self._font)
        self._pen = QPen(colour(text_spec))
        self._static: dict[tuple[int, bool], tuple[QStaticText, float]] = {}
        self.last_count = 0

    def set_colours(self, text_spec: str, back_spec: str) -> None:
        self._text, self._back = text_spec, back_spec
        self._pen = QPen(colour(text_spec))
        self.update()

    def set_points(self, xy: np.ndarray, ids: list[str], names: list[str]) -> None:
        self.xy = np.asarray(xy, dtype=float).reshape(-1, 2)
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
        self.last_count = 0
        idx = self.visible_indices(self.viewRect())
        if idx is None or not idx.size:
            return
        with_names = idx.size <= style.NAME_MAX_POINTS
        dx, dy = to_device(p, self.xy[idx, 0], self.xy[idx, 1])
        p.save()
        p.resetTransform()
        p.setFont(self._font)
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setRenderHint(QPainter.RenderHint.TextAntialiasing, True)
        taken: set[tuple[int, int]] = set()
        cell = 16.0  # overlap filter: a label claims the grid cells its box touches
        back = QBrush(colour(self._back))
        p.setPen(QPen(colour(self._text)))
        p.setBrush(back)
        h = self._metrics.height()
        cache = self._static
        for i, x, y in zip(idx.tolist(), dx.tolist(), dy.tolist()):
            key = (i, with_names)
            entry = cache.get(key)
            if entry is None:
                text = self.ids[i]
                if with_names and self.names[i]:
                    text = f"{text} {self.names[i]}"
                st = QStaticText(text)
                st.prepare(QTransform(), self._font)
                entry = cache[key] = (st, self._metrics.horizontalAdvance(text) + 6)
            st, w = entry
            left, top = x + 6, y - h - 4
            c0, c1 = int(left // cell), int((left + w) // cell)
            r0, r1 = int(top // cell), int((top + h + 2) // cell)
            cells = [(cx, cy) for cx in range(c0, c1 + 1) for cy in range(r0, r1 + 1)]
            if any(c in taken for c in cells):
                continue
            taken.update(cells)
            p.setPen(Qt.PenStyle.NoPen)
            p.drawRoundedRect(QRectF(left, top, w, h + 2), 3, 3)
            p.setPen(self._pen)
            p.drawStaticText(QPointF(left + 3, top + 1), st)
            self.last_count += 1
        p.restore()


# -- areas --------------------------------------------------------------------------------------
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
        self._solid, self._open, self._names, self.count = solid, open_, names, count
        self._set_rect(solid.boundingRect().united(open_.boundingRect()).adjusted(-1, -1, 1, 1))

    def paint(self, p: QPainter, *args: object) -> None:
        if not self.count:
            return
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
        view = self.viewRect()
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
