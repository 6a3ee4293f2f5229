"""Test-wide setup: headless Qt, and the ../shared/ folder beside the checkout."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

REPO = Path(__file__).resolve().parent.parent
SHARED = REPO.parent / "shared"


@pytest.fixture(autouse=True)
def _no_support_log_between_tests():
    """An in-process `kctool.cli.main(...)` sets up the support log (a file handler, the root
    logger at DEBUG); take it down after the test so it does not follow the rest of the run."""
    yield
    from kctool.support import logs

    if logs.is_set_up():
        logs.reset_for_tests()


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    """../shared/ (spec and real field map); tests that need it skip where it is absent."""
    if not SHARED.is_dir():
        pytest.skip(f"../shared/ not found beside the checkout (looked at {SHARED})")
    return SHARED


@pytest.fixture(scope="session")
def field_map_path(shared_dir: Path) -> Path:
    path = shared_dir / "maps" / "field-sample-small.xmap"
    if not path.is_file():
        pytest.skip(f"real field map not found at {path}")
    return path
