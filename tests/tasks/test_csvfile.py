"""Segments through CSV, as engineers prepare long QR tasks in spreadsheets."""

from __future__ import annotations

import pytest

from kctool.tasks import (
    SegmentList, TaskFileError, format_segments_csv, parse_segments_csv, read_segments_csv, split_task,
    write_segments_csv,
)

SEGS = [dict(end_tag_id=1001 + i, segment_id=i, dx=1200, dy=-5, heading=900 * (i % 4), speed=80,
             rotation_limit=i % 3, stop=int(i == 4)) for i in range(5)]


@pytest.mark.parametrize("header", ["names", "zh"])
def test_round_trip_in_both_header_styles(header, tmp_path):
    path = tmp_path / "segs.csv"
    write_segments_csv(0xF5, SEGS, path, header=header)
    back = read_segments_csv(0xF5, path)
    assert back == SegmentList(0xF5, SEGS).to_list()
    raw = path.read_bytes()
    assert raw.startswith(b"\xef\xbb\xbf")  # Excel shows the Chinese labels
    if header == "zh":
        assert "任务段终点二维码标签ID" in raw.decode("utf-8-sig").splitlines()[0]


def test_actions_and_bit_fields_round_trip():
    act = {"turntable": 2, "blocking": 1, "action": {"action_type": 18, "action_id": 3, "params": {"height": 0.5}}}
    segs = [dict(end_tag_id=1, adjust={"no_adjust_angle": 1, "end_angle_limit": 1}, actions=[act, act])]
    full = SegmentList(0xF7, segs).to_list()
    text = format_segments_csv(0xF7, segs)
    assert "adjust.no_adjust_angle" in text.splitlines()[0]
    assert parse_segments_csv(0xF7, text) == full


def test_labels_units_hex_and_gbk_are_understood(tmp_path):
    text = "任务段终点二维码标签ID,dx (mm),角度旋转限制,heading（0.1°）\n0x10,1200,逆时针,900\n17,,clockwise,\n"
    segs = parse_segments_csv(0xF5, text)
    assert [(s["end_tag_id"], s["dx"], s["rotation_limit"], s["heading"]) for s in segs] == \
        [(16, 1200, 2, 900), (17, 0, 1, 0)]
    path = tmp_path / "excel.csv"
    path.write_bytes(text.encode("gb18030"))
    assert read_segments_csv(0xF5, path) == segs


def test_bad_cells_name_the_file_line_and_column(tmp_path):
    text = ("end_tag_id,dx,heading,speed\n"
            "1,100,0,80\n"
            "\n"
            "2,12.5,0,80\n"  # line 4
            '3,"1,5",4000,80\n'  # line 5
            "4,0,0,fast\n")  # line 6
    path = tmp_path / "bad.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(TaskFileError) as e:
        read_segments_csv(0xF5, path)
    got = [(pr.line, pr.column) for pr in e.value.problems]
    assert got == [(4, "dx"), (5, "dx"), (5, "heading"), (6, "speed")]
    assert str(e.value).startswith(f"{path}:4: column 'dx': '12.5' is not a whole number")
    report = e.value.report()
    assert f"{path}:5: column 'heading': heading: 4000 is out of range 0..3599" in report


def test_nothing_is_dropped_silently():
    with pytest.raises(TaskFileError, match="unknown column") as e:
        parse_segments_csv(0xF5, "end_tag_id,spead\n1,2\n")
    assert e.value.problems[0].line == 1 and e.value.problems[0].column == "spead"
    with pytest.raises(TaskFileError, match="3 cells but the header has 2"):
        parse_segments_csv(0xF5, "end_tag_id,dx\n1,2,3\n")
    with pytest.raises(TaskFileError, match="same field"):
        parse_segments_csv(0xF5, "end_tag_id,任务段终点二维码标签ID\n1,2\n")
    with pytest.raises(TaskFileError, match="not JSON"):
        parse_segments_csv(0xF6, "end_tag_id,actions\n1,[{oops\n")
    with pytest.raises(TaskFileError, match="empty"):
        parse_segments_csv(0xF5, "\n\n")


def test_a_2048_row_sheet_becomes_69_packets():
    rows = "\n".join(f"{i + 1},1200,0,80" for i in range(2048))
    segs = parse_segments_csv(0xF5, "end_tag_id,dx,heading,speed\n" + rows + "\n")
    assert len(split_task(0xF5, {"segments": segs})) == 69


def test_magnetic_tags_have_their_own_columns():
    text = format_segments_csv(0xE0, [dict(segment_id=3, tag_id=70000)], tags=True)
    assert text.splitlines()[0] == "segment_id,tag_id"
    assert parse_segments_csv(0xE0, text, tags=True) == [{"segment_id": 3, "tag_id": 70000}]
