"""Navigation rules and STOP cancels, derived from the commands' declarations (kctool/protocol/navigation.py)."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.protocol import navigation as N
from kctool.protocol import types as T
from kctool.protocol.commands.dispatch import AgvState
from kctool.protocol.commands.laser import NavOperation
from kctool.protocol.commands.magnetic import MagneticControl
from kctool.protocol.commands.qr import QrControl
from kctool.protocol.registry import Command, Effect, Navigation, NavKind, Registry, ServiceGroup

cmd = p.REGISTRY.get


# The spec's rules written out (§5.4, §6.1, §7.2, §8.1/§8.5), independently of the declarations.
LASER_STARTS, LASER_ENDS = {0, 3, 4, 6}, {1, 7}
QR_STARTS, QR_ENDS, QR_TABLE = {1, 3, 4, 9, 10}, {2, 7}, {0, 1, 2, 3, 4, 6, 7, 8, 9, 10}
MAG_STARTS, MAG_ENDS = {1, 3}, {2, 7}


@pytest.mark.parametrize("op", range(8))
def test_laser_operations(op):
    expected = ("laser", "start") if op in LASER_STARTS else ("laser", "end") if op in LASER_ENDS else None
    assert N.motion_effect(0x16, {"operation": op}) == expected


@pytest.mark.parametrize("control", range(16))
def test_qr_controls_any_code_beyond_the_table_cancels(control):
    if control in QR_STARTS:
        expected = ("qr", "start")
    elif control in QR_ENDS or control not in QR_TABLE:
        expected = ("qr", "end")
    else:
        expected = None
    assert N.motion_effect(0xF0, {"control": control}) == expected


@pytest.mark.parametrize("control", range(8))
def test_magnetic_controls(control):
    expected = (("magnetic", "start") if control in MAG_STARTS else ("magnetic", "end") if control in MAG_ENDS
                else None)
    assert N.motion_effect(0xE1, {"control": control}) == expected


def test_uploads_start_and_instant_cancel_ends():
    for code in (0xF1, 0xF5, 0xF6, 0xF7):
        assert N.motion_effect(code, {}) == ("qr", "start")
    assert N.motion_effect(0xE0, {}) == ("magnetic", "start")
    assert N.motion_effect(0xAE, {"order_id": 3}) == ("order", "start")
    assert N.motion_effect(0xB2, {"action_type": 3}) == ("order", "end")
    assert N.motion_effect(0xB2, {"action_type": 1}) is None  # pause
    assert N.motion_effect(0xB2, {}) is None  # the declared default type is PAUSE
    for code in (0x17, 0x11, 0x14, 0xB1, 0x02):
        assert N.motion_effect(code, {}) is None


def test_missing_field_counts_as_its_default():
    assert N.motion_effect(0x16, {}) == ("laser", "start")  # operation 0 is what the codec sends
    assert N.motion_effect(0xF0, {}) is None  # control 0: pause at the next point


def test_is_cancel():
    assert N.is_cancel(0x16, {"operation": NavOperation.CANCEL_NOW})
    assert N.is_cancel(0xF0, {"control": 0x55})
    assert not N.is_cancel(0xF0, {"control": QrControl.START})
    assert N.is_cancel(0xE1, {"control": MagneticControl.CANCEL_AFTER_TURN})
    assert not N.is_cancel(0xAE, {})


def test_cancel_requests_come_from_the_declarations_and_encode():
    assert N.cancel_request("laser") == (0x16, {"operation": 1})
    assert N.cancel_request("qr") == (0xF0, {"control": 2})
    assert N.cancel_request("magnetic") == (0xE1, {"control": 2})
    code, body = N.cancel_request("order", order_id=7, action_id=99)
    assert code == 0xB2 and body == {"action_type": 3, "exec_mode": 0, "action_id": 99,
                                     "params": {"order_id": 7, "stop_now": 1}}
    for kind in N.navigation_kinds():
        code, body = N.cancel_request(kind, order_id=1, action_id=1)
        assert N.is_cancel(code, body), kind
        assert p.decode(p.encode_request(code, body, sequence=1)).body is not None


def test_every_motion_command_declares_its_navigation_and_reads_none():
    for c in p.REGISTRY:
        if c.navigation is not None:
            assert c.effect is Effect.MOTION, c.hex
            if c.navigation.code_field is not None:
                assert N._field_meta(c, c.navigation.code_field) is not None, c.hex
        if c.effect is Effect.READ:
            assert c.navigation is None, c.hex
    assert N.navigation_kinds() == [NavKind.LASER, NavKind.QR, NavKind.MAGNETIC, NavKind.ORDER]


def test_tracker_rules():
    t = N.MotionTracker()
    assert [c for c, _ in t.cancels()] == [0x16, 0xF0, 0xE1]  # nothing known, no order sent yet
    t.observe(cmd(0x16), {"operation": 0}, "ok")
    assert list(t.active) == ["laser"]
    t.observe(cmd(0xF5), {}, "failed")
    assert list(t.active) == ["laser"]
    t.observe(cmd(0xE0), {}, "timeout")
    assert [c for c, _ in t.cancels()] == [0xE1, 0x16]
    t.observe(cmd(0xAE), {"order_id": 7}, "ok")
    assert list(t.active) == ["order"]
    code, body = t.cancels()[0]
    assert code == 0xB2 and body["params"]["order_id"] == 7 and body["action_id"] > N.STOP_ACTION_BASE
    t.observe(cmd(0xB2), {"action_type": 3, "params": {"order_id": 8}}, "ok")  # another order
    assert list(t.active) == ["order"]
    t.observe(cmd(0xB2), {"action_type": 3, "params": {"order_id": 7}}, "ok")
    assert not t.known
    assert [c for c, _ in t.cancels()] == [0x16, 0xF0, 0xE1, 0xB2]


def test_a_new_navigation_command_needs_only_its_declaration():
    """Recipe "add a command": a temporary registry with one more navigation command (a made-up
    0x60 "lift" whose operation 1 starts and 2 cancels) — motion effects, STOP and is_cancel follow."""
    req = T.struct("LiftRequest", T.u8("operation", "操作", "operation",
                                       choices={1: ("开始", "start"), 2: ("取消", "cancel")}, default=1),
                   T.reserved(3))
    lift = Command(0x60, "lift", ServiceGroup.LASER, "升降", "lift", req, None, Effect.MOTION, "test",
                   navigation=Navigation(NavKind.LASER, "operation", starts=frozenset({1}), ends=frozenset({2}),
                                         cancel={"operation": 2}))
    reg = Registry([lift, cmd(0xAE), cmd(0xB2)])
    assert N.motion_effect(0x60, {"operation": 1}, reg) == ("laser", "start")
    assert N.is_cancel(0x60, {"operation": 2}, reg)
    t = N.MotionTracker(reg)
    assert t.cancels() == [(0x60, {"operation": 2})]
    t.observe(lift, {}, "ok")
    assert t.active == {"laser": {}}


def test_code_tables_are_enums_with_labels():
    assert p.ExecCode.CONFLICT == 0x80 and p.ExecCode.AUTH == 0xFF and p.ExecCode.OK == 0
    assert p.exec_meaning(p.ExecCode.SPLICE_OFFSET_MISMATCH) == "splice offset does not match"
    assert AgvState(1) is AgvState.RUNNING and AgvState.RUNNING.label("zh") == "运行"
    meta = T.fields_of(cmd(0xF0).request)[0].meta
    assert meta.codes == QrControl.codes()
    assert [c.code for c in p.header.Header.subcons[6].meta.choices] == [int(m) for m in p.ExecCode]


def test_limits_declared_with_the_commands():
    assert cmd(0xF1).limits.segments == 30
    assert (cmd(0xF5).limits.segments, cmd(0xF5).limits.segments_per_packet) == (2048, 30)
    assert (cmd(0xF6).limits.segments, cmd(0xF6).limits.segments_per_packet) == (2048, 20)
    assert cmd(0xF7).limits.segments == 1392 and cmd(0xF7).limits.segments_per_packet is None
    assert cmd(0xB1).limits.slots == 8
    # the declared ranges agree with the limits
    fields = {f.name: f.meta for f in T.fields_of(cmd(0xF5).request)}
    assert fields["total_segments"].range == (1, 2048) and fields["segment_count"].range == (1, 30)
    sub = T.fields_of(cmd(0xB1).request)[0]
    assert sub.subcon.capacity == 8
