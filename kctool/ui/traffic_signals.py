"""The signals views connect to for traffic, declared once.

`SessionBridge` emits them for live datagrams, `CaptureSource` for imported, replayed and relayed
records, both through `emit_traffic` (which session event goes out on which signal); the traffic
log, the map and the live values connect the same slots to either.

    reply_received(Exchange, Packet, float rtt_s)
    datagram_sent(DatagramSent)          every datagram that leaves (traffic log)
    datagram_received(DatagramReceived)  every datagram that arrives (traffic log)
    pushed(Subscription, Packet)         0xAF/0xB0 pushed by a 0xB1 subscription
    anomaly(object)                      LateReply, DuplicateReply, UnmatchedReply, BadDatagram
"""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal

from kctool.session.events import (
    BadDatagram, DatagramReceived, DatagramSent, DuplicateReply, LateReply, Pushed, ReplyReceived, UnmatchedReply,
)

ANOMALIES = (LateReply, DuplicateReply, UnmatchedReply, BadDatagram)


class TrafficSignals(QObject):
    reply_received = Signal(object, object, float)
    datagram_sent = Signal(object)
    datagram_received = Signal(object)
    pushed = Signal(object, object)
    anomaly = Signal(object)

    def emit_traffic(self, ev: object) -> bool:
        """Emit a session event on its traffic signal; False for an event that has none here."""
        if isinstance(ev, DatagramSent):
            self.datagram_sent.emit(ev)
        elif isinstance(ev, DatagramReceived):
            self.datagram_received.emit(ev)
        elif isinstance(ev, ReplyReceived):
            self.reply_received.emit(ev.exchange, ev.packet, ev.rtt)
        elif isinstance(ev, Pushed):
            self.pushed.emit(ev.subscription, ev.packet)
        elif isinstance(ev, ANOMALIES):
            self.anomaly.emit(ev)
        else:
            return False
        return True
