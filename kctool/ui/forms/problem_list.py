"""The full-width list of invalid fields under a form: every one, with its reason; click to focus.

Signals:
    field_activated(str)   the path of the field the user clicked
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QFrame, QLabel, QVBoxLayout, QWidget

#: at most this many lines; the rest are counted
MAX_LINES = 12


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


class ProblemList(QFrame):
    field_activated = Signal(str)

    def __init__(self, label_for: Callable[[str], str] | None = None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("problemList")
        self._label_for = label_for or (lambda path: "")
        self._problems: list[tuple[str, str]] = []
        self.text = QLabel()
        self.text.setObjectName("problemText")
        self.text.setWordWrap(True)
        self.text.setTextFormat(Qt.TextFormat.RichText)
        self.text.setTextInteractionFlags(Qt.TextInteractionFlag.LinksAccessibleByMouse
                                          | Qt.TextInteractionFlag.TextSelectableByMouse)
        self.text.linkActivated.connect(self.field_activated)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(10, 4, 10, 4)
        lay.addWidget(self.text)
        self.hide()

    def problems(self) -> list[tuple[str, str]]:
        return list(self._problems)

    def set_problems(self, problems: list[tuple[str, str]]) -> None:
        self._problems = list(problems)
        self._render()

    def _render(self) -> None:
        probs = self._problems
        if not probs:
            self.text.setText("")
            self.hide()
            return
        head = self.tr("{n} field(s) to fix before sending — click one to go to it:").format(n=len(probs))
        lines = []
        for path, reason in probs[:MAX_LINES]:
            label = self._label_for(path)
            name = f"{_esc(label)} <code>{_esc(path)}</code>" if label else f"<code>{_esc(path or '—')}</code>"
            lines.append(f"• <a href='{_esc(path)}'>{name}</a>: {_esc(reason)}")
        if len(probs) > MAX_LINES:
            lines.append(self.tr("… and {n} more").format(n=len(probs) - MAX_LINES))
        self.text.setText(f"<b>{_esc(head)}</b><br>" + "<br>".join(lines))
        self.show()

    def retranslate(self) -> None:
        self._render()
