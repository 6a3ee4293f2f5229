"""The "advanced" popup of the connection bar: host:port for each of the six command groups,
the one-host and split-units presets, timeout and read retries."""

from __future__ import annotations

from dataclasses import replace

from PySide6.QtWidgets import (
    QDialog, QDialogButtonBox, QFormLayout, QHBoxLayout, QHeaderView, QLabel, QPushButton, QSpinBox,
    QTableWidget, QTableWidgetItem, QVBoxLayout, QWidget,
)

from kctool.errors import LocalProtocolError
from kctool.protocol.registry import ServiceGroup
from kctool.session.profile import DEFAULT_PORT, ConnectionProfile, Endpoint
from kctool.ui import i18n

GROUPS = list(ServiceGroup)


def split_hosts(host: str) -> tuple[str, str]:
    """The field's split layout next to `host`: (x.x.x.178, x.x.x.200)."""
    parts = host.split(".")
    prefix = ".".join(parts[:3]) if len(parts) == 4 and all(p.isdigit() for p in parts) else "192.168.100"
    return f"{prefix}.178", f"{prefix}.200"


class EndpointsDialog(QDialog):
    """Edits a copy of a profile; `profile()` returns the result after accept (or raises
    LocalProtocolError for a bad host or port)."""

    def __init__(self, profile: ConnectionProfile, *, read_only: bool = False, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("endpointsDialog")
        self.setWindowTitle(self.tr("Endpoints — {name}").format(name=profile.name))
        self._base = profile
        lang = i18n.lang()
        self.table = QTableWidget(len(GROUPS), 2)
        self.table.setHorizontalHeaderLabels([self.tr("Host"), self.tr("Port")])
        self.table.setVerticalHeaderLabels([g.label(lang) for g in GROUPS])
        self.table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        self.table.horizontalHeader().setSectionResizeMode(1, QHeaderView.ResizeMode.ResizeToContents)
        for row, g in enumerate(GROUPS):
            ep = profile.endpoints[g]
            self.table.setItem(row, 0, QTableWidgetItem(ep.host))
            self.table.setItem(row, 1, QTableWidgetItem(str(ep.port)))
        self.one_host_button = QPushButton(self.tr("All on one host (:17800)"))
        self.one_host_button.setToolTip(self.tr("The spec's layout: every command group on the laser row's host, port 17800"))
        self.one_host_button.clicked.connect(self.on_one_host_button_clicked)
        self.split_button = QPushButton(self.tr("Split units (.178:17804 / .200:17800)"))
        self.split_button.setToolTip(self.tr("Field vehicles: laser navigation and dispatch on the navigation unit "
                                             "x.x.x.178:17804, QR, magnetic, variables and traffic on the logic unit "
                                             "x.x.x.200:17800"))
        self.split_button.clicked.connect(self.on_split_button_clicked)
        presets = QHBoxLayout()
        presets.addWidget(self.one_host_button)
        presets.addWidget(self.split_button)
        presets.addStretch(1)

        self.timeout_spin = QSpinBox()
        self.timeout_spin.setRange(50, 60000)
        self.timeout_spin.setSingleStep(100)
        self.timeout_spin.setSuffix(" ms")
        self.timeout_spin.setValue(profile.timeout_ms)
        self.retries_spin = QSpinBox()
        self.retries_spin.setRange(0, 10)
        self.retries_spin.setValue(profile.read_retries)
        self.retries_spin.setToolTip(self.tr("Automatic retries for read-only queries; motion and write "
                                             "commands are never retried"))
        form = QFormLayout()
        form.addRow(self.tr("Reply timeout"), self.timeout_spin)
        form.addRow(self.tr("Read retries"), self.retries_spin)
        self.error_label = QLabel()
        self.error_label.setObjectName("errorLabel")
        self.error_label.setWordWrap(True)
        self.error_label.hide()
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        self.buttons.accepted.connect(self.on_buttons_accepted)
        self.buttons.rejected.connect(self.reject)
        lay = QVBoxLayout(self)
        if read_only:
            note = QLabel(self.tr("The built-in simulator's endpoints follow its ports."))
            note.setObjectName("dimLabel")
            lay.addWidget(note)
            self.table.setEnabled(False)
            self.one_host_button.setEnabled(False)
            self.split_button.setEnabled(False)
        lay.addWidget(self.table, 1)
        lay.addLayout(presets)
        lay.addLayout(form)
        lay.addWidget(self.error_label)
        lay.addWidget(self.buttons)
        self.resize(520, 400)

    def _set_row(self, row: int, host: str, port: int) -> None:
        self.table.item(row, 0).setText(host)
        self.table.item(row, 1).setText(str(port))

    def on_one_host_button_clicked(self) -> None:
        host = self.table.item(GROUPS.index(ServiceGroup.LASER), 0).text().strip()
        for row in range(len(GROUPS)):
            self._set_row(row, host, DEFAULT_PORT)

    def on_split_button_clicked(self) -> None:
        base = self.table.item(GROUPS.index(ServiceGroup.LASER), 0).text().strip()
        split = ConnectionProfile.split_units(*split_hosts(base))
        for row, g in enumerate(GROUPS):
            ep = split.endpoints[g]
            self._set_row(row, ep.host, ep.port)

    def profile(self) -> ConnectionProfile:
        eps = {}
        for row, g in enumerate(GROUPS):
            host = self.table.item(row, 0).text().strip()
            port_text = self.table.item(row, 1).text().strip()
            try:
                port = int(port_text)
            except ValueError:
                raise LocalProtocolError(f"{g.en}: port {port_text!r} is not a number") from None
            eps[g] = Endpoint(host, port)
        return replace(self._base, endpoints=eps, timeout_ms=self.timeout_spin.value(),
                       read_retries=self.retries_spin.value())

    def on_buttons_accepted(self) -> None:
        try:
            self.profile()
        except LocalProtocolError as exc:
            self.error_label.setText(str(exc))
            self.error_label.show()
            return
        self.accept()
