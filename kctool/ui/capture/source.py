"""A capture source: the session bridge's signals, fed from captured records.

Views connect to a `CaptureSource` with the very slots they connect to a `SessionBridge`
(`connect_views`), so an imported capture, a replay and a relay session reach the traffic log,
the map and the live values (plots, status strip, events) the way live datagrams do.
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QObject, Signal

from kctool.capture.events import SessionEvents
from kctool.capture.exchanges import Record
from kctool.ui.traffic_signals import TrafficSignals


class CaptureSource(TrafficSignals):
    """The session bridge's view signals (`TrafficSignals`), emitted for captured records."""

    #: one record delivered (after its events): the records' consumers that are not views
    delivered = Signal(object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._events = SessionEvents()
        self._wired: list[tuple[Any, Any]] = []

    def deliver(self, record: Record, stamp: float) -> None:
        for ev in self._events.of(record, stamp):
            self.emit_traffic(ev)
        self.delivered.emit(record)

    def reset(self) -> None:
        self._events.forget()

    # wiring -------------------------------------------------------------------------------------
    def connect_views(self, *, log: Any = None, map_: Any = None, live: Any = None) -> None:
        """Connect the traffic log dock, the map integration and the live values (any may be None)
        with the slots their bridge feeds."""
        pairs = []
        if log is not None:
            pairs += [(self.datagram_sent, log.on_bridge_datagram_sent),
                      (self.datagram_received, log.on_bridge_datagram_received),
                      (self.anomaly, log.on_bridge_anomaly)]
        for target in (map_, live):
            if target is None:
                continue
            if not hasattr(target, "on_bridge_reply_received") and hasattr(target, "feeds"):
                target = _MainFeed(target, self)  # the map integration: its main vehicle's feed, as it is now
            pairs += [(self.reply_received, target.on_bridge_reply_received),
                      (self.pushed, target.on_bridge_pushed)]
        for sig, slot in pairs:
            sig.connect(slot)
        self._wired += pairs

    def disconnect_views(self) -> None:
        for sig, slot in self._wired:
            try:
                sig.disconnect(slot)
            except (RuntimeError, TypeError):
                pass
        self._wired = []


class _MainFeed(QObject):
    """The map integration's main vehicle feed, looked up at each call (the profile can change)."""

    def __init__(self, integration: Any, parent: QObject) -> None:
        super().__init__(parent)
        self.integration = integration

    def on_bridge_reply_received(self, exchange: Any, packet: Any, rtt: float) -> None:
        feed = self.integration.feed()
        if feed is not None:
            feed.on_bridge_reply_received(exchange, packet, rtt)

    def on_bridge_pushed(self, subscription: Any, packet: Any) -> None:
        feed = self.integration.feed()
        if feed is not None:
            feed.on_bridge_pushed(subscription, packet)
