"""Checks before sending: what the spec says will not run, and what the codec refuses."""

from __future__ import annotations

from kctool.protocol import Severity
from kctool.tasks import Task, check_task


def errors(findings):
    return [f for f in findings if f.severity is Severity.ERROR]


def test_a_duplicated_consecutive_segment_is_found():
    task = Task.new(0xF5, [dict(end_tag_id=t, heading=h, dx=1200, speed=80)
                           for t, h in [(1, 0), (2, 0), (3, 900), (4, 900)]])
    assert check_task(None, task) == []
    task.segments.duplicate(2)  # segment 4 is now a copy of segment 3
    (f,) = check_task(None, task)
    assert f.severity is Severity.ERROR and f.index == 3 and f.field == "end_tag_id"
    assert "same end tag 3 and heading 90° as segment 3" in f.message
    assert "两条任务之间必须有不同的ID点或不同的角度" in f.message
    task.segments.update(3, heading=1800)  # a different angle is fine (turn on the spot)
    assert check_task(None, task) == []


def test_same_tag_and_same_heading_apart_is_fine():
    segs = [dict(end_tag_id=1, dx=1200, speed=50), dict(end_tag_id=2, dx=1200, speed=50),
            dict(end_tag_id=1, dx=-2400, speed=50)]
    assert check_task(0xF1, {"segments": segs}) == []


def test_out_of_range_values_are_collected_per_segment_with_their_field():
    segs = [dict(end_tag_id=1, speed=80),
            dict(end_tag_id=2, heading=3600, dx=40000, rotation_limit=7, speed=80),
            dict(end_tag_id=70000, speed=80)]
    found = errors(check_task(0xF5, {"segments": segs}))
    assert [(f.index, f.field) for f in found] == [(1, "dx"), (1, "heading"), (1, "rotation_limit"),
                                                   (2, "end_tag_id")]
    assert "0..3599" in found[1].message


def test_nested_action_fields_are_named():
    bad = {"turntable": 2, "action": {"action_type": 0x12, "params": {"height": "high"}}}
    found = check_task(0xF6, {"segments": [dict(end_tag_id=1, actions=[bad])]})
    (f,) = errors(found)
    assert (f.index, f.field) == (0, "actions[0].action.params.height")


def test_task_too_long_for_its_command():
    segs = [dict(end_tag_id=i + 1, heading=0) for i in range(31)]
    (f,) = check_task(0xF1, {"segments": segs})
    assert f.index is None and "at most 30" in f.message and "0xF5" in f.message
    assert errors(check_task(0xF7, {"segments": [dict(end_tag_id=i + 1) for i in range(1393)]}))
    assert check_task(0xF5, {"segments": []})[0].message.startswith("the task has no segments")


def test_derived_and_unknown_parameters():
    found = check_task(0xF7, {"segments": [dict(end_tag_id=5, speed=1)], "end_tag_id": 9, "speed": 3})
    assert [(f.severity, f.field) for f in found] == [(Severity.ERROR, "speed"), (Severity.WARNING, "end_tag_id")] \
        or [(f.severity, f.field) for f in found] == [(Severity.WARNING, "end_tag_id"), (Severity.ERROR, "speed")]


def test_angle_limit_value_without_the_limit_enabled_is_a_warning():
    (f,) = check_task(0xF5, {"segments": [dict(end_tag_id=1)], "angle_limit": 30, "angle_limit_enabled": 0})
    assert f.severity is Severity.WARNING and f.field == "angle_limit"


def test_magnetic_tag_between_segments_must_be_sent_for_each():
    land = [dict(segment_id=10, length=300, speed=50), dict(segment_id=11, length=200, speed=50)]
    good = [dict(segment_id=10, tag_id=1), dict(segment_id=10, tag_id=2),
            dict(segment_id=11, tag_id=2), dict(segment_id=11, tag_id=3)]
    assert check_task(0xE0, {"landmarks": land, "tagmarks": good}) == []
    missing = [t for t in good if not (t["segment_id"] == 11 and t["tag_id"] == 2)]
    (f,) = check_task(0xE0, {"landmarks": land, "tagmarks": missing})
    assert f.index == 1 and f.table == "landmarks"
    assert "tag 2 ends segment id 10 and must be sent again for segment id 11" in f.message
    orphan = good + [dict(segment_id=99, tag_id=4)]
    (f,) = check_task(0xE0, {"landmarks": land, "tagmarks": orphan})
    assert f.table == "tagmarks" and f.index == 4


def test_a_task_object_and_a_plain_dict_give_the_same_findings():
    segs = [dict(end_tag_id=1, heading=0), dict(end_tag_id=1, heading=0)]
    assert check_task(None, Task.new(0xF1, segs)) == check_task(0xF1, {"segments": segs})


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from kctool.errors import LocalProtocolError  # noqa: E402
from kctool.tasks import split_task  # noqa: E402

segment = st.fixed_dictionaries({
    "end_tag_id": st.integers(-2, 70000), "heading": st.integers(-1, 3700), "dx": st.integers(-40000, 40000),
    "speed": st.integers(0, 70000), "rotation_limit": st.integers(0, 3),
})


@settings(max_examples=60, deadline=None)
@given(st.lists(segment, max_size=40), st.sampled_from([0xF1, 0xF5, 0xF7]))
def test_checks_agree_with_the_splitter(segs, kind):
    """No error finding exactly when the task can be split and sent — except the run rule
    (same tag and heading twice), which the spec states but the codec cannot see."""
    findings = [f for f in check_task(kind, {"segments": segs}) if f.severity is Severity.ERROR]
    try:
        split_task(kind, {"segments": segs})
        sendable = True
    except LocalProtocolError:
        sendable = False
    codec_errors = [f for f in findings if "两条任务之间" not in f.message]
    assert sendable == (not codec_errors)
