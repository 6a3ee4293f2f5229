"""A label that shows the longest of its texts that fits its width, the longest in its tooltip.

For a line of information beside buttons in a narrow pane (the request's size, a table's row
count): a shorter wording instead of a cut one, never a second line of height, never widening
the pane. Its size policy ignores its text: the layout gives it the room left over.
"""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QSizePolicy, QWidget


class FittingLabel(QLabel):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._texts: tuple[str, ...] = ()
        self.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.setMinimumWidth(10)
        self.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)

    def set_texts(self, *texts: str, tooltip: str | None = None) -> None:
        """Longest first; the tooltip is `tooltip`, else the first text."""
        self._texts = tuple(texts)
        self.setToolTip(tooltip if tooltip is not None else (texts[0] if texts else ""))
        self._fit()

    def texts(self) -> tuple[str, ...]:
        return self._texts

    def _fit(self) -> None:
        fm, room = self.fontMetrics(), self.contentsRect().width()
        shown = next((t for t in self._texts if fm.horizontalAdvance(t) <= room), self._texts[-1] if self._texts else "")
        if shown != self.text():
            self.setText(shown)

    def resizeEvent(self, event) -> None:  # noqa: ANN001
        super().resizeEvent(event)
        self._fit()
