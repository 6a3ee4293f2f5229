"""The reply panel: what came back for the last request, already decoded by the protocol core.

States: empty → sending → reply (exec code green for success, red otherwise) or timed out.
The panel displays the `Packet` the session decoded (with its request, so a 0x02 reply shows
the members the request named); only the field spans for the tree and the hex view are added to
that packet, lazily, when it is first shown (`spans_of`). A numeric field's context menu offers
"Plot this field" (`plot_requested`).
"""

from __future__ import annotations

from PySide6.QtCore import QPoint, Qt, Signal
from PySide6.QtGui import QBrush, QColor, QFont, QIcon
from PySide6.QtWidgets import (
    QApplication,
    QHeaderView, QLabel, QMenu, QStyle, QTabWidget, QTreeWidget, QTreeWidgetItem, QVBoxLayout, QWidget,
)

from kctool.live.fields import plottable
from kctool.protocol.codec import Packet
from kctool.protocol.diagnostics import Severity
from kctool.protocol.explain import value_text
from kctool.protocol.meta import FieldKind, FieldMeta
from kctool.protocol.registry import Command
from kctool.ui import i18n
from kctool.ui.hexview.panel import HexPanel

PATH_ROLE = Qt.ItemDataRole.UserRole + 1
_DIM = QBrush(QColor("#7a7f87"))


def spans_of(packet: Packet) -> list:
    """The field spans of `packet`, computed from its bytes on first use and kept on it. Spans
    depend on the layout only, so the body, derived values and diagnostics stay the session's."""
    if packet.spans is None:
        from kctool.protocol import decode

        packet.spans = decode(packet.raw, explain=True).spans or []
    return packet.spans


def _parent_path(path: str) -> str:
    if path.endswith("]"):
        return path[: path.rindex("[")]
    return path.rsplit(".", 1)[0] if "." in path else ""


def _last_name(path: str) -> str:
    if path.endswith("]"):
        return "#" + path[path.rindex("[") + 1:-1]
    return path.rsplit(".", 1)[-1]


class ReplyPanel(QWidget):
    """Signals:
        field_clicked(str): a field of the reply was clicked (its span path).
        plot_requested(int, str): "Plot this field" on a numeric field: (command code, path).
    """

    field_clicked = Signal(str)
    plot_requested = Signal(int, str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._state: tuple = ("empty",)
        self.title = QLabel()
        self.title.setObjectName("panelTitle")
        self.banner = QLabel()
        self.banner.setObjectName("replyBanner")
        self.banner.setWordWrap(True)
        self.banner.setTextFormat(Qt.TextFormat.RichText)
        self.banner.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)

        self.tree = QTreeWidget()
        self.tree.setColumnCount(3)
        self.tree.setUniformRowHeights(True)
        self.tree.setAlternatingRowColors(True)
        self.tree.header().setSectionResizeMode(0, QHeaderView.ResizeMode.Interactive)
        self.tree.header().setStretchLastSection(False)
        self.tree.header().setSectionResizeMode(1, QHeaderView.ResizeMode.Stretch)
        self.tree.header().setSectionResizeMode(2, QHeaderView.ResizeMode.ResizeToContents)
        self.tree.itemClicked.connect(self.on_tree_itemClicked)
        self.tree.currentItemChanged.connect(self.on_tree_currentItemChanged)
        self.tree.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.tree.setTextElideMode(Qt.TextElideMode.ElideMiddle)  # long values: both ends readable
        self.tree.customContextMenuRequested.connect(self.on_tree_customContextMenuRequested)

        self.raw = HexPanel()
        self.raw.field_clicked.connect(self.on_raw_field_clicked)
        self.diagnostics = QTreeWidget()
        self.diagnostics.setColumnCount(3)
        self.diagnostics.setRootIsDecorated(False)
        self.diagnostics.setWordWrap(True)
        self.diagnostics.header().setStretchLastSection(True)
        self.diagnostics.itemClicked.connect(self.on_diagnostics_itemClicked)

        self.tabs = QTabWidget()
        self.tabs.setDocumentMode(True)
        self.tabs.addTab(self.tree, "")
        self.tabs.addTab(self.raw, "")
        self.tabs.addTab(self.diagnostics, "")

        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(4)
        lay.addWidget(self.title)
        lay.addWidget(self.banner)
        lay.addWidget(self.tabs, 1)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    # public API -------------------------------------------------------------------------------

    def clear(self) -> None:
        self._render(("empty",))

    def show_sending(self, command: Command, sequence: int | None = None) -> None:
        """A request went out and its reply is awaited."""
        self._render(("sending", command, sequence))

    def show_reply(self, packet: Packet, rtt_ms: float | None = None) -> None:
        """Show a decoded reply: the session's packet as it is (decoded with its request); spans
        are added lazily (`spans_of`), never a second decode of the values. `rtt_ms`: round-trip time."""
        self._render(("reply", packet, rtt_ms))

    def show_timeout(self, command: Command, after_ms: float, attempts: int = 1) -> None:
        """No reply to `command` within `after_ms` (over `attempts` tries)."""
        self._render(("timeout", command, after_ms, attempts))

    def show_failure(self, command: Command | None, message: str) -> None:
        """Sending failed locally (socket error, no route); `message` is for the user."""
        self._render(("failure", command, message))

    def show_note(self, html: str, kind: str = "ok") -> None:
        """A summary instead of one reply (STOP's outcome); `kind` is the banner colour ("ok",
        "bad", "timeout"). Stays until the next show_* call."""
        self._render(("note", html, kind))

    def state(self) -> str:
        return self._state[0]

    def packet(self) -> Packet | None:
        return self._state[1] if self._state[0] == "reply" else None

    # rendering --------------------------------------------------------------------------------

    def retranslate(self, *_args) -> None:
        self.title.setText(self.tr("Reply"))
        self.tree.setHeaderLabels([self.tr("Field"), self.tr("Value"), self.tr("Bytes")])
        self.diagnostics.setHeaderLabels([self.tr("Severity"), self.tr("Offset"), self.tr("Message")])
        self.tabs.setTabText(0, self.tr("Fields"))
        self.tabs.setTabText(1, self.tr("Raw"))
        self.raw.set_title("")
        self._render(self._state)

    def _set_banner(self, kind: str, html: str) -> None:
        self.banner.setProperty("state", kind)
        self.banner.style().unpolish(self.banner)
        self.banner.style().polish(self.banner)
        self.banner.setText(html)

    def _render(self, state: tuple) -> None:
        self._state = state
        kind = state[0]
        lang = i18n.lang()
        self.tree.clear()
        self.diagnostics.clear()
        self._set_diag_tab(0, 0)
        if kind == "empty":
            self.raw.clear()
            self._set_banner("empty", self.tr("No request sent yet. Send one with Ctrl+Enter."))
            return
        if kind == "sending":
            cmd, seq = state[1], state[2]
            self.raw.clear()
            seq_text = "" if seq is None else " · " + self.tr("sequence {seq}").format(seq=seq)
            self._set_banner("sending", f"<b>{cmd.hex} {cmd.name(lang)}</b> · "
                             + self.tr("waiting for the reply…") + seq_text)
            return
        if kind == "timeout":
            cmd, after, attempts = state[1], state[2], state[3]
            self.raw.clear()
            tries = "" if attempts <= 1 else " " + self.tr("({n} attempts)").format(n=attempts)
            self._set_banner("timeout", f"<b>{cmd.hex} {cmd.name(lang)}</b> · <b>"
                             + self.tr("timed out") + "</b> · "
                             + self.tr("no reply within {ms} ms").format(ms=f"{after:g}") + tries)
            return
        if kind == "note":
            self.raw.clear()
            self._set_banner(state[2], state[1])
            return
        if kind == "failure":
            cmd, message = state[1], state[2]
            self.raw.clear()
            head = f"<b>{cmd.hex} {cmd.name(lang)}</b> · " if cmd is not None else ""
            self._set_banner("error", head + "<b>" + self.tr("not sent") + "</b> · " + _esc(message))
            return
        packet, rtt = state[1], state[2]
        self._render_reply(packet, rtt, lang)

    def _set_diag_tab(self, errors: int, total: int) -> None:
        text = self.tr("Diagnostics")
        if total:
            text += f" ({total})"
        self.tabs.setTabText(2, text)
        self.tabs.setTabIcon(2, self.style().standardIcon(QStyle.StandardPixmap.SP_MessageBoxWarning)
                             if errors else QIcon())

    def _render_reply(self, packet: Packet, rtt: float | None, lang: str) -> None:
        cmd = packet.command
        head = packet.header or {}
        name = f"{cmd.hex} {cmd.name(lang)}" if cmd is not None else f"0x{head.get('command', 0):02X} ?"
        parts = [f"<b>{_esc(name)}</b>"]
        if "sequence" in head:
            parts.append(self.tr("sequence {seq}").format(seq=head["sequence"]))
        code = packet.exec_code
        ok = code == 0
        if code is not None:
            colour = "#1b5e20" if ok else "#b71c1c"
            parts.append(f"<span style='color:{colour}'><b>" + self.tr("exec 0x{code:02X}").format(code=code)
                         + f" · {_esc(packet.exec_meaning(lang))}</b></span>")
        if rtt is not None:
            parts.append(self.tr("RTT {ms} ms").format(ms=f"{rtt:.1f}"))
        errors = sum(1 for d in packet.diagnostics if d.severity is Severity.ERROR)
        warnings = sum(1 for d in packet.diagnostics if d.severity is Severity.WARNING)
        if errors:
            parts.append("<span style='color:#b71c1c'>" + self.tr("{n} error(s)").format(n=errors) + "</span>")
        if warnings:
            parts.append("<span style='color:#8d5b00'>" + self.tr("{n} warning(s)").format(n=warnings) + "</span>")
        self._set_banner("ok" if ok and not errors else "bad", " · ".join(parts))

        spans_of(packet)
        self.raw.set_packet(packet.raw, packet)
        self._fill_tree(packet, lang)
        self._fill_diagnostics(packet)
        self._set_diag_tab(errors + warnings, len(packet.diagnostics))

    def _fill_tree(self, packet: Packet, lang: str) -> None:
        items: dict[str, QTreeWidgetItem] = {}
        header_root = QTreeWidgetItem([self.tr("Header"), packet.summary(lang), ""])
        header_root.setForeground(1, _DIM)
        f = header_root.font(0)
        f.setBold(True)
        header_root.setFont(0, f)
        self.tree.addTopLevelItem(header_root)
        items["header"] = header_root
        mono = QFont("monospace")
        mono.setStyleHint(QFont.StyleHint.TypeWriter)
        for s in packet.spans or []:
            meta = s.meta if isinstance(s.meta, FieldMeta) else FieldMeta("", "")
            if meta.kind is FieldKind.RESERVED and not any(s.value or b""):
                continue
            parent_path = _parent_path(s.path)
            parent = items.get(parent_path)
            label = meta.label(lang) if not s.path.endswith("]") else ""
            name = _last_name(s.path)
            text = label or name
            if s.group:
                value = ""
                if isinstance(s.value, list):
                    value = self.tr("{n} entries").format(n=len(s.value))
            else:
                value = value_text(meta, s.value, lang)
            item = QTreeWidgetItem([text, value, f"@0x{s.offset:04X} · {s.size}"])
            item.setData(0, PATH_ROLE, s.path)
            item.setToolTip(0, f"{s.path} · {s.wire}")
            item.setToolTip(1, value)
            item.setForeground(2, _DIM)
            item.setFont(2, mono)
            if meta.kind in (FieldKind.COUNT, FieldKind.SIZE) or meta.kind is FieldKind.RESERVED:
                item.setForeground(0, _DIM)
            if parent is None:
                self.tree.addTopLevelItem(item)
            else:
                parent.addChild(item)
            items[s.path] = item
        trailing = packet.body.get("trailing") if isinstance(packet.body, dict) else None
        if trailing:
            self.tree.addTopLevelItem(QTreeWidgetItem([self.tr("trailing bytes"), trailing.hex(" "), ""]))
        if packet.derived:
            d = QTreeWidgetItem([self.tr("derived"), "", ""])
            for k, v in packet.derived.items():
                d.addChild(_derived_item(k, v))
            self.tree.addTopLevelItem(d)
        self.tree.expandAll()
        header_root.setExpanded(False)
        self._fit_columns()

    # the Value column keeps at least this share of the tree's width (the names give way first)
    VALUE_SHARE = 0.42

    def _fit_columns(self) -> None:
        """Field as wide as its names (140…320 px) but never so wide that the values are cut in a
        narrow pane: it gives way to keep `VALUE_SHARE` of the width for the Value column."""
        tree = self.tree
        if tree.topLevelItemCount() == 0:
            return
        want = max(tree.sizeHintForColumn(0), 140)
        room = tree.viewport().width() - tree.header().sectionSize(2)
        cap = max(120, room - int(tree.viewport().width() * self.VALUE_SHARE))
        tree.setColumnWidth(0, min(want, 320, cap))

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        self._fit_columns()

    def _fill_diagnostics(self, packet: Packet) -> None:
        icons = {Severity.ERROR: QStyle.StandardPixmap.SP_MessageBoxCritical,
                 Severity.WARNING: QStyle.StandardPixmap.SP_MessageBoxWarning,
                 Severity.INFO: QStyle.StandardPixmap.SP_MessageBoxInformation}
        names = {Severity.ERROR: self.tr("error"), Severity.WARNING: self.tr("warning"),
                 Severity.INFO: self.tr("info")}
        for d in packet.diagnostics:
            off = "" if d.offset is None else f"0x{d.offset:04X}"
            item = QTreeWidgetItem([names[d.severity], off, f"[{d.code}] {d.message}"])
            item.setIcon(0, self.style().standardIcon(icons[d.severity]))
            item.setToolTip(2, d.message)
            item.setData(0, PATH_ROLE, d.offset)
            self.diagnostics.addTopLevelItem(item)
        self.diagnostics.resizeColumnToContents(0)
        self.diagnostics.resizeColumnToContents(1)

    # slots ------------------------------------------------------------------------------------

    def on_tree_itemClicked(self, item: QTreeWidgetItem, _column: int) -> None:
        path = item.data(0, PATH_ROLE)
        if path:
            self.raw.highlight_path(path)
            self.field_clicked.emit(path)

    def on_tree_currentItemChanged(self, current: QTreeWidgetItem | None, _previous) -> None:
        if current is not None and current.data(0, PATH_ROLE):
            self.raw.highlight_path(current.data(0, PATH_ROLE))

    def on_raw_field_clicked(self, path: str) -> None:
        for item in self._iter_items():
            if item.data(0, PATH_ROLE) == path:
                self.tree.setCurrentItem(item)
                break

    def on_diagnostics_itemClicked(self, item: QTreeWidgetItem, _column: int) -> None:
        off = item.data(0, PATH_ROLE)
        if isinstance(off, int):
            self.raw.hex.set_selection(off, 1)

    def on_tree_customContextMenuRequested(self, pos: QPoint) -> None:
        item = self.tree.itemAt(pos)
        menu = self.plot_menu(item)
        if item is not None:
            menu = menu or QMenu(self.tree)
            copy = menu.addAction(self.tr("Copy value"))
            copy.triggered.connect(lambda _=False, it=item: self.copy_value(it))
        if menu is not None:
            menu.exec(self.tree.viewport().mapToGlobal(pos))

    def copy_value(self, item: QTreeWidgetItem) -> str:
        """Put a row's full value (not the elided text) on the clipboard; returns it."""
        value = item.text(1)  # the whole text: eliding is only how it is painted
        QApplication.clipboard().setText(value)
        return value

    def plot_menu(self, item: QTreeWidgetItem | None) -> QMenu | None:
        """The context menu of a tree row: "Plot this field" where the field is a number of the
        shown reply or push (None elsewhere). Tests trigger its action."""
        packet = self.packet()
        path = item.data(0, PATH_ROLE) if item is not None else None
        if packet is None or packet.command is None or not isinstance(path, str) or not packet.is_reply:
            return None
        ref = plottable(packet.command, path)
        if ref is None:
            return None
        menu = QMenu(self.tree)
        action = menu.addAction(self.tr("Plot this field"))
        action.setObjectName("plotFieldAction")
        action.setToolTip(ref.key)
        action.triggered.connect(lambda _=False, c=packet.command.code, p=ref.path: self.plot_requested.emit(c, p))
        return menu

    def _iter_items(self):
        stack = [self.tree.topLevelItem(i) for i in range(self.tree.topLevelItemCount())]
        while stack:
            it = stack.pop()
            yield it
            stack.extend(it.child(i) for i in range(it.childCount()))

    def find_item(self, path: str) -> QTreeWidgetItem | None:
        """The tree row of span `path` ("body.x"), for tests and linking."""
        return next((it for it in self._iter_items() if it.data(0, PATH_ROLE) == path), None)


def _derived_item(name: str, value) -> QTreeWidgetItem:
    """A derived value as a tree row: lists of members (0x02) by name, one row each."""
    if isinstance(value, list):
        item = QTreeWidgetItem([name, f"{len(value)}", ""])
        for i, v in enumerate(value):
            if isinstance(v, dict) and "name" in v:
                label = f"{v.get('name')}@{v.get('offset', 0)}"
                shown = v.get("value", "")
                child = QTreeWidgetItem([label, str(shown), f"{v.get('length', '')} B" if "length" in v else ""])
                raw = v.get("raw")
                if isinstance(raw, (bytes, bytearray)):
                    child.setToolTip(1, raw.hex(" "))
            else:
                child = QTreeWidgetItem([f"#{i}", v.hex(" ") if isinstance(v, (bytes, bytearray)) else str(v), ""])
            item.addChild(child)
        return item
    return QTreeWidgetItem([name, str(value), ""])


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
