"""Validator: each kind of mistake is found, on the line where it is; clean maps are clean."""

from __future__ import annotations

from pathlib import Path

import pytest

from maptexts import curve_xml, map_xml, point_xml
from kctool.maps import load_map, parse_map, validate
from kctool.resources import resource_path


def test_field_map_is_clean(field_map_path: Path) -> None:
    report = validate(load_map(field_map_path))
    assert report.ok and report.issues == ()


@pytest.mark.parametrize("name", ["demo-warehouse.xmap", "demo-qr.xmap"])
def test_demo_maps_are_clean(name: str) -> None:
    report = validate(load_map(resource_path("maps", name)))
    assert report.issues == (), report.lines()


BROKEN = map_xml(
    point_xml(1, 0, 0),                                                      # line 3
    point_xml(2, 1, 0),                                                      # 4
    point_xml(2, 5, 5),                                                      # 5 dup id
    point_xml(3, 2, 0, extra='spin_vel="-0.2"'),                             # 6
    point_xml(4, 9, 9),                                                      # 7 isolated
    curve_xml(1, (1, 0, 0), (2, 1, 0), sec="1-1"),                           # 8
    curve_xml(1, (2, 1, 0), (1, 0, 0), sec="1-2"),                           # 9 same id: fine
    curve_xml(1, (2, 1, 0), (1, 0, 0), sec="1-2"),                           # 10 dup key
    curve_xml(2, (2, 1.5, 0), (3, 2, 0), extra='line_velocity="-1"'),        # 11 stale, neg
    curve_xml(3, (3, 2, 0), (77, 3, 0)),                                     # 12 missing
    curve_xml(4, (1, 0, 0), (1, 0, 0)),                                      # 13 zero length
    curve_xml(5, (1, 0, 0), (2, 1, 0), ctype="spline"),                      # 14 unknown
    '<divide_area id="1"><posgroup x="0" y="0"/><posgroup x="1" y="1"/></divide_area>',  # 15
    header='<header name="t" map_line_speed="-1"/>',                         # 2
)


def test_every_problem_is_reported_where_it_is() -> None:
    report = validate(parse_map(BROKEN, source="broken.xmap"))
    found = {(i.code, i.line) for i in report.issues}
    expected = {
        ("negative-speed", 2),
        ("duplicate-id", 5),
        ("negative-speed", 6),
        ("unreachable", 7),
        ("duplicate-id", 10),
        ("stale-endpoint", 11),
        ("negative-speed", 11),
        ("missing-point", 12),
        ("zero-length", 13),
        ("unknown-curve-type", 14),
        ("degenerate-area", 15),
    }
    assert expected <= found, sorted(found - expected)
    assert not report.ok
    lines = report.lines()
    assert any(line.startswith("broken.xmap:5: error: duplicate point id 2 (first at line 4)")
               for line in lines)
    assert any("curve id=1 secondary_id=1-2" in line for line in lines)
    assert not any(i.code == "duplicate-id" and i.line == 9 for i in report.issues)


def test_dead_ends_and_unreached_points() -> None:
    data = map_xml(point_xml(1, 0, 0), point_xml(2, 1, 0), point_xml(3, 2, 0),
                   point_xml(4, 3, 0),
                   curve_xml(1, (1, 0, 0), (2, 1, 0)), curve_xml(2, (2, 1, 0), (1, 0, 0)),
                   curve_xml(3, (2, 1, 0), (3, 2, 0)),                 # 3 is a dead end
                   curve_xml(4, (4, 3, 0), (2, 1, 0)))                 # nothing reaches 4
    msgs = [i.message for i in validate(parse_map(data)).issues if i.code == "unreachable"]
    assert msgs == ["point 3 is a dead end: no usable curve leaves it",
                    "no route reaches point 4 (no usable curve ends there)"]


def test_negative_speed_in_properties() -> None:
    data = map_xml(point_xml(1, 0, 0), point_xml(2, 1, 0),
                   curve_xml(1, (1, 0, 0), (2, 1, 0)).replace(
                       "</advanced_curve>",
                       '<property name="vel_line_full" enable="1" value="-0.3"/>'
                       "</advanced_curve>"),
                   curve_xml(2, (2, 1, 0), (1, 0, 0)))
    (issue,) = validate(parse_map(data)).issues
    assert issue.code == "negative-speed" and "vel_line_full is -0.3" in issue.message
