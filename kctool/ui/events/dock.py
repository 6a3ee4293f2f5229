"""The events dock: every 0xAF abnormal event as it appears and clears — time, code, level,
meaning (zh/en from the registry) and how often that code has appeared; exported as CSV.

Fed by `LiveValues.events` (replies and pushes of 0xAF alike). Levels carry an icon and their
name, never colour alone.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush, QColor, QFont
from PySide6.QtWidgets import (
    QAbstractItemView, QHBoxLayout, QHeaderView, QLabel, QPushButton, QStyle,
    QTableWidget, QTableWidgetItem, QVBoxLayout, QWidget,
)

from kctool.live.events import level_text
from kctool.live.export import wall_text, write_atomic
from kctool.ui import i18n
from kctool.ui.save_dialog import save_with_dialog

COLUMNS = 6


class EventsDock(QWidget):
    def __init__(self, live: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("eventsDock")
        self.live = live
        self.table = QTableWidget(0, COLUMNS)
        self.table.setObjectName("eventsTable")
        self.table.verticalHeader().hide()
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setAlternatingRowColors(True)
        h = self.table.horizontalHeader()
        for i in range(COLUMNS):
            h.setSectionResizeMode(i, QHeaderView.ResizeMode.ResizeToContents)
        h.setSectionResizeMode(4, QHeaderView.ResizeMode.Stretch)
        self.summary = QLabel()
        self.summary.setObjectName("dimLabel")
        self.export_button = QPushButton()
        self.export_button.clicked.connect(self.on_export_button_clicked)
        self.clear_button = QPushButton()
        self.clear_button.clicked.connect(self.on_clear_button_clicked)
        bar = QHBoxLayout()
        bar.setContentsMargins(0, 0, 0, 0)
        bar.addWidget(self.summary, 1)
        bar.addWidget(self.clear_button)
        bar.addWidget(self.export_button)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addLayout(bar)
        lay.addWidget(self.table, 1)
        live.events_changed.connect(self.refresh)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def rows(self) -> list[list[str]]:
        """The table's text, row by row (tests, support)."""
        return [[self.table.item(r, c).text() for c in range(COLUMNS)] for r in range(self.table.rowCount())]

    def refresh(self, *_args) -> None:
        lang = i18n.lang()
        occs = list(reversed(self.live.events.occurrences))  # newest first
        self.table.setRowCount(len(occs))
        st = self.style()
        icons = {0: st.standardIcon(QStyle.StandardPixmap.SP_MessageBoxInformation),
                 1: st.standardIcon(QStyle.StandardPixmap.SP_MessageBoxWarning),
                 2: st.standardIcon(QStyle.StandardPixmap.SP_MessageBoxCritical)}
        bold = QFont()
        bold.setBold(True)
        for r, o in enumerate(occs):
            cleared = self.tr("active") if o.active else wall_text(o.cleared_wall)
            cells = [wall_text(o.appeared_wall), cleared, o.code_text, level_text(o.level, lang),
                     o.meaning(lang), str(o.count)]
            for c, text in enumerate(cells):
                item = QTableWidgetItem(text)
                if c == 3 and o.level in icons:
                    item.setIcon(icons[o.level])
                if c == 4:
                    item.setToolTip(f"{o.meaning('zh')} / {o.meaning('en')}")
                if o.active:
                    item.setFont(bold)
                if o.is_error:
                    item.setForeground(QBrush(QColor("#b71c1c")))
                item.setTextAlignment(Qt.AlignmentFlag.AlignVCenter
                                      | (Qt.AlignmentFlag.AlignRight if c == 5 else Qt.AlignmentFlag.AlignLeft))
                self.table.setItem(r, c, item)
        active = len(self.live.events.active)
        self.summary.setText(self.tr("{n} active · {m} listed").format(n=active, m=len(occs)))

    def export_csv(self, path: Path | str) -> int:
        """Write the list (UTF-8 with BOM); returns the number of events. Raises OSError."""
        text = self.live.events.csv_text(wall_text)
        write_atomic(path, text.encode("utf-8"))
        return len(self.live.events.occurrences)

    def retranslate(self, *_args) -> None:
        self.table.setHorizontalHeaderLabels([self.tr("Appeared"), self.tr("Cleared"), self.tr("Code"),
                                              self.tr("Level"), self.tr("Meaning"), self.tr("Count")])
        self.export_button.setText(self.tr("Export CSV…"))
        self.clear_button.setText(self.tr("Clear cleared"))
        self.clear_button.setToolTip(self.tr("Forget the events that have cleared; active ones stay"))
        self.refresh()

    def on_export_button_clicked(self) -> None:
        save_with_dialog(self, self.tr("Export events"), "events.csv", self.tr("CSV (*.csv)"), self.export_csv,
                         failed_title=self.tr("Export failed"))

    def on_clear_button_clicked(self) -> None:
        self.live.events.clear()
        self.refresh()
