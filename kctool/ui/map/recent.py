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

    def paths(self) -> list[str]:
        value = self.qsettings.value(KEY, [])
        if value is None:
            return []
        if isinstance(value, str):  # QSettings (INI) hands a one-element list back as a str
            value = [value] if value else []
        return [str(v) for v in value][:LIMIT]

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
