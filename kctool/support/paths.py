"""Where kctool keeps the user's files: settings, presets, logs.

Normally the platform's user folders (platformdirs). In **portable mode** — a file named
``portable`` beside the executable of a frozen build (or in ``$KCTOOL_PORTABLE_DIR``) — all of
them live in a ``kctool-data`` folder beside it, so a USB stick carries its settings and presets
from site to site.

The settings file is the one QSettings writes for organisation/application "kctool" in INI
format; the Qt-free CLI (``kctool support-bundle``) finds it here too.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

APP = "kctool"
PORTABLE_MARKER = "portable"
PORTABLE_DATA = "kctool-data"


def executable_dir() -> Path | None:
    """The folder of the frozen executable, or None when running from a Python install."""
    if getattr(sys, "frozen", False):
        return Path(sys.executable).resolve().parent
    return None


def portable_root(exe_dir: Path | None = None) -> Path | None:
    """The portable data folder, or None when not in portable mode."""
    env = os.environ.get("KCTOOL_PORTABLE_DIR")
    base = Path(env) if env else (exe_dir if exe_dir is not None else executable_dir())
    if base is not None and (base / PORTABLE_MARKER).is_file():
        return base / PORTABLE_DATA
    return None


def _platform(kind: str) -> Path:
    import platformdirs

    if kind == "config":  # QSettings' INI UserScope: ~/.config, %APPDATA% (roaming)
        if sys.platform == "win32":
            return Path(platformdirs.user_config_dir(APP, appauthor=False, roaming=True))
        return Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config") / APP
    if kind == "data":
        return Path(platformdirs.user_data_dir(APP, appauthor=False))
    return Path(platformdirs.user_log_dir(APP, appauthor=False))


def config_dir() -> Path:
    root = portable_root()
    return root if root is not None else _platform("config")


def settings_file() -> Path:
    """The INI file of the GUI's settings (QSettings)."""
    return config_dir() / f"{APP}.ini"


def data_dir() -> Path:
    root = portable_root()
    return root if root is not None else _platform("data")


def presets_dir() -> Path:
    return data_dir() / "presets"


def log_dir() -> Path:
    override = os.environ.get("KCTOOL_LOG_DIR")
    if override:
        return Path(override)
    root = portable_root()
    return root / "logs" if root is not None else _platform("log")


def portable_settings_file() -> Path | None:
    """The settings file in portable mode; None otherwise (QSettings' own user location)."""
    root = portable_root()
    return root / f"{APP}.ini" if root is not None else None
