"""The traffic log an engineer can read (issue 13 §5): the map's polls, pushes and renewals are
tagged background and hidden unless asked for (counted in the status line); wall-clock time with
ms as an option; the detail pane takes no room while nothing is selected."""

from __future__ import annotations

import re

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import Qt

from kctool.ui.traffic.model import ROW_ROLE


@pytest.fixture
def app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    window.workspaces.switch("drive")  # the map shown: its polls and pushes run in the background
    yield window, controller
    cleanup()


def shown_rows(log):
    return [log.proxy.index(r, 0).data(ROW_ROLE) for r in range(log.proxy.rowCount())]


def test_background_traffic_is_hidden_by_default_counted_and_shown_on_request(qtbot, app):
    window, controller = app
    log = docks_of(controller).traffic_log
    assert not log.background_check.isChecked()
    qtbot.waitUntil(lambda: (log.model.flush() or True) and log.model.background >= 4, timeout=5000)
    window.select_command(0x15)
    ex = controller.send(0x15)
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    qtbot.wait(20)
    log.model.flush()
    log.proxy.finish()
    rows = shown_rows(log)
    assert rows and not any(r.background for r in rows)  # the map's 0x17/0x1D polls and 0xAF pushes hidden
    assert [r.code for r in rows] == [0x15, 0x15]  # the engineer's own exchange, nothing else
    assert re.search(r"\d+ background hidden", log.status_label.text())
    qtbot.mouseClick(log.background_check, Qt.MouseButton.LeftButton)
    log.proxy.finish()
    assert any(r.background for r in shown_rows(log))
    assert log.proxy.rowCount() == log.model.rowCount()


def test_wall_clock_timestamps_with_ms(qtbot, app):
    window, controller = app
    log = docks_of(controller).traffic_log
    log.background_check.setChecked(True)
    qtbot.waitUntil(lambda: (log.model.flush() or True) and log.model.rowCount() > 0, timeout=5000)
    log.proxy.finish()
    assert re.fullmatch(r"\d+\.\d{3}", log.proxy.index(0, 0).data())
    qtbot.mouseClick(log.clock_check, Qt.MouseButton.LeftButton)
    assert re.fullmatch(r"\d\d:\d\d:\d\d\.\d{3}", log.proxy.index(0, 0).data())
    assert log.model.headerData(0, Qt.Orientation.Horizontal) == "Clock"


def test_the_detail_pane_collapses_when_nothing_is_selected(qtbot, app):
    window, controller = app
    log = docks_of(controller).traffic_log
    log.background_check.setChecked(True)
    qtbot.waitUntil(lambda: (log.model.flush() or True) and log.proxy.rowCount() > 0, timeout=5000)
    window.workspaces.switch("traffic")
    assert not log.detail.isVisible()
    log.select_row(0)
    assert log.detail.isVisible() and log.splitter.sizes()[1] > 0
    log.view.selectionModel().clearCurrentIndex()
    assert not log.detail.isVisible()
