"""0xB1 subscriptions: who wants which reply (0xAF / 0xB0) pushed, how often, until when.

Times are real (monotonic) seconds, as the network sees them, not simulated time.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from kctool.protocol.commands.dispatch import SUBSCRIPTION_SLOTS

PUSHABLE = (0xAF, 0xB0)
MIN_INTERVAL = 0.02  # s: faster requests are served at this rate
MAX_PER_CLIENT = SUBSCRIPTION_SLOTS


@dataclass
class Subscription:
    command: int
    addr: Any
    via: Any
    interval: float
    until: float
    next_due: float


class Subscriptions:
    def __init__(self) -> None:
        self._subs: dict[tuple[Any, Any, int], Subscription] = {}

    def subscribe(self, command: int, addr: Any, via: Any, interval_ms: int, duration_ms: int,
                  now: float) -> bool:
        """Add or renew; a duration of 0 ends the subscription. False if not subscribable."""
        key = (addr, via, command)
        if command not in PUSHABLE or interval_ms <= 0:
            return False
        if duration_ms <= 0:
            self._subs.pop(key, None)
            return True
        interval = max(MIN_INTERVAL, interval_ms / 1000.0)
        old = self._subs.get(key)
        next_due = old.next_due if old is not None and old.interval == interval else now + interval
        self._subs[key] = Subscription(command, addr, via, interval, now + duration_ms / 1000.0, next_due)
        return True

    def due(self, now: float) -> list[Subscription]:
        """Subscriptions whose push is due now (their next time is advanced); expired ones go."""
        out = []
        for key, sub in list(self._subs.items()):
            if sub.next_due > sub.until + 1e-9:
                del self._subs[key]
                continue
            if sub.next_due <= now + 1e-9:
                out.append(sub)
                # keep the cadence; skip missed slots rather than bursting
                while sub.next_due <= now + 1e-9:
                    sub.next_due += sub.interval
        return out

    def next_time(self) -> float | None:
        live = [s.next_due for s in self._subs.values() if s.next_due <= s.until + 1e-9]
        if len(live) != len(self._subs):
            # some have expired; let the next `due` call sweep them soon
            return min(live + [s.until for s in self._subs.values()], default=None)
        return min(live, default=None)

    def __len__(self) -> int:
        return len(self._subs)

    def active(self) -> list[Subscription]:
        return list(self._subs.values())

    def clear(self) -> None:
        self._subs.clear()
