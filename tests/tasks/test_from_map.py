"""Segments from picked points on the QR demo map. Expected values are worked out here from the
point coordinates, independently of the code under test."""

from __future__ import annotations

import math

import pytest

from kctool.tasks import TaskError, check_task, segments_from_map


def pt(site, pid):
    return site.points_by_id[pid]


def expected(site, a, b, start_heading_deg):
    """dx/dy in mm in the frame of a vehicle at `a` heading `start_heading_deg` (x forward, y left)."""
    pa, pb = pt(site, a), pt(site, b)
    h = math.radians(start_heading_deg)
    wx, wy = pb.x - pa.x, pb.y - pa.y
    return round((wx * math.cos(h) + wy * math.sin(h)) * 1000), round((-wx * math.sin(h) + wy * math.cos(h)) * 1000)


def test_demo_map_layout_is_what_this_test_assumes(demo_qr):
    # 1 → 2 runs east (+x) 1.2 m; 2 → 14 runs north (+y) 1.2 m
    assert (pt(demo_qr, 2).x - pt(demo_qr, 1).x, pt(demo_qr, 2).y - pt(demo_qr, 1).y) == pytest.approx((1.2, 0))
    assert (pt(demo_qr, 14).x - pt(demo_qr, 2).x, pt(demo_qr, 14).y - pt(demo_qr, 2).y) == pytest.approx((0, 1.2))


def test_straight_hop_then_a_left_turn(demo_qr):
    s1, s2 = segments_from_map(demo_qr, [1, 2, 14], 0xF5)
    # hop 1: straight ahead (east), the vehicle already faces east
    assert (s1["dx"], s1["dy"]) == expected(demo_qr, 1, 2, 0) == (1200, 0)
    assert s1["heading"] == 0
    assert s1["end_tag_id"] == pt(demo_qr, 2).qr_id
    # hop 2: the target lies 1.2 m to the vehicle's left; it arrives facing north (90°, absolute)
    assert (s2["dx"], s2["dy"]) == expected(demo_qr, 2, 14, 0) == (0, 1200)
    assert s2["heading"] == 900
    assert s2["end_tag_id"] == pt(demo_qr, 14).qr_id
    assert s1["speed"] == s2["speed"] == 80  # the curves' 0.8 m/s
    assert check_task(0xF5, {"segments": [s1, s2]}) == []


def test_after_the_turn_the_frame_turns_too(demo_qr):
    *_, s3 = segments_from_map(demo_qr, [1, 2, 14, 26], 0xF1)  # 14 → 26 is north again
    assert (s3["dx"], s3["dy"]) == expected(demo_qr, 14, 26, 90) == (1200, 0)
    assert s3["heading"] == 900


def test_0xF7_heading_is_relative_to_the_segment_start(demo_qr):
    s1, s2, s3 = segments_from_map(demo_qr, [1, 2, 14, 13], 0xF7)  # east, north, then west
    assert [s["heading"] for s in (s1, s2, s3)] == [0, 900, 900]  # each a quarter turn left, or none
    assert (s3["dx"], s3["dy"]) == expected(demo_qr, 14, 13, 90) == (0, 1200)
    assert "actions" in s1 and "gyro_compensation" in s1  # a full 0xF7 segment, editable


def test_a_given_start_heading_sets_the_first_frame(demo_qr):
    (s,) = segments_from_map(demo_qr, [1, 2], 0xF5, start_heading=math.pi / 2)  # facing north at 1
    assert (s["dx"], s["dy"]) == expected(demo_qr, 1, 2, 90) == (0, -1200)  # 2 is on its right
    assert s["heading"] == 0


def test_points_that_are_not_neighbours_are_joined_by_the_route(demo_qr):
    segs = segments_from_map(demo_qr, [1, 3], 0xF5)
    assert [s["end_tag_id"] for s in segs] == [pt(demo_qr, 2).qr_id, pt(demo_qr, 3).qr_id]


def test_errors_are_sentences(demo_qr):
    with pytest.raises(TaskError, match="at least two"):
        segments_from_map(demo_qr, [1], 0xF5)
    with pytest.raises(TaskError, match="not on the map"):
        segments_from_map(demo_qr, [1, 99999], 0xF5)
    with pytest.raises(TaskError, match="magnetic"):
        segments_from_map(demo_qr, [1, 2], 0xE0)
