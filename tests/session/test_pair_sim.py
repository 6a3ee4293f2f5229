"""Session core ↔ simulator core, through the in-memory link with faults, and over real UDP."""

from __future__ import annotations

from collections import Counter

from hypothesis import given, settings
from hypothesis import strategies as st

from kctool.session.core import Session
from kctool.session.events import Cancelled, Pushed, ReplyReceived, TimedOut
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer, Simulator
from kctool.transport.blocking import BlockingClient

from link import Faults, Link, SimPeer

PEER = ("10.0.0.2", 17800)


def paired(faults=None, seed=0, time_scale=1.0, **profile_kw):
    sim = Simulator(SimConfig(ready=True, seed=1, time_scale=time_scale))
    s = Session(ConnectionProfile.single(*PEER, **profile_kw))
    return s, Link(s, SimPeer(sim), peer_addr=PEER, faults=faults, seed=seed), sim


def test_navigation_drives_the_vehicle_through_the_session():
    s, link, sim = paired(time_scale=20.0)
    start = s.request(0x17, now=0.0)
    link.run(0.5)
    x0, y0 = start.reply.body["x"], start.reply.body["y"]
    nav = s.request(0x16, {"operation": 0, "mode": 0, "point_id": "98"}, now=link.now)
    link.run(link.now + 0.5)
    assert nav.reply.exec_code == 0
    seen = []
    for _ in range(300):  # poll like an engineer would, 5 Hz
        ex = s.request(0x17, now=link.now)
        link.run(link.now + 0.2)
        seen.append((ex.reply.body["x"], ex.reply.body["y"], ex.reply.body["task_status"]))
        if seen[-1][2] == 4:
            break
    assert seen[-1][2] == 4, "the task completes"
    assert any(st_ == 2 for _, _, st_ in seen), "the vehicle reported heading to the target"
    assert (seen[-1][0], seen[-1][1]) != (x0, y0)


def test_subscription_pushes_arrive_as_pushed_events():
    s, link, sim = paired()
    sub = s.subscribe([(0xAF, 100, 1500)], now=0.0)
    link.run(5.0)  # renewed twice, pushes all along
    pushes = [e for e in link.events if isinstance(e, Pushed)]
    assert sub.confirmed and len(pushes) >= 35
    assert all(e.packet.command.code == 0xAF and e.packet.ok for e in pushes)


@settings(max_examples=25, deadline=None)
@given(drop=st.floats(0, 0.5), dup=st.floats(0, 0.5), corrupt=st.floats(0, 0.2), jitter=st.floats(0, 0.5),
       seed=st.integers(0, 999))
def test_every_request_ends_once_against_the_simulator_under_faults(drop, dup, corrupt, jitter, seed):
    s, link, _ = paired(Faults(drop=drop, duplicate=dup, corrupt=corrupt, jitter=jitter), seed=seed,
                        timeout_ms=400, read_retries=2)
    codes = [0x17, 0x15, 0x1D, 0xF2, 0xF8, 0xE2, 0xAF, 0xB0, 0x70, 0x01]
    bodies = {0x01: {"name": "QR_ID"}}
    exchanges = [s.request(c, bodies.get(c), now=0.0) for c in codes * 2]
    link.run(40.0)
    ends = Counter()
    for e in link.events:
        if isinstance(e, (ReplyReceived, TimedOut, Cancelled)):
            ends[e.exchange.id] += 1
        if isinstance(e, ReplyReceived):
            assert e.packet.header["sequence"] == e.exchange.sequence
            assert e.packet.header["command"] == e.exchange.command.code
    assert all(ends[ex.id] == 1 for ex in exchanges)


def test_real_udp_to_the_simulator_server():
    with SimServer(SimConfig(ready=True), ports=[0, 0]) as server:
        for host, port in server.addresses:
            with BlockingClient(ConnectionProfile.single(host, port)) as client:
                ex = client.request(0x17)
                assert ex.reply is not None and ex.reply.exec_code == 0 and ex.rtt < 0.5
                assert ex.reply.body["mode"] == 1


def test_wrong_auth_code_is_answered_0xff():
    with SimServer(SimConfig(ready=True), ports=[0]) as server:
        host, port = server.addresses[0]
        with BlockingClient(ConnectionProfile.single(host, port, auth_code=bytes(16))) as client:
            ex = client.request(0x17)
    assert ex.reply.exec_code == 0xFF
    assert ex.reply.exec_meaning() == "wrong protocol authorisation code"


def test_the_blocking_client_survives_a_lossy_simulator():
    with SimServer(SimConfig(ready=True), ports=[0]) as server:
        server.set_faults(drop=40, duplicate=30)
        host, port = server.addresses[0]
        with BlockingClient(ConnectionProfile.single(host, port, timeout_ms=150, read_retries=4)) as client:
            results = [client.request(0x15) for _ in range(20)]
    assert sum(ex.reply is not None for ex in results) >= 14
    assert all(ex.done for ex in results)


def test_a_reply_with_another_auth_code_decodes_with_auth_mismatch(caplog):
    """A controller configured with another code (here the simulator's own, replying with its
    code to a request it accepted anyway) still answers; the session flags the difference."""
    from kctool.session.events import DatagramReceived

    sim = Simulator(SimConfig(ready=True, seed=1))
    s = Session(ConnectionProfile.single(*PEER))
    link = Link(s, SimPeer(sim), peer_addr=PEER)
    field_code = bytes(range(16))
    sim.config.auth_code = field_code  # the controller answers with its own code …
    sim.config.accept_any_auth = False
    ex = s.request(0x17, now=0.0)
    with caplog.at_level("DEBUG", logger="kctool.session"):
        link.run(0.5)
    assert ex.reply.exec_code == 0xFF  # … refusing ours, and the body is what it sent
    assert any("auth-mismatch" in r.getMessage() for r in caplog.records)  # the log names the finding
    diag = [d for d in ex.reply.diagnostics if d.code == "auth-mismatch"]
    assert len(diag) == 1 and diag[0].offset == 0 and field_code.hex() in diag[0].message
    received = [e for e in link.events if isinstance(e, DatagramReceived)]
    assert received and received[-1].packet is ex.reply  # the traffic log shows the same decode
    # --accept-any-auth repeats the request's code: answered, and no such finding
    sim.config.accept_any_auth = True
    ex2 = s.request(0x17, now=link.now)
    link.run(link.now + 0.5)
    assert ex2.reply.exec_code == 0 and not [d for d in ex2.reply.diagnostics if d.code == "auth-mismatch"]
