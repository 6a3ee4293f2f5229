"""The Qt adapter for `kctool.tasks.Uploader`: a `SessionBridge` in, Qt signals out.

The uploader is sans-I/O: it asks a session for requests and is fed the session's events. Here
a small shim stands in for the session (its `request`/`cancel` go through the bridge's public
methods, so the bridge sends at once and keeps its timer right), and the bridge's signals are
turned back into the core's event objects (`DatagramSent`, `ReplyReceived`, `TimedOut`,
`Cancelled`) for `Uploader.handle`.

The bridge emits synchronously from inside `request` (a datagram may leave before `request`
returns the exchange), so events that arrive while the uploader is busy are queued and fed
after it has recorded its exchange.

Signals:
    packet_sent(int index)                a packet left (first attempt)
    packet_acked(int index, object Progress)
    finished(object UploadFinished)       done, refused (exec code and meaning), timed out, cancelled,
                                          or FAILED when the bridge refused a packet (disarmed mid-upload)
    status_changed()                      some `PacketStatus` changed (for a per-packet view)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from dataclasses import replace

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal

from kctool.errors import KctoolError

from kctool.session.events import Cancelled, ReplyReceived, TimedOut
from kctool.tasks import PacketAcked, PacketSent, Uploader, UploadFinished, UploadState
from kctool.ui.live_text import Msg, text_of
from kctool.ui.session_bridge import SessionBridge
from kctool.ui.tasks.texts import CONTEXT


class _BridgeSession:
    """What `Uploader` needs of a session, done through the bridge's public API."""

    def __init__(self, bridge: SessionBridge) -> None:
        self._bridge = bridge

    def request(self, command, body: Any = None, *, now: float, **kw: Any):  # noqa: ARG002 - bridge's clock
        return self._bridge.request(command, body, **kw)

    def cancel(self, exchange, now: float) -> None:  # noqa: ARG002
        self._bridge.cancel(exchange)


class BridgeUpload(QObject):
    """One upload of `packets` (bodies from `split_task`) with command `kind` over `bridge`."""

    packet_sent = Signal(int)
    packet_acked = Signal(int, object)
    finished = Signal(object)
    status_changed = Signal()

    def __init__(self, bridge: SessionBridge, packets: Sequence[Mapping[str, Any]], *, kind,
                 faults: Mapping[int, Mapping[str, Any]] | None = None, timeout_ms: int | None = None,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.bridge = bridge
        self.uploader = Uploader(_BridgeSession(bridge), packets, kind=kind, faults=faults,
                                 timeout_ms=timeout_ms, tag="task-upload")
        self._busy = False
        self._pending: list[Any] = []
        self._wired = False

    @property
    def status(self):
        return self.uploader.status

    @property
    def progress(self):
        return self.uploader.progress

    @property
    def result(self) -> UploadFinished | None:
        return self.uploader.result

    def start(self) -> None:
        self._wire(True)
        self._run(lambda: self.uploader.start(self.bridge.now()) or [])

    def cancel(self) -> None:
        self._run(lambda: self.uploader.cancel(self.bridge.now()))

    # bridge signals --------------------------------------------------------------------------
    def on_bridge_datagram_sent(self, ev) -> None:
        self._feed(ev)

    def on_bridge_reply_received(self, ex, packet, rtt: float) -> None:
        self._feed(ReplyReceived(ex, packet, rtt))

    def on_bridge_timed_out(self, ex) -> None:
        self._feed(TimedOut(ex))

    def on_bridge_cancelled(self, ex) -> None:
        self._feed(Cancelled(ex))

    # internals -------------------------------------------------------------------------------
    def _wire(self, on: bool) -> None:
        if on == self._wired:
            return
        b = self.bridge
        pairs = ((b.datagram_sent, self.on_bridge_datagram_sent), (b.reply_received, self.on_bridge_reply_received),
                 (b.timed_out, self.on_bridge_timed_out), (b.cancelled, self.on_bridge_cancelled))
        for sig, slot in pairs:
            sig.connect(slot) if on else sig.disconnect(slot)
        self._wired = on

    def _feed(self, ev) -> None:
        if self._busy:
            self._pending.append(ev)
            return
        self._run(lambda: self.uploader.handle(ev, self.bridge.now()))

    def _run(self, step) -> None:
        self._busy = True
        try:
            try:
                out = list(step())
            except KctoolError as e:  # the bridge's gate refused a packet (disarmed mid-upload)
                out = self._refused(e)
            while self._pending:  # events the bridge emitted while the uploader was inside `step`
                ev = self._pending.pop(0)
                out.extend(self.uploader.handle(ev, self.bridge.now()))
        finally:
            self._busy = False
        for ue in out:
            self._emit(ue)

    def _refused(self, error: KctoolError) -> list:
        """The bridge refused the next packet (nothing of it left): the upload stops, FAILED,
        its outcome naming the packet and the bridge's reason."""
        out = list(self.uploader.cancel(self.bridge.now()))
        res = self.uploader.result
        if res is None:
            return out
        n = (res.index or 0) + 1
        text = Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "packet {n} of {total} not sent: {why}; upload stopped"),
                   n=n, total=len(self.uploader.packets), why=text_of(error))
        self.uploader.state = UploadState.FAILED
        self.uploader.result = replace(res, state=UploadState.FAILED, text=text)
        return [self.uploader.result]

    def _emit(self, ue) -> None:
        self.status_changed.emit()
        if isinstance(ue, PacketSent):
            self.packet_sent.emit(ue.index)
        elif isinstance(ue, PacketAcked):
            self.packet_acked.emit(ue.index, ue.progress)
        elif isinstance(ue, UploadFinished):
            self._wire(False)
            self.finished.emit(ue)
