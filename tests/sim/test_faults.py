"""Fault injection, observable on the core (in-memory) with a driven clock."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.sim import FaultConfig


def _send(c, cmd=0x17, seq=1):
    return c.sim.receive_datagram(p.encode_request(cmd, sequence=seq), ("h", 1), c.now)


def test_drop_all(client):
    client.sim.set_faults(drop=100)
    assert _send(client) == [] and client.sim.handle_timer(client.now + 1) == []
    client.sim.set_faults(drop=0)
    assert len(_send(client)) == 1


def test_duplicate_all(client):
    client.sim.set_faults(duplicate=100)
    out = _send(client, seq=9)
    assert len(out) == 2 and out[0].data == out[1].data
    assert p.decode(out[0].data).header["sequence"] == 9


def test_big_endian_length(client):
    client.sim.set_faults(big_endian_length=True)
    data = _send(client)[0].data
    n = len(data) - 28
    assert data[0x18:0x1A] == n.to_bytes(2, "big") != n.to_bytes(2, "little")
    assert any(d.code == "big-endian-length" for d in p.decode(data).diagnostics)


def test_delay_releases_on_the_timer(client):
    client.sim.set_faults(delay_ms=300)
    assert _send(client) == []
    assert client.sim.next_timer() == pytest.approx(client.now + 0.3)
    assert client.sim.handle_timer(client.now + 0.2) == []
    assert len(client.sim.handle_timer(client.now + 0.31)) == 1


def test_reorder_swaps_neighbours(client):
    client.sim.set_faults(reorder=100)
    out = _send(client, seq=1) + _send(client, seq=2)
    seqs = [p.decode(o.data).header["sequence"] for o in out]
    assert seqs == [2, 1]


def test_corrupt_changes_bytes(client):
    clean = _send(client)[0].data
    client.sim.set_faults(corrupt=100)
    bad = _send(client)[0].data
    assert len(bad) == len(clean)
    diff = [i for i in range(len(bad)) if bad[i] != clean[i]]
    assert len(diff) == 1 and bin(bad[diff[0]] ^ clean[diff[0]]).count("1") == 1


def test_bad_fault_settings():
    with pytest.raises(LocalProtocolError):
        FaultConfig(drop=150)
    with pytest.raises(LocalProtocolError):
        FaultConfig().changed(nonsense=1)


def test_control_commands(sim):
    from kctool.sim import control

    assert "drop=40" in control(sim, "drop 40")
    assert "delay_ms=10" in control(sim, "delay 10")
    control(sim, "faults off")
    assert sim.faults.config == FaultConfig()
    control(sim, "block on")
    assert sim.vehicle.blocked
    control(sim, "battery 25")
    assert sim.vehicle.battery.level == 0.25
    control(sim, "var QR_ID 7")
    assert sim.vehicle.variables.get("QR_ID").value() == 7
    control(sim, "place 3")
    assert sim.vehicle.point_id == 3
    assert "point=3" in control(sim, "status")
    with pytest.raises(LocalProtocolError):
        control(sim, "fly away")
    with pytest.raises(LocalProtocolError):
        control(sim, "drop lots")
