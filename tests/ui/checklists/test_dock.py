"""The Checklists dock, clicked with pytest-qt, against the built-in simulator (loopback UDP)."""

from __future__ import annotations

import socket
import time

import pytest
from apphelpers import app_window_factory
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.checklists import StepState
from kctool.resources import resource_path
from kctool.session.profile import ConnectionProfile
from kctool.ui.checklists import attach_checklists

TEXT = """checklist: Dock test
vehicle: sim
steps:
  - name: Run status
    send: run_status
    expect: {battery: {gt: 0.2}}
  - name: Fork moves up
    prompt: Did the fork move up?
  - name: Position
    send: position
    save: {px: x}
"""


def checklist_window(qtbot, settings, store):
    """A main window on the built-in simulator with the checklist dock shown: (window, controller, dock)."""
    make, cleanup = app_window_factory(qtbot, settings, store, docks=False)
    window, controller = make()
    dock = attach_checklists(window, controller)
    window.docks["checklists"].show()
    yield window, controller, dock
    cleanup()


@pytest.fixture
def app(qtbot, settings, store):
    yield from checklist_window(qtbot, settings, store)


def states(dock):
    return [r.state for r in dock.run.results]


def open_checklist(dock, path, text=TEXT):
    """The checklist written to `path` and opened in the dock; whether it opened."""
    path.write_text(text, encoding="utf-8")
    return dock.open_file(path)


def run_to_prompt(qtbot, dock):
    """Run clicked; back once the run waits at its prompt."""
    qtbot.mouseClick(dock.run_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(dock.prompt.isVisible, timeout=5000)


def test_run_answers_a_prompt_and_saves_the_report(qtbot, app, tmp_path):
    window, _controller, dock = app
    assert open_checklist(dock, tmp_path / "dock.yaml")
    assert dock.tree.topLevelItemCount() == 3 and dock.tree.topLevelItem(0).text(2) == "pending"
    run_to_prompt(qtbot, dock)
    assert "Did the fork move up?" in dock.prompt_label.text()
    assert states(dock)[:2] == [StepState.PASSED, StepState.RUNNING]
    assert dock.stop_button.isEnabled() and not dock.run_button.isEnabled()
    qtbot.keyClicks(dock.comment_edit, "the fork moved up")
    qtbot.mouseClick(dock.pass_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not dock.driver.busy, timeout=5000)
    assert states(dock) == [StepState.PASSED] * 3
    assert dock.tree.topLevelItem(2).text(2) == "passed"
    assert dock.run.variables["px"] == pytest.approx(5.0)
    out = tmp_path / "report.html"
    dock.save_report(out)
    page = out.read_text(encoding="utf-8")
    assert "the fork moved up" in page and "Did the fork move up?" in page and "PASSED" in page
    assert dock.run.results[0].packets[0].sent.hex(" ")[:47] in page


def test_step_runs_one_step_and_moves_on(qtbot, app, tmp_path):
    _window, _controller, dock = app
    open_checklist(dock, tmp_path / "dock.yaml")
    qtbot.mouseClick(dock.step_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not dock.driver.busy and states(dock)[0] is StepState.PASSED, timeout=5000)
    assert states(dock)[1:] == [StepState.PENDING, StepState.PENDING]
    assert dock.selected_index() == 1
    dock.tree.setCurrentItem(dock.tree.topLevelItem(2))  # skip the prompt: Run from here
    qtbot.mouseClick(dock.from_here_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not dock.driver.busy, timeout=5000)
    assert states(dock) == [StepState.PASSED, StepState.PENDING, StepState.PASSED]


def test_a_failed_step_shows_expected_and_got(qtbot, app, tmp_path):
    _window, _controller, dock = app
    open_checklist(dock, tmp_path / "bad.yaml",
                   "checklist: bad\nsteps:\n  - send: run_status\n    expect: {battery: {gt: 1.5}}\n")
    qtbot.mouseClick(dock.run_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not dock.driver.busy, timeout=5000)
    row = dock.tree.topLevelItem(0)
    assert row.text(2) == "failed"
    assert row.text(4) == "expected battery > 1.5, got 0.9"
    assert "battery &gt; 1.5" in dock.details.toHtml() or "battery > 1.5" in dock.details.toPlainText()


def test_an_invalid_file_lists_its_problems_with_lines(app, tmp_path):
    _window, _controller, dock = app
    path = tmp_path / "typo.yaml"
    assert not open_checklist(dock, path, "checklist: t\nsteps:\n  - send: run_status\n    expct: {exec: 0}\n")
    assert f"{path}:4: step 1: unknown key 'expct'; did you mean 'expect'?" in dock.details.toPlainText()
    assert dock.tree.topLevelItemCount() == 0 and not dock.run_button.isEnabled()


def test_double_click_opens_the_command_in_the_form(qtbot, app):
    window, _controller, dock = app
    dock.open_file(resource_path("checklists", "first-drive.yaml"))
    item = dock.tree.topLevelItem(2)  # relocate to ${start_x}, ${start_y}, ${start_angle}
    dock.tree.scrollToItem(item)
    qtbot.waitUntil(lambda: not dock.tree.visualItemRect(item).isEmpty(), timeout=2000)
    rect = dock.tree.visualItemRect(item)
    qtbot.mouseClick(dock.tree.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())  # item views want a press first
    qtbot.mouseDClick(dock.tree.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    cmd, body = window.current_request()
    assert cmd.code == 0x14 and body["x"] == 5.0 and body["y"] == 0.0
    dock.open_in_form(1)
    cmd, body = window.current_request()
    assert cmd.code == 0x11 and body["mode"] == 0  # "manual", by its label


def test_the_presets_dock_appends_a_preset_step(qtbot, app, tmp_path, store):
    window, _controller, dock = app
    preset = store.create("Site A", "go to 2", p.REGISTRY.get(0x16), {"operation": 0, "point_id": "2"})
    window.presets.refresh(select=preset)
    path = tmp_path / "site.yaml"
    open_checklist(dock, path)
    window.presets.append_action.trigger()
    assert dock.tree.topLevelItemCount() == 4
    last = dock.run.results[-1].step
    assert last.kind == "preset" and last.preset == "Site A/go to 2" and last.command.code == 0x16
    assert 'preset: "Site A/go to 2"' in path.read_text(encoding="utf-8")


def test_stop_during_a_running_drive_aborts_and_sends_the_cancel(qtbot, app):
    window, controller, dock = app
    dock.open_file(resource_path("checklists", "first-drive.yaml"))
    sent = []
    controller.bridge.datagram_sent.connect(lambda ev: sent.append((time.monotonic(), p.decode(ev.data))))
    qtbot.mouseClick(dock.run_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: dock.run.results[7].state is StepState.RUNNING, timeout=15000)  # the drive
    qtbot.wait(300)
    clicked = time.monotonic()
    qtbot.mouseClick(dock.stop_button, Qt.MouseButton.LeftButton)
    assert not dock.driver.busy
    assert states(dock)[7:] == [StepState.FAILED, StepState.SKIPPED, StepState.SKIPPED]
    assert dock.run.results[7].message == "aborted: STOP"
    qtbot.waitUntil(lambda: any(pk.header["command"] == 0x16 and pk.body.get("operation") == 1
                                for _, pk in sent), timeout=2000)
    t_cancel = next(t for t, pk in sent if pk.header["command"] == 0x16 and pk.body.get("operation") == 1)
    assert t_cancel - clicked <= controller.profile.pacing_ms / 1000.0


def test_an_unarmed_motion_step_on_an_external_vehicle_is_refused_without_a_datagram(qtbot, app, tmp_path):
    window, controller, dock = app
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as listener:
        listener.bind(("127.0.0.1", 0))
        listener.setblocking(False)
        prof = ConnectionProfile.single("127.0.0.1", listener.getsockname()[1], timeout_ms=200, read_retries=0)
        controller.profiles.select(controller.profiles.add("site", "vehicle 7", prof))
        assert not controller.armed and not controller.profiles.is_simulator()
        open_checklist(dock, tmp_path / "m.yaml",
                       "checklist: m\nsteps:\n  - send: navigate\n    set: {operation: 0, point_id: '2'}\n")
        qtbot.mouseClick(dock.run_button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: not dock.driver.busy, timeout=3000)
        qtbot.wait(200)
        with pytest.raises(BlockingIOError):
            listener.recvfrom(2048)
    r = dock.run.results[0]
    assert r.state is StepState.FAILED and r.message.startswith("refused: Disarmed")


def test_the_dock_speaks_chinese(app):
    from kctool.ui import i18n

    window, _controller, dock = app
    i18n.set_language("zh")
    assert dock.run_button.text() == "运行" and dock.step_button.text() == "单步"
    assert dock.from_here_button.text() == "从此处运行" and dock.stop_button.text() == "停止"
    assert window.docks["checklists"].windowTitle() == "检查单"
    assert window.presets.append_action.text() == "追加到检查单"
    dock.open_file(resource_path("checklists", "variables-check.yaml"))
    assert dock.tree.topLevelItem(0).text(2) == "待运行"


@pytest.fixture
def fast_app(qtbot, settings, store):
    settings.set("simulator/time_scale", 10.0)  # the drive of first-drive takes ~1 s
    yield from checklist_window(qtbot, settings, store)


def test_first_drive_step_by_step_with_its_prompt_and_the_report(qtbot, fast_app, tmp_path):
    """The issue's "done when" in the GUI: the packaged first drive, Step by Step, a prompt answered,
    the report saved."""
    _window, _controller, dock = fast_app
    assert dock.open_file(resource_path("checklists", "first-drive.yaml"))
    n = dock.tree.topLevelItemCount()
    for i in range(n):
        assert dock.selected_index() == i
        qtbot.mouseClick(dock.step_button, Qt.MouseButton.LeftButton)
        if dock.run.results[i].step.kind == "prompt":
            qtbot.waitUntil(dock.prompt.isVisible, timeout=3000)
            assert "point 2" in dock.prompt_label.text()
            qtbot.keyClicks(dock.comment_edit, "on point 2, smooth")
            qtbot.mouseClick(dock.pass_button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: not dock.driver.busy, timeout=20000)
        assert dock.run.results[i].state is StepState.PASSED, dock.run.results[i].message
    out = tmp_path / "first-drive.html"
    dock.save_report(out)
    page = out.read_text(encoding="utf-8")
    assert "PASSED — 10 passed, 0 failed" in page and "on point 2, smooth" in page


def test_esc_in_the_prompt_is_stop(qtbot, app, tmp_path):
    _window, _controller, dock = app
    open_checklist(dock, tmp_path / "dock.yaml")
    run_to_prompt(qtbot, dock)
    dock.comment_edit.setFocus()
    qtbot.keyClick(dock.comment_edit, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not dock.driver.busy, timeout=2000)
    assert states(dock) == [StepState.PASSED, StepState.FAILED, StepState.SKIPPED]
    assert not dock.prompt.isVisible() and dock.run_button.isEnabled()


def test_a_run_never_goes_on_against_another_vehicle(qtbot, app, tmp_path):
    _window, controller, dock = app
    open_checklist(dock, tmp_path / "dock.yaml")
    run_to_prompt(qtbot, dock)
    prof = ConnectionProfile.single("127.0.0.1", 9, timeout_ms=200)
    controller.profiles.select(controller.profiles.add("site", "vehicle 8", prof))
    assert not dock.driver.busy and not dock.prompt.isVisible()
    assert states(dock) == [StepState.PASSED, StepState.FAILED, StepState.SKIPPED]
    assert dock.run.results[1].message == "aborted: the vehicle profile changed"


def test_the_details_pane_follows_the_language_while_the_saved_report_stays_english(qtbot, app, tmp_path):
    from kctool.ui import i18n

    _window, _controller, dock = app
    open_checklist(dock, tmp_path / "bad.yaml",
                   "checklist: bad\nsteps:\n  - send: run_status\n    expect: {battery: {gt: 1.5}}\n")
    qtbot.mouseClick(dock.run_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not dock.driver.busy, timeout=5000)
    dock.tree.setCurrentItem(dock.tree.topLevelItem(0))
    en = dock.details.toPlainText()
    assert "failed" in en and "expected" in en and "request (28 B)" in en and "get run status" in en, en
    try:
        i18n.set_language("zh")
        zh = dock.details.toPlainText()
        assert "不通过" in zh or "失败" in zh, zh
        assert "请求（28 字节）" in zh and "查询机器人运行状态" in zh and "request (28 B)" not in zh, zh
    finally:
        i18n.set_language("en")
    assert dock.details.toPlainText() == en
    from kctool.checklists.report import step_html

    assert "request (28 B)" in step_html(dock.run.results[0])  # the report's block: English


def test_the_dock_lays_itself_out_for_its_shape(qtbot, app):
    """Wide and low (a bottom dock): one row of buttons, the list beside the details; tall (a
    side dock): two rows of buttons, the list over the details."""
    from PySide6.QtWidgets import QBoxLayout

    from kctool.ui.checklists.dock import ChecklistDock

    window, controller, _docked = app
    dock = ChecklistDock(window, controller)  # a second one, alone, to resize at will
    qtbot.addWidget(dock)
    dock.show()
    for size, wide in (((1200, 220), True), ((480, 640), False), ((1100, 700), False), ((1300, 600), True)):
        dock.resize(*size)
        qtbot.waitUntil(lambda: dock.shape.wide is wide, timeout=2000)
        qtbot.wait(50)  # the layout's new direction applied
        first, second = dock.run_button.mapTo(dock, dock.run_button.rect().topLeft()), \
            dock.report_button.mapTo(dock, dock.report_button.rect().topLeft())
        if wide:
            assert dock.splitter.orientation() == Qt.Orientation.Horizontal
            assert dock.shape.top.direction() == QBoxLayout.Direction.LeftToRight
            assert abs(first.y() - second.y()) < dock.run_button.height()  # one row
        else:
            assert dock.splitter.orientation() == Qt.Orientation.Vertical
            assert second.y() >= first.y() + dock.run_button.height()  # the file buttons under the run buttons
            assert dock.details.y() > dock.tree.y()
