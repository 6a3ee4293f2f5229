"""The command list dock's widget: a filter line over the grouped command tree."""

from __future__ import annotations

from PySide6.QtCore import QItemSelectionModel, QModelIndex, Qt, Signal
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QLineEdit, QTreeView, QVBoxLayout, QWidget

from kctool.protocol.registry import Command
from kctool.ui import i18n
from kctool.ui.commands.model import CommandFilterProxy, CommandTreeModel


class CommandTree(QWidget):
    """Signals:
        command_selected(object): the `Command` the user selected.
    """

    command_selected = Signal(object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.model = CommandTreeModel(self)
        self.proxy = CommandFilterProxy(self)
        self.proxy.setSourceModel(self.model)

        self.filter_edit = QLineEdit()
        self.filter_edit.setClearButtonEnabled(True)
        self.filter_edit.textChanged.connect(self.on_filter_edit_textChanged)
        self.filter_edit.returnPressed.connect(self.on_filter_edit_returnPressed)

        self.view = QTreeView()
        self.view.setModel(self.proxy)
        self.view.setUniformRowHeights(True)
        self.view.setAllColumnsShowFocus(True)
        self.view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.view.header().setStretchLastSection(True)
        self.view.header().setSectionResizeMode(0, QHeaderView.ResizeMode.ResizeToContents)
        self.view.setIndentation(14)
        self.view.expandAll()
        self.view.selectionModel().currentChanged.connect(self.on_view_currentChanged)
        for r in range(self.proxy.rowCount()):
            self.view.setFirstColumnSpanned(r, QModelIndex(), True)

        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(4)
        lay.addWidget(self.filter_edit)
        lay.addWidget(self.view)
        self.setFocusProxy(self.filter_edit)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *_args) -> None:
        self.filter_edit.setPlaceholderText(self.tr("Filter: code, key or name (e.g. 0x17, 16, status, 导航)"))
        self.view.resizeColumnToContents(0)

    def current_command(self) -> Command | None:
        return self.proxy.command_at(self.view.currentIndex())

    def select_command(self, command: Command | int) -> bool:
        src = self.model.index_of(command)
        idx = self.proxy.mapFromSource(src)
        if not idx.isValid():
            self.filter_edit.clear()
            idx = self.proxy.mapFromSource(src)
        if not idx.isValid():
            return False
        self.view.setCurrentIndex(idx)
        self.view.selectionModel().select(
            idx, QItemSelectionModel.SelectionFlag.ClearAndSelect | QItemSelectionModel.SelectionFlag.Rows)
        self.view.scrollTo(idx)
        return True

    def visible_commands(self) -> list[Command]:
        out = []
        for g in range(self.proxy.rowCount()):
            gi = self.proxy.index(g, 0)
            for r in range(self.proxy.rowCount(gi)):
                cmd = self.proxy.command_at(self.proxy.index(r, 0, gi))
                if cmd is not None:
                    out.append(cmd)
        return out

    def on_filter_edit_textChanged(self, text: str) -> None:
        self.proxy.set_text(text)
        self.view.expandAll()
        for r in range(self.proxy.rowCount()):
            self.view.setFirstColumnSpanned(r, QModelIndex(), True)

    def on_filter_edit_returnPressed(self) -> None:
        cmds = self.visible_commands()
        if cmds:
            self.select_command(cmds[0])
            self.view.setFocus()

    def on_view_currentChanged(self, current: QModelIndex, _previous: QModelIndex) -> None:
        cmd = self.proxy.command_at(current)
        if cmd is not None:
            self.command_selected.emit(cmd)

    def keyPressEvent(self, event) -> None:
        if event.key() == Qt.Key.Key_Down and self.filter_edit.hasFocus():
            self.view.setFocus()
        super().keyPressEvent(event)
