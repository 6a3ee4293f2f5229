"""AppController against the in-process simulator: send, reply, timeout, Repeat, STOP, arming."""

from __future__ import annotations

import pytest
from apphelpers import app_window_factory, close_app, unused_port
from test_main_window import required_targets
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.presets import PresetStore
from kctool.protocol.registry import Command, Effect
from kctool.session.profile import ConnectionProfile
from kctool.ui.app import create_main
from kctool.ui.connection import AMBER, GOOD, IDLE, RED, SIMULATOR_KEY
from kctool.ui.controller import LASER, MAGNETIC, ORDER, QR, MotionTracker
from kctool.ui.settings import Settings

ORDER_BODY = {"order_id": 7, "task_key": 1, "navigation_mode": 0,
              "points": [{"sequence": 0, "point_id": 1}, {"sequence": 2, "point_id": 2}],
              "paths": [{"sequence": 1, "path_id": 1}]}
F5_BODY = {"total_segments": 1, "segments": [{"end_tag_id": 5, "dx": 1000}]}
NAV_BODY = {"operation": 0, "point_id": "2"}


@pytest.fixture
def make_app_window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=False)
    yield make
    cleanup()


@pytest.fixture
def demo(make_app_window):
    return make_app_window()


def sent_requests(bridge, into: list) -> None:
    """Collect (code, body) of every datagram the bridge sends."""
    bridge.datagram_sent.connect(lambda ev: into.append((p.decode(ev.data).command.code, p.decode(ev.data).body)))


def send_and_wait(qtbot, controller, code, body=None):
    ex = controller.send(code, body)
    assert ex is not None
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    return ex


def nowhere_profile(controller, **kw) -> str:
    base = ConnectionProfile.single("127.0.0.1", unused_port(), timeout_ms=kw.pop("timeout_ms", 150),
                                    read_retries=kw.pop("read_retries", 0))
    key = controller.profiles.add("lab", "nowhere", base)
    controller.profiles.select(key)
    return key


# -- the registry clicked through -------------------------------------------------------------------

@pytest.fixture(scope="module")
def shared_demo(qapp, tmp_path_factory):
    from kctool.ui import i18n

    i18n.set_language("en")
    tmp = tmp_path_factory.mktemp("registry")
    parts = create_main(Settings(path=tmp / "kctool.ini"), demo=True, store=PresetStore(tmp / "presets"))
    window, controller = parts.window, parts.controller
    window.show()
    yield window, controller
    close_app(window, controller)


@pytest.mark.parametrize("cmd", list(p.REGISTRY), ids=lambda c: f"0x{c.code:02X}-{c.key}")
def test_every_command_with_its_form_defaults_gets_a_parsed_reply(qtbot, shared_demo, cmd: Command):
    window, controller = shared_demo
    window.select_command(cmd, required_targets(cmd))
    panel = window.workbench.reply_panel
    assert window.workbench.can_send(), window.workbench.send_block_reason()
    qtbot.mouseClick(window.workbench.send_button, Qt.MouseButton.LeftButton)
    # the map's live status shares the bridge (0x1D, 0xAF …): wait for the panel, not the signal
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command is cmd, timeout=3000)
    shown = panel.packet()
    assert shown.command is cmd and shown.exec_code is not None  # exec ≠ 0 for some defaults is fine
    assert panel.tree.topLevelItemCount() >= 1
    assert f"exec 0x{shown.exec_code:02X}" in panel.banner.text()


# -- send / reply / timeout ------------------------------------------------------------------------

def test_reply_and_preview_header_follow_the_session(qtbot, demo):
    window, controller = demo
    window.select_command(0x17)
    ex = send_and_wait(qtbot, controller, 0x17)
    panel = window.workbench.reply_panel
    assert panel.state() == "reply" and panel.packet().header["sequence"] == ex.sequence
    assert window.workbench._sequence == ex.sequence + 1
    assert controller.bar.status()[0] == GOOD and "answered" in controller.bar.status()[1]


def test_other_senders_exchanges_do_not_touch_the_reply_panel(qtbot, demo):
    window, controller = demo
    mine = send_and_wait(qtbot, controller, 0x17)
    other = controller.bridge.request(0x15)
    qtbot.waitUntil(lambda: other.done, timeout=3000)
    assert window.workbench.reply_panel.packet().header["sequence"] == mine.sequence


def test_local_protocol_error_is_shown_as_not_sent(qtbot, demo):
    window, controller = demo
    assert controller.send(0x16, {"operation": 0, "point_id": "P" * 40}) is None  # 8 characters at most
    panel = window.workbench.reply_panel
    assert panel.state() == "failure" and "not sent" in panel.banner.text()


def test_timeout_is_shown_and_turns_the_light_red(qtbot, demo):
    window, controller = demo
    nowhere_profile(controller)
    assert controller.bar.status()[0] == IDLE
    window.select_command(0x17)
    with qtbot.waitSignal(controller.bridge.timed_out, timeout=3000):
        window.workbench.send()
    panel = window.workbench.reply_panel
    assert panel.state() == "timeout" and "150 ms" in panel.banner.text()
    state, why = controller.bar.status()
    assert state == RED and "no reply" in why


def test_exec_code_failure_turns_the_light_amber(qtbot, demo):
    _window, controller = demo
    ex = send_and_wait(qtbot, controller, 0xF0, {"control": 3})  # no QR task loaded: refused
    assert ex.reply.exec_code != 0
    assert controller.bar.status()[0] == AMBER and "exec 0x" in controller.bar.status()[1]


# -- Repeat ----------------------------------------------------------------------------------------

def test_repeat_resends_until_unchecked(qtbot, demo):
    window, controller = demo
    window.select_command(0x17)
    answered = []
    controller.bridge.reply_received.connect(lambda ex, *_: answered.append(ex) if ex.command.code == 0x17 else None)
    window.workbench.interval_spin.setValue(60)
    window.workbench.repeat_check.setChecked(True)
    qtbot.waitUntil(lambda: len(answered) >= 4, timeout=3000)
    window.workbench.repeat_check.setChecked(False)
    n = len(answered)
    assert not controller._repeat_timer.isActive()
    assert len({ex.sequence for ex in answered}) == n


def test_repeat_skips_ticks_while_the_previous_is_pending(qtbot, demo):
    window, controller = demo
    nowhere_profile(controller, timeout_ms=2000)
    window.select_command(0x17)
    sent = []
    sent_requests(controller.bridge, sent)
    window.workbench.interval_spin.setValue(50)
    window.workbench.repeat_check.setChecked(True)
    qtbot.waitUntil(lambda: controller.repeat_skipped >= 3, timeout=2000)
    window.workbench.repeat_check.setChecked(False)
    assert len(sent) == 1


# -- STOP ------------------------------------------------------------------------------------------

def stop_and_collect(qtbot, window, controller):
    sent = []
    sent_requests(controller.bridge, sent)
    with qtbot.waitSignal(controller.stop_finished, timeout=3000) as sig:
        qtbot.mouseClick(window.stop_button, Qt.MouseButton.LeftButton)
    return sent, sig.args[0]


def test_stop_after_0x16_sends_the_laser_cancel(qtbot, demo):
    window, controller = demo
    assert send_and_wait(qtbot, controller, 0x16, NAV_BODY).reply.exec_code == 0
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert [(c, b["operation"]) for c, b in sent] == [(0x16, 1)]
    assert exchanges[0].reply.exec_code == 0
    panel = window.workbench.reply_panel
    assert panel.state() == "note" and panel.banner.property("state") == "ok"
    assert "stopped laser navigation" in panel.banner.text()
    assert "0x16: cancelled (laser navigation)" in window.statusBar().currentMessage()
    with controller.server.locked() as sim:
        assert not sim.vehicle.task.active


def test_stop_after_0xf5_sends_the_qr_cancel(qtbot, demo):
    window, controller = demo
    assert send_and_wait(qtbot, controller, 0xF5, F5_BODY).reply.exec_code == 0
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert [(c, b["control"]) for c, b in sent] == [(0xF0, 0x02)]
    assert exchanges[0].reply is not None


def test_stop_after_an_order_cancels_it_by_id(qtbot, demo):
    window, controller = demo
    assert send_and_wait(qtbot, controller, 0xAE, ORDER_BODY).reply.exec_code == 0
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert [c for c, _ in sent] == [0xB2]
    body = sent[0][1]
    assert body["action_type"] == 0x03 and body["params"] == {"order_id": 7, "stop_now": 1}
    assert exchanges[0].reply.exec_code == 0


def test_stop_with_nothing_known_sends_every_cancel_and_asks_0xaf(qtbot, demo):
    window, controller = demo
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert sorted(c for c, _ in sent) == [0x16, 0xAF, 0xE1, 0xF0]
    assert {ex.command.code for ex in exchanges} == {0x16, 0xF0, 0xE1}
    assert all(ex.reply is not None for ex in exchanges)


def test_stop_with_nothing_running_answers_calmly_and_stays_until_the_next_action(qtbot, demo):
    window, controller = demo
    panel = window.workbench.reply_panel
    _sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert {ex.reply.exec_code for ex in exchanges} == {p.ExecCode.CONFLICT}  # nothing to cancel anywhere
    assert panel.state() == "note" and panel.banner.property("state") == "ok"  # green, not the red alarm
    assert "Nothing to stop: no navigation task was running" in panel.banner.text()
    assert "0x16: nothing to stop (no laser navigation)" in panel.banner.text()
    assert controller.bar.status()[0] == GOOD
    qtbot.wait(200)  # the map's polls and pushes go on: the outcome stays
    assert "Nothing to stop" in window.statusBar().currentMessage()
    assert panel.state() == "note"
    send_and_wait(qtbot, controller, 0x17)  # the next action replaces it
    assert panel.state() == "reply"


def test_stop_works_disarmed_and_without_a_valid_form(qtbot, demo):
    window, controller = demo
    server = controller.server
    (lh, lp), (nh, np_) = server.addresses
    base = ConnectionProfile.split_units("127.0.0.1", "127.0.0.1")
    eps = {g: (ep.__class__(nh, np_) if ep.port == 17804 else ep.__class__(lh, lp)) for g, ep in base.endpoints.items()}
    controller.profiles.select(controller.profiles.add("bench", "sim-as-vehicle", ConnectionProfile(endpoints=eps)))
    assert not controller.armed
    window.select_command(None)
    assert not window.workbench.can_send()
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    assert {0x16, 0xF0, 0xE1} <= {c for c, _ in sent}
    assert all(ex.reply is not None for ex in exchanges)


def test_motion_tracker_rules():
    cmd = p.REGISTRY.get
    t = MotionTracker()
    t.observe(cmd(0x16), NAV_BODY, "ok")
    assert list(t.active) == [LASER]
    t.observe(cmd(0xF5), F5_BODY, "failed")  # refused: the laser navigation still runs
    assert list(t.active) == [LASER]
    t.observe(cmd(0xE0), {}, "timeout")  # may have arrived
    assert [c for c, _ in t.cancels()] == [0xE1, 0x16]
    t.observe(cmd(0xAE), ORDER_BODY, "ok")
    assert list(t.active) == [ORDER] and t.cancels()[0][1]["params"]["order_id"] == 7
    t.observe(cmd(0xB2), {"action_type": 3, "params": {"order_id": 8}}, "ok")  # another order: no
    assert list(t.active) == [ORDER]
    t.observe(cmd(0xB2), {"action_type": 3, "params": {"order_id": 7}}, "ok")
    assert not t.known
    assert [c for c, _ in t.cancels()] == [0x16, 0xF0, 0xE1, 0xB2]  # the last order id is known
    t.observe(cmd(0xF0), {"control": 3}, "ok")
    assert list(t.active) == [QR]
    t.observe(cmd(0xE1), {"control": 3}, "ok")
    assert list(t.active) == [MAGNETIC]


# -- arming ----------------------------------------------------------------------------------------

def test_motion_and_write_need_arming_off_the_simulator(qtbot, demo):
    window, controller = demo
    host, port = controller.server.addresses[0]
    controller.profiles.select(controller.profiles.add("bench", "sim-as-vehicle", ConnectionProfile.single(host, port)))
    wb = window.workbench
    for code in (0x16, 0x11):  # MOTION, WRITE
        window.select_command(code)
        assert not wb.can_send() and "Disarmed" in wb.send_block_reason()
        assert wb.error_label.isVisible() and "Armed" in wb.error_label.text()
    assert controller.send(0x16, NAV_BODY) is None
    assert wb.reply_panel.state() == "failure" and "Disarmed" in wb.reply_panel.banner.text()
    window.select_command(0x17)
    assert wb.can_send()  # reads are never gated

    qtbot.mouseClick(controller.bar.arm_button, Qt.MouseButton.LeftButton)
    assert controller.armed and "ARMED" in controller.bar.arm_button.text()
    window.select_command(0x16, NAV_BODY)
    assert wb.can_send()
    with qtbot.waitSignal(controller.bridge.reply_received, timeout=3000):
        wb.send()
    assert wb.reply_panel.packet().command.code == 0x16

    controller.profiles.select(SIMULATOR_KEY)  # another profile disarms …
    assert not controller.armed
    assert not controller.bar.arm_button.isEnabled() and wb.can_send()  # … the simulator needs none
    controller.profiles.select("bench/sim-as-vehicle")
    window.select_command(0x16)
    assert not wb.can_send()


def test_changing_the_target_disarms(qtbot, demo):
    _window, controller = demo
    host, port = controller.server.addresses[0]
    key = controller.profiles.add("bench", "v", ConnectionProfile.single(host, port))
    controller.profiles.select(key)
    controller.set_armed(True)
    controller.profiles.update(key, ConnectionProfile.single(host, port, pacing_ms=200))
    assert controller.armed  # pacing is not the target
    controller.profiles.update(key, ConnectionProfile.single(host, unused_port()))
    assert not controller.armed


def test_effects_gated_are_motion_and_write():
    from kctool.ui.controller import GATED_EFFECTS

    assert GATED_EFFECTS == {Effect.MOTION, Effect.WRITE}


def test_stop_cancels_an_order_another_dispatcher_started(qtbot, demo):
    from kctool.transport.blocking import BlockingClient

    window, controller = demo
    host, port = controller.server.addresses[1]
    with BlockingClient(ConnectionProfile.single(host, port)) as dispatcher:  # not through our session
        assert dispatcher.request(0xAE, dict(ORDER_BODY, order_id=42)).reply.exec_code == 0
    assert not controller.motion.known
    sent, exchanges = stop_and_collect(qtbot, window, controller)
    codes = [c for c, _b in sent]
    assert codes[:3] == [0x16, 0xF0, 0xE1] and codes[3] == 0xAF  # the status query never between the cancels
    b2 = [b for c, b in sent if c == 0xB2]
    assert b2 and b2[0]["params"] == {"order_id": 42, "stop_now": 1}
    assert next(ex for ex in exchanges if ex.command.code == 0xB2).reply.exec_code == 0


def test_a_pending_request_cancelled_by_a_profile_change_says_so(qtbot, demo):
    window, controller = demo
    nowhere_profile(controller, timeout_ms=5000)
    controller.send(0x17)
    controller.profiles.select(SIMULATOR_KEY)
    panel = window.workbench.reply_panel
    assert panel.state() == "failure" and "profile changed" in panel.banner.text()
