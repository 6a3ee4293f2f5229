"""Live vehicles on the map: footprint, trail, route, and decoded reply bodies."""

from __future__ import annotations

import math

import pytest
from mapcanvas_helpers import viewport_pos

from kctool import protocol as p


def reply(code: int, body: dict) -> dict:
    return p.decode(p.encode_reply(code, body)).body


def test_update_vehicle_moves_the_marker(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.update_vehicle("AGV-1", 10.0, 5.0, 0.5, confidence=0.93, task_status=2)
    item = v.vehicle_item("AGV-1")
    assert (item.x, item.y, item.theta) == (10.0, 5.0, 0.5)
    before = item.mapToScene(item.boundingRect().center())
    v.update_vehicle("AGV-1", 20.0, 5.0, math.pi)
    after = item.mapToScene(item.boundingRect().center())
    assert after.x() > before.x()  # it moved right on screen
    assert item.boundingRect().contains(item.mapFromScene(v.view_box.mapViewToScene(
        v.view_box.mapSceneToView(after))))
    assert "93%" in item.text and "heading to the target" in item.text  # kept from before
    assert item.text.startswith("AGV-1")
    v.grab()


def test_vehicles_get_distinct_colours_and_can_be_removed(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.update_vehicle(1, 0, 0, 0)
    v.update_vehicle(2, 5, 0, 0, label="Forklift 2")
    assert v.vehicle_item(1).colour != v.vehicle_item(2).colour
    assert v.vehicle_item(2).text == "Forklift 2"
    v.remove_vehicle(1)
    assert v.vehicle_ids() == [2] and v.vehicle_item(1) is None


def test_trail_grows_and_fades_after_30_seconds(warehouse_view, clock) -> None:  # noqa: ANN001
    v = warehouse_view
    for i in range(10):
        clock.now += 1.0
        v.update_vehicle("a", float(i), 0.0, 0.0)
    trail = v.vehicle_trail("a")
    assert len(trail.trail.samples(clock.now)) == 10
    assert not trail.boundingRect().isEmpty()
    clock.now += 25.5
    assert len(trail.trail.samples(clock.now)) == 5  # the first five are now > 30 s old
    v.grab()


def test_set_route_highlights_passed_and_remaining(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_route("a", [1, 2], [3, 4])
    route = v.vehicle_route("a")
    assert route.passed_ids == (1, 2) and route.remaining_ids == (3, 4)
    assert tuple(route.passed[0]) == (v.site.point(1).x, v.site.point(1).y)
    assert tuple(route.remaining[-1]) == pytest.approx((v.site.point(4).x, v.site.point(4).y))
    assert tuple(route.remaining[0]) == pytest.approx(tuple(route.passed[-1]))  # continuous
    v.set_route("a", [], [])
    assert len(route.passed) == 0 and len(route.remaining) == 0


def test_apply_status_reads_the_four_replies(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.apply_status("k", 0x15, reply(0x15, {"x": 1.0, "y": 2.0, "angle": 0.1, "confidence": 0.8}))
    assert (v.vehicle_item("k").x, v.vehicle_item("k").y) == (1.0, 2.0)
    v.apply_status("k", 0x17, reply(0x17, {"x": 3.0, "y": 2.0, "angle": 0.2, "task_status": 2,
                                            "confidence": 0.75}))
    item = v.vehicle_item("k")
    assert item.x == 3.0 and "75%" in item.text and "heading to the target" in item.text
    v.apply_status("k", 0x1D, reply(0x1D, {"status": 2, "passed_points": [1],
                                            "remaining_points": [2, 3]}))
    assert v.vehicle_route("k").remaining_ids == (2, 3)
    v.apply_status("k", 0xAF, reply(0xAF, {
        "location": {"x": 7.5, "y": 0.0, "theta": 0.0, "last_point_id": 2, "confidence": 90},
        "task": {"order_id": 1, "points": [{"sequence": 2, "id": 3}, {"sequence": 4, "id": 4}]}}))
    assert item.x == 7.5 and "90%" in item.text
    assert v.vehicle_route("k").passed_ids == (2,) and v.vehicle_route("k").remaining_ids == (3, 4)
    with pytest.raises(ValueError):
        v.apply_status("k", 0x11, {})


def test_layer_switches_hide_vehicle_parts(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.update_vehicle("a", 1, 1, 0)
    v.set_route("a", [1], [2])
    v.set_layer_visible("trail", False)
    assert not v.vehicle_trail("a").isVisible() and v.vehicle_item("a").isVisible()
    v.set_layer_visible("route", False)
    assert not v.vehicle_route("a").isVisible()
    v.update_vehicle("b", 2, 2, 0)  # a new vehicle honours the switches too
    assert not v.vehicle_trail("b").isVisible()
    assert viewport_pos(v, 1, 1) is not None
