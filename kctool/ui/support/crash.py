"""An uncaught exception in the GUI: logged with its traceback, then shown in a dialog with the
traceback and the log file's path — instead of the application vanishing or going on silently.

Qt calls Python slots from its event loop; an exception escaping one goes to `sys.excepthook`.
The hook logs it (logger ``kctool.ui``), and shows at most one dialog at a time (an exception
raised while the dialog is open is logged only).
"""

from __future__ import annotations

import logging
import sys
import traceback

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QApplication, QMessageBox

from kctool.support.logs import log_file

log = logging.getLogger("kctool.ui")


class CrashReporter:
    def __init__(self) -> None:
        self.showing = False
        self.last_dialog: QMessageBox | None = None
        self.shown = 0
        self._previous = None

    def install(self) -> CrashReporter:
        self._previous = sys.excepthook
        sys.excepthook = self.handle
        return self

    def uninstall(self) -> None:
        if sys.excepthook == self.handle and self._previous is not None:
            sys.excepthook = self._previous

    def handle(self, exc_type, exc, tb) -> None:
        if issubclass(exc_type, KeyboardInterrupt):
            QApplication.quit()
            return
        text = "".join(traceback.format_exception(exc_type, exc, tb))
        log.error("uncaught exception in the GUI:\n%s", text.rstrip())
        if self.showing or QApplication.instance() is None:
            return
        self.showing = True
        try:
            self._dialog(exc_type, exc, text).exec()
        finally:
            self.showing = False

    def _dialog(self, exc_type, exc, text: str) -> QMessageBox:
        path = log_file()
        box = QMessageBox(QApplication.activeWindow())
        box.setObjectName("crashDialog")
        box.setIcon(QMessageBox.Icon.Critical)
        box.setWindowTitle(QCoreApplication.translate("CrashDialog", "kctool: unexpected error"))
        box.setText(QCoreApplication.translate("CrashDialog", "Something went wrong inside kctool: {error}")
                    .format(error=f"{exc_type.__name__}: {exc}"))
        where = str(path) if path is not None else QCoreApplication.translate(
            "CrashDialog", "(no log file: the log folder could not be created)")
        box.setInformativeText(QCoreApplication.translate(
            "CrashDialog", "What you typed is still there. The details are in the log file:\n{path}\n"
            "Help ▸ Create support bundle… collects it for support.").format(path=where))
        box.setDetailedText(text)
        box.setStandardButtons(QMessageBox.StandardButton.Ok)
        self.last_dialog = box
        self.shown += 1
        return box


_reporter: CrashReporter | None = None


def install_crash_reporter() -> CrashReporter:
    global _reporter
    if _reporter is None:
        _reporter = CrashReporter().install()
    return _reporter
