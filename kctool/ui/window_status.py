"""The main window's status-bar line kept as its record (a `Msg`), so that a language switch shows
it again in the new language for the time it has left (issue 13 §7).

    line = StatusLine(window.statusBar())
    line.show(Msg("MainWindow", QT_TRANSLATE_NOOP("MainWindow", "STOP requested")), 5000)
    line.retranslate()                  # on a language change
"""

from __future__ import annotations

import time

from PySide6.QtWidgets import QStatusBar

from kctool.ui.live_text import Msg, render


class StatusLine:
    """What the status bar shows, with the record it was rendered from."""

    def __init__(self, bar: QStatusBar) -> None:
        self._bar = bar
        self._record: tuple[Msg | str, str, float | None] | None = None  # (text, as shown, until)

    def show(self, text: Msg | str, timeout_ms: int = 0) -> None:
        """Show `text` (for `timeout_ms`, 0: until replaced); a plain str cannot follow a switch."""
        until = time.monotonic() + timeout_ms / 1000.0 if timeout_ms else None
        shown = render(text)
        self._record = (text, shown, until)
        self._bar.showMessage(shown, timeout_ms)

    def retranslate(self) -> None:
        """The line shown again in the current language, if it is still the recorded one and
        its time has not run out; a line handed to the bar as plain text goes."""
        current = self._bar.currentMessage()
        rec = self._record
        if rec is not None and current and current == rec[1]:
            text, _shown, until = rec
            left = 0 if until is None else int((until - time.monotonic()) * 1000)
            if until is None or left > 0:
                self.show(text, left)
                return
        if current:  # a line handed over as plain text (no record): it cannot follow the language
            self._bar.clearMessage()


__all__ = ["StatusLine"]
