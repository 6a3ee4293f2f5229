"""The built-in simulator from the GUI: start, stop, choose its map and mode, inject faults.

`SimulatorControl` owns the in-process `SimServer` (its own thread, loopback, free ports unless
"standard ports" is set); `SimulatorDialog` edits its settings; `SimulatorMenu` is the
"Simulator" menu of the main window. Map, ready and time scale are remembered in the declared
settings; faults and the number of vehicles are not (a newcomer's next start is a clean simulator
with one vehicle). With `vehicles` > 1 it runs a fleet (`start_fleet`): `server` is vehicle 1 (the
simulator profile's), `fleet` all of them, vehicle 1 first.

Signals (SimulatorControl):
    changed(object)   the running SimServer, or None after it stopped
    message(str)      one line for the status bar (started, stopped, could not start …)
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import (
    QCheckBox, QComboBox, QDialog, QDialogButtonBox, QDoubleSpinBox, QFileDialog, QFormLayout, QGroupBox, QHBoxLayout,
    QLabel, QLineEdit, QMenu, QPushButton, QSpinBox, QToolButton, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.protocol import SPEC_AUTH_CODE
from kctool.resources import resource_path
from kctool.sim import FaultConfig, SimConfig, SimServer, start_fleet
from kctool.ui.live_text import Msg, concat
from kctool.ui.settings import Settings

CTX = "SimulatorControl"  # the catalogue context of SimulatorControl's texts

STANDARD_PORTS = (17800, 17804)
#: how many vehicles the simulator can run at once
MAX_VEHICLES = 8


def demo_map_path() -> Path:
    return resource_path("maps", "demo-warehouse.xmap")


class SimulatorControl(QObject):
    changed = Signal(object)
    message = Signal(object)  # a live_text.Msg (shown again in a new language) or plain text

    def __init__(self, settings: Settings, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.settings = settings
        self._server: SimServer | None = None
        self._fleet: list[SimServer] = []
        self.faults = FaultConfig()
        self.vehicles = 1  # vehicles `start` runs (1..MAX_VEHICLES); this session only

    @property
    def server(self) -> SimServer | None:
        return self._server

    @property
    def fleet(self) -> list[SimServer]:
        """Every running vehicle's server, vehicle 1 (`server`) first; [] when stopped."""
        return list(self._fleet)

    def set_vehicles(self, n: int) -> None:
        """How many vehicles the next `start` runs (clamped to 1..MAX_VEHICLES)."""
        self.vehicles = max(1, min(MAX_VEHICLES, int(n)))

    @property
    def running(self) -> bool:
        return self._server is not None

    def map_path(self) -> Path:
        stored = self.settings.get("simulator/map_path")
        return Path(stored) if stored else demo_map_path()

    def config(self) -> SimConfig:
        scale = self.settings.get("simulator/time_scale")
        auth = parse_auth_code(self.settings.get("simulator/auth_code"))
        return SimConfig(map_path=self.map_path(), ready=self.settings.get("simulator/ready"),
                         time_scale=scale if scale > 0 else 1.0, faults=self.faults,
                         auth_code=auth if isinstance(auth, bytes) else SPEC_AUTH_CODE,
                         accept_any_auth=self.settings.get("simulator/accept_any_auth"))

    def ports(self) -> tuple[int, int]:
        return STANDARD_PORTS if self.settings.get("simulator/standard_ports") else (0, 0)

    def start(self) -> SimServer | None:
        """Start (or restart) with the current settings; None (and a message) if it cannot."""
        self.stop(quiet=True)
        try:
            if self.vehicles > 1:  # each on its own start point and ports
                fleet = start_fleet(self.vehicles, self.config(), ports=list(self.ports()))
            else:
                fleet = [SimServer(self.config(), ports=list(self.ports())).start()]
        except (KctoolError, OSError) as exc:
            self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("SimulatorControl", "Simulator not started: {why}"),
                                  why=str(exc)))
            self.changed.emit(None)
            return None
        self._fleet = fleet
        self._server = server = fleet[0]
        text = Msg(CTX, QT_TRANSLATE_NOOP("SimulatorControl", "Simulator running on {addrs} with map {map}"),
                   addrs=", ".join(f"{h}:{p}" for h, p in server.addresses), map=self.map_path().name)
        if len(fleet) > 1:
            text = concat(text, Msg(CTX, QT_TRANSLATE_NOOP("SimulatorControl", " ({n} vehicles)"), n=len(fleet)))
        self.message.emit(text)
        self.changed.emit(server)
        return server

    def stop(self, quiet: bool = False) -> None:
        if self._server is None:
            return
        fleet, self._fleet, self._server = self._fleet, [], None
        for server in fleet:
            server.stop()
        if not quiet:
            self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("SimulatorControl", "Simulator stopped")))
            self.changed.emit(None)

    def set_faults(self, **changes: float) -> None:
        """drop / duplicate (percent), delay_ms …: applied at once to a running simulator."""
        self.faults = self.faults.changed(**changes)
        for server in self._fleet:
            with server.locked() as sim:
                sim.set_faults(self.faults)

    def set_time_scale(self, factor: float) -> None:
        self.settings.set("simulator/time_scale", float(factor))
        for server in self._fleet:
            server.control(f"time-scale {factor:g}")

    def raise_event(self, code: int, level: int) -> str:
        """Raise a 0xAF abnormal event on every running vehicle (the events dock and the status
        strip show it); returns the simulator's answer ("" when stopped)."""
        answers = [server.control(f"event 0x{code:04X} {level}") for server in self._fleet]
        return answers[0] if answers else ""

    def clear_event(self, code: int | None = None) -> str:
        """Clear one event (`code`) or all of them."""
        line = "clear-events" if code is None else f"clear-event 0x{code:04X}"
        answers = [server.control(line) for server in self._fleet]
        return answers[0] if answers else ""

    def make_ready(self) -> None:
        answers = [server.control("ready") for server in self._fleet]
        if answers:
            self.message.emit(answers[0])


def parse_auth_code(text: str) -> bytes | str:
    """The simulator's authorisation code from the settings field: bytes, or why not (empty:
    the spec's example code)."""
    clean = "".join(text.split()).replace(":", "").replace("-", "")
    if not clean:
        return SPEC_AUTH_CODE
    try:
        code = bytes.fromhex(clean)
    except ValueError:
        return QCoreApplication.translate("SimulatorDialog", "not hex digits")
    if len(code) != len(SPEC_AUTH_CODE):
        return QCoreApplication.translate("SimulatorDialog", "{n} bytes; the code is 16 (32 hex digits)").format(
            n=len(code))
    return code


class SimulatorDialog(QDialog):
    """Map, ready, time scale, ports; faults (drop / delay / duplicate) applied live."""

    def __init__(self, control: SimulatorControl, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("simulatorDialog")
        self.setWindowTitle(self.tr("Built-in simulator"))
        self.control = control
        s = control.settings
        self.map_edit = QLineEdit(s.get("simulator/map_path"))
        self.map_edit.setPlaceholderText(self.tr("demo warehouse (bundled)"))
        browse = QToolButton()
        browse.setText("…")
        browse.clicked.connect(self.on_browse_clicked)
        map_row = QHBoxLayout()
        map_row.addWidget(self.map_edit, 1)
        map_row.addWidget(browse)
        self.ready_check = QCheckBox(self.tr("Start ready (automatic mode, position confirmed)"))
        self.ready_check.setChecked(s.get("simulator/ready"))
        self.scale_spin = QDoubleSpinBox()
        self.scale_spin.setRange(0.1, 100.0)
        self.scale_spin.setDecimals(1)
        self.scale_spin.setSuffix(" ×")
        self.scale_spin.setValue(s.get("simulator/time_scale"))
        self.scale_spin.setToolTip(self.tr("Simulated seconds per real second (motion, battery, actions)"))
        self.ports_check = QCheckBox(self.tr("Listen on 17800 / 17804 (else free ports)"))
        self.ports_check.setChecked(s.get("simulator/standard_ports"))
        self.vehicles_spin = QSpinBox()
        self.vehicles_spin.setRange(1, MAX_VEHICLES)
        self.vehicles_spin.setValue(control.vehicles)
        self.vehicles_spin.setToolTip(self.tr(
            "Vehicles on the map, each on its own start point and ports; vehicle 1 is the simulator "
            "profile's, the others are watched on the map (status only)"))
        self.auth_edit = QLineEdit(s.get("simulator/auth_code"))
        self.auth_edit.setObjectName("simAuthCode")
        self.auth_edit.setPlaceholderText(SPEC_AUTH_CODE.hex().upper())
        self.auth_edit.setToolTip(self.tr(
            "The authorisation code the simulator expects (32 hex digits); empty: the spec's example "
            "code. The simulator profile's code must be the same, unless any code is accepted."))
        self.auth_edit.textChanged.connect(self.on_auth_edit_text_changed)
        self.auth_error = QLabel()
        self.auth_error.setObjectName("errorLabel")
        self.any_auth_check = QCheckBox(self.tr("Accept any authorisation code (replies repeat it)"))
        self.any_auth_check.setObjectName("simAcceptAnyAuth")
        self.any_auth_check.setChecked(s.get("simulator/accept_any_auth"))
        form = QFormLayout()
        form.addRow(self.tr("Map"), map_row)
        form.addRow("", self.ready_check)
        form.addRow(self.tr("Authorisation code"), self.auth_edit)
        form.addRow("", self.auth_error)
        form.addRow("", self.any_auth_check)
        form.addRow(self.tr("Time scale"), self.scale_spin)
        form.addRow("", self.ports_check)
        form.addRow(self.tr("Vehicles"), self.vehicles_spin)

        f = control.faults
        self.drop_spin = self._percent(f.drop)
        self.duplicate_spin = self._percent(f.duplicate)
        self.delay_spin = QSpinBox()
        self.delay_spin.setRange(0, 10000)
        self.delay_spin.setSingleStep(50)
        self.delay_spin.setSuffix(" ms")
        self.delay_spin.setValue(int(f.delay_ms))
        for w in (self.drop_spin, self.duplicate_spin, self.delay_spin):
            w.valueChanged.connect(self.on_fault_changed)
        faults = QGroupBox(self.tr("Faults (applied at once)"))
        ff = QFormLayout(faults)
        ff.addRow(self.tr("Drop replies"), self.drop_spin)
        ff.addRow(self.tr("Delay replies"), self.delay_spin)
        ff.addRow(self.tr("Duplicate replies"), self.duplicate_spin)

        events = self._events_group()
        self.state_label = QLabel()
        self.state_label.setObjectName("dimLabel")
        self.state_label.setWordWrap(True)
        self.start_button = QPushButton()
        self.start_button.clicked.connect(self.on_start_button_clicked)
        self.stop_button = QPushButton(self.tr("Stop"))
        self.stop_button.clicked.connect(self.on_stop_button_clicked)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.addButton(self.start_button, QDialogButtonBox.ButtonRole.ActionRole)
        buttons.addButton(self.stop_button, QDialogButtonBox.ButtonRole.ActionRole)
        buttons.rejected.connect(self.reject)
        lay = QVBoxLayout(self)
        lay.addLayout(form)
        lay.addWidget(faults)
        lay.addWidget(events)
        lay.addWidget(self.state_label)
        lay.addWidget(buttons)
        control.changed.connect(self.on_control_changed)
        self.on_control_changed(control.server)
        self.on_auth_edit_text_changed(self.auth_edit.text())

    def _events_group(self) -> QGroupBox:
        """Raise / clear a 0xAF abnormal event (codes and levels from the registry)."""
        from kctool.protocol.events import EVENT_CODES, EVENT_LEVELS
        from kctool.ui import i18n

        lang = i18n.lang()
        self.event_combo = QComboBox()
        self.event_combo.setObjectName("simEventCode")
        for c in EVENT_CODES:
            if c.code:
                self.event_combo.addItem(f"0x{c.code:04X} {c.label(lang)}", c.code)
        self.level_combo = QComboBox()
        for c in EVENT_LEVELS:
            self.level_combo.addItem(c.label(lang), c.code)
        self.level_combo.setCurrentIndex(self.level_combo.count() - 1)
        self.raise_event_button = QPushButton(self.tr("Raise"))
        self.raise_event_button.clicked.connect(lambda: self.control.raise_event(
            self.event_combo.currentData(), self.level_combo.currentData()))
        self.clear_event_button = QPushButton(self.tr("Clear all"))
        self.clear_event_button.clicked.connect(lambda: self.control.clear_event())
        box = QGroupBox(self.tr("Events (0xAF)"))
        row = QHBoxLayout(box)
        row.addWidget(self.event_combo, 1)
        row.addWidget(self.level_combo)
        row.addWidget(self.raise_event_button)
        row.addWidget(self.clear_event_button)
        return box

    @staticmethod
    def _percent(value: float) -> QDoubleSpinBox:
        w = QDoubleSpinBox()
        w.setRange(0.0, 100.0)
        w.setDecimals(0)
        w.setSingleStep(5)
        w.setSuffix(" %")
        w.setValue(value)
        return w

    def apply_settings(self) -> None:
        s = self.control.settings
        s.set("simulator/map_path", self.map_edit.text().strip())
        s.set("simulator/ready", self.ready_check.isChecked())
        s.set("simulator/standard_ports", self.ports_check.isChecked())
        s.set("simulator/auth_code", self.auth_edit.text().strip())
        s.set("simulator/accept_any_auth", self.any_auth_check.isChecked())
        self.control.set_vehicles(self.vehicles_spin.value())
        self.control.set_time_scale(self.scale_spin.value())

    def on_browse_clicked(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Simulator map"), str(self.control.map_path().parent),
                                              self.tr("Maps (*.xmap *.xml);;All files (*)"))
        if path:
            self.map_edit.setText(path)

    def on_fault_changed(self, *_args) -> None:
        self.control.set_faults(drop=self.drop_spin.value(), duplicate=self.duplicate_spin.value(),
                                delay_ms=float(self.delay_spin.value()))

    def on_auth_edit_text_changed(self, text: str) -> None:
        """A code that is not 16 bytes of hex is marked with its reason and blocks Start."""
        why = parse_auth_code(text)
        ok = isinstance(why, bytes)
        self.auth_error.setText("" if ok else self.tr("Authorisation code: {why}").format(why=why))
        self.auth_error.setVisible(not ok)
        self.start_button.setEnabled(ok)

    def on_start_button_clicked(self) -> None:
        if not isinstance(parse_auth_code(self.auth_edit.text()), bytes):
            return
        self.apply_settings()
        self.control.start()

    def on_stop_button_clicked(self) -> None:
        self.control.stop()

    def on_control_changed(self, server) -> None:
        self.start_button.setText(self.tr("Restart") if server is not None else self.tr("Start"))
        self.stop_button.setEnabled(server is not None)
        if server is None:
            self.state_label.setText(self.tr("Stopped."))
        else:
            self.state_label.setText(self.tr("Running on {addrs} · map {map}").format(
                addrs=", ".join(f"{h}:{p}" for h, p in server.addresses),
                map=Path(server.config.map_path).name if server.config.map_path else "demo"))


class SimulatorMenu(QMenu):
    """Simulator ▸ Start / Stop / Restart / Make ready / Settings…"""

    def __init__(self, control: SimulatorControl, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("simulatorMenu")
        self.control = control
        self.start_action = QAction(self)
        self.start_action.triggered.connect(self.on_start_action_triggered)
        self.stop_action = QAction(self)
        self.stop_action.triggered.connect(self.on_stop_action_triggered)
        self.ready_action = QAction(self)
        self.ready_action.triggered.connect(self.on_ready_action_triggered)
        self.settings_action = QAction(self)
        self.settings_action.triggered.connect(self.on_settings_action_triggered)
        self.addActions([self.start_action, self.stop_action])
        self.addSeparator()
        self.addAction(self.ready_action)
        self.addSeparator()
        self.addAction(self.settings_action)
        self.dialog: SimulatorDialog | None = None
        control.changed.connect(self.on_control_changed)
        self.retranslate()

    def retranslate(self, *_args) -> None:
        self.setTitle(self.tr("&Simulator"))
        running = self.control.running
        self.start_action.setText(self.tr("&Restart simulator") if running else self.tr("&Start simulator"))
        self.stop_action.setText(self.tr("S&top simulator"))
        self.stop_action.setEnabled(running)
        self.ready_action.setText(self.tr("Make &ready (automatic, localised)"))
        self.ready_action.setEnabled(running)
        self.settings_action.setText(self.tr("Simulator &settings…"))

    def on_control_changed(self, _server) -> None:
        self.retranslate()

    def on_start_action_triggered(self) -> None:
        self.control.start()

    def on_stop_action_triggered(self) -> None:
        self.control.stop()

    def on_ready_action_triggered(self) -> None:
        self.control.make_ready()

    def on_settings_action_triggered(self) -> None:
        if self.dialog is None:
            self.dialog = SimulatorDialog(self.control, self.parentWidget())
        self.dialog.show()
        self.dialog.raise_()
