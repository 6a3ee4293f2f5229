"""Captured records as the session core's own events, so views fed by a session bridge show a
capture, a replay or a relay exactly as they show live traffic (no view has a special case).

`SessionEvents.of(record, stamp)` returns what a `SessionBridge` would have emitted when that
datagram passed: a request is a `DatagramSent` (with an `Exchange` standing for it); a reply that
answers one is a `DatagramReceived` and a `ReplyReceived`; a reply of a pushable command no
request asked for is a `DatagramReceived` and a `Pushed`; any other reply is a
`DatagramReceived` and an `UnmatchedReply`. `stamp` is the monotonic time the views see (the
capture's own time mapped with `wall_to_monotonic`, or "now" for a replay as if live).
"""

from __future__ import annotations

import time
from itertools import count

from kctool.capture.exchanges import Record
from kctool.session.events import (
    DatagramReceived, DatagramSent, Exchange, ExchangeState, Pushed, ReplyReceived, UnmatchedReply,
)
from kctool.session.profile import Endpoint

#: Exchange.tag of every exchange that stands for a captured one (views can tell if they must)
CAPTURED = "captured"


def wall_to_monotonic(t: float) -> float:
    """A wall-clock time as the session clock (``time.monotonic()``) reads it now."""
    return t - (time.time() - time.monotonic())


class SessionEvents:
    """Stateful: a reply's exchange is the one made for its request (by record identity)."""

    def __init__(self) -> None:
        self._ids = count(-1, -1)  # negative: never a live exchange's id
        self._exchanges: dict[int, Exchange] = {}

    def of(self, rec: Record, stamp: float) -> list:
        cmd = rec.packet.command
        if rec.is_request:
            if cmd is None:
                return []
            ex = Exchange(next(self._ids), cmd, rec.packet.body, Endpoint(rec.dst[0], rec.dst[1] or 1),
                          rec.sequence, rec.data, stamp, 1.0, 0, tag=CAPTURED,
                          state=ExchangeState.IN_FLIGHT, attempts=1, first_sent=stamp, last_sent=stamp)
            self._exchanges[id(rec)] = ex
            return [DatagramSent(rec.data, rec.dst, stamp, ex)]
        req = rec.request
        ex = self._exchanges.pop(id(req), None) if req is not None else None
        if ex is not None:
            ex.state, ex.reply, ex.rtt = ExchangeState.ANSWERED, rec.packet, rec.rtt or 0.0
            return [DatagramReceived(rec.data, rec.src, stamp, rec.packet, ex),
                    ReplyReceived(ex, rec.packet, rec.rtt or 0.0)]
        out: list = [DatagramReceived(rec.data, rec.src, stamp, rec.packet, None)]
        if rec.pushed:
            out.append(Pushed(None, rec.packet))
        else:
            out.append(UnmatchedReply(rec.packet, rec.src, "no request for it in the capture"))
        return out

    def forget(self) -> None:
        self._exchanges.clear()
