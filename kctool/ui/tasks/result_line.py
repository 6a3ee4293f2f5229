"""The order editor's result line — what the last action came to (sent, exec code, timed out,
refused, saved, loaded …) — kept as its record, a `Msg`, and shown again in the new language
after a switch (issue 13 §7). A plain string (a message without a translation) stays as it is."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QWidget

from kctool.ui import i18n
from kctool.ui.live_text import Msg, Text, render


class ResultLine(QLabel):
    """`setText` takes a `Msg` / core `Text` record or a string; `record()` is what it shows."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("result")
        self.setWordWrap(True)
        self.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self._record: Msg | Text | str | None = None
        i18n.language().changed.connect(self.retranslate)

    def setText(self, text: Msg | Text | str | None) -> None:  # noqa: N802 - QLabel's name
        self._record = text
        super().setText(render(text))

    def clear(self) -> None:
        self._record = None
        super().clear()

    def record(self) -> Msg | Text | str | None:
        return self._record

    def retranslate(self, *_args) -> None:
        if self._record is not None:
            super().setText(render(self._record))
