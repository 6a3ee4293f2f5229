"""Field paths from the registry, sampling of decoded packets, CSV of the visible window."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.live.export import read_csv, window_csv, write_atomic
from kctool.live.fields import field_of, plottable_paths
from kctool.live.series import SeriesStore

RUN = {"x": 1.5, "y": -2.0, "battery": 0.8, "task_status": 2, "mode": 1, "map_name": "m"}


def reply(code, body, exec_code=0):
    return p.decode(p.encode_reply(code, body, exec_code=exec_code))


def test_field_paths_resolve_nested_fields_with_their_declaration():
    f = field_of(0xF7, "body.segments[3].speed")
    assert f.path == "segments[3].speed" and f.key == "0xF7:segments[3].speed"
    assert field_of(0xAF, "location.x").meta.unit == "m"
    assert field_of(0x17, "task_status").is_enum
    assert field_of(0xAF, "abnormal_events[0].level").is_enum
    with pytest.raises(LocalProtocolError, match="no field 'nope'"):
        field_of(0x17, "nope")
    with pytest.raises(LocalProtocolError, match="is a text, not a number"):
        field_of(0x17, "map_name")
    with pytest.raises(LocalProtocolError, match="is a struct"):
        field_of(0xAF, "location")
    keys = {r.key for r in plottable_paths(0x17)}
    assert {"0x17:battery", "0x17:x", "0x17:task_status"} <= keys and "0x17:map_name" not in keys


def test_feed_samples_matching_series_only_and_skips_failed_replies():
    store = SeriesStore(capacity=100)
    store.add(0x17, "battery")
    store.add(0x17, "body.x")
    store.add(0xAF, "task.points[1].id")
    assert len(store) == 3
    assert store.feed(reply(0x17, RUN), 1.0) == 2
    assert store.feed(reply(0x17, RUN, exec_code=1), 2.0) == 0
    assert store.feed(reply(0x15, {"x": 3.0}), 3.0) == 0
    agv = {"task": {"points": [{"sequence": 1, "id": 7}, {"sequence": 2, "id": 9}]}}
    assert store.feed(reply(0xAF, agv), 4.0) == 1
    assert store.feed(reply(0xAF, {}), 5.0) == 0  # no point [1] in this one
    assert store.series["0xAF:task.points[1].id"].ring.arrays()[1].tolist() == [9.0]
    assert store.series["0x17:battery"].ring.arrays()[1].tolist() == [pytest.approx(0.8)]


def test_memory_stays_bounded_whatever_runs():
    store = SeriesStore(capacity=50)
    store.add(0x17, "x")
    before = store.nbytes
    pk = reply(0x17, RUN)
    for i in range(1000):
        store.feed(pk, float(i))
    assert store.nbytes == before and len(store.series["0x17:x"].ring) == 50
    store.set_capacity(10)
    assert store.series["0x17:x"].ring.arrays()[0].tolist() == [float(i) for i in range(990, 1000)]


def test_window_csv_has_bom_one_column_per_series_and_both_times(tmp_path):
    store = SeriesStore(capacity=100)
    bat, x = store.add(0x17, "battery"), store.add(0x17, "x")
    for i in range(10):
        bat.ring.append(float(i), i / 10)
    x.ring.append(3.5, 42.0)
    text = window_csv([bat, x], 2.0, 5.0, wall_offset=1_700_000_000.0)
    assert text.startswith("\ufeff")
    path = tmp_path / "out.csv"
    write_atomic(path, text.encode("utf-8"))
    assert path.read_bytes().startswith(b"\xef\xbb\xbf")
    rows = read_csv(path)
    assert rows[0][:2] == ["wall_clock", "relative_s"] and "(0x17:battery)" in rows[0][2] and "[m]" in rows[0][3]
    assert [r[1] for r in rows[1:]] == ["0.000", "1.000", "1.500", "2.000", "3.000"]
    assert rows[3][2:] == ["", "42"] and rows[1][2] == "0.2"
    assert rows[1][0].startswith("2023-11-1")  # wall clock of 1_700_000_002 local time


def test_write_atomic_leaves_no_part_file_on_failure(tmp_path):
    target = tmp_path / "keep.csv"
    target.write_text("old")
    with pytest.raises(TypeError):
        write_atomic(target, "not bytes")  # type: ignore[arg-type]
    assert target.read_text() == "old" and [f.name for f in tmp_path.iterdir()] == ["keep.csv"]
