"""QR navigation: uploads (0xF1/F5/F6/F7), their splice errors, control and status."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from kctool import protocol as p
from kctool.protocol import actions as A
from kctool.sim import SimConfig, Simulator

_spec = importlib.util.spec_from_file_location(
    "kctool_spec_examples_sim", Path(__file__).resolve().parent.parent / "protocol" / "spec_examples.py")
spec_examples = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(spec_examples)


@pytest.fixture
def qr(qr_site, make_client):
    """A ready vehicle on the QR demo map, standing on tag 1001 (point 1)."""
    return make_client(Simulator(SimConfig(ready=True), site=qr_site))


def _row(n, first_tag=1002, speed=100):
    return [{"end_tag_id": first_tag + i, "segment_id": i + 1, "dx": 1200, "speed": speed} for i in range(n)]


def test_spec_f5_example_is_offset_mismatch(qr):
    data = spec_examples.example_bytes("6.4-request")
    pk = p.decode(qr.send_raw(data)[0])
    assert pk.exec_code == 0x84
    assert pk.header["command"] == 0xF5 and pk.body["total_segments"] == 2


def test_f5_100_segments_assembled_in_chunks(qr, qr_site):
    segs = [{"end_tag_id": 1001 + (i + 1) % 10, "segment_id": i + 1, "dx": 1200, "speed": 500} for i in range(100)]
    for off in range(0, 100, 30):
        chunk = segs[off:off + 30]
        body = qr.ok(0xF5, {"total_segments": 100, "segment_offset": off, "segments": chunk})
        assert body["total_segments"] == 100
    t = qr.sim.vehicle.task
    assert t is not None and len(t.drive.legs) == 100
    assert qr.ok(0xF2)["run_status"] == 0x0A  # loaded, not started


@pytest.mark.parametrize("packets, expected", [
    ([(5, 0, 6)], 0x83),  # more in the first packet than the total
    ([(3000, 0, 1)], 0x83),  # total over 2048
    ([(60, 0, 31)], 0x83),  # more than 30 in a packet
    ([(60, 0, 30), (60, 29, 30)], 0x84),  # overlapping offset
    ([(60, 0, 30), (61, 30, 30)], 0x84),  # total changed
    ([(40, 0, 30), (40, 30, 20)], 0x83),  # beyond the total
])
def test_f5_splice_errors(qr, packets, expected):
    codes = [qr.code(0xF5, {"total_segments": t, "segment_offset": o, "segments": _row(n)}, unchecked=True)
             for t, o, n in packets]
    assert codes[:-1] == [0] * (len(codes) - 1) and codes[-1] == expected


def test_f1_limits_and_run_through_tags(qr):
    assert qr.code(0xF1, {"segments": _row(31)}, unchecked=True) == 0x83
    qr.ok(0xF1, {"segments": _row(3)})
    assert qr.ok(0xF2)["last_tag_id"] == 1001
    qr.ok(0xF0, {"control": 3})
    seen = []
    for _ in range(40):
        qr.advance(0.25)
        st = qr.ok(0xF2)
        seen.append(st["last_tag_id"])
    assert st["run_status"] == 0x00
    assert [t for i, t in enumerate(seen) if i == 0 or t != seen[i - 1]] == [1001, 1002, 1003, 1004]
    assert qr.ok(0xF8)["run_status"] == 0


def test_f0_controls(qr):
    assert qr.code(0xF0, {"control": 1}) == 0x80  # nothing to continue
    qr.ok(0xF1, {"segments": _row(5, speed=50)})
    qr.ok(0xF0, {"control": 3})
    qr.advance(1.0)
    qr.ok(0xF0, {"control": 8})  # pause at once
    x = qr.sim.vehicle.pose.x
    qr.advance(2.0)
    assert qr.ok(0xF2)["run_status"] == 0x02 and qr.sim.vehicle.pose.x == x
    qr.ok(0xF0, {"control": 1})
    qr.advance(0.5)
    assert qr.ok(0xF2)["run_status"] == 0x01
    qr.ok(0xF0, {"control": 0})  # pause at the next tag
    qr.advance(5.0)
    st = qr.ok(0xF2)
    assert st["run_status"] == 0x02 and abs(st["dx"]) < 1e-3
    qr.ok(0xF0, {"control": 2})
    assert qr.ok(0xF2)["run_status"] == 0x0A


def test_stop_flag_waits_at_the_tag(qr):
    segs = _row(2)
    segs[0]["stop"] = 1
    qr.ok(0xF1, {"segments": segs})
    qr.ok(0xF0, {"control": 3})
    qr.advance(5.0)
    st = qr.ok(0xF2)
    assert st["waiting"] == 1 and st["waiting_tag_id"] == 1002 and st["run_status"] == 0x02
    qr.ok(0xF0, {"control": 1})
    qr.advance(5.0)
    assert qr.ok(0xF2)["last_tag_id"] == 1003


def test_start_refused_off_tag(qr):
    qr.sim.vehicle.relocate_to(qr.sim.vehicle.pose._replace(x=0.5), keep_state=True)
    qr.ok(0xF1, {"segments": _row(1)})
    assert qr.code(0xF0, {"control": 3}) == 0x80
    assert qr.ok(0xF2)["run_status"] == 0x04


def _action_seg(tag, blocking=1):
    return {"end_tag_id": tag, "segment_id": 1, "dx": 1200, "speed": 100, "action_order": 1,
            "actions": [{"turntable": 2, "blocking": blocking,
                         "action": {"action_type": A.TRAY_LIFT, "action_id": 31, "params": {"move": 1}}}]}


def test_f6_actions_and_512_byte_limit(qr):
    body = {"total_segments": 1, "segments": [_action_seg(1002)]}
    qr.ok(0xF6, body)
    qr.ok(0xF0, {"control": 3})
    qr.advance(1.5)
    assert qr.sim.vehicle.actions.states[31] == 2  # tray lifting at the tag, blocking
    qr.advance(3.0)
    assert qr.sim.vehicle.actions.states[31] == 3 and qr.ok(0xF2)["run_status"] == 0
    many = {"total_segments": 20, "segments": [_action_seg(1002 + i) for i in range(20)]}
    data = p.encode_request(0xF6, many, sequence=9, unchecked=True)
    assert len(data) - 28 > 512
    assert p.decode(qr.send_raw(data)[0]).exec_code == 0x05


def test_f7_splicing(qr):
    def f7(ts, ps, n, control=3, first=1002):
        return qr.code(0xF7, {"task_sequence": ts, "path_sequence": ps, "control": control,
                              "segments": [dict(s, end_tag_id=s["end_tag_id"]) for s in _row(n, first)]},
                       unchecked=True)

    assert f7(1, 1, 2) == 0x86  # no task opened yet
    assert f7(1, 0, 2) == 0
    assert f7(1, 2, 2, first=1004) == 0x85  # skipped path sequence 1
    assert f7(2, 1, 2, first=1004) == 0x86  # another task's sequence
    assert f7(1, 1, 2, first=1004) == 0
    st = qr.ok(0xF8)
    assert st["task_sequence"] == 1 and st["run_status"] == 1
    assert f7(1, 0, 1) == 0x80  # a new task while this one drives
    qr.advance(20.0)
    st = qr.ok(0xF8)
    assert st["run_status"] == 0 and st["last_tag_id"] == 1005 and st["path_sequence"] == 1


def test_f7_too_many_segments(qr):
    n = 0
    ps = 0
    code = 0
    while code == 0:
        code = qr.code(0xF7, {"task_sequence": 3, "path_sequence": ps, "control": 0,
                              "segments": _row(17)})
        n += 17
        ps += 1
    assert code == 0x87 and n > 1392
