"""Writer: real maps survive a round trip; edits change only what was edited."""

from __future__ import annotations

import dataclasses
import difflib
import os
import stat
from pathlib import Path

import pytest
from lxml import etree

from kctool.maps import (
    Curve,
    CurveEnd,
    Point,
    Property,
    Vec2,
    load_map,
    parse_map,
    save_map,
    to_bytes,
)
from kctool.resources import resource_path

DEMOS = ["demo-warehouse.xmap", "demo-qr.xmap"]


def canon(data: bytes) -> str:
    # C14N 2.0: libxml2's C14N 1.0 (tostring(method="c14n")) refuses the real maps' relative
    # namespace URI (xmlns:is_="is_").
    return etree.canonicalize(data.decode("utf-8"))


def _changed_lines(a: bytes, b: bytes) -> list[str]:
    diff = difflib.unified_diff(a.decode().splitlines(), b.decode().splitlines(), n=0,
                                lineterm="")
    return [d for d in diff if d[:1] in "+-" and not d.startswith(("+++", "---"))]


def _attr_orders(data: bytes) -> list[list[str]]:
    return [list(el.keys()) for el in etree.fromstring(data).iter() if isinstance(el.tag, str)]


def test_unchanged_field_map_is_written_byte_for_byte(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    assert to_bytes(site) == field_map_path.read_bytes()


def test_field_map_rebuilt_from_the_model_alone_is_canonically_equal(
        field_map_path: Path) -> None:
    site = load_map(field_map_path)
    rebuilt = to_bytes(dataclasses.replace(site, source=None))
    assert canon(rebuilt) == canon(field_map_path.read_bytes())
    assert _attr_orders(rebuilt) == _attr_orders(field_map_path.read_bytes())
    assert parse_map(rebuilt) == site


@pytest.mark.parametrize("name", DEMOS)
def test_demo_maps_round_trip(name: str) -> None:
    path = resource_path("maps", name)
    site = load_map(path)
    assert to_bytes(site) == path.read_bytes()
    rebuilt = to_bytes(dataclasses.replace(site, source=None))
    assert canon(rebuilt) == canon(path.read_bytes())


def test_moving_a_point_changes_one_line(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    moved = dataclasses.replace(site.point(3), x=1.25)
    out = to_bytes(dataclasses.replace(site, points=site.points[:2] + (moved,)))
    changed = _changed_lines(field_map_path.read_bytes(), out)
    assert len(changed) == 2, changed
    assert changed[1][1:].strip() == '<pos x="1.25" y="-6.428413474428517"></pos>'
    assert parse_map(out).point(3).x == 1.25


def test_editing_a_curve_keeps_spelling_order_and_namespace(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    i = 1
    edited = dataclasses.replace(site.curves[i], direction="leftward", line_velocity=0.5,
                                 is_forbidden=True)
    curves = site.curves[:i] + (edited,) + site.curves[i + 1:]
    out = to_bytes(dataclasses.replace(site, curves=curves))
    original = field_map_path.read_bytes()
    assert canon(out) != canon(original)
    assert _attr_orders(out) == _attr_orders(original)
    again = parse_map(out)
    c = again.curves[i]
    assert (c.direction, c.line_velocity, c.is_forbidden) == ("leftward", 0.5, True)
    assert c.attrs["Direction"] == "leftward"  # original capitalisation kept
    assert c.attrs["angle_velocity"] == "0.000000"  # untouched text kept as written
    assert c.attrs["{is_}suboptimal_path"] == ""
    assert again.curves[0] == site.curves[0]
    assert len(_changed_lines(original, out)) == 2  # the opening tag, old and new


def test_removing_and_adding(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    new_point = Point(id=4, x=0.0, y=-6.428413474428517, name="new", class_name="ChargePoint")
    p3 = site.point(3)
    new_curve = Curve(id=3, secondary_id="3-1", start=CurveEnd(3, p3.x, p3.y),
                      end=CurveEnd(4, 0.0, p3.y), direction="backward")
    edited = dataclasses.replace(site, points=site.points + (new_point,),
                                 curves=site.curves[1:] + (new_curve,))
    out = to_bytes(edited)
    again = parse_map(out)
    assert [p.id for p in again.points] == [1, 2, 3, 4]
    assert [str(c.key) for c in again.curves] == ["1-2", "2-1", "2-2", "3-1"]
    p4 = again.point(4)
    assert (p4.name, p4.class_name, p4.x) == ("new", "ChargePoint", 0.0)
    assert p4.attrs["adjust_type"] == "roll_back"  # written with the vendor's attribute set
    c = again.curves[-1]
    assert c.direction == "backward" and c.attrs["{is_}suboptimal_path"] == ""
    assert c.start.x == p3.x and c.end.point_id == 4
    # The new elements sit with their kind, indented like their neighbours.
    text = out.decode()
    assert text.index('id="4"') < text.index("<advanced_curve")
    assert "\n    <advanced_point" in text and text.endswith("</MAP>")
    assert again.point(1) == site.point(1)


def test_properties_and_vertices_edit() -> None:
    path = resource_path("maps", "demo-warehouse.xmap")
    site = load_map(path)
    t = site.templates[1]
    props = tuple(Property(p.name, p.enable, "0.6" if p.name == "vel_line_empty" else p.value,
                           p.attrs) for p in t.properties)
    area = site.areas[0]
    bigger = dataclasses.replace(area, vertices=area.vertices + (Vec2(-6.0, 30.0),))
    edited = dataclasses.replace(site, templates=(site.templates[0],
                                                  dataclasses.replace(t, properties=props)),
                                 areas=(bigger,) + site.areas[1:])
    again = parse_map(to_bytes(edited))
    assert again.templates[1].prop("vel_line_empty").value == "0.6"
    assert again.areas[0].vertices == bigger.vertices
    assert again.areas[1:] == site.areas[1:] and again.points == site.points


def test_save_map_is_atomic_and_readable(tmp_path: Path, field_map_path: Path) -> None:
    target = tmp_path / "out.xmap"
    save_map(load_map(field_map_path), target)
    assert target.read_bytes() == field_map_path.read_bytes()
    mode = stat.S_IMODE(os.stat(target).st_mode)
    assert mode & 0o044  # not left private like a temp file
    assert [p.name for p in tmp_path.iterdir()] == ["out.xmap"]


def test_crlf_and_declaration_are_kept() -> None:
    data = (b'<?xml version="1.0" encoding="UTF-8"?>\r\n<MAP>\r\n    <advanced_point id="1">'
            b'<pos x="1" y="2"/></advanced_point>\r\n</MAP>\r\n')
    site = parse_map(data)
    assert to_bytes(site) == data
    out = to_bytes(dataclasses.replace(site, points=(dataclasses.replace(site.points[0],
                                                                         x=3.0),)))
    assert out.startswith(b"<?xml") and b"\r\n" in out and b'x="3"' in out
