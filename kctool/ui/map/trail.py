"""A vehicle's recent positions: a fixed-size ring buffer of (t, x, y). Qt-free."""

from __future__ import annotations

import math

import numpy as np


class Trail:
    """Keeps at most `capacity` samples and reports those younger than `max_age` seconds.

    A sample closer than `min_step` metres to the previous one replaces it instead of taking a
    new slot, so a standing vehicle does not push its history out.
    """

    def __init__(self, capacity: int = 1024, max_age: float = 30.0, min_step: float = 0.02) -> None:
        self.capacity = capacity
        self.max_age = max_age
        self.min_step = min_step
        self._buf = np.zeros((capacity, 3))
        self._start = 0
        self._len = 0

    def __len__(self) -> int:
        return self._len

    def clear(self) -> None:
        self._start = self._len = 0

    def add(self, t: float, x: float, y: float) -> None:
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        if self._len:
            last = (self._start + self._len - 1) % self.capacity
            lt, lx, ly = self._buf[last]
            if math.hypot(x - lx, y - ly) < self.min_step and self._len > 1:
                self._buf[last] = (t, x, y)
                return
        i = (self._start + self._len) % self.capacity
        self._buf[i] = (t, x, y)
        if self._len < self.capacity:
            self._len += 1
        else:
            self._start = (self._start + 1) % self.capacity

    def samples(self, now: float) -> np.ndarray:
        """(n, 3) array t, x, y, oldest first, only those at most `max_age` old."""
        idx = (self._start + np.arange(self._len)) % self.capacity
        data = self._buf[idx]
        return data[data[:, 0] >= now - self.max_age]
