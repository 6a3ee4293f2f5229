"""Geometry against values worked out by hand (analytic lengths, circle properties)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from maptexts import curve_xml, map_xml, point_xml
from kctool.maps import body_heading, geometry_of, load_map, parse_map
from kctool.resources import resource_path


def _one_curve(ctype: str, b: tuple[float, float], c1=None, c2=None, radian: float = 0.0):
    data = map_xml(point_xml(1, 0, 0), point_xml(2, *b),
                   curve_xml(1, (1, 0, 0), (2, *b), ctype=ctype, c1=c1, c2=c2,
                             extra=f'radian="{radian}"'))
    site = parse_map(data)
    return site, geometry_of(site).shape(site.curves[0])


def test_straight_line() -> None:
    _, s = _one_curve("straight_line", (3.0, 4.0), c1=(9, 9), c2=(-9, 9))  # controls ignored
    assert s.length == pytest.approx(5.0)
    assert s.point_at(2.5)[:2] == pytest.approx((1.5, 2.0))
    assert s.point_at(0).angle == pytest.approx(math.atan2(4, 3))


def test_bezier_with_collinear_uneven_controls_is_its_chord() -> None:
    _, s = _one_curve("bezier_curve", (10.0, 0.0), c1=(1.0, 0.0), c2=(2.0, 0.0))
    assert s.length == pytest.approx(10.0, abs=1e-9)
    # Arc-length parametrisation: halfway along is x = 5 even though t = 0.5 is not.
    assert s.point_at(5.0).x == pytest.approx(5.0, abs=1e-3)


def test_bezier_parabola_length_matches_closed_form() -> None:
    # Quadratic (0,0),(1,1),(2,0) raised to a cubic: y = x − x²/2, length √2 + asinh(1).
    _, s = _one_curve("bezier_curve", (2.0, 0.0), c1=(2 / 3, 2 / 3), c2=(4 / 3, 2 / 3))
    assert s.length == pytest.approx(math.sqrt(2) + math.asinh(1), rel=1e-10)
    mid = s.point_at(s.length / 2)
    assert (mid.x, mid.y) == pytest.approx((1.0, 0.5), abs=1e-3)
    assert mid.angle == pytest.approx(0.0, abs=2e-3)
    assert s.point_at(0).angle == pytest.approx(math.pi / 4)
    pts = s.polyline(0.01)
    assert np.allclose(pts[:, 1], pts[:, 0] - pts[:, 0] ** 2 / 2, atol=1e-9)


@pytest.mark.parametrize(("ctype", "radian", "bulge"),
                         [("convex", math.pi, 1.0), ("concave_arc", math.pi, -1.0),
                          ("convex", -math.pi, -1.0)])
def test_half_circle_arcs(ctype: str, radian: float, bulge: float) -> None:
    _, s = _one_curve(ctype, (2.0, 0.0), radian=radian)
    assert s.length == pytest.approx(math.pi)
    mid = s.point_at(s.length / 2)
    assert (mid.x, mid.y) == pytest.approx((1.0, bulge))
    pts = s.polyline(0.05)
    assert np.allclose(np.hypot(pts[:, 0] - 1.0, pts[:, 1]), 1.0)
    assert pts[0] == pytest.approx((0, 0)) and pts[-1] == pytest.approx((2, 0))
    assert np.max(np.hypot(*np.diff(pts, axis=0).T)) <= 0.05 + 1e-12


def test_arc_side_follows_control_points_over_type() -> None:
    # Control points below the chord: a "convex" arc bulges that way.
    _, s = _one_curve("convex", (2.0, 0.0), c1=(0.5, -0.8), c2=(1.5, -0.8), radian=math.pi / 2)
    r = 1 / math.sin(math.pi / 4)
    assert s.length == pytest.approx(r * math.pi / 2)
    assert s.point_at(s.length / 2).y == pytest.approx(-(r - r * math.cos(math.pi / 4)))


def test_arc_with_zero_radian_is_straight() -> None:
    _, s = _one_curve("convex", (2.0, 0.0), radian=0.0)
    assert s.length == pytest.approx(2.0)


def test_vectorised_lengths_match_fine_polylines() -> None:
    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    geo = geometry_of(site)
    for i in range(len(site.curves)):
        shape = geo.shape(i)
        poly = shape.polyline(0.002)
        assert geo.lengths[i] == pytest.approx(np.hypot(*np.diff(poly, axis=0).T).sum(),
                                               rel=1e-5)
        end = shape.point_at(shape.length)
        p = site.point(site.curves[i].end_id)
        assert (end.x, end.y) == pytest.approx((p.x, p.y), abs=1e-9)


def test_curve_paths_for_batched_drawing() -> None:
    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    geo = geometry_of(site)
    paths = geo.paths(0.25)
    k = len(site.curves)
    assert len(paths.offsets) == k + 1 and paths.offsets[-1] == len(paths.x)
    assert (~paths.connect).sum() == k and not paths.connect[paths.offsets[1:] - 1].any()
    for i in (0, 40, k - 1):
        seg = slice(paths.offsets[i], paths.offsets[i + 1])
        a = site.point(site.curves[i].start_id)
        assert (paths.x[seg][0], paths.y[seg][0]) == pytest.approx((a.x, a.y))
        assert (paths.curve_index[seg] == i).all()
    x, y = paths.with_nan_breaks()
    assert np.isnan(x).sum() == k and len(x) == len(paths.x) + k
    assert geo.paths(0.25) is paths  # cached


def test_field_map_queries(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    geo = geometry_of(site)
    assert geo.lengths == pytest.approx([6.399560632657501] * 2 + [2.7258651527076982] * 2)
    p, d = geo.nearest_point(-4.0, -6.0)
    assert p.id == 2 and d == pytest.approx(math.hypot(0.888219451292729, 0.428413474428517))
    c, d, s = geo.nearest_curve(-3.5, -6.0)
    assert c.key.id == 2 and d == pytest.approx(0.428413474428517)
    assert s == pytest.approx(-3.5 + 4.888219451292729, abs=0.05)
    b = geo.bounds()
    assert b == pytest.approx((-4.888219451292729, -12.827974107086018,
                               -2.1623542985850306, -6.428413474428517))


def test_body_heading_for_postures_and_fixed_angles(field_map_path: Path) -> None:
    site = load_map(field_map_path)
    back = site.curve((1, "1-1"))
    assert body_heading(back, 0.5) == pytest.approx(0.5 - math.pi)
    fixed = site.curve((2, "2-1"))
    assert body_heading(fixed, 0.0) == pytest.approx(math.pi / 2)


def test_curves_touching_polygon() -> None:
    site, _ = _one_curve("straight_line", (10.0, 0.0))
    geo = geometry_of(site)
    assert geo.curves_touching(((4, -1), (6, -1), (6, 1), (4, 1))).tolist() == [True]
    assert geo.curves_touching(((4, 1), (6, 1), (6, 2), (4, 2))).tolist() == [False]
    # A thin sliver between two samples still counts.
    assert geo.curves_touching(((5.001, -1), (5.002, -1), (5.002, 1))).tolist() == [True]


def test_empty_map_has_no_bounds() -> None:
    site = parse_map(b"<MAP/>")
    geo = geometry_of(site)
    assert geo.bounds() is None and geo.nearest_point(0, 0) is None
    assert geo.nearest_curve(0, 0) is None


def test_a_map_and_its_geometry_are_freed_without_the_cyclic_collector():
    """The geometry cached on a map holds its element tuples, not the map: a replaced map (700k
    objects for 50k points) is freed by reference counting at once, not at some full collection."""
    import gc
    import weakref

    from kctool.maps.demo_site import synthetic_site

    was = gc.isenabled()
    gc.disable()
    try:
        site = synthetic_site(200, 240)
        geo = geometry_of(site)
        assert geo.curves is site.curves and geo.points is site.points
        gone = weakref.ref(site)
        del site, geo
        assert gone() is None
    finally:
        if was:
            gc.enable()
