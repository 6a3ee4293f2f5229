"""Status replies reused from the bytes made for the current state (kctool/sim/replies.py):
never stale. After every kind of change — requests, control commands, time with and without
motion, events expiring, the battery running low or charging, attributes changed inside
`SimServer.locked()` — the next reply is byte for byte the one the handler and the codec make
afresh; and while nothing changes the handler really is not run again."""

from __future__ import annotations

import random
import socket

import pytest

from kctool import protocol as p
from kctool.protocol.commands.laser import TaskStatus
from kctool.sim import SimConfig, SimServer, Simulator, replies
from kctool.sim.guard import REPORTS
from kctool.sim.handlers import HANDLERS, LIVE
from kctool.sim.vehicle import BATTERY_LOW

ADDR = ("127.0.0.1", 40000)


@pytest.fixture
def reuse_client(make_client):
    """ReuseClient(sim): a CoreClient (tests/sim/conftest.py) of a simulator that reuses replies
    (as SimServer's does); `reply(code)` sends a status query and checks its bytes against a
    fresh encode of the same state."""

    class ReuseClient(make_client):
        def __init__(self, sim: Simulator) -> None:
            sim.reuse_replies = True
            super().__init__(sim)

        def reply(self, code: int) -> bytes:
            self.seq = (self.seq + 1) & 0xFFFF
            (out,) = self.send_raw(p.encode_request(code, sequence=self.seq), ADDR)
            fresh = self.sim._encode(code, self.seq, 0, self.sim._query(code, ADDR, None, self.now))
            assert out == fresh, f"0x{code:02X} reply differs from a fresh one"
            return out

        def all_reports(self) -> dict[int, dict]:
            return {code: p.decode(self.reply(code)).body for code in REPORTS}

    return ReuseClient


@pytest.fixture
def rc(warehouse, reuse_client):
    return reuse_client(Simulator(SimConfig(ready=True, seed=1), site=warehouse))


def _count_calls(monkeypatch, code: int) -> list[int]:
    calls: list[int] = []
    handler = HANDLERS[code]

    def counted(req, body):
        calls.append(req.sequence)
        return handler(req, body)

    monkeypatch.setitem(HANDLERS, code, counted)
    return calls


def test_while_nothing_changes_the_handler_runs_once_and_the_clock_fields_still_move(rc, monkeypatch):
    monkeypatch.setattr(replies, "VERIFY", False)  # (on, each reused reply is also made afresh)
    calls = _count_calls(monkeypatch, 0x17)
    bodies = []
    for _ in range(5):
        rc.advance(0.05, 0.05)
        bodies.append(p.decode(rc.reply(0x17)).body)
    # the first request (its auth code not yet counted) takes the full path, the second makes the
    # reply to reuse, the rest are packed from its bytes
    assert [seq for seq in calls if seq] == [1, 2]
    run_times = [b["run_time"] for b in bodies]
    assert run_times == sorted(run_times) and len(set(run_times)) == 5  # each reply has its own time
    assert bodies[-1]["total_run_time"] > bodies[0]["total_run_time"]
    assert bodies[-1]["voltage"] < bodies[0]["voltage"]  # the idle drain
    assert {b["x"] for b in bodies} == {bodies[0]["x"]}


def test_reuse_is_the_adapters_choice_off_in_process(sim, make_client, monkeypatch):
    calls = _count_calls(monkeypatch, 0x17)
    c = make_client(sim)
    for _ in range(3):
        c.advance(0.05, 0.05)
        c.ok(0x17)
    assert len(calls) == 3


def test_a_request_that_changes_state_is_in_the_next_report(rc):
    assert p.decode(rc.reply(0x17)).body["mode"] == 1
    assert rc.code(0x11, {"mode": 0}) == 0
    assert p.decode(rc.reply(0x17)).body["mode"] == 0
    assert rc.code(0x14, {"x": 3.0, "y": 4.0, "angle": 0.5}) == 0
    body = p.decode(rc.reply(0x17)).body
    assert (body["x"], body["y"], body["localisation_state"]) == (3.0, 4.0, 2)  # locating
    rc.advance(2.0)
    assert p.decode(rc.reply(0x17)).body["localisation_state"] == 3  # done: changed by time alone
    rc.reply(0x15)
    rc.all_reports()


def test_a_navigation_moves_the_reports_and_its_end_is_reported(rc):
    rc.all_reports()
    target = rc.sim.site.site.points[5].id
    assert rc.code(0x16, {"operation": 0, "point_id": str(target)}) == 0
    xs = []
    for _ in range(20):
        rc.advance(0.2)
        xs.append(p.decode(rc.reply(0x17)).body["x"])
        rc.reply(0x1D)
        rc.reply(0x15)
    assert len(set(xs)) > 5  # moving: every reply made afresh
    rc.run_until(lambda: not rc.sim.vehicle.busy)
    rc.advance(0.5)
    done = rc.all_reports()
    assert done[0x1D]["status"] == TaskStatus.COMPLETED == done[0x17]["task_status"]
    assert done[0x17]["speed"] == 0 and done[0x17]["target_id"] == target
    assert rc.sim.vehicle.point_id == target and done[0x15]["point_id"] == target


@pytest.mark.parametrize("change", [
    lambda sim: sim.set_blocked(True),
    lambda sim: sim.set_obstacle(True),
    lambda sim: sim.set_battery(0.5),
    lambda sim: sim.place(sim.site.site.points[3].id),
    lambda sim: sim.raise_event(0x2004, 2, hold=1.0),
    lambda sim: sim.set_faults(big_endian_length=True),
    lambda sim: sim.make_ready(),
], ids=["blocked", "obstacle", "battery", "place", "event", "big-endian", "ready"])
def test_every_control_method_is_in_the_next_report(rc, change):
    before = rc.all_reports()
    change(rc.sim)
    after = rc.all_reports()  # each compared with a fresh encode inside
    rc.advance(1.5)  # a timed event runs out meanwhile
    rc.all_reports()
    assert before is not after


@pytest.mark.parametrize("line", ["block on", "obstacle on", "battery 12", "event 0x2004 1", "load on",
                                  "clear-events", "traffic auto", "var IsCarry 1", "place 4", "ready"])
def test_every_control_command_is_in_the_next_report(rc, line):
    from kctool.sim.control import execute

    rc.all_reports()
    execute(rc.sim, line)
    rc.all_reports()


def test_events_that_run_out_and_a_battery_that_runs_low_while_standing(rc):
    rc.sim.raise_event(0x2004, 2, hold=0.3)
    first = rc.all_reports()
    assert [e["event_code"] for e in first[0xAF]["abnormal_events"]] == [0x2004]
    rc.advance(0.5)
    assert p.decode(rc.reply(0xAF)).body["abnormal_events"] == []
    rc.sim.set_battery(BATTERY_LOW + 0.00001)
    rc.all_reports()
    rc.advance(5.0, 0.5)  # drains below the threshold standing still: the event is raised
    assert any(e["event_code"] for e in p.decode(rc.reply(0xAF)).body["abnormal_events"])
    rc.all_reports()


def test_standing_on_a_charge_point_charges_and_the_reports_say_so(rc):
    charger = min(rc.sim.site.charge_point_ids)
    rc.sim.set_battery(0.99)
    rc.sim.place(charger)
    seen = []
    for _ in range(30):
        rc.advance(0.5, 0.5)
        body = p.decode(rc.reply(0x17)).body  # each compared with a fresh encode inside
        seen.append((body["charging"], body["current"], body["battery"]))
    assert seen[0][:2] == (1, 30.0) and seen[0][2] > 0.99
    assert seen[-1][2] == 1.0  # full; then it stops charging, drains a little and charges again
    assert {c for c, _, _ in seen[10:]} == {0, 1}
    rc.all_reports()


def test_random_changes_and_reports_never_differ_from_fresh_ones(warehouse, reuse_client):
    from kctool.sim.control import execute

    rng = random.Random(18)
    rc = reuse_client(Simulator(SimConfig(ready=True, seed=3), site=warehouse))
    points = [pt.id for pt in warehouse.site.points[:12]]
    changes = [
        lambda: rc.advance(rng.choice([0.0005, 0.05, 0.3, 2.0])),
        lambda: rc.code(0x16, {"operation": 0, "point_id": str(rng.choice(points))}),
        lambda: rc.code(0x16, {"operation": rng.choice([1, 2, 3])}),
        lambda: rc.code(0x11, {"mode": rng.choice([0, 1])}),
        lambda: rc.code(0x1F),
        lambda: execute(rc.sim, rng.choice(["block on", "block off", "obstacle on", "obstacle off", "battery 40",
                                            "event 0x2004 1", "clear-events", "load on", "load off", "ready"])),
        lambda: rc.code(0xB2, {"action_type": rng.choice([1, 2, 3]), "action_id": rng.randrange(1, 9)}),
    ]
    for _ in range(400):
        rng.choice(changes)()
        rc.reply(rng.choice(REPORTS))
    assert rc.sim.answered > 400


def test_a_live_function_that_disagrees_with_its_handler_turns_reuse_off_for_that_reply(rc, monkeypatch, caplog):
    fields, live = LIVE[0x17]
    wrong = replies.ReplyPlan(p.REGISTRY.get(0x17), fields, lambda v: (0.5, *live(v)[1:]))
    monkeypatch.setitem(rc.sim._plans, 0x17, wrong)
    monkeypatch.setattr(replies, "VERIFY", False)
    calls = _count_calls(monkeypatch, 0x17)
    for _ in range(3):
        rc.advance(0.05, 0.05)
        rc.reply(0x17)
    assert [seq for seq in calls if seq] == [1, 2, 3] and 0x17 not in rc.sim._plans
    assert "do not match its handler" in caplog.text


def test_a_live_value_outside_its_range_is_encoded_afresh(rc, monkeypatch):
    rc.reply(0x17)
    rc.reply(0x17)
    kept = rc.sim._reused[0x17]
    monkeypatch.setattr(kept, "live", lambda v: (1.5, 0.0, 0.0, 0.0))  # battery > 1: not packed
    assert kept.render(p.SPEC_AUTH_CODE, 9, rc.sim.vehicle) is None
    rc.advance(0.05, 0.05)
    body = rc.ok(0x17)  # made afresh by the handler (which keeps the level in range)
    assert 0.0 <= body["battery"] <= 1.0


def test_bad_requests_take_the_full_path_and_change_nothing(rc):
    good = p.encode_request(0x17, sequence=7)
    rc.reply(0x17)
    for bad in (good[:16] + b"\x02" + good[17:],  # version 2
                bytes(16) + good[16:],  # another auth code
                good[:0x16] + b"\x05" + good[0x17:],  # an exec code in a request
                good + b"\x00"):  # a byte beyond data_length
        out = rc.send_raw(bad)
        assert len(out) <= 1
        rc.reply(0x17)
    assert rc.sim.auth_seen[bytes(16)] == 1


def test_through_the_server_locked_changes_and_control_lines_are_in_the_next_reply():
    with SimServer(SimConfig(ready=True), ports=[0]) as server, \
            socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as c:
        c.settimeout(2.0)
        seq = 0

        def ask(code: int) -> dict:
            nonlocal seq
            seq += 1
            c.sendto(p.encode_request(code, sequence=seq), server.addresses[0])
            while True:
                pk = p.decode(c.recvfrom(2048)[0])
                if pk.header["sequence"] == seq:
                    return pk.body

        assert server.sim.reuse_replies
        ask(0x17)
        ask(0x17)
        with server.locked() as sim:
            sim.vehicle.temperature = 41.5  # straight onto the vehicle, as a GUI or a test may
        assert ask(0x17)["temperature"] == 41.5
        server.control("block on")
        assert ask(0x17)["blocked"] == 1
        with server.locked() as sim:
            sim.vehicle.mode = 0
        assert ask(0x17)["mode"] == 0
    assert not server.sim.reuse_replies  # off again once the server has stopped
