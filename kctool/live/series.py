"""Series of numeric field values, each in its own bounded ring buffer.

`SeriesStore.feed(packet, now)` appends one sample to every series whose command the packet
carries (replies and pushes alike); times are the caller's monotonic seconds. Recording goes on
whatever a view shows (a paused plot only stops redrawing).
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass, field

from kctool.live.fields import FieldRef, field_of, read
from kctool.live.ring import RingBuffer
from kctool.protocol.fieldpath import parse_path
from kctool.protocol.header import ExecCode

#: default bound of every series: one hour at 20 Hz
DEFAULT_SECONDS = 3600
DEFAULT_RATE_HZ = 20


def capacity_for(seconds: float, rate_hz: float = DEFAULT_RATE_HZ) -> int:
    return max(1, int(round(seconds * rate_hz)))


@dataclass
class Series:
    ref: FieldRef
    ring: RingBuffer
    parts: list = field(default_factory=list)

    @property
    def key(self) -> str:
        return self.ref.key


class SeriesStore:
    """The recorded series, by key (``0x17:battery``), in the order they were added."""

    def __init__(self, capacity: int = capacity_for(DEFAULT_SECONDS)) -> None:
        self.capacity = capacity
        self.series: dict[str, Series] = {}
        self._by_code: dict[int, list[Series]] = {}
        #: wall-clock seconds minus monotonic seconds, for exports
        self.wall_offset = time.time() - time.monotonic()

    def __iter__(self) -> Iterator[Series]:
        return iter(list(self.series.values()))

    def __len__(self) -> int:
        return len(self.series)

    def __contains__(self, key: str) -> bool:
        return key in self.series

    def add(self, command, path: str) -> Series:
        """Start recording a field (LocalProtocolError if it is not a number of that reply)."""
        ref = field_of(command, path)
        s = self.series.get(ref.key)
        if s is None:
            s = Series(ref, RingBuffer(self.capacity), parse_path(ref.path))
            self.series[ref.key] = s
            self._by_code.setdefault(ref.command.code, []).append(s)
        return s

    def remove(self, key: str) -> None:
        s = self.series.pop(key, None)
        if s is not None:
            self._by_code[s.ref.command.code].remove(s)

    def clear(self) -> None:
        """Drop every sample; the series stay."""
        for s in self.series.values():
            s.ring.clear()

    def set_capacity(self, capacity: int) -> None:
        """A new bound for every series (keeps the newest samples that fit)."""
        self.capacity = max(1, int(capacity))
        for s in self.series.values():
            t, v = s.ring.arrays()
            ring = RingBuffer(self.capacity)
            for a, b in zip(t[-self.capacity:].tolist(), v[-self.capacity:].tolist()):
                ring.append(a, b)
            s.ring = ring

    def feed(self, packet, now: float) -> int:
        """Sample `packet` (a decoded reply or push) at monotonic time `now`; returns how many
        series took a value. Failed replies (exec code ≠ 0) carry no values and are skipped."""
        cmd = packet.command
        if cmd is None or packet.exec_code not in (ExecCode.OK, None):
            return 0
        targets = self._by_code.get(cmd.code)
        if not targets:
            return 0
        n = 0
        body = packet.body
        for s in targets:
            v = read(body, s.parts)
            if v is not None:
                s.ring.append(now, v)
                n += 1
        return n

    def latest_time(self) -> float | None:
        lasts = [s.ring.last() for s in self.series.values()]
        times = [x[0] for x in lasts if x is not None]
        return max(times) if times else None

    @property
    def nbytes(self) -> int:
        return sum(s.ring.nbytes for s in self.series.values())
