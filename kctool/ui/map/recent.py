"""The list of recently opened map files, kept in QSettings under `KEY`.

`kctool.ui.settings` does not declare this key yet (that file belongs to the main window), so
the list is read and written straight through QSettings; once the key is declared there,
`RecentMaps` can be handed that store's ``qsettings`` unchanged.
"""

from __future__ import annotations

import os

from PySide6.QtCore import QObject, QSettings, Signal

KEY = "map/recent_files"
LIMIT = 8
#: longer than any path a file system takes: not a path
MAX_PATH_CHARS = 4096


def default_qsettings() -> QSettings:
    from kctool.ui.settings import APPLICATION, ORGANISATION

    return QSettings(QSettings.Format.IniFormat, QSettings.Scope.UserScope, ORGANISATION, APPLICATION)


class RecentMaps(QObject):
    """Most recent first, at most `LIMIT`, no duplicates (paths compared after normalising).

    Signals:
        changed(list): the paths after a change.
    """

    changed = Signal(list)

    def __init__(self, qsettings: QSettings | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.qsettings = qsettings if qsettings is not None else default_qsettings()

    def entries(self) -> tuple[list[str], list[str]]:
        """``(paths, problems)``: the usable stored paths, most recent first, and one sentence
        per stored entry dropped (not text, empty, a NUL, too long — a damaged or hand-edited
        settings file never stops the start). A path whose file is gone stays listed;
        `missing` says so."""
        try:
            value = self.qsettings.value(KEY, [])
        except Exception as exc:  # noqa: BLE001 - a stored @Variant QSettings cannot convert
            return [], [f"{KEY}: cannot be read ({exc}); the list starts empty"]
        if value is None or value == "":
            return [], []
        if isinstance(value, str):  # QSettings (INI) hands a one-element list back as a str
            value = [value]
        if not isinstance(value, (list, tuple)):
            return [], [f"{KEY}: {_shown(value)} is not a list of files; the list starts empty"]
        paths: list[str] = []
        problems: list[str] = []
        for i, v in enumerate(value):
            reason = _refused(v)
            if reason is not None:
                problems.append(f"{KEY}, entry {i + 1}: {_shown(v)} {reason}; dropped")
            elif v not in paths:
                paths.append(v)
        return paths[:LIMIT], problems

    def paths(self) -> list[str]:
        return self.entries()[0]

    def problems(self) -> list[str]:
        return self.entries()[1]

    @staticmethod
    def missing(path: str) -> bool:
        """The file is not there (any more): listed, but opening it would fail."""
        try:
            return not os.path.isfile(path)
        except (OSError, ValueError):
            return True

    def _store(self, paths: list[str]) -> None:
        self.qsettings.setValue(KEY, paths[:LIMIT])
        self.qsettings.sync()
        self.changed.emit(self.paths())

    def add(self, path: str | os.PathLike[str]) -> None:
        path = os.path.abspath(os.fspath(path))
        norm = os.path.normcase(path)
        rest = [p for p in self.paths() if os.path.normcase(os.path.abspath(p)) != norm]
        self._store([path, *rest])

    def remove(self, path: str) -> None:
        norm = os.path.normcase(os.path.abspath(path))
        self._store([p for p in self.paths() if os.path.normcase(os.path.abspath(p)) != norm])

    def clear(self) -> None:
        self._store([])


def _shown(v: object) -> str:
    text = repr(v)
    return text if len(text) <= 60 else text[:57] + "…"


def _refused(v: object) -> str | None:
    """Why a stored entry is not a path, or None."""
    if not isinstance(v, str):
        return "is not a file path"
    if not v.strip():
        return "is empty"
    if "\x00" in v:
        return "holds a NUL character"
    if len(v) > MAX_PATH_CHARS:
        return f"is longer than {MAX_PATH_CHARS} characters"
    return None
