"""Magnetic navigation: task, control, status, relocation."""

from __future__ import annotations


def _task(n=2):
    landmarks = [{"segment_id": i + 1, "length": 500, "speed": 100} for i in range(n)]
    tagmarks = []
    for i in range(n):
        tagmarks += [{"segment_id": i + 1, "tag_id": i + 1}, {"segment_id": i + 1, "tag_id": i + 2}]
    return {"landmarks": landmarks, "tagmarks": tagmarks}


def test_task_progresses(client):
    c = client
    c.ok(0xE0, _task(2))  # map points 1 → 2 → 3 are joined by curves: driven on the map
    assert c.ok(0xE2)["nav_status"] == 0
    c.ok(0xE1, {"control": 3})
    c.advance(2.0)
    st = c.ok(0xE2)
    assert st["nav_status"] == 2 and st["segment_id"] == 1 and 150 < st["distance"] < 250
    assert st["path_start_id"] == 1
    c.ok(0xE1, {"control": 0})
    d = c.ok(0xE2)["distance"]
    c.advance(1.0)
    assert c.ok(0xE2)["nav_status"] == 1 and c.ok(0xE2)["distance"] == d
    c.ok(0xE1, {"control": 1})
    c.advance(15.0)
    st = c.ok(0xE2)
    assert st["nav_status"] == 4 and st["segment_id"] == 2 and st["tag_detected"] == 1
    assert c.ok(0x15)["point_id"] == 3


def test_dead_reckoning_without_map_tags(client):
    c = client
    c.ok(0xE0, {"landmarks": [{"segment_id": 7, "length": 300, "speed": 100}],
                "tagmarks": [{"segment_id": 7, "tag_id": 9001}, {"segment_id": 7, "tag_id": 9002}]})
    c.ok(0xE1, {"control": 3})
    c.advance(5.0)
    st = c.ok(0x17)
    assert abs(st["x"] - 8.0) < 1e-6  # 3 m straight ahead of point 1 (5, 0)


def test_task_errors(client):
    assert client.code(0xE0, {"landmarks": []}) == 0x01
    assert client.code(0xE0, {"landmarks": [{"segment_id": 1}], "tagmarks": [{"segment_id": 2, "tag_id": 1}]}) == 0x01
    client.ok(0xE0, _task(1))
    client.ok(0xE1, {"control": 3})
    assert client.code(0xE0, _task(1)) == 0x80


def test_relocation(client):
    c = client
    assert c.ok(0xE3, {"segment_id": 2, "start_point_id": 2, "distance": 200.0, "heading": 0})["status"] == 0
    assert c.ok(0xE2)["localisation_state"] == 2
    c.advance(1.5)
    st = c.ok(0xE2)
    assert st["localisation_state"] == 3
    assert abs(c.ok(0x17)["x"] - 12.0) < 0.05
    assert c.ok(0xE3, {"start_point_id": 9999})["status"] == 1
