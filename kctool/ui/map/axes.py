"""The canvas's axes: pyqtgraph's AxisItem drawing the same ticks, labels and grid, computed for
less.

pyqtgraph lays an axis out again on every range change (every frame of a pan or zoom): tick
values, one `Point` per tick end, and a text layout (`QPainter.boundingRect`) per label. On the
map canvas that was ~3 ms a frame for the two axes, a fifth of a zoom frame. `MapAxis` computes
the same draw specs (`generateDrawSpecs`: the test compares them with pyqtgraph's own, value for
value) with plain floats, each label's text measured once per string and font, the tick values
without `numpy.isclose`, and draws the ticks of one pen with one `drawLines` call. Settings this
fast path does not cover (custom ticks, log mode, fixed tick alpha, axis stopped at a tick) go to
pyqtgraph's own code.

The layout follows pyqtgraph 0.14's `AxisItem.generateDrawSpecs` / `tickValues` (MIT licence),
restricted to what the map canvas uses.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QLineF, QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QPainter, QPen, QPicture

#: texts measured per axis before the memo is emptied (a long session zooms through many)
TEXT_MEMO_MAX = 4000
_ALIGN = {
    "left": Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter,
    "right": Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter,
    "top": Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignBottom,
    "bottom": Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignTop,
}


class MapAxis(pg.AxisItem):
    """An AxisItem whose layout per frame is cheap; draws what pyqtgraph's would."""

    def __init__(self, orientation: str, **kwargs: object) -> None:
        super().__init__(orientation, **kwargs)
        self._text_rects: dict[tuple[str, str], QRectF] = {}
        self._font_key = ""
        self._specs = None
        #: the item that draws this axis's grid lines (`GridLayer`), None: the axis draws them
        self.grid_layer: GridLayer | None = None
        # no units label on the map's axes: the SI prefix is always 1, and looking for one
        # re-renders the (hidden) label's HTML on every range change
        self.enableAutoSIPrefix(False)

    # pyqtgraph empties `picture` to ask for a new layout (range, size, pens, font changed)
    @property
    def picture(self) -> object:
        return getattr(self, "_picture", None)

    @picture.setter
    def picture(self, value: object) -> None:
        self._picture = value
        if value is None:
            self._specs = None
            grid = getattr(self, "grid_layer", None)
            if grid is not None:
                grid.update()

    def _grid_elsewhere(self) -> bool:
        return self.grid_layer is not None and self.grid is not False and self._fast()

    def boundingRect(self) -> QRectF:  # noqa: N802 - Qt override
        """pyqtgraph's; without the view's area when the grid lines are drawn by `grid_layer`
        (the axis line and the labels stay inside the axis's geometry, ±2 px for the line's ends)."""
        if self._grid_elsewhere():
            return self.mapRectFromParent(self.geometry()).adjusted(-2, -2, 2, 2)
        return super().boundingRect()

    # -- ticks ------------------------------------------------------------------------------------
    def tickValues(self, minVal: float, maxVal: float, size: float) -> list:  # noqa: N802, N803 - pyqtgraph API
        """pyqtgraph's tick values (same levels, same values, ticks of a coarser level dropped
        from the finer ones), without `numpy.isclose`."""
        if self.logMode:
            return super().tickValues(minVal, maxVal, size)
        lo, hi = sorted((minVal, maxVal))
        lo *= self.scale
        hi *= self.scale
        ticks = []
        seen = np.zeros(0)
        for spacing, offset in self.tickSpacing(lo, hi, size):
            start = (math.ceil((lo - offset) / spacing) * spacing) + offset
            num = int((hi - start) / spacing) + 1
            values = (np.arange(num) * spacing + start) / self.scale
            if seen.size:
                close = (np.abs(values[:, None] - seen[None, :]) <= spacing / self.scale * 0.01).any(axis=1)
                values = values[~close]
            seen = np.concatenate([seen, values])
            ticks.append((spacing / self.scale, values.tolist()))
        return ticks

    # -- layout -----------------------------------------------------------------------------------
    def _fast(self) -> bool:
        s = self.style
        return (self._tickLevels is None and not self.logMode and s["tickAlpha"] is None
                and tuple(s["stopAxisAtTick"]) == (False, False) and bool(s["showValues"])
                and self.orientation in _ALIGN)

    def generateDrawSpecs(self, p: QPainter):  # noqa: N802, ANN201 - pyqtgraph API
        """(axis spec, tick specs, text specs) as pyqtgraph's, or None where it gives none."""
        if not self._fast():
            return super().generateDrawSpecs(p)
        if self.style["tickFont"] is not None:
            p.setFont(self.style["tickFont"])
        geo = self._geometry()
        if geo is None:
            return None
        span, tick_start, tick_stop, tick_dir, axis, length = geo
        levels = self.tickValues(self.range[0], self.range[1], length)
        tick_specs, positions = self._tick_specs(levels, axis, tick_start, tick_stop, tick_dir, length)
        text_specs = self._text_specs(p, levels, positions, axis, tick_stop, length)
        return (self.pen(), span[0], span[1]), tick_specs, text_specs

    def _geometry(self):  # noqa: ANN202
        """(span ends, tick start, tick stop, tick direction, axis index, length in device px)."""
        bounds = self.mapRectFromParent(self.geometry())
        view = self.linkedView()
        ticks = bounds if view is None or self.grid is False else view.mapRectToItem(self, view.boundingRect())
        o = self.orientation
        if o == "left":
            span = (bounds.topRight() + QPointF(-1, -1), bounds.bottomRight() + QPointF(-1, 1))
            start, stop, direction, axis = ticks.right(), bounds.right(), -1, 0
        elif o == "right":
            span = (bounds.topLeft() + QPointF(1, -1), bounds.bottomLeft() + QPointF(1, 1))
            start, stop, direction, axis = ticks.left(), bounds.left(), 1, 0
        elif o == "top":
            span = (bounds.bottomLeft() + QPointF(-1, -1), bounds.bottomRight() + QPointF(1, -1))
            start, stop, direction, axis = ticks.bottom(), bounds.bottom(), -1, 1
        else:
            span = (bounds.topLeft() + QPointF(-1, 1), bounds.topRight() + QPointF(1, 1))
            start, stop, direction, axis = ticks.top(), bounds.top(), 1, 1
        a, b = self.mapToDevice(span[0]), self.mapToDevice(span[1])
        if a is None or b is None:
            return None
        length = math.hypot(b.x() - a.x(), b.y() - a.y())
        if length == 0:
            return None
        return span, start, stop, direction, axis, length

    def _scale_offset(self, axis: int) -> tuple[float, float]:
        bounds = self.mapRectFromParent(self.geometry())
        dif = self.range[1] - self.range[0]
        if dif == 0:
            return 1.0, 0.0
        if axis == 0:
            scale = -bounds.height() / dif
            return scale, self.range[0] * scale - bounds.height()
        scale = bounds.width() / dif
        return scale, self.range[0] * scale

    def _tick_specs(self, levels: list, axis: int, tick_start: float, tick_stop: float, tick_dir: int,
                    length: float) -> tuple[list, list]:
        """The tick lines (pen, end, end) per level and each tick's position (None off the axis)."""
        scale, offset = self._scale_offset(axis)
        ends = [x * scale - offset for x in self.range]
        lo, hi = min(ends), max(ends)
        specs: list = []
        positions: list[list[float | None]] = []
        base = self.tickPen()
        for i, (_spacing, values) in enumerate(levels):
            reach = tick_stop
            if self.grid is False:
                reach += self.style["tickLength"] / ((i * 0.5) + 1.0) * tick_dir
            alpha = 255 / (i + 1)
            if self.grid is not False:
                alpha *= self.grid / 255.0 * min(max(0.05 * length / (len(values) + 1), 0.0), 1.0)
            pen = base
            if base.brush().style() == Qt.BrushStyle.SolidPattern:
                pen = QPen(base)
                c = QColor(pen.color())
                c.setAlpha(int(alpha))
                pen.setColor(c)
            level: list[float | None] = []
            for v in values:
                x = v * scale - offset
                if x < lo or x > hi:
                    level.append(None)
                    continue
                level.append(x)
                if axis == 0:
                    specs.append((pen, QPointF(tick_start, x), QPointF(reach, x)))
                else:
                    specs.append((pen, QPointF(x, tick_start), QPointF(x, reach)))
            positions.append(level)
        return specs, positions

    def _text_rect(self, p: QPainter, text: str) -> QRectF:
        """What `p.boundingRect` gives for `text` centred in a 100 px box, 80 % high (as
        pyqtgraph measures a label), once per text and font."""
        key = (self._font_key, text)
        r = self._text_rects.get(key)
        if r is None:
            if len(self._text_rects) >= TEXT_MEMO_MAX:
                self._text_rects.clear()
            r = p.boundingRect(QRectF(0, 0, 100, 100), Qt.AlignmentFlag.AlignCenter, text)
            r.setHeight(r.height() * 0.8)
            self._text_rects[key] = r
        return r

    def _text_specs(self, p: QPainter, levels: list, positions: list, axis: int, tick_stop: float,
                    length: float) -> list:
        """The labels (rect, flags, text): levels from the top while the axis is not crowded
        (pyqtgraph's `textFillLimits`), each inside the axis's bounding rect."""
        s = self.style
        text_offset = s["tickTextOffset"][axis]
        gap = max(0, s["tickLength"]) + text_offset
        flags = _ALIGN[self.orientation] | Qt.TextFlag.TextDontClip
        br = super().boundingRect()  # pyqtgraph's, with the grid's view: the same labels kept
        self._font_key = p.font().key()
        sizes: list[QRectF] = []
        specs: list = []
        last_size2 = 0
        for i in range(min(len(levels), s["maxTextLevel"] + 1)):
            spacing, values = levels[i]
            strings = self.tickStrings(values, self.autoSIPrefixScale * self.scale, spacing)
            if len(strings) == 0:
                continue
            rects: list[QRectF | None] = []
            for j, text in enumerate(strings):
                if positions[i][j] is None:
                    rects.append(None)
                else:
                    rects.append(self._text_rect(p, text))
                    sizes.append(rects[-1])
            if sizes:
                along = [r.height() for r in sizes] if axis == 0 else [r.width() for r in sizes]
                across = [r.width() for r in sizes] if axis == 0 else [r.height() for r in sizes]
                size, size2 = float(np.sum(along)), float(np.max(across))
            else:
                size = size2 = 0
            if i > 0 and any(len(specs) >= n and size / length >= limit for n, limit in s["textFillLimits"]):
                break
            last_size2 = size2
            for j, text in enumerate(strings):
                r = rects[j]
                if r is None:
                    continue
                x, w, h = positions[i][j], r.width(), r.height()
                o = self.orientation
                if o == "left":
                    rect = QRectF(tick_stop - gap - w, x - h / 2, w, h)
                elif o == "right":
                    rect = QRectF(tick_stop + gap, x - h / 2, w, h)
                elif o == "top":
                    rect = QRectF(x - w / 2, tick_stop - gap - h, w, h)
                else:
                    rect = QRectF(x - w / 2, tick_stop + gap, w, h)
                if br & rect != rect:
                    continue
                specs.append((rect, flags, text))
        self._updateMaxTextSize(last_size2)
        return specs

    # -- drawing ----------------------------------------------------------------------------------
    def layout(self):  # noqa: ANN201
        """The draw specs for the axis's current range and size, None when there is nothing to
        draw. Laid out once per change, the texts measured on a picture's painter as pyqtgraph
        measures them (the same sizes, so the same labels and the same axis width)."""
        if self._specs is None:
            with self._picture_painter(QPicture()) as p:
                self._specs = self.generateDrawSpecs(p) or ()
        return self._specs or None

    @contextlib.contextmanager
    def _picture_painter(self, picture: QPicture) -> Iterator[QPainter]:
        """A painter on `picture` with the axis's tick font, as pyqtgraph paints an axis."""
        p = QPainter(picture)
        try:
            if self.style["tickFont"] is not None:
                p.setFont(self.style["tickFont"])
            yield p
        finally:
            p.end()

    def paint(self, p: QPainter, *args: object) -> None:
        """pyqtgraph's picture of the specs, played onto `p`, without the grid lines when
        `grid_layer` draws them."""
        if not self._fast():
            super().paint(p, *args)
            return
        if self.picture is None:
            picture = QPicture()
            with self._picture_painter(picture) as painter:
                specs = self.layout()
                if specs is not None:
                    axis, ticks, texts = specs
                    self.drawPicture(painter, axis, [] if self._grid_elsewhere() else ticks, texts)
            self.picture = picture
        self.picture.play(p)

    def drawPicture(self, p: QPainter, axisSpec, tickSpecs, textSpecs) -> None:  # noqa: N802, N803, ANN001
        """pyqtgraph's drawing of the specs, the ticks of one pen in one `drawLines` call."""
        p.setRenderHint(QPainter.RenderHint.Antialiasing, False)
        p.setRenderHint(QPainter.RenderHint.TextAntialiasing, True)
        pen, a, b = axisSpec
        p.setPen(pen)
        p.drawLine(a, b)
        draw_ticks(p, tickSpecs)
        if self.style["tickFont"] is not None:
            p.setFont(self.style["tickFont"])
        p.setPen(self.textPen())
        p.setClipRect(super().boundingRect().toAlignedRect())
        for rect, flags, text in textSpecs:
            p.drawText(rect, int(flags), text)


def draw_ticks(p: QPainter, specs: list) -> None:
    """Tick specs (pen, end, end) drawn in order, the lines of one pen in one `drawLines` call."""
    run: list[QLineF] = []
    run_pen = None
    for pen, a, b in specs:
        if pen is not run_pen:
            if run:
                p.drawLines(run)
            p.setPen(pen)
            run, run_pen = [], pen
        run.append(QLineF(a, b))
    if run:
        p.drawLines(run)


class GridLayer(pg.GraphicsObject):
    """The grid lines of the canvas's axes, drawn inside the view box, over the map as the axes
    drew them (pyqtgraph's axes paint the grid themselves, over the whole plot: each axis then
    caches a viewport-sized pixmap, filled and blitted again every frame of a pan or zoom).

    The lines are the axes' own tick specs (`MapAxis.layout`), drawn with the axis's transform:
    the same lines, pens and alphas. Not cached: ~100 aliased one-pixel lines cost less to draw
    (also under a moving vehicle) than a pixmap the size of the view costs to fill and blit.
    """

    def __init__(self, axes: list[MapAxis]) -> None:
        super().__init__()
        self._axes = [a for a in axes if isinstance(a, MapAxis)]  # another axis draws its own grid
        self._rect = QRectF()
        for axis in self._axes:
            axis.grid_layer = self
            axis.prepareGeometryChange()  # its bounding rect no longer covers the view

    def boundingRect(self) -> QRectF:  # noqa: N802 - Qt override
        return self._rect

    def viewTransformChanged(self) -> None:  # noqa: N802 - pyqtgraph hook
        super().viewTransformChanged()
        vb = self.getViewBox()
        rect = QRectF() if vb is None else vb.viewRect()
        if rect != self._rect:
            self.prepareGeometryChange()
            self._rect = rect
        self.update()

    def paint(self, p: QPainter, *args: object) -> None:
        base = p.transform()
        for axis in self._axes:
            if not axis.isVisible() or not axis._grid_elsewhere():
                continue
            specs = axis.layout()
            if specs is None:
                continue
            to_axis, ok = axis.itemTransform(self)
            if not ok:
                continue
            p.save()
            p.setTransform(to_axis * base)
            p.setRenderHint(QPainter.RenderHint.Antialiasing, False)
            draw_ticks(p, specs[1])
            p.restore()


__all__ = ["GridLayer", "MapAxis", "draw_ticks"]
