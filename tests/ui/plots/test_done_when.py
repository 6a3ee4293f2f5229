"""Issue 15 "Done when", clicked through the assembled application on the built-in simulator:
Plot battery and x from a 0x17 reply, drive to a point, both series move and the task-status lane
steps; pause (recording goes on), export the visible window to CSV and read it back; a raised
simulator event appears in the events dock and the status strip with its meaning; the strip
shows the state without polling of its own."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import Qt

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from apphelpers import app_window_factory, docks_of  # noqa: E402

from kctool.live.export import read_csv  # noqa: E402
from kctool.ui.simcontrol import SimulatorDialog  # noqa: E402

NAV_BODY = {"operation": 0, "point_id": "2"}


@pytest.fixture
def demo(qtbot, settings, store):
    settings.set("simulator/time_scale", 3.0)
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make()
    cleanup()


def send(qtbot, window, code, body=None):
    window.select_command(code, body)
    wb = window.workbench
    assert wb.can_send(), wb.send_block_reason()
    qtbot.mouseClick(wb.send_button, Qt.MouseButton.LeftButton)
    panel = wb.reply_panel
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == code, timeout=3000)
    return panel


def click_plot(panel, path):
    menu = panel.plot_menu(panel.find_item(path))
    assert menu is not None, path
    action = next(a for a in menu.actions() if a.objectName() == "plotFieldAction")
    assert action.text() == "Plot this field"
    action.trigger()


def values(track):
    return track.series.ring.arrays()[1]


def test_plot_drive_pause_export_and_events(qtbot, demo, tmp_path):
    window, controller = demo
    parts = docks_of(controller).live
    plots, strip, events = parts.plots, parts.strip, parts.events
    assert window.findChild(type(plots), "plotDock") is plots
    assert window.findChild(type(strip), "statusStrip") is strip
    assert window.findChild(type(events), "eventsDock") is events
    assert not strip.poll_check.isChecked()
    window.workspaces.switch("drive")  # map (its 0xAF subscription), plots and events
    assert window.docks["map"].isVisible() and window.docks["events"].isVisible()

    panel = send(qtbot, window, 0x17)
    for path in ("body.battery", "body.x", "body.task_status"):
        click_plot(panel, path)
    assert [s.key for s in plots.series()] == ["0x17:battery", "0x17:x", "0x17:task_status"]
    assert window.docks["plots"].isVisible()
    battery, x, lane = plots.canvas.tracks
    assert lane.enum and not x.enum

    send(qtbot, window, 0x16, NAV_BODY)
    assert window.workbench.reply_panel.packet().exec_code == 0
    window.select_command(0x17)
    window.workbench.interval_spin.setValue(100)
    qtbot.mouseClick(window.workbench.repeat_check, Qt.MouseButton.LeftButton)
    assert window.workbench.repeat_check.isChecked()
    # the lane steps to "heading to the target" (2) and then to "completed" (4)
    qtbot.waitUntil(lambda: 4 in values(lane) and 2 in values(lane), timeout=30000)
    qtbot.wait(300)  # a frame or two
    statuses = values(lane)
    assert list(statuses).index(2) < list(statuses).index(4)
    assert np.ptp(values(x)) > 0.5 and np.ptp(values(battery)) > 0  # both moved
    drawn_x = x.curve.getData()[1]
    assert drawn_x is not None and np.ptp(drawn_x) > 0.5
    steps = lane.curve.getData()[1]
    assert {2.0, 4.0} <= set(steps.tolist())
    ticks = [label for _code, label in lane.axis._tickLevels[0]]  # the lane names the states it shows
    assert "heading to the target" in ticks and "completed" in ticks

    qtbot.mouseClick(plots.pause_button, Qt.MouseButton.LeftButton)
    assert plots.paused and plots.pause_button.text() == "Resume"
    frozen = x.curve.getData()[0].copy()
    recorded = len(x.series.ring)
    qtbot.waitUntil(lambda: len(x.series.ring) > recorded + 2, timeout=3000)  # recording goes on
    assert np.array_equal(x.curve.getData()[0], frozen)  # the plot stands still

    path = tmp_path / "visible.csv"
    rows_written = plots.export_csv(path)
    assert path.read_bytes()[:3] == b"\xef\xbb\xbf"
    rows = read_csv(path)
    assert rows[0][:2] == ["wall_clock", "relative_s"] and len(rows[0]) == 5
    assert "(0x17:battery)" in rows[0][2] and "(0x17:x)" in rows[0][3]
    assert len(rows) - 1 == rows_written > 10
    bats = [float(r[2]) for r in rows[1:] if r[2]]
    assert bats and all(0.0 <= b <= 1.0 for b in bats)
    assert {"2", "4"} <= {r[4] for r in rows[1:]}
    qtbot.mouseClick(window.workbench.repeat_check, Qt.MouseButton.LeftButton)
    qtbot.mouseClick(plots.pause_button, Qt.MouseButton.LeftButton)
    assert not plots.paused

    # "Plot this field" from the traffic log's detail: a pushed 0xAF's nested speed
    window.workspaces.switch("traffic")
    log = docks_of(controller).traffic_log
    log.model.flush()
    qtbot.mouseClick(log.background_check, Qt.MouseButton.LeftButton)  # the map's pushes are background
    qtbot.waitUntil(lambda: any(r.code == 0xAF for r in log.visible_rows()), timeout=3000)
    index = next(i for i, r in enumerate(log.visible_rows()) if r.code == 0xAF and r.exec_code == 0)
    log.select_row(index)
    qtbot.waitUntil(lambda: log.detail.panel is not None and log.detail.panel.state() == "reply", timeout=2000)
    click_plot(log.detail.panel, "body.running.speed")
    assert plots.series()[-1].key == "0xAF:running.speed"
    window.workspaces.switch("drive")

    # a fault raised from the GUI's simulator control: user emergency stop, level error
    dialog = SimulatorDialog(controller.simulator, window)
    qtbot.addWidget(dialog)
    dialog.event_combo.setCurrentIndex(dialog.event_combo.findData(0x2004))
    qtbot.mouseClick(dialog.raise_event_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: any(r[2] == "0x2004" for r in events.rows()), timeout=5000)
    row = next(r for r in events.rows() if r[2] == "0x2004")
    assert row[1] == "active" and row[3] == "error" and row[4] == "user emergency stop" and row[5] == "1"
    assert strip.flashing
    assert strip.labels["event"].isVisible() and "user emergency stop" in strip.labels["event"].text()
    qtbot.waitUntil(lambda: "E-STOP" in strip.labels["safety"].text(), timeout=3000)
    assert strip.labels["safety"].text().startswith("✖")  # a sign and a word, not colour alone
    qtbot.mouseClick(dialog.clear_event_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: next(r for r in events.rows() if r[2] == "0x2004")[1] != "active", timeout=5000)
    qtbot.waitUntil(lambda: "E-STOP" not in strip.labels["safety"].text(), timeout=3000)
    ev_csv = tmp_path / "events.csv"
    assert events.export_csv(ev_csv) == 1
    assert read_csv(ev_csv)[1][2:6] == ["0x2004", "error", "用户急停", "user emergency stop"]

    # the strip: state from what the session receives anyway, no polling of its own
    assert strip.polls_sent == 0
    assert strip.labels["mode"].text() == "Mode: automatic"
    assert strip.labels["battery"].text().startswith("Battery: ")
    assert "updated" in strip.age_label.text()
