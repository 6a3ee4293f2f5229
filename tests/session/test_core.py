"""The sans-I/O session core, against an in-memory peer and a fake clock."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.session.core import Session
from kctool.session.events import (
    BadDatagram, Cancelled, DatagramSent, DuplicateReply, ExchangeState, LateReply, Pushed, ReplyReceived,
    Retrying, SubscriptionChanged, TimedOut, UnmatchedReply,
)
from kctool.session.profile import ConnectionProfile, Endpoint
from kctool.protocol.registry import ServiceGroup

from link import Faults, Link, echo_peer

PEER = ("10.0.0.2", 17800)


def profile(**kw):
    return ConnectionProfile.single(PEER[0], PEER[1], **kw)


def kinds(events, cls):
    return [e for e in events if isinstance(e, cls)]


def test_sequence_numbers_count_up_and_wrap():
    s = Session(profile(), first_sequence=65534)
    seqs = [s.request(0x17, now=0.0).sequence for _ in range(3)]
    assert seqs == [65534, 65535, 0]


def test_pending_sends_and_the_timer_of_one_exchange_in_flight():
    s = Session(profile(pacing_ms=100, timeout_ms=300))
    assert not s.pending_sends and s.get_timer() is None
    s.request(0x17, now=1.0)
    assert s.pending_sends  # in the outbox
    assert len(s.datagrams_to_send(1.0)) == 1 and not s.pending_sends
    assert s.get_timer() == pytest.approx(1.3)  # its reply's deadline, nothing queued
    s.request(0x17, now=1.01)  # waits for the next slot at 1.1
    assert s.pending_sends and s.get_timer() == pytest.approx(1.1)


def test_pacing_spaces_requests_to_one_endpoint():
    s = Session(profile(pacing_ms=100))
    for _ in range(3):
        s.request(0x17, now=0.0)
    assert len(s.datagrams_to_send(0.0)) == 1
    assert s.get_timer() == pytest.approx(0.1)
    assert s.datagrams_to_send(0.05) == []
    assert len(s.datagrams_to_send(0.1)) == 1
    assert len(s.datagrams_to_send(0.2)) == 1


def test_endpoints_are_paced_independently():
    prof = profile().with_endpoint(ServiceGroup.QR, Endpoint("10.0.0.3", 17800))
    s = Session(prof)
    s.request(0x17, now=0.0)
    s.request(0xF2, now=0.0)
    sent = s.datagrams_to_send(0.0)
    assert sorted(addr for _, addr in sent) == [("10.0.0.2", 17800), ("10.0.0.3", 17800)]


def test_read_only_queries_retry_and_then_time_out():
    s = Session(profile(read_retries=2, timeout_ms=1000))
    link = Link(s, lambda *a: [])  # a peer that never answers
    ex = s.request(0x17, now=0.0)
    link.run(10.0)
    assert ex.state is ExchangeState.TIMED_OUT and ex.attempts == 3
    assert len(kinds(link.events, Retrying)) == 2
    assert len(kinds(link.events, TimedOut)) == 1
    sent = kinds(link.events, DatagramSent)
    assert [e.attempt for e in sent] == [1, 2, 3]
    assert len({e.data for e in sent}) == 1  # a retry repeats the same sequence number


def test_motion_commands_never_retry_unless_asked():
    s = Session(profile(read_retries=2))
    link = Link(s, lambda *a: [])
    nav = s.request(0x16, {"operation": 1}, now=0.0)
    asked = s.request(0x16, {"operation": 1}, now=0.0, retries=1)
    link.run(10.0)
    assert nav.attempts == 1 and nav.state is ExchangeState.TIMED_OUT
    assert asked.attempts == 2


def test_reply_matches_and_measures_rtt():
    s = Session(profile())
    link = Link(s, echo_peer(delay=0.004, bodies={0x17: {"x": 1.5}}))
    ex = s.request(0x17, now=0.0)
    link.run(1.0)
    (ev,) = kinds(link.events, ReplyReceived)
    assert ev.exchange is ex and ex.reply.body["x"] == 1.5
    assert ex.rtt == pytest.approx(0.004)


def test_late_duplicate_and_unmatched_replies_are_reported_not_matched():
    s = Session(profile(read_retries=0, timeout_ms=100))
    ex = s.request(0x17, now=0.0)
    s.datagrams_to_send(0.0)
    reply = p.encode_reply(0x17, {}, sequence=ex.sequence)
    s.handle_timer(0.2)  # times out
    s.receive_datagram(reply, PEER, 0.3)
    ev = s.events()
    assert kinds(ev, TimedOut) and kinds(ev, LateReply)
    assert not kinds(ev, ReplyReceived)

    ex2 = s.request(0x15, now=1.0)
    s.datagrams_to_send(1.0)
    good = p.encode_reply(0x15, {}, sequence=ex2.sequence)
    s.receive_datagram(good, PEER, 1.01)
    s.receive_datagram(good, PEER, 1.02)
    ev = s.events()
    assert len(kinds(ev, ReplyReceived)) == 1 and len(kinds(ev, DuplicateReply)) == 1

    ex3 = s.request(0x1D, now=2.0)
    s.datagrams_to_send(2.0)
    s.receive_datagram(p.encode_reply(0x1D, {}, sequence=ex3.sequence + 7), PEER, 2.01)  # wrong sequence
    s.receive_datagram(p.encode_reply(0x17, {}, sequence=ex3.sequence), PEER, 2.02)  # wrong command
    s.receive_datagram(p.encode_reply(0x1D, {}, sequence=ex3.sequence), ("10.9.9.9", 17800), 2.03)  # wrong peer
    ev = s.events()
    un = kinds(ev, UnmatchedReply)
    assert len(un) == 3 and ex3.state is ExchangeState.IN_FLIGHT
    assert "10.9.9.9" in un[2].reason and "10.0.0.2" in un[2].reason
    s.receive_datagram(b"\x01\x02", PEER, 2.04)
    s.receive_datagram(p.encode_request(0x17, sequence=ex3.sequence), PEER, 2.05)  # a request, not a reply
    assert len(kinds(s.events(), BadDatagram)) == 2


def test_exec_code_failures_are_answers():
    s = Session(profile())
    ex = s.request(0x16, {"operation": 0, "point_id": "7"}, now=0.0)
    s.datagrams_to_send(0.0)
    s.receive_datagram(p.encode_reply(0x16, sequence=ex.sequence, exec_code=0x80), PEER, 0.01)
    assert ex.state is ExchangeState.ANSWERED and ex.reply.exec_code == 0x80
    assert ex.reply.exec_meaning() == "conflicts with the vehicle's current navigation state"


def test_urgent_request_jumps_the_queue():
    s = Session(profile())
    for _ in range(3):
        s.request(0x17, now=0.0)
    stop = s.request(0x16, {"operation": 1}, now=0.0, urgent=True)
    s.datagrams_to_send(0.0)
    sent = s.datagrams_to_send(0.1)
    assert p.decode(sent[0][0]).header["sequence"] == stop.sequence


def test_urgent_lane_goes_first_in_order_at_the_minimum_interval():
    """STOP's cancels: ahead of the queue, in the order asked, 50 ms apart even at 500 ms pacing."""
    s = Session(profile(pacing_ms=500, timeout_ms=5000, read_retries=0))
    polls = [s.request(0x17, now=0.0) for _ in range(3)]
    s.datagrams_to_send(0.0)  # the first poll leaves at 0
    urgent = [s.request(0x16, {"operation": 1}, now=0.003, urgent=True),
              s.request(0xF0, {"control": 2}, now=0.003, urgent=True),
              s.request(0xE1, {"control": 2}, now=0.003, urgent=True),
              s.request(0xAF, now=0.003, urgent=True)]
    sent = []
    t = 0.003
    while s.get_timer() is not None and t < 3.0:
        t = max(t, min(s.get_timer(), 3.0))
        s.handle_timer(t)
        for data, _ in s.datagrams_to_send(t):
            sent.append((round(t, 3), p.decode(data).header["sequence"]))
        if len(sent) == 6:
            break
    seqs = [seq for _, seq in sent]
    assert seqs[:4] == [ex.sequence for ex in urgent]
    assert [when for when, _ in sent[:4]] == [0.05, 0.1, 0.15, 0.2]
    assert seqs[4:] == [polls[1].sequence, polls[2].sequence]
    assert sent[4][0] >= 0.2 + 0.5  # the queue resumes at the profile's pacing after the lane


def test_cancelling_an_urgent_exchange_removes_it_from_the_lane():
    s = Session(profile(pacing_ms=500))
    s.request(0x17, now=0.0)
    s.datagrams_to_send(0.0)
    stop = s.request(0x16, {"operation": 1}, now=0.01, urgent=True)
    s.cancel(stop, 0.02)
    assert s.pending == 1 and stop.state is ExchangeState.CANCELLED


def test_cancel_ends_an_exchange_once():
    s = Session(profile())
    a = s.request(0x17, now=0.0)
    b = s.request(0x17, now=0.0)
    s.cancel(a, 0.01)
    s.cancel(b, 0.01)
    s.cancel(b, 0.02)
    assert len(kinds(s.events(), Cancelled)) == 2
    s.receive_datagram(p.encode_reply(0x17, sequence=a.sequence), PEER, 0.03)
    assert kinds(s.events(), LateReply)


def test_encoding_errors_surface_at_request_time():
    s = Session(profile())
    with pytest.raises(LocalProtocolError, match="heading"):
        s.request(0xF5, {"segments": [{"heading": 4000}]}, now=0.0)
    assert s.pending == 0


def test_read_variables_reply_is_split_by_the_request():
    s = Session(profile())
    req = {"variables": [{"name": "IsCarry", "members": [{"offset": 0, "length": 1}]},
                         {"name": "QR_ID", "members": [{"offset": 0, "length": 4}]}]}
    ex = s.request(0x02, req, now=0.0)
    s.datagrams_to_send(0.0)
    reply = p.encode_reply(0x02, {"value_id": 1, "total_length": 16, "values": bytes(4) + (7).to_bytes(4, "little")},
                           sequence=ex.sequence)
    s.receive_datagram(reply, PEER, 0.01)
    members = ex.reply.derived["members"]
    assert [(m["name"], m["value"]) for m in members] == [("IsCarry", 0), ("QR_ID", 7)]


def test_subscription_is_confirmed_renewed_routed_and_cancelled():
    s = Session(profile())
    link = Link(s, echo_peer())
    sub = s.subscribe([(0xAF, 100, 2000)], now=0.0, uuid="u-1")
    link.run(0.5)
    assert sub.confirmed
    push = p.encode_reply(0xAF, {"location": {"x": 2.0}}, sequence=0)
    s.receive_datagram(push, PEER, 0.6)
    pushed = kinds(s.events(), Pushed)
    assert pushed and pushed[0].subscription is sub and pushed[0].packet.body["location"]["x"] == 2.0
    link.events.clear()
    link.run(1.5)  # 60 % of 2 s: renewed before the duration runs out
    b1 = [e for e in kinds(link.events, DatagramSent) if e.exchange.command.code == 0xB1]
    assert len(b1) == 1 and 1.1 <= b1[0].time <= 1.3
    s.unsubscribe(sub, 1.6)
    link.events.clear()
    link.run(5.0)
    sent = [p.decode(e.data) for e in kinds(link.events, DatagramSent)]
    assert len(sent) == 1 and sent[0].body["subscriptions"] == [] and sent[0].body["uuid"] == "u-1"
    assert any(isinstance(e, SubscriptionChanged) and e.what == "cancelled" for e in link.events)


def test_a_refused_subscription_stops():
    s = Session(profile())
    link = Link(s, lambda data, addr, now: [(p.encode_reply(0xB1, {"uuid": "x", "errcode": 1},
                                                             sequence=p.decode(data).header["sequence"]), 0.01)])
    sub = s.subscribe([(0xB0, 200, 1000)], now=0.0, uuid="x")
    link.run(3.0)
    assert not sub.active
    assert any(isinstance(e, SubscriptionChanged) and e.what == "refused" for e in link.events)


def test_only_pushable_commands_can_be_subscribed():
    with pytest.raises(LocalProtocolError, match="0x17"):
        Session(profile()).subscribe([(0x17, 100, 1000)], now=0.0)


@settings(max_examples=60, deadline=None)
@given(drop=st.floats(0, 0.6), dup=st.floats(0, 0.5), corrupt=st.floats(0, 0.3), jitter=st.floats(0, 0.4),
       delay=st.floats(0, 0.3), seed=st.integers(0, 10_000), n=st.integers(1, 25))
def test_every_request_ends_in_exactly_one_reply_or_timeout(drop, dup, corrupt, jitter, delay, seed, n):
    s = Session(profile(read_retries=1, timeout_ms=300))
    link = Link(s, echo_peer(delay=0.002), faults=Faults(drop, dup, corrupt, delay, jitter), seed=seed)
    codes = [0x17, 0x15, 0x1D, 0x16, 0xF2, 0xAF]
    exchanges = [s.request(codes[i % len(codes)], now=0.0) for i in range(n)]
    link.run(60.0)
    outcome = Counter()
    for e in link.events:
        if isinstance(e, (ReplyReceived, TimedOut, Cancelled)):
            outcome[e.exchange.id] += 1
        if isinstance(e, ReplyReceived):  # a match is always the right command and sequence
            h = e.packet.header
            assert h["command"] == e.exchange.command.code and h["sequence"] == e.exchange.sequence
    assert all(outcome[ex.id] == 1 for ex in exchanges)
    assert all(ex.done for ex in exchanges) and s.pending == 0


def test_pushes_reach_every_subscriber_to_that_command():
    s = Session(profile())
    link = Link(s, echo_peer())
    a = s.subscribe([(0xAF, 200, 10000)], now=0.0, uuid="map")
    b = s.subscribe([(0xAF, 100, 10000)], now=0.0, uuid="orders")
    link.run(0.5)
    s.receive_datagram(p.encode_reply(0xAF, {}, sequence=0), PEER, 0.6)
    got = [e.subscription for e in s.events() if isinstance(e, Pushed)]
    assert got == [a, b]
