"""The relay's sans-I/O core: who forwards to whom, and what passed by.

A relay has pairs ``listen → upstream`` (a dispatcher talks to `listen`, the vehicle listens on
`upstream`). Every client of a pair gets its own *channel*: the adapter sends that client's
datagrams to the vehicle from a socket of its own, so the vehicle sees one source port per
client and its replies find the way back. The core keeps that mapping and decodes, matches and
judges (`Conformance`) each datagram after the adapter has forwarded it; it never touches bytes
on the way through.

    core = RelayCore([(("0.0.0.0", 17800), ("10.0.0.9", 17800))])
    ch = core.channel_for(0, client_addr)        # adapter: create a socket for a new channel
    events = core.observe_client(ch, data, now)  # after sending: Passed / Finding events
"""

from __future__ import annotations

import statistics
from collections import Counter
from dataclasses import dataclass, field

from kctool.capture.exchanges import ExchangeMatcher, Record
from kctool.relay.conformance import DISPATCHER, VEHICLE, Conformance, Finding

Addr = tuple[str, int]


@dataclass(frozen=True)
class Pair:
    listen: Addr
    upstream: Addr


@dataclass(eq=False)
class Channel:
    id: int
    pair: int
    client: Addr
    #: the address the vehicle sees this client as (the adapter sets it once its socket is bound)
    local: Addr = ("0.0.0.0", 0)
    datagrams: int = 0


@dataclass(frozen=True)
class Passed:
    """A datagram went through; `record` is its decoding (None: not UDP 2.0)."""

    channel: Channel
    side: str  # who sent it: "dispatcher" | "vehicle"
    src: Addr
    dst: Addr
    data: bytes
    time: float
    record: Record | None


@dataclass
class RelaySummary:
    datagrams: Counter = field(default_factory=Counter)  # by side
    not_kctool: int = 0
    exchanges: int = 0
    unanswered: int = 0
    rtts: list = field(default_factory=list)
    findings: Counter = field(default_factory=Counter)

    def lines(self) -> list[str]:
        out = [f"relayed {self.datagrams[DISPATCHER]} datagram(s) from dispatchers, "
               f"{self.datagrams[VEHICLE]} from vehicles ({self.not_kctool} not UDP 2.0)",
               f"{self.exchanges} exchange(s) answered, {self.unanswered} request(s) unanswered"]
        if self.rtts:
            ms = [r * 1000 for r in self.rtts]
            out.append(f"rtt min {min(ms):.2f} ms, median {statistics.median(ms):.2f} ms, max {max(ms):.2f} ms")
        if self.findings:
            out.append(f"{sum(self.findings.values())} conformance finding(s):")
            out += [f"  {n:5d}  {rule} ({side})" for (rule, side), n in sorted(self.findings.items())]
        else:
            out.append("no conformance findings")
        return out


class RelayCore:
    def __init__(self, pairs: list[Pair] | list[tuple[Addr, Addr]], *,
                 conformance: Conformance | None = None) -> None:
        self.pairs = [p if isinstance(p, Pair) else Pair(*p) for p in pairs]
        self.channels: list[Channel] = []
        self._by_client: dict[tuple[int, Addr], Channel] = {}
        self.matcher = ExchangeMatcher()
        self.conformance = conformance or Conformance()
        self.summary = RelaySummary()

    # routing ----------------------------------------------------------------------------------
    def channel_for(self, pair: int, client: Addr) -> tuple[Channel, bool]:
        """The channel of `client` on `pair`, and whether it is new (the adapter opens a socket)."""
        ch = self._by_client.get((pair, client))
        if ch is not None:
            return ch, False
        ch = Channel(len(self.channels), pair, client)
        self.channels.append(ch)
        self._by_client[(pair, client)] = ch
        return ch, True

    def upstream(self, ch: Channel) -> Addr:
        return self.pairs[ch.pair].upstream

    # observing --------------------------------------------------------------------------------
    def observe_client(self, ch: Channel, data: bytes, now: float) -> list:
        """A datagram from the dispatcher went to the vehicle (the vehicle saw it from ch.local)."""
        return self._observe(ch, DISPATCHER, ch.client, self.upstream(ch), data, now)

    def observe_vehicle(self, ch: Channel, data: bytes, now: float) -> list:
        """A datagram from the vehicle went back to the dispatcher."""
        return self._observe(ch, VEHICLE, self.upstream(ch), ch.client, data, now)

    def _observe(self, ch: Channel, side: str, src: Addr, dst: Addr, data: bytes, now: float) -> list:
        ch.datagrams += 1
        self.summary.datagrams[side] += 1
        # matched on the dispatcher's view of the conversation: client <-> vehicle
        rec = self.matcher.feed(now, src, dst, data)
        events: list = [Passed(ch, side, src, dst, data, now, rec)]
        if rec is None:
            self.summary.not_kctool += 1
            return events
        if rec.rtt is not None:
            self.summary.exchanges += 1
            self.summary.rtts.append(rec.rtt)
        for f in self.conformance.check(rec):
            events.append(f)
            self.summary.findings[(f.rule, f.side)] += 1
        return events

    def tick(self, now: float) -> list[Finding]:
        out = self.conformance.tick(now)
        for f in out:
            self.summary.findings[(f.rule, f.side)] += 1
        return out

    def finish(self, now: float) -> RelaySummary:
        self.tick(now)
        self.summary.unanswered = len(self.matcher.open_requests())
        return self.summary
