"""The canvas's axes lay out cheaper but draw what pyqtgraph's draw: the same draw specs (tick
lines, pens, label rects and texts), and the same picture, the grid drawn inside the view box by
`GridLayer` instead of over it by the axes."""

from __future__ import annotations

import types

import numpy as np
import pyqtgraph as pg
import pytest
from mapcanvas_helpers import WAREHOUSE
from PySide6.QtGui import QImage, QPainter, QPicture
from PySide6.QtWidgets import QApplication

from kctool.maps.demo_site import synthetic_site

RANGES = [  # (x0, x1, y0, y1): whole map, zoomed, a few metres, a fraction of a metre, negative
    (-10.3, 310.7, -4.1, 190.2), (37.21, 118.6, 22.3, 71.9), (80.13, 84.47, 60.2, 62.9),
    (33.312, 34.007, 47.71, 48.13), (-57.3, -12.9, -31.4, -3.3),
]


def _set(view, r) -> None:  # noqa: ANN001
    """Show range `r` and let the view rest (the layout settled: the axes' width follows their
    labels; the layers moved by a layout shift drawn again at their exact place)."""
    from PySide6.QtTest import QTest

    from kctool.ui.map.layers import REALIGN_MS

    view.view_box.setRange(xRange=r[:2], yRange=r[2:], padding=0)
    for _ in range(2):
        QApplication.processEvents()
        view.grab()
    QTest.qWait(REALIGN_MS + 60)
    QApplication.processEvents()


def _specs(axis, reference: bool):  # noqa: ANN001, ANN202
    """The axis's draw specs as plain values, from its own code or from pyqtgraph's."""
    pic = QPicture()
    p = QPainter(pic)
    try:
        if reference:  # pyqtgraph's layout calls self.tickValues and self.boundingRect: its own
            axis.tickValues = types.MethodType(pg.AxisItem.tickValues, axis)
            axis.boundingRect = types.MethodType(pg.AxisItem.boundingRect, axis)
            try:
                specs = pg.AxisItem.generateDrawSpecs(axis, p)
            finally:
                del axis.tickValues, axis.boundingRect
        else:
            specs = axis.generateDrawSpecs(p)
    finally:
        p.end()
    (pen, a, b), ticks, texts = specs
    line = (pen.color().rgba(), a.x(), a.y(), b.x(), b.y())
    ticks = [(q.color().rgba(), q.widthF(), u.x(), u.y(), v.x(), v.y()) for q, u, v in ticks]
    texts = [(r.x(), r.y(), r.width(), r.height(), int(f), s) for r, f, s in texts]
    return line, ticks, texts


@pytest.mark.parametrize("r", RANGES)
def test_the_axes_lay_out_what_pyqtgraph_lays_out(warehouse_view, r) -> None:  # noqa: ANN001
    view = warehouse_view
    _set(view, r)
    for name in ("left", "bottom"):
        axis = view.getPlotItem().getAxis(name)
        ours, theirs = _specs(axis, False), _specs(axis, True)
        assert theirs[1] and theirs[2], "pyqtgraph laid out no ticks or no labels: the check would be empty"
        assert ours[0] == pytest.approx(theirs[0])
        assert len(ours[1]) == len(theirs[1])
        for mine, stock in zip(ours[1], theirs[1]):
            assert mine[:2] == stock[:2] and mine[2:] == pytest.approx(stock[2:], abs=1e-9)
        assert [t[4:] for t in ours[2]] == [t[4:] for t in theirs[2]]
        assert np.allclose([t[:4] for t in ours[2]], [t[:4] for t in theirs[2]], rtol=0, atol=1e-9)


def _pixels(view) -> np.ndarray:  # noqa: ANN001
    img = view.grab().toImage().convertToFormat(QImage.Format.Format_RGB32)
    rows = np.frombuffer(img.constBits(), dtype=np.uint32, count=img.height() * img.bytesPerLine() // 4)
    return rows.reshape(img.height(), img.bytesPerLine() // 4)[:, : img.width()].copy()


def _off_edge(view, differ: np.ndarray) -> int:  # noqa: ANN001
    """How many of the differing pixels are not on the view box's edge (±1 px: its edges are
    fractional)."""
    vb = view.view_box.sceneBoundingRect()
    ys, xs = np.nonzero(differ)
    near = lambda v, edges: np.min([np.abs(v - e) for e in edges], axis=0) <= 1.0  # noqa: E731
    return int((~(near(xs, (vb.left(), vb.right() - 1)) | near(ys, (vb.top(), vb.bottom() - 1)))).sum())


def _with_pyqtgraph_axes(qtbot, theme: str):  # noqa: ANN001, ANN202
    """A canvas drawn the old way: pyqtgraph's own axes, styled as the canvas styles its axes,
    drawing the grid over the view box; the canvas's grid layer hidden."""
    from kctool.ui.map.view import MapView

    v = MapView(theme=theme)
    qtbot.addWidget(v)
    v.resize(900, 650)
    v.getPlotItem().setAxisItems({"left": pg.AxisItem("left"), "bottom": pg.AxisItem("bottom")})
    v.grid_lines.setVisible(False)
    v.set_theme(theme)  # styles the axes now in place
    v.getPlotItem().updateGrid()  # and hands them the grid (the plot's grid setting is unchanged)
    v.show()
    qtbot.waitExposed(v)
    return v


@pytest.mark.parametrize("theme", ["dark", "light"])
def test_the_canvas_looks_as_with_pyqtgraphs_axes(qtbot, theme) -> None:  # noqa: ANN001
    """Pixel for pixel, but for the view box's edge rows and columns: a grid line on the edge is
    clipped by the view box now, the axes drew it on the edge's pixel (one faint pixel a line)."""
    from kctool.ui.map.view import MapView

    site = synthetic_site(3000, 3600)
    ours = MapView(theme=theme)
    qtbot.addWidget(ours)
    ours.resize(900, 650)
    ours.show()
    qtbot.waitExposed(ours)
    old = _with_pyqtgraph_axes(qtbot, theme)
    for v in (ours, old):
        v.load_map(site)
    for r in RANGES[:4]:
        _set(ours, r)
        _set(old, r)
        a, b = _pixels(ours), _pixels(old)
        assert a.shape == b.shape
        differ = a != b
        assert differ.sum() < a.size, "the two canvases are not the same picture at all"
        off = _off_edge(ours, differ)
        assert not off, f"range {r}: {off} pixels differ inside the view box"
        grid = ours.getPlotItem().getAxis("bottom")
        assert grid.grid is not False and ours.grid_lines.isVisible()


def test_the_grid_follows_a_theme_change(qtbot, warehouse_view) -> None:  # noqa: ANN001
    view = warehouse_view
    _set(view, RANGES[1])
    before = _pixels(view)
    view.set_theme("light")
    _set(view, RANGES[1])
    old = _with_pyqtgraph_axes(qtbot, "light")
    old.load_map(WAREHOUSE)
    _set(old, RANGES[1])
    a, b = _pixels(view), _pixels(old)
    assert _off_edge(view, a != b) == 0
    assert (before != a).sum() > 0.5 * a.size  # the background changed: the check sees a theme


def test_the_axis_alone_draws_its_grid_without_a_grid_layer(qtbot) -> None:  # noqa: ANN001
    """A MapAxis on a plot of its own (no GridLayer) still draws the grid lines itself."""
    from kctool.ui.map.axes import MapAxis

    w = pg.PlotWidget(axisItems={"left": MapAxis("left"), "bottom": MapAxis("bottom")})
    qtbot.addWidget(w)
    w.resize(400, 300)
    w.showGrid(x=True, y=True, alpha=0.5)
    w.setRange(xRange=(0, 10), yRange=(0, 5), padding=0)
    w.show()
    qtbot.waitExposed(w)
    with_grid = _pixels(w)
    w.showGrid(x=False, y=False)
    QApplication.processEvents()
    assert (with_grid != _pixels(w)).sum() > 400
