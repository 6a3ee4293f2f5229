"""Routing on a hand-built map whose answers are obvious, then on the real maps."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from maptexts import curve_xml, map_xml, point_xml
from kctool.maps import CurveKey, RouteError, RouteGraph, load_map, parse_map, route
from kctool.resources import resource_path

#   1 ──> 2 ──> 3 ══> 4 (3→4 backward, 4→3 forward) ; 1 ~~> 3 long Bézier detour
#                └──> 5 (forbidden)     a box over 2→3 when `examine` is set
P = {1: (0.0, 0.0), 2: (1.0, 0.0), 3: (2.0, 0.0), 4: (3.0, 0.0), 5: (2.0, 1.0)}


def _tiny(examine: str | None = None) -> bytes:
    def c(cid, a, b, **kw):  # noqa: ANN001, ANN202
        return curve_xml(cid, (a, *P[a]), (b, *P[b]), **kw)

    parts = [point_xml(i, *xy) for i, xy in P.items()] + [
        c(1, 1, 2, sec="1-1"),
        c(2, 2, 3, sec="2-1"),
        c(3, 3, 4, sec="3-1", direction="backward"),
        c(3, 4, 3, sec="3-2"),
        c(4, 3, 5, sec="4-1", extra='is_forbidden="1"'),
        c(5, 1, 3, sec="5-1", ctype="bezier_curve", c1=(0.5, 2.0), c2=(1.5, 2.0)),
    ]
    if examine is not None:
        parts.append(f'<examine_area id="1" examine_open="{examine}">'
                     '<posgroup x="1.4" y="-0.2"/><posgroup x="1.6" y="-0.2"/>'
                     '<posgroup x="1.6" y="0.2"/><posgroup x="1.4" y="0.2"/></examine_area>')
    return map_xml(*parts)


def test_shortest_route_lists_points_curves_and_length() -> None:
    r = route(parse_map(_tiny()), 1, 4)
    assert r.points == (1, 2, 3, 4)
    assert r.curves == (CurveKey(1, "1-1"), CurveKey(2, "2-1"), CurveKey(3, "3-1"))
    assert r.length == pytest.approx(3.0)
    assert [s.direction for s in r.steps] == ["forward", "forward", "backward"]


def test_one_way_curves_are_respected() -> None:
    site = parse_map(_tiny())
    with pytest.raises(RouteError, match="no route from point 2 to point 1"):
        route(site, 2, 1)
    assert route(site, 4, 3).curves == (CurveKey(3, "3-2"),)


def test_posture_filter() -> None:
    site = parse_map(_tiny())
    with pytest.raises(RouteError, match="posture 'backward' not allowed"):
        route(site, 1, 4, postures=["forward"])


def test_forbidden_curves() -> None:
    site = parse_map(_tiny())
    with pytest.raises(RouteError, match="is_forbidden"):
        route(site, 1, 5)
    assert route(site, 1, 5, include_forbidden=True).points == (1, 2, 3, 5)


def test_closed_examine_area_forces_the_detour() -> None:
    closed = route(parse_map(_tiny(examine="0")), 1, 3)
    assert closed.curves == (CurveKey(5, "5-1"),)  # the Bézier round the area
    assert closed.length > 2.0
    assert route(parse_map(_tiny(examine="1")), 1, 3).points == (1, 2, 3)
    assert route(parse_map(_tiny(examine="0")), 1, 3,
                 respect_examine_areas=False).points == (1, 2, 3)


def test_unknown_points_and_trivial_route() -> None:
    site = parse_map(_tiny())
    with pytest.raises(RouteError, match="point 99 is not on the map"):
        route(site, 1, 99)
    r = route(site, 2, 2)
    assert r.points == (2,) and r.curves == () and r.length == 0.0


def test_components() -> None:
    comps = RouteGraph(parse_map(_tiny())).components()
    assert {3, 4} in comps and sum(map(len, comps)) == 5


def test_field_map_route(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    r = route(site, 1, 3)
    p1, p2, p3 = (site.point(i) for i in (1, 2, 3))
    expected = math.dist(p1.xy, p2.xy) + math.dist(p2.xy, p3.xy)
    assert r.points == (1, 2, 3) and r.length == pytest.approx(expected)
    assert r.curves == (CurveKey(1, "1-2"), CurveKey(2, "2-1"))
    back = route(site, 3, 1)
    assert back.curves == (CurveKey(2, "2-2"), CurveKey(1, "1-1"))  # reversing down 1-1


def test_demo_route_goes_round_the_closed_cross_road() -> None:
    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    by_xy = {p.xy: p.id for p in site.points}
    a, b = by_xy[(25.0, 20.0)], by_xy[(30.0, 20.0)]
    assert route(site, a, b).length > 20
    assert route(site, a, b, respect_examine_areas=False).points == (a, b)
    charger = next(p for p in site.points if p.class_name == "ChargePoint")
    home = next(p for p in site.points if p.class_name == "HomePoint")
    r = route(site, charger.id, home.id)
    assert r.points[0] == charger.id and r.points[-1] == home.id
    assert r.steps[0].direction == "forward"  # leaving the charger nose first
