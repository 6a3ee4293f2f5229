"""0xAE orders: ids, task keys, even/odd sequence numbers, the join rule; 0xB2 for the active order."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.protocol import actions as A
from kctool.tasks import OrderBuilder, TaskError


def seqs(rows):
    return [r["sequence"] for r in rows]


def test_points_even_paths_odd_and_paths_are_the_route_curves(demo_qr):
    b = OrderBuilder(demo_qr)
    key = b.new_order([1, 3, 15])  # 1 → 2 → 3 along the bottom row, then up to 15
    body = key.body()
    assert (body["order_id"], body["task_key"]) == (1, 1)
    assert [pt["point_id"] for pt in body["points"]] == [1, 2, 3, 15]
    assert seqs(body["points"]) == [0, 2, 4, 6]
    assert seqs(body["paths"]) == [1, 3, 5]
    curves = {(c.start_id, c.end_id): c.id for c in demo_qr.curves}
    assert [pa["path_id"] for pa in body["paths"]] == [curves[(1, 2)], curves[(2, 3)], curves[(3, 15)]]
    wire = p.decode(p.encode_request(0xAE, body, sequence=1))
    assert wire.ok and (wire.body["point_count"], wire.body["path_count"]) == (4, 3)


def test_extend_joins_on_the_last_point_with_its_sequence_number(demo_qr):
    b = OrderBuilder(demo_qr)
    k1 = b.new_order([1, 3])
    k2 = b.extend([15, 16])
    assert (k2.order_id, k2.task_key) == (1, 2)
    assert k2.points[0]["point_id"] == k1.points[-1]["point_id"] == 3
    assert k2.points[0]["sequence"] == k1.points[-1]["sequence"] == 4
    assert seqs(k2.points) == [4, 6, 8] and seqs(k2.paths) == [5, 7]
    k3 = b.extend([3, 2])  # starting at the joining point itself is the same
    assert k3.task_key == 3 and k3.points[0]["point_id"] == 16 and k3.points[0]["sequence"] == 8


def test_order_ids_count_up_and_task_keys_restart(demo_qr):
    b = OrderBuilder(demo_qr)
    assert b.order_id is None
    b.new_order([1, 2])
    b.extend([3])
    k = b.new_order([5, 6])
    assert (k.order_id, k.task_key, k.points[0]["sequence"]) == (2, 1, 0)
    assert b.order_id == 2 and b.task_key == 1


def test_actions_on_points_and_paths(demo_qr):
    b = OrderBuilder(demo_qr)
    k = b.new_order([1, 2])
    k.add_point_action(-1, b.action(A.FORK_LIFT, {"height": 0.8, "height_mode": 1}))
    k.add_path_action(0, b.action(A.TRAY_LIFT, {"move": 2}, exec_mode=1))
    body = k.body()
    (fork,) = body["points"][1]["actions"]
    assert fork["params"] == {"height": 0.8, "height_mode": 1, "move": 1, "task_op": 0}
    (tray,) = body["paths"][0]["actions"]
    assert tray["action_id"] == fork["action_id"] + 1 and tray["exec_mode"] == 1
    back = p.decode(p.encode_request(0xAE, body, sequence=3)).body
    assert back["points"][1]["actions"][0]["params"]["height"] == pytest.approx(0.8)
    with pytest.raises(TaskError, match="move"):
        b.action(A.TRAY_LIFT, {"move": 3})


def test_instant_actions_name_the_active_order(demo_qr):
    b = OrderBuilder(demo_qr)
    with pytest.raises(TaskError, match="no active order"):
        b.pause()
    b.new_order([1, 2])
    b.extend([3])
    pause, resume, cancel = b.pause(stop_now=True), b.resume(), b.cancel()
    assert pause["action_type"] == A.PAUSE and pause["params"] == {"order_id": 1, "stop_now": 1}
    assert resume["params"] == {"order_id": 1, "task_key": 2}
    assert cancel["action_type"] == A.CANCEL and cancel["params"]["stop_now"] == 0
    for body in (pause, resume, cancel):
        assert p.decode(p.encode_request(0xB2, body, sequence=1)).ok


def test_without_a_map_path_ids_are_given():
    b = OrderBuilder()
    k = b.new_order([10, 11, 12], path_ids=[100, 101])
    assert [pa["path_id"] for pa in k.paths] == [100, 101] and seqs(k.paths) == [1, 3]
    with pytest.raises(TaskError, match="path ids"):
        b.extend([13])
    k2 = b.extend([12, 13], path_ids=[102])
    assert seqs(k2.points) == [4, 6]


def test_a_route_too_long_for_one_packet_says_to_extend(demo_qr):
    b = OrderBuilder(demo_qr)
    k = b.new_order([1, 12])  # 12 points, 11 paths: 12 + 240 + 308 bytes
    with pytest.raises(TaskError, match="extend"):
        k.body()
