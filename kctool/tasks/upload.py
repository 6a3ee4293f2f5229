"""Sending a split task packet by packet, sans-I/O, driven by the session's events.

    up = Uploader(session, split_task(0xF5, task), kind=0xF5)
    up.start(now)
    ...for every session event:  for e in up.handle(event, now): show(e)
    up.cancel(now)

Each packet goes out as soon as the previous one is acknowledged with exec code 0x00: the
uploader queues it at once and the session's pacing (50-500 ms per endpoint) spaces the
datagrams, so an upload takes about packets × pacing and never waits on a timer of its own.

An upload stops at the first packet that is refused (exec code ≠ 0: its meaning from the
spec's table, e.g. 0x84 "splice offset does not match"), that gets no reply in time, or when
cancelled. Packets are not retried: a lost *reply* to a packet that did arrive would make the
retry a second copy the controller refuses (0x84/0x85), so a timeout is reported as such and
the user uploads again (the first packet, offset 0 / path sequence 0, restarts the task).

`faults` is for commissioning tests of the controller: ``{packet_index: {field: value}}``
replaces fields of that packet before it is sent, encoded with the codec's fault options
(`unchecked` range checks, `keep_counts` so a count can lie).
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from kctool import protocol as p
from kctool.session.core import Session
from kctool.session.events import Cancelled, DatagramSent, Exchange, ReplyReceived, TimedOut
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import TaskKind

CTX = "kctool.tasks"


class PacketState(enum.Enum):
    WAITING = "waiting"  # not queued yet
    QUEUED = "queued"  # handed to the session, waiting for its pacing slot
    SENT = "sent"  # on the wire, no reply yet
    ACKED = "acknowledged"
    REFUSED = "refused"  # a reply with an exec code other than 0
    TIMED_OUT = "timed out"
    CANCELLED = "cancelled"


class UploadState(enum.Enum):
    IDLE = "idle"
    RUNNING = "running"
    DONE = "done"
    FAILED = "failed"
    CANCELLED = "cancelled"


@dataclass
class PacketStatus:
    index: int
    #: where the packet sits: "offset 30" (0xF5/0xF6), "path sequence 2" (0xF7), None otherwise
    where: Text | None
    segments: int
    state: PacketState = PacketState.WAITING
    exec_code: int | None = None
    rtt: float | None = None
    exchange: Exchange | None = None

    def meaning(self, lang: str = "en") -> str:
        return "" if self.exec_code is None else p.exec_meaning(self.exec_code, lang)

    @property
    def position(self) -> str:
        """`where` in English ("" for none)."""
        return "" if self.where is None else str(self.where)

    @property
    def at(self) -> Text:
        """" (offset 30)" to follow the packet's number, or nothing."""
        if self.where is None:
            return Text(None, "")
        return Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", " ({where})"), where=self.where)


@dataclass(frozen=True)
class Progress:
    packets_done: int
    packets_total: int
    segments_done: int
    segments_total: int

    @property
    def fraction(self) -> float:
        return self.packets_done / self.packets_total if self.packets_total else 1.0


# -- what the uploader reports ----------------------------------------------------------------


@dataclass(frozen=True)
class PacketSent:
    index: int
    attempt: int
    time: float


@dataclass(frozen=True)
class PacketAcked:
    index: int
    rtt: float
    progress: Progress


@dataclass(frozen=True)
class UploadFinished:
    """The upload ended: `state` DONE, FAILED (refused or timed out) or CANCELLED.
    `text` is a sentence for the user (`message` its English); for a refusal `exec_code` and its
    meanings."""

    state: UploadState
    progress: Progress
    text: Text
    index: int | None = None  # the packet that failed
    exec_code: int | None = None
    meaning_en: str = ""
    meaning_zh: str = ""
    elapsed: float = 0.0

    @property
    def message(self) -> str:
        return str(self.text)


UploadEvent = PacketSent | PacketAcked | UploadFinished


class Uploader:
    """Uploads `packets` (request bodies from `split_task`) with command `kind` over `session`."""

    def __init__(self, session: Session, packets: Sequence[Mapping[str, Any]], *, kind: TaskKind | int | str,
                 faults: Mapping[int, Mapping[str, Any]] | None = None, timeout_ms: int | None = None,
                 tag: Any = None) -> None:
        self.session = session
        self.command = p.resolve_command(kind)
        #: the task kind, or None for other commands (a list of 0xAE messages uploads the same way)
        self.kind = TaskKind(self.command.code) if self.command.code in TaskKind._value2member_map_ else None
        if not packets:
            raise TaskError(Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "nothing to upload: no packets")))
        self.packets = [dict(b) for b in packets]
        self.faults = {int(k): dict(v) for k, v in (faults or {}).items()}
        for k in self.faults:
            if not 0 <= k < len(self.packets):
                raise TaskError(Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "fault for packet {k}: the upload has packets 0..{last}"),
                                     k=k, last=len(self.packets) - 1))
        self.timeout_ms = timeout_ms
        self.tag = tag
        self.status = [PacketStatus(i, _position(b), len(_rows(b))) for i, b in enumerate(self.packets)]
        self.state = UploadState.IDLE
        self.result: UploadFinished | None = None
        self.requests_made = 0  # adapters watch this to flush the session at once
        self._current: int | None = None
        self._started: float | None = None

    # -- public ---------------------------------------------------------------------------------

    @property
    def finished(self) -> bool:
        return self.state in (UploadState.DONE, UploadState.FAILED, UploadState.CANCELLED)

    @property
    def ok(self) -> bool:
        return self.state is UploadState.DONE

    @property
    def progress(self) -> Progress:
        done = [s for s in self.status if s.state is PacketState.ACKED]
        return Progress(len(done), len(self.status), sum(s.segments for s in done),
                        sum(s.segments for s in self.status))

    def start(self, now: float) -> None:
        if self.state is not UploadState.IDLE:
            raise TaskError(Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "this upload is already {state}"), state=self.state.value))
        self.state = UploadState.RUNNING
        self._started = now
        self._send(0, now)

    def handle(self, event: Any, now: float) -> list[UploadEvent]:
        """Feed every session event; returns what it meant for this upload (often nothing)."""
        if self._current is None or self.finished:
            return []
        st = self.status[self._current]
        ex = getattr(event, "exchange", None)
        if ex is not st.exchange:
            return []
        if isinstance(event, DatagramSent):
            st.state = PacketState.SENT
            return [PacketSent(st.index, event.attempt, event.time)]
        if isinstance(event, ReplyReceived):
            st.rtt = event.rtt
            st.exec_code = event.packet.exec_code
            if st.exec_code == p.ExecCode.OK:
                st.state = PacketState.ACKED
                out: list[UploadEvent] = [PacketAcked(st.index, event.rtt, self.progress)]
                if st.index + 1 < len(self.packets):
                    self._send(st.index + 1, now)
                else:
                    out.append(self._finish(UploadState.DONE, now, Text(CTX, QT_TRANSLATE_NOOP(
                        "kctool.tasks", "{packets} packet(s), {segments} segment(s) acknowledged"),
                        packets=len(self.packets), segments=self.progress.segments_done)))
                return out
            st.state = PacketState.REFUSED
            code = st.exec_code
            return [self._finish(UploadState.FAILED, now, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "packet {n} of {total}{at} refused: exec code 0x{code:02X} {meaning} ({meaning_zh}); "
                "upload stopped"), n=st.index + 1, total=len(self.packets), at=st.at, code=code,
                meaning=lambda lang: p.exec_meaning(code, lang), meaning_zh=p.exec_meaning(code, "zh")),
                st.index, code)]
        if isinstance(event, TimedOut):
            st.state = PacketState.TIMED_OUT
            waited = ex.timeout * ex.attempts
            return [self._finish(UploadState.FAILED, now, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "packet {n} of {total}{at}: no reply within {ms} ms; upload stopped"),
                n=st.index + 1, total=len(self.packets), at=st.at, ms=f"{waited * 1000:.0f}"), st.index)]
        if isinstance(event, Cancelled):  # someone else cancelled our exchange
            st.state = PacketState.CANCELLED
            return [self._finish(UploadState.CANCELLED, now, Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "upload cancelled")), st.index)]
        return []

    def cancel(self, now: float) -> list[UploadEvent]:
        """Stop: the packet in flight is abandoned (a reply to it is reported late by the session).
        The controller keeps whatever it already accepted."""
        if self.finished:
            return []
        ev = []
        if self._current is not None:
            st = self.status[self._current]
            st.state = PacketState.CANCELLED
            if st.exchange is not None and not st.exchange.done:
                self.session.cancel(st.exchange, now)
        pr = self.progress
        ev.append(self._finish(UploadState.CANCELLED, now, Text(CTX, QT_TRANSLATE_NOOP(
            "kctool.tasks", "upload cancelled after {done} of {total} packet(s)"), done=pr.packets_done,
            total=pr.packets_total), self._current))
        return ev

    # -- internals ------------------------------------------------------------------------------

    def _send(self, index: int, now: float) -> None:
        body = dict(self.packets[index])
        fault = self.faults.get(index)
        kw: dict[str, Any] = {}
        if fault:
            body.update(fault)
            kw = {"unchecked": True, "keep_counts": True}
        st = self.status[index]
        self._current = index
        st.state = PacketState.QUEUED
        self.requests_made += 1
        st.exchange = self.session.request(self.command, body, now=now, retries=0, timeout_ms=self.timeout_ms,
                                           tag=(self.tag, index), **kw)

    def _finish(self, state: UploadState, now: float, message: Text, index: int | None = None,
                code: int | None = None) -> UploadFinished:
        self.state = state
        self.result = UploadFinished(
            state, self.progress, message, index, code,
            p.exec_meaning(code) if code is not None else "", p.exec_meaning(code, "zh") if code is not None else "",
            now - (self._started if self._started is not None else now))
        return self.result


def _rows(body: Mapping[str, Any]) -> list:
    return list(body.get("segments", body.get("landmarks", body.get("points", []))))


def _position(body: Mapping[str, Any]) -> Text | None:
    if "path_sequence" in body:
        return Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "path sequence {n}"), n=body["path_sequence"])
    if "segment_offset" in body:
        return Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "offset {n}"), n=body["segment_offset"])
    return None



# -- a blocking helper for scripts ------------------------------------------------------------


def upload_blocking(client, kind: TaskKind | int | str, task, *, faults=None, timeout_ms: int | None = None,
                    on_event: Callable[[UploadEvent], None] | None = None,
                    limit: float | None = None) -> UploadFinished:
    """Split and upload `task` through a `kctool.transport.blocking.BlockingClient`; returns how it
    ended (never raises for a refusal or a timeout; raises TaskError if the task cannot be split)."""
    from kctool.tasks.split import split_task

    packets = split_task(kind, task)
    up = Uploader(client.session, packets, kind=kind, faults=faults, timeout_ms=timeout_ms)
    previous = client.on_event

    def feed(ev: Any) -> None:
        if previous is not None:
            previous(ev)
        for ue in up.handle(ev, client.clock()):
            if on_event is not None:
                on_event(ue)

    client.on_event = feed
    end = None if limit is None else client.clock() + limit
    try:
        up.start(client.clock())
        while not up.finished:
            made = up.requests_made
            # return to the top of the client's loop as soon as a packet is queued: the client
            # sends what the session holds before it waits on the socket
            client.run_until(lambda: up.finished or up.requests_made != made,
                             limit=None if end is None else max(0.0, end - client.clock()))
            if end is not None and client.clock() >= end and not up.finished:
                for ue in up.cancel(client.clock()):
                    if on_event is not None:
                        on_event(ue)
    finally:
        client.on_event = previous
    assert up.result is not None
    return up.result
