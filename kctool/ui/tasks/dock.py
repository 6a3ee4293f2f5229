"""The Tasks dock: one tab per task editor (QR, magnetic …)."""

from __future__ import annotations

from PySide6.QtWidgets import QFrame, QScrollArea, QTabWidget, QVBoxLayout, QWidget

from kctool.ui import i18n
from kctool.ui.tasks.segment_editor import MagneticTaskEditor, QrTaskEditor
from kctool.ui.tasks.texts import tr


class TaskDock(QWidget):
    """`TaskDock(bridge, map_view)` holds the QR and magnetic editors; `add_tab` adds more
    (the dispatch editor). `title` may be a callable for a retranslated tab title."""

    def __init__(self, bridge=None, map_view=None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.tabs = QTabWidget()
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.tabs)
        self._titles: list = []
        self.qr = QrTaskEditor(bridge, map_view)
        self.magnetic = MagneticTaskEditor(bridge)
        self.add_tab(self.qr, lambda: tr("QR task"))
        self.add_tab(self.magnetic, lambda: tr("Magnetic task"))
        i18n.language().changed.connect(self.retranslate)

    def add_tab(self, widget: QWidget, title) -> int:
        fn = title if callable(title) else (lambda t=title: t)
        # scrolled: an editor is taller and wider than a bottom dock may be, and must not
        # force the main window's minimum size
        area = QScrollArea()
        area.setFrameShape(QFrame.Shape.NoFrame)
        area.setWidgetResizable(True)
        area.setWidget(widget)
        self._titles.append((area, fn))
        return self.tabs.addTab(area, fn())

    def retranslate(self, *_args) -> None:
        for area, fn in self._titles:
            i = self.tabs.indexOf(area)
            if i >= 0:
                self.tabs.setTabText(i, fn())
