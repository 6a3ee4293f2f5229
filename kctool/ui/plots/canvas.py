"""The plot area: time plots of the series, stacked (one plot each, shared time axis) or in
one plot with an own y axis per series; enum fields as step lanes labelled by their choices.

`redraw(now, window_s)` draws the samples within ``[now - window_s, now]`` with the time axis in
seconds relative to `now` (0 = newest). The cursor (mouse over a plot) shows every series' value
at that time (`readout`).
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, Signal

from kctool.live.series import Series
from kctool.ui import i18n

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")


def step_arrays(t: np.ndarray, v: np.ndarray, until: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A value holds until the next sample (and the last until `until`)."""
    if t.size == 0:
        return t, v
    xs = np.repeat(t, 2)[1:]
    ys = np.repeat(v, 2)[:-1]
    if until is not None and until > t[-1]:
        xs = np.append(xs, until)
        ys = np.append(ys, v[-1])
    return xs, ys


def value_at(s: Series, t: float) -> float | None:
    """The newest sample of `s` at or before `t`."""
    ts, vs = s.ring.arrays()
    i = int(np.searchsorted(ts, t, side="right")) - 1
    return None if i < 0 else float(vs[i])


class _Track:
    """One series drawn: its curve, its view box and (enum) its tick labels."""

    def __init__(self, series: Series, colour: str, plot: pg.PlotItem, view: pg.ViewBox, axis: pg.AxisItem):
        self.series = series
        self.plot = plot
        self.view = view
        self.axis = axis
        self.enum = series.ref.is_enum
        self._shown_codes: tuple | None = None
        self._seen: tuple = ()
        self._visible: np.ndarray | None = None
        self.autoscale = True
        pen = pg.mkPen(colour, width=2 if self.enum else 1.5)
        self.curve = pg.PlotDataItem(pen=pen, name=series.ref.label(i18n.lang()))
        if not self.enum:
            self.curve.setClipToView(True)
            self.curve.setDownsampling(auto=True, method="peak")
        view.addItem(self.curve)
        axis.setPen(pg.mkPen(colour))
        axis.setTextPen(pg.mkPen(colour))
        self.label()
        if self.enum:
            view.setMouseEnabled(y=False)

    def label(self) -> None:
        """Enum lanes get their choices as tick labels; names and units are in the dock's series
        list, in the axis' colour (a rotated axis title is unreadable in a short plot)."""
        if self.enum:
            self._shown_codes = None  # labels again in the new language
            self._lane_codes(tuple(self._seen))

    def _lane_codes(self, seen: tuple) -> None:
        """Label (and fit) the lane to the states the window shows: all of a long table in a
        short lane would be unreadable. With nothing seen yet, every declared state."""
        if seen == self._shown_codes:
            return
        self._shown_codes = seen
        lang = i18n.lang()
        choices = self.series.ref.meta.choices
        shown = [c for c in choices if c.code in seen] if seen else list(choices)
        codes = [c.code for c in shown] + [int(v) for v in seen if self.series.ref.meta.choice(int(v)) is None]
        self.axis.setTicks([[(c.code, c.label(lang)) for c in shown]
                            + [(v, str(v)) for v in codes[len(shown):]]])
        if codes:
            self.view.setYRange(min(codes) - 0.5, max(codes) + 0.5, padding=0.05)

    def draw(self, now: float, window_s: float) -> None:
        t, v = self.series.ring.window(now - window_s, now)
        if self.enum:
            before = value_at(self.series, now - window_s)
            if before is not None and (t.size == 0 or t[0] > now - window_s):
                t = np.concatenate(([now - window_s], t))
                v = np.concatenate(([before], v))
            x, y = step_arrays(t - now, v, until=0.0)
            self._seen = tuple(sorted({int(c) for c in np.unique(v).tolist()})) if v.size else ()
            self._lane_codes(self._seen)
        else:
            x, y = t - now, v
        self.curve.setData(x, y)
        self._visible = y
        if self.autoscale and not self.enum:
            self.fit_y()

    def fit_y(self, force: bool = False) -> None:
        """Autoscale with hysteresis: the y range changes when the visible values leave it or
        fill less than half of it, not on every sample (each change re-renders the axis)."""
        y = self._visible
        if y is None or y.size == 0:
            return
        lo, hi = float(np.nanmin(y)), float(np.nanmax(y))
        if not (np.isfinite(lo) and np.isfinite(hi)):
            return
        span = hi - lo
        pad = span * 0.1 if span > 0 else max(abs(hi) * 0.01, 1e-3)
        cur_lo, cur_hi = self.view.viewRange()[1]
        if force or lo < cur_lo or hi > cur_hi or (span + 2 * pad) < 0.5 * (cur_hi - cur_lo):
            self.view.setYRange(lo - pad, hi + pad, padding=0)


class PlotCanvas(pg.GraphicsLayoutWidget):
    """Signals:
        readout(str): the values under the cursor, one line ("" when the cursor left)."""

    readout = Signal(str)

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setObjectName("plotCanvas")
        self.setBackground("w")
        self.tracks: list[_Track] = []
        self.plots: list[pg.PlotItem] = []
        self.layout_mode = "stacked"
        self.autoscale = True
        self._now = 0.0
        self._window = 60.0
        self._cursors: list[pg.InfiniteLine] = []
        self._proxy = pg.SignalProxy(self.scene().sigMouseMoved, rateLimit=30, slot=self._on_mouse_moved)
        self.cursor_time: float | None = None

    # building ---------------------------------------------------------------------------------
    def set_series(self, series: list[Series], layout_mode: str) -> None:
        self.clear()
        self.tracks, self.plots, self._cursors = [], [], []
        self.layout_mode = layout_mode
        if not series:
            return
        if layout_mode == "axes":
            self._build_axes(series)
        else:
            self._build_stacked(series)
        for plot in self.plots:
            line = pg.InfiniteLine(angle=90, movable=False, pen=pg.mkPen("#888", style=pg.QtCore.Qt.PenStyle.DashLine))
            line.hide()
            plot.addItem(line, ignoreBounds=True)
            self._cursors.append(line)
        self.set_autoscale(self.autoscale)
        self.retranslate()

    def _new_plot(self, row: int) -> pg.PlotItem:
        plot = self.addPlot(row=row, col=0)
        plot.showGrid(x=True, y=True, alpha=0.2)
        plot.setMenuEnabled(False)
        if self.plots:
            plot.setXLink(self.plots[0])
        self.plots.append(plot)
        return plot

    def _build_stacked(self, series: list[Series]) -> None:
        for i, s in enumerate(series):
            plot = self._new_plot(i)
            self.tracks.append(_Track(s, PALETTE[i % len(PALETTE)], plot, plot.getViewBox(), plot.getAxis("left")))
            plot.getAxis("left").setWidth(110 if s.ref.is_enum else 60)
            if s.ref.is_enum:
                plot.setMaximumHeight(150)
            if i < len(series) - 1:
                plot.hideAxis("bottom")  # one time axis, under the last plot (each costs a redraw a frame)
        for i in range(len(series)):
            self.ci.layout.setRowStretchFactor(i, 1 if series[i].ref.is_enum else 2)

    def _build_axes(self, series: list[Series]) -> None:
        plot = self._new_plot(0)
        main = plot.getViewBox()
        self.tracks.append(_Track(series[0], PALETTE[0], plot, main, plot.getAxis("left")))
        for i, s in enumerate(series[1:], start=1):
            view = pg.ViewBox()
            axis = pg.AxisItem("right")
            plot.layout.addItem(axis, 2, 2 + i)
            plot.scene().addItem(view)
            axis.linkToView(view)
            view.setXLink(main)
            self.tracks.append(_Track(s, PALETTE[i % len(PALETTE)], plot, view, axis))
        main.sigResized.connect(self._sync_views)
        self._sync_views()

    def _sync_views(self) -> None:
        if not self.plots:
            return
        main = self.plots[0].getViewBox()
        for tr in self.tracks[1:]:
            tr.view.setGeometry(main.sceneBoundingRect())
            tr.view.linkedViewChanged(main, tr.view.XAxis)

    # drawing ----------------------------------------------------------------------------------
    def set_autoscale(self, on: bool) -> None:
        self.autoscale = bool(on)
        for tr in self.tracks:
            if tr.enum:
                continue
            tr.view.disableAutoRange(axis=pg.ViewBox.YAxis)  # ours: `_Track.fit_y`
            tr.autoscale = self.autoscale
            if on:
                tr.fit_y(force=True)

    def redraw(self, now: float, window_s: float, follow: bool = True) -> None:
        self._now, self._window = now, window_s
        for tr in self.tracks:
            tr.draw(now, window_s)
        if follow and self.plots:
            self.plots[0].setXRange(-window_s, 0, padding=0)

    def visible_range(self) -> tuple[float, float]:
        """The shown time range as monotonic seconds (what "export visible window" writes)."""
        if not self.plots:
            return self._now - self._window, self._now
        x0, x1 = self.plots[0].getViewBox().viewRange()[0]
        return self._now + x0, self._now + x1

    def retranslate(self, *_args) -> None:
        for tr in self.tracks:
            tr.label()
        if self.plots:  # no axis title (a row of height a short dock cannot spare): a tooltip
            self.setToolTip(self.tr("time (s, 0 = newest)"))

    # cursor -----------------------------------------------------------------------------------
    def _on_mouse_moved(self, event) -> None:
        pos: QPointF = event[0]
        for plot in self.plots:
            if plot.sceneBoundingRect().contains(pos):
                x = plot.getViewBox().mapSceneToView(pos).x()
                self.show_cursor(x)
                return
        self.show_cursor(None)

    def show_cursor(self, x: float | None) -> None:
        """Put the cursor at relative time `x` (None: hide) and emit the readout."""
        for line in self._cursors:
            line.setVisible(x is not None)
            if x is not None:
                line.setPos(x)
        if x is None:
            self.cursor_time = None
            self.readout.emit("")
            return
        self.cursor_time = self._now + x
        lang = i18n.lang()
        parts = [f"t = {x:+.2f} s"]
        for tr in self.tracks:
            v = value_at(tr.series, self._now + x)
            if v is None:
                text = "—"
            elif tr.enum:
                c = tr.series.ref.meta.choice(int(v))
                text = f"{int(v)} ({c.label(lang) if c else '?'})"
            else:
                text = f"{v:.6g}" + (f" {tr.series.ref.unit()}" if tr.series.ref.unit() else "")
            parts.append(f"{tr.series.ref.label(lang)}: {text}")
        self.readout.emit(" · ".join(parts))
