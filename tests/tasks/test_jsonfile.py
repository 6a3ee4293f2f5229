"""Tasks saved as JSON and read back."""

from __future__ import annotations

import json

import pytest

from kctool.tasks import Task, TaskFileError, dumps_task, load_task, loads_task, save_task, split_task

FORK = {"turntable": 2, "blocking": 1, "action": {"action_type": 0x12, "params": {"height": 0.5}}}
RAW = {"turntable": 3, "action": {"action_type": 0x40, "params": b"\x01\x02\x03\x04"}}


@pytest.mark.parametrize("task", [
    Task.new(0xF1, [dict(end_tag_id=1, dx=1200, speed=80)], angle_limit=15),
    Task.new(0xF5, [dict(end_tag_id=i + 1, heading=900) for i in range(40)]),
    Task.new(0xF6, [dict(end_tag_id=1, actions=[FORK, RAW])]),
    Task.new(0xF7, [dict(end_tag_id=7, gyro_compensation=-20, adjust={"end_angle_limit": 1})], task_sequence=4),
    Task.new(0xE0, [dict(segment_id=1, length=100)], [dict(segment_id=1, tag_id=5)], stop_distance=1.5),
], ids=lambda t: t.kind.hex)
def test_round_trip_sends_the_same_bytes(task, tmp_path):
    path = tmp_path / "task.json"
    save_task(task, path)
    back = load_task(path)
    assert back.kind == task.kind and back.params == task.params
    from kctool import protocol as p
    for a, b in zip(split_task(None, task), split_task(None, back), strict=True):
        assert p.encode_body(task.kind.command, 0, a) == p.encode_body(task.kind.command, 0, b)


def test_the_file_is_readable_and_versioned():
    text = dumps_task(Task.new(0xF5, [dict(end_tag_id=3)]))
    doc = json.loads(text)
    assert (doc["format"], doc["version"], doc["kind"]) == ("kctool-task", 1, "0xF5")
    assert text.index('"format"') < text.index('"kind"') < text.index('"segments"')  # sorted keys
    assert "\n  " in text  # indented
    assert "total_segments" not in text  # derived, not stored


def test_bad_files_are_sentences_not_tracebacks():
    with pytest.raises(TaskFileError, match="line 2"):
        loads_task('{\n  "format": kctool\n}')
    with pytest.raises(TaskFileError, match="newer"):
        loads_task(json.dumps({"format": "kctool-task", "version": 9, "kind": "0xF5"}))
    with pytest.raises(TaskFileError, match="not a kctool task"):
        loads_task("[]")
    doc = json.loads(dumps_task(Task.new(0xF5, [dict(end_tag_id=3), dict(end_tag_id=4)])))
    doc["segments"][1]["heading"] = 5000
    doc["segments"][0]["spead"] = 3
    with pytest.raises(TaskFileError) as e:
        loads_task(json.dumps(doc), path="t.json")
    cols = [pr.column for pr in e.value.problems]
    assert cols == ["segments[0].spead", "segments[1].heading"]
    assert str(e.value).startswith("t.json: column 'segments[0].spead'")
