"""Replay schedules: when each record of a capture comes again (sans-I/O).

`ReplayPlan.all(records)` for the GUI (every datagram, both directions: the views see the
session as it happened); `ReplayPlan.requests(records, keep)` for ``kctool replay`` (only the
requests, re-sent to a controller). ``at`` is seconds from the start at the given speed
(speed 0 or below: as fast as possible, every ``at`` is 0).
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from kctool.capture.exchanges import Record

SPEEDS = (1.0, 5.0, 0.0)  # 1×, 5×, max


@dataclass(frozen=True)
class Item:
    at: float  # seconds after the replay starts, at speed 1
    record: Record


class ReplayPlan:
    def __init__(self, records: Iterable[Record], speed: float = 1.0) -> None:
        recs = sorted(records, key=lambda r: r.time)
        t0 = recs[0].time if recs else 0.0
        self.items = [Item(r.time - t0, r) for r in recs]
        self.speed = speed
        self.duration = self.items[-1].at if self.items else 0.0
        self._ats = [i.at for i in self.items]

    @classmethod
    def all(cls, records: Iterable[Record]) -> "ReplayPlan":
        return cls(records)

    @classmethod
    def requests(cls, records: Iterable[Record], keep: Callable[[Record], bool] = lambda r: True,
                 speed: float = 1.0) -> "ReplayPlan":
        plan = cls([r for r in records if r.is_request and keep(r)])
        if speed <= 0:
            plan.items = [Item(0.0, i.record) for i in plan.items]
        elif speed != 1.0:
            plan.items = [Item(i.at / speed, i.record) for i in plan.items]
        return plan

    def index_at(self, t: float) -> int:
        """How many items are due by capture time `t` (seconds from the start)."""
        return bisect.bisect_right(self._ats, t)


class ReplayClock:
    """Where a replay is in capture time, given a monotonic clock: play, pause, seek, speed."""

    def __init__(self, plan: ReplayPlan, clock: Callable[[], float]) -> None:
        self.plan = plan
        self.clock = clock
        self.speed = 1.0
        self.position = 0.0  # capture seconds played so far
        self._started: float | None = None  # clock time at which `position` was taken
        self.next = 0  # index of the next item to deliver

    @property
    def playing(self) -> bool:
        return self._started is not None

    def play(self) -> None:
        if self._started is None:
            self._started = self.clock()

    def pause(self) -> None:
        self.position = self.now()
        self._started = None

    def set_speed(self, speed: float) -> None:
        self.position = self.now()
        if self._started is not None:
            self._started = self.clock()
        self.speed = speed

    def seek(self, t: float) -> None:
        """Jump to capture time `t`; items before it are skipped (not delivered again)."""
        self.position = max(0.0, min(t, self.plan.duration))
        if self._started is not None:
            self._started = self.clock()
        self.next = self.plan.index_at(self.position) if self.position > 0 else 0

    def now(self) -> float:
        if self._started is None:
            return self.position
        if self.speed <= 0:  # max: everything is due
            return self.plan.duration
        return min(self.plan.duration, self.position + (self.clock() - self._started) * self.speed)

    def due(self, limit: int | None = None) -> list[Item]:
        """Items due now, in order (at most `limit`); advances `next`."""
        end = self.plan.index_at(self.now())
        if limit is not None:
            end = min(end, self.next + limit)
        out = self.plan.items[self.next:end]
        self.next = max(self.next, end)
        if self.speed <= 0 and out:
            self.position = out[-1].at
        return out

    @property
    def finished(self) -> bool:
        return self.next >= len(self.plan.items)

    def time_to_next(self) -> float | None:
        """Wall seconds until the next item is due (None: none left)."""
        if self.finished:
            return None
        if self.speed <= 0:
            return 0.0
        return max(0.0, (self.plan.items[self.next].at - self.now()) / self.speed)
