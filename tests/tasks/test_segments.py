"""The editable segment list: the vendor tool's "store segment" workflow, plus editing."""

from __future__ import annotations

import pytest

from kctool.errors import LocalProtocolError
from kctool.tasks import SegmentList, Task, TaskError, TaskKind


def tags(sl):
    return [s["end_tag_id"] for s in sl]


def test_store_appends_with_defaults_and_returns_the_index():
    sl = SegmentList(0xF5)
    assert sl.store(end_tag_id=11, dx=1200, speed=80) == 0
    assert sl.store({"end_tag_id": 12, "heading": 900}) == 1
    assert len(sl) == 2
    assert sl[0] == {"end_tag_id": 11, "segment_id": 0, "dx": 1200, "dy": 0, "heading": 0, "stop": 0,
                     "laser_mask": 0, "speed": 80, "rotation_limit": 0}
    assert sl[1]["heading"] == 900


def test_a_bad_value_is_refused_at_once_naming_segment_and_field():
    sl = SegmentList(0xF5)
    sl.store(end_tag_id=1)
    with pytest.raises(TaskError) as e:
        sl.store(end_tag_id=2, heading=3600)
    assert e.value.field == "heading" and e.value.index == 1
    assert "segment 2" in str(e.value) and "0..3599" in str(e.value)
    assert isinstance(e.value, LocalProtocolError)
    assert len(sl) == 1  # nothing half-stored
    with pytest.raises(TaskError, match="spead"):
        sl.store(end_tag_id=2, spead=10)  # a typo is not silently dropped


def test_update_delete_move_duplicate():
    sl = SegmentList(0xF1, [{"end_tag_id": t} for t in (1, 2, 3, 4)])
    sl.update(1, heading=900)
    assert sl[1]["heading"] == 900 and sl[1]["end_tag_id"] == 2
    sl.update(2, {"end_tag_id": 30})
    assert sl[2]["end_tag_id"] == 30
    assert sl.delete(0)["end_tag_id"] == 1
    assert tags(sl) == [2, 30, 4]
    assert sl.move_up(2) == 1 and tags(sl) == [2, 4, 30]
    assert sl.move_up(0) == 0 and tags(sl) == [2, 4, 30]  # already at the top
    assert sl.move_down(0) == 1 and tags(sl) == [4, 2, 30]
    assert sl.move_down(2) == 2
    assert sl.duplicate(0) == 1 and tags(sl) == [4, 4, 2, 30]
    with pytest.raises(TaskError, match="no segment 9"):
        sl.update(8, heading=1)


def test_copies_out_so_the_list_cannot_be_changed_behind_its_back():
    sl = SegmentList(0xF6)
    sl.store(end_tag_id=1)
    seg = sl[0]
    seg["heading"] = 99999
    seg["actions"].append({"bogus": 1})
    assert sl[0]["heading"] == 0 and sl[0]["actions"] == []


def test_listeners_hear_each_change():
    sl = SegmentList(0xF5)
    heard = []
    stop = sl.listen(heard.append)
    sl.store(end_tag_id=1)
    sl.store(end_tag_id=2)
    sl.move_up(1)
    sl.delete(0)
    stop()
    sl.store(end_tag_id=3)
    assert [(c.what, c.index, c.to) for c in heard] == [("insert", 0, None), ("insert", 1, None),
                                                       ("move", 1, 0), ("remove", 0, None)]


def test_totals_count_packets_and_bytes():
    sl = SegmentList(0xF5, [{"end_tag_id": i + 1} for i in range(100)])
    t = sl.totals()
    assert (t.segments, t.packets) == (100, 4)
    # 16 header bytes + 16 per segment, as the codec encodes them
    assert t.packet_bytes == (16 + 30 * 16,) * 3 + (16 + 10 * 16,)


def test_magnetic_task_has_landmarks_and_tagmarks():
    task = Task.new(0xE0, [{"segment_id": 1, "length": 300}], [{"segment_id": 1, "tag_id": 7}], stop_distance=5.0)
    assert task.kind is TaskKind.MAGNETIC
    task.tagmarks.store(segment_id=1, tag_id=8)
    assert len(task.tagmarks) == 2 and task.totals().packets == 1
    with pytest.raises(TaskError, match="only 0xE0"):
        SegmentList(0xF5, tags=True)


def test_unknown_task_parameters_are_refused():
    with pytest.raises(TaskError, match="angle_limit"):
        Task(0xF5, params={"angel_limit": 10})
    with pytest.raises(LocalProtocolError, match="not a task command"):
        Task(0x17)


def test_totals_of_an_empty_list_are_zero():
    assert SegmentList(0xF7).totals().packets == 0
    assert Task.new(0xE0).totals().segments == 0
