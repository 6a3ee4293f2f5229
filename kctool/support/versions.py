"""Version information for ``kctool --version``, Help ▸ About and the support bundle.

Qt-free: the PySide6 version is read from the installed distribution's metadata (a frozen build
carries it); PySide6 wheels ship the Qt of the same version, and Help ▸ About shows the Qt it
actually runs (``qVersion()``).
The build date is written into ``kctool/resources/build-info.json`` by ``packaging/build.py``;
outside a release build it is "development".
"""

from __future__ import annotations

import json
import platform
import sys
from importlib import metadata

from kctool import __version__
from kctool.resources import resource_path

#: Libraries the release bundles, with their licences (shown in Help ▸ About).
BUNDLED = (
    ("PySide6-Essentials", "PySide6 (Qt for Python)", "LGPL-3.0-only (Qt: LGPL-3.0)"),
    ("shiboken6", "shiboken6", "LGPL-3.0-only"),
    ("construct", "construct", "MIT"),
    ("lxml", "lxml", "BSD-3-Clause (libxml2, libxslt: MIT)"),
    ("pyqtgraph", "pyqtgraph", "MIT"),
    ("numpy", "NumPy", "BSD-3-Clause"),
    ("platformdirs", "platformdirs", "MIT"),
    ("PyYAML", "PyYAML", "MIT"),
)
#: the interpreter a frozen build carries
PYTHON_LICENCE = "PSF-2.0"


def dist_version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def pyside_version() -> str | None:
    """From the distribution's metadata (the frozen build carries it: packaging/kctool.spec)."""
    return dist_version("PySide6-Essentials") or dist_version("PySide6")


def build_info() -> dict:
    try:
        return json.loads(resource_path("build-info.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}


def build_date() -> str:
    return str(build_info().get("build_date") or "development")


def frozen() -> bool:
    return bool(getattr(sys, "frozen", False))


def version_info() -> dict:
    """Everything a support engineer asks first, as plain data."""
    pyside = pyside_version()
    return {
        "kctool": __version__,
        "build_date": build_date(),
        "frozen": frozen(),
        "python": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "platform": platform.platform(),
        "pyside6": pyside,
        "qt": pyside,  # PySide6 wheels bundle the Qt of their own version
        "libraries": {dist: dist_version(dist) for dist, _label, _lic in BUNDLED},
    }


def version_text() -> str:
    """``kctool --version``: one line."""
    info = version_info()
    qt = (f"PySide6 {info['pyside6']} (Qt {info['qt']})" if info["pyside6"]
          else "PySide6 not installed (CLI only)")
    build = "" if info["build_date"] == "development" else f", built {info['build_date']}"
    return (f"kctool {info['kctool']}{build}; {qt}; Python {info['python']} "
            f"({info['python_implementation']}, {platform.system()} {platform.machine()})")
