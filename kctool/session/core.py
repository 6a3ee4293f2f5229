"""The client session, sans-I/O: bytes and time in, events and datagrams out.

Shaped like aioquic's connection: the adapter calls

- ``request(...)`` to queue an exchange (encoding errors surface here, at once);
- ``datagrams_to_send(now)`` and sends what it returns;
- ``receive_datagram(data, addr, now)`` for every datagram that arrives;
- ``get_timer()`` / ``handle_timer(now)`` to wake up for pacing, timeouts and renewals;
- ``next_event()`` until it returns None.

The core owns sequence numbers (+1 per request, wrapping after 65535), matches replies by peer
address + sequence + command, paces requests to each endpoint (the controller handles one every
50-500 ms), times out and retries (automatically only for read-only queries), and renews 0xB1
subscriptions. Every request ends in exactly one `ReplyReceived`, `TimedOut` or `Cancelled`;
late, duplicate, unsolicited and unmatched replies are reported as such, never mis-matched.
"""

from __future__ import annotations

import itertools
import logging
import struct
import uuid as uuidlib
from collections import deque
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.commands.dispatch import SubscribeResult
from kctool.protocol.header import Header
from kctool.protocol.registry import Command, Effect
from kctool.session.events import (
    BadDatagram, Cancelled, DatagramReceived, DatagramSent, DuplicateReply, Event, Exchange, ExchangeState,
    LateReply, Pushed, ReplyReceived, Retrying, Subscription, SubscriptionChanged, TimedOut, UnmatchedReply,
)
from kctool.session.deferred_log import DeferredLog
from kctool.session.profile import MIN_PACING_MS, ConnectionProfile

log = logging.getLogger("kctool.session")  # every exchange at DEBUG: the support log's record
DEBUG = logging.DEBUG

SUBSCRIBE = 0xB1
#: how long answered/timed-out exchanges are remembered to recognise late and duplicate replies
HISTORY_S = 30.0
#: renew a subscription when this share of its duration has passed
RENEW_AT = 0.6


#: the authorisation code's size: header bytes 0x00..0x0F
AUTH_SIZE = len(p.SPEC_AUTH_CODE)
#: where the header keeps the sequence number (U16, little-endian) and the command code
SEQ_AT, COMMAND_AT = T.offset_of(Header, "sequence"), T.offset_of(Header, "command")
_U16 = struct.Struct("<H")
#: an exchange's named-tuple events made with every field given: straight from C, without the
#: generated __new__ (the same object DatagramSent(...) makes)
_new = tuple.__new__


def auth_mismatch(got: bytes, sent: bytes) -> p.Diagnostic:
    """A reply whose authorisation code is not the one its request carried: decoded all the same
    (the body is the controller's), flagged so the reply panel and the log show it."""
    return p.Diagnostic(p.Severity.WARNING, "auth-mismatch",
                        f"the reply carries authorisation code {got.hex()}, its request carried {sent.hex()}",
                        0x00, "header.auth_code")


def _replied(ex: Exchange, packet: p.Packet, rtt: float) -> str:
    """The reply line's text, made when the line is written: the reply's findings are named
    then (Packet names its diagnostics on first read: after the reply has been handed on, with
    a deferred log)."""
    diags = packet.diagnostics
    findings = f"{len(diags)} diagnostic(s)" + (f" ({', '.join(d.code for d in diags)})" if diags else "")
    return (f"reply to {ex.command.hex} seq={ex.sequence} from {ex.endpoint}: exec 0x{packet.exec_code or 0:02X}, "
            f"{findings}, rtt {rtt * 1000:.2f} ms: {packet.raw.hex(' ')}")


def _sent(ex: Exchange, attempt: int) -> str:
    """The 'sent' line's text, made when the line is written (`attempt` as it was then)."""
    return f"sent {ex.command.hex} seq={ex.sequence} to {ex.endpoint} attempt {attempt}: {ex.datagram.hex(' ')}"


class _SubscriptionTag:
    """Marks the 0xB1 exchanges the core sends for a subscription."""

    def __init__(self, sub: Subscription, caller_tag: Any) -> None:
        self.sub, self.caller_tag = sub, caller_tag


class _Prepared:
    """What stays the same for every request of one command on one profile: the command, its
    endpoint, its default retries, its hex for log lines, and for a query without data the
    header's bytes before and after the sequence number."""

    __slots__ = ("command", "endpoint", "addr", "retries", "hex", "head", "tail")

    def __init__(self, cmd: Command, profile: ConnectionProfile) -> None:
        self.command, self.endpoint, self.hex = cmd, profile.endpoint_for(cmd), cmd.hex
        self.addr = self.endpoint.addr
        self.retries = profile.read_retries if cmd.effect is Effect.READ else 0
        self.head = self.tail = None
        if cmd.request is None:
            datagram = p.build_datagram(cmd.code, p.REQUEST, b"", sequence=0, auth_code=profile.auth_code)
            self.head, self.tail = datagram[:SEQ_AT], datagram[SEQ_AT + 2:]


class Session:
    def __init__(self, profile: ConnectionProfile, *, first_sequence: int = 1) -> None:
        self.profile = profile
        self._seq = (first_sequence - 1) & 0xFFFF
        self._ids = itertools.count(1)
        #: lanes, pacing slots and send times by the endpoint's (host, port) tuple
        self._queues: dict[tuple, deque[Exchange]] = {}
        self._next_slot: dict[tuple, float] = {}
        #: the priority lane (STOP): FIFO, served before the queue at the controller's minimum interval
        self._urgent: dict[tuple, deque[Exchange]] = {}
        self._last_sent: dict[tuple, float] = {}
        self._queued = 0  # exchanges in all lanes
        self._prepared: dict[int, _Prepared] = {}
        self._pacing = profile.pacing_ms / 1000.0
        self._in_flight: dict[tuple, Exchange] = {}
        self._deadlines: dict[int, float] = {}
        self._recent: dict[tuple, tuple[Exchange, float]] = {}
        self._outbox: list[tuple[bytes, tuple[str, int]]] = []
        self._events: deque[Event] = deque()
        self._subs: dict[int, Subscription] = {}
        self._sub_ids = itertools.count(1)
        #: the exchange log lines (sent, reply, no reply); an adapter may turn `lines.defer` on and
        #: flush them once the datagram is out and the reply handed on (see deferred_log)
        self.lines = DeferredLog(log)

    # ---------------------------------------------------------------------------------------
    # requests

    def next_sequence(self) -> int:
        self._seq = (self._seq + 1) & 0xFFFF
        return self._seq

    def peek_sequence(self) -> int:
        """The sequence number the next request will carry (for previews), without taking it."""
        return (self._seq + 1) & 0xFFFF

    def request(self, command: Command | int | str, body: Any = None, *, now: float, retries: int | None = None,
                timeout_ms: int | None = None, tag: Any = None, urgent: bool = False, keep_counts: bool = False,
                unchecked: bool = False, overrides: dict | None = None) -> Exchange:
        """Queue one exchange. `retries` defaults to the profile's for read-only queries and to 0
        for anything that moves the vehicle or writes state; `urgent` puts it in the priority lane
        (STOP): urgent exchanges leave in the order asked, ahead of everything queued, back to back at
        the controller's minimum interval (50 ms after the previous datagram) instead of the
        profile's pacing; the queue waits until the lane is empty."""
        prep = self._prepared.get(command) if type(command) is int else None
        if prep is None:
            prep = self._prepare(command)
        cmd = prep.command
        if retries is None:
            retries = prep.retries
        if retries < 0:
            raise LocalProtocolError(f"retries must be 0 or more, got {retries}")
        body = dict(body) if body else {}
        self._seq = seq = (self._seq + 1) & 0xFFFF
        if prep.head is not None and not body and not overrides:  # a query without data (0x17 …): the header
            datagram = prep.head + _U16.pack(seq) + prep.tail
        else:
            datagram = p.encode_request(cmd, body, sequence=seq, auth_code=self.profile.auth_code,
                                        keep_counts=keep_counts, unchecked=unchecked, overrides=overrides)
        ex = Exchange(next(self._ids), cmd, body, prep.endpoint, seq, datagram, now,
                      (timeout_ms or self.profile.timeout_ms) / 1000.0, retries, tag)
        addr = prep.addr
        if not urgent and not self._queued and now >= self._next_slot.get(addr, now):
            self._transmit(ex, now)  # nothing waits and the slot is open: out at once, as _pump would
            self._last_sent[addr] = now
            self._next_slot[addr] = now + self._pacing
            return ex
        lane = self._urgent if urgent else self._queues
        q = lane.get(addr)
        if q is None:
            q = lane[addr] = deque()
        q.append(ex)
        self._queued += 1
        self._pump(now)
        return ex

    def _prepare(self, command: Command | int | str) -> _Prepared:
        """The constants of `command` (resolved: an unknown one raises LocalProtocolError); kept
        for commands given by code."""
        cmd = p.resolve_command(command)
        prep = self._prepared.get(cmd.code)
        if prep is None or prep.command is not cmd:
            prep = _Prepared(cmd, self.profile)
            if type(command) is int and p.REGISTRY.get(command) is cmd:
                self._prepared[command] = prep
        return prep

    def cancel(self, exchange: Exchange, now: float) -> None:
        """Stop waiting for an exchange; a reply that still comes is reported as late."""
        if exchange.done:
            return
        for lane in (self._queues, self._urgent):
            q = lane.get(exchange.endpoint.addr)
            if q is not None and exchange in q:
                q.remove(exchange)
                self._queued -= 1
        if self._in_flight.get(exchange.key) is exchange:
            del self._in_flight[exchange.key]
            self._deadlines.pop(exchange.id, None)
            self._remember(exchange, now)
        exchange.state = ExchangeState.CANCELLED
        self._events.append(Cancelled(exchange))

    def cancel_all(self, now: float) -> None:
        for q in [*self._urgent.values(), *self._queues.values()]:
            for ex in list(q):
                self.cancel(ex, now)
        for ex in list(self._in_flight.values()):
            self.cancel(ex, now)

    @property
    def awaiting_reply(self) -> bool:
        """Some request is out and its reply (or timeout) still to come."""
        return bool(self._in_flight)

    @property
    def pending_sends(self) -> bool:
        """Datagrams to hand out, or exchanges waiting for a send slot."""
        return bool(self._outbox or self._queued)

    @property
    def pending(self) -> int:
        """Exchanges queued or in flight."""
        return self._queued + len(self._in_flight)

    # ---------------------------------------------------------------------------------------
    # subscriptions

    def subscribe(self, items: list[tuple[int, int, int]], *, now: float, uuid: str | None = None,
                  tag: Any = None) -> Subscription:
        """Subscribe to pushed replies: items of (command 0xAF/0xB0, interval ms, duration ms)."""
        slots = p.REGISTRY.get(SUBSCRIBE).limits.slots or 0
        if not items or len(items) > slots:
            raise LocalProtocolError(f"a subscription takes 1 to {slots} items (0xB1 has {slots} slots)")
        for code, interval, duration in items:
            cmd = p.REGISTRY.get(code)
            if cmd is None or not cmd.pushable:
                raise LocalProtocolError(f"0x{code:02X} cannot be subscribed to; only 0xAF and 0xB0 are pushed")
            if interval <= 0 or duration <= 0:
                raise LocalProtocolError("subscription interval and duration must be positive")
        ep = self.profile.endpoint_for(p.REGISTRY.get(SUBSCRIBE))
        sub = Subscription(next(self._sub_ids), uuid or uuidlib.uuid4().hex, ep, tuple(items), tag=tag)
        self._subs[sub.id] = sub
        self._send_subscription(sub, now)
        self._events.append(SubscriptionChanged(sub, "requested"))
        return sub

    def unsubscribe(self, sub: Subscription, now: float) -> None:
        """Stop renewing, and tell the controller (same uuid, no slots in use)."""
        if not sub.active:
            return
        sub.active = False
        self._subs.pop(sub.id, None)
        self.request(SUBSCRIBE, {"subscriptions": [], "uuid": sub.uuid}, now=now, tag=_SubscriptionTag(sub, None))
        self._events.append(SubscriptionChanged(sub, "cancelled"))

    @property
    def subscriptions(self) -> list[Subscription]:
        return list(self._subs.values())

    def _send_subscription(self, sub: Subscription, now: float) -> None:
        body = {"subscriptions": [{"command": c, "interval": i, "duration": d} for c, i, d in sub.items],
                "uuid": sub.uuid}
        self.request(SUBSCRIBE, body, now=now, tag=_SubscriptionTag(sub, sub.tag))
        sub.renew_at = now + sub.duration * RENEW_AT
        if sub.expires_at < now:
            sub.expires_at = now + sub.duration

    # ---------------------------------------------------------------------------------------
    # I/O boundary

    def datagrams_to_send(self, now: float) -> list[tuple[bytes, tuple[str, int]]]:
        if self._queued:
            self._pump(now)
        out = self._outbox
        if not out:
            return []
        self._outbox = []
        return out

    def get_timer(self) -> float | None:
        """The next time `handle_timer` has work to do, or None."""
        deadlines = self._deadlines
        if not self._queued and not self._subs:  # the usual case: a reply awaited, or nothing
            return min(deadlines.values()) if deadlines else None
        times = list(deadlines.values())
        if self._queued:
            times.extend(self._urgent_slot(ep) for ep, q in self._urgent.items() if q)
            times.extend(self._next_slot[ep] for ep, q in self._queues.items()
                         if q and not self._urgent.get(ep) and ep in self._next_slot)
        if self._subs:
            times.extend(s.renew_at for s in self._subs.values() if s.active)
        return min(times) if times else None

    def handle_timer(self, now: float) -> None:
        deadlines = self._deadlines
        if deadlines:  # (empty ones cost nothing: a timer is often only a pacing slot)
            for ex_id in [ex_id for ex_id, deadline in deadlines.items() if deadline <= now]:
                self._expire(ex_id, now)
        if self._subs:
            for sub in list(self._subs.values()):
                if sub.active and now >= sub.renew_at:
                    self._events.append(SubscriptionChanged(sub, "renewing"))
                    self._send_subscription(sub, now)
        recent = self._recent
        while recent:  # oldest first (see _remember): stop at the first one still remembered
            key = next(iter(recent))
            if recent[key][1] >= now:
                break
            del recent[key]
        self._pump(now)

    def receive_datagram(self, data: bytes, addr: tuple, now: float) -> None:
        addr = (addr[0], addr[1])
        # the match key straight from the bytes: the header is decoded once, by decode() below
        key = None if len(data) < p.HEADER_SIZE else \
            (addr, _U16.unpack_from(data, SEQ_AT)[0], data[COMMAND_AT])
        ex = self._in_flight.get(key) if key else None
        sent = ex or self._recent_exchange(key)
        packet = p.decode(data, request=ex.body if ex is not None else (sent.body if sent is not None else None))
        header = packet.header if key is not None else None
        if sent is not None and header["auth_code"] != sent.datagram[:AUTH_SIZE]:
            packet.diagnostics.append(auth_mismatch(header["auth_code"], sent.datagram[:AUTH_SIZE]))
        self._events.append(_new(DatagramReceived, (data, addr, now, packet, sent)))
        if header is None:
            self._events.append(BadDatagram(data, addr, packet, f"{len(data)} bytes: shorter than a header"))
            return
        if header["message_type"] != p.REPLY:
            self._events.append(BadDatagram(data, addr, packet, "not a reply (message type "
                                            f"0x{header['message_type']:02X})"))
            return
        if ex is not None:
            self._complete(ex, packet, now)
            return
        recent = self._recent_exchange(key)
        if recent is not None:
            if recent.state is ExchangeState.ANSWERED:
                self._events.append(DuplicateReply(recent, packet))
            else:
                self._events.append(LateReply(recent, packet))
            return
        subs = self._subscriptions_for(header["command"], addr)
        if subs:  # pushes carry no uuid: every subscriber to this command from this peer gets them
            for sub in subs:
                sub.pushes += 1
                sub.last_push = now
                sub.expires_at = max(sub.expires_at, now)
                self._events.append(Pushed(sub, packet))
            return
        self._events.append(UnmatchedReply(packet, addr, self._why_unmatched(header, addr)))

    def next_event(self) -> Event | None:
        return self._events.popleft() if self._events else None

    def events(self) -> list[Event]:
        out = list(self._events)
        self._events.clear()
        return out

    # ---------------------------------------------------------------------------------------
    # internals

    def _urgent_slot(self, ep: tuple) -> float:
        last = self._last_sent.get(ep)
        return -float("inf") if last is None else last + MIN_PACING_MS / 1000.0

    def _pump(self, now: float) -> None:
        if not self._queued:
            return  # nothing queued (the usual case after a request has gone): no per-endpoint walk
        pacing = self._pacing
        for ep, q in self._urgent.items():
            if q and now >= self._urgent_slot(ep):
                self._queued -= 1
                self._transmit(q.popleft(), now)
                self._last_sent[ep] = now
                self._next_slot[ep] = now + pacing
        for ep, q in self._queues.items():
            if q and not self._urgent.get(ep) and now >= self._next_slot.get(ep, now):
                self._queued -= 1
                self._transmit(q.popleft(), now)
                self._last_sent[ep] = now
                self._next_slot[ep] = now + pacing

    def _transmit(self, ex: Exchange, now: float) -> None:
        ex.attempts += 1
        ex.state = ExchangeState.IN_FLIGHT
        if ex.first_sent is None:
            ex.first_sent = now
        ex.last_sent = now
        key = ex.key
        self._in_flight[key] = ex
        self._deadlines[ex.id] = now + ex.timeout
        self._outbox.append((ex.datagram, key[0]))
        self._events.append(_new(DatagramSent, (ex.datagram, key[0], now, ex, ex.attempts)))
        self.lines.lazy(DEBUG, _sent, ex, ex.attempts)

    def _expire(self, ex_id: int, now: float) -> None:
        del self._deadlines[ex_id]
        ex = next((e for e in self._in_flight.values() if e.id == ex_id), None)
        if ex is None:
            return
        del self._in_flight[ex.key]
        if ex.retries > 0:
            ex.retries -= 1
            ex.state = ExchangeState.QUEUED
            self._events.append(Retrying(ex, ex.attempts + 1))
            q = self._queues.get(ex.key[0])
            if q is None:
                q = self._queues[ex.key[0]] = deque()
            q.appendleft(ex)
            self._queued += 1
            # a reply to the earlier attempt still matches: it carries the same sequence number
            return
        ex.state = ExchangeState.TIMED_OUT
        self._remember(ex, now)
        self._events.append(TimedOut(ex))
        self.lines.log(DEBUG, "no reply to %s seq=%d from %s after %d attempt(s)", ex.command.hex, ex.sequence,
                       ex.endpoint, ex.attempts)
        if isinstance(ex.tag, _SubscriptionTag):
            self._events.append(SubscriptionChanged(ex.tag.sub, "unanswered", "0xB1 got no reply"))

    def _complete(self, ex: Exchange, packet: p.Packet, now: float) -> None:
        del self._in_flight[ex.key]
        self._deadlines.pop(ex.id, None)
        ex.state = ExchangeState.ANSWERED
        ex.reply = packet
        ex.rtt = now - (ex.last_sent if ex.last_sent is not None else now)
        recent = self._recent  # _remember, inline: every answered exchange passes here
        recent.pop(ex.key, None)
        recent[ex.key] = (ex, now + HISTORY_S)
        self._events.append(_new(ReplyReceived, (ex, packet, ex.rtt)))
        self.lines.lazy(DEBUG, _replied, ex, packet, ex.rtt)
        if isinstance(ex.tag, _SubscriptionTag) and ex.tag.sub.active:
            sub = ex.tag.sub
            ok = packet.exec_code == p.ExecCode.OK and packet.body.get("errcode", 0) == SubscribeResult.OK
            if ok:
                sub.confirmed = True
                sub.expires_at = (ex.last_sent if ex.last_sent is not None else now) + sub.duration
                self._events.append(SubscriptionChanged(sub, "confirmed"))
            else:
                sub.active = False
                self._subs.pop(sub.id, None)
                why = (f"exec 0x{packet.exec_code:02X} {packet.exec_meaning()}" if packet.exec_code
                       else "errcode 1 (failed)")
                self._events.append(SubscriptionChanged(sub, "refused", why))

    def _remember(self, ex: Exchange, now: float) -> None:
        """Keep an ended exchange HISTORY_S long to recognise late and duplicate replies; the
        dict stays ordered by expiry (a reused key moves to the end), so pruning is O(1)."""
        self._recent.pop(ex.key, None)
        self._recent[ex.key] = (ex, now + HISTORY_S)

    def _recent_exchange(self, key: tuple | None) -> Exchange | None:
        if key is None:
            return None
        hit = self._recent.get(key)
        return hit[0] if hit else None

    def _subscriptions_for(self, command: int, addr: tuple) -> list[Subscription]:
        return [sub for sub in self._subs.values()
                if sub.active and command in sub.commands and sub.endpoint.host == addr[0]]

    def _why_unmatched(self, header: dict, addr: tuple) -> str:
        seq, code = header["sequence"], header["command"]
        for (a, s, c), ex in self._in_flight.items():
            if s == seq and c == code:
                return f"sequence {seq} of 0x{code:02X} was sent to {a[0]}:{a[1]}, this came from {addr[0]}:{addr[1]}"
            if s == seq and a == addr:
                return f"sequence {seq} was a 0x{c:02X} request, this reply is for 0x{code:02X}"
        return f"no request 0x{code:02X} with sequence {seq} is waiting for {addr[0]}:{addr[1]}"
