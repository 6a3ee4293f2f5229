"""Fixtures for the map tests (the XML snippet helpers are in maptexts.py)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest


@contextmanager
def _within(seconds: float) -> Iterator[None]:
    start = time.monotonic()
    yield
    elapsed = time.monotonic() - start
    assert elapsed < seconds, f"took {elapsed:.1f} s (limit {seconds} s)"


@pytest.fixture
def within():
    """``with within(5): …`` — a generous wall-clock guard, not a benchmark."""
    return _within
