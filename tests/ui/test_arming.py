"""Arming is enforced in one place (the session bridge's gate, set by the controller): no GUI
sender puts a MOTION or WRITE command on the wire of a disarmed external vehicle; cancels and STOP
always go out (issue 14 §2)."""

from __future__ import annotations

import socket

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.maps import RouteError, RouteGraph
from kctool.protocol.registry import Effect
from kctool.session.profile import ConnectionProfile
from kctool.tasks import TaskKind
from kctool.ui.controller import GATED_EFFECTS, is_cancel
from kctool.ui.session_bridge import SendRefused

GATED = [c for c in p.REGISTRY if c.effect in GATED_EFFECTS]


class Listener:
    """A plain UDP socket on loopback that records every datagram and never answers."""

    def __init__(self) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.setblocking(False)
        self.port = self.sock.getsockname()[1]
        self.got: list = []

    def drain(self) -> list:
        while True:
            try:
                data, _ = self.sock.recvfrom(65536)
            except BlockingIOError:
                return self.got
            self.got.append(p.decode(data))

    def gated(self) -> list:
        """What arrived that arming should have kept back."""
        return [pk for pk in self.drain() if pk.command is not None and pk.command.effect in GATED_EFFECTS
                and not is_cancel(pk.command.code, pk.body or {})]

    def close(self) -> None:
        self.sock.close()


@pytest.fixture
def listener():
    lst = Listener()
    yield lst
    lst.close()


@pytest.fixture
def external(qtbot, settings, store, listener):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    prof = ConnectionProfile.single("127.0.0.1", listener.port, timeout_ms=200, read_retries=0, pacing_ms=50)
    controller.profiles.select(controller.profiles.add("site", "disarmed", prof))
    assert not controller.armed and not controller.profiles.is_simulator()
    yield window, controller
    cleanup()


def settle(qtbot, ms: int = 250) -> None:
    qtbot.wait(ms)


def test_every_gated_command_is_refused_by_the_bridge_itself(qtbot, external, listener):
    _window, controller = external
    for cmd in GATED:
        body = p.plan.compile_layout(cmd.request).defaults() if cmd.request is not None else {}
        if is_cancel(cmd.code, body):
            continue
        with pytest.raises(SendRefused, match="Disarmed"):
            controller.bridge.request(cmd, body)
        assert controller.send(cmd, body) is None
    settle(qtbot)
    assert listener.gated() == []


def test_window_send_ctrl_enter_repeat_and_preset_send_are_refused(qtbot, external, listener):
    window, controller = external
    wb = window.workbench
    for cmd in GATED:
        window.select_command(cmd)
        wb.send_button.setEnabled(True)  # even a button wrongly enabled cannot get past the gate
        qtbot.mouseClick(wb.send_button, Qt.MouseButton.LeftButton)
        qtbot.keyClick(wb.form, Qt.Key.Key_Return, Qt.KeyboardModifier.ControlModifier)
        wb.send_requested.emit(cmd, wb.body())  # what Repeat and a preset's load + send emit
        controller.on_window_repeat_changed(True, 50)
        controller.on_repeat_timer_timeout()
        controller.on_window_repeat_changed(False, 50)
    settle(qtbot)
    assert listener.gated() == []


def test_task_editors_send_and_start_are_refused(qtbot, external, listener):
    _window, controller = external
    qr, mag = docks_of(controller).tasks.qr, docks_of(controller).tasks.magnetic
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(3)])
    for kind in (TaskKind.QR, TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS, TaskKind.SPLICE_QR):
        qr.set_kind(kind)
        qtbot.mouseClick(qr.send_button, Qt.MouseButton.LeftButton)
        assert qr.send() is False and "Disarmed" in qr.log.toPlainText()
    qr.start_button.setEnabled(True)
    qtbot.mouseClick(qr.start_button, Qt.MouseButton.LeftButton)  # 0xF0 start
    mag.lists["landmarks"].segments.replace_all([dict(segment_id=1, length=250, speed=50)])
    mag.lists["tagmarks"].segments.replace_all([dict(segment_id=1, tag_id=11), dict(segment_id=1, tag_id=12)])
    assert not [f for f in mag.findings if f.severity.label == "error"], [str(f) for f in mag.findings]
    qtbot.mouseClick(mag.send_button, Qt.MouseButton.LeftButton)
    assert mag.send() is False and "Disarmed" in mag.log.toPlainText()
    mag.start_button.setEnabled(True)
    qtbot.mouseClick(mag.start_button, Qt.MouseButton.LeftButton)  # 0xE1 start
    for ed in (qr, mag):
        if ed.message_box is not None:
            ed.message_box.close()
    settle(qtbot)
    assert listener.gated() == []


def test_order_builder_send_extend_pause_resume_are_refused_cancel_passes(qtbot, external, listener):
    _window, controller = external
    ed = docks_of(controller).orders
    site = docks_of(controller).map.view.site
    g = RouteGraph(site)
    start = site.points[0].id
    nxt = next(pt.id for pt in site.points[1:] if _reach(g, start, pt.id))
    further = next(pt.id for pt in site.points[1:] if pt.id != nxt and _reach(g, nxt, pt.id))
    ed.point_edit.setText(f"{start}, {nxt}")
    ed.add_button.click()
    qtbot.mouseClick(ed.send_button, Qt.MouseButton.LeftButton)
    assert "Disarmed" in ed.result_label.text() and not ed.active  # a refused order is not active
    controller.set_armed(True)  # an order that went out, for Extend / Pause / Resume / Cancel to steer
    qtbot.mouseClick(ed.send_button, Qt.MouseButton.LeftButton)
    assert ed.active
    qtbot.waitUntil(lambda: "no reply" in ed.result_label.text(), timeout=5000)  # its retries are over
    armed_out = listener.gated()
    assert [pk.command.code for pk in armed_out] and {pk.command.code for pk in armed_out} == {0xAE}
    controller.set_armed(False)
    ed.point_edit.setText(str(further))
    ed.add_button.click()
    for b in (ed.send_button, ed.extend_button, ed.pause_button, ed.resume_button):
        b.setEnabled(True)
        ed.result_label.setText("")
        qtbot.mouseClick(b, Qt.MouseButton.LeftButton)
        assert "Disarmed" in ed.result_label.text(), b.text()
    settle(qtbot)
    assert listener.gated() == armed_out  # (the listener keeps all it got)
    ed.cancel_button.setEnabled(True)
    qtbot.mouseClick(ed.cancel_button, Qt.MouseButton.LeftButton)  # a cancel is never gated
    qtbot.waitUntil(lambda: any(pk.command.code == 0xB2 for pk in listener.drain() if pk.command), timeout=2000)


def test_stop_goes_out_disarmed(qtbot, external, listener):
    window, _controller = external
    qtbot.mouseClick(window.stop_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: {0x16, 0xF0, 0xE1} <= {pk.command.code for pk in listener.drain() if pk.command},
                    timeout=2000)
    assert listener.gated() == []


def test_arming_lets_them_through(qtbot, external, listener):
    _window, controller = external
    controller.set_armed(True)
    assert controller.send(0x11, {}) is not None
    qtbot.waitUntil(lambda: any(pk.command.code == 0x11 for pk in listener.drain() if pk.command), timeout=2000)


def test_reads_are_never_gated():
    assert all(c.effect is Effect.READ for c in p.REGISTRY if c not in GATED)


def _reach(g, a, b) -> bool:
    try:
        g.route(a, b)
        return True
    except RouteError:  # no route, or a point not on the map
        return False


def test_a_cancel_typed_in_the_form_can_be_sent_disarmed(qtbot, external, listener):
    window, _controller = external
    window.select_command(0x16, {"operation": 1})  # cancel navigation
    assert window.workbench.can_send(), window.workbench.send_block_reason()
    window.select_command(0x16, {"operation": 0, "point_id": "2"})  # start: disarmed
    assert not window.workbench.can_send() and "Disarmed" in window.workbench.send_block_reason()
