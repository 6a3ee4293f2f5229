"""Where bundled data files (demo maps, variable tables, translations) live.

The repository keeps them in the top-level ``resources/`` folder; an installed or frozen build
may point ``KCTOOL_RESOURCES`` elsewhere.
"""

from __future__ import annotations

import os
from pathlib import Path


def resources_dir() -> Path:
    env = os.environ.get("KCTOOL_RESOURCES")
    if env:
        return Path(env)
    return Path(__file__).resolve().parent.parent / "resources"


def resource_path(*parts: str) -> Path:
    return resources_dir().joinpath(*parts)
