"""The Qt adapter for the session core: a QUdpSocket, a QTimer, and signals.

Nothing here blocks the GUI thread: datagrams are read when Qt says they are ready, and the
core is woken exactly when its timer says (pacing slots, timeouts, subscription renewals).
Widgets connect to the signals below and never see sockets or bytes they must parse.
The session's log lines (sent, reply, no reply) are deferred: written once the datagrams have
left and the events have been handed on (kctool.session.deferred_log), so no log write sits
between a request and its reply; closing or switching the profile writes what is left.

Signals:
    reply_received(Exchange, Packet, float rtt_s)
    timed_out(Exchange)
    cancelled(Exchange)
    retrying(Exchange, int attempt)
    datagram_sent(DatagramSent)          every datagram that leaves (traffic log)
    datagram_received(DatagramReceived)  every datagram that arrives (traffic log)
    pushed(Subscription, Packet)         0xAF/0xB0 pushed by a 0xB1 subscription
    anomaly(object)                      LateReply, DuplicateReply, UnmatchedReply, BadDatagram
    subscription_changed(SubscriptionChanged)
    socket_error(str)
    refused(Command, str)                a request the gate refused (nothing was sent)

The gate (`set_gate`) is the one place arming is enforced: every GUI sender (the window's Send and
Repeat, the task editors' upload and Start, the order builder, STOP) goes through `request`, and
a request the gate refuses raises `SendRefused` before anything is queued.
"""

from __future__ import annotations

import ipaddress
import time
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QTimer, Signal
from PySide6.QtNetwork import QAbstractSocket, QHostAddress, QUdpSocket

from kctool.errors import KctoolError
from kctool import protocol as p
from kctool.session.core import Session
from kctool.session.events import Cancelled, Exchange, Retrying, Subscription, SubscriptionChanged, TimedOut
from kctool.session.profile import ConnectionProfile
from kctool.transport.resolve import resolved
from kctool.ui.traffic_signals import TrafficSignals


def _needs_dns(profile: ConnectionProfile) -> bool:
    for ep in profile.endpoints.values():
        try:
            ipaddress.ip_address(ep.host)
        except ValueError:
            return True
    return False


class SendRefused(KctoolError):
    """The gate refused a request (e.g. disarmed); nothing was queued or sent."""

    def __init__(self, message: str, command=None) -> None:
        super().__init__(message)
        self.command = command


#: gate(command, body) -> "" to let it through, else the reason it is refused
Gate = Callable[[Any, dict], str]


class SessionBridge(TrafficSignals):
    # reply_received, datagram_sent, datagram_received, pushed and anomaly: TrafficSignals
    timed_out = Signal(object)
    cancelled = Signal(object)
    retrying = Signal(object, int)
    subscription_changed = Signal(object)
    socket_error = Signal(str)
    refused = Signal(object, str)

    def __init__(self, profile: ConnectionProfile, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self.on_timer)
        self._socket: QUdpSocket | None = None
        self._gate: Gate | None = None
        self.session: Session
        self.profile: ConnectionProfile
        self._install(profile, first_sequence=1)

    @staticmethod
    def now() -> float:
        return time.monotonic()

    # public API ------------------------------------------------------------------------------
    def set_profile(self, profile: ConnectionProfile) -> None:
        """Switch vehicle/endpoints; pending exchanges are cancelled, sequence numbers go on."""
        self.session.cancel_all(self.now())
        self._service()  # (writes the old session's log lines too)
        self._install(profile, first_sequence=self.session.next_sequence())

    def set_gate(self, gate: Gate | None) -> None:
        """Install the check every request passes (the controller's arming rule)."""
        self._gate = gate

    def refusal(self, command, body: Any = None) -> str:
        """Why the gate would refuse `command` with `body` now ("" if it would pass)."""
        if self._gate is None:
            return ""
        return self._gate(p.resolve_command(command), dict(body or {}))

    def request(self, command, body: Any = None, **kw: Any) -> Exchange:
        """Queue a request. Raises `SendRefused` when the gate refuses it, LocalProtocolError for
        values the protocol refuses; in both cases nothing is queued."""
        if self._gate is not None:
            cmd = p.resolve_command(command)
            reason = self._gate(cmd, dict(body or {}))
            if reason:
                self.refused.emit(cmd, reason)
                raise SendRefused(reason, cmd)
            command = cmd
        ex = self.session.request(command, body, now=self.now(), **kw)
        self._service()
        return ex

    def cancel(self, exchange: Exchange) -> None:
        self.session.cancel(exchange, self.now())
        self._service()

    def cancel_all(self) -> None:
        self.session.cancel_all(self.now())
        self._service()

    def subscribe(self, items: list[tuple[int, int, int]], **kw: Any) -> Subscription:
        sub = self.session.subscribe(items, now=self.now(), **kw)
        self._service()
        return sub

    def unsubscribe(self, sub: Subscription) -> None:
        self.session.unsubscribe(sub, self.now())
        self._service()

    @property
    def local_port(self) -> int:
        return 0 if self._socket is None else self._socket.localPort()

    def close(self) -> None:
        self._timer.stop()
        self.session.lines.flush()
        if self._socket is not None:
            self._socket.close()

    # internals -------------------------------------------------------------------------------
    def _install(self, profile: ConnectionProfile, first_sequence: int) -> None:
        # DNS for a host name blocks briefly; sites use IP addresses, so this is the rare path.
        self.profile = resolved(profile) if _needs_dns(profile) else profile
        self.session = Session(self.profile, first_sequence=first_sequence)
        self.session.lines.defer = True  # written at the end of each _service, after the I/O
        if self._socket is not None:
            self._socket.close()
            self._socket.deleteLater()
        sock = QUdpSocket(self)
        addr = QHostAddress(profile.bind_address) if profile.bind_address else QHostAddress(
            QHostAddress.SpecialAddress.AnyIPv4)
        if not sock.bind(addr, 0):
            self.socket_error.emit(f"cannot bind {addr.toString()}: {sock.errorString()}")
        sock.readyRead.connect(self.on_ready_read)
        sock.errorOccurred.connect(self.on_socket_error)
        self._socket = sock

    def on_ready_read(self) -> None:
        sock = self._socket
        now = self.now()
        while sock is not None and sock.hasPendingDatagrams():
            dg = sock.receiveDatagram()
            host = dg.senderAddress()
            ip = host.toString()
            if ip.startswith("::ffff:"):
                ip = ip[7:]
            self.session.receive_datagram(bytes(dg.data()), (ip, dg.senderPort()), now)
        self._service()

    def on_socket_error(self, error: QAbstractSocket.SocketError) -> None:
        if error == QAbstractSocket.SocketError.ConnectionRefusedError:
            return  # ICMP port unreachable for an earlier datagram: the exchange times out and says so
        if self._socket is not None:
            self.socket_error.emit(self._socket.errorString())

    def on_timer(self) -> None:
        self.session.handle_timer(self.now())
        self._service()

    def _service(self) -> None:
        s = self.session
        now = self.now()
        for data, (host, port) in s.datagrams_to_send(now):
            if self._socket is not None:
                self._socket.writeDatagram(data, QHostAddress(host), port)
        for ev in s.events():
            self._emit(ev)
        t = s.get_timer()
        if t is None:
            self._timer.stop()
        else:
            self._timer.start(max(0, int((t - self.now()) * 1000 + 0.999)))
        s.lines.flush()  # the datagrams are out and the events handed on: the log lines now

    def _emit(self, ev) -> None:
        if self.emit_traffic(ev):  # datagrams, replies, pushes, anomalies
            return
        if isinstance(ev, TimedOut):
            self.timed_out.emit(ev.exchange)
        elif isinstance(ev, Cancelled):
            self.cancelled.emit(ev.exchange)
        elif isinstance(ev, Retrying):
            self.retrying.emit(ev.exchange, ev.attempt)
        elif isinstance(ev, SubscriptionChanged):
            self.subscription_changed.emit(ev)
