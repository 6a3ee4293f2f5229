"""Checklist tests: the packaged examples, and the simulator over loopback UDP."""

from __future__ import annotations

import pytest

from kctool.resources import resource_path
from kctool.sim import SimConfig, SimServer


@pytest.fixture
def examples():
    return resource_path("checklists")


@pytest.fixture
def sim_server():
    """A simulated vehicle on a free loopback port, 20× simulated time (drives take ~1 s)."""
    with SimServer(SimConfig(time_scale=20.0, seed=1), ports=[0]) as server:
        yield server


@pytest.fixture
def write(tmp_path):
    def _write(name: str, text: str):
        p = tmp_path / name
        p.write_text(text, encoding="utf-8")
        return p
    return _write
