"""The map helps instead of hiding (issue 13 §6): a warning when the opened map is not the one the
vehicle reports (0x17 map_name), follow vehicle, measure, full screen (F11), the vehicle label
hideable, every tool reachable in a narrow dock, labels without the id repeated as the name."""

from __future__ import annotations

import math

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QToolButton

from kctool.resources import resource_path
from kctool.ui.map.overlays import VehicleItem


@pytest.fixture
def app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    window.resize(1280, 720)
    window.workspaces.switch("drive")
    yield window, controller
    cleanup()


def extras_of(controller):
    return docks_of(controller).map.view.map_extras


def test_a_map_that_is_not_the_vehicles_is_a_warning_on_the_canvas(qtbot, app):
    window, controller = app
    ext = extras_of(controller)
    qtbot.waitUntil(lambda: ext.reported is not None, timeout=5000)  # the map's own 0x17 polls
    assert ext.reported == "demo-warehouse" and not ext.banner.isVisible()
    docks_of(controller).map.load_site(resource_path("maps", "demo-qr.xmap"))  # the engineer opens another map
    qtbot.waitUntil(ext.banner.isVisible, timeout=3000)
    assert "demo-warehouse" in ext.banner.text() and "demo-qr" in ext.banner.text()
    assert ext.banner.width() > docks_of(controller).map.view.width() // 2
    docks_of(controller).map.load_site(resource_path("maps", "demo-warehouse.xmap"))
    assert not ext.banner.isVisible()


def test_follow_vehicle_keeps_it_centred(qtbot, app):
    window, controller = app
    ext = extras_of(controller)
    view = docks_of(controller).map.view
    qtbot.waitUntil(lambda: view.vehicle_item(ext.vehicle_id) is not None, timeout=5000)
    view.view_box.translateBy(x=30, y=30)
    ext.act_follow.trigger()
    item = view.vehicle_item(ext.vehicle_id)
    def centred():
        (x0, x1), (y0, y1) = view.view_box.viewRange()
        return abs((x0 + x1) / 2 - item.x) < 0.05 and abs((y0 + y1) / 2 - item.y) < 0.05
    qtbot.waitUntil(centred, timeout=2000)


def test_measure_gives_distance_and_angle(qtbot, app):
    window, controller = app
    ext = extras_of(controller)
    ext.act_measure.trigger()
    d, a = ext.measure((0.0, 0.0), (3.0, 4.0))
    assert d == pytest.approx(5.0) and a == pytest.approx(math.atan2(4, 3))
    assert "5.000 m" in ext.measure_text.toPlainText() and "53.1°" in ext.measure_text.toPlainText()
    view = docks_of(controller).map.view
    vb = view.view_box
    for x, y in ((10.0, 10.0), (10.0, 20.0)):  # two clicks on the canvas
        pos = view.mapFromScene(vb.mapViewToScene(__import__("PySide6.QtCore", fromlist=["QPointF"]).QPointF(x, y)))
        qtbot.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=pos)
    assert ext.measured[0] == pytest.approx(10.0, abs=0.2) and math.degrees(ext.measured[1]) == pytest.approx(90, abs=2)


@pytest.mark.qt_log_ignore("does not support raise", "propagateSizeHints")
def test_full_screen_map_and_back(qtbot, app):
    window, controller = app
    ext = extras_of(controller)
    dock = window.docks["map"]
    ext.act_full.trigger()
    assert dock.isFloating() and dock.isFullScreen()
    ext.act_full.trigger()
    assert not dock.isFloating()
    assert ext.act_full.shortcut().toString() == "F11"


def test_vehicle_label_hideable(qtbot, app):
    _window, controller = app
    ext = extras_of(controller)
    ext.act_label.trigger()
    assert VehicleItem.labels_visible is False
    ext.act_label.trigger()
    assert VehicleItem.labels_visible is True


def test_every_map_tool_reachable_at_1280x720(qtbot, app):
    window, controller = app
    qtbot.wait(50)
    hidden = []
    for tb in (docks_of(controller).map.dock.panel.toolbar, extras_of(controller).toolbar):
      for a in tb.actions():
        if a.isSeparator() or not a.isVisible() or not a.text():
            continue
        w = tb.widgetForAction(a)
        if w is None or not w.isVisible() or w.geometry().right() > tb.width():
            hidden.append(a.text())
        elif not a.toolTip():
            hidden.append(a.text() + " (no tooltip)")
    assert not hidden, hidden  # nothing behind "»"


def test_point_labels_give_way_to_the_vehicle(qtbot, app):
    window, controller = app
    view = docks_of(controller).map.view
    ext = extras_of(controller)
    qtbot.waitUntil(lambda: view.vehicle_item(ext.vehicle_id) is not None, timeout=5000)
    item = view.vehicle_item(ext.vehicle_id)
    assert (item.x, item.y) in view.labels.reserved
    ext.act_follow.setChecked(False)
    view.view_box.setRange(xRange=(item.x - 10, item.x + 10), yRange=(item.y - 6, item.y + 6), padding=0)
    saved = list(view.labels.reserved)
    view.labels.reserved = []
    view.grab()
    free = view.labels.last_count
    view.labels.reserved = saved
    view.labels.update()
    view.grab()
    assert 0 < view.labels.last_count < free, (view.labels.last_count, free)  # labels near the vehicle gave way
