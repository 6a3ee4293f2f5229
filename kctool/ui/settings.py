"""Every GUI setting, declared once: key, type, default and what it is for.

Stored through QSettings (organisation "kctool", application "kctool", INI format so support can
read the file). Code reads and writes settings only through `Settings.get`/`Settings.set` with a
key declared here; an undeclared key is a programming error (KeyError), not a silent new entry.

`SCHEMA_VERSION` is written as ``meta/schema_version``; `Settings.migrate()` runs the named
migration functions in `MIGRATIONS` from the stored version up to the current one.

Tests point QSettings elsewhere with ``Settings(path=tmp_path / "kctool.ini")``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from PySide6.QtCore import QByteArray, QSettings

from kctool.ui.workspaces import WORKSPACES

ORGANISATION = "kctool"
APPLICATION = "kctool"
SCHEMA_VERSION = 1
#: the version passed to QMainWindow.saveState/restoreState; bump it when docks or toolbars
#: are added, renamed or removed, so an old saved layout is ignored instead of half-applied
LAYOUT_VERSION = 1


@dataclass(frozen=True)
class Setting:
    key: str
    type: type
    default: Any
    doc: str
    #: (low, high) for numbers: a stored value outside is not used (the default is)
    limits: tuple[float, float] | None = None


_DECLARED = [
    Setting("ui/language", str, "", "\"zh\" or \"en\"; empty: follow the system locale"),
    Setting("window/geometry", QByteArray, None, "main window geometry (QWidget.saveGeometry)"),
    Setting(f"window/state_v{LAYOUT_VERSION}", QByteArray, None,
            "docks and toolbars (QMainWindow.saveState), versioned by LAYOUT_VERSION"),
    Setting("workspace/current", str, "commands", "the workspace shown (" + ", ".join(WORKSPACES) + ")"),
    *[Setting(f"workspace/{ws}/state_v{LAYOUT_VERSION}", QByteArray, None,
              f"the {ws} workspace's docks (QMainWindow.saveState)") for ws in WORKSPACES],
    *[Setting(f"workspace/{ws}/central", bool, None, f"the workbench shown in the {ws} workspace")
      for ws in WORKSPACES],
    Setting("workbench/splitter_main", QByteArray, None, "form | hex/reply splitter"),
    Setting("workbench/splitter_right", QByteArray, None, "hex view / reply panel splitter"),
    Setting("workbench/last_command", str, "run_status", "key of the command selected at exit"),
    Setting("send/repeat_interval_ms", int, 1000, "interval of the Repeat toggle, ms (50..600000)",
            (50, 600_000)),
    Setting("presets/root", str, "", "preset folder; empty: the user data directory"),
    Setting("connection/profiles", str, "",
            "connection profiles as JSON (kctool.ui.connection.profiles, its own format_version)"),
    Setting("connection/current", str, "", "key of the selected profile; empty: the built-in simulator"),
    Setting("simulator/map_path", str, "", "map the built-in simulator serves; empty: the demo warehouse"),
    Setting("simulator/ready", bool, True, "start the simulator in automatic mode, position confirmed"),
    Setting("simulator/time_scale", float, 1.0, "simulated seconds per real second (0.1..100)", (0.1, 100.0)),
    Setting("simulator/standard_ports", bool, False,
            "listen on 17800/17804 instead of free ports (to reach it from other tools)"),
    Setting("simulator/auth_code", str, "", "the simulator's authorisation code, 32 hex digits; empty: the spec's"),
    Setting("simulator/accept_any_auth", bool, False, "the simulator answers any authorisation code"),
    Setting("plots/buffer_samples", int, 72000, "samples kept per plotted series (default 1 h at 20 Hz)",
            (100, 10_000_000)),
    Setting("plots/setup", str, "", "the plot dock's series, window and mode (kctool.live.setup, JSON)"),
    Setting("plots/presets", str, "", "named plot setups, JSON object name → setup"),
    Setting("plots/publish_port", int, 0, "UDP JSON publish to 127.0.0.1 (PlotJuggler); 0: off", (0, 65535)),
    Setting("status/poll", bool, False, "the status strip polls 0x17 once a second (else it only listens)"),
    Setting("files/save_folders", str, "",
            "folders kctool saved files into (JSON list): cleaned of crash leftovers at start"),
]
SETTINGS: dict[str, Setting] = {s.key: s for s in _DECLARED}


def migrate_0_to_1(qs: QSettings) -> None:
    """Version 0 is "no schema_version written" (fresh install): nothing to convert."""


MIGRATIONS: dict[int, Callable[[QSettings], None]] = {0: migrate_0_to_1}


class Settings:
    """Typed access to the declared settings."""

    def __init__(self, qsettings: QSettings | None = None, *, path: Path | str | None = None) -> None:
        if qsettings is None:
            if path is None:  # portable mode: the settings beside the executable
                from kctool.support.paths import portable_settings_file

                path = portable_settings_file()
            if path is not None:
                qsettings = QSettings(str(path), QSettings.Format.IniFormat)
            else:
                qsettings = QSettings(QSettings.Format.IniFormat, QSettings.Scope.UserScope,
                                      ORGANISATION, APPLICATION)
        self.qsettings = qsettings
        #: key → why its stored value is not used (the default is), filled by `get`/`check`
        self.problems: dict[str, str] = {}
        self.migrate()

    def migrate(self) -> None:
        stored = self._raw_int("meta/schema_version", 0)
        while stored < SCHEMA_VERSION:
            MIGRATIONS[stored](self.qsettings)
            stored += 1
        self.qsettings.setValue("meta/schema_version", SCHEMA_VERSION)

    def _raw_int(self, key: str, default: int) -> int:
        try:
            return int(self.qsettings.value(key, default))
        except (TypeError, ValueError):
            return default

    def get(self, key: str) -> Any:
        """The stored value, or the default where none is stored or the stored one is not of
        the declared type or outside its limits (that reason is kept in `problems`): a
        hand-edited or damaged settings file never stops the start."""
        s = SETTINGS[key]
        try:
            v = self.qsettings.value(key)
        except Exception as exc:  # noqa: BLE001 - QSettings may fail to convert a stored @Variant
            return self._refuse(s, f"cannot be read ({exc})")
        if v is None:
            self.problems.pop(key, None)
            return s.default
        value, reason = _typed(s, v)
        if reason is not None:
            return self._refuse(s, reason)
        self.problems.pop(key, None)
        return value

    def _refuse(self, s: Setting, reason: str) -> Any:
        self.problems[s.key] = reason
        return s.default

    def check(self) -> list[str]:
        """Read every declared setting; one sentence per stored value that is not used
        ("send/repeat_interval_ms: 'abc' is not a whole number; the default 1000 is used")."""
        for key in SETTINGS:
            self.get(key)
        out = []
        for key, reason in self.problems.items():
            default = SETTINGS[key].default
            shown = "none" if default is None or default == "" else repr(default)
            out.append(f"{key}: {reason}; the default ({shown}) is used")
        return out

    @property
    def file_name(self) -> str:
        return self.qsettings.fileName()

    def set(self, key: str, value: Any) -> None:
        SETTINGS[key]  # noqa: B018 - undeclared keys fail here
        self.qsettings.setValue(key, value)
        self.problems.pop(key, None)

    def sync(self) -> None:
        self.qsettings.sync()


def _shown(v: Any) -> str:
    text = repr(v)
    return text if len(text) <= 40 else text[:37] + "…"


def _typed(s: Setting, v: Any) -> tuple[Any, str | None]:
    """(value, None) if the stored `v` is a usable value of `s`, else (None, the reason)."""
    if s.type is QByteArray:
        return (v, None) if isinstance(v, QByteArray) else (None, "is not saved window data")
    if s.type is bool:
        if v in (True, "true", "1", 1):
            return True, None
        if v in (False, "false", "0", 0, ""):
            return False, None
        return None, f"{_shown(v)} is neither true nor false"
    if s.type is str:
        if isinstance(v, list) and all(isinstance(x, str) for x in v):
            return ", ".join(v), None  # INI: an unquoted value with commas reads as a list
        return (v, None) if isinstance(v, str) else (None, f"{_shown(v)} is not text")
    if isinstance(v, bool) or not isinstance(v, (str, int, float)):
        return None, f"{_shown(v)} is not a number"
    try:
        value = s.type(v.strip() if isinstance(v, str) else v)
    except (TypeError, ValueError, OverflowError):
        kind = "a whole number" if s.type is int else "a number"
        return None, f"{_shown(v)} is not {kind}"
    if isinstance(value, float) and not math.isfinite(value):
        return None, f"{_shown(v)} is not a finite number"
    if s.limits is not None and not s.limits[0] <= value <= s.limits[1]:
        return None, f"{_shown(v)} is outside {s.limits[0]:g}..{s.limits[1]:g}"
    return value, None
