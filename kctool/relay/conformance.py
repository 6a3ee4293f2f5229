"""Conformance findings: what a dispatcher (or a vehicle) does against the spec and the
controller's rules, judged from the traffic passing a relay or stored in a capture.

Sans-I/O: `Conformance.check(record)` for every matched record (`kctool.capture.Record`, time
in seconds) and `tick(now)` now and then return `Finding`s. Rules, each naming the side at fault:

    too-fast          dispatcher   a request less than the controller's minimum interval
                                   (session.profile.MIN_PACING_MS, spec §2) after the previous
                                   one to the same vehicle port
    sequence-reused   dispatcher   a different request with the sequence number of an exchange
                                   still open (a retransmission of the same bytes is not one)
    reply-not-awaited dispatcher   a new request while the previous one's reply is still due
                                   (the controller answers one exchange at a time)
    subscription-expired dispatcher a 0xB1 subscription ran out without a renewal (same uuid)
    order-sequence    dispatcher   an 0xAE that does not continue the last accepted one: a further
                                   task key must be +1 and start at the last sequence number,
                                   a new order at 0, points even / paths odd in order
    data-length       sender       header data_length big-endian or not the data area's length
    unmatched-reply   vehicle      a reply to no request (and not a subscription push)
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from kctool.capture.exchanges import Record
from kctool.protocol.header import ExecCode
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, WithText
from kctool.session.profile import MIN_PACING_MS

DISPATCHER, VEHICLE = "dispatcher", "vehicle"
#: a request still waits for its reply for this long (s); after it the dispatcher may go on
OPEN_WINDOW = 1.0
SUBSCRIBE, ORDER = 0xB1, 0xAE
_LENGTH_CODES = ("big-endian-length", "length-mismatch")

RULES = ("too-fast", "sequence-reused", "reply-not-awaited", "subscription-expired", "order-sequence",
         "data-length", "unmatched-reply")


#: the catalogue context of the findings' sentences (kctool_zh_CN.ts)
CTX = "kctool.relay"


@dataclass(frozen=True)
class Finding(WithText):
    """`text` is the sentence as a `Text` (the GUI shows it translated); `message` its English."""

    rule: str
    side: str  # "dispatcher" | "vehicle"
    text: Text
    time: float
    record: Record | None = None

    def __str__(self) -> str:
        where = f" (frame {self.record.index})" if self.record is not None and self.record.index else ""
        return f"[{self.side}] {self.rule}: {self.message}{where}"

    def to_json(self) -> dict:
        return {"finding": self.rule, "side": self.side, "message": self.message, "time": round(self.time, 6),
                **({"frame": self.record.index} if self.record is not None and self.record.index else {})}


def _ms(s: float) -> str:
    return f"{s * 1000:.1f} ms"


def _addr(a: tuple) -> str:
    return f"{a[0]}:{a[1]}"


class Conformance:
    def __init__(self, *, min_interval_ms: float = MIN_PACING_MS, open_window: float = OPEN_WINDOW) -> None:
        self.min_interval = min_interval_ms / 1000.0
        self.open_window = open_window
        self._last_request: dict[tuple, Record] = {}  # (client, vehicle) -> last request
        self._subs: dict[tuple, tuple[float, Record]] = {}  # (client, vehicle, uuid) -> (expiry, request)
        self._orders: dict[tuple, tuple[int, int, int]] = {}  # (client, vehicle) -> (order, key, last seq)
        self._pending_orders: dict[int, tuple[tuple, tuple[int, int, int]]] = {}
        self.counts: Counter[tuple[str, str]] = Counter()

    def _found(self, out: list, rule: str, side: str, message: Text | str, t: float, rec: Record | None) -> None:
        out.append(Finding(rule, side, message, t, rec))
        self.counts[(rule, side)] += 1

    def check(self, rec: Record) -> list[Finding]:
        out: list[Finding] = []
        out += self.tick(rec.time)
        for d in rec.packet.diagnostics:
            if d.code in _LENGTH_CODES:
                side = DISPATCHER if rec.is_request else VEHICLE
                self._found(out, "data-length", side, f"{rec.packet.summary()}: {d.message}", rec.time, rec)
        if rec.is_request:
            self._request(rec, out)
        else:
            self._reply(rec, out)
        return out

    def _request(self, rec: Record, out: list) -> None:
        link = (rec.src, rec.dst)
        prev = self._last_request.get(link)
        self._last_request[link] = rec
        if prev is not None:
            gap = rec.time - prev.time
            retransmit = prev.data == rec.data
            if gap < self.min_interval:
                self._found(out, "too-fast", DISPATCHER, Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.relay", "{packet} {gap} after the previous request to {dst}; the controller needs at "
                    "least {min}"), packet=rec.packet.summary(), gap=_ms(gap), dst=_addr(rec.dst),
                    min=_ms(self.min_interval)), rec.time, rec)
            still_open = prev.reply is None and gap < self.open_window
            if still_open and not retransmit:
                if prev.sequence == rec.sequence:
                    self._found(out, "sequence-reused", DISPATCHER, Text(CTX, QT_TRANSLATE_NOOP(
                        "kctool.relay", "{packet} reuses sequence {seq} of {prev} sent {gap} earlier and not "
                        "answered yet"), packet=rec.packet.summary(), seq=rec.sequence, prev=prev.packet.summary(),
                        gap=_ms(gap)), rec.time, rec)
                else:
                    self._found(out, "reply-not-awaited", DISPATCHER, Text(CTX, QT_TRANSLATE_NOOP(
                        "kctool.relay", "{packet} sent {gap} after seq={seq} (0x{code:02X}) without waiting for its "
                        "reply"), packet=rec.packet.summary(), gap=_ms(gap), seq=prev.sequence, code=prev.code),
                        rec.time, rec)
        if rec.code == SUBSCRIBE and rec.packet.ok:
            self._subscribe(rec)
        elif rec.code == ORDER and rec.packet.ok:
            self._order(rec, out)

    def _subscribe(self, rec: Record) -> None:
        body = rec.packet.body
        key = (rec.src, rec.dst, body.get("uuid", ""))
        items = [s for s in body.get("subscriptions", []) if s.get("command")]
        if not items:
            self._subs.pop(key, None)  # an empty subscription cancels
            return
        duration = min(s.get("duration", 0) for s in items) / 1000.0
        self._subs[key] = (rec.time + duration, rec)

    def _order(self, rec: Record, out: list) -> None:
        body = rec.packet.body
        link = (rec.src, rec.dst)
        order, key = body.get("order_id", 0), body.get("task_key", 0)
        seqs = sorted([p.get("sequence", 0) for p in body.get("points", []) if isinstance(p, dict)]
                      + [p.get("sequence", 0) for p in body.get("paths", []) if isinstance(p, dict)])
        if not seqs:
            return
        first = seqs[0]
        last = self._orders.get(link)
        problem: Text | None = None
        if last is not None and last[0] == order:
            if key != last[1] + 1:
                problem = Text(CTX, QT_TRANSLATE_NOOP("kctool.relay", "task key {key} of order {order} does not "
                                                                      "follow {last}"), key=key, order=order, last=last[1])
            elif first != last[2]:
                problem = Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.relay", "task key {key} of order {order} starts at sequence {first}; the last one ended "
                    "at {last}"), key=key, order=order, first=first, last=last[2])
        elif first != 0:
            problem = Text(CTX, QT_TRANSLATE_NOOP("kctool.relay", "new order {order} starts at sequence {first}, "
                                                                  "not 0"), order=order, first=first)
        if not problem and seqs != list(range(first, first + len(seqs))):
            problem = Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.relay", "order {order} task key {key}: sequence numbers {seqs} are not consecutive"),
                order=order, key=key, seqs=seqs)
        if problem:
            self._found(out, "order-sequence", DISPATCHER, problem, rec.time, rec)
        self._pending_orders[id(rec)] = (link, (order, key, seqs[-1]))

    def _reply(self, rec: Record, out: list) -> None:
        req = rec.request
        if req is None:
            if not rec.pushed:
                self._found(out, "unmatched-reply", VEHICLE, Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.relay", "{packet} answers no request from {dst}"), packet=rec.packet.summary(),
                    dst=_addr(rec.dst)), rec.time, rec)
            return
        pending = self._pending_orders.pop(id(req), None)
        if pending is not None and rec.packet.exec_code == ExecCode.OK:
            self._orders[pending[0]] = pending[1]

    def tick(self, now: float) -> list[Finding]:
        """Subscriptions that ran out by `now` without a renewal."""
        out: list[Finding] = []
        for key, (expiry, rec) in list(self._subs.items()):
            if now > expiry:
                del self._subs[key]
                self._found(out, "subscription-expired", DISPATCHER, Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.relay", "0x{code:02X} subscription uuid={uuid!r} from {src} ran out {late} before a "
                    "renewal (sent at seq={seq})"), code=SUBSCRIBE, uuid=key[2], src=_addr(key[0]),
                    late=_ms(now - expiry), seq=rec.sequence), expiry, rec)
        return out

    def total(self) -> int:
        return sum(self.counts.values())

    def summary_lines(self) -> list[str]:
        if not self.counts:
            return ["no conformance findings"]
        return [f"{n:5d}  {rule} ({side})" for (rule, side), n in sorted(self.counts.items())]
