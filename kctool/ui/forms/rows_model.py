"""The item model behind a table editor's row list: one row per element, a column per field."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QAbstractTableModel, QModelIndex, QPersistentModelIndex, Qt
from PySide6.QtGui import QBrush, QColor

from kctool.protocol.schema import FieldInfo, StructInfo
from kctool.ui import i18n

_ERROR_BG = QBrush(QColor("#ffd6d6"))


def cell_text(f: FieldInfo, v: Any, lang: str) -> str:
    if v is None:
        return ""
    if f.shape == "number":
        if f.meta.choices and isinstance(v, int):
            c = f.meta.choice(v)
            return f"{v}: {c.label(lang)}" if c else str(v)
        if isinstance(v, float):
            return f"{v:.6g}"
        return str(v)
    if f.shape == "bits" and isinstance(v, dict):
        return " ".join(f"{k}={x}" for k, x in v.items())
    if f.shape in ("bytes",) and isinstance(v, (bytes, bytearray)):
        return v.hex(" ")
    if f.shape in ("table", "list") and isinstance(v, list):
        return f"{len(v)} ×"
    if isinstance(v, dict):
        return ", ".join(f"{k}={x}" for k, x in v.items() if not isinstance(x, (dict, list)))
    if isinstance(v, (bytes, bytearray)):
        return v.hex(" ")
    return str(v)


class RowsModel(QAbstractTableModel):
    """Read-only view of a list of element values; editing happens in the detail form."""

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self._items: list[Any] = []
        self._fields: list[FieldInfo] = []
        self._errors: dict[int, str] = {}

    def set_layout(self, element: StructInfo | None) -> None:
        self.beginResetModel()
        self._fields = [f for f in element.fields if f.settable] if element is not None else []
        self.endResetModel()

    def set_items(self, items: list[Any]) -> None:
        self.beginResetModel()
        self._items = items
        self.endResetModel()

    def items(self) -> list[Any]:
        return self._items

    def row_changed(self, row: int) -> None:
        if 0 <= row < len(self._items):
            self.dataChanged.emit(self.index(row, 0), self.index(row, max(0, self.columnCount() - 1)))

    def set_row_errors(self, errors: dict[int, str]) -> None:
        if errors == self._errors:
            return
        rows = set(errors) | set(self._errors)
        self._errors = dict(errors)
        for r in rows:
            self.row_changed(r)

    def relabel(self) -> None:
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, max(0, self.columnCount() - 1))
        if self._items:
            self.dataChanged.emit(self.index(0, 0), self.index(len(self._items) - 1, self.columnCount() - 1))

    def rowCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self._items)

    def columnCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else max(1, len(self._fields))

    def data(self, index: QModelIndex | QPersistentModelIndex, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid():
            return None
        item = self._items[index.row()]
        if role == Qt.ItemDataRole.DisplayRole:
            if not self._fields:
                return cell_text(FieldInfo("value", None, "bytes", "U8[]"), item, i18n.lang()) \
                    if isinstance(item, (bytes, bytearray)) else str(item)
            f = self._fields[index.column()]
            return cell_text(f, item.get(f.name) if isinstance(item, dict) else None, i18n.lang())
        if role == Qt.ItemDataRole.BackgroundRole and index.row() in self._errors:
            return _ERROR_BG
        if role == Qt.ItemDataRole.ToolTipRole and index.row() in self._errors:
            return self._errors[index.row()]
        if role == Qt.ItemDataRole.TextAlignmentRole and self._fields:
            f = self._fields[index.column()]
            if f.shape == "number" and not f.meta.choices:
                return int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        return None

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if role not in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.ToolTipRole):
            return None
        if orientation == Qt.Orientation.Vertical:
            return str(section)
        if not self._fields:
            return "value"
        f = self._fields[section]
        label = f.meta.label(i18n.lang()) or f.name
        if role == Qt.ItemDataRole.ToolTipRole:
            return f"{label} ({f.name}, {f.wire})"
        return f"{label} ({f.meta.unit})" if f.meta.unit else label
