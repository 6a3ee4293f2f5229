"""The request preview: hex dump + "Explain" text of one datagram, linked to field paths.

It shows bytes and the decoder's spans; it never encodes or decodes by itself — the owner hands
it the bytes and the `Packet` (from ``p.decode(data, explain=True)``).
"""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QFontDatabase, QGuiApplication
from PySide6.QtWidgets import (
    QHBoxLayout, QLabel, QPlainTextEdit, QTabWidget, QToolButton, QVBoxLayout, QWidget,
)

from kctool.protocol import HEADER_SIZE
from kctool.protocol.diagnostics import Span
from kctool.protocol.explain import explain_text, spans_at, value_text
from kctool.protocol.meta import FieldMeta
from kctool.ui import i18n
from kctool.ui.fitting_label import FittingLabel
from kctool.ui.hexview.view import HexView


def innermost(spans: list[Span], offset: int) -> Span | None:
    """The leaf span covering `offset` (the last of `spans_at`, which lists outermost first)."""
    hits = spans_at(spans, offset)
    return hits[-1] if hits else None


def span_text(span: Span, lang: str, note: str = "") -> str:
    """One field's bytes named: path, label, wire type, offset, size, value, and `note` (the
    conversion the engineer typed through: "90° = 1.5708 rad")."""
    meta = span.meta if isinstance(span.meta, FieldMeta) else FieldMeta("", "")
    label = meta.label(lang) or span.path.rsplit(".", 1)[-1]
    value = value_text(meta, span.value, lang)
    text = f"{span.path}  ·  {label}  ·  {span.wire} @0x{span.offset:04X}, {span.size} B"
    return text + (f"  =  {value}" if value else "") + (f"  ·  {note}" if note else "")


class HexPanel(QWidget):
    """Hex + Explain tabs for one datagram, with the field under the mouse named below.

    Signals:
        field_hovered(str): span path under the mouse ("body.segments[1].speed"), "" on leave.
        field_clicked(str): span path of a clicked byte.
    """

    field_hovered = Signal(str)
    field_clicked = Signal(str)

    def __init__(self, parent: QWidget | None = None, *, title: str = "") -> None:
        super().__init__(parent)
        self._packet = None
        self._notes: dict[str, str] = {}
        self._spans: list[Span] = []
        self._by_path: dict[str, Span] = {}
        self._explain_dirty = True
        self._title_text = title

        self.title = QLabel()
        self.title.setObjectName("panelTitle")
        # a narrow pane (the task editor at 1280×720) shows the short size line ("92 bytes"), the
        # whole one in its tooltip
        self.size_label = FittingLabel()
        self.size_label.setObjectName("dimLabel")
        self.copy_button = QToolButton()
        self.copy_button.setAutoRaise(True)
        self.copy_button.clicked.connect(self.on_copy_clicked)
        top = QHBoxLayout()
        top.setContentsMargins(0, 0, 0, 0)
        top.addWidget(self.title)
        top.addWidget(self.size_label, 1)  # the room between the title and the button
        top.addWidget(self.copy_button)

        self._unbuilt = False  # the status line says why there are no bytes
        self._reselect: str | None = None  # the field selected when the bytes went
        self.hex = HexView()
        self.hex.byte_hovered.connect(self.on_byte_hovered)
        self.hex.byte_clicked.connect(self.on_byte_clicked)
        self.explain = QPlainTextEdit()
        self.explain.setReadOnly(True)
        self.explain.setLineWrapMode(QPlainTextEdit.LineWrapMode.NoWrap)
        self.explain.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))
        self.tabs = QTabWidget()
        self.tabs.setDocumentMode(True)
        self.tabs.addTab(self.hex, "")
        self.tabs.addTab(self.explain, "")
        self.tabs.currentChanged.connect(self.on_tabs_currentChanged)

        self.status = QLabel()
        self.status.setObjectName("dimLabel")
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.status.setMinimumWidth(10)

        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(4)
        lay.addLayout(top)
        lay.addWidget(self.tabs, 1)
        lay.addWidget(self.status)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def set_title(self, title: str) -> None:
        self._title_text = title
        self.title.setText(title)

    def retranslate(self, *_args) -> None:
        self.title.setText(self._title_text)
        self.tabs.setTabText(0, self.tr("Bytes"))
        self.tabs.setTabText(1, self.tr("Explain"))
        self.copy_button.setText(self.tr("Copy hex"))
        self.copy_button.setToolTip(self.tr("Copy the whole datagram as hex to the clipboard"))
        self._update_size_label()
        self._explain_dirty = True
        self._refresh_explain()

    # content ----------------------------------------------------------------------------------

    def set_packet(self, data: bytes, packet=None, notes: dict[str, str] | None = None) -> None:
        """Show `data`; `packet` (decoded with ``explain=True``) supplies the field spans; `notes`
        (span path → text) are shown with a field's bytes (a unit conversion: "90° = 1.5708 rad")."""
        self._notes = dict(notes or {})
        self._packet = packet
        self._spans = list(packet.spans or []) if packet is not None else []
        self._by_path = {s.path: s for s in self._spans}
        self.hex.set_data(data, HEADER_SIZE if len(data) >= HEADER_SIZE else len(data))
        sel = self.hex.selection()
        if sel is not None and sel[0] + sel[1] > len(data):
            self.hex.set_selection(None)
        elif sel is not None:  # the selected field's line follows its new value (and note)
            hit = next((sp for sp in reversed(self._spans) if (sp.offset, sp.size) == sel), None)
            if hit is not None:
                self.status.setText(self.describe(hit))
        self._update_size_label()
        self.copy_button.setEnabled(bool(data))
        if self._unbuilt:  # the "no datagram yet" line goes with the bytes that replace it
            self._unbuilt = False
            self.status.clear()
            self.status.setToolTip("")
            path, self._reselect = self._reselect, None
            if path is not None:
                self.highlight_path(path)
        self._explain_dirty = True
        self._refresh_explain()

    def clear(self) -> None:
        self._packet = None
        self._spans, self._by_path, self._notes = [], {}, {}
        self.hex.set_data(b"")
        self.hex.set_selection(None)
        self.explain.clear()
        self.status.clear()
        self._update_size_label()
        self.copy_button.setEnabled(False)

    def show_unbuilt(self, reason: str) -> None:
        """No datagram can be built from what is typed: no bytes (the last ones that could be
        built are not these, and Copy hex must not hand them on), and why, where the field
        lines go."""
        sel = self.hex.selection()
        hit = next((sp for sp in reversed(self._spans) if sel and (sp.offset, sp.size) == sel), None)
        if hit is not None:  # a field selected before this keystroke is selected again after it
            self._reselect = hit.path
        self.clear()
        self._unbuilt = True
        self.status.setText(self.tr("No datagram yet: {reason}").format(reason=reason))
        self.status.setToolTip(self.status.text())

    def data(self) -> bytes:
        return self.hex.data()

    def spans(self) -> list[Span]:
        return self._spans

    def span(self, path: str) -> Span | None:
        return self._by_path.get(path)

    def note(self, path: str) -> str:
        """The note shown with span `path`'s bytes ("" if none)."""
        return self._notes.get(path, "")

    def describe(self, span: Span) -> str:
        """The line under the bytes (and the hex view's tooltip) for `span`."""
        return span_text(span, i18n.lang(), self._notes.get(span.path, ""))

    def _update_size_label(self) -> None:
        n = len(self.hex.data())
        short = self.tr("{n} bytes").format(n=n) if n else ""
        full = self.tr("{n} bytes: {h} header + {d} data").format(n=n, h=HEADER_SIZE, d=n - HEADER_SIZE) \
            if n >= HEADER_SIZE else short
        self.size_label.set_texts(full, short)

    def _refresh_explain(self) -> None:
        if not self._explain_dirty or self.tabs.currentWidget() is not self.explain:
            return
        self._explain_dirty = False
        if self._packet is None:
            self.explain.setPlainText("")
        else:
            bar = self.explain.verticalScrollBar().value()
            self.explain.setPlainText(explain_text(self._packet, i18n.lang()))
            self.explain.verticalScrollBar().setValue(bar)

    # highlighting -----------------------------------------------------------------------------

    def highlight_path(self, path: str | None) -> bool:
        """Select the bytes of span `path` ("body.x"); False if there is no such span."""
        span = self._by_path.get(path) if path else None
        if span is None:
            self.hex.set_selection(None)
            return False
        self.hex.set_selection(span.offset, span.size)
        self.status.setText(self.describe(span))
        return True

    def mark_error_path(self, path: str | None) -> None:
        span = self._by_path.get(path) if path else None
        self.hex.set_error(span.offset if span else None, span.size if span else 1)

    # slots ------------------------------------------------------------------------------------

    def on_tabs_currentChanged(self, _index: int) -> None:
        self._refresh_explain()

    def on_byte_hovered(self, offset: int) -> None:
        span = innermost(self._spans, offset) if offset >= 0 else None
        if span is None:
            self.hex.set_hover(None)
            self.hex.viewport().setToolTip("")
            sel = self.hex.selection()
            hit = next((s for s in reversed(self._spans) if sel and (s.offset, s.size) == sel), None)
            self.status.setText(self.describe(hit) if hit else "")
            self.field_hovered.emit("")
            return
        self.hex.set_hover(span.offset, span.size)
        self.status.setText(self.describe(span))
        self.hex.viewport().setToolTip(self.describe(span))
        self.field_hovered.emit(span.path)

    def on_byte_clicked(self, offset: int) -> None:
        span = innermost(self._spans, offset)
        if span is None:
            return
        self.hex.set_selection(span.offset, span.size, scroll=False)
        self.status.setText(self.describe(span))
        self.field_clicked.emit(span.path)

    def on_copy_clicked(self) -> None:
        QGuiApplication.clipboard().setText(self.hex.data().hex(" "))
