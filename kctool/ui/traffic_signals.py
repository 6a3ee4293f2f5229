"""The signals views connect to for traffic, declared once.

`SessionBridge` emits them for live datagrams, `CaptureSource` for imported, replayed and relayed
records; the traffic log, the map and the live values connect the same slots to either.

    reply_received(Exchange, Packet, float rtt_s)
    datagram_sent(DatagramSent)          every datagram that leaves (traffic log)
    datagram_received(DatagramReceived)  every datagram that arrives (traffic log)
    pushed(Subscription, Packet)         0xAF/0xB0 pushed by a 0xB1 subscription
    anomaly(object)                      LateReply, DuplicateReply, UnmatchedReply, BadDatagram
"""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal


class TrafficSignals(QObject):
    reply_received = Signal(object, object, float)
    datagram_sent = Signal(object)
    datagram_received = Signal(object)
    pushed = Signal(object, object)
    anomaly = Signal(object)
