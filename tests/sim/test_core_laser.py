"""Laser navigation on the core with a driven clock."""

from __future__ import annotations

import math

import pytest

from kctool.sim import SimConfig, Simulator


def test_power_on_relocate_confirm_auto_navigate_complete(cold_sim, make_client):
    c = make_client(cold_sim)
    st = c.ok(0x17)
    assert st["mode"] == 0 and st["task_status"] == 0
    # navigating before confirmation / in manual mode is a state conflict
    assert c.code(0x16, {"operation": 0, "point_id": "3"}) == 0x80
    # relocation only in manual mode: first to automatic → refused
    c.ok(0x11, {"mode": 1})
    assert c.code(0x14, {"x": 10.0, "y": 0.0, "angle": 0.0}) == 0x80
    c.ok(0x11, {"mode": 0})
    c.ok(0x14, {"x": 10.0, "y": 0.0, "angle": 0.0})
    assert c.ok(0x17)["localisation_state"] == 2  # locating
    assert c.code(0x1F) == 0x80  # cannot confirm while locating
    c.advance(1.2)
    st = c.ok(0x17)
    assert st["localisation_state"] == 3 and (st["x"], st["y"]) == (10.0, 0.0)
    c.ok(0x1F)
    assert c.code(0x16, {"operation": 0, "point_id": "5"}) == 0x80  # still manual
    c.ok(0x11, {"mode": 1})
    c.ok(0x16, {"operation": 0, "point_id": "5"})  # point 2 (10, 0) → point 5 (25, 0)
    xs = []
    for _ in range(8):
        c.advance(1.0)
        st = c.ok(0x17)
        xs.append(st["x"])
        assert abs(st["y"]) < 1e-6
    assert xs == sorted(xs) and xs[0] > 10.0  # moving along the route
    assert st["task_status"] == 2 and st["speed"] > 0 and st["target_id"] == 5
    pos = c.ok(0x15)
    assert pos["path_id"] != 0 or pos["point_id"] != 0
    nav = c.ok(0x1D)
    assert nav["passed_points"][0] == 2 and nav["remaining_points"][-1] == 5
    c.advance(10.0)
    st = c.ok(0x17)
    assert st["task_status"] == 4 and st["speed"] == 0
    assert math.isclose(st["x"], 25.0, abs_tol=1e-6)
    nav = c.ok(0x1D)
    assert nav["status"] == 4 and nav["passed_points"] == [2, 3, 4, 5] and nav["remaining_points"] == []
    assert c.ok(0x15)["point_id"] == 5


def test_pause_resume_cancel(client):
    c = client
    assert c.code(0x16, {"operation": 2}) == 0x80  # nothing to pause
    c.ok(0x16, {"operation": 0, "point_id": "8"})
    c.advance(2.0)
    c.ok(0x16, {"operation": 2})
    x = c.ok(0x17)["x"]
    c.advance(3.0)
    st = c.ok(0x17)
    assert st["x"] == x and st["task_status"] == 3
    assert c.code(0x16, {"operation": 2}) == 0x80
    c.ok(0x16, {"operation": 3})
    c.advance(1.0)
    assert c.ok(0x17)["x"] > x
    c.ok(0x16, {"operation": 7})  # cancel at once
    x = c.ok(0x17)["x"]
    c.advance(2.0)
    st = c.ok(0x17)
    assert st["x"] == x and st["task_status"] == 0
    assert c.code(0x16, {"operation": 3}) == 0x80


def test_create_paused_then_resume(client):
    c = client
    c.ok(0x16, {"operation": 4, "point_id": "3"})
    c.advance(2.0)
    assert c.ok(0x17)["task_status"] == 3 and c.ok(0x17)["x"] == 5.0
    c.ok(0x16, {"operation": 3})
    c.advance(20.0)
    assert c.ok(0x17)["task_status"] == 4


def test_cancel_at_next_point(client):
    c = client
    c.ok(0x16, {"operation": 0, "point_id": "8"})
    c.advance(1.5)  # between point 1 (x=5) and 2 (x=10)
    c.ok(0x16, {"operation": 1, "stop_at_next_point": 1})
    c.advance(20.0)
    st = c.ok(0x17)
    assert math.isclose(st["x"], 10.0, abs_tol=1e-6) and st["task_status"] == 0


def test_unknown_target_fails(client):
    assert client.code(0x16, {"operation": 0, "point_id": "99999"}) == 0x01
    assert client.ok(0x17)["task_status"] == 5
    assert client.code(0x16, {"operation": 0, "point_id": "abc"}) == 0x01


def test_forbidden_paths_are_avoided(client, warehouse):
    c = client
    # direct route 1 → 3 uses 1→2→3; forbidding 1→2 must make the vehicle go elsewhere or fail
    normal = warehouse.route(1, 3)
    assert [warehouse.site.curves[i].end_id for i in normal] == [2, 3]
    code = c.code(0x16, {"operation": 0, "point_id": "3", "forbidden_paths": [{"start_id": 1, "end_id": 2}]})
    if code == 0:
        c.advance(1.0)
        assert c.ok(0x1D)["remaining_points"][:1] != [2]
    else:
        assert code == 0x01


def test_specified_path_and_bad_specified_path(client):
    c = client
    assert c.code(0x16, {"operation": 0, "specify_path": 1, "path_points": [1, 3]}) == 0x01  # no 1→3 curve
    c.ok(0x16, {"operation": 0, "specify_path": 1, "point_id": "3", "path_points": [1, 2, 3]})
    assert c.ok(0x1D)["remaining_points"] == [2, 3]
    c.advance(15.0)
    assert c.ok(0x17)["task_status"] == 4 and c.ok(0x15)["point_id"] == 3


def test_to_a_point_on_a_path(client):
    c = client
    c.ok(0x16, {"operation": 0, "mode": 1, "path_start_id": 2, "path_end_id": 3, "target_x": 12.5,
                "target_y": 0.0})
    c.advance(20.0)
    st = c.ok(0x17)
    assert st["task_status"] == 4 and math.isclose(st["x"], 12.5, abs_tol=0.02)
    assert c.ok(0x15)["path_id"] != 0  # stands part-way along the path


def test_free_navigation_and_onto_path(client):
    c = client
    c.ok(0x16, {"operation": 0, "mode": 2, "target_x": 6.0, "target_y": 1.0})
    c.advance(10.0)
    st = c.ok(0x17)
    assert st["task_status"] == 4 and math.isclose(st["y"], 1.0, abs_tol=1e-3)
    assert c.code(0x16, {"operation": 0, "point_id": "3"}) == 0x01  # off the path network
    c.ok(0x16, {"operation": 6, "point_id": "3"})  # onto the path first
    c.advance(30.0)
    assert c.ok(0x17)["task_status"] == 4 and c.ok(0x15)["point_id"] == 3


def test_return_home_is_inactive(client):
    assert client.code(0x16, {"operation": 5}) == 0x01


def test_blocked_and_obstacle_injection(client, sim):
    c = client
    c.ok(0x16, {"operation": 0, "point_id": "8"})
    c.advance(1.0)
    sim.set_blocked(True)
    x = c.ok(0x17)["x"]
    c.advance(2.0)
    st = c.ok(0x17)
    assert st["blocked"] == 1 and st["x"] == x and st["task_status"] == 2
    assert 0x200D in [e["event_code"] for e in c.ok(0xAF)["abnormal_events"]]
    sim.set_blocked(False)
    sim.set_obstacle(True)
    c.advance(1.0)
    st = c.ok(0x17)
    assert st["blocked"] == 0 and 0 < st["speed"] < 0.5
    assert 0x011F in [e["event_code"] for e in c.ok(0xAF)["abnormal_events"]]


def test_battery_drains_while_driving_and_charges_on_a_charge_point(warehouse, make_client):
    charger = sorted(warehouse.charge_point_ids)[0]
    sim = Simulator(SimConfig(ready=True, battery=0.5), site=warehouse)
    c = make_client(sim)
    c.ok(0x16, {"operation": 0, "point_id": str(charger)})
    b0 = c.ok(0x17)["battery"]
    c.advance(5.0)
    st = c.ok(0x17)
    assert st["battery"] < b0 and st["current"] < 0 and st["charging"] == 0
    c.run_until(lambda: c.ok(0x17)["task_status"] == 4)
    low = c.ok(0x17)["battery"]
    c.advance(10.0)
    st = c.ok(0x17)
    assert st["charging"] == 1 and st["battery"] > low and st["current"] > 0
    assert c.ok(0xAF)["battery"]["charge_state"] == 1


def test_switching_to_manual_while_driving_conflicts(client):
    client.ok(0x16, {"operation": 0, "point_id": "8"})
    client.advance(0.5)
    assert client.code(0x11, {"mode": 0}) == 0x80


def test_traffic_control_asks_for_each_path(client):
    c = client
    c.ok(0x16, {"operation": 0, "point_id": "3", "traffic_control": 1})
    c.advance(2.0)
    st = c.ok(0x17)
    assert st["x"] == 5.0 and st["traffic_controlled"] == 1
    req = c.ok(0x70)
    assert req["request"] == 1 and req["paths"][0]["end_point_id"] == 2
    c.ok(0x71, {"result": 0, "paths": req["paths"]})  # refused: still waiting
    c.advance(1.0)
    assert c.ok(0x17)["x"] == 5.0
    c.ok(0x71, {"result": 1, "paths": req["paths"]})
    c.advance(6.0)  # drives to point 2, then asks for 2→3
    req = c.ok(0x70)
    assert req["request"] == 1 and req["paths"][0]["end_point_id"] == 3
    assert math.isclose(c.ok(0x17)["x"], 10.0, abs_tol=1e-6)
    c.ok(0x71, {"result": 1, "paths": req["paths"]})
    c.advance(6.0)
    assert c.ok(0x17)["task_status"] == 4 and c.ok(0x70)["request"] == 0


@pytest.mark.shared
def test_field_map_navigation(field_map_path, make_client):
    sim = Simulator(SimConfig(ready=True, map_path=field_map_path))
    c = make_client(sim)
    assert c.ok(0x15)["point_id"] == 1
    c.ok(0x16, {"operation": 0, "point_id": "3"})
    c.run_until(lambda: c.ok(0x17)["task_status"] == 4)
    st = c.ok(0x17)
    assert math.isclose(st["x"], sim.site.point(3).x, abs_tol=1e-6)
    assert c.ok(0x1D)["passed_points"] == [1, 2, 3]


def test_time_scale_speeds_motion(warehouse, make_client):
    fast = make_client(Simulator(SimConfig(ready=True, time_scale=10.0), site=warehouse))
    fast.ok(0x16, {"operation": 0, "point_id": "5"})
    fast.advance(2.1)
    assert fast.ok(0x17)["task_status"] == 4
