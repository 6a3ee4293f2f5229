"""STOP from the keyboard in every window and dialog of the application, modal ones included.

Qt's shortcuts do not fire while a modal dialog (a message box, a file dialog) blocks the main
window, so the STOP keys are an application-wide event filter instead:

- **F12** is STOP, always: consumed, nothing else sees it.
- **Esc** is STOP, always (one key, one meaning — the safety rule wins). Where Esc also closes
  something — a modal or non-modal dialog, a message box, an open popup (menu, combo list) — that
  still happens, *after* STOP went out: an engineer who reaches for Esc in a hurry stops the
  vehicle whatever is open, and the box he wanted gone is gone too.

A key press travels from the focus widget up through its parents, and an application filter sees
every step; the filter acts on the first step only (the key is consumed there), so one press is
one STOP. Auto-repeat (a key held down) sends no further rounds.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication, QDialog, QWidget

#: the keys that mean STOP (documented in the STOP button's tooltip)
STOP_KEYS = (Qt.Key.Key_Escape, Qt.Key.Key_F12)


class StopKeyFilter(QObject):
    """Install on the QApplication; calls `on_stop()` for every press of a STOP key."""

    def __init__(self, on_stop: Callable[[], None], parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._on_stop = on_stop
        self.presses = 0
        app = QApplication.instance()
        if app is not None:
            app.installEventFilter(self)

    def remove(self) -> None:
        app = QApplication.instance()
        if app is not None:
            app.removeEventFilter(self)

    def eventFilter(self, obj: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt override
        # every event of the application passes here (~100 a GUI frame): one type() call each
        kind = event.type()
        if kind == QEvent.Type.ShortcutOverride and isinstance(event, QKeyEvent):
            if event.key() in STOP_KEYS and isinstance(obj, QWidget):
                event.accept()  # a key press, not another shortcut (the map's old Esc, a dialog's)
            return False
        if kind != QEvent.Type.KeyPress or not isinstance(obj, QWidget):
            return False
        if not isinstance(event, QKeyEvent) or event.key() not in STOP_KEYS:
            return False
        if event.isAutoRepeat():
            return True
        self.presses += 1
        self._on_stop()
        if event.key() == Qt.Key.Key_Escape:
            _close_what_esc_closes(obj)
        return True


def _close_what_esc_closes(obj: QWidget) -> None:
    """What Esc would have done besides STOP: close the open popup, else reject the dialog."""
    popup = QApplication.activePopupWidget()
    if popup is not None:
        popup.close()
        return
    w = obj.window() if isinstance(obj, QWidget) else None
    if isinstance(w, QDialog) and w.isVisible():
        w.reject()
