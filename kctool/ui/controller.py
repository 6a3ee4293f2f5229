"""AppController: the session bridge wired to the main window, the connection bar and the simulator.

    window = MainWindow(settings)
    controller = AppController(window, settings)
    controller.start(demo=True)          # built-in simulator on free loopback ports, connected

What it does:

- **Send**: ``send_requested`` → ``bridge.request`` (tagged as the window's), ``show_sending`` with
  the sequence, then ``show_reply`` / ``show_timeout`` for the window's latest exchange only; a
  `LocalProtocolError` (or a gate) → ``show_failure``. Exchanges others send through the bridge
  (traffic log, map, task upload) feed the status light and the STOP tracker but never the
  reply panel.
- **Repeat**: re-sends ``window.current_request()`` every interval while enabled, right away on
  enabling; a tick is skipped while the previous one is still pending.
- **Preview header**: the next sequence number and the profile's auth code.
- **STOP** (never gated): see `MotionTracker` for which cancels go out; each is sent
  ``urgent=True``; queued window requests are cancelled first; answers show in the reply panel
  and one line in the status bar.
- **Arming**: Effect.MOTION and Effect.WRITE commands need the bar's Armed toggle unless the
  profile is the built-in simulator; another profile, or a changed target (endpoints or local
  adapter) of the current one, disarms.
- **Status light** (kctool.ui.status_light): green = last exchange answered exec 0 at the first
  attempt; amber = answered with an exec-code failure or after retries (or retrying now); red =
  timed out or socket error; grey = nothing since the profile was applied.

Public API (for the traffic log and map docks)::

    controller.bridge                 SessionBridge (signals datagram_sent, datagram_received, pushed …)
    controller.profiles               ProfileStore (current(), current_key, is_simulator())
    controller.simulator              SimulatorControl (server, start(), stop(), set_faults())
    controller.server                 the running SimServer or None
    controller.bar                    ConnectionBar
    controller.motion                 MotionTracker

Signals:
    profile_changed(ConnectionProfile)   the bridge now talks to this profile
    simulator_changed(object)            the built-in SimServer after a start, None after a stop
    armed_changed(bool)
    stop_finished(list)                  the STOP exchanges, once all of them ended
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QTimer, Signal
from PySide6.QtWidgets import QApplication

from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import REGISTRY
from kctool.protocol import navigation as N
from kctool.protocol.commands.dispatch import AgvState
from kctool.protocol.codec import Packet
from kctool.protocol.registry import Command, Effect
from kctool.session.events import Exchange, ExchangeState
from kctool.session.profile import ConnectionProfile
from kctool.ui import i18n
from kctool.ui.live_text import Msg, render
from kctool.ui.connection import IDLE, RED, SIMULATOR_KEY, ConnectionBar, ProfileStore
from kctool.ui.connection.doctor import FAIL, Check, ConnectionDoctor, DoctorDialog
from kctool.ui.connection.network import local_ipv4
from kctool.ui.session_bridge import SessionBridge
from kctool.ui.settings import Settings
from kctool.ui.simcontrol import SimulatorControl, SimulatorMenu
from kctool.ui.status_light import StatusLight
from kctool.ui.stop_outcome import StopOutcome

#: what arming gates
GATED_EFFECTS = frozenset({Effect.MOTION, Effect.WRITE})

#: the navigation rules (what starts / ends which navigation, STOP's cancels) are declared with
#: the commands and derived, Qt-free, in kctool.protocol.navigation
LASER, QR, MAGNETIC, ORDER = N.LASER, N.QR, N.MAGNETIC, N.ORDER
STOP_ACTION_BASE = N.STOP_ACTION_BASE
motion_effect, is_cancel, MotionTracker = N.motion_effect, N.is_cancel, N.MotionTracker


CTX = "AppController"  # the catalogue context of this class's texts


def _msg(source: str) -> Msg:
    """A short text of this class kept as a record (sources marked where they are written)."""
    return Msg(CTX, source)


# short texts passed through `_msg`, marked for lupdate
_MARKED = (
    QT_TRANSLATE_NOOP("AppController", "no socket"), QT_TRANSLATE_NOOP("AppController", "stopped"),
    QT_TRANSLATE_NOOP("AppController", "nothing to stop"), QT_TRANSLATE_NOOP("AppController", "no reply"),
    QT_TRANSLATE_NOOP("AppController", "retrying"), QT_TRANSLATE_NOOP("AppController", "socket error"),
    QT_TRANSLATE_NOOP("AppController", " (navigation unknown: every cancel)"),
)


class _Tag:
    def __init__(self, kind: str) -> None:
        self.kind = kind

    def __repr__(self) -> str:
        return f"<{self.kind}>"


@dataclass
class StopRound:
    exchanges: list[Exchange] = field(default_factory=list)
    query: Exchange | None = None  # the 0xAF asked when nothing was known
    ask: bool = False  # nothing was known: ask 0xAF once every cancel has ended (never between them)

    @property
    def cancels_done(self) -> bool:
        return all(ex.done for ex in self.exchanges)

    @property
    def done(self) -> bool:
        return self.cancels_done and not self.ask and (self.query is None or self.query.done)


class AppController(QObject):
    profile_changed = Signal(object)
    simulator_changed = Signal(object)
    armed_changed = Signal(bool)
    stop_finished = Signal(list)
    connected_changed = Signal(bool)  # a vehicle (or the simulator) can be talked to

    def __init__(self, window, settings: Settings | None = None, *, parent: QObject | None = None) -> None:
        super().__init__(parent if parent is not None else window)
        self._closers: list = []
        self.window = window
        self.settings = settings or window.settings
        self.profiles = ProfileStore(self.settings, self)
        self.simulator = SimulatorControl(self.settings, self)
        self.motion = MotionTracker()
        self._profile: ConnectionProfile = self.profiles.current()
        self.bridge = SessionBridge(self._profile, self)
        self.bridge.set_gate(self.arming_refusal)  # the one place arming is enforced (every sender)
        window.workbench.arming_exempt = is_cancel  # the form agrees: a cancel is never disarmed
        self._window_tag, self._stop_tag, self._query_tag = _Tag("window"), _Tag("stop"), _Tag("stop-query")
        self._armed = False
        self._shown: Exchange | None = None  # the exchange the reply panel is about
        self._last_window: Exchange | None = None
        self._window_pending: list[Exchange] = []
        self._stop: StopRound | None = None
        self._stop_outcome: StopOutcome | None = None
        self._socket_problem = ""
        self._repeating = False
        self.repeat_skipped = 0
        self.doctor: ConnectionDoctor | None = None
        self.doctor_dialog: DoctorDialog | None = None

        self._repeat_timer = QTimer(self)
        self._repeat_timer.timeout.connect(self.on_repeat_timer_timeout)

        self.bar = ConnectionBar(self.profiles)
        self.light = StatusLight(self.bar, self._stop_tag)  # the bar's light, from every exchange
        window.set_connection_widget(self.bar)
        self.sim_menu = SimulatorMenu(self.simulator, window)
        window.menuBar().insertMenu(window.help_menu.menuAction(), self.sim_menu)
        i18n.language().changed.connect(self.sim_menu.retranslate)

        window.send_requested.connect(self.on_window_send_requested)
        window.repeat_changed.connect(self.on_window_repeat_changed)
        window.stop_requested.connect(self.on_window_stop_requested)
        i18n.language().changed.connect(self._show_stop_outcome)
        b = self.bridge
        b.reply_received.connect(self.on_bridge_reply_received)
        b.timed_out.connect(self.on_bridge_timed_out)
        b.retrying.connect(self.on_bridge_retrying)
        b.cancelled.connect(self.on_bridge_cancelled)
        b.socket_error.connect(self.on_bridge_socket_error)
        b.datagram_sent.connect(self.on_bridge_datagram_sent)
        self.profiles.current_changed.connect(self.on_profiles_current_changed)
        self.profiles.profile_updated.connect(self.on_profiles_profile_updated)
        self.simulator.changed.connect(self.on_simulator_changed)
        self.simulator.message.connect(self.on_simulator_message)
        self.bar.arm_toggled.connect(self.on_bar_arm_toggled)
        self.bar.doctor_requested.connect(self.on_bar_doctor_requested)
        self.bar.message.connect(self.on_bar_message)
        app = QApplication.instance()
        if app is not None:
            app.aboutToQuit.connect(self.shutdown)
        if self.profiles.load_problem:
            window.show_status(self.profiles.load_problem, 10000)
        self._after_profile_change(disarm=True, first=True)

    # life -------------------------------------------------------------------------------------
    def start(self, demo: bool = False) -> None:
        """Select the built-in simulator for `demo` (without storing that choice); start the
        simulator when it is the selected profile."""
        if demo:
            self.profiles.select(SIMULATOR_KEY, remember=False)
        if self.profiles.is_simulator() and not self.simulator.running:
            self.simulator.start()

    def on_shutdown(self, closer) -> None:
        """Run `closer()` first when the controller shuts down (parts attached to the session:
        watched vehicles, the order editor's subscription …)."""
        self._closers.append(closer)

    def shutdown(self) -> None:
        """Close what was attached, stop repeating, close the socket, stop the simulator thread
        (idempotent)."""
        closers, self._closers = self._closers, []
        for close in closers:
            close()
        self._repeat_timer.stop()
        self.bridge.close()
        self.simulator.stop(quiet=True)

    @property
    def server(self):
        return self.simulator.server

    @property
    def profile(self) -> ConnectionProfile:
        return self._profile

    # sending ----------------------------------------------------------------------------------
    def arming_refusal(self, command: Command, body: dict) -> str:
        """The bridge's gate: Effect.MOTION and Effect.WRITE need arming off the simulator; cancels
        (what STOP sends) always pass. "" lets the request through."""
        if command.effect not in GATED_EFFECTS or self.profiles.is_simulator() or self._armed:
            return ""
        return "" if is_cancel(command.code, body) else self._disarmed_reason()

    def gate_reason(self, command: Command, body: dict | None = None) -> str:
        """Why `command` may not be sent now ("" if it may)."""
        if not self.connected()[0]:
            return self.connected()[1]
        return self.arming_refusal(command, dict(body or {}))

    def send(self, command: Command | int, body: dict | None = None) -> Exchange | None:
        """Send as the window does: shown in the reply panel. None if refused (shown why)."""
        cmd = REGISTRY.get(command) if isinstance(command, int) else command
        body = dict(body or {})
        reason = self.gate_reason(cmd, body)
        if reason:
            self.window.show_failure(cmd, reason)
            return None
        try:
            ex = self.bridge.request(cmd, body, tag=self._window_tag)
        except KctoolError as exc:  # LocalProtocolError, or the gate's SendRefused
            self.window.show_failure(cmd, str(exc))
            return None
        self._shown = self._last_window = ex
        self._stop_outcome = None  # the next action: STOP's summary gives way
        self._window_pending = [e for e in self._window_pending if not e.done] + [ex]
        if not ex.done:
            self.window.show_sending(cmd, ex.sequence)
        self._update_preview()
        return ex

    def stop(self) -> StopRound:
        """Send the cancels for the vehicle's navigation (see `MotionTracker`); never gated."""
        self._repeat_timer.stop()
        self._repeating = False
        for ex in self._window_pending:
            if ex.state is ExchangeState.QUEUED:
                self.bridge.cancel(ex)
        rnd = StopRound()
        self._stop = rnd
        unknown = not self.motion.known
        for code, body in self.motion.cancels():
            ex = self._stop_request(code, body)
            if ex is not None:
                rnd.exchanges.append(ex)
        rnd.ask = unknown
        self._ask_after_cancels(rnd)
        if rnd.exchanges:
            first = rnd.exchanges[0]
            self._shown = first
            if not first.done:
                self.window.show_sending(first.command, first.sequence)
        names = ", ".join(f"{ex.command.hex}" for ex in rnd.exchanges)
        self._stop_outcome = None
        self.window.show_status(  # stays until the outcome replaces it
            Msg(CTX, QT_TRANSLATE_NOOP("AppController", "STOP: sent {names}{more}"), names=names or "—",
                more=_msg(" (navigation unknown: every cancel)") if unknown else ""))
        self._update_preview()
        return rnd

    def _stop_request(self, code: int, body: dict) -> Exchange | None:
        try:
            return self.bridge.request(code, body, tag=self._stop_tag, urgent=True)
        except KctoolError as exc:  # cannot happen for our own bodies (cancels pass the gate); say so rather than crash
            self.window.show_failure(REGISTRY.get(code), str(exc))
            return None

    # arming and connection ----------------------------------------------------------------------
    @property
    def armed(self) -> bool:
        return self._armed

    def set_armed(self, armed: bool) -> None:
        armed = bool(armed) and not self.profiles.is_simulator()
        changed = armed != self._armed
        self._armed = armed
        self._update_arming()
        if changed:
            self.armed_changed.emit(armed)

    def connected(self) -> tuple[bool, str]:
        if self.profiles.is_simulator() and not self.simulator.running:
            return False, self.tr("The built-in simulator is stopped: Simulator ▸ Start simulator")
        if self._socket_problem:
            return False, render(self._socket_problem)
        return True, ""

    def _disarmed_reason(self) -> str:
        return self.tr("Disarmed: commands that move “{name}” or write its state need the Armed "
                       "button in the connection bar").format(name=self._profile.name)

    def _update_arming(self) -> None:
        sim = self.profiles.is_simulator()
        self.bar.set_armed(self._armed, allowed=not sim)
        if sim or self._armed:
            self.window.set_armed(True, "", GATED_EFFECTS)
        else:
            self.window.set_armed(False, self._disarmed_reason(), GATED_EFFECTS)

    def _update_connected(self) -> None:
        ok, why = self.connected()
        self.window.set_connected(ok, why)
        self.connected_changed.emit(ok)
        if not ok:
            self.bar.set_status(RED if self._socket_problem else IDLE, Msg(None, "{why}", why=lambda: self.connected()[1]),
                                _msg("no socket") if self._socket_problem else _msg("stopped"))

    def _update_preview(self) -> None:
        self.window.set_preview_header(sequence=self.bridge.session.peek_sequence(),
                                       auth_code=self._profile.auth_code)

    def _after_profile_change(self, *, disarm: bool, first: bool = False) -> None:
        p = self.profiles.current()
        changed = first or p != self._profile
        if changed:
            if p != self._profile:
                self._profile = p
                self.bridge.set_profile(p)  # cancels what is pending (shown as such), then forget it
                self._shown = None
                self._window_pending = []
                if disarm:
                    self.motion = MotionTracker()
            self._socket_problem = ""
            if self.bridge.local_port == 0:
                self._socket_problem = Msg(CTX, QT_TRANSLATE_NOOP(
                    "AppController", "Cannot send from adapter {ip}: it is not an address of this machine"),
                    ip=p.bind_address or "any")
        if disarm and self._armed:
            self._armed = False
            self.armed_changed.emit(False)
        if changed:
            self.bar.set_status(IDLE, Msg(CTX, QT_TRANSLATE_NOOP("AppController", "Idle: nothing sent to {name} yet"),
                                          name=p.name))
        self._update_arming()
        self._update_connected()
        self._update_preview()
        if changed:
            self.profile_changed.emit(p)

    # slots ------------------------------------------------------------------------------------
    def on_window_send_requested(self, command: Command, body: dict) -> None:
        self.send(command, body)

    def on_window_repeat_changed(self, enabled: bool, interval_ms: int) -> None:
        if not enabled:
            self._repeat_timer.stop()
            self._repeating = False
            return
        self._repeat_timer.start(max(50, interval_ms))
        if not self._repeating:
            self._repeating = True
            self.on_repeat_timer_timeout()

    def on_repeat_timer_timeout(self) -> None:
        if self._last_window is not None and not self._last_window.done:
            self.repeat_skipped += 1
            return
        req = self.window.current_request()
        if req is None or not self.window.workbench.can_send():
            return
        self.send(*req)

    def on_window_stop_requested(self) -> None:
        self.stop()

    def on_bridge_reply_received(self, ex: Exchange, packet: Packet, rtt: float) -> None:
        self.motion.observe(ex.command, ex.body, "ok" if packet.exec_code in (0, None) else "failed")
        self.light.reply(ex, packet, rtt)
        if ex.tag is self._query_tag:
            self._cancel_reported_order(packet)
        if ex is self._shown and ex.tag is not self._stop_tag:  # STOP's replies: one summary at the end
            self.window.show_reply(packet, rtt * 1000.0)
        self._check_stop_done()

    def on_bridge_timed_out(self, ex: Exchange) -> None:
        self.motion.observe(ex.command, ex.body, "timeout")
        self.light.timed_out(ex)
        if ex is self._shown and ex.tag is not self._stop_tag:
            self.window.show_timeout(ex.command, ex.timeout * 1000.0, ex.attempts)
        self._check_stop_done()

    def on_bridge_retrying(self, ex: Exchange, attempt: int) -> None:
        self.light.retrying(ex, attempt)

    def on_bridge_cancelled(self, ex: Exchange) -> None:
        if ex is self._shown:
            why = (self.tr("cancelled before it was sent (STOP)") if ex.attempts == 0
                   else self.tr("no longer awaited: the profile changed"))
            self.window.show_failure(ex.command, why)
        self._check_stop_done()

    def on_bridge_socket_error(self, message: str) -> None:
        text = Msg(CTX, QT_TRANSLATE_NOOP("AppController", "Socket error: {why}"), why=message)
        self.light.socket_error(text)
        self.window.show_status(text, 10000)

    def on_bridge_datagram_sent(self, _event) -> None:
        self._update_preview()

    def on_profiles_current_changed(self, key: str) -> None:
        if key == SIMULATOR_KEY and not self.simulator.running:
            self.simulator.start()  # applies the profile through on_simulator_changed
        self._after_profile_change(disarm=True)

    def on_profiles_profile_updated(self, key: str) -> None:
        if key != self.profiles.current_key:
            return
        new = self.profiles.current()
        old = self._profile
        target_moved = new.endpoints != old.endpoints or new.bind_address != old.bind_address
        self._after_profile_change(disarm=target_moved and key != SIMULATOR_KEY)

    def on_simulator_changed(self, server) -> None:
        self.profiles.set_simulator_addresses(server.addresses if server is not None else None)
        self._update_connected()
        self.simulator_changed.emit(server)

    def on_simulator_message(self, text) -> None:
        self.window.show_status(text, 8000)  # a Msg follows a language switch

    def on_bar_arm_toggled(self, on: bool) -> None:
        self.set_armed(on)

    def on_bar_doctor_requested(self) -> None:
        self.run_doctor()

    def on_bar_message(self, text) -> None:
        self.window.show_status(text, 8000)  # a Msg follows a language switch

    # the doctor ---------------------------------------------------------------------------------
    def run_doctor(self, show: bool = True) -> ConnectionDoctor:
        """Check the current profile; the result goes to a `DoctorDialog` (`self.doctor_dialog`)."""
        pre = []
        if self.profiles.is_simulator() and not self.simulator.running:
            pre.append(Check(FAIL, self.tr("The built-in simulator is not running"),
                             self.tr("Start it: Simulator ▸ Start simulator.")))
        doctor = ConnectionDoctor(self.bridge, local_ipv4(), simulator=self.profiles.is_simulator(),
                                  pre_checks=pre, parent=self)
        self.doctor = doctor
        if show:
            if self.doctor_dialog is not None:
                self.doctor_dialog.close()
                self.doctor_dialog.deleteLater()
            self.doctor_dialog = DoctorDialog(self._profile.name, self.window)
            doctor.finished.connect(self.doctor_dialog.set_checks)
            self.doctor_dialog.show()
        doctor.run()
        return doctor

    # STOP bookkeeping ---------------------------------------------------------------------------
    def _cancel_reported_order(self, packet: Packet) -> None:
        """After an unknown-navigation STOP: cancel the order the vehicle says it runs (0xAF)."""
        rnd = self._stop
        body: Any = packet.body or {}
        task, running = body.get("task") or {}, body.get("running") or {}
        oid = task.get("order_id", 0)
        if rnd is None or not oid or running.get("agv_state") not in (AgvState.RUNNING, AgvState.PAUSED):
            return
        if any(N.motion_effect(ex.command, ex.body) == (ORDER, N.END) and ex.body.get("params", {}).get("order_id") == oid
               for ex in rnd.exchanges):
            return
        code, body = self.motion.cancel_for(ORDER, oid)
        ex = self._stop_request(code, body)
        if ex is not None:
            rnd.exchanges.append(ex)

    def _ask_after_cancels(self, rnd: StopRound) -> None:
        """Navigation unknown: the status query goes out after the last cancel, so nothing comes
        between STOP's cancels (its reply may add the cancel of a running order)."""
        if not rnd.ask or not rnd.cancels_done:
            return
        rnd.ask = False
        try:
            rnd.query = self.bridge.request(0xAF, tag=self._query_tag, urgent=True)
        except LocalProtocolError:
            rnd.query = None

    def _check_stop_done(self) -> None:
        rnd = self._stop
        if rnd is not None:
            self._ask_after_cancels(rnd)
        if rnd is None or not rnd.done:
            return
        self._stop = None
        self._stop_outcome = StopOutcome.of(rnd.exchanges)
        self._show_stop_outcome()
        self.stop_finished.emit(rnd.exchanges)

    def _show_stop_outcome(self, *_args) -> None:
        """What the STOP round did: in the reply panel and the status bar until the next action
        (again after a language change)."""
        out = self._stop_outcome
        if out is None or self._shown is not None and self._shown.tag is not self._stop_tag:
            return
        self.window.workbench.reply_panel.show_note(out.html(), out.kind)
        self.window.statusBar().showMessage(out.plain())
