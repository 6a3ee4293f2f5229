"""Fault injection on what the simulator sends: drop, delay, duplicate, reorder, corrupt.
(The big-endian reply length is an encoding option; the core applies it.)

Pure and deterministic for a given seed: `process(outgoing, now)` returns what is due now and
keeps delayed datagrams until `next_due()`.
"""

from __future__ import annotations

import heapq
import random
from dataclasses import dataclass, field, fields, replace

from kctool.errors import LocalProtocolError
from kctool.sim.outgoing import Outgoing

#: a datagram held back for reordering goes out after the next one, or after this long
REORDER_HOLD = 0.2


@dataclass(frozen=True)
class FaultConfig:
    """Percentages are 0-100; `delay_ms` is added to every reply (plus up to `jitter_ms`)."""

    drop: float = 0.0
    delay_ms: float = 0.0
    jitter_ms: float = 0.0
    duplicate: float = 0.0
    reorder: float = 0.0
    corrupt: float = 0.0
    big_endian_length: bool = False

    def __post_init__(self) -> None:
        for name in ("drop", "duplicate", "reorder", "corrupt"):
            v = getattr(self, name)
            if not 0.0 <= v <= 100.0:
                raise LocalProtocolError(f"fault {name}: {v} is not a percentage 0-100", field=name)
        for name in ("delay_ms", "jitter_ms"):
            if getattr(self, name) < 0:
                raise LocalProtocolError(f"fault {name}: must not be negative", field=name)

    def changed(self, **kw: object) -> FaultConfig:
        """A copy with some settings changed; unknown names raise LocalProtocolError."""
        known = {f.name for f in fields(self)}
        bad = set(kw) - known
        if bad:
            raise LocalProtocolError(f"unknown fault setting(s) {sorted(bad)}; known: {sorted(known)}")
        return replace(self, **kw)  # type: ignore[arg-type]

    @property
    def clean(self) -> bool:
        """No drop, delay, duplicate, reorder or corruption (the big-endian length is an
        encoding option, not a fault of this stage)."""
        return not (self.drop or self.delay_ms or self.jitter_ms or self.duplicate or self.reorder or self.corrupt)

    def describe(self) -> str:
        parts = [f"{f.name}={getattr(self, f.name)}" for f in fields(self)
                 if getattr(self, f.name) != f.default]
        return ", ".join(parts) or "none"


@dataclass
class FaultInjector:
    config: FaultConfig = field(default_factory=FaultConfig)
    seed: int | None = None

    def __post_init__(self) -> None:
        self._rng = random.Random(self.seed)
        self._queue: list[tuple[float, int, Outgoing]] = []
        self._held: tuple[float, Outgoing] | None = None
        self._n = 0
        self.dropped = 0
        self._clean_config: FaultConfig | None = None  # the config last seen without faults

    def _chance(self, pct: float) -> bool:
        return pct > 0 and (pct >= 100 or self._rng.random() * 100 < pct)

    def _corrupt(self, data: bytes) -> bytes:
        if not data:
            return data
        b = bytearray(data)
        i = self._rng.randrange(len(b))
        b[i] ^= 1 << self._rng.randrange(8)
        return bytes(b)

    def _schedule(self, when: float, out: Outgoing) -> None:
        self._n += 1
        heapq.heappush(self._queue, (when, self._n, out))

    def process(self, outgoing: list[Outgoing], now: float) -> list[Outgoing]:
        c = self.config
        if c is self._clean_config or c.clean:  # no faults: out at once, no queue, no randomness
            self._clean_config = c
            if not self._queue and self._held is None:
                return outgoing
            return self.due(now) + outgoing
        for out in outgoing:
            if self._chance(c.drop):
                self.dropped += 1
                continue
            if self._chance(c.corrupt):
                out = Outgoing(self._corrupt(out.data), out.addr, out.via)
            copies = 2 if self._chance(c.duplicate) else 1
            delay = (c.delay_ms + (self._rng.random() * c.jitter_ms if c.jitter_ms else 0.0)) / 1000.0
            for _ in range(copies):
                if self._held is None and self._chance(c.reorder):
                    self._held = (now + delay + REORDER_HOLD, out)
                    continue
                self._schedule(now + delay, out)
                if self._held is not None and self._held[1] is not out:
                    self._schedule(now + delay, self._held[1])  # goes out after the one it waited for
                    self._held = None
        return self.due(now)

    def due(self, now: float) -> list[Outgoing]:
        if self._held is not None and self._held[0] <= now + 1e-9:
            self._schedule(self._held[0], self._held[1])
            self._held = None
        out = []
        while self._queue and self._queue[0][0] <= now + 1e-9:
            out.append(heapq.heappop(self._queue)[2])
        return out

    def next_due(self) -> float | None:
        times = [self._queue[0][0]] if self._queue else []
        if self._held is not None:
            times.append(self._held[0])
        return min(times, default=None)
