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


def _settle(qtbot, *, rest: bool = True) -> None:  # noqa: ANN001
    """Let the paints run; `rest`: and the view rest (a pan's moved pixmaps drawn again exactly,
    `kctool.ui.map.layers.REALIGN_MS`), else only the paints of the moment (a view in motion)."""
    from kctool.ui.map.layers import REALIGN_MS

    for _ in range(3):
        QApplication.processEvents()
    qtbot.wait(REALIGN_MS + 60 if rest else 30)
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


def _direct(view) -> np.ndarray:  # noqa: ANN001
    """The canvas drawn with every static layer's cache off (what it must look like); the caches
    are switched back on afterwards (and so made anew)."""
    from PySide6.QtWidgets import QGraphicsItem

    cached = [x for x in (view.curves, view.forbidden, view.arrows, view.labels, *view.points.values(),
                          *view.areas.values())]
    for layer in cached:
        layer.setCacheMode(QGraphicsItem.CacheMode.NoCache)
    QApplication.processEvents()
    out = _pixels(_image(view))
    for layer in cached:
        layer.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
    return out


def _off(a: np.ndarray, b: np.ndarray) -> int:
    """Pixels that differ by more than compositing rounding (see the cached-layers test)."""
    delta = np.abs(a.view(np.uint8).astype(int) - b.view(np.uint8).astype(int)).reshape(a.shape + (4,)).max(axis=2)
    return int((delta > 48).sum())


def _off_by_a_pixel(a: np.ndarray, b: np.ndarray) -> int:
    """Pixels of `a` that match no pixel of `b` within one pixel of them: `a` is `b` moved by at
    most a pixel, where this is 0. Matching allows for half of an antialiased edge (moved by half
    a pixel it spreads over two pixels: ~100 in a channel); another picture differs by ~200."""
    ca, cb = (x.view(np.uint8).astype(int).reshape(x.shape + (4,)) for x in (a, b))
    best = np.full(a.shape, 255)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            moved = np.roll(np.roll(cb, dy, axis=0), dx, axis=1)
            best = np.minimum(best, np.abs(ca - moved).max(axis=2))
    return int((best[1:-1, 1:-1] > 100).sum())


def vp_width(view) -> int:  # noqa: ANN001
    return view.viewport().width()


def test_a_follow_pan_over_the_whole_map_moves_the_cached_map(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    """The whole map in view: its layers were drawn whole, a pan only moves their pixmaps (the
    curves are not drawn again) — by whole pixels, so within a pixel of the map's new place, and
    once the view rests the layers are drawn again exactly there."""
    view = warehouse_view
    view.view_box.scaleBy((0.8, 0.8))  # the map a little larger than the view: partly outside it,
    view.view_box.translateBy(x=-5.0, y=0.0)  # its right-hand side
    _drive(view, clock, 5)
    _settle(qtbot)
    dots = view.points["LandMark"]
    assert view.curves.whole_in_cache() and dots.whole_in_cache()
    shown = view.view_box.viewRect()
    assert dots.in_view(shown) < dots.count, "every point is in view: a pan would reveal none"
    rec = PaintRecorder(view.viewport())
    _sentinels(view)
    step = (round(0.08 * vp_width(view)) + 0.5) * view.pixel_size()  # a pixel and a half over, revealing the edge
    view.view_box.translateBy(x=step, y=0.0)  # what Follow does when the vehicle moves
    _settle(qtbot, rest=False)
    vp = view.viewport()
    assert rec.area() >= 0.9 * vp.width() * vp.height()
    assert view.curves.last_level is None, "the curves were drawn again for a pan of the whole map"
    moving = _pixels(_image(view))
    _settle(qtbot)
    assert view.curves.last_level is not None, "not drawn again at the exact place once the view rested"
    resting = _pixels(_image(view))
    direct = _direct(view)
    assert _off(resting, direct) <= 20
    assert _off_by_a_pixel(moving, direct) == 0


def test_the_layers_are_cached_only_while_the_view_rests(warehouse_view, qtbot) -> None:  # noqa: ANN001
    """In a zoom every frame draws the layers anew: a cache would be filled and blitted for one
    frame. They are drawn straight to the view then, and cached again once the view rests."""
    from PySide6.QtWidgets import QGraphicsItem

    view = warehouse_view
    cached = QGraphicsItem.CacheMode.DeviceCoordinateCache
    shown = [x for x in (view.curves, view.arrows, view.labels, *view.points.values()) if x.boundingRect().isValid()]
    _settle(qtbot)
    assert shown and all(x.cacheMode() is cached for x in shown)
    view.view_box.scaleBy((0.8, 0.8))
    _settle(qtbot, rest=False)
    assert all(x.cacheMode() is QGraphicsItem.CacheMode.NoCache for x in shown)
    _sentinels(view)
    _settle(qtbot)
    assert all(x.cacheMode() is cached for x in shown)
    assert view.curves.last_level is not None, "the cache was not filled when the view came to rest"


def test_a_pan_over_a_large_map_in_dots_moves_the_cached_dots(view, qtbot) -> None:  # noqa: ANN001
    """6000 points, drawn as dots (one raster image of the layer): a pan of the whole map moves the
    cached image; within a pixel while moving, exact once the view rests."""
    from kctool.maps.demo_site import synthetic_site

    view.load_map(synthetic_site(6000, 7000))
    _settle(qtbot)
    dots = view.points["LandMark"]
    assert dots.mode == "dots" and dots.whole_in_cache()
    _sentinels(view)
    step = (round(8.0 / view.pixel_size()) + 0.5) * view.pixel_size()
    view.view_box.translateBy(x=step, y=-step)
    _settle(qtbot, rest=False)
    assert view.curves.last_level is None
    moving = _pixels(_image(view))
    _settle(qtbot)
    direct = _direct(view)
    assert _off(_pixels(_image(view)), direct) <= 20
    assert _off_by_a_pixel(moving, direct) == 0


def test_a_pan_by_whole_pixels_needs_no_redraw(warehouse_view, qtbot) -> None:  # noqa: ANN001
    """A drag moves the view by whole pixels: the moved pixmaps are exact, nothing is drawn again."""
    view = warehouse_view
    _settle(qtbot)  # the layout's last moves realigned
    _sentinels(view)
    view.view_box.translateBy(x=25 * view.pixel_size(), y=0.0)
    _settle(qtbot)
    assert view.curves.last_level is None
    assert _off(_pixels(_image(view)), _direct(view)) <= 20


def test_a_pan_zoomed_in_draws_the_map_again(warehouse_view, clock, qtbot) -> None:  # noqa: ANN001
    """Zoomed in, a layer's cache holds only the part in view: a pan draws it again."""
    view = warehouse_view
    view.view_box.scaleBy((0.15, 0.15))
    _settle(qtbot)
    assert not view.curves.whole_in_cache()
    _sentinels(view)
    view.view_box.translateBy(x=3.0, y=0.0)
    _settle(qtbot, rest=False)
    assert view.curves.last_level is not None
    moving = _pixels(_image(view))
    _settle(qtbot)  # layers small enough to be cached whole (a class with few points) were moved
    direct = _direct(view)
    assert _off(_pixels(_image(view)), direct) <= 20
    assert _off_by_a_pixel(moving, direct) == 0


def test_a_pan_after_the_map_changed_shows_the_new_map(warehouse_view, qtbot) -> None:  # noqa: ANN001
    """A map of the same extent (the view's transform unchanged by the load) with half the curves
    and half the points moved: the layers' caches of the old map must not be what a pan moves."""
    import dataclasses

    from kctool.maps import SiteMap
    view = warehouse_view
    old = view.site
    _settle(qtbot)
    before = _pixels(_image(view))
    keep = {old.points[0].id, old.points[-1].id}
    points = tuple(p if p.id in keep or i % 2 else dataclasses.replace(p, x=p.x + 0.9)
                   for i, p in enumerate(old.points))
    new = SiteMap(header=old.header, templates=old.templates, points=points, curves=old.curves[::2],
                  areas=old.areas)
    rng = view.view_box.viewRange()
    view.load_map(new)
    view.view_box.setRange(xRange=rng[0], yRange=rng[1], padding=0)
    _settle(qtbot)
    view.view_box.translateBy(x=2.0, y=0.0)
    _settle(qtbot)
    after = _pixels(_image(view))
    assert _off(after, _direct(view)) <= 20
    assert _off(after, before) > 500, "the new map looks like the old one: the check would not see a stale cache"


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


def test_a_label_at_the_maps_edge_is_not_cut_by_its_layers_cache(warehouse_view, qtbot) -> None:  # noqa: ANN001
    """Labels go right of and above their points, past the points' extent: the cached label layer
    (clipped by Qt to its bounding rect) shows them whole, as drawing them straight does."""
    from PySide6.QtWidgets import QGraphicsItem

    view = warehouse_view
    for key in ("points", "curves", "areas", "arrows", "vehicles", "trail", "route", "picks"):
        view.set_layer_visible(key, False)
    view.grid_lines.setVisible(False)
    b = view.map_bounds()
    view.view_box.setRange(xRange=(b.left() - 10, b.right() + 300), yRange=(b.top(), b.bottom()), padding=0)
    _settle(qtbot)  # zoomed out: the labels' 3 m margin is a few pixels, a label is ~30 wide
    assert view.labels.cacheMode() is QGraphicsItem.CacheMode.DeviceCoordinateCache
    cached = _pixels(_image(view))
    rightmost = max(view.labels.last_rects.values(), key=lambda r: r.right())
    points_right = view.labels.mapRectToDevice(view.labels._rect).right()  # noqa: SLF001
    assert rightmost.right() + view.view_box.sceneBoundingRect().left() > points_right, \
        "no label reaches past the points' extent: the check would see nothing"
    view.labels.setCacheMode(QGraphicsItem.CacheMode.NoCache)
    QApplication.processEvents()
    assert _off(cached, _pixels(_image(view))) == 0  # a cut label: a digit's column, ~10-30 pixels
