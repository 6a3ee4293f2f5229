"""Every command of the registry gets one believable reply; every header exec-code path."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.protocol import actions as A

FORK_UP = {"action_type": A.FORK_LIFT, "action_id": 9, "exec_mode": 1,
           "params": {"height": 0.2, "height_mode": 1, "move": 1}}

#: command → (request body, exec code expected on a ready vehicle standing on point 1)
SAMPLES = {
    0x00: ({"name": "QR_ID", "value": b"\x02"}, 0),
    0x01: ({"name": "QR_ID"}, 0),
    0x02: ({"value_id": 1, "variables": [{"name": "QR_ID", "members": [{"offset": 0, "length": 4}]}]}, 0),
    0x03: ({"variables": [{"name": "IsCarry", "members": [{"offset": 0, "length": 1, "value": 1}]}]}, 0),
    0x11: ({"mode": 1}, 0),
    0x14: ({"x": 1.0, "y": 2.0, "angle": 0.0}, 0x80),  # automatic mode: relocation refused
    0x15: (None, 0),
    0x16: ({"operation": 0, "point_id": "2"}, 0),
    0x17: (None, 0),
    0x1D: (None, 0),
    0x1F: (None, 0),
    0xF0: ({"control": 3}, 0x80),  # no QR task loaded
    0xF1: ({"segments": [{"end_tag_id": 5, "dx": 1000, "speed": 50}]}, 0),
    0xF2: (None, 0),
    0xF5: ({"total_segments": 1, "segments": [{"end_tag_id": 5, "dx": 1000}]}, 0),
    0xF6: ({"total_segments": 1, "segments": [{"end_tag_id": 5, "dx": 1000}]}, 0),
    0xF7: ({"task_sequence": 1, "path_sequence": 0, "control": 3,
            "segments": [{"end_tag_id": 5, "dx": 1000}]}, 0),
    0xF8: (None, 0),
    0xE0: ({"landmarks": [{"segment_id": 1, "length": 100, "speed": 50}],
            "tagmarks": [{"segment_id": 1, "tag_id": 1}, {"segment_id": 1, "tag_id": 2}]}, 0),
    0xE1: ({"control": 3}, 0x80),  # no magnetic task loaded
    0xE2: (None, 0),
    0xE3: ({"segment_id": 1, "start_point_id": 1, "distance": 0.0}, 0),
    0xAE: ({"order_id": 1, "task_key": 1, "navigation_mode": 0,
            "points": [{"sequence": 0, "point_id": 1}, {"sequence": 2, "point_id": 2}],
            "paths": [{"sequence": 1, "path_id": 1}]}, 0),
    0xAF: (None, 0),
    0xB0: (None, 0),
    0xB1: ({"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 1000}], "uuid": "u-1"}, 0),
    0xB2: (FORK_UP, 0),
    0xB7: ({"abilities": [{"ability_type": 1}]}, 0),
    0xB9: ({"vehicles": [{"vertices": [{"x": 100, "y": 100}, {"x": 101, "y": 100}, {"x": 101, "y": 101}]}]}, 0),
    0x70: (None, 0),
    0x71: ({"result": 1, "paths": []}, 0),
}


def test_samples_cover_the_registry():
    assert set(SAMPLES) == {c.code for c in p.REGISTRY}


@pytest.mark.parametrize("cmd", list(p.REGISTRY), ids=lambda c: f"0x{c.code:02X}-{c.key}")
def test_every_command_answered(client, cmd):
    body, expected = SAMPLES[cmd.code]
    pk = client.ask(cmd.code, body)
    assert pk.exec_code == expected, pk.summary()
    assert pk.ok, pk.diagnostics
    if expected == 0 and cmd.reply is None:
        assert pk.header["data_length"] == 0
    if expected == 0 and cmd.reply is not None:
        assert pk.header["data_length"] > 0 and "trailing" not in pk.body
    # the simulator still answers afterwards
    assert client.ask(0x17).exec_code == 0


@pytest.mark.parametrize("cmd", list(p.REGISTRY), ids=lambda c: f"0x{c.code:02X}")
def test_every_command_with_default_body_is_answered(client, cmd):
    """Defaults may be nonsense for a command; the answer must still be a reply with a code."""
    pk = client.ask(cmd.code, {})
    assert pk.exec_code in {c.code for c in p.EXEC_CODES}
    assert pk.ok


def _header_datagram(cmd=0x17, data=b"", **overrides):
    return p.build_datagram(cmd, p.REQUEST, data, sequence=77, overrides=overrides or None)


@pytest.mark.parametrize("overrides, expected", [
    ({"auth_code": b"\x00" * 16}, 0xFF),
    ({"service": 0x11}, 0x02),
    ({"command": 0x55}, 0x03),
    ({"version": 0x02}, 0x04),
    ({"message_type": 0x07}, 0x04),
    ({"data_length": 4}, 0x05),
])
def test_header_exec_codes(client, overrides, expected):
    out = client.send_raw(_header_datagram(**overrides))
    assert len(out) == 1
    pk = p.decode(out[0])
    assert pk.exec_code == expected
    assert pk.header["sequence"] == 77 and pk.header["command"] == overrides.get("command", 0x17)
    assert pk.header["data_length"] == 0


def test_undecodable_body_is_bad_length(client):
    data = p.encode_request(0x16, {"operation": 0, "point_id": "2"}, sequence=5)[:-40]
    data = data[:0x18] + (len(data) - 28).to_bytes(2, "little") + data[0x1A:]  # consistent length, short body
    pk = p.decode(client.send_raw(data)[0])
    assert pk.exec_code == 0x05


def test_too_long_data_area_is_bad_length(client):
    data = _header_datagram(0x17, b"\0" * 600, data_length=600)
    assert p.decode(client.send_raw(data)[0]).exec_code == 0x05


def test_replies_and_short_datagrams_are_ignored(client):
    assert client.send_raw(b"") == []
    assert client.send_raw(b"\x89\xdc") == []
    assert client.send_raw(p.encode_reply(0x17, {}, sequence=3)) == []
    assert client.ask(0x17).exec_code == 0


def test_random_garbage_never_stops_the_core(client):
    rng = __import__("random").Random(4)
    for n in range(300):
        blob = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 80)))
        if n % 3 == 0 and len(blob) >= 28:  # valid header, garbage body
            blob = p.build_datagram(rng.choice([c.code for c in p.REGISTRY]), p.REQUEST, blob[28:])
        for data in client.send_raw(blob):
            assert p.decode(data).is_reply
    assert client.ask(0x17).exec_code == 0


def test_handler_crash_is_answered_0x01(client, monkeypatch):
    from kctool.sim import core

    def boom(req, body):
        raise RuntimeError("bug")

    monkeypatch.setitem(core.HANDLERS, 0x17, boom)
    assert client.ask(0x17).exec_code == 0x01
    monkeypatch.undo()
    assert client.ask(0x17).exec_code == 0


def test_reply_auth_code_is_the_simulators(client):
    pk = client.ask(0x17)
    assert pk.header["auth_code"] == p.SPEC_AUTH_CODE


def test_custom_auth_code(warehouse, make_client):
    from kctool.sim import SimConfig, Simulator

    code = bytes(range(16))
    c = make_client(Simulator(SimConfig(auth_code=code), site=warehouse))
    assert c.code(0x17) == 0xFF
    assert c.code(0x17, auth_code=code) == 0
