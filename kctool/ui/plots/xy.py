"""XY mode: the last N positions of 0x17 or 0x15 as a trajectory, with heading arrows
(complements the map's trail)."""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg

from kctool.live.series import Series

#: arrows drawn along the shown trajectory
ARROWS = 12


def arrow_segments(x: np.ndarray, y: np.ndarray, a: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Line pairs (for ``connect="pairs"``) drawing an arrow per sample: shaft and two barbs."""
    if x.size == 0:
        return np.zeros(0), np.zeros(0)
    xs, ys = [], []
    barb = length * 0.35
    for px, py, ang in zip(x.tolist(), y.tolist(), a.tolist()):
        tx, ty = px + length * math.cos(ang), py + length * math.sin(ang)
        xs += [px, tx]
        ys += [py, ty]
        for side in (2.6, -2.6):
            xs += [tx, tx + barb * math.cos(ang + side)]
            ys += [ty, ty + barb * math.sin(ang + side)]
    return np.array(xs), np.array(ys)


class XYPlot(pg.PlotWidget):
    def __init__(self, parent=None) -> None:
        super().__init__(parent, background="w")
        self.setObjectName("xyPlot")
        self.setAspectLocked(True)
        self.showGrid(x=True, y=True, alpha=0.2)
        self.path = self.plot(pen=pg.mkPen("#1f77b4", width=1.5))
        self.arrows = self.plot(pen=pg.mkPen("#d62728", width=1.5), connect="pairs")
        self.head = self.plot(pen=None, symbol="o", symbolBrush="#d62728", symbolSize=8)
        self.sources: tuple[Series, Series, Series] | None = None
        self.samples = 200

    def set_sources(self, x: Series, y: Series, angle: Series, samples: int) -> None:
        self.sources = (x, y, angle)
        self.samples = samples
        self.setLabel("bottom", x.ref.label(), units=x.ref.unit() or None)
        self.setLabel("left", y.ref.label(), units=y.ref.unit() or None)

    def redraw(self) -> int:
        """Draw the last `samples` points; returns how many."""
        if self.sources is None:
            return 0
        xs, ys, angs = (s.ring.arrays()[1] for s in self.sources)
        n = min(xs.size, ys.size, angs.size, self.samples)
        if n == 0:
            for item in (self.path, self.arrows, self.head):
                item.setData([], [])
            return 0
        x, y, a = xs[-n:], ys[-n:], angs[-n:]
        self.path.setData(x, y)
        step = max(1, n // ARROWS)
        extent = max(float(np.ptp(x)), float(np.ptp(y)), 1.0)
        ax, ay = arrow_segments(x[::-step][::-1], y[::-step][::-1], a[::-step][::-1], extent * 0.04)
        self.arrows.setData(ax, ay)
        self.head.setData(x[-1:], y[-1:])
        return n
