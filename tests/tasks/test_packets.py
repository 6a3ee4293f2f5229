"""kctool/tasks/packets.py: packets planned from plain data, below the list and the task."""

from __future__ import annotations

import pytest

from kctool.tasks import Task, TaskError, TaskKind
from kctool.tasks.packets import plan, task_header, totals
from kctool.tasks.segments import SegmentList


def _segs(n: int) -> list[dict]:
    return [{"end_tag_id": i + 1, "segment_id": i + 1, "speed": 50} for i in range(n)]


def test_f5_packets_of_thirty_at_their_offsets():
    segs = _segs(65)
    header = task_header(TaskKind.LONG_QR, {}, segs)
    assert header["total_segments"] == 65 and header["angle_limit_enabled"] == 0
    packets = plan(TaskKind.LONG_QR, header, segs, [], 0)
    assert [b["segment_offset"] for b, _ in packets] == [0, 30, 60]
    assert [len(b["segments"]) for b, _ in packets] == [30, 30, 5]
    assert all(size <= 512 for _, size in packets)


def test_the_list_and_the_task_count_the_same_without_building_each_other():
    sl = SegmentList(0xF5, _segs(31))
    t = Task.new(0xF5, _segs(31))
    assert sl.totals() == t.totals() == totals(TaskKind.LONG_QR, t.header(), _segs(31))
    assert sl.totals().packets == 2


def test_limits_come_from_the_command_declarations():
    with pytest.raises(TaskError, match="at most 30.*0xF5 for up to 2048"):
        plan(TaskKind.QR, task_header(TaskKind.QR, {}, _segs(31)), _segs(31), [], 0)
    with pytest.raises(TaskError, match="no segments"):
        plan(TaskKind.LONG_QR, {}, [], [], 0)
    with pytest.raises(TaskError, match="no task parameter"):
        SegmentList(0xF5).totals(speed=3)
