"""Parser: the real field map read faithfully, odd spellings accepted, bad files named."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from maptexts import curve_xml, map_xml, point_xml
from kctool.maps import (
    AdvancedArea,
    CurveKey,
    DivideArea,
    ExamineArea,
    MapFileError,
    ResourceRequestArea,
    TrafficArea,
    load_map,
    parse_map,
)


def _line_of(path: Path, needle: str, nth: int = 0) -> int:
    lines = path.read_text(encoding="utf-8").splitlines()
    hits = [i + 1 for i, text in enumerate(lines) if needle in text]
    return hits[nth]


def test_field_map_counts_and_header(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    assert len(site.points) == 3
    assert len(site.curves) == 4
    assert len(site.templates) == 2
    assert site.areas == () and site.annotations == () and site.others == ()
    h = site.header
    assert (h.name, h.type, h.uuid) == ("newNav", "", "")
    assert h.resolution == 0.02 and h.map_version == 22
    assert h.map_adjust_line_speed == 0.1 and h.map_line_speed == 0.0
    assert h.min_pos == (-16.498558000000003, -20.607515000000035)
    assert h.max_pos == (1000.0, 1000.0)  # the placeholder the supplement mentions
    assert h.attrs["nav_plan_strategy"] == "0"  # unknown header attributes kept
    assert site.path == str(field_map_path)


def test_field_map_points(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    p2 = site.point(2)
    assert p2.pose == (-4.888219451292729, -6.428413474428517, 0.0)
    assert p2.class_name == "LandMark" and p2.qr_id == 0 and not p2.gyro
    assert p2.navigation_laser and not p2.navigation_qrcode
    assert p2.spin_direction == "both" and p2.allow_revolve
    assert p2.path_template_id == 2
    assert p2.attrs["adjust_type"] == "roll_back"
    assert p2.line == _line_of(field_map_path, '<advanced_point', 1)


def test_field_map_curves_share_ids_and_keep_namespaced_attribute(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    keys = [c.key for c in site.curves]
    assert keys == [CurveKey(1, "1-1"), CurveKey(1, "1-2"), CurveKey(2, "2-1"),
                    CurveKey(2, "2-2")]
    back = site.curve((1, "1-1"))
    assert (back.start_id, back.end_id, back.direction) == (2, 1, "backward")
    assert back.road_width == 1.2  # from "RoadWidth"
    assert back.control1 == (-4.888219451292729, -8.561600351981017)
    assert back.start.x == site.point(2).x and back.end.y == site.point(1).y
    fixed = site.curve((2, "2-1"))
    assert fixed.is_navi_fix_angle == 1 and fixed.nav_fix_angle == pytest.approx(math.pi / 2)
    assert fixed.attrs["{is_}suboptimal_path"] == ""
    assert site.curve_between(1, 2).key == CurveKey(1, "1-2")
    assert site.curves_between(1, 3) == ()


def test_field_map_templates(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    point_t, line_t = site.templates
    assert (point_t.id, point_t.template_type, point_t.is_default) == (2, "point", True)
    assert len(point_t.properties) == 14 and len(line_t.properties) == 18
    vel = line_t.prop("vel_line_empty")
    assert vel is not None and vel.enable and vel.value == "0.4"


def test_attribute_names_match_case_insensitively() -> None:
    data = map_xml(
        point_xml(1, 0, 0, extra='gyro="1" NAVIGATION_QRCODE="1" QR_ID="77"'),
        point_xml(2, 1, 0),
        curve_xml(5, (1, 0, 0), (2, 1, 0), direction="x",
                  extra='direction="Backward" roadwidth="2.5" IS_FORBIDDEN="1"').replace(
            'Direction="x" ', ""),
    )
    site = parse_map(data)
    p = site.point(1)
    assert p.gyro and p.navigation_qrcode and p.qr_id == 77
    c = site.curves[0]
    assert c.direction == "Backward" and c.road_width == 2.5 and c.is_forbidden


def test_spec_point_snippet_when_well_formed() -> None:
    # Spec §9.1.2's example point (it is well-formed), with its properties.
    snippet = """<advanced_point class_name="LandMark" instance_name="1" angle="0.000000"
id="1" Gyro="0" need_adjust="0" adjust_type="roll_back" navigation_laser="1"
navigation_mag="0" navigation_qrcode="0" navigation_gnss="0" qr_id="0"
enable_forbidden_direction="0" forbidden_direction="0.000000"
allow_revolve="1" leave_point="0" enter_point="0" spin_direction="both"
spin_vel="0.000000" tag_coord_spin="0.000000" x_deviation="0"
y_deviation="0" angle_adjust="0" angle_adjust_enable="0" is_work_point="0"
work_desc="">
<pos x="0.399673" y="0.000955" />
<property name="need_spin_arrival_goal" enable="0" value="false" />
<property name="need_spin_arrival_goal_full" enable="0"
value="false" />
<property name="is_station" enable="0" value="false" />
</advanced_point>"""
    site = parse_map(map_xml(snippet))
    p = site.point(1)
    assert (p.x, p.y, p.name) == (0.399673, 0.000955, "1")
    assert [q.name for q in p.properties] == [
        "need_spin_arrival_goal", "need_spin_arrival_goal_full", "is_station"]
    assert p.prop("is_station").value == "false"


def test_all_area_kinds() -> None:
    sq = '<posgroup x="0" y="0"/><posgroup x="1" y="0"/><posgroup x="1" y="1"/>'
    data = map_xml(
        f'<advanced_area area_type="1" class_name="" instance_name="22" ultrasonic="1" '
        f'laseravoiding ="0" laseravoiding_area_id="0" id="1">{sq}</advanced_area>',
        f'<divide_area class_name="" instance_name="1 号车工作区域" id="1">{sq}</divide_area>',
        f'<examine_area instance_name="1" examine_open="1" id="1">{sq}</examine_area>',
        f'<examine_area instance_name="2" id="2">{sq}</examine_area>',
        f'<traffic_area instance_name="1" traffic_count="2" id="1" goal_enable="0">{sq}'
        '</traffic_area>',
        f'<resource_request_area class_name="" instance_name="1" id="1">{sq}'
        '<request_devices type="MODBUS_TCP"><param name="ip" value="192.168.100.200"/>'
        '<param name="port" value="502"/></request_devices></resource_request_area>',
    )
    site = parse_map(data)
    kinds = [type(a) for a in site.areas]
    assert kinds == [AdvancedArea, DivideArea, ExamineArea, ExamineArea, TrafficArea,
                     ResourceRequestArea]
    adv, div, ex_open, ex_default, traffic, rra = site.areas
    assert adv.ultrasonic and not adv.laseravoiding and adv.area_type == 1
    assert div.name == "1 号车工作区域" and len(div.vertices) == 3
    assert not ex_open.closed and ex_default.closed  # a missing examine_open counts as closed
    assert traffic.traffic_count == 2
    (dev,) = rra.devices
    assert dev.type == "MODBUS_TCP" and dev.param("port") == "502"
    assert site.counts()["areas_by_kind"]["examine_area"] == 2


def test_unknown_elements_and_annotations_are_kept() -> None:
    data = map_xml(point_xml(1, 0, 0), '<annotation id="3" text="Dock"><pos x="1" y="2"/>'
                   '</annotation>', '<future_thing a="1" B="2"/>', "<!-- a comment -->")
    site = parse_map(data)
    (note,) = site.annotations
    assert note.text == "Dock" and note.pos == (1.0, 2.0)
    (other,) = site.others
    assert other.tag == "future_thing" and dict(other.attrs) == {"a": "1", "B": "2"}


def test_empty_numbers_read_as_defaults() -> None:
    site = parse_map(map_xml(point_xml(1, 0, 0, extra='spin_vel="" qr_id=""')))
    assert site.point(1).spin_vel == 0.0 and site.point(1).qr_id == 0


@pytest.mark.parametrize(
    ("body", "words"),
    [
        ('<advanced_point id="3" class_name="LandMark"></advanced_point>',
         ["<advanced_point id=3>", "no <pos>"]),
        ('<advanced_point id="3"><pos x="abc" y="1"/></advanced_point>',
         ["<pos>", "x", "'abc'"]),
        ('<advanced_point id="3"><pos x="nan" y="1"/></advanced_point>', ["finite"]),
        ('<advanced_point id="x7"><pos x="1" y="1"/></advanced_point>',
         ["<advanced_point id=x7>", "id='x7'", "integer"]),
        ('<advanced_point><pos x="1" y="1"/></advanced_point>', ["id is missing"]),
        ('<advanced_curve id="9"><start_pos id="1"/></advanced_curve>',
         ["<advanced_curve id=9>", "no <end_pos>"]),
        ('<advanced_curve id="9"><start_pos id="one"/><end_pos id="2"/></advanced_curve>',
         ["<start_pos id=one>", "does not name a point"]),
    ],
)
def test_bad_elements_are_named_with_line(body: str, words: list[str]) -> None:
    data = map_xml("<!-- line 3 -->", body)
    with pytest.raises(MapFileError) as info:
        parse_map(data, source="site.xmap")
    text = str(info.value)
    assert text.startswith("site.xmap:4: "), text
    for word in words:
        assert word in text
    assert info.value.line == 4 and info.value.path == "site.xmap"


def test_root_must_be_map() -> None:
    with pytest.raises(MapFileError, match="root element must be <MAP>"):
        parse_map(b"<html><body/></html>", source="x.xmap")


def test_streaming_keeps_unknown_and_oddly_cased_top_level_elements() -> None:
    from kctool.maps import to_bytes
    import dataclasses

    data = map_xml("<intro/>", point_xml(1, 0, 0), "<!-- c -->", "<mid k='v'/>",
                   point_xml(2, 1, 0).replace("advanced_point", "Advanced_Point"),
                   point_xml(3, 2, 0), "<outro/>")
    site = parse_map(data)
    assert [p.id for p in site.points] == [1, 2, 3]
    assert [o.tag for o in site.others] == ["intro", "mid", "outro"]
    assert [p.source_index for p in site.points] == [2, 4, 5]  # header is 0, intro 1
    moved = dataclasses.replace(site.points[2], x=9.0)
    again = parse_map(to_bytes(dataclasses.replace(site, points=site.points[:2] + (moved,))))
    assert [p.x for p in again.points] == [0.0, 1.0, 9.0]
    assert [o.tag for o in again.others] == ["intro", "mid", "outro"]


def test_request_devices_on_an_area_kind_without_devices_are_kept_not_fatal() -> None:
    data = (b'<MAP><header name="t"><min_pos x="0" y="0"/><max_pos x="1" y="1"/></header>'
            b'<advanced_area id="1" instance_name="a"><posgroup x="0" y="0"/><posgroup x="1" y="0"/>'
            b'<posgroup x="1" y="1"/><request_devices type="MODBUS_TCP"><param name="ip" value="1.2.3.4"/>'
            b'</request_devices></advanced_area></MAP>')
    from kctool.maps import parse_map, to_bytes

    site = parse_map(data)
    assert len(site.areas) == 1 and len(site.areas[0].vertices) == 3
    assert b"request_devices" in to_bytes(site)
