"""The relay over loopback UDP between the CLI's blocking client and the real simulator."""

from __future__ import annotations

import socket
import time

import pytest

from kctool import protocol as p
from kctool.relay import Finding, Passed, UdpRelay
from kctool.session.profile import ConnectionProfile
from kctool.sim.server import SimServer
from kctool.transport.blocking import BlockingClient


@pytest.fixture
def sim():
    srv = SimServer(ports=(0,)).start()
    yield srv
    srv.stop()


@pytest.fixture
def relay(sim):
    events = []
    r = UdpRelay([(("127.0.0.1", 0), sim.addresses[0])], on_event=events.append).start()
    r.events = events
    yield r
    r.stop()
    r.close()


def _wait(pred, timeout=3.0):
    end = time.monotonic() + timeout
    while not pred() and time.monotonic() < end:
        time.sleep(0.01)
    return pred()


def test_forwards_byte_for_byte_both_ways_with_a_port_per_client(sim, relay):
    clients = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(2)]
    try:
        for i, c in enumerate(clients):
            c.bind(("127.0.0.1", 0))
            c.settimeout(2)
            data = p.encode_request(0x17, sequence=40 + i)
            c.sendto(data, relay.addresses[0])
            reply, addr = c.recvfrom(65535)
            assert addr == relay.addresses[0]
            pk = p.decode(reply)
            assert pk.ok and pk.header["sequence"] == 40 + i and pk.command.code == 0x17
        assert _wait(lambda: len([e for e in relay.events if isinstance(e, Passed)]) == 4)
        passed = [e for e in relay.events if isinstance(e, Passed)]
        chans = {e.channel.id for e in passed}
        assert len(chans) == 2 and len({relay.core.channels[i].local for i in chans}) == 2
        sent = [e for e in passed if e.side == "dispatcher"]
        assert [e.data for e in sent] == [p.encode_request(0x17, sequence=40), p.encode_request(0x17, sequence=41)]
        replies = [e for e in passed if e.side == "vehicle"]
        assert all(e.record.rtt is not None and e.record.request is not None for e in replies)
    finally:
        for c in clients:
            c.close()


def test_a_session_through_the_relay_and_a_dispatcher_too_fast(sim, relay):
    prof = ConnectionProfile.single("127.0.0.1", relay.addresses[0][1], timeout_ms=500)
    with BlockingClient(prof) as client:
        for code in (0x17, 0x1D, 0xAF):
            ex = client.request(code)
            assert ex.reply is not None and ex.reply.exec_code == 0
    assert not [e for e in relay.events if isinstance(e, Finding)]
    fast = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    fast.bind(("127.0.0.1", 0))
    try:
        for seq in (1, 2, 3):
            fast.sendto(p.encode_request(0x17, sequence=seq), relay.addresses[0])
            time.sleep(0.01)
        assert _wait(lambda: sum(isinstance(e, Finding) and e.rule == "too-fast" for e in relay.events) >= 2)
    finally:
        fast.close()
    f = next(e for e in relay.events if isinstance(e, Finding) and e.rule == "too-fast")
    assert f.side == "dispatcher" and "at least 50.0 ms" in f.message
    summary = relay.stop()
    assert summary.exchanges >= 3 and summary.findings[("too-fast", "dispatcher")] >= 2


def test_datagrams_that_are_not_udp2_are_forwarded_too(sim, relay):
    c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    c.bind(("127.0.0.1", 0))
    try:
        c.sendto(b"hello", relay.addresses[0])
        assert _wait(lambda: any(isinstance(e, Passed) and e.record is None for e in relay.events))
    finally:
        c.close()
    assert relay.core.summary.not_kctool == 1


def test_cli_relay_fail_on_findings_exit_code_and_json(sim, tmp_path):
    import json
    import subprocess
    import sys

    lport = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    lport.bind(("127.0.0.1", 0))
    port = lport.getsockname()[1]
    lport.close()
    proc = subprocess.Popen([sys.executable, "-m", "kctool", "relay", "--listen", f"127.0.0.1:{port}", "--to",
                             f"127.0.0.1:{sim.addresses[0][1]}", "--json", "--duration", "2.5",
                             "--fail-on-findings"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert "relaying" in proc.stderr.readline()
    c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    c.bind(("127.0.0.1", 0))
    c.settimeout(2)
    for seq in (1, 2):
        c.sendto(p.encode_request(0x17, sequence=seq), ("127.0.0.1", port))
        time.sleep(0.005)
    c.recvfrom(65535)
    c.close()
    out, _ = proc.communicate(timeout=20)
    assert proc.returncode == 5
    objs = [json.loads(x) for x in out.splitlines()]
    assert any(o.get("finding") == "too-fast" and o.get("side") == "dispatcher" for o in objs)
    assert any(o.get("side") == "vehicle" and o.get("direction") == "reply" and "rtt_ms" in o for o in objs)
    assert objs[-1]["summary"]["findings"][0]["finding"] == "too-fast"


def test_the_vehicle_given_by_name_is_looked_up_once(sim):
    events = []
    r = UdpRelay([(("127.0.0.1", 0), ("localhost", sim.addresses[0][1]))], on_event=events.append).start()
    try:
        assert r.core.pairs[0].upstream == ("127.0.0.1", sim.addresses[0][1])
        c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        c.bind(("127.0.0.1", 0))
        c.settimeout(2)
        c.sendto(p.encode_request(0x17, sequence=3), r.addresses[0])
        assert p.decode(c.recvfrom(65535)[0]).header["sequence"] == 3
        c.close()
    finally:
        r.stop()
        r.close()


def test_a_taken_port_is_one_sentence(sim):
    from kctool.errors import KctoolError
    with pytest.raises(KctoolError, match=r"relay: cannot listen on 127.0.0.1:\d+"):
        UdpRelay([(sim.addresses[0], sim.addresses[0])])


def test_subscriptions_through_the_relay_renewed_or_left_to_expire(sim, relay):
    prof = ConnectionProfile.single("127.0.0.1", relay.addresses[0][1], timeout_ms=500)
    with BlockingClient(prof) as client:
        sub = client.session.subscribe([(0xAF, 100, 600)], now=client.clock())
        client.run_until(lambda: False, limit=1.6)  # the session renews before 600 ms run out
        assert sub.pushes >= 5
        client.session.unsubscribe(sub, client.clock())
        client.run_until(lambda: False, limit=0.2)
    pushed = [e for e in relay.events if isinstance(e, Passed) and e.record is not None and e.record.pushed]
    assert len(pushed) >= 5  # the pushes reached the client through its channel
    assert not [e for e in relay.events if isinstance(e, Finding)]
    # a dispatcher that subscribes once and never renews
    c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    c.bind(("127.0.0.1", 0))
    body = {"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 300}], "uuid": "once"}
    c.sendto(p.encode_request(0xB1, body, sequence=77), relay.addresses[0])
    try:
        assert _wait(lambda: any(isinstance(e, Finding) and e.rule == "subscription-expired" for e in relay.events))
    finally:
        c.close()
    f = next(e for e in relay.events if isinstance(e, Finding) and e.rule == "subscription-expired")
    assert f.side == "dispatcher" and "uuid='once'" in f.message


def test_two_pairs_like_17800_and_17804():
    srv = SimServer(ports=(0, 0)).start()
    r = UdpRelay([(("127.0.0.1", 0), srv.addresses[0]), (("127.0.0.1", 0), srv.addresses[1])]).start()
    try:
        c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        c.bind(("127.0.0.1", 0))
        c.settimeout(2)
        for i, at in enumerate(r.addresses):
            c.sendto(p.encode_request(0x17, sequence=10 + i), at)
            data, addr = c.recvfrom(65535)
            assert addr == at and p.decode(data).header["sequence"] == 10 + i
        c.close()
        assert {ch.pair for ch in r.core.channels} == {0, 1}
    finally:
        r.stop()
        r.close()
        srv.stop()
