"""The live-values hub: one per window, fed by the session bridge's replies and pushes.

It owns the Qt-free state (`SeriesStore`, `VehicleStatus`, `EventLog`) and tells the views
what changed. Nothing here sends anything; the status strip's optional polling is its own.

Signals:
    sampled()                 series got new samples (the plot redraws on its own timer)
    status_changed()          the vehicle status took a value
    events_changed(list)      occurrences that appeared or cleared (kctool.live.events.Occurrence)
    new_errors(list)          of those, error-level events that just appeared
    series_added(str)         a series key started recording
"""

from __future__ import annotations

import time
from typing import Any

from PySide6.QtCore import QObject, Signal

from kctool.live.events import EventLog
from kctool.live.series import SeriesStore
from kctool.live.status import VehicleStatus


class LiveValues(QObject):
    sampled = Signal()
    status_changed = Signal()
    events_changed = Signal(list)
    new_errors = Signal(list)
    series_added = Signal(str)

    def __init__(self, capacity: int, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.store = SeriesStore(capacity)
        self.status = VehicleStatus()
        self.events = EventLog()
        self.bridge: Any = None
        #: callables(packet, now, samples) told of every sample batch (the UDP publisher)
        self.listeners: list = []

    @staticmethod
    def now() -> float:
        return time.monotonic()

    def attach(self, bridge: Any) -> None:
        self.bridge = bridge
        bridge.reply_received.connect(self.on_bridge_reply_received)
        bridge.pushed.connect(self.on_bridge_pushed)

    def detach(self) -> None:
        if self.bridge is not None:
            for sig, slot in ((self.bridge.reply_received, self.on_bridge_reply_received),
                              (self.bridge.pushed, self.on_bridge_pushed)):
                try:
                    sig.disconnect(slot)
                except (RuntimeError, TypeError):
                    pass
            self.bridge = None

    def add_series(self, code: int, path: str):
        """Start recording a field; returns the Series (LocalProtocolError if not plottable)."""
        before = len(self.store)
        s = self.store.add(code, path)
        if len(self.store) != before:
            self.series_added.emit(s.key)
        return s

    def feed(self, packet: Any, now: float | None = None) -> None:
        now = self.now() if now is None else now
        if self.store.feed(packet, now):
            self.sampled.emit()
            for fn in self.listeners:
                fn(packet, now)
        if self.status.apply(packet, now):
            self.status_changed.emit()
        if self.events.feed(packet, now, now + self.store.wall_offset):
            self.events_changed.emit(list(self.events.changed))
            if self.events.new_errors:
                self.new_errors.emit(list(self.events.new_errors))

    def forget_vehicle(self, *_args: Any) -> None:
        """Another vehicle (profile): its status starts empty and the old one's events end
        here (they are no longer observed); recorded series stay for comparison."""
        from kctool.live.status import VehicleStatus

        self.status = VehicleStatus()
        now = self.now()
        if self.events.update([], now, now + self.store.wall_offset):
            self.events_changed.emit(list(self.events.changed))
        self.status_changed.emit()

    # slots ------------------------------------------------------------------------------------
    def on_bridge_reply_received(self, _exchange: Any, packet: Any, _rtt: float) -> None:
        self.feed(packet)

    def on_bridge_pushed(self, _subscription: Any, packet: Any) -> None:
        self.feed(packet)
