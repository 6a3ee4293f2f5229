"""The command registry as an item model: service groups, each with its commands.

Columns: code ("0x16") and name (current language). The command itself is available from any
index of its row under `COMMAND_ROLE`; `SEARCH_ROLE` holds the text the filter matches.
"""

from __future__ import annotations

from PySide6.QtCore import QModelIndex, QPersistentModelIndex, QSortFilterProxyModel, Qt
from PySide6.QtGui import QBrush, QColor, QFont, QStandardItem, QStandardItemModel

from kctool.protocol import REGISTRY
from kctool.protocol.registry import Command, Effect, ServiceGroup
from kctool.ui import i18n

COMMAND_ROLE = Qt.ItemDataRole.UserRole + 1
SEARCH_ROLE = Qt.ItemDataRole.UserRole + 2
GROUP_ROLE = Qt.ItemDataRole.UserRole + 3

EFFECT_COLOURS = {Effect.READ: "#2e7d32", Effect.WRITE: "#b26a00", Effect.MOTION: "#c62828"}


def search_text(cmd: Command) -> str:
    """Everything a user may type to find `cmd`: "0x16", "16", "16h", key, both names.

    Codes are hex only, as the spec writes them: "17" finds 0x17, not 0x11 (decimal 17)."""
    return " ".join([cmd.hex.lower(), f"{cmd.code:02x}", f"{cmd.code:02x}h", cmd.key,
                     cmd.key.replace("_", " "), cmd.en.lower(), cmd.zh]).lower()


class CommandTreeModel(QStandardItemModel):
    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setColumnCount(2)
        self._group_items: dict[ServiceGroup, QStandardItem] = {}
        self._command_items: dict[int, QStandardItem] = {}
        bold = QFont()
        bold.setBold(True)
        for cmd in REGISTRY:
            group_item = self._group_items.get(cmd.group)
            if group_item is None:
                group_item = QStandardItem()
                group_item.setData(cmd.group, GROUP_ROLE)
                group_item.setFont(bold)
                group_item.setEditable(False)
                filler = QStandardItem()
                filler.setEditable(False)
                self.appendRow([group_item, filler])
                self._group_items[cmd.group] = group_item
            code = QStandardItem(cmd.hex)
            code.setData(cmd, COMMAND_ROLE)
            code.setData(search_text(cmd), SEARCH_ROLE)
            code.setEditable(False)
            code.setForeground(QBrush(QColor(EFFECT_COLOURS[cmd.effect])))
            mono = QFont("monospace")
            mono.setStyleHint(QFont.StyleHint.TypeWriter)
            code.setFont(mono)
            name = QStandardItem()
            name.setData(cmd, COMMAND_ROLE)
            name.setData(search_text(cmd), SEARCH_ROLE)
            name.setEditable(False)
            group_item.appendRow([code, name])
            self._command_items[cmd.code] = code
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *_args) -> None:
        lang = i18n.lang()
        self.setHorizontalHeaderLabels([self.tr("Code"), self.tr("Command")])
        effect_names = {Effect.READ: self.tr("read: safe to repeat"),
                        Effect.WRITE: self.tr("write: changes stored state"),
                        Effect.MOTION: self.tr("motion: can move the vehicle")}
        for group, item in self._group_items.items():
            item.setText(group.label(lang))
            for r in range(item.rowCount()):
                code_item, name_item = item.child(r, 0), item.child(r, 1)
                cmd: Command = code_item.data(COMMAND_ROLE)
                name_item.setText(cmd.name(lang))
                help_text = cmd.help(lang)
                tip = f"<b>{cmd.hex} {cmd.name(lang)}</b><br>{cmd.key} · §{cmd.section} · " \
                      f"{effect_names[cmd.effect]}"
                if help_text:
                    tip += f"<br>{help_text}"
                code_item.setToolTip(tip)
                name_item.setToolTip(tip)

    def index_of(self, command: Command | int) -> QModelIndex:
        code = command if isinstance(command, int) else command.code
        item = self._command_items.get(code)
        return item.index() if item is not None else QModelIndex()


class CommandFilterProxy(QSortFilterProxyModel):
    """Keeps commands whose code, key or names contain every typed word; groups with a match stay."""

    def __init__(self, parent=None) -> None:
        super().__init__(parent)
        self.setRecursiveFilteringEnabled(True)
        self.setAutoAcceptChildRows(True)  # typing a group's name keeps all its commands
        self._words: list[str] = []

    def set_text(self, text: str) -> None:
        words = [w for w in text.lower().replace(",", " ").split() if w]
        if hasattr(self, "beginFilterChange"):  # Qt ≥ 6.10; invalidateRowsFilter() is deprecated there
            self.beginFilterChange()
            self._words = [w[2:] if w.startswith("0x") and len(w) > 2 else w for w in words]
            self.endFilterChange(QSortFilterProxyModel.Direction.Rows)
        else:
            self._words = [w[2:] if w.startswith("0x") and len(w) > 2 else w for w in words]
            self.invalidateRowsFilter()

    def filterAcceptsRow(self, source_row: int, source_parent: QModelIndex | QPersistentModelIndex) -> bool:
        if not self._words:
            return True
        model = self.sourceModel()
        idx = model.index(source_row, 0, source_parent)
        cmd = idx.data(COMMAND_ROLE)
        if cmd is None:
            group: ServiceGroup = idx.data(GROUP_ROLE)
            text = f"{group.zh} {group.en} {group.key}".lower() if group else ""
        else:
            text = idx.data(SEARCH_ROLE) or ""
        return all(w in text for w in self._words)

    def command_at(self, index: QModelIndex) -> Command | None:
        if not index.isValid():
            return None
        return index.siblingAtColumn(0).data(COMMAND_ROLE)
