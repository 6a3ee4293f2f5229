"""The traffic log's detail pane: one logged datagram, already decoded by the model.

A banner (direction, endpoint, command, sequence, exec code, RTT or what the anomaly was) above
the reply panel's Fields / Raw / Diagnostics tabs, reused as they are.
"""

from __future__ import annotations

from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QLabel, QStackedWidget, QVBoxLayout, QWidget

from kctool.protocol.codec import Packet
from kctool.protocol.header import ExecCode
from kctool.ui import i18n
from kctool.ui.reply.panel import ReplyPanel
from kctool.ui.traffic.model import Direction, TrafficLogModel, TrafficRow


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


class PacketDetail(QWidget):
    """Shows the row selected in the log (`show_row`) or a hint (`clear`).

    Signals: plot_requested(int, str): "Plot this field" in the decoded tree (command code, path)."""

    plot_requested = Signal(int, str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._shown: tuple[TrafficRow, Packet, TrafficLogModel] | None = None
        self.hint = QLabel()
        self.hint.setObjectName("dimLabel")
        self.hint.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.hint.setWordWrap(True)
        self.banner: QLabel | None = None  # built on the first selection: startup stays cheap
        self.panel: ReplyPanel | None = None
        self.stack = QStackedWidget()
        self.stack.addWidget(self.hint)
        outer = QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        outer.addWidget(self.stack)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def row(self) -> TrafficRow | None:
        return self._shown[0] if self._shown else None

    def packet(self) -> Packet | None:
        return self._shown[1] if self._shown else None

    def clear(self) -> None:
        self._shown = None
        if self.panel is not None:
            self.panel.clear()
        self.stack.setCurrentIndex(0)

    def _build(self) -> None:
        self.banner = QLabel()
        self.banner.setObjectName("trafficBanner")
        self.banner.setWordWrap(True)
        self.banner.setTextFormat(Qt.TextFormat.RichText)
        self.banner.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.panel = ReplyPanel()
        self.panel.title.hide()  # our banner says more than "Reply" (requests and anomalies too)
        self.panel.plot_requested.connect(self.plot_requested)
        self.panel.banner.hide()
        page = QWidget()
        lay = QVBoxLayout(page)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(4)
        lay.addWidget(self.banner)
        lay.addWidget(self.panel, 1)
        self.stack.addWidget(page)

    def show_row(self, row: TrafficRow, packet: Packet, model: TrafficLogModel) -> None:
        """`packet`: the row decoded with spans (``model.packet(row)``)."""
        if self.panel is None:
            self._build()
        self._shown = (row, packet, model)
        self.panel.show_reply(packet, row.rtt_ms)
        self._render_banner()
        self.stack.setCurrentIndex(1)

    def retranslate(self, *_args) -> None:
        self.hint.setText(self.tr("Select a row to see its datagram decoded field by field."))
        if self._shown is not None:
            self._render_banner()

    def _render_banner(self) -> None:
        row, packet, model = self._shown
        arrow = {Direction.SENT: "→", Direction.RECEIVED: "←", Direction.ANOMALY: "⚠"}[row.direction]
        if row.direction is Direction.SENT:
            where = self.tr("sent to {endpoint}").format(endpoint=row.endpoint)
        elif row.direction is Direction.RECEIVED:
            where = self.tr("received from {endpoint}").format(endpoint=row.endpoint)
        else:
            where = self.tr("from {endpoint}").format(endpoint=row.endpoint)
        parts = [f"{arrow} " + _esc(where) + f" · {_esc(model.wall_time_text(row))}"]
        head = []
        if row.code is not None:
            head.append(f"<b>{_esc(model.command_text(row.code))}</b>")
        if row.sequence is not None:
            head.append(self.tr("sequence {seq}").format(seq=row.sequence))
        if row.direction is Direction.SENT and row.attempt > 1:
            head.append(self.tr("attempt {n}").format(n=row.attempt))
        if row.exec_code is not None:
            colour = "#1b5e20" if row.exec_code == ExecCode.OK else "#b71c1c"
            head.append(f"<span style='color:{colour}'><b>" + self.tr("exec 0x{code:02X}").format(
                code=row.exec_code) + f" · {_esc(packet.exec_meaning(i18n.lang()))}</b></span>")
        if row.rtt is not None:
            head.append(self.tr("RTT {ms} ms").format(ms=f"{row.rtt * 1000:.1f}"))
        errors = len(packet.errors())
        if errors:
            head.append("<span style='color:#b71c1c'>" + self.tr("{n} error(s)").format(n=errors) + "</span>")
        if head:
            parts.append(" · ".join(head))
        if row.direction is Direction.ANOMALY:
            parts.append("<span style='color:#8d5b00'><b>" + _esc(model.anomaly_text(row)) + "</b></span>")
        self.banner.setText("<br>".join(parts))
