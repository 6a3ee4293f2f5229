"""Workspaces (issue 13 §4, 16 §2): Commands, Drive, Tasks, Traffic, Checklists one click or Ctrl+1…5 away, each
with its own saved dock layout, one connection and STOP; Reset layout shows every dock of the
workspace; at 1280×720 nothing essential is below the fold."""

from __future__ import annotations

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QWidget

from kctool.ui.workspaces import WORKSPACES


@pytest.fixture
def app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    window.resize(1280, 720)
    qtbot.wait(50)
    yield window, controller, make
    cleanup()


def on_screen(window, w: QWidget) -> bool:
    """Visible and inside the window, not below the fold of a scroll area."""
    if not w.isVisible():
        return False
    top_left = w.mapTo(window, QPoint(0, 0))
    r = window.rect()
    if not (r.contains(top_left) and r.contains(top_left + QPoint(w.width() - 1, w.height() - 1))):
        return False
    p = w.parentWidget()
    while p is not None and p is not window:  # clipped by a scroll area's viewport?
        if p.objectName() == "qt_scrollarea_viewport":
            pos = w.mapTo(p, QPoint(0, 0))
            if pos.y() < 0 or pos.y() + w.height() > p.height() or pos.x() < 0 or pos.x() + w.width() > p.width():
                return False
        p = p.parentWidget()
    return True


def visible_docks(window) -> set[str]:
    return {k for k, d in window.docks.items() if d.isVisible()}


def test_ctrl_1_to_5_switch_and_each_keeps_its_own_layout(qtbot, app):
    window, controller, _make = app
    for i, name in enumerate(WORKSPACES, start=1):
        qtbot.keyClick(window, Qt.Key(Qt.Key.Key_0 + i), Qt.KeyboardModifier.ControlModifier)
        assert window.workspaces.current == name
        assert window.workspaces.tabs.currentIndex() == i - 1
        assert window.stop_button.isVisible() and controller.bar.isVisible()  # shared STOP, connection
        if name == "traffic":
            assert visible_docks(window) == {"traffic_log"}
    assert window.workspaces.current == "checklists"  # Ctrl+5: a run beside the form and the map
    assert {"checklists", "map"} <= visible_docks(window) and window.workbench.isVisible()
    window.workspaces.switch("drive")
    assert {"map", "events"} <= visible_docks(window) and window.workbench.isVisible()
    window.docks["events"].hide()  # the engineer's own change to Drive …
    window.workspaces.switch("tasks")
    assert {"tasks", "map"} <= visible_docks(window) and not window.workbench.isVisible()
    window.workspaces.switch("drive")  # … is still there when Drive comes back
    assert "events" not in visible_docks(window) and "map" in visible_docks(window)


def test_reset_layout_shows_every_dock_of_the_workspace(qtbot, app):
    window, _controller, _make = app
    for name in WORKSPACES:
        window.workspaces.switch(name)
        for d in window.docks.values():
            d.hide()
        window.reset_layout()
        members = set(window.workspaces.members(name))
        assert members and members <= visible_docks(window), (name, members, visible_docks(window))
        for key in members:  # shown, or the tab in front of its group
            dock = window.docks[key]
            assert dock.isVisible()
        assert window.size().width() == 1280


def test_workspace_layout_survives_a_restart(qtbot, app, settings):
    window, _controller, make = app
    window.workspaces.switch("traffic")
    window.close()
    window2, _c2 = make(settings_=settings)
    assert window2.workspaces.current == "traffic" and visible_docks(window2) == {"traffic_log"}


def test_docks_added_by_other_parts_join_a_workspace(qtbot, app):
    window, _controller, _make = app
    from PySide6.QtWidgets import QLabel

    window.workspaces.switch("commands")
    window.add_dock("something_new", "New", QLabel("x"), Qt.DockWidgetArea.BottomDockWidgetArea)
    assert "something_new" in window.workspaces.members("commands")
    window.reset_layout()
    assert "something_new" in visible_docks(window)


def test_nothing_essential_below_the_fold_at_1280x720(qtbot, app):
    window, controller, _make = app
    window.workspaces.switch("tasks")
    window.reset_layout()
    qtbot.wait(50)
    qr = docks_of(controller).tasks.qr
    lst = qr.segment_list
    for w in (lst.store_button, lst.update_button, lst.delete_button, lst.up_button, lst.down_button,
              lst.duplicate_button, qr.send_button, qr.progress):
        assert on_screen(window, w), w.text() if hasattr(w, "text") else w
    window.workspaces.switch("commands")
    window.reset_layout()
    window.select_command(0x17)
    qtbot.wait(50)
    wb = window.workbench
    assert on_screen(window, wb.send_button)
    hexview = wb.hex_panel.hex
    assert hexview.horizontalScrollBar().maximum() <= hexview.fontMetrics().horizontalAdvance("0") * 14  # 16 columns
    tree = wb.reply_panel.tree
    row_h = tree.fontMetrics().height() + 2
    assert tree.viewport().height() >= 15 * row_h, tree.viewport().height()


def test_reply_values_elide_in_the_middle_and_copy_whole(qtbot, app):
    window, controller, _make = app
    ex = controller.send(0x17)
    panel = window.workbench.reply_panel
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == 0x17, timeout=3000)
    assert panel.tree.textElideMode() == Qt.TextElideMode.ElideMiddle
    item = panel.find_item("body.x") or panel.tree.topLevelItem(1)
    assert item.toolTip(1) == item.text(1)  # the full value in the tooltip
    from PySide6.QtWidgets import QApplication

    assert panel.copy_value(item) == item.text(1) == QApplication.clipboard().text()


def test_the_connection_status_text_is_never_cut(qtbot, app):
    window, controller, _make = app
    from kctool.ui.connection import AMBER

    bar = controller.bar
    for short in ("exec 0x80", "no reply", "nothing to stop", "3 tries"):
        bar.set_status(AMBER, "why", short)
        qtbot.wait(10)
        label = bar.status_text
        assert label.isVisible() and label.width() >= label.fontMetrics().horizontalAdvance(short), short
