"""The order editor's rows: the sent keys' points and paths (greyed out once the vehicle passed
them) and the draft's, with their actions — a view only."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QTreeWidget, QTreeWidgetItem, QWidget

PASSED = QColor("#9e9e9e")
ROLE_ROW = Qt.ItemDataRole.UserRole + 1
#: a row's data: (kind "point" | "path", sequence number, sent)
RowData = tuple[str, int, bool]



class OrderRows(QTreeWidget):
    def __init__(self, describe: Callable[[dict], str], parent: QWidget | None = None) -> None:
        """`describe(action)`: an action's text in the Actions column and tooltip."""
        super().__init__(parent, objectName="order_rows")
        self.describe = describe
        self.setRootIsDecorated(False)
        self.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        # a column of the editor: Seq, Kind and Id as wide as their text, the actions take the rest
        self.setColumnCount(4)
        head = self.header()
        head.setStretchLastSection(True)
        for i in range(3):
            head.setSectionResizeMode(i, QHeaderView.ResizeMode.ResizeToContents)
        self.setMinimumWidth(200)

    def retranslate(self) -> None:
        self.setHeaderLabels([QCoreApplication.translate("OrderEditor", "Seq"), QCoreApplication.translate("OrderEditor", "Kind"), QCoreApplication.translate("OrderEditor", "Id"), QCoreApplication.translate("OrderEditor", "Actions")])

    def show_rows(self, sent: list[tuple[str, dict, int]], draft: list[tuple[str, dict]],
                  draft_actions: dict[tuple[str, int], list[dict]]) -> None:
        """Sent rows (kind, row, task key) then the draft's (kind, row); the current row stays."""
        cur = self.currentItem()
        cur_key = cur.data(0, ROLE_ROW) if cur is not None else None
        self.clear()
        for kind, row, key in sent:
            self._add(kind, row, row["actions"], sent=True, task_key=key)
        for kind, row in draft:
            self._add(kind, row, draft_actions.get((kind, row["sequence"]), []), sent=False)
        for it in self._items():
            if it.data(0, ROLE_ROW) == cur_key:
                self.setCurrentItem(it)

    def _add(self, kind: str, row: dict, acts: list[dict], *, sent: bool, task_key: int = 0) -> None:
        seq = row["sequence"]
        rid = row["point_id"] if kind == "point" else row["path_id"]
        kind_text = QCoreApplication.translate("OrderEditor", "point") if kind == "point" else QCoreApplication.translate("OrderEditor", "path")
        if sent:
            kind_text += " · " + QCoreApplication.translate("OrderEditor", "key") + f" {task_key}"
        it = QTreeWidgetItem([str(seq), kind_text, str(rid), "; ".join(self.describe(a) for a in acts)])
        it.setData(0, ROLE_ROW, (kind, seq, sent))
        if acts:
            it.setToolTip(3, "\n".join(self.describe(a) for a in acts))
        self.addTopLevelItem(it)

    def _items(self) -> list[QTreeWidgetItem]:
        return [self.topLevelItem(i) for i in range(self.topLevelItemCount())]

    def mark_passed(self, passed: Callable[[int], bool]) -> None:
        """Grey out the sent rows whose sequence number `passed(seq)` says the vehicle passed."""
        for it in self._items():
            _kind, seq, sent = it.data(0, ROLE_ROW)
            gone = bool(sent and passed(seq))
            for c in range(it.columnCount()):
                it.setForeground(c, QBrush(PASSED) if gone else QBrush())
            it.setData(1, Qt.ItemDataRole.AccessibleDescriptionRole, "passed" if gone else "")

    def passed_sequences(self) -> list[int]:
        """Sequence numbers of the rows shown as passed (greyed out)."""
        return [it.data(0, ROLE_ROW)[1] for it in self._items()
                if it.data(1, Qt.ItemDataRole.AccessibleDescriptionRole) == "passed"]

    def current_row(self) -> RowData | None:
        it = self.currentItem()
        return None if it is None else it.data(0, ROLE_ROW)

    def select_row(self, kind: str, sequence: int) -> None:
        for it in self._items():
            if it.data(0, ROLE_ROW)[:2] == (kind, sequence):
                self.setCurrentItem(it)
