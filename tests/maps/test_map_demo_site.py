"""The generated demo sites: committed files are current and meet the issue's brief."""

from __future__ import annotations

import math

import pytest

from kctool.maps import (
    ExamineArea,
    ResourceRequestArea,
    load_map,
    parse_map,
    to_bytes,
)
from kctool.maps.demo_site import demo_qr, demo_warehouse, synthetic_site
from kctool.maps.model import AREA_CLASSES
from kctool.resources import resource_path


@pytest.mark.parametrize(("name", "build"), [("demo-warehouse.xmap", demo_warehouse),
                                             ("demo-qr.xmap", demo_qr)])
def test_committed_demo_maps_match_the_generator(name, build) -> None:
    committed = resource_path("maps", name).read_bytes()
    assert to_bytes(build(), style="full") == committed, (
        "kctool/resources/maps is stale: run python3 -m kctool.maps.demo_site")


def test_warehouse_has_what_the_issue_asks_for() -> None:
    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    counts = site.counts()
    assert counts["points"] >= 150
    for cls in ("ChargePoint", "HomePoint", "ReturnPoint", "LandMark"):
        assert counts["points_by_class"].get(cls, 0) >= 1, cls
    for ctype in ("straight_line", "bezier_curve", "convex", "concave_arc"):
        assert counts["curves_by_type"].get(ctype, 0) >= 1, ctype
    assert set(counts["areas_by_kind"]) == set(AREA_CLASSES)
    assert all(counts["areas_by_kind"].values())
    pairs = {(c.start_id, c.end_id) for c in site.curves}
    one_way = [c for c in site.curves if (c.end_id, c.start_id) not in pairs]
    two_way = [c for c in site.curves if (c.end_id, c.start_id) in pairs]
    assert one_way and two_way
    assert {c.direction for c in site.curves} >= {"forward", "backward"}
    (rra,) = [a for a in site.areas if isinstance(a, ResourceRequestArea)]
    assert rra.devices[0].type == "MODBUS_TCP" and rra.devices[0].param("port") == "502"
    assert any(isinstance(a, ExamineArea) and a.closed for a in site.areas)


def test_qr_variant_is_a_grid_of_unique_tags() -> None:
    site = load_map(resource_path("maps", "demo-qr.xmap"))
    assert site.header.type == "2D_QRCode"
    grid = [p for p in site.points if p.class_name == "LandMark"]
    assert len(grid) >= 100
    assert all(p.qr_id and p.navigation_qrcode and not p.navigation_laser for p in grid)
    assert len({p.qr_id for p in site.points}) == len(site.points)
    assert all(c.navigate_way == 1 for c in site.curves)
    for c in site.curves:
        a, b = site.point(c.start_id), site.point(c.end_id)
        if a in grid and b in grid:
            assert math.dist(a.xy, b.xy) == pytest.approx(1.2)
            assert a.x == pytest.approx(b.x) or a.y == pytest.approx(b.y)


@pytest.mark.parametrize("style", ["lean", "full"])
def test_synthetic_generator(style: str) -> None:
    site = synthetic_site(2000, 2400)
    assert len(site.points) == 2000 and len(site.curves) == 2400
    types = site.counts()["curves_by_type"]
    assert types["bezier_curve"] and types["convex"] and types["straight_line"]
    again = parse_map(to_bytes(site, style=style))
    assert len(again.points) == 2000 and len(again.curves) == 2400
    assert [c.key for c in again.curves] == [c.key for c in site.curves]
    assert again.point(1999).xy == site.point(1999).xy
