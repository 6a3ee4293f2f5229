"""A vehicle moving over the map repaints only what changed: its old and new place, its label
and the newest trail segment, never the whole canvas, and the static map layers are not drawn
again (they blit from their cache) until the view or the map changes."""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QEvent, QObject, QRect
from PySide6.QtGui import QImage, QRegion
from PySide6.QtWidgets import QApplication


class PaintRecorder(QObject):
    """The regions of the paint events a widget gets."""

    def __init__(self, widget) -> None:  # noqa: ANN001
        super().__init__(widget)
        self.regions: list[QRegion] = []
        widget.installEventFilter(self)

    def eventFilter(self, obj, event) -> bool:  # noqa: N802, ANN001
        if event.type() == QEvent.Type.Paint:
            self.regions.append(QRegion(event.region()))
        return False

    def area(self) -> int:
        r = QRegion()
        for x in self.regions:
            r = r.united(x)
        return sum(rect.width() * rect.height() for rect in r)


def _settle(qtbot) -> None:  # noqa: ANN001
    for _ in range(3):
        QApplication.processEvents()
    qtbot.wait(30)
    QApplication.processEvents()


def _drive(view, clock, n: int, start: int = 0) -> None:  # noqa: ANN001
    """`n` 20 Hz poses along a slow circle in the middle of the warehouse."""
    for i in range(start, start + n):
        clock.now += 0.05
        t = i * 0.05
        view.update_vehicle("agv", 30 + 4 * math.cos(t / 6), 20 + 4 * math.sin(t / 6), t / 6 + math.pi / 2,
                            confidence=0.97, task_status=2)


def _sentinels(view) -> None:  # noqa: ANN001
    """Mark the static layers unpainted: their paint() overwrites these."""
    view.curves.last_level = None
    view.labels.last_count = -1


def test_a_pose_update_repaints_a_small_part_and_not_the_static_layers(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    view = warehouse_view
    view.fit_to_map()
    _drive(view, clock, 40)
    view.labels.update()  # thinned around the vehicle where it is now
    _settle(qtbot)
    vp = view.viewport()
    rec = PaintRecorder(vp)
    _sentinels(view)
    _drive(view, clock, 1, start=40)
    QApplication.processEvents()
    assert rec.regions, "the pose update painted nothing"
    whole = vp.width() * vp.height()
    assert rec.area() < 0.15 * whole, f"a pose update repainted {rec.area() / whole:.0%} of the canvas"
    item = view.vehicle_item("agv")
    where = view.mapFromScene(item.mapToScene(item.x, item.y))
    assert any(r.contains(where) for r in rec.regions), "the vehicle's new place was not repainted"
    assert view.curves.last_level is None, "the curves were drawn again for a pose update"
    assert view.labels.last_count == -1, "the point labels were drawn again for a pose update"


def test_zoom_and_map_changes_draw_the_static_layers_again(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    view = warehouse_view
    _drive(view, clock, 5)
    _settle(qtbot)
    _sentinels(view)
    view.view_box.scaleBy((0.8, 0.8))  # a zoom: the cached pixmaps are for the old transform
    _settle(qtbot)
    assert view.curves.last_level is not None, "the curves were not drawn for the new zoom"
    assert view.labels.last_count != -1
    _sentinels(view)
    view.curves.set_colour("#ff0000")  # a data/colour change drops the cache too
    _settle(qtbot)
    assert view.curves.last_level is not None, "the curves kept an old colour"


def test_a_follow_pan_repaints_the_map(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    view = warehouse_view
    _drive(view, clock, 5)
    _settle(qtbot)
    rec = PaintRecorder(view.viewport())
    _sentinels(view)
    view.view_box.translateBy(x=3.0, y=0.0)  # what Follow does when the vehicle moves
    _settle(qtbot)
    vp = view.viewport()
    assert rec.area() >= 0.9 * vp.width() * vp.height()
    assert view.curves.last_level is not None


def _image(view) -> QImage:  # noqa: ANN001
    return view.viewport().grab().toImage().convertToFormat(QImage.Format.Format_RGB32)


def _pixels(img: QImage) -> np.ndarray:
    """A copy of the pixels (the image's buffer does not outlive the image)."""
    rows = np.frombuffer(img.constBits(), dtype=np.uint32, count=img.height() * img.bytesPerLine() // 4)
    return rows.reshape(img.height(), img.bytesPerLine() // 4)[:, : img.width()].copy()


def test_the_vehicle_and_its_label_draw_inside_their_repainted_rect(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    """The tight rect must hold all the vehicle draws (body at any heading, text box), or a
    moving vehicle would leave smears."""
    view = warehouse_view
    view.set_layer_visible("trail", False)
    for theta in (0.0, 0.7, math.pi / 2, 2.4):
        view.update_vehicle("agv", 30, 20, theta, confidence=0.97, task_status=2,
                            label="a long vehicle name")
        _settle(qtbot)
        item = view.vehicle_item("agv")
        with_vehicle = _image(view)
        item.setVisible(False)
        _settle(qtbot)
        without = _image(view)
        item.setVisible(True)
        box = view.mapFromScene(item.sceneBoundingRect()).boundingRect().adjusted(-1, -1, 1, 1)
        ys, xs = np.nonzero(_pixels(with_vehicle) != _pixels(without))
        assert xs.size, "the vehicle drew nothing"
        changed = QRect(int(xs.min()), int(ys.min()), int(xs.max() - xs.min()) + 1, int(ys.max() - ys.min()) + 1)
        assert box.contains(changed), f"heading {theta}: drawn {changed} outside the rect {box}"
        assert changed.width() > 0.5 * box.width(), "the rect is much wider than what is drawn"


def test_the_same_route_again_repaints_nothing(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    view = warehouse_view
    ids = [p.id for p in view.site.points[:4]]
    view.update_vehicle("agv", 30, 20, 0.0)
    view.set_route("agv", ids[:2], ids[2:])
    _settle(qtbot)
    rec = PaintRecorder(view.viewport())
    route = view.vehicle_route("agv")
    before = route.remaining
    view.set_route("agv", ids[:2], ids[2:])
    QApplication.processEvents()
    assert route.remaining is before and not rec.regions
    view.set_route("agv", ids[:3], ids[3:])  # a step along it does repaint
    QApplication.processEvents()
    assert rec.regions


def test_the_cached_layers_look_as_drawn_directly(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    """The cache is a copy, not a different picture: the canvas drawn from the layers' caches
    matches the same canvas drawn with caching off (to compositing rounding)."""
    from PySide6.QtWidgets import QGraphicsItem

    view = warehouse_view
    _drive(view, clock, 10)
    _settle(qtbot)
    view.view_box.scaleBy((0.7, 0.7))  # caches made for one view, then the view zoomed and panned
    view.view_box.translateBy(x=2.5, y=-1.5)
    _settle(qtbot)
    _drive(view, clock, 10, start=10)
    _settle(qtbot)
    cached = _pixels(_image(view))
    axes = [view.getPlotItem().getAxis(name) for name in ("left", "bottom")]
    layers = [view.curves, view.forbidden, view.arrows, view.labels, *view.points.values(), *view.areas.values(),
              *axes]
    assert all(x.cacheMode() is QGraphicsItem.CacheMode.DeviceCoordinateCache for x in layers)
    for layer in layers:
        layer.setCacheMode(QGraphicsItem.CacheMode.NoCache)
    _settle(qtbot)
    direct = _pixels(_image(view))
    delta = np.abs(cached.view(np.uint8).astype(int) - direct.view(np.uint8).astype(int))
    delta = delta.reshape(cached.shape + (4,)).max(axis=2)
    # text and antialiased edges composite a little differently through a transparent pixmap
    # (measured: at most 30 in a channel); a missing, moved or other label differs by ~200
    off = int((delta > 48).sum())
    assert off <= 20, f"{off} pixels differ between cached and direct drawing (worst {delta.max()})"


def _on_screen(view) -> np.ndarray | None:  # noqa: ANN001
    """What the window shows now (its backing store), not a fresh render."""
    shot = view.screen().grabWindow(view.winId()).toImage()
    if shot.isNull() or shot.width() < view.width():
        return None
    return _pixels(shot.convertToFormat(QImage.Format.Format_RGB32))


def test_moving_leaves_no_smears(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    """After 15 s of small repaints (vehicle, label, trail) the canvas on screen is what a full
    repaint draws: nothing left behind where the vehicle or its label was."""
    import pytest

    view = warehouse_view
    for i in range(300):
        clock.now += 0.05
        t = i * 0.05
        view.update_vehicle("agv", 30 + 8 * math.cos(t / 3), 20 + 8 * math.sin(t / 3), t / 3 + 1.57,
                            confidence=0.9, task_status=2, label="vehicle label")
        QApplication.processEvents()
    incremental = _on_screen(view)
    if incremental is None:
        pytest.skip("this platform cannot grab the window's backing store")
    view.viewport().repaint()
    QApplication.processEvents()
    full = _on_screen(view)
    delta = np.abs(incremental.view(np.uint8).astype(int) - full.view(np.uint8).astype(int))
    delta = delta.reshape(incremental.shape + (4,)).max(axis=2)
    off = int((delta > 48).sum())  # the trail's fade is at most 1 s behind: a few pixels
    assert off <= 30, f"{off} pixels on screen differ from a full repaint (worst {delta.max()})"


def test_labels_give_way_again_only_once_the_vehicle_moved_a_cell(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    view = warehouse_view
    view.update_vehicle("agv", 30, 20, 0.0)
    view.labels.update()
    _settle(qtbot)
    px = view.pixel_size()
    _sentinels(view)
    view.update_vehicle("agv", 30 + 3 * px, 20, 0.0)  # 3 px: the same cells stay free
    _settle(qtbot)
    assert view.labels.last_count == -1, "the labels were drawn again for a 3 px move"
    view.update_vehicle("agv", 30 + 40 * px, 20, 0.0)  # 40 px: thinned around the new place
    _settle(qtbot)
    assert view.labels.last_count != -1, "the labels did not make room at the vehicle's new place"
    assert view.curves.last_level is None, "only the labels are drawn again, not the curves"
