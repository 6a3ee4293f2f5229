"""Leaf editors: one widget per settable leaf field, chosen by its schema shape.

Every editor offers the same small protocol the forms rely on:

- ``changed`` (Signal): the value changed (every keystroke that leaves a parseable value)
- ``get_value()`` / ``set_value(v)``: codec values (int, float, str, bytes, list, dict of bits)
- ``local_error()``: a sentence when the text cannot even be turned into a value (odd hex
  digits, "abc" in an open enum), else None; range checks are the codec's job
- ``set_invalid(message | None)``: the red state and its tooltip
- ``kc_path``: a callable giving the field's current dotted path (table rows move)

Number spin boxes accept the whole range of the wire type; the declared range (e.g. heading
0..3599) is checked by the codec, so an out-of-range value is visible, marked and explained
instead of silently refused by the widget.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QLocale, QRegularExpression, Signal
from PySide6.QtGui import QRegularExpressionValidator
from PySide6.QtWidgets import (
    QCheckBox, QComboBox, QDoubleSpinBox, QFormLayout, QLineEdit, QSizePolicy, QVBoxLayout, QWidget,
)

from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.fieldpath import parse_value
from kctool.protocol.meta import FieldMeta
from kctool.protocol import labels
from kctool.protocol.schema import FieldInfo
from kctool.ui import i18n

#: spin-box limits for floats without a declared range (the wire holds ±3.4e38; nobody types it)
FLOAT_LIMIT = 1e9

INVALID_STYLE = "border: 2px solid #d32f2f; border-radius: 3px; background: #fff5f5;"


class _EditorMixin:
    kc_path: Callable[[], str]
    _base_tooltip = ""
    _invalid: str | None = None

    def init_editor(self, f: FieldInfo, path_fn: Callable[[], str]) -> None:
        self.field = f
        self.kc_path = path_fn
        self.setProperty("kc_field", True)
        self.setObjectName("field_" + f.name)

    def local_error(self) -> str | None:
        return None

    def set_base_tooltip(self, text: str) -> None:
        self._base_tooltip = text
        self._apply_tooltip()

    def set_invalid(self, message: str | None) -> None:
        if message == self._invalid:
            return
        self._invalid = message
        self.setStyleSheet(INVALID_STYLE if message else "")
        self._apply_tooltip()

    def invalid(self) -> str | None:
        return self._invalid

    def _apply_tooltip(self) -> None:
        if self._invalid:
            err = self._invalid.replace("&", "&amp;").replace("<", "&lt;")
            self.setToolTip(f"<p style='color:#b71c1c'><b>{err}</b></p>{self._base_tooltip}")
        else:
            self.setToolTip(self._base_tooltip)


def _fmt_float(v: float) -> str:
    text = f"{v:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


class NumberEditor(_EditorMixin, QDoubleSpinBox):
    """Integers (decimals 0; exact up to U32/S32) and floats; the unit is the suffix."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self._float = f.is_float
        self.setLocale(QLocale.c())
        self.setKeyboardTracking(True)
        self.setAccelerated(True)
        self.setCorrectionMode(QDoubleSpinBox.CorrectionMode.CorrectToNearestValue)
        if self._float:
            lo, hi = f.meta.range if f.meta.range is not None else (-FLOAT_LIMIT, FLOAT_LIMIT)
            self.setDecimals(6)
            self.setSingleStep(0.1)
        else:
            lo, hi = T.INT_LIMITS.get(f.code or "B", (0, 255))
            self.setDecimals(0)
        self.setRange(lo, hi)
        if f.meta.unit:
            self.setSuffix(" " + f.meta.unit)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.valueChanged.connect(self.changed)

    def textFromValue(self, v: float) -> str:
        return _fmt_float(v) if self._float else str(int(round(v)))

    def get_value(self) -> int | float:
        v = self.value()
        return float(v) if self._float else int(round(v))

    def set_value(self, v: Any) -> None:
        try:
            self.setValue(float(v))
        except (TypeError, ValueError):
            self.setValue(0)


def choice_text(code: int, meta: FieldMeta, lang: str) -> str:
    c = meta.choice(code)
    if c is None:
        return f"{code}: " + labels.phrase(labels.UNDEFINED, lang)
    return f"{code}: {c.label(lang)}"


class EnumEditor(_EditorMixin, QComboBox):
    """Code + label per choice; editable (any integer, decimal or 0x hex) where choices are open."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None, *,
                 meta: FieldMeta | None = None, width_bits: int | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self._meta = meta or f.meta
        if width_bits is not None:
            self._limits = (0, (1 << width_bits) - 1)
        else:
            self._limits = T.INT_LIMITS.get(f.code or "B", (0, 255))
        self._extra: int | None = None
        self.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.setMinimumContentsLength(14)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self._fill()
        if self._meta.open_choices:
            self.setEditable(True)
            self.setInsertPolicy(QComboBox.InsertPolicy.NoInsert)
            self.lineEdit().setPlaceholderText("code")
            self.editTextChanged.connect(self.changed)
        self.currentIndexChanged.connect(self._on_index_changed)

    def _fill(self) -> None:
        lang = i18n.lang()
        self.blockSignals(True)
        self.clear()
        for c in self._meta.choices:
            self.addItem(choice_text(c.code, self._meta, lang), c.code)
        self.blockSignals(False)

    def _on_index_changed(self, _i: int) -> None:
        if not self.isEditable():
            self.changed.emit()

    def get_value(self) -> int:
        if self.isEditable():
            text = self.currentText().strip()
            i = self.findText(text)
            if i >= 0:
                return self.itemData(i)
            v = self._parse(text)
            return 0 if v is None else v
        data = self.currentData()
        return 0 if data is None else data

    def _parse(self, text: str) -> int | None:
        m = re.match(r"\s*(-?(?:0x[0-9a-fA-F]+|\d+))\s*(?::.*)?$", text)
        if not m:
            return None
        try:
            return int(m.group(1), 0)
        except ValueError:
            return None

    def local_error(self) -> str | None:
        if not self.isEditable():
            return None
        text = self.currentText().strip()
        if self.findText(text) >= 0:
            return None
        v = self._parse(text)
        if v is None:
            return f"{text!r} is not a code (an integer, decimal or 0x hex)"
        lo, hi = self._limits
        if not lo <= v <= hi:
            return f"{v} does not fit {self.field.wire} ({lo}..{hi})"
        return None

    def set_value(self, v: Any) -> None:
        i = self.findData(v)
        if i >= 0:
            self.setCurrentIndex(i)
            if self.isEditable():
                self.setEditText(self.itemText(i))
            return
        if self.isEditable():
            self.setEditText(str(v))
            return
        # a value outside the choices (from a preset): keep it visible; the codec will say why
        self.addItem(choice_text(int(v), self._meta, i18n.lang()), int(v))
        self.setCurrentIndex(self.count() - 1)


_ASCII = QRegularExpression(r"[\x20-\x7E]*")
_HEX = QRegularExpression(r"[0-9A-Fa-f\s:]*")


class TextEditor(_EditorMixin, QLineEdit):
    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        if f.size:
            self.setMaxLength(f.size)
        self.setValidator(QRegularExpressionValidator(_ASCII, self))
        self.textChanged.connect(self.changed)
        self.retranslate()

    def retranslate(self) -> None:
        n = self.field.size
        self.setPlaceholderText(self.tr("ASCII text, up to {n} characters").format(n=n) if n else
                                self.tr("ASCII text"))

    def get_value(self) -> str:
        return self.text()

    def set_value(self, v: Any) -> None:
        self.setText("" if v is None else str(v))


class BytesEditor(_EditorMixin, QLineEdit):
    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self.setValidator(QRegularExpressionValidator(_HEX, self))
        self.textChanged.connect(self.changed)
        self.retranslate()

    def retranslate(self) -> None:
        n = self.field.size
        self.setPlaceholderText(self.tr("hex bytes, e.g. 01 02 ff (up to {n})").format(n=n) if n else
                                self.tr("hex bytes, e.g. 01 02 ff"))

    def _digits(self) -> str:
        return re.sub(r"[\s:]", "", self.text())

    def local_error(self) -> str | None:
        d = self._digits()
        if len(d) % 2:
            return f"{len(d)} hex digits: a byte is two digits"
        if self.field.size and len(d) // 2 > self.field.size:
            return f"{len(d) // 2} bytes do not fit {self.field.size}"
        return None

    def get_value(self) -> bytes:
        d = self._digits()
        try:
            return bytes.fromhex(d if len(d) % 2 == 0 else d[:-1])
        except ValueError:
            return b""

    def set_value(self, v: Any) -> None:
        self.setText(bytes(v).hex(" ") if isinstance(v, (bytes, bytearray)) else str(v or ""))


class ListEditor(_EditorMixin, QLineEdit):
    """A list of numbers (e.g. path point ids) as comma-separated text."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self.textChanged.connect(self.changed)
        self.retranslate()

    def retranslate(self) -> None:
        n = self.field.capacity
        self.setPlaceholderText(self.tr("comma-separated, e.g. 1, 2, 3 (up to {n})").format(n=n) if n else
                                self.tr("comma-separated, e.g. 1, 2, 3"))

    def _parse(self) -> list:
        return parse_value(self.field, self.text(), self.kc_path())

    def local_error(self) -> str | None:
        try:
            self._parse()
        except LocalProtocolError as exc:
            return str(exc)
        return None

    def get_value(self) -> list:
        try:
            return self._parse()
        except LocalProtocolError:
            return []

    def set_value(self, v: Any) -> None:
        self.setText(", ".join(str(x) for x in (v or [])))


class BitsEditor(_EditorMixin, QWidget):
    """Bit fields of one integer: a check box per 0/1 bit, a combo (or spin box) for wider ones."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self._widgets: dict[str, QWidget] = {}
        self._labels: dict[str, Any] = {}
        outer = QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        outer.setSpacing(2)
        form = QFormLayout()
        form.setContentsMargins(0, 0, 0, 0)
        for b in f.bits:
            codes = {c.code for c in b.meta.choices}
            if b.width == 1 and codes <= {0, 1}:
                w = QCheckBox()
                w.toggled.connect(self.changed)
                outer.addWidget(w)
            elif b.meta.choices:
                sub = FieldInfo(b.name, b.meta, "number", f"{b.width} bit(s)", code="B")
                w = EnumEditor(sub, lambda n=b.name: f"{self.kc_path()}.{n}", meta=b.meta, width_bits=b.width)
                w.changed.connect(self.changed)
                form.addRow(b.meta.label(i18n.lang()), w)
                self._labels[b.name] = form.labelForField(w)
            else:
                sub = FieldInfo(b.name, b.meta, "number", f"{b.width} bit(s)", code="B")
                w = NumberEditor(sub, lambda n=b.name: f"{self.kc_path()}.{n}")
                w.setRange(0, (1 << b.width) - 1)
                w.changed.connect(self.changed)
                form.addRow(b.meta.label(i18n.lang()), w)
                self._labels[b.name] = form.labelForField(w)
            self._widgets[b.name] = w
        if form.rowCount():
            outer.addLayout(form)
        self.retranslate()

    def retranslate(self) -> None:
        lang = i18n.lang()
        for b in self.field.bits:
            w = self._widgets[b.name]
            if isinstance(w, QCheckBox):
                w.setText(b.meta.label(lang))
                w.setToolTip(f"{b.name} · {b.width} bit · {b.meta.help(lang)}".rstrip(" ·"))
            elif b.name in self._labels and self._labels[b.name] is not None:
                self._labels[b.name].setText(b.meta.label(lang))

    def bit_widget(self, name: str) -> QWidget | None:
        return self._widgets.get(name)

    def local_error(self) -> str | None:
        for w in self._widgets.values():
            if isinstance(w, EnumEditor) and w.local_error():
                return w.local_error()
        return None

    def get_value(self) -> dict:
        out = {}
        for name, w in self._widgets.items():
            out[name] = int(w.isChecked()) if isinstance(w, QCheckBox) else w.get_value()
        return out

    def set_value(self, v: Any) -> None:
        v = v if isinstance(v, dict) else {}
        for name, w in self._widgets.items():
            x = int(v.get(name, 0) or 0)
            if isinstance(w, QCheckBox):
                w.setChecked(bool(x))
            else:
                w.set_value(x)


def make_editor(f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> QWidget:
    """The editor for a settable leaf field (number, text, bytes, list, bits)."""
    if f.shape == "number":
        if f.meta.choices:
            return EnumEditor(f, path_fn, parent)
        return NumberEditor(f, path_fn, parent)
    if f.shape == "text":
        return TextEditor(f, path_fn, parent)
    if f.shape == "bytes":
        return BytesEditor(f, path_fn, parent)
    if f.shape == "list":
        return ListEditor(f, path_fn, parent)
    if f.shape == "bits":
        return BitsEditor(f, path_fn, parent)
    raise TypeError(f"no leaf editor for a {f.shape} field ({f.name})")
