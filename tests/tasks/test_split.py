"""Packet splitting: sizes and positions, each body checked by encoding it with the codec."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool import protocol as p
from kctool.tasks import Task, TaskError, split_task

settings.register_profile("tasks", max_examples=25, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])


def qr_segments(n, **extra):
    # consecutive segments differ in end tag, as a runnable task must
    return [dict(end_tag_id=(i % 2000) + 1, dx=1200, heading=(i * 900) % 3600, speed=80, **extra) for i in range(n)]


def sent(bodies, like):
    """The segments carried by `bodies`, limited to the fields given in `like` (the rest are
    defaults the list filled in)."""
    out = [seg for b in bodies for seg in b["segments"]]
    return [{k: seg[k] for k in ref} for seg, ref in zip(out, like)] if len(out) == len(like) else out


def encoded_sizes(cmd, bodies):
    return [len(p.encode_body(cmd, p.REQUEST, b)) for b in bodies]


def test_100_segments_of_0xF5_go_in_4_packets_at_offsets_0_30_60_90():
    bodies = split_task(0xF5, {"segments": qr_segments(100)})
    assert [b["segment_offset"] for b in bodies] == [0, 30, 60, 90]
    assert [len(b["segments"]) for b in bodies] == [30, 30, 30, 10]
    assert {b["total_segments"] for b in bodies} == {100}
    # what goes on the wire says the same
    decoded = [p.decode(p.encode_request(0xF5, b, sequence=i + 1)).body for i, b in enumerate(bodies)]
    assert [(d["segment_offset"], d["segment_count"]) for d in decoded] == [(0, 30), (30, 30), (60, 30), (90, 10)]
    assert all(s <= 512 for s in encoded_sizes(0xF5, bodies))


def test_2048_segments_take_69_packets_and_2049_are_refused():
    bodies = split_task(0xF5, {"segments": qr_segments(2048)})
    assert len(bodies) == 69
    assert bodies[-1]["segment_offset"] == 2040 and len(bodies[-1]["segments"]) == 8
    with pytest.raises(TaskError, match="2049 segments; the command takes at most 2048"):
        split_task(0xF5, {"segments": qr_segments(2049)})


def test_0xF1_takes_30_in_one_packet_and_refuses_31():
    (body,) = split_task(0xF1, {"segments": qr_segments(30), "angle_limit": 10})
    assert len(body["segments"]) == 30
    assert (body["angle_limit_enabled"], body["angle_limit"]) == (1, 10)  # a limit given enables it
    with pytest.raises(TaskError, match="at most 30.*0xF5"):
        split_task(0xF1, {"segments": qr_segments(31)})


def test_an_empty_task_is_refused():
    with pytest.raises(TaskError, match="no segments"):
        split_task(0xF6, {"segments": []})


def fork(height=0.5):
    return {"turntable": 2, "blocking": 1, "action": {"action_type": 0x12, "action_id": 1,
                                                      "params": {"height": height, "move": 1}}}


def test_0xF6_with_actions_fills_packets_up_to_512_bytes():
    segs = [dict(s, actions=[fork()] * (i % 5)) for i, s in enumerate(qr_segments(60))]
    bodies = split_task(0xF6, {"segments": segs})
    sizes = encoded_sizes(0xF6, bodies)
    assert all(s <= 512 for s in sizes)
    assert all(len(b["segments"]) <= 20 for b in bodies)
    # greedy: the next segment would not have fitted
    one = len(p.encode_body(0xF6, 0, {"total_segments": 1, "segments": [segs[0]]})) - \
        len(p.encode_body(0xF6, 0, {"total_segments": 1, "segments": []}, unchecked=True))
    assert one == 20  # a segment without actions: 20 bytes, measured by the codec
    for b, size in zip(bodies[:-1], sizes):
        nxt = segs[b["segment_offset"] + len(b["segments"])]
        extra = len(p.encode_body(0xF6, 0, {"total_segments": 1, "segments": [nxt]})) - \
            len(p.encode_body(0xF6, 0, {"total_segments": 1, "segments": []}, unchecked=True))
        assert size + extra > 512 or len(b["segments"]) == 20
    offsets = [b["segment_offset"] for b in bodies]
    assert offsets == [sum(len(x["segments"]) for x in bodies[:i]) for i in range(len(bodies))]


def test_0xF6_without_actions_takes_20_a_packet():
    bodies = split_task(0xF6, {"segments": qr_segments(45)})
    assert [len(b["segments"]) for b in bodies] == [20, 20, 5]
    assert [b["segment_offset"] for b in bodies] == [0, 20, 40]


def test_0xF7_packets_are_spliced_by_path_sequence():
    segs = qr_segments(100)
    bodies = split_task(0xF7, {"segments": segs, "task_sequence": 7})
    assert [b["path_sequence"] for b in bodies] == list(range(len(bodies)))
    assert {b["task_sequence"] for b in bodies} == {7}
    assert {b["control"] for b in bodies} == {0x03}  # start, repeated in every packet
    assert {b["end_tag_id"] for b in bodies} == {segs[-1]["end_tag_id"]}  # the whole task's end tag
    sizes = encoded_sizes(0xF7, bodies)
    assert all(s <= 512 for s in sizes)
    assert sizes[0] + 28 > 512  # 24-byte header + 17 × 28-byte segments = 500; an 18th would not fit
    assert sent(bodies, segs) == segs


def test_0xF7_can_continue_a_task_already_sent():
    bodies = split_task(0xF7, {"segments": qr_segments(40)}, first_path_sequence=5)
    assert [b["path_sequence"] for b in bodies] == [5, 6, 7]


def test_0xF7_refuses_more_than_1392():
    split_task(0xF7, {"segments": qr_segments(1392)})
    with pytest.raises(TaskError, match="at most 1392"):
        split_task(0xF7, {"segments": qr_segments(1393)})


def test_a_segment_too_big_for_any_packet_is_named():
    huge = {"turntable": 2, "action": {"action_type": 0x7F, "params": bytes(240)}}  # raw parameters
    segs = qr_segments(2)
    segs[1]["actions"] = [huge, huge]
    with pytest.raises(TaskError) as e:
        split_task(0xF7, {"segments": segs})
    assert e.value.index == 1 and "segment 2" in str(e.value)


def test_magnetic_task_is_one_packet_and_its_size_is_checked():
    land = [{"segment_id": i + 1, "length": 100, "speed": 50} for i in range(3)]
    tags = [{"segment_id": i + 1, "tag_id": t} for i in range(3) for t in (i + 1, i + 2)]
    (body,) = split_task(0xE0, {"landmarks": land, "tagmarks": tags, "stop_distance": 2.0})
    assert len(body["landmarks"]) == 3 and len(body["tagmarks"]) == 6
    with pytest.raises(TaskError, match="at most 512"):
        split_task(0xE0, {"landmarks": land * 20, "tagmarks": tags * 20})


@settings(settings.get_profile("tasks"))
@given(st.integers(1, 2048))
def test_0xF5_split_reassembles_in_order(n):
    segs = qr_segments(n)
    bodies = split_task(0xF5, Task.new(0xF5, segs))
    assert sent(bodies, segs) == segs
    assert [b["segment_offset"] for b in bodies] == list(range(0, n, 30))
    assert all(s <= 512 for s in encoded_sizes(0xF5, bodies))


actions = st.lists(st.builds(fork, st.floats(0, 2, width=32)), max_size=4)


@settings(settings.get_profile("tasks"))
@given(st.lists(actions, min_size=1, max_size=120), st.sampled_from([0xF6, 0xF7]))
def test_packets_with_actions_stay_under_512_bytes(per_segment, cmd):
    segs = [dict(s, actions=a) for s, a in zip(qr_segments(len(per_segment)), per_segment)]
    bodies = split_task(cmd, {"segments": segs})
    assert all(s <= 512 for s in encoded_sizes(cmd, bodies))
    assert sent(bodies, segs) == segs
    if cmd == 0xF6:
        assert all(len(b["segments"]) <= 20 for b in bodies)
    else:
        assert [b["path_sequence"] for b in bodies] == list(range(len(bodies)))
