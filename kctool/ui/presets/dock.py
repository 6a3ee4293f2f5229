"""The presets dock: folders (sites) of saved request forms, over `kctool.presets.PresetStore`.

Every action has a dialog-free method (`save_current`, `rename`, `duplicate`, `delete`,
`import_files`, `export_to`, `create_folder`) that tests and the main window call; the buttons
ask for names or files first, then call those.

Task presets (a whole QR/magnetic task or dispatch order, `Preset.task`) are saved with
`save_task` (the task editors' Save as preset… ask through `ask_save_task`) and, when
activated, come out of `task_preset_activated` instead of `preset_activated`; the wiring in
`kctool.ui.presets.tasks` opens them in the Tasks dock.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QModelIndex, Qt, Signal
from PySide6.QtGui import QAction, QStandardItem, QStandardItemModel
from PySide6.QtWidgets import (
    QAbstractItemView, QComboBox, QDialog, QDialogButtonBox, QFileDialog, QFormLayout, QHBoxLayout,
    QInputDialog, QLabel, QLineEdit, QMessageBox, QPlainTextEdit, QStyle, QToolButton, QTreeView,
    QVBoxLayout, QWidget,
)

from kctool.errors import InputFileError
from kctool.presets import Preset, PresetStore
from kctool.protocol import REGISTRY
from kctool.protocol.registry import Command  # noqa: F401 - named in CurrentFn
from kctool.ui import i18n
from kctool.ui.live_text import Msg

PRESET_ROLE = Qt.ItemDataRole.UserRole + 1
FOLDER_ROLE = Qt.ItemDataRole.UserRole + 2
BAD_ROLE = Qt.ItemDataRole.UserRole + 3  # a file the scan could not read (its reason)

CurrentFn = Callable[[], "tuple[Command, dict] | None"]


class SavePresetDialog(QDialog):
    def __init__(self, folders: list[str], folder: str, name: str, note: str = "",
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Save preset"))
        self.name_edit = QLineEdit(name)
        self.folder_combo = QComboBox()
        self.folder_combo.setEditable(True)
        self.folder_combo.addItem("")
        self.folder_combo.addItems(folders)
        self.folder_combo.setCurrentText(folder)
        self.folder_combo.lineEdit().setPlaceholderText(self.tr("(no folder)"))
        self.note_edit = QPlainTextEdit(note)
        self.note_edit.setPlaceholderText(self.tr("What this preset is for, where it was tested …"))
        self.note_edit.setFixedHeight(90)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Save | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form = QFormLayout(self)
        form.addRow(self.tr("Name"), self.name_edit)
        form.addRow(self.tr("Folder (site)"), self.folder_combo)
        form.addRow(self.tr("Note"), self.note_edit)
        form.addRow(buttons)
        self.resize(420, self.sizeHint().height())

    def values(self) -> tuple[str, str, str]:
        return self.name_edit.text().strip(), self.folder_combo.currentText().strip(), self.note_edit.toPlainText()


class PresetsPanel(QWidget):
    """Signals:
        preset_activated(object): load this `Preset` into the form.
        message(str): a line for the status bar.
        append_requested(object): "Append to checklist" (context menu) for this `Preset`.
    """

    preset_activated = Signal(object)
    task_preset_activated = Signal(object)
    message = Signal(object)  # a live_text.Msg: the status bar shows it again in a new language
    append_requested = Signal(object)

    def __init__(self, store: PresetStore, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.store = store
        self._current_fn: CurrentFn = lambda: None
        self.model = QStandardItemModel(self)
        self.view = QTreeView()
        self.view.setModel(self.model)
        self.view.setHeaderHidden(True)
        self.view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.view.doubleClicked.connect(self.on_view_doubleClicked)
        self.view.selectionModel().currentChanged.connect(self.on_view_currentChanged)
        self.append_action = QAction(self)  # the Checklists dock appends a preset step
        self.append_action.triggered.connect(self.on_append_action_triggered)
        self.view.setContextMenuPolicy(Qt.ContextMenuPolicy.ActionsContextMenu)
        self.view.addAction(self.append_action)

        st = self.style()
        self.save_button = self._tool(self.on_save_button_clicked, st.standardIcon(QStyle.StandardPixmap.SP_DialogSaveButton))
        self.load_button = self._tool(self.on_load_button_clicked, st.standardIcon(QStyle.StandardPixmap.SP_DialogOpenButton))
        self.rename_button = self._tool(self.on_rename_button_clicked)
        self.duplicate_button = self._tool(self.on_duplicate_button_clicked)
        self.delete_button = self._tool(self.on_delete_button_clicked, st.standardIcon(QStyle.StandardPixmap.SP_TrashIcon))
        self.folder_button = self._tool(self.on_folder_button_clicked, st.standardIcon(QStyle.StandardPixmap.SP_FileDialogNewFolder))
        self.import_button = self._tool(self.on_import_button_clicked)
        self.export_button = self._tool(self.on_export_button_clicked)
        row1 = QHBoxLayout()
        row1.setSpacing(2)
        for b in (self.save_button, self.load_button, self.folder_button, self.delete_button):
            row1.addWidget(b)
        row1.addStretch(1)
        row2 = QHBoxLayout()
        row2.setSpacing(2)
        for b in (self.rename_button, self.duplicate_button, self.import_button, self.export_button):
            row2.addWidget(b)
        row2.addStretch(1)
        self.info = QLabel()
        self.info.setObjectName("dimLabel")
        self.info.setWordWrap(True)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(4)
        lay.addLayout(row1)
        lay.addLayout(row2)
        lay.addWidget(self.view, 1)
        lay.addWidget(self.info)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self.refresh()

    def _tool(self, slot, icon=None) -> QToolButton:
        b = QToolButton()
        b.setAutoRaise(True)
        if icon is not None:
            b.setIcon(icon)
            b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        b.clicked.connect(slot)
        return b

    def retranslate(self, *_args) -> None:
        self.save_button.setText(self.tr("Save…"))
        self.save_button.setToolTip(self.tr("Save the current form as a preset (Ctrl+S)"))
        self.load_button.setText(self.tr("Load"))
        self.load_button.setToolTip(self.tr("Fill the form from the selected preset (double-click)"))
        self.rename_button.setText(self.tr("Rename…"))
        self.duplicate_button.setText(self.tr("Duplicate"))
        self.delete_button.setText(self.tr("Delete"))
        self.folder_button.setText(self.tr("Folder…"))
        self.folder_button.setToolTip(self.tr("New folder (one per site)"))
        self.import_button.setText(self.tr("Import…"))
        self.export_button.setText(self.tr("Export…"))
        self.append_action.setText(self.tr("Append to checklist"))
        self.refresh()

    def set_current_provider(self, fn: CurrentFn) -> None:
        """`fn()` gives the form's (command, body) to save, or None when there is nothing."""
        self._current_fn = fn

    # model ------------------------------------------------------------------------------------

    def refresh(self, select: Preset | None = None) -> None:
        lang = i18n.lang()
        presets, problems = self.store.scan()
        self.model.clear()
        folder_icon = self.style().standardIcon(QStyle.StandardPixmap.SP_DirIcon)
        file_icon = self.style().standardIcon(QStyle.StandardPixmap.SP_FileIcon)
        folders: dict[str, QStandardItem] = {}
        for name in self.store.folders():
            it = QStandardItem(folder_icon, name)
            it.setData(name, FOLDER_ROLE)
            self.model.appendRow(it)
            folders[name] = it
        target = None
        for p in presets:
            cmd = REGISTRY.get(p.command_code) if p.command_code >= 0 else None
            label = f"{p.name}  ·  0x{p.command_code:02X}" if p.command_code >= 0 else p.name
            if p.task is not None:
                label += "  ·  " + self.tr("task")
            it = QStandardItem(file_icon, label)
            it.setData(p, PRESET_ROLE)
            tip = [f"<b>{p.name}</b>", f"0x{p.command_code:02X} {cmd.name(lang) if cmd else p.command_key}"]
            if p.note:
                tip.append(p.note.replace("<", "&lt;"))
            if p.modified:
                tip.append(self.tr("modified {when}").format(when=p.modified))
            it.setToolTip("<br>".join(tip))
            (folders[p.folder] if p.folder in folders else self.model.invisibleRootItem()).appendRow(it)
            if select is not None and p.folder == select.folder and p.name == select.name:
                target = it
        if problems:  # every bad file, with its reason, in a group of its own (skipped, never loaded)
            warn_icon = self.style().standardIcon(QStyle.StandardPixmap.SP_MessageBoxWarning)
            bad = QStandardItem(warn_icon, self.tr("{n} file(s) could not be read").format(n=len(problems)))
            bad.setData("unreadable", BAD_ROLE)
            bad.setSelectable(False)
            for problem in problems:
                child = QStandardItem(str(problem))
                child.setToolTip(str(problem))
                child.setData(str(problem), BAD_ROLE)
                child.setSelectable(False)
                bad.appendRow(child)
            self.model.appendRow(bad)
        self.view.expandAll()
        if target is not None:
            self.view.setCurrentIndex(target.index())
        if problems:
            self.info.setText(self.tr("{n} file(s) could not be read: {first}").format(
                n=len(problems), first=problems[0]))
            self.info.setToolTip("<br>".join(str(p).replace("<", "&lt;") for p in problems[:50]))
            self.info.show()
        else:
            self.info.hide()
        self._update_buttons()

    def selected_preset(self) -> Preset | None:
        return self.view.currentIndex().data(PRESET_ROLE)

    def selected_folder(self) -> str:
        idx = self.view.currentIndex()
        if not idx.isValid():
            return ""
        p = idx.data(PRESET_ROLE)
        if p is not None:
            return p.folder
        return idx.data(FOLDER_ROLE) or ""

    def select(self, preset: Preset) -> None:
        self.refresh(select=preset)

    def _update_buttons(self) -> None:
        has = self.selected_preset() is not None
        for b in (self.load_button, self.rename_button, self.duplicate_button, self.export_button):
            b.setEnabled(has)
        self.delete_button.setEnabled(self.view.currentIndex().isValid())

    # dialog-free actions ----------------------------------------------------------------------

    def save_current(self, name: str, folder: str = "", note: str = "", *, overwrite: bool = False) -> Preset:
        cur = self._current_fn()
        if cur is None:
            raise InputFileError("no command selected: nothing to save")
        command, body = cur
        if folder and folder not in self.store.folders():
            self.store.create_folder(folder)
        preset = self.store.create(folder, name, command, body, note, overwrite=overwrite)
        self.refresh(select=preset)
        self.message.emit(Msg("PresetsPanel", QT_TRANSLATE_NOOP("PresetsPanel", "Saved preset “{name}”"), name=preset.name))
        return preset

    def save_task(self, name: str, task: dict, folder: str = "", note: str = "", *,
                  overwrite: bool = False) -> Preset:
        """Save a task (its JSON dict, with kind) as a preset."""
        if folder and folder not in self.store.folders():
            self.store.create_folder(folder)
        preset = self.store.create_task(folder, name, task, note, overwrite=overwrite)
        self.refresh(select=preset)
        self.message.emit(Msg("PresetsPanel", QT_TRANSLATE_NOOP("PresetsPanel", "Saved task preset “{name}”"),
                              name=preset.name))
        return preset

    def ask_save_task(self, task: dict, default_name: str, parent: QWidget | None = None) -> Preset | None:
        """The Save preset dialog for a task; None when cancelled or refused (a box says why)."""
        dlg = SavePresetDialog(self.store.folders(), self.selected_folder(), default_name, "", parent or self)
        if dlg.exec() != QDialog.DialogCode.Accepted:
            return None
        name, folder, note = dlg.values()
        if not name:
            return None
        overwrite = False
        if self.store.exists(folder, name):
            answer = QMessageBox.question(parent or self, self.tr("Save preset"),
                                          self.tr("A preset named “{name}” exists. Replace it?").format(name=name))
            if answer != QMessageBox.StandardButton.Yes:
                return None
            overwrite = True
        try:
            return self.save_task(name, task, folder, note, overwrite=overwrite)
        except (InputFileError, OSError) as exc:
            self._fail(exc)
            return None

    def activate(self, preset: Preset) -> None:
        """Load `preset`: a command preset into the form, a task preset into the Tasks dock."""
        (self.task_preset_activated if preset.task is not None else self.preset_activated).emit(preset)

    def rename(self, preset: Preset, new_name: str) -> Preset:
        p = self.store.rename(preset, new_name)
        self.refresh(select=p)
        return p

    def duplicate(self, preset: Preset) -> Preset:
        p = self.store.duplicate(preset)
        self.refresh(select=p)
        return p

    def delete(self, preset: Preset) -> None:
        self.store.delete(preset)
        self.refresh()

    def create_folder(self, name: str) -> str:
        n = self.store.create_folder(name)
        self.refresh()
        return n

    def import_files(self, paths: list[str | Path], folder: str = "") -> list[Preset]:
        out = [self.store.import_file(p, folder) for p in paths]
        self.refresh(select=out[-1] if out else None)
        return out

    def export_to(self, preset: Preset, dest: str | Path) -> Path:
        return self.store.export(preset, dest)

    # slots ------------------------------------------------------------------------------------

    def _fail(self, exc: Exception) -> None:
        QMessageBox.warning(self, self.tr("Presets"), str(exc))

    def on_view_currentChanged(self, *_args) -> None:
        self._update_buttons()

    def on_append_action_triggered(self) -> None:
        preset = self.selected_preset()
        if preset is not None:
            self.append_requested.emit(preset)

    def on_view_doubleClicked(self, index: QModelIndex) -> None:
        p = index.data(PRESET_ROLE)
        if p is not None:
            self.activate(p)

    def on_load_button_clicked(self) -> None:
        p = self.selected_preset()
        if p is not None:
            self.activate(p)

    def on_save_button_clicked(self) -> None:
        cur = self._current_fn()
        if cur is None:
            return
        command, _ = cur
        sel = self.selected_preset()
        default_name = sel.name if sel is not None and sel.command_code == command.code else \
            f"{command.hex} {command.name(i18n.lang())}"
        dlg = SavePresetDialog(self.store.folders(), self.selected_folder(), default_name,
                               sel.note if sel is not None and sel.name == default_name else "", self)
        if dlg.exec() != QDialog.DialogCode.Accepted:
            return
        name, folder, note = dlg.values()
        if not name:
            return
        overwrite = False
        if self.store.exists(folder, name):
            answer = QMessageBox.question(self, self.tr("Save preset"),
                                          self.tr("A preset named “{name}” exists. Replace it?").format(name=name))
            if answer != QMessageBox.StandardButton.Yes:
                return
            overwrite = True
        try:
            self.save_current(name, folder, note, overwrite=overwrite)
        except (InputFileError, OSError) as exc:
            self._fail(exc)

    def on_rename_button_clicked(self) -> None:
        p = self.selected_preset()
        if p is None:
            return
        name, ok = QInputDialog.getText(self, self.tr("Rename preset"), self.tr("New name"), text=p.name)
        if ok and name.strip() and name.strip() != p.name:
            try:
                self.rename(p, name)
            except (InputFileError, OSError) as exc:
                self._fail(exc)

    def on_duplicate_button_clicked(self) -> None:
        p = self.selected_preset()
        if p is not None:
            try:
                self.duplicate(p)
            except (InputFileError, OSError) as exc:
                self._fail(exc)

    def on_delete_button_clicked(self) -> None:
        p = self.selected_preset()
        try:
            if p is not None:
                if QMessageBox.question(self, self.tr("Delete preset"),
                                        self.tr("Delete the preset “{name}”?").format(name=p.name)) \
                        == QMessageBox.StandardButton.Yes:
                    self.delete(p)
            else:
                folder = self.selected_folder()
                if folder and QMessageBox.question(
                        self, self.tr("Delete folder"),
                        self.tr("Delete the empty folder “{name}”?").format(name=folder)) \
                        == QMessageBox.StandardButton.Yes:
                    self.store.delete_folder(folder)
                    self.refresh()
        except (InputFileError, OSError) as exc:
            self._fail(exc)

    def on_folder_button_clicked(self) -> None:
        name, ok = QInputDialog.getText(self, self.tr("New folder"), self.tr("Folder (site) name"))
        if ok and name.strip():
            try:
                self.create_folder(name.strip())
            except (InputFileError, OSError) as exc:
                self._fail(exc)

    def on_import_button_clicked(self) -> None:
        paths, _ = QFileDialog.getOpenFileNames(self, self.tr("Import presets"), "",
                                                self.tr("kctool presets (*.json)"))
        if paths:
            try:
                self.import_files(paths, self.selected_folder())
            except (InputFileError, OSError) as exc:
                self._fail(exc)

    def on_export_button_clicked(self) -> None:
        p = self.selected_preset()
        if p is None:
            return
        dest, _ = QFileDialog.getSaveFileName(self, self.tr("Export preset"), p.name + ".json",
                                              self.tr("kctool presets (*.json)"))
        if dest:
            try:
                self.export_to(p, dest)
                self.message.emit(Msg("PresetsPanel", QT_TRANSLATE_NOOP("PresetsPanel", "Exported to {path}"), path=dest))
            except (InputFileError, OSError) as exc:
                self._fail(exc)
