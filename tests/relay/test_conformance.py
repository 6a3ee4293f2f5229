"""Conformance rules, one by one, on synthetic traffic (times in seconds, no sockets)."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.capture import ExchangeMatcher
from kctool.relay import Conformance

D, V = ("10.0.0.2", 50000), ("10.0.0.9", 17800)


class Wire:
    def __init__(self) -> None:
        self.m = ExchangeMatcher()
        self.c = Conformance()
        self.findings = []

    def send(self, t, data, src=D, dst=V):
        rec = self.m.feed(t, src, dst, data)
        self.findings += self.c.check(rec)
        return rec

    def rules(self):
        return [(f.rule, f.side) for f in self.findings]


def req(code, seq, body=None):
    return p.encode_request(code, body, sequence=seq)


def rep(code, seq, body=None, exec_code=0):
    return p.encode_reply(code, body, sequence=seq, exec_code=exec_code)


def test_a_well_behaved_dispatcher_has_no_findings():
    w = Wire()
    for i in range(5):
        w.send(i * 0.1, req(0x17, i + 1))
        w.send(i * 0.1 + 0.002, rep(0x17, i + 1), V, D)
    assert w.findings == []


def test_requests_faster_than_50_ms_are_the_dispatchers_fault():
    w = Wire()
    w.send(0.0, req(0x17, 1))
    w.send(0.002, rep(0x17, 1), V, D)
    w.send(0.020, req(0x17, 2))
    assert w.rules() == [("too-fast", "dispatcher")]
    assert "20.0 ms after the previous request" in w.findings[0].message


def test_reused_sequence_and_not_awaited_reply():
    w = Wire()
    w.send(0.0, req(0x17, 1))
    w.send(0.1, req(0x1D, 1))  # same number, different request, first still open
    w.send(0.2, req(0x1D, 2))  # a new request before the reply
    assert w.rules() == [("sequence-reused", "dispatcher"), ("reply-not-awaited", "dispatcher")]


def test_a_retransmission_after_timeout_is_not_a_reuse():
    w = Wire()
    w.send(0.0, req(0x17, 1))
    w.send(0.3, req(0x17, 1))  # the same bytes again
    assert w.findings == []


def test_subscription_not_renewed_before_expiry():
    w = Wire()
    sub = {"subscriptions": [{"command": 0xAF, "interval": 100, "duration": 1000}], "uuid": "abc"}
    w.send(0.0, req(0xB1, 1, sub))
    w.send(0.9, req(0xB1, 2, sub))  # renewed in time
    assert w.c.tick(1.5) == []
    late = w.c.tick(2.0)
    assert [(f.rule, f.side) for f in late] == [("subscription-expired", "dispatcher")]
    assert "uuid='abc'" in late[0].message


def _order(order_id, key, first, n_points):
    pts = [{"sequence": first + 2 * i, "point_id": 10 + i} for i in range(n_points)]
    paths = [{"sequence": first + 2 * i + 1, "path_id": 100 + i} for i in range(n_points - 1)]
    return {"order_id": order_id, "task_key": key, "navigation_mode": 0, "points": pts, "paths": paths}


def test_order_sequence_must_continue_the_last_accepted_one():
    w = Wire()
    w.send(0.0, req(0xAE, 1, _order(1, 1, 0, 3)))   # 0..4
    w.send(0.01, rep(0xAE, 1), V, D)
    w.send(0.2, req(0xAE, 2, _order(1, 2, 4, 2)))   # continues at 4: fine
    w.send(0.21, rep(0xAE, 2), V, D)
    assert w.findings == []
    w.send(0.4, req(0xAE, 3, _order(1, 3, 2, 2)))   # goes back to 2
    w.send(0.41, rep(0xAE, 3, exec_code=1), V, D)    # refused: the last accepted one stays
    w.send(0.6, req(0xAE, 4, _order(2, 1, 6, 2)))   # a new order must start at 0
    assert w.rules() == [("order-sequence", "dispatcher")] * 2
    assert "starts at sequence 2; the last one ended at 6" in w.findings[0].message


@pytest.mark.parametrize("sender,side", [("dispatcher", "dispatcher"), ("vehicle", "vehicle")])
def test_data_length_mismatch_names_the_sender(sender, side):
    w = Wire()
    if sender == "dispatcher":
        w.send(0.0, p.build_datagram(0x11, 0, b"\1\0\0\0", sequence=1, big_endian_length=True))
    else:
        w.send(0.0, req(0x17, 1))
        w.send(0.01, p.encode_reply(0x17, {}, sequence=1, big_endian_length=True), V, D)
    assert ("data-length", side) in w.rules()


def test_a_reply_to_nothing_is_the_vehicles_fault_a_push_is_not():
    w = Wire()
    w.send(0.0, rep(0x17, 99), V, D)
    w.send(0.1, rep(0xAF, 0), V, D)  # 0xAF is pushed by subscriptions
    assert w.rules() == [("unmatched-reply", "vehicle")]
