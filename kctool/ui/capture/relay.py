"""A relay session in the GUI: `kctool.relay.UdpRelay` in its own thread, what passes shown in
the traffic log, map and live values through a `CaptureSource`, findings in the dialog."""

from __future__ import annotations

import time
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal
from PySide6.QtWidgets import (
    QDialogButtonBox, QFormLayout, QLabel, QLineEdit, QListWidget, QPushButton, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.relay import Finding, Passed, UdpRelay
from kctool.ui import i18n
from kctool.ui.capture.source import CaptureSource
from kctool.ui.live_text import Msg, render


class RelaySession(QObject):
    """Relays in a thread; `event` carries its Passed/Finding events into the GUI thread."""

    event = Signal(object)
    finding = Signal(object)

    def __init__(self, pairs: list, source: CaptureSource, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.source = source
        self.relay = UdpRelay(pairs, on_event=self.event.emit)  # raises KctoolError if a port is taken
        self.event.connect(self.on_event)
        self.findings: list[Finding] = []
        self.relay.start()

    @property
    def addresses(self) -> list[tuple[str, int]]:
        return self.relay.addresses

    def on_event(self, ev: Any) -> None:
        if isinstance(ev, Passed):
            if ev.record is not None:
                self.source.deliver(ev.record, time.monotonic())
        elif isinstance(ev, Finding):
            self.findings.append(ev)
            self.finding.emit(ev)

    def stop(self):
        summary = self.relay.stop()
        self.relay.close()
        return summary


def _hostport(text: str) -> tuple[str, int] | None:
    host, sep, port = text.strip().rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 <= int(port) <= 65535:
        return None
    return host, int(port)


class RelayDialog(QWidget):
    """Listen/forward addresses, Start/Stop, the findings as they come."""

    def __init__(self, source: CaptureSource, parent: QWidget | None = None) -> None:
        from PySide6.QtCore import Qt

        super().__init__(parent, Qt.WindowType.Window)
        self.setObjectName("RelayDialog")
        self.source = source
        self.session: RelaySession | None = None
        self.listen_edit = QLineEdit("0.0.0.0:17800")
        self.to_edit = QLineEdit("127.0.0.1:17801")
        self.start_button = QPushButton()
        self.start_button.clicked.connect(self.on_start_button_clicked)
        self.status_label = QLabel()
        self.status_label.setWordWrap(True)
        self.findings = QListWidget()
        self._shown: list[Finding] = []  # the findings listed, shown again in a new language
        self._status: Msg | str | None = None  # the status line while relaying or after, as its record
        self.listen_edit.textChanged.connect(self.on_edit_textChanged)
        self.to_edit.textChanged.connect(self.on_edit_textChanged)
        form = QFormLayout()
        self.listen_label, self.to_label = QLabel(), QLabel()
        form.addRow(self.listen_label, self.listen_edit)
        form.addRow(self.to_label, self.to_edit)
        buttons = QDialogButtonBox()
        buttons.addButton(self.start_button, QDialogButtonBox.ButtonRole.ActionRole)
        lay = QVBoxLayout(self)
        lay.addLayout(form)
        lay.addWidget(buttons)
        lay.addWidget(self.status_label)
        lay.addWidget(self.findings, 1)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *_a: Any) -> None:
        self.setWindowTitle(self.tr("Relay session"))
        self.listen_label.setText(self.tr("Listen on (dispatcher side)"))
        self.to_label.setText(self.tr("Forward to (vehicle)"))
        self.start_button.setText(self.tr("Stop relay") if self.session else self.tr("Start relay"))
        self.on_edit_textChanged("")
        if self._status is not None:
            self.status_label.setText(render(self._status))
        for i, f in enumerate(self._shown):
            self.findings.item(i).setText(self.finding_text(f))

    def problem(self) -> str:
        """Why Start is refused (empty when the addresses are valid)."""
        for edit, what in ((self.listen_edit, self.tr("Listen on")), (self.to_edit, self.tr("Forward to"))):
            if _hostport(edit.text()) is None:
                return self.tr("{what}: “{text}” is not HOST:PORT").format(what=what, text=edit.text())
        return ""

    def on_edit_textChanged(self, _t: str) -> None:
        if self.session is None:
            why = self.problem()
            self.start_button.setEnabled(not why)
            if why or self._status is None:
                self._status = None
                self.status_label.setText(why)

    def on_start_button_clicked(self) -> None:
        if self.session is not None:
            self.stop()
            return
        pairs = [(_hostport(self.listen_edit.text()), _hostport(self.to_edit.text()))]
        try:
            self.session = RelaySession(pairs, self.source, self)
        except KctoolError as exc:
            self._status = Msg.plain(str(exc))
            self.status_label.setText(str(exc))
            return
        self.session.finding.connect(self.on_session_finding)
        self.findings.clear()
        self._shown = []
        a = self.session.addresses[0]
        self._status = Msg("RelayDialog", QT_TRANSLATE_NOOP("RelayDialog", "Relaying {a} ⇄ {b}"), a=f"{a[0]}:{a[1]}",
                           b=self.to_edit.text())
        self.listen_edit.setEnabled(False)
        self.to_edit.setEnabled(False)
        self.retranslate()

    def finding_text(self, f: Finding) -> str:
        """The side, rule and detail in the GUI's language."""
        sides = {"dispatcher": self.tr("dispatcher"), "vehicle": self.tr("vehicle")}
        rules = {"too-fast": self.tr("requests faster than 50 ms"),
                 "sequence-reused": self.tr("sequence number reused while open"),
                 "reply-not-awaited": self.tr("reply not waited for"),
                 "subscription-expired": self.tr("subscription not renewed before expiry"),
                 "order-sequence": self.tr("order sequence does not continue"),
                 "data-length": self.tr("data_length mismatch"),
                 "unmatched-reply": self.tr("reply to no request")}
        return self.tr("[{side}] {rule}: {detail}").format(
            side=sides.get(f.side, f.side), rule=rules.get(f.rule, f.rule), detail=render(f.text))

    def on_session_finding(self, f: Finding) -> None:
        self._shown.append(f)
        self.findings.addItem(self.finding_text(f))

    def stop(self) -> None:
        if self.session is None:
            return
        summary = self.session.stop()
        self.session = None
        self.listen_edit.setEnabled(True)
        self.to_edit.setEnabled(True)
        self._status = Msg.plain(" · ".join(summary.lines()))
        self.retranslate()

    def closeEvent(self, event) -> None:  # noqa: N802
        self.stop()
        super().closeEvent(event)
