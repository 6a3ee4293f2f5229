"""The simulator never goes mute and never lies (issue 14 §1), in process.

Every case below stopped or poisoned the simulator before: a state no reply can carry, a
request answered "failed" yet carried out, one bad value breaking every later read. Each
test checks the refusal, that nothing changed, and that every status reply still answers.
The fuzz at the end sends valid-header requests for every command with mutated bodies
(non-finite floats, out-of-range codes) and requires zero logged errors.
KCTOOL_FUZZ_SCALE multiplies its count (nightly: KCTOOL_FUZZ_SCALE=40).
"""

from __future__ import annotations

import logging
import math
import os
import random
import struct

import pytest

from kctool import protocol as p
from kctool.protocol.header import ExecCode
from kctool.sim import SimConfig, Simulator
from kctool.sim.guard import REPORTS

SCALE = float(os.environ.get("KCTOOL_FUZZ_SCALE", "1"))
ADDR = ("127.0.0.1", 40001)


def _core_client_class():
    """The simulator tests' in-memory client (tests/sim/conftest.py), loaded by path."""
    import importlib.util
    import sys
    from pathlib import Path

    name = "kctool_sim_test_helpers"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(__file__).parent.parent / "sim" / "conftest.py")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name].CoreClient


CoreClient = _core_client_class()


@pytest.fixture(scope="module")
def warehouse():
    from kctool.sim import SiteView

    return SiteView.load()


@pytest.fixture
def client(warehouse):
    return CoreClient(Simulator(SimConfig(ready=True, seed=1), site=warehouse))


@pytest.fixture
def errors(caplog):
    """Records at ERROR or above from the simulator (log.exception included)."""
    caplog.set_level(logging.INFO, logger="kctool.sim")
    return lambda: [r for r in caplog.records if r.name.startswith("kctool.sim") and r.levelno >= logging.ERROR]


def _all_reports_answer(c) -> None:
    for code in REPORTS:
        pk = c.ask(code)
        assert pk.exec_code == 0 and pk.ok, (hex(code), pk.exec_code, pk.diagnostics)


def _unchecked(c, command, body) -> p.Packet:
    return c.ask(command, body, unchecked=True)


def test_relocating_far_beyond_a_float_is_refused_and_pushes_keep_coming(client, errors):
    c = client
    c.ok(0x11, {"mode": 0})
    before = c.sim.vehicle.pose
    assert c.code(0x14, {"x": 1e300, "y": 0.0, "angle": 0.0}) == ExecCode.FAILED
    assert c.sim.vehicle.pose == before and c.sim.vehicle.confirmed  # nothing changed
    sub = c.ok(0xB1, {"uuid": "u", "subscriptions": [{"command": 0xAF, "interval": 100, "duration": 5000}]})
    assert sub["errcode"] == 0
    c.advance(1.0)
    assert len([pk for pk in c.pushed if pk.header["command"] == 0xAF]) >= 8
    _all_reports_answer(c)
    assert errors() == []


def test_a_broken_state_never_stops_the_timer(client, errors, caplog):
    """Even if the state were broken behind the guard's back, timers and requests go on."""
    c = client
    c.ok(0xB1, {"uuid": "u", "subscriptions": [{"command": 0xAF, "interval": 100, "duration": 5000}]})
    c.sim.vehicle.pose = type(c.sim.vehicle.pose)(1e300, 0.0, 0.0)  # what 0x14 used to accept
    c.advance(1.0)  # pushes fail: logged once, skipped; the loop goes on
    assert c.ask(0xAF).exec_code == ExecCode.FAILED  # answered, with a logged reason
    assert c.ask(0x17).exec_code == 0  # a DOUBLE carries it
    failures = [r for r in errors() if "push failed" in r.getMessage()]
    assert len(failures) == 1  # logged once, not per tick


def test_f5_with_an_angle_flag_it_cannot_echo_is_refused_and_loads_nothing(client):
    c = client
    body = {"total_segments": 1, "angle_limit_enabled": 2, "angle_limit": 0, "segment_offset": 0,
            "segments": [{"end_tag_id": 1, "segment_id": 1}]}
    assert _unchecked(c, 0xF5, body).exec_code == ExecCode.FAILED
    assert c.sim.vehicle.task is None and c.sim.controller.f5.segments == []
    assert c.code(0xF0, {"control": 3}) == ExecCode.CONFLICT  # no task to start
    assert c.sim.vehicle.task is None and c.ok(0x17)["speed"] == 0
    _all_reports_answer(c)


def test_navigating_to_text_does_not_poison_later_reads(client):
    c = client
    assert c.code(0x16, {"operation": 0, "point_id": "abc"}) == ExecCode.FAILED
    st = c.ok(0x17)
    assert st["target_id"] == 0
    _all_reports_answer(c)
    assert c.code(0x16, {"operation": 0, "point_id": "3"}) == 0  # and navigation still works


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan])
def test_non_finite_targets_and_headings_are_refused_with_no_effect(client, value):
    c = client
    before = c.sim.vehicle.pose
    assert _unchecked(c, 0x16, {"operation": 0, "mode": 2, "target_x": 6.0, "target_y": 0.0,
                                "target_theta": value}).exec_code == ExecCode.FAILED
    assert c.sim.vehicle.task is None
    c.ok(0x11, {"mode": 0})
    assert _unchecked(c, 0x14, {"x": 1.0, "y": 1.0, "angle": value}).exec_code == ExecCode.FAILED
    c.advance(0.5)
    assert c.sim.vehicle.pose == before
    for code in (0xF2, 0xF8, 0xE2, 0x17, 0xAF):
        assert c.ask(code).exec_code == 0


def test_a_handler_error_is_answered_failed_and_rolled_back(client, monkeypatch, errors):
    from kctool.sim import handlers

    def broken(req, body):
        req.vehicle.mode = 0
        req.vehicle.pose = None  # half-done work, then a bug
        raise ZeroDivisionError("boom")

    monkeypatch.setitem(handlers.HANDLERS, 0x1F, broken)
    c = client
    pose = c.sim.vehicle.pose
    assert c.code(0x1F) == ExecCode.FAILED
    assert c.sim.vehicle.mode == 1 and c.sim.vehicle.pose == pose  # rolled back
    assert any("boom" in (r.exc_text or "") or "handler error" in r.getMessage() for r in errors())
    _all_reports_answer(c)


# -- fuzz ------------------------------------------------------------------------------------

_SPECIAL_F32 = [struct.pack("<f", v) for v in (math.inf, -math.inf, math.nan, 3.4e38, -1e-45)]
_SPECIAL_F64 = [struct.pack("<d", v) for v in (math.inf, math.nan, 1e300, -1e308)]


def _mutate(rng: random.Random, data: bytes) -> bytes:
    area = bytearray(data[28:])
    if not area:
        return data
    for _ in range(rng.randrange(1, 6)):
        kind = rng.random()
        at = rng.randrange(len(area))
        if kind < 0.3:
            patch = rng.choice(_SPECIAL_F32)
        elif kind < 0.5:
            patch = rng.choice(_SPECIAL_F64)
        elif kind < 0.8:
            patch = bytes([rng.choice((0, 1, 2, 3, 7, 0x7F, 0x80, 0xFF))])
        else:
            patch = rng.randbytes(rng.randrange(1, 9))
        area[at:at + len(patch)] = patch[:len(area) - at]
    return p.build_datagram(data[0x15], p.REQUEST, bytes(area), sequence=int.from_bytes(data[0x12:0x14], "little"))


def _seed_requests() -> list[bytes]:
    """A valid request of every command (defaults, plus a few with content)."""
    out = []
    for cmd in p.REGISTRY:
        out.append(p.encode_request(cmd, {}, sequence=cmd.code))
    out += [
        p.encode_request(0x16, {"operation": 0, "point_id": "5"}),
        p.encode_request(0x14, {"x": 5.0, "y": 0.0, "angle": 0.0}),
        p.encode_request(0xF5, {"total_segments": 2, "segments": [{"end_tag_id": 1}, {"end_tag_id": 2}]}),
        p.encode_request(0xF1, {"segments": [{"end_tag_id": 3, "segment_id": 1}]}),
        p.encode_request(0xB1, {"uuid": "x", "subscriptions": [{"command": 0xAF, "interval": 50, "duration": 2000}]}),
        p.encode_request(0x03, {"variables": [{"name": "QR_ID", "members": [{"offset": 0, "length": 4, "value": 3}]}]}),
        p.encode_request(0x00, {"name": "QR_ID", "value": b"\x05"}),
    ]
    return out


def test_in_process_fuzz_of_every_command_raises_nothing(warehouse, errors):
    rng = random.Random(14)
    sim = Simulator(SimConfig(ready=True, seed=3), site=warehouse)
    seeds = _seed_requests()
    now = 1000.0
    n = int(10000 * SCALE)
    answered = 0
    for i in range(n):
        data = _mutate(rng, rng.choice(seeds)) if rng.random() < 0.9 else rng.choice(seeds)
        out = sim.receive_datagram(data, ADDR, now)
        answered += any(o.data[0x15] == data[0x15] for o in out)
        now += rng.choice((0.0, 0.01, 0.05, 0.3))
        sim.handle_timer(now)
        if rng.random() < 0.02:  # now and then the machine resets to a known state
            sim.controller.subscriptions = type(sim.controller.subscriptions)()
    assert answered >= 0.95 * n  # every request with a valid header gets its reply
    assert errors() == [], [r.getMessage() for r in errors()[:5]]
    # the state it kept is valid for every reply that reports it
    for code in REPORTS:
        reply = p.decode(sim.receive_datagram(p.encode_request(code, sequence=1), ADDR, now)[0].data)
        assert reply.exec_code == 0 and reply.ok, hex(code)
