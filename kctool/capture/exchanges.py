"""Captured datagrams to kctool records: which are UDP 2.0, which request each reply answers.

`ExchangeMatcher` is sans-I/O: feed it datagrams with their time and endpoints (from a capture
file, a relay or a replay) and it returns a `Record` for each UDP 2.0 datagram, decoded with
kctool's codec, a reply matched to its request by sequence number, command and the pair of
endpoints (a reply goes from the request's destination back to its source). A 0x02 reply is
decoded with its request's member list. Anything that is not UDP 2.0 returns None and is
counted in `skipped`.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from kctool.protocol import HEADER_SIZE, REPLY, REQUEST, Packet, decode
from kctool.protocol.explain import body_line
from kctool.protocol.header import SERVICE_CODE, VERSION

#: a request waits this long (seconds) for its reply before a same-numbered reply stops matching
MATCH_WINDOW = 10.0

Addr = tuple[str, int]


def looks_like_kctool(payload: bytes) -> bool:
    """The heuristic Wireshark's dissector uses too: version @0x10, service @0x14, type ≤ 1."""
    return (len(payload) >= HEADER_SIZE and payload[0x10] == VERSION and payload[0x14] == SERVICE_CODE
            and payload[0x11] <= REPLY)


@dataclass(eq=False, slots=True)
class Record:
    """One UDP 2.0 datagram of a capture (or relay), decoded."""

    time: float  # wall clock, seconds since the epoch
    src: Addr
    dst: Addr
    data: bytes
    packet: Packet
    index: int = 0  # packet number in its file (from 1), 0 when live
    comment: str = ""
    #: the request a reply answers (None: unanswered request, or a reply nobody asked for)
    request: "Record | None" = None
    reply: "Record | None" = None
    rtt: float | None = None  # seconds, on a reply that answered a request
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def is_request(self) -> bool:
        return self.packet.message_type == REQUEST

    @property
    def direction(self) -> str:
        return "reply" if self.packet.message_type == REPLY else "request"

    @property
    def sequence(self) -> int:
        return self.packet.header["sequence"]

    @property
    def code(self) -> int:
        return self.packet.header["command"]

    @property
    def pushed(self) -> bool:
        """A reply no request asked for, of a command a 0xB1 subscription pushes."""
        return not self.is_request and self.request is None and bool(self.packet.command
                                                                      and self.packet.command.pushable)

    def summary(self, lang: str = "en") -> str:
        """kctool's one-line summary: command, direction, sequence, exec, then the body."""
        line = body_line(self.packet, lang)
        head = self.packet.summary(lang)
        return f"{head} · {line}" if line else head


class ExchangeMatcher:
    def __init__(self, window: float = MATCH_WINDOW) -> None:
        self.window = window
        self._open: dict[tuple, Record] = {}
        self.skipped: Counter[str] = Counter()
        self.records = 0

    def feed(self, time: float, src: Addr, dst: Addr, payload: bytes, *, index: int = 0,
             comment: str = "") -> Record | None:
        if not looks_like_kctool(payload):
            self.skipped["not UDP 2.0"] += 1
            return None
        self.records += 1
        mtype, seq, code = payload[0x11], int.from_bytes(payload[0x12:0x14], "little"), payload[0x15]
        if mtype == REQUEST:
            rec = Record(time, src, dst, payload, decode(payload), index, comment)
            self._open[(src, dst, seq, code)] = rec  # a retransmission replaces the earlier copy
            if len(self._open) > 4096:
                self._expire(time)
            return rec
        req = self._open.get((dst, src, seq, code))
        if req is not None and time - req.time > self.window:
            req = None
        if req is not None:
            del self._open[(dst, src, seq, code)]
        packet = decode(payload, request=req.packet if req is not None else None)
        rec = Record(time, src, dst, payload, packet, index, comment, request=req)
        if req is not None:
            req.reply = rec
            rec.rtt = max(0.0, time - req.time)
        return rec

    def open_requests(self) -> list[Record]:
        return list(self._open.values())

    def _expire(self, now: float) -> None:
        for k in [k for k, r in self._open.items() if now - r.time > self.window]:
            del self._open[k]
