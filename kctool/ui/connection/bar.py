"""The connection bar at the top of the main window: which vehicle, how to reach it, how it is doing.

    [profile ▾][⋯] [host:port][⚙] Auth [●●●●][eye] Pacing [100 ms] [any adapter ▾] ● 3.2 ms [Doctor] [Disarmed]

The bar edits the selected profile in the `ProfileStore` (each field when its edit is finished)
and shows what the controller tells it: the status light (`set_status`) and arming (`set_armed`).
It never touches the session: the controller listens to the store.

Signals:
    arm_toggled(bool)     the Armed button was pressed (the controller decides and calls set_armed)
    doctor_requested()    the Doctor button
    message(object)       something for the status bar (a refused edit …): a Msg or plain text
"""

from __future__ import annotations

import re
from dataclasses import replace

from PySide6.QtCore import QT_TRANSLATE_NOOP, QPointF, Qt, QTimer, Signal
from PySide6.QtGui import QColor, QIcon, QPainter, QPainterPath, QPen, QPixmap
from PySide6.QtWidgets import (
    QComboBox, QHBoxLayout, QInputDialog, QLabel, QLineEdit, QMenu, QMessageBox, QPushButton, QSizePolicy,
    QSpinBox, QStyle, QStyleOptionFrame, QToolButton, QWidget,
)

from kctool.errors import LocalProtocolError
from kctool.protocol.registry import ServiceGroup
from kctool.session.profile import MAX_PACING_MS, MIN_PACING_MS, ConnectionProfile, Endpoint
from kctool.ui import i18n
from kctool.ui.connection.endpoints import EndpointsDialog
from kctool.ui.connection.network import LocalAddress, local_ipv4
from kctool.ui.connection.profiles import SIMULATOR_KEY, ProfileStore
from kctool.ui.live_text import Msg, render

AUTH_RE = re.compile(r"^[0-9A-Fa-f]{32}$")
IDLE, GOOD, AMBER, RED = "idle", "ok", "warn", "error"

#: the bar's own looks (to be merged into kctool/ui/style.py by its owner)
STYLESHEET = """
QPushButton#armButton { padding: 4px 12px; border: 1px solid #90a4ae; border-radius: 4px; background: #eceff1;
    color: #37474f; font-weight: 600; }
QPushButton#armButton:checked { background: #c62828; color: white; border-color: #8e0000; }
QPushButton#armButton:disabled { color: #90a4ae; background: #f3f5f8; }
QLabel#statusLight { font-size: 18px; padding: 0 2px; color: #9e9e9e; }
QLabel#statusLight[state="ok"] { color: #2e7d32; }
QLabel#statusLight[state="warn"] { color: #f9a825; }
QLabel#statusLight[state="error"] { color: #d32f2f; }
QLineEdit[invalid="true"] { border: 1px solid #d32f2f; background: #ffebee; }
QLabel#barLabel { color: #6b7280; }
"""


def parse_auth(text: str) -> bytes:
    """32 hex digits (spaces, ``:`` and ``-`` allowed between them) → 16 bytes."""
    t = re.sub(r"[\s:\-]", "", text)
    if not AUTH_RE.match(t):
        raise LocalProtocolError(f"the auth code must be 32 hex digits; this has {len(t)} "
                                 + ("characters" if not re.fullmatch(r"[0-9A-Fa-f]*", t) else "digits"))
    return bytes.fromhex(t)


def endpoints_summary(profile: ConnectionProfile) -> tuple[str, bool]:
    """(text, uniform): "host:port" when every group shares one endpoint; else the distinct
    ones, the navigation (laser) unit first, ports of one host folded and a shared /24 prefix
    written once: "127.0.0.1:41000/41001", "192.168.100.178:17804 | .200:17800"."""
    first = [profile.endpoints[ServiceGroup.LASER]] if ServiceGroup.LASER in profile.endpoints else []
    distinct = list(dict.fromkeys(first + list(profile.endpoints.values())))
    by_host: dict[str, list[int]] = {}
    for e in distinct:
        by_host.setdefault(e.host, []).append(e.port)
    parts, prefix = [], None
    for h, ports in by_host.items():
        octets = h.split(".")
        shown = h
        if len(octets) == 4 and prefix is not None and octets[:3] == prefix:
            shown = "." + octets[3]
        elif prefix is None and len(octets) == 4:
            prefix = octets[:3]
        parts.append(f"{shown}:{'/'.join(map(str, ports))}")
    return " | ".join(parts), len(distinct) == 1


def eye_icon(colour: str = "#455a64") -> QIcon:
    """An eye drawn with QPainter (emoji fonts are missing on many commissioning laptops)."""
    pm = QPixmap(20, 20)
    pm.fill(Qt.GlobalColor.transparent)
    p = QPainter(pm)
    p.setRenderHint(QPainter.RenderHint.Antialiasing)
    p.setPen(QPen(QColor(colour), 1.6))
    path = QPainterPath()
    path.moveTo(2, 10)
    path.quadTo(10, 2, 18, 10)
    path.quadTo(10, 18, 2, 10)
    p.drawPath(path)
    p.setBrush(QColor(colour))
    p.drawEllipse(QPointF(10, 10), 2.8, 2.8)
    p.end()
    return QIcon(pm)


class ConnectionBar(QWidget):
    arm_toggled = Signal(bool)
    doctor_requested = Signal()
    message = Signal(object)  # a live_text.Msg (shown again in a new language) or plain text

    def __init__(self, store: ProfileStore, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("connectionBar")
        self.setStyleSheet(STYLESHEET)
        self.store = store
        self._filling = False
        self._status: tuple[str, str] = (IDLE, "")
        self._short = ""

        self.profile_combo = QComboBox()
        self.profile_combo.setMinimumContentsLength(12)
        self.profile_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.profile_combo.activated.connect(self.on_profile_combo_activated)
        self.manage_button = QToolButton()
        self.manage_button.setText("⋯")
        self.manage_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.manage_menu = QMenu(self)
        self.new_action = self.manage_menu.addAction("", self.on_new_action_triggered)
        self.duplicate_action = self.manage_menu.addAction("", self.on_duplicate_action_triggered)
        self.rename_action = self.manage_menu.addAction("", self.on_rename_action_triggered)
        self.manage_menu.addSeparator()
        self.delete_action = self.manage_menu.addAction("", self.on_delete_action_triggered)
        self.manage_button.setMenu(self.manage_menu)

        self.target_edit = _FitLineEdit()
        self.target_edit.setMinimumWidth(120)  # show_whole widens it to its text
        self.target_edit.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.target_edit.editingFinished.connect(self.on_target_edit_editingFinished)
        self.endpoints_button = QToolButton()
        self.endpoints_button.setText("⚙")
        self.endpoints_button.clicked.connect(self.on_endpoints_button_clicked)

        self.auth_label = QLabel()
        self.auth_label.setObjectName("barLabel")
        self.auth_edit = QLineEdit()
        self.auth_edit.setEchoMode(QLineEdit.EchoMode.Password)
        self.auth_edit.setMinimumWidth(76)
        self.auth_edit.setMaximumWidth(130)
        self.auth_edit.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.auth_edit.setMaxLength(64)
        self.auth_edit.textEdited.connect(self.on_auth_edit_textEdited)
        self.auth_edit.editingFinished.connect(self.on_auth_edit_editingFinished)
        self.eye_button = QToolButton()
        self.eye_button.setIcon(eye_icon())
        self.eye_button.setCheckable(True)
        self.eye_button.toggled.connect(self.on_eye_button_toggled)

        self.pacing_label = QLabel()
        self.pacing_label.setObjectName("barLabel")
        self.pacing_spin = QSpinBox()
        self.pacing_spin.setRange(MIN_PACING_MS, MAX_PACING_MS)
        self.pacing_spin.setSingleStep(10)
        self.pacing_spin.setSuffix(" ms")
        self.pacing_spin.valueChanged.connect(self.on_pacing_spin_valueChanged)
        self._pacing_timer = QTimer(self)
        self._pacing_timer.setSingleShot(True)
        self._pacing_timer.setInterval(400)
        self._pacing_timer.timeout.connect(self.on_pacing_timer_timeout)

        self.adapter_combo = QComboBox()
        self.adapter_combo.setMinimumContentsLength(9)
        self.adapter_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.adapter_combo.activated.connect(self.on_adapter_combo_activated)

        self.status_light = QLabel("●")
        self.status_light.setObjectName("statusLight")
        self.status_text = QLabel()
        self.status_text.setObjectName("barLabel")
        self.status_text.setMinimumWidth(56)
        self.doctor_button = QToolButton()
        self.doctor_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
        self.doctor_button.clicked.connect(self.doctor_requested)
        self.arm_button = QPushButton()
        self.arm_button.setObjectName("armButton")
        self.arm_button.setCheckable(True)
        self.arm_button.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.arm_button.clicked.connect(self.on_arm_button_clicked)

        lay = QHBoxLayout(self)
        lay.setContentsMargins(4, 2, 4, 2)
        lay.setSpacing(4)
        lay.addWidget(self.profile_combo)
        lay.addWidget(self.manage_button)
        lay.addSpacing(4)
        for w in (self.target_edit, self.endpoints_button):
            lay.addWidget(w)
        lay.addSpacing(4)
        for w in (self.auth_label, self.auth_edit, self.eye_button):
            lay.addWidget(w)
        lay.addSpacing(4)
        lay.addWidget(self.pacing_label)
        lay.addWidget(self.pacing_spin)
        lay.addSpacing(4)
        lay.addWidget(self.adapter_combo)
        lay.addSpacing(4)
        lay.addWidget(self.status_light)
        lay.addWidget(self.status_text)
        lay.addWidget(self.doctor_button)
        lay.addSpacing(4)
        lay.addWidget(self.arm_button)

        store.profiles_changed.connect(self.refresh)
        store.current_changed.connect(self.refresh)
        store.profile_updated.connect(self.on_store_profile_updated)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    # public -----------------------------------------------------------------------------------

    def retranslate(self, *_args) -> None:
        self.new_action.setText(self.tr("&New profile…"))
        self.duplicate_action.setText(self.tr("D&uplicate…"))
        self.rename_action.setText(self.tr("&Rename…"))
        self.delete_action.setText(self.tr("&Delete"))
        self.manage_button.setToolTip(self.tr("New, duplicate, rename or delete profiles"))
        self.profile_combo.setToolTip(self.tr("Connection profile: site / vehicle"))
        self.endpoints_button.setToolTip(self.tr("Host and port per command group, split units, timeout, retries"))
        self.auth_label.setText(self.tr("Auth"))
        self.eye_button.setToolTip(self.tr("Show or hide the auth code"))
        self.pacing_label.setText(self.tr("Pacing"))
        self.pacing_spin.setToolTip(self.tr("Minimum time between two requests to one unit (the controller "
                                            "handles one every 50-500 ms)"))
        self.adapter_combo.setToolTip(self.tr("Local network adapter to send from"))
        self.doctor_button.setText(self.tr("Doctor"))
        self.doctor_button.setToolTip(self.tr("Check the connection and say what to do"))
        self.refresh()

    def refresh(self, *_args) -> None:
        """Fill every field from the store's selected profile."""
        self._filling = True
        try:
            self._fill_combo()
            self._fill_fields()
        finally:
            self._filling = False
        self._update_arm_text()
        self._update_status_light()

    def set_status(self, state: str, why: Msg | str, short: Msg | str = "") -> None:
        """The status light: IDLE (grey), GOOD (green), AMBER or RED, with `why` as its tooltip
        and `short` (a few characters: "3.2 ms", "exec 0x80", "no reply") beside it. A `Msg` is
        kept as such and rendered again on a language change."""
        self._status = (state, why)
        self._short = short
        self._update_status_light()

    def status(self) -> tuple[str, str]:
        state, why = self._status
        return state, render(why)

    def set_armed(self, armed: bool, allowed: bool = True) -> None:
        """Show the arming state; `allowed` False (the simulator) disables the button."""
        self.arm_button.blockSignals(True)
        self.arm_button.setChecked(armed and allowed)
        self.arm_button.setEnabled(allowed)
        self.arm_button.blockSignals(False)
        self._update_arm_text()

    def is_armed(self) -> bool:
        return self.arm_button.isChecked()

    # profile management (menu actions call these after asking) -----------------------------------

    def new_profile(self, text: str) -> str | None:
        site, name = _split_site(text)
        return self._guard(lambda: self.store.select(self.store.add(site, name)))

    def duplicate_profile(self, text: str) -> str | None:
        site, name = _split_site(text)
        return self._guard(lambda: self.store.select(self.store.duplicate(self.store.current_key, site, name)))

    def rename_profile(self, text: str) -> str | None:
        site, name = _split_site(text)
        return self._guard(lambda: self.store.rename(self.store.current_key, site, name))

    def _guard(self, fn) -> str | None:
        try:
            fn()
        except LocalProtocolError as exc:
            self.message.emit(str(exc))
            QMessageBox.warning(self, self.tr("Profiles"), str(exc))
            return None
        return self.store.current_key

    # internals --------------------------------------------------------------------------------

    def _label(self, key: str) -> str:
        if key == SIMULATOR_KEY:
            return self.tr("Built-in simulator")
        p = self.store.get(key)
        return f"{p.site} / {p.name}" if p.site else p.name

    def _fill_combo(self) -> None:
        c = self.profile_combo
        c.clear()
        for key in self.store.keys():
            c.addItem(self._label(key), key)
            if key == SIMULATOR_KEY and len(self.store.keys()) > 1:
                c.insertSeparator(1)
        c.setCurrentIndex(c.findData(self.store.current_key))

    def _fill_fields(self) -> None:
        store = self.store
        sim = store.is_simulator()
        p = store.current()
        text, uniform = endpoints_summary(p)
        if sim and not store.simulator_running:
            text = self.tr("simulator stopped")
        self.target_edit.show_whole(text)
        self.target_edit.setReadOnly(sim or not uniform)
        self.target_edit.setToolTip(
            self.tr("Target: the built-in simulator's ports") if sim else
            (self.tr("Target host:port for every command group") if uniform else
             self.tr("Split units: edit the endpoints per command group with ⚙")))
        self.target_edit.setProperty("invalid", False)
        self._repolish(self.target_edit)
        self.auth_edit.setText(p.auth_code.hex().upper())
        self.auth_edit.setCursorPosition(0)
        self.auth_edit.setProperty("invalid", False)
        self.auth_edit.setToolTip(self.tr("Protocol authorisation code: 32 hex digits"))
        self._repolish(self.auth_edit)
        self.pacing_spin.setValue(p.pacing_ms)
        self._fill_adapters(p.bind_address)
        self.adapter_combo.setEnabled(not sim)
        self.rename_action.setEnabled(not sim)
        self.delete_action.setEnabled(not sim)

    def _fill_adapters(self, bind: str | None) -> None:
        c = self.adapter_combo
        c.clear()
        c.addItem(self.tr("any adapter"), "")
        addrs: list[LocalAddress] = local_ipv4()
        for a in addrs:
            c.addItem(f"{a.ip} ({a.interface})", a.ip)
        if bind and c.findData(bind) < 0:
            c.addItem(self.tr("{ip} (not on this machine)").format(ip=bind), bind)
        c.setCurrentIndex(max(0, c.findData(bind or "")))

    def _update(self, **changes) -> bool:
        """Apply `changes` to the selected profile; False (and a message) if refused."""
        try:
            p = replace(self.store.current(), **changes)
        except LocalProtocolError as exc:
            self.message.emit(str(exc))
            return False
        self.store.update(self.store.current_key, p)
        return True

    def _update_arm_text(self) -> None:
        b = self.arm_button
        if not b.isEnabled():
            b.setText(self.tr("No arming needed"))
            b.setToolTip(self.tr("Commands to the built-in simulator need no arming"))
        elif b.isChecked():
            b.setText(self.tr("⚠ ARMED"))
            b.setToolTip(self.tr("Motion and write commands are enabled for this vehicle. Press to disarm."))
        else:
            b.setText(self.tr("Disarmed"))
            b.setToolTip(self.tr("Press to arm: allow commands that move the vehicle or write its state. "
                                 "Disarms when the profile or target changes."))

    def _update_status_light(self) -> None:
        state, why = self._status
        self.status_light.setProperty("state", state)
        self._repolish(self.status_light)
        tip = render(why) or self.tr("Idle: nothing sent yet")
        self.status_light.setToolTip(tip)
        self.status_text.setToolTip(tip)
        text = render(self._short) or (self.tr("idle") if state == IDLE else "")
        self.status_text.setText(text)
        # never cut mid-word ("exec 0x8…"): the label is at least as wide as its text
        self.status_text.setMinimumWidth(max(56, self.status_text.fontMetrics().horizontalAdvance(text) + 6))

    @staticmethod
    def _repolish(w: QWidget) -> None:
        w.style().unpolish(w)
        w.style().polish(w)

    # slots ------------------------------------------------------------------------------------

    def on_store_profile_updated(self, key: str) -> None:
        if key == self.store.current_key and not self._filling:
            self.refresh()

    def on_profile_combo_activated(self, index: int) -> None:
        key = self.profile_combo.itemData(index)
        if key:
            self.store.select(key)

    def on_target_edit_editingFinished(self) -> None:
        if self._filling or self.target_edit.isReadOnly():
            return
        p = self.store.current()
        text, _ = endpoints_summary(p)
        if self.target_edit.text().strip() == text:
            return
        try:
            ep = Endpoint.parse(self.target_edit.text())
        except LocalProtocolError as exc:
            self.target_edit.setProperty("invalid", True)
            self.target_edit.setToolTip(str(exc))
            self._repolish(self.target_edit)
            self.message.emit(str(exc))
            return
        self._update(endpoints={g: ep for g in p.endpoints})

    def on_endpoints_button_clicked(self) -> None:
        dlg = EndpointsDialog(self.store.current(), read_only=self.store.is_simulator(), parent=self)
        if dlg.exec() == EndpointsDialog.DialogCode.Accepted:
            p = dlg.profile()
            self._update(endpoints=p.endpoints if not self.store.is_simulator() else self.store.current().endpoints,
                         timeout_ms=p.timeout_ms, read_retries=p.read_retries)

    def on_auth_edit_textEdited(self, text: str) -> None:
        try:
            parse_auth(text)
            bad, tip = False, self.tr("Protocol authorisation code: 32 hex digits")
        except LocalProtocolError as exc:
            bad, tip = True, str(exc)
        self.auth_edit.setProperty("invalid", bad)
        self.auth_edit.setToolTip(tip)
        self._repolish(self.auth_edit)

    def on_auth_edit_editingFinished(self) -> None:
        if self._filling:
            return
        try:
            code = parse_auth(self.auth_edit.text())
        except LocalProtocolError as exc:
            self.message.emit(Msg("ConnectionBar", QT_TRANSLATE_NOOP("ConnectionBar", "Auth code not applied: {why}"),
                why=exc))
            return
        if code != self.store.current().auth_code:
            self._update(auth_code=code)

    def on_eye_button_toggled(self, on: bool) -> None:
        self.auth_edit.setEchoMode(QLineEdit.EchoMode.Normal if on else QLineEdit.EchoMode.Password)
        # revealed: room for all 32 digits, to compare them with the controller's configuration
        self.auth_edit.setMaximumWidth(self.auth_edit.fontMetrics().horizontalAdvance("D" * 32) + 16 if on else 130)

    def on_pacing_spin_valueChanged(self, _value: int) -> None:
        if not self._filling:
            self._pacing_timer.start()

    def on_pacing_timer_timeout(self) -> None:
        if self.pacing_spin.value() != self.store.current().pacing_ms:
            self._update(pacing_ms=self.pacing_spin.value())

    def on_adapter_combo_activated(self, index: int) -> None:
        bind = self.adapter_combo.itemData(index) or None
        if bind != self.store.current().bind_address:
            self._update(bind_address=bind)

    def on_arm_button_clicked(self, checked: bool) -> None:
        self._update_arm_text()
        self.arm_toggled.emit(checked)

    def on_new_action_triggered(self) -> None:
        text, ok = QInputDialog.getText(self, self.tr("New profile"), self.tr("Site / vehicle (e.g. Warehouse A / AGV 3):"))
        if ok and text.strip():
            self.new_profile(text)

    def on_duplicate_action_triggered(self) -> None:
        cur = self.store.current()
        suggestion = "" if self.store.is_simulator() else (f"{cur.site} / {cur.name} (copy)" if cur.site
                                                             else f"{cur.name} (copy)")
        text, ok = QInputDialog.getText(self, self.tr("Duplicate profile"), self.tr("Site / vehicle:"),
                                        text=suggestion)
        if ok and text.strip():
            self.duplicate_profile(text)

    def on_rename_action_triggered(self) -> None:
        if self.store.is_simulator():
            return
        cur = self.store.current()
        text, ok = QInputDialog.getText(self, self.tr("Rename profile"), self.tr("Site / vehicle:"),
                                        text=f"{cur.site} / {cur.name}" if cur.site else cur.name)
        if ok and text.strip():
            self.rename_profile(text)

    def on_delete_action_triggered(self) -> None:
        if self.store.is_simulator():
            return
        answer = QMessageBox.question(self, self.tr("Delete profile"),
                                      self.tr("Delete the profile “{name}”?").format(
                                          name=self._label(self.store.current_key)))
        if answer == QMessageBox.StandardButton.Yes:
            self.store.delete(self.store.current_key)


class _FitLineEdit(QLineEdit):
    """A line edit that asks for `preferred_width` (its text's width) and never shrinks below the
    width that shows its whole text (up to `MOST` px): the other fields of the bar give way
    first, and STOP never moves into the toolbar's overflow menu (issue 13 §4, the endpoint was
    cut at 1280×720)."""

    preferred_width = 160
    MOST = 260

    def sizeHint(self):  # noqa: N802 - Qt override
        hint = super().sizeHint()
        hint.setWidth(self.preferred_width)
        return hint

    def show_whole(self, text: str) -> None:
        """Show `text` from its start, the field wide enough for all of it."""
        self.setText(text)
        self.setCursorPosition(0)
        need = min(self.MOST, self.fontMetrics().horizontalAdvance(text) + self.chrome())
        self.preferred_width = max(140, need)
        self.setMinimumWidth(need)
        self.setMaximumWidth(self.preferred_width)
        self.updateGeometry()

    def chrome(self) -> int:
        """Pixels of the field that are not text: frame, text margins, the cursor's margin."""
        opt = QStyleOptionFrame()
        self.initStyleOption(opt)
        inner = self.style().subElementRect(QStyle.SubElement.SE_LineEditContents, opt, self)
        m = self.textMargins()
        return self.width() - inner.width() + m.left() + m.right() + 2 * 2 + 1  # Qt keeps 2 px each side


def _split_site(text: str) -> tuple[str, str]:
    """"Site / vehicle" → (site, vehicle); no slash: no site."""
    if "/" in text:
        site, _, name = text.rpartition("/")
        return site.strip(), name.strip()
    return "", text.strip()
