"""Live and interactive items drawn over the map: vehicles, their trails and routes, and the
picking markers. Marker sizes are in screen pixels so they read the same at any zoom."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QBrush, QColor, QFontMetricsF, QPainter, QPainterPath, QPen, QPolygonF
from PySide6.QtWidgets import QGraphicsItem

from kctool.maps import SiteMap, geometry_of
from kctool.ui.map import style
from kctool.ui.map.layers import _label_font, colour, device_scale, path_from_arrays
from kctool.ui.map.trail import Trail


def _pixel(item: pg.GraphicsObject) -> float:
    """Map metres per screen pixel at `item` (1.0 before the item is in a view)."""
    try:
        v = item.pixelLength(pg.Point(1, 0))
    except Exception:  # noqa: BLE001 - no view yet, or a singular transform
        v = None
    return float(v) if v else 1.0


def route_polyline(site: SiteMap, point_ids: Sequence[int], step: float = 0.1) -> np.ndarray:
    """(n, 2) polyline through `point_ids`, following the map's curve between consecutive
    points where one exists (either way round), a straight line where none does. Unknown ids
    are skipped."""
    by_id = site.points_by_id
    ids = [int(p) for p in point_ids if int(p) in by_id]
    if not ids:
        return np.zeros((0, 2))
    geo = geometry_of(site)
    parts = [np.array([[by_id[ids[0]].x, by_id[ids[0]].y]])]
    for a, b in zip(ids, ids[1:]):
        if a == b:
            continue
        fwd = site.curves_between(a, b)
        back = () if fwd else site.curves_between(b, a)
        if fwd:
            poly = geo.shape(fwd[0]).polyline(step)
        elif back:
            poly = geo.shape(back[0]).polyline(step)[::-1]
        else:
            poly = np.array([[by_id[a].x, by_id[a].y], [by_id[b].x, by_id[b].y]])
        parts.append(poly[1:])
    return np.concatenate(parts)


class PixelItem(pg.GraphicsObject):
    """Base for items drawn partly in screen pixels: the bounding rect grows with the pixel
    size, recomputed when the view transform changes."""

    #: Extra room around the anchor positions, in pixels.
    MARGIN_PX = 60.0

    def __init__(self) -> None:
        super().__init__()
        self._anchors = np.zeros((0, 2))
        self._px: float | None = None
        self._x_right: bool | None = None

    def pixel(self) -> float:
        """Map metres per screen pixel, kept until the view transform changes."""
        if self._px is None:
            self._px = _pixel(self)
        return self._px

    def x_grows_right(self) -> bool:
        """Does map x grow to the right on screen? (kept until the view transform changes)"""
        if self._x_right is None:
            try:
                self._x_right = self.deviceTransform().m11() >= 0
            except Exception:  # noqa: BLE001 - no view yet
                return True
        return self._x_right

    def _set_anchors(self, xy: np.ndarray) -> None:
        self.prepareGeometryChange()
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self._anchors = xy[np.isfinite(xy).all(axis=1)]
        self.update()

    def viewTransformChanged(self) -> None:  # noqa: N802 - pyqtgraph hook
        super().viewTransformChanged()
        self._px = self._x_right = None
        self.prepareGeometryChange()

    def boundingRect(self) -> QRectF:  # noqa: N802
        if not len(self._anchors):
            return QRectF()
        m = self.MARGIN_PX * _pixel(self)
        x0, y0 = self._anchors.min(axis=0)
        x1, y1 = self._anchors.max(axis=0)
        return QRectF(x0 - m, y0 - m, x1 - x0 + 2 * m, y1 - y0 + 2 * m)


# -- vehicles -----------------------------------------------------------------------------------
#: where a vehicle's text box can sit on screen, beside its body
LABEL_SIDES = ("right", "left", "above", "below")


def side_rect(side: str, gap: float, w: float, h: float) -> tuple[float, float, float, float]:
    """A w×h box `gap` px from a body's centre on `side` (screen px, y down): left, top, w, h."""
    if side == "left":
        return (-gap - w, -h / 2, w, h)
    if side == "above":
        return (-w / 2, -gap - h, w, h)
    if side == "below":
        return (-w / 2, gap, w, h)
    return (gap, -h / 2, w, h)


class VehicleItem(PixelItem):
    """A vehicle footprint (rectangle, metres) with a heading arrow and a text box beside it.
    Zoomed far out the footprint is drawn at `MIN_PX` so the vehicle never disappears."""

    MIN_PX = 20.0
    MARGIN_PX = 160.0
    #: room for the outline pen and antialiasing around the body and the text box (px)
    PAD_PX = 3.0

    def __init__(self, colour_spec: str, footprint: tuple[float, float] = style.FOOTPRINT,
                 text_spec: str = style.DARK.text_vehicle,
                 back_spec: str = style.DARK.text_vehicle_back) -> None:
        super().__init__()
        self.colour = colour_spec
        self.footprint = footprint
        self.x = self.y = self.theta = 0.0
        self.text = ""
        self._text_spec, self._back_spec = text_spec, back_spec
        self._font = _label_font(8.0)
        self._metrics = QFontMetricsF(self._font)
        self._text_box = (0.0, 0.0)  # the text box's width and height (px), set with the text
        #: the side of the body the text box sits on (the map view picks one off the road)
        self.label_side = "right"
        self._y_up: bool | None = None

    def set_label_side(self, side: str) -> None:
        if side != self.label_side:
            self.prepareGeometryChange()
            self.label_side = side
            self.update()

    def y_grows_up(self) -> bool:
        """Does map y grow upwards on screen? (kept until the view transform changes)"""
        if self._y_up is None:
            try:
                self._y_up = self.deviceTransform().m22() <= 0
            except Exception:  # noqa: BLE001 - no view yet
                return True
        return self._y_up

    def viewTransformChanged(self) -> None:  # noqa: N802 - pyqtgraph hook
        self._y_up = None
        super().viewTransformChanged()

    def text_box_px(self, side: str | None = None) -> tuple[float, float, float, float]:
        """The text box relative to the body's centre on screen (px, y down): left, top, w, h."""
        tw, th = self._text_box
        return side_rect(side or self.label_side, self._reach_px(self.pixel()) + 6, tw, th)

    def screen_to_map(self, l: float, t: float, r: float, b: float) -> QRectF:  # noqa: E741
        """A box in screen px relative to the body's centre as a rect in map metres."""
        px = self.pixel()
        sx = px if self.x_grows_right() else -px
        sy = -px if self.y_grows_up() else px
        xa, xb = sorted((self.x + l * sx, self.x + r * sx))
        ya, yb = sorted((self.y + t * sy, self.y + b * sy))
        return QRectF(xa, ya, xb - xa, yb - ya)

    def set_text_colours(self, text_spec: str, back_spec: str) -> None:
        self._text_spec, self._back_spec = text_spec, back_spec
        self.update()

    def set_pose(self, x: float, y: float, theta: float) -> None:
        self.x, self.y, self.theta = float(x), float(y), float(theta)
        self._set_anchors(np.array([[self.x, self.y]]))

    #: the map's "Vehicle label" toggle (kctool.ui.map.extras)
    labels_visible = True

    def set_text(self, text: str) -> None:
        if text == self.text:  # a pose update with the same text repaints nothing more
            return
        box = self._box_for(text)
        if box != self._text_box:
            self.prepareGeometryChange()
        self.text, self._text_box = text, box
        self.update()

    def _box_for(self, text: str) -> tuple[float, float]:
        if not text:
            return (0.0, 0.0)
        lines = text.split("\n")
        return (max(self._metrics.horizontalAdvance(s) for s in lines) + 10,
                self._metrics.height() * len(lines) + 4)

    def _reach_px(self, px: float) -> float:
        """Half the footprint's diagonal on screen (px), as `paint` draws it."""
        length, width = self.footprint
        k = max(1.0, self.MIN_PX * px / max(length, 1e-6))
        return 0.5 * math.hypot(length * k, width * k) / px

    def boundingRect(self) -> QRectF:  # noqa: N802
        """The body (any heading) and the text box beside it, nothing more: a pose update
        repaints only the vehicle's old and new place."""
        if not len(self._anchors):
            return QRectF()
        b = self._reach_px(self.pixel()) + self.PAD_PX
        x0, y0, x1, y1 = -b, -b, b, b
        if self.text:  # the box is kept while labels are hidden: showing them needs no new rect
            left, top, w, h = self.text_box_px()  # on the side the view chose, off the road
            pad = self.PAD_PX
            x0, y0 = min(x0, left - pad), min(y0, top - pad)
            x1, y1 = max(x1, left + w + pad), max(y1, top + h + pad)
        return self.screen_to_map(x0, y0, x1, y1)

    def paint(self, p: QPainter, *args: object) -> None:
        length, width = self.footprint
        px = self.pixel()  # the same as boundingRect's
        k = max(1.0, self.MIN_PX * px / max(length, 1e-6))
        L, W = length * k, width * k  # noqa: N806
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.save()
        p.translate(self.x, self.y)
        p.rotate(math.degrees(self.theta))
        body = QColor(colour(self.colour))
        body.setAlpha(215)
        outline = QPen(QColor(255, 255, 255, 230))
        outline.setCosmetic(True)
        outline.setWidthF(1.6)
        p.setPen(outline)
        p.setBrush(QBrush(body))
        p.drawRoundedRect(QRectF(-L / 2, -W / 2, L, W), W * 0.18, W * 0.18)
        head = QPainterPath()  # a chevron inside the nose
        head.moveTo(L / 2 - W * 0.08, 0)
        head.lineTo(L / 2 - W * 0.62, W * 0.30)
        head.lineTo(L / 2 - W * 0.48, 0)
        head.lineTo(L / 2 - W * 0.62, -W * 0.30)
        head.closeSubpath()
        p.setBrush(QBrush(QColor(255, 255, 255, 240)))
        dark = QPen(QColor(20, 24, 30, 220))
        dark.setCosmetic(True)
        dark.setWidthF(1.0)
        p.setPen(dark)
        p.drawPath(head)
        p.restore()
        if not self.text or not VehicleItem.labels_visible:
            return
        c = p.transform().map(QPointF(self.x, self.y))
        reach = 0.5 * math.hypot(L, W) / px
        lines = self.text.split("\n")
        tw = max(self._metrics.horizontalAdvance(s) for s in lines) + 10
        th = self._metrics.height() * len(lines) + 4
        p.save()
        p.resetTransform()
        left, top, _, _ = side_rect(self.label_side, reach + 6, tw, th)
        r = QRectF(c.x() + left, c.y() + top, tw, th)
        p.setPen(QPen(colour(self.colour), 1.2))
        p.setBrush(QBrush(colour(self._back_spec)))
        p.drawRoundedRect(r, 4, 4)
        p.setFont(self._font)
        p.setPen(colour(self._text_spec))
        p.drawText(r, Qt.AlignmentFlag.AlignCenter, self.text)
        p.restore()


class TrailItem(pg.GraphicsObject):
    """The last `style.TRAIL_SECONDS` of a vehicle's positions, fading with age."""

    BUCKETS = 8
    #: At most this long (s) between two repaints of the whole trail while positions come in
    #: (the older segments' fade; without positions the map dock's timer refreshes it).
    REFADE_S = 1.0

    def __init__(self, colour_spec: str, clock: Callable[[], float]) -> None:
        super().__init__()
        self.colour = colour_spec
        self.trail = Trail(max_age=style.TRAIL_SECONDS)
        self._clock = clock
        self._rect = QRectF()
        self._faded_at = -math.inf
        # paint() gets the exposed part: a repaint under the vehicle strokes the few segments
        # there, not the whole 30 s trail
        self.setFlag(QGraphicsItem.GraphicsItemFlag.ItemUsesExtendedStyleOption, True)

    def add(self, x: float, y: float) -> None:
        """Add a position: repaints the newest segment only, while the trail stays inside its
        rect (grown with room ahead, so that is most of the time); the older segments fade on
        the periodic refresh (`update()`, `MapView.refresh_trails`)."""
        now = self._clock()
        self.trail.add(now, x, y)
        s = self.trail.samples(now)
        if not len(s):
            if not self._rect.isEmpty():
                self.prepareGeometryChange()
                self._rect = QRectF()
            return
        x0, y0 = s[:, 1].min(), s[:, 2].min()
        tight = QRectF(x0 - 1, y0 - 1, s[:, 1].max() - x0 + 2, s[:, 2].max() - y0 + 2)
        grow = max(2.0, 0.25 * max(tight.width(), tight.height()))
        roomy = tight.adjusted(-grow, -grow, grow, grow)
        area = self._rect.width() * self._rect.height()
        if self._rect.contains(tight) and area <= 2.0 * roomy.width() * roomy.height():
            if now - self._faded_at >= self.REFADE_S:
                self._faded_at = now
                self.update()
                return
            last = s[-2:, 1:]
            (lx0, ly0), (lx1, ly1) = last.min(axis=0), last.max(axis=0)
            self.update(QRectF(lx0 - 1, ly0 - 1, lx1 - lx0 + 2, ly1 - ly0 + 2))
            return
        self.prepareGeometryChange()
        self._rect = roomy
        self.update()

    def clear(self) -> None:
        self.trail.clear()
        self.prepareGeometryChange()
        self._rect = QRectF()
        self.update()

    def boundingRect(self) -> QRectF:  # noqa: N802
        return self._rect

    def paint(self, p: QPainter, *args: object) -> None:
        now = self._clock()
        s = self.trail.samples(now)
        if len(s) < 2:
            return
        age = np.clip((now - s[:, 0]) / self.trail.max_age, 0.0, 1.0)
        bucket = np.minimum((age * self.BUCKETS).astype(int), self.BUCKETS - 1)
        shown = self._exposed_segments(p, s, args[0] if args else None)
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        for b in range(self.BUCKETS):
            seg = np.nonzero((bucket[1:] == b) & shown)[0]  # segment i runs from sample i to i + 1
            if not seg.size:
                continue
            x = np.stack([s[seg, 1], s[seg + 1, 1]], axis=1).ravel()
            y = np.stack([s[seg, 2], s[seg + 1, 2]], axis=1).ravel()
            conn = np.tile([True, False], seg.size)
            c = colour(self.colour).lighter(145)  # lighter than the route it runs along
            c.setAlphaF(0.9 * (1.0 - (b + 0.5) / self.BUCKETS) + 0.08)
            pen = QPen(c)
            pen.setCosmetic(True)
            pen.setWidthF(2.2)
            pen.setCapStyle(Qt.PenCapStyle.RoundCap)
            p.setPen(pen)
            p.drawPath(path_from_arrays(x, y, conn))


    @staticmethod
    def _exposed_segments(p: QPainter, s: np.ndarray, option: object) -> np.ndarray:
        """Per segment: does it touch the exposed rect (with the pen's width around it)?"""
        rect = getattr(option, "exposedRect", None)
        n = len(s) - 1
        if rect is None or rect.isEmpty():
            return np.ones(n, dtype=bool)
        m = 4.0 / device_scale(p)  # the 2.2 px pen and its antialiasing, in metres
        x0, x1 = np.minimum(s[:-1, 1], s[1:, 1]), np.maximum(s[:-1, 1], s[1:, 1])
        y0, y1 = np.minimum(s[:-1, 2], s[1:, 2]), np.maximum(s[:-1, 2], s[1:, 2])
        return ((x1 >= rect.left() - m) & (x0 <= rect.right() + m)
                & (y1 >= rect.top() - m) & (y0 <= rect.bottom() + m))


class RouteItem(pg.GraphicsObject):
    """The active route: passed part in grey, remaining part in the vehicle's colour, the goal
    ringed."""

    def __init__(self, colour_spec: str) -> None:
        super().__init__()
        self.colour = colour_spec
        self.passed = np.zeros((0, 2))
        self.remaining = np.zeros((0, 2))
        self.passed_ids: tuple[int, ...] = ()
        self.remaining_ids: tuple[int, ...] = ()
        self._site: SiteMap | None = None
        self._rect = QRectF()

    def set_route(self, site: SiteMap | None, passed: Sequence[int], remaining: Sequence[int]) -> None:
        if (site is self._site and tuple(passed) == self.passed_ids
                and tuple(remaining) == self.remaining_ids):
            return  # every 0xAF push repeats the route: no new polyline, no repaint
        self._site = site
        self.passed_ids, self.remaining_ids = tuple(passed), tuple(remaining)
        self.prepareGeometryChange()
        if site is None:
            self.passed = self.remaining = np.zeros((0, 2))
        else:
            self.passed = route_polyline(site, self.passed_ids)
            # start the remaining part where the passed part ends, so the route is continuous
            joined = self.passed_ids[-1:] + self.remaining_ids if self.remaining_ids else ()
            self.remaining = route_polyline(site, joined)
        both = np.concatenate([self.passed, self.remaining])
        if len(both):
            x0, y0 = both.min(axis=0)
            x1, y1 = both.max(axis=0)
            self._rect = QRectF(x0 - 2, y0 - 2, x1 - x0 + 4, y1 - y0 + 4)
        else:
            self._rect = QRectF()
        self.update()

    def boundingRect(self) -> QRectF:  # noqa: N802
        return self._rect

    def paint(self, p: QPainter, *args: object) -> None:
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        p.setBrush(Qt.BrushStyle.NoBrush)
        for poly, spec, width in ((self.passed, style.ROUTE_PASSED, 5.0),
                                  (self.remaining, self.colour, 5.0)):
            if len(poly) < 2:
                continue
            c = colour(spec)
            c.setAlpha(200)
            pen = QPen(c)
            pen.setCosmetic(True)
            pen.setWidthF(width)
            pen.setCapStyle(Qt.PenCapStyle.RoundCap)
            pen.setJoinStyle(Qt.PenJoinStyle.RoundJoin)
            p.setPen(pen)
            p.drawPolyline(QPolygonF([QPointF(float(x), float(y)) for x, y in poly]))
        if len(self.remaining):
            gx, gy = self.remaining[-1]
            c = p.transform().map(QPointF(float(gx), float(gy)))
            p.save()
            p.resetTransform()
            p.setPen(QPen(colour(self.colour), 2.5))
            p.setBrush(Qt.BrushStyle.NoBrush)
            p.drawEllipse(c, 9.0, 9.0)
            p.restore()


# -- picking markers ----------------------------------------------------------------------------
class PickOverlay(PixelItem):
    """Targets (green flags, numbered in click order), the path preview (cyan), the pose
    (orange arrow), the point-on-path spot (magenta) and the search highlight (white ring)."""

    def __init__(self) -> None:
        super().__init__()
        self.targets: list[tuple[int, float, float]] = []
        self.path_xy = np.zeros((0, 2))
        self.path_waypoints: list[tuple[int, float, float]] = []
        self.pose: tuple[float, float, float] | None = None
        self.pose_preview = False
        self.spot: tuple[float, float, float] | None = None
        self.highlight: tuple[float, float] | None = None
        self._font = _label_font(7.5, bold=True)
        #: called after every change (the map view reserves the flags' room from point labels)
        self.on_changed: Callable[[], None] | None = None

    def changed(self) -> None:
        xy = [(x, y) for _, x, y in self.targets] + [(x, y) for _, x, y in self.path_waypoints]
        xy += [tuple(v) for v in self.path_xy]
        if self.pose:
            xy.append(self.pose[:2])
        if self.spot:
            xy.append(self.spot[:2])
        if self.highlight:
            xy.append(self.highlight)
        self._set_anchors(np.array(xy, dtype=float).reshape(-1, 2))
        if self.on_changed is not None:
            self.on_changed()

    def clear(self) -> None:
        self.targets.clear()
        self.path_xy = np.zeros((0, 2))
        self.path_waypoints.clear()
        self.pose = self.spot = self.highlight = None
        self.changed()

    @staticmethod
    def _outlined(p: QPainter, path: QPainterPath, fill: str, width: float = 1.2) -> None:
        pen = QPen(QColor(15, 18, 22, 230), width)
        pen.setJoinStyle(Qt.PenJoinStyle.RoundJoin)
        p.setPen(pen)
        p.setBrush(QBrush(colour(fill)))
        p.drawPath(path)

    def _arrow(self, p: QPainter, c: QPointF, angle_dev: float, length: float, spec: str,
               shaft: float) -> None:
        ux, uy = math.cos(angle_dev), math.sin(angle_dev)
        vx, vy = -uy, ux
        tip = QPointF(c.x() + ux * length, c.y() + uy * length)
        hl, hw = 11.0, 6.5
        base = QPointF(tip.x() - ux * hl, tip.y() - uy * hl)
        for width, spec_ in ((shaft + 2.5, "#0f1216e6"), (shaft, spec)):
            pen = QPen(colour(spec_), width)
            pen.setCapStyle(Qt.PenCapStyle.RoundCap)
            p.setPen(pen)
            p.drawLine(c, base)
        head = QPainterPath()
        head.moveTo(tip)
        head.lineTo(base.x() + vx * hw, base.y() + vy * hw)
        head.lineTo(base.x() - vx * hw, base.y() - vy * hw)
        head.closeSubpath()
        self._outlined(p, head, spec)

    def paint(self, p: QPainter, *args: object) -> None:
        """Every pick in one pass (path, flags with their labels, pose, spot, ring): long because
        it is one straight sequence of small drawings sharing the device transform, not for
        any branching."""
        p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
        t = p.transform()
        if len(self.path_xy) >= 2:
            pen = QPen(colour(style.PATH))
            pen.setCosmetic(True)
            pen.setWidthF(3.5)
            pen.setCapStyle(Qt.PenCapStyle.RoundCap)
            pen.setJoinStyle(Qt.PenJoinStyle.RoundJoin)
            p.setPen(pen)
            p.setBrush(Qt.BrushStyle.NoBrush)
            p.drawPolyline(QPolygonF([QPointF(float(x), float(y)) for x, y in self.path_xy]))

        def dev_angle(theta: float) -> float:  # a map heading as an angle on screen
            dx = t.m11() * math.cos(theta) + t.m21() * math.sin(theta)
            dy = t.m12() * math.cos(theta) + t.m22() * math.sin(theta)
            return math.atan2(dy, dx)

        p.save()
        p.resetTransform()
        p.setFont(self._font)
        for n, (_, x, y) in enumerate(self.path_waypoints, 1):
            c = t.map(QPointF(x, y))
            p.setPen(QPen(QColor(15, 18, 22), 1.2))
            p.setBrush(QBrush(colour(style.PATH)))
            p.drawEllipse(c, 7.5, 7.5)
            p.setPen(QColor(15, 18, 22))
            p.drawText(QRectF(c.x() - 8, c.y() - 8, 16, 16), Qt.AlignmentFlag.AlignCenter, str(n))
        numbered = len(self.targets) > 1
        for n, (_, x, y) in enumerate(self.targets, 1):
            c = t.map(QPointF(x, y))
            last = n == len(self.targets)
            h, fw, fh = (30.0, 18.0, 12.0) if last else (24.0, 15.0, 10.0)
            pole = QPen(QColor(15, 18, 22), 3.2)
            p.setPen(pole)
            p.drawLine(c, QPointF(c.x(), c.y() - h))
            pole.setColor(colour(style.TARGET))
            pole.setWidthF(1.8)
            p.setPen(pole)
            p.drawLine(c, QPointF(c.x(), c.y() - h))
            flag = QPainterPath()
            flag.moveTo(c.x(), c.y() - h)
            flag.lineTo(c.x() + fw, c.y() - h + fh / 2)
            flag.lineTo(c.x(), c.y() - h + fh)
            flag.closeSubpath()
            self._outlined(p, flag, style.TARGET)
            base = QPainterPath()
            base.addEllipse(c, 3.5, 3.5)
            self._outlined(p, base, style.TARGET)
            if numbered:
                p.setPen(QColor(15, 18, 22))
                p.drawText(QRectF(c.x(), c.y() - h, fw * 0.7, fh), Qt.AlignmentFlag.AlignCenter, str(n))
        if self.spot is not None:
            x, y, theta = self.spot
            c = t.map(QPointF(x, y))
            self._arrow(p, c, dev_angle(theta), 26.0, style.POINT_ON_PATH, 2.5)
            d = QPainterPath()
            d.moveTo(c.x(), c.y() - 7)
            d.lineTo(c.x() + 7, c.y())
            d.lineTo(c.x(), c.y() + 7)
            d.lineTo(c.x() - 7, c.y())
            d.closeSubpath()
            self._outlined(p, d, style.POINT_ON_PATH)
        if self.pose is not None:
            x, y, theta = self.pose
            c = t.map(QPointF(x, y))
            self._arrow(p, c, dev_angle(theta), 40.0, style.POSE, 4.0)
            ring = QPainterPath()
            ring.addEllipse(c, 6.5, 6.5)
            self._outlined(p, ring, style.POSE)
        if self.highlight is not None:
            c = t.map(QPointF(*self.highlight))
            for width, spec in ((5.0, "#0f1216c0"), (2.5, style.HIGHLIGHT)):
                p.setPen(QPen(colour(spec), width))
                p.setBrush(Qt.BrushStyle.NoBrush)
                p.drawEllipse(c, 13.0, 13.0)
        p.restore()
