"""The Qt-free parts of the map canvas: request bodies from picks, reply bodies to vehicle
updates, the trail ring buffer."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.maps import RouteError, load_map
from kctool.resources import resource_path
from kctool.tasks import targets
from kctool.ui.map.status import read_status, task_status_text
from kctool.ui.map.trail import Trail


@pytest.fixture(scope="module")
def site():  # noqa: ANN201
    return load_map(resource_path("maps", "demo-warehouse.xmap"))


def roundtrip(code: int, body: dict) -> dict:
    return p.decode(p.encode_request(code, body)).body


def test_the_pure_modules_import_no_qt() -> None:
    code = ("import sys, kctool.tasks.targets, kctool.ui.map.status, kctool.ui.map.trail, "
            "kctool.ui.map.style; "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('PySide6', 'pyqtgraph', 'shiboken6')]; "
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_navigate_to_point_body_is_mode_0_with_the_id_as_text() -> None:
    body = roundtrip(0x16, targets.navigate_to_point_body(42))
    assert (body["operation"], body["mode"], body["specify_path"]) == (0, 0, 0)
    assert body["point_id"] == "42"


def test_specified_path_routes_between_clicks_and_lists_adjacent_points(site) -> None:  # noqa: ANN001
    full = targets.expand_path(site, [1, 4])
    assert full[0] == 1 and full[-1] == 4 and len(full) >= 3
    for a, b in zip(full, full[1:]):
        assert site.curves_between(a, b), (a, b)
    body = roundtrip(0x16, targets.specified_path_body(full))
    assert body["specify_path"] == 1 and body["mode"] == 0
    assert body["path_points"] == full and body["path_point_count"] == len(full)
    assert body["point_id"] == str(full[-1])


def test_point_on_path_body_is_mode_1(site) -> None:  # noqa: ANN001
    curve = site.curves[0]
    body = roundtrip(0x16, targets.point_on_path_body(curve, 7.5, 0.25, 0.5))
    assert body["mode"] == 1
    assert (body["path_start_id"], body["path_end_id"]) == (curve.start_id, curve.end_id)
    assert body["target_x"] == pytest.approx(7.5) and body["target_theta"] == pytest.approx(0.5)


def test_relocate_body(site) -> None:  # noqa: ANN001
    body = roundtrip(0x14, targets.relocate_body(1.25, -2.5, math.pi / 3))
    assert body == {"x": 1.25, "y": -2.5, "angle": pytest.approx(math.pi / 3)}


def test_order_from_points_numbers_points_even_paths_odd_with_routed_curve_ids(site) -> None:  # noqa: ANN001
    clicks = [1, 3, 3, 136]
    body = targets.order_from_points(site, clicks)
    routed = targets.route_through(site, clicks)
    decoded = roundtrip(0xAE, body)
    points, paths = decoded["points"], decoded["paths"]
    assert [q["point_id"] for q in points] == list(routed.points)
    assert [q["sequence"] for q in points] == list(range(0, 2 * len(points), 2))
    assert [q["sequence"] for q in paths] == list(range(1, 2 * len(paths), 2))
    assert len(paths) == len(points) - 1
    assert decoded["point_count"] == len(points) and decoded["path_count"] == len(paths)
    for i, path in enumerate(paths):  # each path joins the points numbered around it
        curve = routed.curves[i]
        assert path["path_id"] == curve.id
        assert (curve.start_id, curve.end_id) == (points[i]["point_id"], points[i + 1]["point_id"])
    assert {1, 3, 136} <= {q["point_id"] for q in points}


def test_a_long_order_exceeds_the_512_byte_data_area(site) -> None:  # noqa: ANN001
    # 12 + 20 bytes a point + 28 a path: eleven points (ten paths) fit exactly. The builder does not split orders;
    # the codec refuses, which the caller shows.
    body = targets.order_from_points(site, [1, 19])
    assert len(body["points"]) > 11
    with pytest.raises(LocalProtocolError):
        p.encode_request(0xAE, body)


def test_order_errors(site) -> None:  # noqa: ANN001
    with pytest.raises(RouteError):
        targets.order_from_points(site, [1, 999_999])
    with pytest.raises(ValueError):
        targets.order_from_points(site, [])
    single = targets.order_from_points(site, [5])
    assert single["points"] == [{"sequence": 0, "point_id": 5}] and single["paths"] == []
    p.encode_request(0xAE, single)


def test_spot_on_curve_gives_the_tangent(site) -> None:  # noqa: ANN001
    a, b = site.point(1), site.point(2)  # a straight road along x
    spot = targets.spot_on_curve(site, (a.x + b.x) / 2, a.y + 0.3)
    assert spot is not None and {spot.curve.start_id, spot.curve.end_id} == {1, 2}
    assert spot.y == pytest.approx(a.y, abs=1e-6) and spot.distance == pytest.approx(0.3, abs=1e-3)
    heading = math.atan2(site.point(spot.curve.end_id).y - site.point(spot.curve.start_id).y,
                         site.point(spot.curve.end_id).x - site.point(spot.curve.start_id).x)
    assert spot.theta == pytest.approx(heading)


# -- reply bodies -------------------------------------------------------------------------------
def decoded_reply(code: int, body: dict) -> dict:
    return p.decode(p.encode_reply(code, body)).body


def test_read_position_and_run_status() -> None:
    u = read_status(0x15, decoded_reply(0x15, {"x": 1.0, "y": 2.0, "angle": 0.5, "confidence": 0.9}))
    assert u.pose == (1.0, 2.0, 0.5) and u.confidence == pytest.approx(0.9) and u.route is None
    u = read_status(0x17, decoded_reply(0x17, {"x": 3.0, "y": 4.0, "angle": -1.0, "confidence": 0.5,
                                               "task_status": 2, "target_id": 7}))
    assert u.pose == (3.0, 4.0, -1.0) and u.task_status == 2 and u.target_id == 7
    assert u.confidence == pytest.approx(0.5)
    assert task_status_text(2) == "heading to the target"
    assert task_status_text(2, "zh") == "正在前往导航点"


def test_read_nav_status_drops_unused_slots() -> None:
    u = read_status(0x1D, decoded_reply(0x1D, {"passed_points": [1, 2, 0], "remaining_points": [3, 4]}))
    assert u.route == ((1, 2), (3, 4)) and u.pose is None


def test_read_agv_status() -> None:
    body = decoded_reply(0xAF, {
        "location": {"x": 5.0, "y": 6.0, "theta": 0.25, "last_point_id": 2, "confidence": 87},
        "task": {"order_id": 1, "points": [{"sequence": 4, "id": 4}, {"sequence": 2, "id": 3}]},
    })
    u = read_status(0xAF, body)
    assert u.pose == pytest.approx((5.0, 6.0, 0.25))
    assert u.confidence == pytest.approx(0.87)
    assert u.route == ((2,), (3, 4))
    with pytest.raises(ValueError):
        read_status(0x11, {})


# -- trail --------------------------------------------------------------------------------------
def test_trail_ring_buffer_keeps_the_newest_and_drops_the_old() -> None:
    t = Trail(capacity=5, max_age=30.0, min_step=0.01)
    for i in range(8):
        t.add(float(i), float(i), 0.0)
    s = t.samples(now=8.0)
    assert len(t) == 5 and list(s[:, 1]) == [3.0, 4.0, 5.0, 6.0, 7.0]
    assert list(t.samples(now=36.5)[:, 1]) == [7.0]  # only the last is younger than 30 s
    t.add(9.0, 7.001, 0.0)  # standing still: replaces, takes no slot
    assert len(t) == 5 and t.samples(9.0)[-1, 0] == 9.0
