"""Every GUI setting, declared once: key, type, default and what it is for.

Stored through QSettings (organisation "kctool", application "kctool", INI format so support can
read the file). Code reads and writes settings only through `Settings.get`/`Settings.set` with a
key declared here; an undeclared key is a programming error (KeyError), not a silent new entry.

`SCHEMA_VERSION` is written as ``meta/schema_version``; `Settings.migrate()` runs the named
migration functions in `MIGRATIONS` from the stored version up to the current one.

Tests point QSettings elsewhere with ``Settings(path=tmp_path / "kctool.ini")``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from PySide6.QtCore import QByteArray, QSettings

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


_DECLARED = [
    Setting("ui/language", str, "", "\"zh\" or \"en\"; empty: follow the system locale"),
    Setting("window/geometry", QByteArray, None, "main window geometry (QWidget.saveGeometry)"),
    Setting(f"window/state_v{LAYOUT_VERSION}", QByteArray, None,
            "docks and toolbars (QMainWindow.saveState), versioned by LAYOUT_VERSION"),
    Setting("workspace/current", str, "commands", "the workspace shown (commands, drive, tasks, traffic)"),
    *[Setting(f"workspace/{ws}/state_v{LAYOUT_VERSION}", QByteArray, None,
              f"the {ws} workspace's docks (QMainWindow.saveState)") for ws in ("commands", "drive", "tasks", "traffic")],
    *[Setting(f"workspace/{ws}/central", bool, None, f"the workbench shown in the {ws} workspace")
      for ws in ("commands", "drive", "tasks", "traffic")],
    Setting("workbench/splitter_main", QByteArray, None, "form | hex/reply splitter"),
    Setting("workbench/splitter_right", QByteArray, None, "hex view / reply panel splitter"),
    Setting("workbench/last_command", str, "run_status", "key of the command selected at exit"),
    Setting("send/repeat_interval_ms", int, 1000, "interval of the Repeat toggle, ms (50..600000)"),
    Setting("presets/root", str, "", "preset folder; empty: the user data directory"),
    Setting("connection/profiles", str, "",
            "connection profiles as JSON (kctool.ui.connection.profiles, its own format_version)"),
    Setting("connection/current", str, "", "key of the selected profile; empty: the built-in simulator"),
    Setting("simulator/map_path", str, "", "map the built-in simulator serves; empty: the demo warehouse"),
    Setting("simulator/ready", bool, True, "start the simulator in automatic mode, position confirmed"),
    Setting("simulator/time_scale", float, 1.0, "simulated seconds per real second (0.1..100)"),
    Setting("simulator/standard_ports", bool, False,
            "listen on 17800/17804 instead of free ports (to reach it from other tools)"),
    Setting("simulator/auth_code", str, "", "the simulator's authorisation code, 32 hex digits; empty: the spec's"),
    Setting("simulator/accept_any_auth", bool, False, "the simulator answers any authorisation code"),
    Setting("plots/buffer_samples", int, 72000, "samples kept per plotted series (default 1 h at 20 Hz)"),
    Setting("plots/setup", str, "", "the plot dock's series, window and mode (kctool.live.setup, JSON)"),
    Setting("plots/presets", str, "", "named plot setups, JSON object name → setup"),
    Setting("plots/publish_port", int, 0, "UDP JSON publish to 127.0.0.1 (PlotJuggler); 0: off"),
    Setting("status/poll", bool, False, "the status strip polls 0x17 once a second (else it only listens)"),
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
        s = SETTINGS[key]
        v = self.qsettings.value(key)
        if v is None:
            return s.default
        if s.type is QByteArray:
            return v if isinstance(v, QByteArray) else s.default
        if s.type is bool:
            return v in (True, "true", "1", 1)
        try:
            return s.type(v)
        except (TypeError, ValueError):
            return s.default

    def set(self, key: str, value: Any) -> None:
        SETTINGS[key]  # noqa: B018 - undeclared keys fail here
        self.qsettings.setValue(key, value)

    def sync(self) -> None:
        self.qsettings.sync()
