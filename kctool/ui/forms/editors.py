"""Leaf editors: one widget per settable leaf field, chosen by its schema shape.

Every editor offers the same small protocol the forms rely on:

- ``changed`` (Signal): the text changed (every keystroke)
- ``get_value()`` / ``set_value(v)``: codec values (int, float, str, bytes, list, dict of bits);
  where the text is no value, ``get_value()`` returns an `InvalidValue` carrying the reason, so
  the form's body says which fields are invalid and nothing is ever encoded from an old value
- ``local_error()``: the reason the text is no value ("required", "not a number",
  "out of range: 0…65535", odd hex digits …), else None
- ``set_invalid(message | None)``: the red state and its tooltip
- ``kc_path``: a callable giving the field's current dotted path (table rows move)

No editor clamps, rounds, truncates or keeps an old value: what is typed is either the value
that will be encoded, or the field is invalid with its reason (`kctool.ui.forms.numbers`).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import math

from PySide6.QtCore import QCoreApplication, QLocale, Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox, QComboBox, QFormLayout, QHBoxLayout, QLabel, QLineEdit, QSizePolicy, QToolButton, QVBoxLayout,
    QWidget,
)

from kctool.errors import LocalProtocolError
from kctool.protocol import labels
from kctool.protocol import types as T
from kctool.protocol.fieldpath import parse_value
from kctool.protocol.meta import FieldMeta
from kctool.protocol.schema import FieldInfo
from kctool.ui import i18n
from kctool.ui.forms import numbers as N
from kctool.ui.forms.numbers import InvalidValue

INVALID_STYLE = "border: 2px solid #d32f2f; border-radius: 3px; background: #fff5f5;"
#: units that are angles in the protocol: the editor offers degrees beside them
RADIANS, TENTH_DEGREES = "rad", "0.1°"


def _tr(text: str) -> str:
    return QCoreApplication.translate("FieldEditor", text)


def problem_text(problem: N.Problem, text: str, unit: str | None) -> str:
    """The reason a number field holds no value, in the user's language."""
    if problem.kind == N.REQUIRED:
        return QCoreApplication.translate("FieldEditor", "required")
    if problem.kind == N.NOT_A_NUMBER:
        return QCoreApplication.translate("FieldEditor", "not a number: “{text}”").format(text=text.strip())
    if problem.kind == N.NOT_WHOLE:
        return QCoreApplication.translate("FieldEditor", "not a whole number: {text}").format(text=text.strip())
    return QCoreApplication.translate("FieldEditor", "out of range: {range}").format(range=N.format_range(problem.low, problem.high, unit))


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


class NumberEditor(_EditorMixin, QWidget):
    """A number typed as text, read exactly (`numbers.read_number`): integers take 1e3, 0x1F and
    a leading +; floats a comma where the locale writes one. The unit stands beside the field;
    angles in rad can be typed in degrees (the button beside them; the encoded value is always in
    rad) and 0.1° headings show their degrees. Out of range, empty or not a number: invalid,
    with the reason — never clamped, never the previous value."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self._integer = not f.is_float
        self._unit = f.meta.unit
        self._degrees = False
        if f.meta.range is not None:
            self._low, self._high = f.meta.range
        elif self._integer:
            self._low, self._high = T.INT_LIMITS.get(f.code or "B", (0, 255))
        elif f.code == "f":
            self._low, self._high = -N.F32_MAX, N.F32_MAX
        else:
            self._low = self._high = None
        self.edit = QLineEdit()
        self.edit.setObjectName("numberEdit")
        self.edit.textChanged.connect(self.on_edit_textChanged)
        self.unit_button = QToolButton()  # the unit; for rad angles a rad/° switch
        self.unit_button.setObjectName("unitButton")
        self.unit_button.setAutoRaise(True)
        self.unit_button.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.unit_button.setVisible(bool(self._unit))
        self.unit_button.setEnabled(self._unit == RADIANS)
        self.unit_button.clicked.connect(self.on_unit_button_clicked)
        self.hint = QLabel()  # the conversion: "= 90°" beside rad, "= 90.0°" beside 0.1°
        self.hint.setObjectName("dimLabel")
        self.hint.setVisible(self._unit in (RADIANS, TENTH_DEGREES))
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        lay.addWidget(self.edit, 1)
        lay.addWidget(self.unit_button)
        lay.addWidget(self.hint)
        self.setFocusProxy(self.edit)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.retranslate()

    # the value -------------------------------------------------------------------------------
    def _decimal_point(self) -> str:
        return QLocale().decimalPoint()

    def _read(self) -> tuple[int | float | None, str | None]:
        text = self.edit.text()
        low, high = self._low, self._high
        if self._degrees and low is not None and high is not None:
            low, high = math.degrees(low), math.degrees(high)
        value, problem = N.read_number(text, integer=self._integer, low=low, high=high,
                                       decimal_point=self._decimal_point())
        if problem is not None:
            return None, problem_text(problem, text, "°" if self._degrees else self._unit)
        if self._degrees:
            value = math.radians(value)
        return value, None

    def get_value(self) -> int | float | InvalidValue:
        value, why = self._read()
        return InvalidValue(self.edit.text(), why) if why else value

    def local_error(self) -> str | None:
        return self._read()[1]

    def set_value(self, v: Any) -> None:
        if isinstance(v, InvalidValue):
            self.edit.setText(v.text)
            return
        try:
            x = float(v)
        except (TypeError, ValueError):
            self.edit.setText("" if v is None else str(v))
            return
        if self._degrees:  # as precise as the wire holds: 7 digits for FLOAT, 12 for DOUBLE
            x = math.degrees(x)
            self.edit.setText(f"{x:.{7 if self.field.code == 'f' else 12}g}")
        else:
            self.edit.setText(N.format_value(x, self._integer))

    # the spin-box names tests and older callers use
    def setValue(self, v: Any) -> None:  # noqa: N802
        self.set_value(v)

    def value(self) -> int | float | InvalidValue:
        return self.get_value()

    def lineEdit(self) -> QLineEdit:  # noqa: N802
        return self.edit

    def set_limits(self, low: float, high: float) -> None:
        self._low, self._high = low, high
        self.on_edit_textChanged()

    # degrees ---------------------------------------------------------------------------------
    def in_degrees(self) -> bool:
        return self._degrees

    def set_degrees(self, on: bool) -> None:
        """Type this rad angle in degrees (True) or radians; the encoded value stays in rad and the
        text is converted, so the value does not change."""
        if self._unit != RADIANS or on == self._degrees:
            return
        value, why = self._read()
        self._degrees = on
        if why is None and value is not None:
            self.blockSignals(True)
            self.set_value(value)
            self.blockSignals(False)
        self.retranslate()
        self.changed.emit()

    def on_unit_button_clicked(self) -> None:
        self.set_degrees(not self._degrees)

    def conversion(self) -> str | None:
        """What the hex view notes beside this field's bytes: "90° = 1.5708 rad" where a rad
        angle is typed in degrees, "900 × 0.1° = 90.0°" for a heading in 0.1°; None otherwise
        (or while the text is invalid)."""
        value, why = self._read()
        if why is not None or value is None:
            return None
        if self._unit == RADIANS and self._degrees:
            return f"{math.degrees(value):.6g}° = {value:.6g} rad"
        if self._unit == TENTH_DEGREES:
            return f"{value:g} × 0.1° = {value / 10:.1f}°"
        return None

    # display ---------------------------------------------------------------------------------
    def set_invalid(self, message: str | None) -> None:
        if message == self._invalid:
            return
        self._invalid = message
        self.setStyleSheet(f"QLineEdit#numberEdit {{ {INVALID_STYLE} }}" if message else "")
        self._apply_tooltip()

    def retranslate(self) -> None:
        unit = "°" if self._degrees else (self._unit or "")
        self.unit_button.setText(unit)
        if self._unit == RADIANS:
            self.unit_button.setToolTip(QCoreApplication.translate("FieldEditor", "Type this angle in degrees or radians (click to switch); it is always sent in rad"))
        self.edit.setPlaceholderText(QCoreApplication.translate("FieldEditor", "required") + (
            " · " + N.format_range(self._low, self._high, self._unit) if self._low is not None and
            abs(self._low) < 1e12 else ""))
        self._update_hint()

    def _update_hint(self) -> None:
        if not self.hint.isVisible() and self._unit not in (RADIANS, TENTH_DEGREES):
            return
        value, why = self._read()
        if why is not None or value is None:
            self.hint.setText("")
        elif self._unit == TENTH_DEGREES:
            self.hint.setText(f"= {value / 10:.1f}°")
        elif self._degrees:
            self.hint.setText(f"= {value:.6g} rad")
        else:
            self.hint.setText(f"= {math.degrees(value):.6g}°")

    def on_edit_textChanged(self, *_args) -> None:
        self._update_hint()
        self.changed.emit()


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

    def get_value(self) -> int | InvalidValue:
        if self.isEditable():
            text = self.currentText().strip()
            i = self.findText(text)
            if i >= 0:
                return self.itemData(i)
            why = self.local_error()
            return InvalidValue(text, why) if why else self._parse(text)
        data = self.currentData()
        return 0 if data is None else data

    @staticmethod
    def _parse(text: str) -> int | None:
        m = re.match(r"\s*([+-]?(?:0[xX][0-9a-fA-F]+|\d+))\s*(?::.*)?$", text)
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
        if not text:
            return QCoreApplication.translate("FieldEditor", "required")
        v = self._parse(text)
        if v is None:
            return QCoreApplication.translate("FieldEditor", "not a code: “{text}” (a whole number, decimal or 0x hex)").format(text=text)
        lo, hi = self._limits
        if not lo <= v <= hi:
            return QCoreApplication.translate("FieldEditor", "out of range: {range}").format(range=N.format_range(lo, hi, None))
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


_NOT_ASCII = re.compile(r"[^\x20-\x7E]")
_NOT_HEX = re.compile(r"[^0-9A-Fa-f\s:]")


class TextEditor(_EditorMixin, QLineEdit):
    """ASCII text; what does not fit (too long, not ASCII) is marked, never cut or dropped."""

    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self.textChanged.connect(self.changed)
        self.retranslate()

    def retranslate(self) -> None:
        n = self.field.size
        self.setPlaceholderText(self.tr("ASCII text, up to {n} characters").format(n=n) if n else
                                self.tr("ASCII text"))

    def maxLength(self) -> int:  # noqa: N802 - the field's size (the widget itself never cuts)
        return self.field.size or 32767

    def local_error(self) -> str | None:
        text = self.text()
        bad = _NOT_ASCII.search(text)
        if bad:
            return QCoreApplication.translate("FieldEditor", "not ASCII: “{char}” at character {pos}").format(char=bad.group(0), pos=bad.start() + 1)
        if self.field.size and len(text) > self.field.size:
            return QCoreApplication.translate("FieldEditor", "{n} characters: at most {size} fit").format(n=len(text), size=self.field.size)
        return None

    def get_value(self) -> str | InvalidValue:
        why = self.local_error()
        return InvalidValue(self.text(), why) if why else self.text()

    def set_value(self, v: Any) -> None:
        self.setText("" if v is None else v.text if isinstance(v, InvalidValue) else str(v))


class BytesEditor(_EditorMixin, QLineEdit):
    changed = Signal()

    def __init__(self, f: FieldInfo, path_fn: Callable[[], str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.init_editor(f, path_fn)
        self.textChanged.connect(self.changed)
        self.retranslate()

    def retranslate(self) -> None:
        n = self.field.size
        self.setPlaceholderText(self.tr("hex bytes, e.g. 01 02 ff (up to {n})").format(n=n) if n else
                                self.tr("hex bytes, e.g. 01 02 ff"))

    def _digits(self) -> str:
        return re.sub(r"[\s:]", "", self.text())

    def local_error(self) -> str | None:
        bad = _NOT_HEX.search(self.text())
        if bad:
            return QCoreApplication.translate("FieldEditor", "not a hex digit: “{char}”").format(char=bad.group(0))
        d = self._digits()
        if len(d) % 2:
            return QCoreApplication.translate("FieldEditor", "{n} hex digits: a byte is two digits").format(n=len(d))
        if self.field.size and len(d) // 2 > self.field.size:
            return QCoreApplication.translate("FieldEditor", "{n} bytes: at most {size} fit").format(n=len(d) // 2, size=self.field.size)
        return None

    def get_value(self) -> bytes | InvalidValue:
        why = self.local_error()
        return InvalidValue(self.text(), why) if why else bytes.fromhex(self._digits())

    def set_value(self, v: Any) -> None:
        self.setText(bytes(v).hex(" ") if isinstance(v, (bytes, bytearray)) else
                     v.text if isinstance(v, InvalidValue) else str(v or ""))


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

    def get_value(self) -> list | InvalidValue:
        try:
            return self._parse()
        except LocalProtocolError as exc:
            return InvalidValue(self.text(), str(exc))

    def set_value(self, v: Any) -> None:
        self.setText(v.text if isinstance(v, InvalidValue) else ", ".join(str(x) for x in (v or [])))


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
                w.set_limits(0, (1 << b.width) - 1)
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
        for name, w in self._widgets.items():
            if not isinstance(w, QCheckBox) and w.local_error():
                return f"{name}: {w.local_error()}"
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
