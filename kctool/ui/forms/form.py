"""Request forms generated from the schema (`kctool.protocol.schema`), nothing typed per command.

Structure, for one command::

    CommandForm                      the root: builds, holds the context, tracks focus
      StructForm (request layout)    a QFormLayout row per settable field
        leaf editors                 editors.py (numbers, enums, text, bytes, lists, bits)
        StructBox                    a nested struct (group box around a StructForm)
        VariantBox                   a layout chosen by a key field; re-laid when the key changes
        TableEditor                  rows of a table: list + add/duplicate/remove/move, and a
                                     detail StructForm for the selected row (master/detail;
                                     nests: 0xAE points → actions → parameters)

Counts, sizes and reserved bytes are never inputs; a table shows its derived count.

Paths are the codec's (``segments[2].speed``): editors compute theirs on demand, because the
detail form of a table is reused for whichever row is selected. `CommandForm.set_error(path,
message)` marks the editor at a path (and the table rows leading to it); `select_path` selects
rows and focuses the editor, for the hex view's byte → field link.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterator
from typing import Any

from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import (
    QAbstractItemView, QApplication, QFormLayout, QGroupBox, QHBoxLayout, QHeaderView, QLabel, QSizePolicy,
    QTableView, QToolButton, QVBoxLayout, QWidget,
)

from kctool.protocol.fieldpath import parse_path
from kctool.protocol.registry import Command
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case, schema_of
from kctool.ui import i18n
from kctool.ui.fitting_label import FittingLabel
from kctool.ui.forms import editors as E
from kctool.ui.forms.numbers import invalid_values
from kctool.ui.forms.required import missing_required
from kctool.ui.forms.rows_model import RowsModel
from kctool.protocol.defaults import carry_over, default_body, element_default, field_default

LEAF_SHAPES = ("number", "text", "bytes", "list", "bits")
ScopeFn = Callable[[], "tuple | None"]
PathFn = Callable[[], str]


class FormContext(QObject):
    """Shared by every part of one form.

    Signals:
        field_selected(str): a field or table row got the user's attention (path).
        relaid(): widgets were rebuilt or rebound (variant case, row selection); marks and
            tooltips must be applied again.
    """

    field_selected = Signal(str)
    relaid = Signal()


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def field_tooltip(f: FieldInfo, path: str, span=None, meta=None) -> str:
    lang = i18n.lang()
    m = meta or f.meta
    lines = [f"<b>{_esc(m.label(lang) or f.name)}</b> &nbsp;<code>{_esc(path)}</code>"]
    where = f.wire
    if span is not None:
        where += f" · @0x{span.offset:04X}, {span.size} B"
    elif f.offset is not None:
        where += f" · +{f.offset}"
    r = f.value_range() if f.shape == "number" else None
    if r is not None:
        lo, hi = r
        where += f" · {lo:g}..{hi:g}" + (f" {m.unit}" if m.unit else "")
    elif m.unit:
        where += f" · {m.unit}"
    lines.append(where)
    help_text = m.help(lang) or m.help("en")
    if help_text:
        lines.append(_esc(help_text))
    if m.later_edition:
        lines.append("<i>" + _esc(QApplication.translate("CommandForm",
                                                         "Added by a later edition of the protocol")) + "</i>")
    return "<br>".join(lines)


def _count_limits(info: StructInfo, table: FieldInfo) -> tuple[int, int | None]:
    lo, hi = 0, table.capacity
    for f in info.fields:
        if f.shape == "count" and f.count_ref == table.name and f.meta.range is not None:
            lo = int(f.meta.range[0])
            hi = int(f.meta.range[1]) if hi is None else min(hi, int(f.meta.range[1]))
    return lo, hi


def _count_name(info: StructInfo, table: FieldInfo) -> str | None:
    return next((f.name for f in info.fields if f.shape == "count" and f.count_ref == table.name), None)


class StructForm(QWidget):
    """The settable fields of one struct.

    Signals:
        changed(): a value changed (after variant cases were brought up to date).
    """

    changed = Signal()

    def __init__(self, info: StructInfo, prefix_fn: PathFn, parent_scope_fn: ScopeFn, ctx: FormContext,
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.info = info
        self._prefix = prefix_fn
        self._parent_scope = parent_scope_fn
        self.ctx = ctx
        self.editors: dict[str, QWidget] = {}
        self.labels: dict[str, QLabel] = {}
        self._loading = False
        lay = QFormLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
        lay.setLabelAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter)
        lay.setHorizontalSpacing(12)
        lay.setVerticalSpacing(6)
        lang = i18n.lang()
        for f in info.fields:
            if not f.settable:
                continue
            path_fn = (lambda n=f.name: self._prefix() + n)
            if f.shape in LEAF_SHAPES:
                ed = E.make_editor(f, path_fn)
                label = QLabel(f.meta.label(lang) or f.name)
                label.setToolTip(f"{f.name} · {f.wire}")
                label.setBuddy(ed)
                self.labels[f.name] = label
                ed.set_base_tooltip(field_tooltip(f, path_fn()))
                lay.addRow(label, ed)
            elif f.shape == "struct":
                ed = StructBox(f, path_fn, self.scope, ctx)
                lay.addRow(ed)
            elif f.shape == "variant":
                ed = VariantBox(f, path_fn, self.scope, ctx)
                lay.addRow(ed)
            elif f.shape == "table":
                lo, hi = _count_limits(info, f)
                ed = TableEditor(f, path_fn, self.scope, ctx, limits=(lo, hi), count_name=_count_name(info, f))
                lay.addRow(ed)
            else:  # pragma: no cover - schema shapes are closed
                continue
            ed.changed.connect(self.on_child_changed)
            self.editors[f.name] = ed

    # values -----------------------------------------------------------------------------------

    def scope(self) -> tuple:
        return (self.get_value(), self._parent_scope())

    def get_value(self) -> dict:
        return {name: ed.get_value() for name, ed in self.editors.items()}

    def set_value(self, value: Any) -> None:
        value = value if isinstance(value, dict) else {}
        self._loading = True
        try:
            for f in self.info.fields:
                ed = self.editors.get(f.name)
                if ed is None:
                    continue
                if isinstance(ed, (VariantBox, TableEditor)):
                    ed.sync_case(carry=False)
                v = value.get(f.name)
                ed.set_value(copy.deepcopy(v) if v is not None else field_default(f))
        finally:
            self._loading = False

    def on_child_changed(self) -> None:
        if self._loading:
            return
        self.sync_cases()
        self.changed.emit()

    def sync_cases(self) -> None:
        for ed in self.editors.values():
            if isinstance(ed, (VariantBox, TableEditor)):
                ed.sync_case()

    # paths ------------------------------------------------------------------------------------

    def leaf_editors(self) -> Iterator[QWidget]:
        for ed in self.editors.values():
            if isinstance(ed, (StructBox, VariantBox, TableEditor)):
                yield from ed.leaf_editors()
            else:
                yield ed

    def locate(self, parts: list, select: bool) -> QWidget | None:
        """The widget at `parts` (from `parse_path`); with `select`, table rows on the way are
        selected so the widget is on screen."""
        if not parts or not isinstance(parts[0], str):
            return None
        ed = self.editors.get(parts[0])
        if ed is None:
            return None
        rest = parts[1:]
        if not rest:
            return ed
        if isinstance(ed, E.BitsEditor):
            return ed.bit_widget(rest[0]) if isinstance(rest[0], str) else ed
        if isinstance(ed, (StructBox, VariantBox, TableEditor)):
            return ed.locate(rest, select)
        return ed  # a list item: the list's editor

    def mark(self, parts: list, message: str) -> bool:
        if not parts or not isinstance(parts[0], str):
            return False
        ed = self.editors.get(parts[0])
        if ed is None:
            return False
        rest = parts[1:]
        if isinstance(ed, (StructBox, VariantBox, TableEditor)):
            return ed.mark(rest, message)
        ed.set_invalid(message)
        return True

    def clear_marks(self) -> None:
        for ed in self.editors.values():
            if isinstance(ed, (StructBox, VariantBox, TableEditor)):
                ed.clear_marks()
            else:
                ed.set_invalid(None)

    def update_tooltips(self, spans: dict) -> None:
        for f in self.info.fields:
            ed = self.editors.get(f.name)
            if ed is None:
                continue
            if isinstance(ed, (StructBox, VariantBox, TableEditor)):
                ed.update_tooltips(spans)
            else:
                path = ed.kc_path()
                ed.set_base_tooltip(field_tooltip(f, path, spans.get("body." + path)))


class StructBox(QGroupBox):
    """A nested struct field."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: PathFn, scope_fn: ScopeFn, ctx: FormContext) -> None:
        super().__init__(f.meta.label(i18n.lang()) or f.name)
        self.field = f
        self.kc_path = path_fn
        self.form = StructForm(f.struct, lambda: path_fn() + ".", scope_fn, ctx)
        self.form.changed.connect(self.changed)
        lay = QVBoxLayout(self)
        lay.addWidget(self.form)

    def get_value(self) -> dict:
        return self.form.get_value()

    def set_value(self, v: Any) -> None:
        self.form.set_value(v)

    def leaf_editors(self):
        return self.form.leaf_editors()

    def locate(self, parts, select):
        return self.form.locate(parts, select)

    def mark(self, parts, message):
        return self.form.mark(parts, message)

    def clear_marks(self):
        self.form.clear_marks()

    def update_tooltips(self, spans):
        self.form.update_tooltips(spans)


class VariantBox(QGroupBox):
    """A field whose layout a key field chooses (0xB2/0xAE action parameters, 0xAE free-point
    target); an unknown key value keeps raw bytes."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: PathFn, scope_fn: ScopeFn, ctx: FormContext) -> None:
        super().__init__()
        self.field = f
        self.variant: VariantInfo = f.variant
        self.kc_path = path_fn
        self._scope = scope_fn
        self.ctx = ctx
        self.case: StructInfo | None = None
        self.inner: QWidget | None = None
        self._built = False
        self._lay = QVBoxLayout(self)

    def _title(self) -> str:
        label = self.field.meta.label(i18n.lang()) or self.field.name
        return f"{label} · {self.case.title}" if self.case is not None else label

    def sync_case(self, carry: bool = True) -> None:
        case = pick_case(self.variant, self._scope())
        if self._built and case is self.case:
            return
        old = self.inner.get_value() if (self.inner is not None and carry) else None
        self.case = case
        self._built = True
        if self.inner is not None:
            self.inner.setParent(None)
            self.inner.deleteLater()
        if case is None:
            raw = FieldInfo(self.field.name, self.field.meta, "bytes", "U8[]")
            self.inner = E.BytesEditor(raw, self.kc_path)
        else:
            self.inner = StructForm(case, lambda: self.kc_path() + ".", self._scope, self.ctx)
        self.inner.set_value(carry_over(old, case, self._scope()) if carry else
                             carry_over(None, case, self._scope()))
        self.inner.changed.connect(self.changed)
        self._lay.addWidget(self.inner)
        self.setTitle(self._title())
        self.ctx.relaid.emit()

    def get_value(self) -> Any:
        if not self._built:  # asked while the parent computes the scope that picks the case
            return {}
        return self.inner.get_value()

    def set_value(self, v: Any) -> None:
        if not self._built:
            self.sync_case(carry=False)
        self.inner.set_value(v)

    def leaf_editors(self):
        if isinstance(self.inner, StructForm):
            return self.inner.leaf_editors()
        return iter([self.inner] if self.inner is not None else [])

    def locate(self, parts, select):
        if isinstance(self.inner, StructForm):
            return self.inner.locate(parts, select)
        return self.inner

    def mark(self, parts, message):
        if isinstance(self.inner, StructForm) and parts:
            return self.inner.mark(parts, message)
        if self.inner is not None and hasattr(self.inner, "set_invalid"):
            self.inner.set_invalid(message)
            return True
        return False

    def clear_marks(self):
        if isinstance(self.inner, StructForm):
            self.inner.clear_marks()
        elif self.inner is not None:
            self.inner.set_invalid(None)

    def update_tooltips(self, spans):
        if isinstance(self.inner, StructForm):
            self.inner.update_tooltips(spans)


class TableEditor(QGroupBox):
    """Rows of a table field: a row list, editing buttons and a detail form for the selected row."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: PathFn, scope_fn: ScopeFn, ctx: FormContext, *,
                 limits: tuple[int, int | None] = (0, None), count_name: str | None = None) -> None:
        super().__init__()
        self.field = f
        self.kc_path = path_fn
        self._scope = scope_fn
        self.ctx = ctx
        self.limits = limits
        self.count_name = count_name
        self._items: list[Any] = []
        self._row = -1
        self._errors: dict[int, str] = {}
        self._own_error: str | None = None
        self._binding = False
        self.case: StructInfo | None = f.element if isinstance(f.element, StructInfo) else None
        self._case_known = not isinstance(f.element, VariantInfo)
        self.detail: QWidget | None = None

        self.model = RowsModel(self)
        self.model.set_layout(self.case)
        self.model.set_items(self._items)
        self.view = QTableView()
        self.view.setModel(self.model)
        self.view.setProperty("kc_table", True)
        self.view.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.view.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.view.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.view.setAlternatingRowColors(True)
        self.view.setWordWrap(False)
        self.view.verticalHeader().setDefaultSectionSize(self.view.fontMetrics().height() + 6)
        self.view.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        self.view.horizontalHeader().setStretchLastSection(True)
        self.view.horizontalHeader().setHighlightSections(False)
        self.view.horizontalHeader().setDefaultAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter)
        self.view.horizontalHeader().setTextElideMode(Qt.TextElideMode.ElideRight)
        self.view.setSizeAdjustPolicy(QAbstractItemView.SizeAdjustPolicy.AdjustIgnored)
        self.view.setVerticalScrollMode(QAbstractItemView.ScrollMode.ScrollPerPixel)
        self.view.selectionModel().currentRowChanged.connect(self.on_view_currentRowChanged)
        self.view.selectionModel().selectionChanged.connect(self.on_view_selectionChanged)

        self.add_button = self._button("list-add", self.on_add_clicked)
        self.duplicate_button = self._button("edit-copy", self.on_duplicate_clicked)
        self.remove_button = self._button("list-remove", self.on_remove_clicked)
        self.up_button = self._button("go-up", self.on_up_clicked)
        self.down_button = self._button("go-down", self.on_down_clicked)
        self.count_label = FittingLabel()  # "2 of up to 8 · forbidden_count = 2", or as much as fits
        self.count_label.setObjectName("dimLabel")
        bar = QHBoxLayout()
        bar.setContentsMargins(0, 0, 0, 0)
        bar.setSpacing(2)
        for b in (self.add_button, self.duplicate_button, self.remove_button, self.up_button, self.down_button):
            bar.addWidget(b)
        bar.addWidget(self.count_label, 1)

        self.detail_box = QGroupBox()
        self.detail_box.setObjectName("detailBox")
        self._detail_lay = QVBoxLayout(self.detail_box)
        self._detail_lay.setContentsMargins(8, 6, 8, 8)
        self.empty_label = QLabel()
        self.empty_label.setObjectName("dimLabel")
        self.empty_label.setWordWrap(True)

        lay = QVBoxLayout(self)
        lay.setSpacing(4)
        lay.addLayout(bar)
        lay.addWidget(self.view)
        lay.addWidget(self.empty_label)
        lay.addWidget(self.detail_box)
        self.retranslate()
        if self._case_known:
            self._build_detail()
        self._update_state()

    def _button(self, icon: str, slot) -> QToolButton:
        from PySide6.QtGui import QIcon

        b = QToolButton()
        b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        ic = QIcon.fromTheme(icon)
        if not ic.isNull():
            b.setIcon(ic)
        b.setAutoRaise(True)
        b.clicked.connect(slot)
        return b

    def retranslate(self) -> None:
        self.add_button.setText(self.tr("Add"))
        self.add_button.setToolTip(self.tr("Append a row with default values"))
        self.duplicate_button.setText(self.tr("Duplicate"))
        self.duplicate_button.setToolTip(self.tr("Insert a copy of the selected row below it"))
        self.remove_button.setText(self.tr("Remove"))
        self.remove_button.setToolTip(self.tr("Remove the selected row"))
        self.up_button.setText("▲")
        self.up_button.setToolTip(self.tr("Move the selected row up"))
        self.down_button.setText("▼")
        self.down_button.setToolTip(self.tr("Move the selected row down"))
        self.empty_label.setText(self.tr("No rows. Click Add to append one."))
        self._update_state()

    # rows -------------------------------------------------------------------------------------

    def row_count(self) -> int:
        return len(self._items)

    def current_row(self) -> int:
        return self._row

    def row_path(self, row: int) -> str:
        return f"{self.kc_path()}[{row}]"

    def _build_detail(self) -> None:
        if self.detail is not None:
            self.detail.setParent(None)
            self.detail.deleteLater()
        prefix = (lambda: f"{self.kc_path()}[{self._row}].")
        if self.case is not None:
            self.detail = StructForm(self.case, prefix, self._scope, self.ctx)
        else:
            raw = FieldInfo(self.field.name, self.field.meta, "bytes", "U8[]")
            self.detail = E.BytesEditor(raw, lambda: f"{self.kc_path()}[{self._row}]")
        self.detail.changed.connect(self.on_detail_changed)
        self._detail_lay.addWidget(self.detail)
        self.model.set_layout(self.case)
        self._fit_columns()

    def _fit_columns(self) -> None:
        hh = self.view.horizontalHeader()
        self.view.resizeColumnsToContents()
        for c in range(self.model.columnCount()):
            hh.resizeSection(c, min(max(hh.sectionSize(c), 48), 120))

    def sync_case(self, carry: bool = True) -> None:
        if not isinstance(self.field.element, VariantInfo):
            return
        scope = self._scope()
        case = pick_case(self.field.element, scope)
        if self._case_known and case is self.case:
            return
        self.case = case
        self._case_known = True
        if carry and self._items:
            self._items[:] = [carry_over(it, case, scope) for it in self._items]
        self._build_detail()
        self.model.set_items(self._items)
        self._bind_row(min(self._row, len(self._items) - 1) if self._items else -1)
        self.ctx.relaid.emit()

    def get_value(self) -> list:
        return list(self._items)

    def set_value(self, v: Any) -> None:
        if not self._case_known:
            self.sync_case(carry=False)
        self._items[:] = list(copy.deepcopy(v)) if isinstance(v, list) else []
        self.model.set_items(self._items)
        row = self._row if 0 <= self._row < len(self._items) else (0 if self._items else -1)
        self._bind_row(row)
        self._fit_columns()

    def select_row(self, row: int) -> None:
        if 0 <= row < len(self._items):
            self.view.selectRow(row)
            self.view.setCurrentIndex(self.model.index(row, 0))
            self._bind_row(row)

    def _bind_row(self, row: int) -> None:
        self._row = row
        self._binding = True
        try:
            if 0 <= row < len(self._items) and self.detail is not None:
                self.detail.set_value(self._items[row])
                sm = self.view.selectionModel()
                if sm.currentIndex().row() != row:
                    sm.blockSignals(True)
                    self.view.setCurrentIndex(self.model.index(row, 0))
                    self.view.selectRow(row)
                    sm.blockSignals(False)
        finally:
            self._binding = False
        self._update_state()
        self.ctx.relaid.emit()

    def _update_state(self) -> None:
        n = len(self._items)
        lo, hi = self.limits
        has = 0 <= self._row < n
        full = hi is not None and n >= hi
        self.add_button.setEnabled(not full)
        self.duplicate_button.setEnabled(has and not full)
        self.remove_button.setEnabled(has)
        self.up_button.setEnabled(has and self._row > 0)
        self.down_button.setEnabled(has and self._row < n - 1)
        self.detail_box.setVisible(has)
        self.empty_label.setVisible(n == 0)
        self.view.setVisible(n > 0)
        rows_h = self.view.verticalHeader().defaultSectionSize()
        visible_rows = min(max(n, 1), 6)
        scroll_h = self.view.horizontalScrollBar().sizeHint().height()
        self.view.setFixedHeight(self.view.horizontalHeader().sizeHint().height() + rows_h * visible_rows
                                 + scroll_h + 2 * self.view.frameWidth() + 2)
        label = self.field.meta.label(i18n.lang()) or self.field.name
        self.setTitle(label)
        if hi is not None:
            count = self.tr("{n} of {lo}–{hi}").format(n=n, lo=lo, hi=hi) if lo else \
                self.tr("{n} of up to {hi}").format(n=n, hi=hi)
        else:
            count = self.tr("{n} rows").format(n=n)
        texts = (count + f" · {self.count_name} = {n}", count) if self.count_name else (count,)
        self.count_label.set_texts(*texts, str(n), tooltip=texts[0] + "\n" + self.tr(
            "The count is derived from the rows when encoding"))
        if has:
            self.detail_box.setTitle(self.tr("Row {row}").format(row=self._row)
                                     + (f" · {self.case.title}" if self.case is not None else ""))

    def _emit_changed(self) -> None:
        self.model.set_items(self._items)
        self._update_state()
        self.changed.emit()

    def on_view_currentRowChanged(self, current, _previous) -> None:
        if self._binding:
            return
        row = current.row()
        if row != self._row:
            self._bind_row(row)
        if row >= 0:
            self.ctx.field_selected.emit(self.row_path(row))

    def on_view_selectionChanged(self, *_args) -> None:
        """A mouse click selects after it moved the current row: bind the selected row, if other."""
        if self._binding:
            return
        rows = self.view.selectionModel().selectedRows()
        if rows and rows[0].row() != self._row:
            self._bind_row(rows[0].row())
        else:
            self._update_state()

    def on_detail_changed(self) -> None:
        if self._binding or not 0 <= self._row < len(self._items):
            return
        self._items[self._row] = self.detail.get_value()
        self.model.row_changed(self._row)
        self.changed.emit()

    def on_add_clicked(self) -> None:
        self._items.append(element_default(self.field, self._scope()))
        self._emit_changed()
        self.select_row(len(self._items) - 1)
        self._fit_columns()

    def on_duplicate_clicked(self) -> None:
        if not 0 <= self._row < len(self._items):
            return
        self._items.insert(self._row + 1, copy.deepcopy(self._items[self._row]))
        self._emit_changed()
        self.select_row(self._row + 1)

    def on_remove_clicked(self) -> None:
        if not 0 <= self._row < len(self._items):
            return
        row = self._row
        del self._items[row]
        self._row = -1
        self._emit_changed()
        if self._items:
            self.select_row(min(row, len(self._items) - 1))
        else:
            self._bind_row(-1)

    def _swap(self, a: int, b: int) -> None:
        self._items[a], self._items[b] = self._items[b], self._items[a]
        self._emit_changed()
        self.select_row(b)

    def on_up_clicked(self) -> None:
        if self._row > 0:
            self._swap(self._row, self._row - 1)

    def on_down_clicked(self) -> None:
        if 0 <= self._row < len(self._items) - 1:
            self._swap(self._row, self._row + 1)

    # paths ------------------------------------------------------------------------------------

    def leaf_editors(self):
        if self.detail is None or not (0 <= self._row < len(self._items)):
            return iter(())
        if isinstance(self.detail, StructForm):
            return self.detail.leaf_editors()
        return iter([self.detail])

    def locate(self, parts, select):
        if not parts or not isinstance(parts[0], int):
            return self.view
        row = parts[0]
        if not 0 <= row < len(self._items):
            return self.view
        if row != self._row:
            if not select:
                return None
            self.select_row(row)
        if len(parts) == 1:
            return self.view
        if isinstance(self.detail, StructForm):
            return self.detail.locate(parts[1:], select)
        return self.detail

    def mark(self, parts, message):
        if not parts or not isinstance(parts[0], int):
            self._own_error = message
            self.setStyleSheet("TableEditor { border: 2px solid #d32f2f; border-radius: 4px; }")
            self.setToolTip(message)
            return True
        row = parts[0]
        self._errors = {**self._errors, row: self._errors.get(row, message)}  # every row with a problem
        self.model.set_row_errors(self._errors)
        if row == self._row and isinstance(self.detail, StructForm) and len(parts) > 1:
            self.detail.mark(parts[1:], message)
        elif row == self._row and len(parts) > 1 and hasattr(self.detail, "set_invalid"):
            self.detail.set_invalid(message)
        return True

    def clear_marks(self):
        if self._own_error:
            self._own_error = None
            self.setStyleSheet("")
            self.setToolTip("")
        if self._errors:
            self._errors = {}
            self.model.set_row_errors({})
        if isinstance(self.detail, StructForm):
            self.detail.clear_marks()
        elif self.detail is not None:
            self.detail.set_invalid(None)

    def update_tooltips(self, spans):
        if isinstance(self.detail, StructForm) and 0 <= self._row < len(self._items):
            self.detail.update_tooltips(spans)


class CommandForm(QWidget):
    """The request form of one command.

    Signals:
        changed(): any value changed.
        field_selected(str): a field got focus or a table row was selected (its path).
        relaid(): the visible widgets changed (variant case, table row).
    """

    changed = Signal()
    field_selected = Signal(str)
    relaid = Signal()

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._command: Command | None = None
        self.root: StructForm | None = None
        self.ctx: FormContext | None = None
        self._error: tuple[str, str] | None = None
        self._lay = QVBoxLayout(self)
        self._lay.setContentsMargins(0, 0, 0, 0)
        self.placeholder = QLabel()
        self.placeholder.setObjectName("dimLabel")
        self.placeholder.setWordWrap(True)
        self.placeholder.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
        self._lay.addWidget(self.placeholder)
        self._lay.addStretch(1)
        self.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Maximum)
        app = QApplication.instance()
        app.focusChanged.connect(self.on_app_focusChanged)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *_args) -> None:
        if self._command is None:
            self.placeholder.setText(self.tr("Select a command in the command list."))
        elif self._command.request is None:
            self.placeholder.setText(self.tr("This request carries no data: the header alone is sent."))
        if self._command is not None and self.root is not None:
            body = self.body()
            self.set_command(self._command, body)

    def command(self) -> Command | None:
        return self._command

    def set_command(self, command: Command | None, body: dict | None = None) -> None:
        """Build the form of `command`'s request, starting from `body` (default: its defaults)."""
        if self.root is not None:
            self._lay.removeWidget(self.root)
            self.root.setParent(None)
            self.root.deleteLater()
            self.root = None
        if self.ctx is not None:
            self.ctx.deleteLater()
        self._command = command
        self._error = None
        self._errors = []
        self.ctx = FormContext(self)
        self.ctx.field_selected.connect(self.field_selected)
        self.ctx.relaid.connect(self.on_ctx_relaid)
        if command is None or command.request is None:
            self.placeholder.show()
            self.retranslate()
            self.changed.emit()
            return
        self.placeholder.hide()
        info = schema_of(command.request)
        self.root = StructForm(info, lambda: "", lambda: None, self.ctx)
        self._lay.insertWidget(0, self.root)
        start = default_body(command.request)
        if body:
            start.update(copy.deepcopy(body))
        self.root.set_value(start)
        self.root.changed.connect(self.changed)
        self.changed.emit()

    def body(self) -> dict:
        return copy.deepcopy(self.root.get_value()) if self.root is not None else {}

    def set_body(self, body: dict) -> None:
        if self.root is None:
            return
        start = default_body(self._command.request)
        start.update(copy.deepcopy(body or {}))
        self.root.set_value(start)
        self.changed.emit()

    # errors and paths -------------------------------------------------------------------------

    def local_error(self) -> tuple[str, str] | None:
        """(path, message) of the first editor whose text is not a value at all."""
        if self.root is None:
            return None
        for ed in self.root.leaf_editors():
            msg = ed.local_error()
            if msg:
                return ed.kc_path(), msg
        return None

    def problems(self) -> list[tuple[str, str]]:
        """(path, reason) of every field that holds no value (whatever table row it is in) and of
        every required target field left empty — all of them, in form order."""
        if self.root is None or self._command is None or self._command.request is None:
            return []
        body = self.root.get_value()
        out = [(path, iv.reason) for path, iv in invalid_values(body)]
        seen = {path for path, _ in out}
        required = QApplication.translate("FieldEditor", "required")
        out += [(path, required) for path in missing_required(schema_of(self._command.request), body)
                if path not in seen]
        return out

    def set_error(self, path: str | None, message: str = "") -> None:
        self.set_errors([] if path is None else [(path, message)])

    def set_errors(self, errors: list[tuple[str, str]]) -> None:
        """Mark every (path, message); an empty list clears the marks."""
        self._errors = list(errors)
        self._error = self._errors[0] if self._errors else None
        self._apply_error()

    def _apply_error(self) -> None:
        if self.root is None:
            return
        self.root.clear_marks()
        for path, message in getattr(self, "_errors", []) or ([self._error] if self._error else []):
            try:
                parts = parse_path(path) if path else []
            except Exception:
                parts = []
            self.root.mark(parts, message)

    def on_ctx_relaid(self) -> None:
        self._apply_error()
        self.relaid.emit()

    def update_tooltips(self, spans: dict) -> None:
        if self.root is not None:
            self.root.update_tooltips(spans)

    def conversions(self) -> dict[str, str]:
        """Span path ("body.heading") → the unit conversion the engineer typed through (an angle
        typed in degrees for a rad field: "90° = 1.5708 rad"), for the hex view's notes."""
        out: dict[str, str] = {}
        for ed in self.root.leaf_editors() if self.root is not None else ():
            conv = getattr(ed, "conversion", None)
            text = conv() if callable(conv) else None
            if text:
                out["body." + ed.kc_path()] = text
        return out

    def locate(self, path: str, select: bool = True) -> QWidget | None:
        if self.root is None:
            return None
        try:
            parts = parse_path(path)
        except Exception:
            return None
        return self.root.locate(parts, select)

    def editor(self, path: str) -> QWidget | None:
        """The editor (or table) at `path`, made visible (tests, hex → field)."""
        return self.locate(path, True)

    def table(self, path: str) -> TableEditor | None:
        w = self.locate(path, True)
        while w is not None and not isinstance(w, TableEditor):
            w = w.parentWidget()
        return w

    def select_path(self, path: str) -> bool:
        """Select table rows and focus the editor at `path`; False if the form has no such field."""
        w = self.locate(path, True)
        if w is None:
            return False
        self._ensure_visible(w)
        w.setFocus(Qt.FocusReason.OtherFocusReason)
        return True

    def _ensure_visible(self, w: QWidget) -> None:
        from PySide6.QtWidgets import QScrollArea

        p = self.parentWidget()
        while p is not None and not isinstance(p, QScrollArea):
            p = p.parentWidget()
        if p is not None:
            p.ensureWidgetVisible(w, 40, 40)

    def on_app_focusChanged(self, _old: QWidget | None, new: QWidget | None) -> None:
        w = new
        while w is not None:
            if w is self:
                return
            if w.property("kc_field") and hasattr(w, "kc_path"):
                if self.isAncestorOf(w):
                    self.field_selected.emit(w.kc_path())
                return
            if w.property("kc_table"):
                t = w.parentWidget()
                if isinstance(t, TableEditor) and self.isAncestorOf(t) and t.current_row() >= 0:
                    self.field_selected.emit(t.row_path(t.current_row()))
                return
            w = w.parentWidget()
