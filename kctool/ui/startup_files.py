"""What the workbench checks at start in the files it reads and the folders it saves into.

    report = check_at_start(settings, store=window.presets.store, recent=recent_maps)
    report.problems        # one sentence per setting / recent-map entry not used, with its reason
    report.leftovers       # the temp files of interrupted saves removed (kctool.fileio)

Settings: every declared key is read once (`Settings.check`); a stored value of the wrong type,
not finite or outside its limits is named and the default used. Recent maps: damaged entries
are named and dropped (`RecentMaps.entries`). Leftovers: a save killed half-way leaves a
``.<name>.<random>.kctool-tmp`` beside its target; they are removed at the next start from every
folder kctool saves into — the presets folder (`PresetStore`, recursively), the data and
settings folders, the folders of the recent maps, and every folder a save went to before
(`remember_save_folders` records them in the settings as they are used).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from kctool import fileio

#: the settings key of the folders saved into, a JSON list (declared in kctool.ui.settings)
SAVE_FOLDERS_KEY = "files/save_folders"
#: the folders remembered, most recent first
SAVE_FOLDERS_LIMIT = 32


@dataclass
class StartReport:
    problems: list[str] = field(default_factory=list)
    leftovers: list[Path] = field(default_factory=list)


def saved_folders(settings: Any) -> list[str]:
    """The remembered folders; a damaged value is an empty list (see `saved_folders_problem`)."""
    text = settings.get(SAVE_FOLDERS_KEY)
    if not text:
        return []
    try:
        value = fileio.loads_json(text, max_depth=2)
    except Exception:  # noqa: BLE001 - InputFileError; any damage: start over
        return []
    if not isinstance(value, list):
        return []
    return [v for v in value if isinstance(v, str) and v and "\x00" not in v][:SAVE_FOLDERS_LIMIT]


def saved_folders_problem(settings: Any) -> str | None:
    text = settings.get(SAVE_FOLDERS_KEY)
    if text and not saved_folders(settings) and text.strip() != "[]":
        return f"{SAVE_FOLDERS_KEY}: is not a JSON list of folders; it starts empty"
    return None


def remember_save_folders(settings: Any) -> None:
    """From now on, every atomic save's folder is added to `settings` (written at once, so a
    kill during that very save still leaves it recorded)."""
    known = saved_folders(settings)

    def on_save(folder: Path) -> None:
        text = os.path.abspath(os.fspath(folder))
        if known and known[0] == text:
            return
        if text in known:
            known.remove(text)
        known.insert(0, text)
        del known[SAVE_FOLDERS_LIMIT:]
        settings.set(SAVE_FOLDERS_KEY, json.dumps(known))
        settings.sync()

    global _listener
    if _listener in fileio.save_listeners:  # one workbench records at a time (tests make many)
        fileio.save_listeners.remove(_listener)
    _listener = on_save
    fileio.save_listeners.append(on_save)


_listener: Any = None


def start_folders(settings: Any, *, recent: list[str] = ()) -> list[Path]:
    """The folders to clean at start, each once (the presets folder: its store does it)."""
    from kctool.support import paths

    out: list[Path] = []
    candidates: list[Any] = [paths.data_dir(), Path(settings.file_name).parent if settings.file_name else None]
    candidates += saved_folders(settings)
    candidates += [os.path.dirname(p) for p in recent]
    seen = set()
    for c in candidates:
        if not c:
            continue
        p = Path(c)
        key = os.path.normcase(os.path.abspath(p))
        if key not in seen:
            seen.add(key)
            out.append(p)
    return out


def check_at_start(settings: Any, *, store: Any = None, recent: Any = None) -> StartReport:
    """Validate the settings and the recent-maps list, and remove crash leftovers (see the
    module docstring). Never raises for what the files hold."""
    report = StartReport()
    report.problems += settings.check()
    damaged = saved_folders_problem(settings)
    if damaged:
        report.problems.append(damaged)
    recent_paths: list[str] = []
    if recent is not None:
        recent_paths, dropped = recent.entries()
        report.problems += dropped
    for folder in start_folders(settings, recent=recent_paths):
        try:
            report.leftovers += fileio.clean_leftovers(folder, recursive=False)
        except OSError:
            continue
    if store is not None:
        report.leftovers += list(getattr(store, "leftovers_removed", []))
    return report


def show_start_problems(window: Any, report: StartReport) -> None:
    """The problems in the status bar ("2 setting(s) could not be read: …", as the presets dock
    words its unreadable files), each in the tooltip."""
    if not report.problems:
        return
    from PySide6.QtCore import QCoreApplication

    text = QCoreApplication.translate("StartFiles", "{n} setting(s) could not be read: {first}").format(
        n=len(report.problems), first=report.problems[0])
    window.show_status(text)
    bar = window.statusBar()
    bar.setToolTip("\n".join(report.problems[:50]))


def start_files(window: Any, settings: Any) -> StartReport:
    """At the workbench's start (kctool.ui.app): check, clean, show, and remember from now on."""
    from kctool.ui.map.recent import RecentMaps

    report = check_at_start(settings, store=getattr(window, "store", None),
                            recent=RecentMaps(settings.qsettings))
    remember_save_folders(settings)
    show_start_problems(window, report)
    return report


__all__ = ["StartReport", "check_at_start", "remember_save_folders", "show_start_problems", "start_files"]
