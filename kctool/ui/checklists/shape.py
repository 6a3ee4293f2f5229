"""The Checklists dock laid out for the shape it is given.

Wide and low (docked along the bottom): the run buttons, the title and the file buttons on one
row, the step list beside the details. Tall (docked at a side, as the Checklists workspace puts
it, or tabbed with the task editors): the run buttons over the title and file buttons, the step
list over the details, so the list keeps its rows at 1280×720 (at least 8 steps).

`DockShape(dock, top, splitter)` watches the dock's resizes; `top` is the QBoxLayout holding the
two button rows, `splitter` the list | details splitter (list first).
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtWidgets import QBoxLayout, QSplitter, QWidget


class DockShape(QObject):
    #: width / height from which the dock counts as wide and low; back to tall below `TALL`
    #: (apart, so a switch that changes the dock's minimum size does not flip it back)
    WIDE, TALL = 1.8, 1.5
    #: stacked: the step list's share of the list + details height
    LIST_SHARE = 0.55

    def __init__(self, dock: QWidget, top: QBoxLayout, splitter: QSplitter) -> None:
        super().__init__(dock)
        self.dock, self.top, self.splitter = dock, top, splitter
        self.wide: bool | None = None
        dock.installEventFilter(self)
        self.apply()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if watched is self.dock and event.type() == QEvent.Type.Resize:
            self.apply()
        return False

    def apply(self) -> None:
        """Lay the dock out for its current size (nothing changes between the two thresholds)."""
        w, h = self.dock.width(), max(self.dock.height(), 1)
        ratio = w / h
        wide = ratio > self.TALL if self.wide else ratio >= self.WIDE  # (None: not laid out yet)
        if wide == self.wide:
            return
        self.wide = wide
        self.top.setDirection(QBoxLayout.Direction.LeftToRight if wide else QBoxLayout.Direction.TopToBottom)
        self.splitter.setOrientation(Qt.Orientation.Horizontal if wide else Qt.Orientation.Vertical)
        if wide:
            self.splitter.setSizes([int(w * 0.6), w - int(w * 0.6)])
        else:
            room = max(self.splitter.height(), h - 80)
            self.splitter.setSizes([int(room * self.LIST_SHARE), room - int(room * self.LIST_SHARE)])
