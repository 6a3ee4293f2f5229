"""The replay controller: a capture's records delivered again at 1×, 5× or max speed, with
seeking, through a `CaptureSource` (views see them as live traffic, stamped "now")."""

from __future__ import annotations

import time

from PySide6.QtCore import QObject, QTimer, Signal

from kctool.capture.exchanges import Record
from kctool.capture.replay import SPEEDS, ReplayClock, ReplayPlan
from kctool.ui.capture.source import CaptureSource

#: at max speed, records per timer tick (the GUI stays responsive)
MAX_BATCH = 200


class ReplayController(QObject):
    position_changed = Signal(float)  # capture seconds from the start
    state_changed = Signal(bool)  # playing
    finished = Signal()

    def __init__(self, records: list[Record], source: CaptureSource | None = None,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.plan = ReplayPlan.all(records)
        self.source = source or CaptureSource(self)
        self.clock = ReplayClock(self.plan, time.monotonic)
        self.delivered = 0
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self.on_timer_timeout)

    @property
    def duration(self) -> float:
        return self.plan.duration

    @property
    def playing(self) -> bool:
        return self.clock.playing

    @property
    def speed(self) -> float:
        return self.clock.speed

    def play(self) -> None:
        if self.clock.finished:
            self.seek(0.0)
        self.clock.play()
        self.state_changed.emit(True)
        self._schedule()

    def pause(self) -> None:
        self.clock.pause()
        self._timer.stop()
        self.state_changed.emit(False)

    def set_speed(self, speed: float) -> None:
        """1.0, 5.0 … or 0 for "as fast as possible"."""
        self.clock.set_speed(speed)
        if self.playing:
            self._schedule()

    def seek(self, t: float) -> None:
        """Jump to capture time `t`; the records before it are not delivered again."""
        self.clock.seek(t)
        self.source.reset()
        self.position_changed.emit(self.clock.now())
        if self.playing:
            self._schedule()

    def position(self) -> float:
        return self.clock.now()

    def _schedule(self) -> None:
        wait = self.clock.time_to_next()
        if wait is None:
            return
        self._timer.start(int(wait * 1000))

    def on_timer_timeout(self) -> None:
        now = time.monotonic()
        for item in self.clock.due(MAX_BATCH if self.clock.speed <= 0 else None):
            self.source.deliver(item.record, now)
            self.delivered += 1
        self.position_changed.emit(self.clock.now())
        if self.clock.finished:
            self.clock.pause()
            self.clock.position = self.plan.duration
            self.state_changed.emit(False)
            self.finished.emit()
            return
        if self.playing:
            self._schedule()


__all__ = ["SPEEDS", "ReplayController"]
