"""A bounded ring buffer of (time, value) samples in numpy.

Each sample is written twice (at ``i`` and ``i + capacity``), so the newest `capacity` samples
are always one contiguous slice: reading a window costs a binary search, never a copy of the
whole buffer. Memory is fixed at creation (``4 * capacity`` float64), whatever runs.
"""

from __future__ import annotations

import numpy as np


class RingBuffer:
    __slots__ = ("capacity", "_t", "_v", "_head", "_count")

    def __init__(self, capacity: int) -> None:
        if capacity < 1:
            raise ValueError(f"ring buffer capacity must be at least 1, got {capacity}")
        self.capacity = int(capacity)
        self._t = np.zeros(2 * self.capacity, dtype=np.float64)
        self._v = np.zeros(2 * self.capacity, dtype=np.float64)
        self._head = 0  # where the next sample goes (0..capacity-1)
        self._count = 0

    def __len__(self) -> int:
        return self._count

    @property
    def nbytes(self) -> int:
        return self._t.nbytes + self._v.nbytes

    def append(self, t: float, v: float) -> None:
        i, cap = self._head, self.capacity
        self._t[i] = self._t[i + cap] = t
        self._v[i] = self._v[i + cap] = v
        self._head = (i + 1) % cap
        if self._count < cap:
            self._count += 1

    def clear(self) -> None:
        self._head = 0
        self._count = 0

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(times, values), oldest first, as read-only views (valid until the next append)."""
        end = self._head + self.capacity if self._count == self.capacity else self._head
        start = end - self._count
        t, v = self._t[start:end], self._v[start:end]
        t.flags.writeable = False
        v.flags.writeable = False
        return t, v

    def window(self, t0: float, t1: float) -> tuple[np.ndarray, np.ndarray]:
        """The samples with t0 <= t <= t1 (times ascending, as appended)."""
        t, v = self.arrays()
        a = int(np.searchsorted(t, t0, side="left"))
        b = int(np.searchsorted(t, t1, side="right"))
        return t[a:b], v[a:b]

    def last(self) -> tuple[float, float] | None:
        if not self._count:
            return None
        i = (self._head - 1) % self.capacity
        return float(self._t[i]), float(self._v[i])
