"""One editable segment list: the generated form for ONE segment, 存入任务段参数 / Store segment,
and the list below it (a table, a column per segment field) with Update, Delete, Up, Down,
Duplicate and CSV import/export. The QR editor has one, the magnetic editor two (landmarks and
tagmarks).

The `SegmentList` (kctool.tasks) is the model; the table only shows it, refreshed from the
list's change listener. Selecting a row loads it into the form; Update writes the form back.

Signals:
    changed(): the list changed (any edit, import, replace).
    row_selected(int): a row became current (-1: none).
    problem(object, object): a title and a message for the user (a value the codec refuses, a bad
        file), each a str or a Msg/Text record; the task editor shows them.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QItemSelectionModel, Qt, Signal
from PySide6.QtWidgets import (
    QAbstractItemView, QFileDialog, QFrame, QGroupBox, QHBoxLayout, QHeaderView, QPushButton, QScrollArea,
    QSizePolicy, QSplitter, QTableView, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.tasks import SegmentList, TaskFileError, read_segments_csv, write_segments_csv
from kctool.ui.forms.form import FormContext, StructForm
from kctool.ui.forms.rows_model import RowsModel
from kctool.ui.live_text import render, text_of
from kctool.ui.tasks.texts import tr


class SegmentRowsModel(RowsModel):
    """Rows numbered from 1, as `check_task` and the vendor tool count segments."""

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole):
        if orientation == Qt.Orientation.Vertical and role == Qt.ItemDataRole.DisplayRole:
            return str(section + 1)
        return super().headerData(section, orientation, role)


class SegmentListEditor(QGroupBox):
    changed = Signal()
    row_selected = Signal(int)
    problem = Signal(object, object)  # (title, text): str, or Msg/Text records

    def __init__(self, segments: SegmentList, title: str = "Segments", parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._title = title
        self.segments = segments
        self._unlisten = None
        self._ctx = FormContext(self)
        self.form: StructForm | None = None
        # the form (one segment) on the left, the list on the right: a bottom dock is wide, not tall
        lay = QHBoxLayout(self)
        left = QVBoxLayout()
        # the fields scroll on their own where a segment has many (0xF6/0xF7 actions): Store
        # segment stays on screen below them at 1280×720
        self.form_scroll = QScrollArea()
        self.form_scroll.setObjectName("segment_form_scroll")
        self.form_scroll.setFrameShape(QFrame.Shape.NoFrame)
        self.form_scroll.setWidgetResizable(True)
        self.form_scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.form_scroll.setMinimumHeight(96)
        holder = QWidget()
        self._form_box = QVBoxLayout(holder)
        self._form_box.setContentsMargins(0, 0, 0, 0)
        self._form_box.addStretch(1)
        self.form_scroll.setWidget(holder)
        left.addWidget(self.form_scroll, 1)
        self.store_button = QPushButton()
        self.store_button.setObjectName("store_segment")
        self.store_button.clicked.connect(self.on_store_clicked)
        left.addWidget(self.store_button)
        lay.addLayout(left)
        right = QVBoxLayout()
        row = QHBoxLayout()
        self.update_button = self._button(row, self.on_update_clicked)
        self.delete_button = self._button(row, self.on_delete_clicked)
        self.up_button = self._button(row, self.on_up_clicked)
        self.down_button = self._button(row, self.on_down_clicked)
        row.addStretch(1)
        files = QHBoxLayout()  # a second row: the row buttons stay on screen in a narrow pane
        self.duplicate_button = self._button(files, self.on_duplicate_clicked)
        self.import_button = self._button(files, self.on_import_clicked)
        self.export_button = self._button(files, self.on_export_clicked)
        files.addStretch(1)
        right.addLayout(row)
        right.addLayout(files)
        self.model = SegmentRowsModel(self)
        self.view = QTableView()
        self.view.setModel(self.model)
        self.view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.view.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        # rows as tall as a line of text (the style's default is half as tall again), and the
        # table never shorter than `MIN_ROWS` of them: at 1280×720 the list is what is edited
        rows = self.view.verticalHeader()
        rows.setDefaultSectionSize(self.view.fontMetrics().height() + 8)
        rows.setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        self.view.setMinimumHeight(self.table_height(self.MIN_ROWS))
        self.view.selectionModel().currentRowChanged.connect(self.on_view_currentRowChanged)
        # a mouse click moves the current row *before* it selects it: the buttons follow both
        self.view.selectionModel().selectionChanged.connect(self.on_view_selectionChanged)
        # the table, and below it what the editor attaches (the packet view), the user sets the split
        self.table_area = QSplitter(Qt.Orientation.Vertical)
        self.table_area.setChildrenCollapsible(False)
        self.table_area.addWidget(self.view)
        right.addWidget(self.table_area, 1)
        lay.addLayout(right, 1)
        self.set_segments(segments)
        self.retranslate()

    # rows of the table always visible
    MIN_ROWS = 5

    def table_height(self, rows: int) -> int:
        """Pixels the table needs to show `rows` rows whole (header, frame, sideways scroll bar)."""
        v = self.view
        return (v.horizontalHeader().sizeHint().height() + rows * v.verticalHeader().defaultSectionSize()
                + v.horizontalScrollBar().sizeHint().height() + 2 * v.frameWidth())

    def visible_rows(self) -> int:
        """Whole rows the table's viewport shows now."""
        return self.view.viewport().height() // self.view.verticalHeader().defaultSectionSize()

    def attach_below_table(self, widget: QWidget) -> None:
        """Show `widget` under the table (the task editor's packet view)."""
        # the split follows the stretch and the widget's minimum, not its wish for ten rows
        widget.setSizePolicy(widget.sizePolicy().horizontalPolicy(), QSizePolicy.Policy.Preferred)
        self.table_area.addWidget(widget)
        self.table_area.setStretchFactor(0, 3)  # room to spare goes to the rows first
        self.table_area.setStretchFactor(1, 2)

    def _button(self, row: QHBoxLayout, slot) -> QPushButton:
        b = QPushButton()
        b.clicked.connect(slot)
        row.addWidget(b)
        return b

    # the group box names its list (False where a tab names it: the magnetic editor's)
    show_title = True

    def retranslate(self, *_args) -> None:
        self.setTitle(tr(self._title) if self.show_title else "")
        for b, text in ((self.store_button, "Store segment (存入任务段参数)"), (self.update_button, "Update"),
                        (self.delete_button, "Delete"), (self.up_button, "Up"), (self.down_button, "Down"),
                        (self.duplicate_button, "Duplicate"), (self.import_button, "Import CSV…"),
                        (self.export_button, "Export CSV…")):
            b.setText(tr(text))
        self.model.relabel()
        if self.form is not None:  # field labels come from the registry in the current language
            value = self.form_value()
            self._build_form()
            self.set_form_value(value)

    # the list -------------------------------------------------------------------------------
    def set_segments(self, segments: SegmentList) -> None:
        """Show (and edit) another list, e.g. after a file was loaded or the kind changed."""
        if self._unlisten is not None:
            self._unlisten()
        rebuild = self.form is None or segments.layout is not self.segments.layout
        self.segments = segments
        self._unlisten = segments.listen(self.on_segments_changed)
        self.model.set_layout(segments.spec.tag_schema if segments.tags else segments.spec.segment_schema)
        if rebuild:
            self._build_form()
        self.refresh()
        self.changed.emit()

    def _build_form(self) -> None:
        if self.form is not None:
            self._form_box.removeWidget(self.form)
            self.form.setParent(None)
            self.form.deleteLater()
        info = self.segments.spec.tag_schema if self.segments.tags else self.segments.spec.segment_schema
        self.form = StructForm(info, lambda: "", lambda: None, self._ctx)
        self.form.set_value(self.segments.new())
        self._form_box.insertWidget(0, self.form)
        # as wide as the fields need, and the scroll bar beside them when they do scroll
        self.form_scroll.setMinimumWidth(self.form.minimumSizeHint().width()
                                         + self.form_scroll.verticalScrollBar().sizeHint().width())

    def refresh(self) -> None:
        self.model.set_items(self.segments.to_list())
        self._update_buttons()

    def on_segments_changed(self, _change) -> None:
        row = self.current_row()
        self.refresh()
        if 0 <= row < len(self.segments):
            self.view.selectionModel().blockSignals(True)
            self.view.selectRow(row)
            self.view.selectionModel().blockSignals(False)
        self.changed.emit()

    def set_row_errors(self, errors: dict[int, str]) -> None:
        self.model.set_row_errors(errors)

    def current_row(self) -> int:
        idx = self.view.selectionModel().currentIndex()
        return idx.row() if idx.isValid() and self.view.selectionModel().isRowSelected(idx.row()) else -1

    def select_row(self, row: int) -> None:
        """Make `row` current (and load it into the form); -1 clears the selection."""
        if not 0 <= row < len(self.segments):
            self.view.clearSelection()
            return
        self.view.selectionModel().setCurrentIndex(
            self.model.index(row, 0),
            QItemSelectionModel.SelectionFlag.ClearAndSelect | QItemSelectionModel.SelectionFlag.Rows)
        self.view.scrollTo(self.model.index(row, 0))

    def on_view_currentRowChanged(self, current, _previous) -> None:
        row = current.row() if current.isValid() else -1
        if 0 <= row < len(self.segments):
            self.set_form_value(self.segments[row])
        self._update_buttons()
        self.row_selected.emit(row)

    def on_view_selectionChanged(self, *_args) -> None:
        self._update_buttons()

    def _update_buttons(self) -> None:
        row = self.current_row()
        has = row >= 0
        self.update_button.setEnabled(has)
        self.delete_button.setEnabled(has)
        self.duplicate_button.setEnabled(has)
        self.up_button.setEnabled(row > 0)
        self.down_button.setEnabled(has and row < len(self.segments) - 1)
        self.export_button.setEnabled(len(self.segments) > 0)

    # the form -------------------------------------------------------------------------------
    def form_value(self) -> dict:
        return self.form.get_value() if self.form is not None else {}

    def set_form_value(self, value: dict) -> None:
        if self.form is not None:
            self.form.set_value({**self.segments.new(), **value})

    def _form_segment(self) -> dict | None:
        """The form's segment, or None (and a problem shown) if an editor holds no value."""
        for ed in self.form.leaf_editors():
            msg = ed.local_error()
            if msg:
                self.problem.emit(tr("Store segment"), f"{ed.kc_path()}: {msg}")
                return None
        return self.form_value()

    def _edit(self, action) -> bool:
        try:
            action()
        except KctoolError as e:  # TaskError: the codec refuses a value (field named)
            if getattr(e, "field", None) and self.form is not None:
                ed = self.form.editors.get(str(e.field).split(".")[0].split("[")[0])
                if ed is not None and hasattr(ed, "set_invalid"):
                    ed.set_invalid(render(text_of(e)))
            self.problem.emit(self.title(), text_of(e))
            return False
        for ed in self.form.leaf_editors():
            ed.set_invalid(None)
        return True

    # buttons --------------------------------------------------------------------------------
    def store(self) -> int | None:
        """存入任务段参数: append the form's segment; returns its index (None if refused)."""
        seg = self._form_segment()
        if seg is None:
            return None
        out: list[int] = []
        if self._edit(lambda: out.append(self.segments.store(seg))):
            self.select_row(out[0])
            return out[0]
        return None

    def update_selected(self) -> bool:
        row, seg = self.current_row(), self._form_segment()
        if row < 0 or seg is None:
            return False
        return self._edit(lambda: self.segments.update(row, seg))

    def delete_selected(self) -> None:
        row = self.current_row()
        if row >= 0:
            self.segments.delete(row)
            self.select_row(min(row, len(self.segments) - 1))

    def move_up(self) -> None:
        row = self.current_row()
        if row > 0:
            self.select_row(self.segments.move_up(row))

    def move_down(self) -> None:
        row = self.current_row()
        if row >= 0:
            self.select_row(self.segments.move_down(row))

    def duplicate_selected(self) -> None:
        row = self.current_row()
        if row >= 0:
            self.select_row(self.segments.duplicate(row))

    def on_store_clicked(self) -> None:
        self.store()

    def on_update_clicked(self) -> None:
        self.update_selected()

    def on_delete_clicked(self) -> None:
        self.delete_selected()

    def on_up_clicked(self) -> None:
        self.move_up()

    def on_down_clicked(self) -> None:
        self.move_down()

    def on_duplicate_clicked(self) -> None:
        self.duplicate_selected()

    # CSV ------------------------------------------------------------------------------------
    def import_csv(self, path: str | Path) -> bool:
        """Replace the list by a CSV file's rows; a bad file changes nothing and is reported
        with its line numbers (`problem`)."""
        try:
            rows = read_segments_csv(self.segments.kind, path, tags=self.segments.tags)
            self.segments.replace_all(rows)
        except TaskFileError as e:
            self.problem.emit(tr("Import CSV…"), e.report_text())
            return False
        except (KctoolError, OSError) as e:
            self.problem.emit(tr("Import CSV…"), f"{path}: {e}")
            return False
        return True

    def export_csv(self, path: str | Path) -> bool:
        try:
            write_segments_csv(self.segments.kind, self.segments.to_list(), path, tags=self.segments.tags)
        except (KctoolError, OSError) as e:
            self.problem.emit(tr("Export CSV…"), f"{path}: {e}")
            return False
        return True

    def on_import_clicked(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, tr("Import CSV…"), "", "CSV (*.csv);;* (*)")
        if path:
            self.import_csv(path)

    def on_export_clicked(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, tr("Export CSV…"), "", "CSV (*.csv)")
        if path:
            self.export_csv(path)
