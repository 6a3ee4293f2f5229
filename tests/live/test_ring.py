"""Ring buffers stay bounded and give the newest samples in order."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kctool.live.ring import RingBuffer


@given(st.integers(1, 50), st.integers(0, 200))
def test_keeps_the_newest_capacity_samples_in_order(capacity, n):
    r = RingBuffer(capacity)
    nbytes = r.nbytes
    for i in range(n):
        r.append(float(i), float(i) * 2)
    t, v = r.arrays()
    keep = list(range(max(0, n - capacity), n))
    assert t.tolist() == [float(i) for i in keep]
    assert v.tolist() == [2.0 * i for i in keep]
    assert len(r) == min(n, capacity)
    assert r.nbytes == nbytes  # memory fixed at creation
    assert r.last() == ((float(n - 1), 2.0 * (n - 1)) if n else None)


def test_window_is_inclusive_and_views_are_read_only():
    r = RingBuffer(5)
    for i in range(8):
        r.append(float(i), float(i))
    t, v = r.window(4.0, 6.0)
    assert t.tolist() == [4.0, 5.0, 6.0]
    with pytest.raises(ValueError):
        v[0] = 1.0
    assert r.window(100, 200)[0].size == 0
    r.clear()
    assert len(r) == 0 and r.arrays()[0].size == 0


def test_capacity_must_be_positive():
    with pytest.raises(ValueError, match="at least 1"):
        RingBuffer(0)


def test_a_full_default_buffer_is_a_few_megabytes():
    from kctool.live.series import capacity_for

    r = RingBuffer(capacity_for(3600))
    assert r.capacity == 72_000
    assert r.nbytes == 4 * 72_000 * np.dtype(np.float64).itemsize
