"""Dispatch: orders and their rules, actions, loads, subscriptions, instant actions."""

from __future__ import annotations

import pytest

from kctool.protocol import actions as A
from kctool.protocol import events as E


def fork(action_id, move=1, height=0.5, exec_mode=1):
    return {"action_type": A.FORK_LIFT, "action_id": action_id, "exec_mode": exec_mode,
            "params": {"height": height, "height_mode": 1, "move": move}}


def order(points, paths=None, order_id=1, task_key=1, base=0, actions=None):
    """points: ids; paths: curve ids between them (default: the curve ids of the demo's
    east-west road, point k → k+1 is curve id k)."""
    paths = paths if paths is not None else [points[i] for i in range(len(points) - 1)]
    pts = [{"sequence": base + 2 * i, "point_id": pid, "actions": (actions or {}).get(pid, [])}
           for i, pid in enumerate(points)]
    pas = [{"sequence": base + 2 * j + 1, "path_id": cid} for j, cid in enumerate(paths)]
    return {"order_id": order_id, "task_key": task_key, "navigation_mode": 0, "points": pts, "paths": pas}


def events(c):
    return [e["event_code"] for e in c.ok(0xAF)["abnormal_events"]]


def test_order_with_fork_lift_executes_and_shows_in_0xaf(client):
    c = client
    c.ok(0xAE, order([1, 2, 3], actions={3: [fork(77)]}))
    st = c.ok(0xAF)
    assert st["task"]["order_id"] == 1 and st["running"]["agv_state"] == 1
    assert [p["id"] for p in st["task"]["points"]] == [2, 3] and [p["sequence"] for p in st["task"]["paths"]] == [1, 3]
    assert {"action_id": 77, "state": 0} in st["actions"]  # waiting
    c.advance(6.0)
    st = c.ok(0xAF)
    assert st["location"]["last_point_id"] == 2 and st["location"]["point_sequence"] == 2
    assert [p["id"] for p in st["task"]["points"]] == [3]
    c.advance(5.0)  # at point 3: lifting 0.5 m at 0.2 m/s
    st = c.ok(0xAF)
    assert {"action_id": 77, "state": 2} in st["actions"] and st["running"]["agv_state"] == 1
    assert c.ok(0xB0)["loads"][0]["state"] == 0
    c.advance(3.0)
    st = c.ok(0xAF)
    assert {"action_id": 77, "state": 3} in st["actions"]
    assert st["running"]["agv_state"] == 0 and st["task"]["points"] == []
    loads = c.ok(0xB0)["loads"]
    assert loads[0]["state"] == 1 and loads[0]["load_id"] == "LOAD-3"
    assert c.sim.vehicle.variables.get("IsCarry").value() == 1


def test_task_key_extension_joins_at_the_last_sequence(client):
    c = client
    c.ok(0xAE, order([1, 2]))
    c.ok(0xAE, order([2, 3, 4], task_key=2, base=2))
    st = c.ok(0xAF)
    assert st["task"]["task_key"] == 2 and [p["id"] for p in st["task"]["points"]] == [2, 3, 4]
    c.run_until(lambda: c.ok(0xAF)["running"]["agv_state"] == 0)
    assert c.ok(0x15)["point_id"] == 4 and c.ok(0xAF)["location"]["point_sequence"] == 6
    # after completion, the same order can still be extended
    c.ok(0xAE, order([4, 5], task_key=3, base=6))
    c.run_until(lambda: c.ok(0x15)["point_id"] == 5)


@pytest.mark.parametrize("first, second, event", [
    (None, order([1, 2], task_key=2), E.TASK_KEY_SEQUENCE_ERROR),  # a new order must start at key 1
    (None, order([1, 2], base=2), E.POINT_SEQUENCE_ERROR),  # … at sequence 0
    (None, {**order([1, 2]), "paths": [{"sequence": 2, "path_id": 1}]}, E.PATH_SEQUENCE_ERROR),
    (None, {**order([1, 2]), "points": [{"sequence": 0, "point_id": 1}, {"sequence": 3, "point_id": 2}]},
     E.POINT_SEQUENCE_ERROR),
    (None, order([2, 3]), E.TASK_JUNCTION_MISMATCH),  # the vehicle stands on 1
    (None, order([1, 9999]), E.TASK_POINT_UNREACHABLE),
    (None, order([1, 2], paths=[2]), E.TASK_POINT_UNREACHABLE),  # curve 2 does not join 1 → 2
    (None, {**order([1, 2]), "navigation_mode": 1,  # free navigation: unsupported
            "points": [{"sequence": 0, "dynamic_kind": 1, "target": {"x": 1.0, "y": 2.0}}]}, E.TASK_POINT_UNREACHABLE),
    (order([1, 2]), order([2, 3], task_key=3, base=2), E.TASK_KEY_SEQUENCE_ERROR),
    (order([1, 2]), order([2, 3], task_key=2, base=4), E.POINT_SEQUENCE_ERROR),
    (order([1, 2]), order([3, 4], task_key=2, base=2), E.TASK_JUNCTION_MISMATCH),
])
def test_order_rule_violations_raise_events(client, first, second, event):
    c = client
    if first is not None:
        c.ok(0xAE, first)
    assert c.code(0xAE, second) == 0x01
    assert event in events(c)


def test_stale_order_id_and_new_order_while_running(client):
    c = client
    c.ok(0xAE, order([1, 2], order_id=5))
    assert c.code(0xAE, order([1, 2], order_id=6)) == 0x80  # still running order 5
    c.run_until(lambda: c.ok(0xAF)["running"]["agv_state"] == 0)
    assert c.code(0xAE, order([2, 3], order_id=4)) == 0x01 and E.WRONG_TASK in events(c)
    c.ok(0xAE, order([2, 3], order_id=6, paths=[2]))
    assert E.WRONG_TASK not in events(c)  # cleared by the accepted order


def test_target_point_navigation_routes_itself(client):
    c = client
    body = {"order_id": 1, "task_key": 1, "navigation_mode": 2,
            "points": [{"sequence": 0, "point_id": 1}, {"sequence": 2, "point_id": 4}], "paths": []}
    c.ok(0xAE, body)
    c.run_until(lambda: c.ok(0xAF)["running"]["agv_state"] == 0)
    assert c.ok(0x15)["point_id"] == 4


def test_order_needs_a_confirmed_position(cold_sim, make_client):
    c = make_client(cold_sim)
    assert c.code(0xAE, order([1, 2])) == 0x80
    assert c.ok(0xAF)["running"]["agv_state"] == 3


def test_instant_actions_pause_resume_cancel(client):
    c = client
    c.ok(0xAE, order([1, 2, 3, 4]))
    c.advance(2.0)
    c.ok(0xB2, {"action_type": A.PAUSE, "action_id": 1, "params": {"order_id": 1, "stop_now": 1}})
    x = c.ok(0x17)["x"]
    c.advance(2.0)
    assert c.ok(0x17)["x"] == x and c.ok(0xAF)["running"]["agv_state"] == 2
    assert c.code(0xB2, {"action_type": A.RESUME, "action_id": 2, "params": {"order_id": 1, "task_key": 5}}) == 0x01
    assert 0x3008 in events(c)
    c.ok(0xB2, {"action_type": A.RESUME, "action_id": 3, "params": {"order_id": 1, "task_key": 1}})
    c.advance(1.0)
    assert c.ok(0x17)["x"] > x
    c.ok(0xB2, {"action_type": A.CANCEL, "action_id": 4, "params": {"order_id": 1, "stop_now": 0}})
    c.advance(10.0)
    st = c.ok(0xAF)
    assert st["running"]["agv_state"] == 0 and st["task"]["points"] == []
    assert c.ok(0x15)["point_id"] in (2, 3)  # stopped at the next point, not at 4
    assert c.code(0xB2, {"action_type": A.PAUSE, "action_id": 5, "params": {"order_id": 9}}) == 0x01


def test_instant_fork_and_tray_lift(client):
    c = client
    c.ok(0xB2, fork(40, height=0.2))
    c.advance(0.5)
    assert {"action_id": 40, "state": 2} in c.ok(0xAF)["actions"]
    c.advance(1.0)
    assert {"action_id": 40, "state": 3} in c.ok(0xAF)["actions"]
    assert c.ok(0xB0)["loads"][0]["state"] == 1
    c.ok(0xB2, fork(41, move=2, height=0.0))
    c.advance(2.0)
    assert c.ok(0xB0)["loads"][0]["state"] == 0
    c.ok(0xB2, {"action_type": A.TRAY_LIFT, "action_id": 42, "params": {"move": 1}})
    c.advance(2.5)
    assert {"action_id": 42, "state": 3} in c.ok(0xAF)["actions"] and c.ok(0xB0)["loads"][0]["state"] == 1


def test_subscription_pushes_at_interval_and_stops_after_duration(client):
    c = client
    body = c.ok(0xB1, {"subscriptions": [{"command": 0xAF, "interval": 200, "duration": 1000},
                                         {"command": 0xB0, "interval": 500, "duration": 1000}], "uuid": "abc"})
    assert body == {"uuid": "abc", "errcode": 0}
    c.advance(3.0, step=0.05)
    af = [pk for pk in c.pushed if pk.header["command"] == 0xAF]
    b0 = [pk for pk in c.pushed if pk.header["command"] == 0xB0]
    assert len(af) == 5 and len(b0) == 2
    assert all(pk.is_reply and pk.exec_code == 0 and pk.ok for pk in af + b0)
    # renewing extends it
    c.pushed.clear()
    c.ok(0xB1, {"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 500}], "uuid": "abc"})
    c.advance(0.3, step=0.05)
    c.ok(0xB1, {"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 500}], "uuid": "abc"})
    c.advance(1.0, step=0.05)
    assert 7 <= len(c.pushed) <= 9
    assert c.sim.next_timer() is None


def test_subscription_of_a_non_pushable_command_fails(client):
    body = client.ok(0xB1, {"subscriptions": [{"command": 0x17, "interval": 100, "duration": 100}]}, unchecked=True)
    assert body["errcode"] == 1


def test_pushes_go_to_the_subscriber(client):
    from kctool import protocol as p

    data = p.encode_request(0xB1, {"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 300}]})
    client.sim.receive_datagram(data, ("10.0.0.9", 5555), client.now, via=1)
    out = client.sim.handle_timer(client.now + 0.1)
    assert out and out[0].addr == ("10.0.0.9", 5555) and out[0].via == 1


def test_abilities_reflected(client):
    assert client.ok(0xAF)["running"]["ability_configured"] == 0
    client.ok(0xB7, {"abilities": [{"ability_type": 1}]})
    assert client.ok(0xAF)["running"]["ability_configured"] == 1


def test_nearby_vehicle_on_the_route_blocks(client):
    c = client
    c.ok(0xAE, order([1, 2, 3]))
    c.advance(1.0)
    c.ok(0xB9, {"vehicles": [{"vertices": [{"x": 7.0, "y": -0.5}, {"x": 8.0, "y": -0.5},
                                           {"x": 8.0, "y": 0.5}, {"x": 7.0, "y": 0.5}]}]})
    c.advance(2.0)
    x = c.ok(0x17)["x"]
    c.advance(1.0)
    st = c.ok(0x17)
    assert st["blocked"] == 1 and st["x"] == x and x < 7.0
    c.advance(6.0)  # the outline was not renewed: it expires
    assert c.ok(0x17)["x"] > x
