"""Ask where to write a file and write it, the one way the live docks' exports do.

    done = save_with_dialog(dock, tr("Export events"), "events.csv", tr("CSV (*.csv)"),
                            dock.export_csv, failed_title=tr("Export failed"))
    if done:
        path, result = done

The engineer cancelling is ``None``; a write that fails (`OSError`) is a warning naming the file
and the reason, and ``None`` too — never a traceback. The caller passes its strings already
translated, so they stay in its own catalogue context.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget


def save_with_dialog(parent: QWidget, title: str, default_name: str, file_filter: str,
                     write: Callable[[str], Any], *, failed_title: str) -> tuple[str, Any] | None:
    """(path, what ``write(path)`` returned), or None when cancelled or the write failed."""
    path, _ = QFileDialog.getSaveFileName(parent, title, default_name, file_filter)
    if not path:
        return None
    try:
        return path, write(path)
    except OSError as exc:
        QMessageBox.warning(parent, failed_title, f"{path}: {exc}")
        return None
