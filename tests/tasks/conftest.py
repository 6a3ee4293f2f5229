"""Task-tool tests: the in-memory link of tests/session is shared, not copied."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "session"))  # link.py: in-memory link + fake clock

REPO = HERE.parent.parent


@pytest.fixture(scope="session")
def demo_qr():
    from kctool.maps import load_map

    return load_map(REPO / "kctool" / "resources" / "maps" / "demo-qr.xmap")
