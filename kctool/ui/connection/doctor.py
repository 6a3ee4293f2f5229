"""The connection doctor: checks the obvious and says what to do.

Static checks (pure functions over the profile and this machine's addresses):

- the local adapter chosen in the bar is an address of this machine;
- every target host is this machine or on the subnet of one of its adapters;
- the ports are the controller's (17800 logic unit, 17804 navigation unit).

Then one probe per distinct endpoint, through the session bridge: 0x17 (else 0xAF, 0xF2, 0xE2
— the first read-only query served there). Its answer is interpreted: exec 0xFF → wrong auth
code; no reply → cable / IP / port / firewall; a reply → fine, with the RTT.
"""

from __future__ import annotations

import ipaddress
from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication, QObject, Qt, Signal
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QLabel, QScrollArea, QVBoxLayout, QWidget

from kctool.errors import LocalProtocolError
from kctool.protocol import REGISTRY, ExecCode
from kctool.session.events import Exchange, ExchangeState, UnmatchedReply
from kctool.session.profile import DEFAULT_PORT, NAVIGATION_PORT, ConnectionProfile, Endpoint
from kctool.ui.connection.network import LocalAddress

OK, WARN, FAIL = "ok", "warn", "fail"
WRONG_AUTH = ExecCode.AUTH
#: probe commands, in order of preference (all read-only, no request body)
PROBES = (0x17, 0xAF, 0xF2, 0xE2)


@dataclass(frozen=True)
class Check:
    status: str  # OK, WARN or FAIL
    title: str
    advice: str = ""

    @property
    def mark(self) -> str:
        return {OK: "✓", WARN: "⚠", FAIL: "✗"}[self.status]

    def __str__(self) -> str:
        return f"{self.mark} {self.title}" + (f" — {self.advice}" if self.advice else "")


def adapter_check(profile: ConnectionProfile, local: list[LocalAddress]) -> Check:
    if not profile.bind_address:
        return Check(OK, QCoreApplication.translate(
            "ConnectionDoctor", "Local adapter: any (the system picks the adapter by route)"))
    for a in local:
        if a.ip == profile.bind_address:
            return Check(OK, QCoreApplication.translate(
                "ConnectionDoctor", "Local adapter {ip} exists ({name})").format(ip=a.ip, name=a.interface))
    return Check(FAIL, QCoreApplication.translate(
                     "ConnectionDoctor", "Local adapter {ip} is not an address of this machine").format(
                     ip=profile.bind_address),
                 QCoreApplication.translate(
                     "ConnectionDoctor", "Choose another adapter in the connection bar, or “any”; a cable "
                     "unplugged or a changed DHCP lease takes the address away."))


def host_checks(profile: ConnectionProfile, local: list[LocalAddress], simulator: bool = False) -> list[Check]:
    out = []
    adapters = [a for a in local if not profile.bind_address or a.ip == profile.bind_address]
    real = [a for a in local if not a.loopback]
    for host in sorted({ep.host for ep in profile.endpoints.values()}):
        try:
            ip = ipaddress.ip_address(host)
        except ValueError:
            out.append(Check(WARN, QCoreApplication.translate(
                                 "ConnectionDoctor", "Target {host} is a host name, not an IP address").format(
                                 host=host),
                             QCoreApplication.translate(
                                 "ConnectionDoctor", "Controllers are reached by IP address; use the address from "
                                 "the vehicle's network settings.")))
            continue
        if ip.is_loopback:
            out.append(Check(OK, QCoreApplication.translate(
                "ConnectionDoctor", "Target {host} is this machine").format(host=host)
                + (QCoreApplication.translate("ConnectionDoctor", " (the built-in simulator)") if simulator else "")))
            continue
        hit = next((a for a in adapters if ip.version == 4 and ip in a.network), None)
        if hit is not None:
            out.append(Check(OK, QCoreApplication.translate(
                "ConnectionDoctor", "Target {host} is on the local subnet {net} of {name}").format(
                host=host, net=str(hit.network), name=hit.interface)))
            continue
        if not real:
            out.append(Check(FAIL, QCoreApplication.translate(
                                 "ConnectionDoctor", "This machine has no IPv4 network address"),
                             QCoreApplication.translate(
                                 "ConnectionDoctor", "Plug in the network cable (or join the vehicle's Wi-Fi) and "
                                 "enable the adapter; then give it an address in the vehicle's subnet.")))
            continue
        mine = ", ".join(str(a) for a in (adapters or real) if not a.loopback) or "—"
        net = ".".join(host.split(".")[:3]) + ".x" if ip.version == 4 else host
        out.append(Check(FAIL, QCoreApplication.translate(
                             "ConnectionDoctor", "Target {host} is not on any local subnet ({mine})").format(
                             host=host, mine=mine),
                         QCoreApplication.translate(
                             "ConnectionDoctor", "Give this PC an address in {net} (for example {example}/24), or "
                             "check the vehicle's IP address; without a route the packets go to the default "
                             "gateway.").format(net=net, example=".".join(host.split(".")[:3]) + ".10")))
    return out


def port_checks(profile: ConnectionProfile, simulator: bool = False) -> list[Check]:
    if simulator:
        ports = sorted({ep.port for ep in profile.endpoints.values()})
        return [Check(OK, QCoreApplication.translate("ConnectionDoctor", "Simulator ports {ports}").format(
            ports=", ".join(map(str, ports))))]
    out = []
    by_ep: dict[Endpoint, list[str]] = {}
    for g, ep in profile.endpoints.items():
        by_ep.setdefault(ep, []).append(g.en)
    for ep, groups in by_ep.items():
        if ep.port in (DEFAULT_PORT, NAVIGATION_PORT):
            unit = (QCoreApplication.translate("ConnectionDoctor", "navigation unit") if ep.port == NAVIGATION_PORT
                    else QCoreApplication.translate("ConnectionDoctor", "controller / logic unit"))
            out.append(Check(OK, QCoreApplication.translate(
                "ConnectionDoctor", "Port {port} ({unit}) for {groups}").format(
                port=ep.port, unit=unit, groups=", ".join(groups))))
        else:
            out.append(Check(WARN, QCoreApplication.translate(
                                 "ConnectionDoctor", "Unusual port {port} for {groups}").format(
                                 port=ep.port, groups=", ".join(groups)),
                             QCoreApplication.translate(
                                 "ConnectionDoctor", "Controllers listen on 17800; split vehicles serve laser "
                                 "navigation on the navigation unit at 17804.")))
    return out


def probe_plan(profile: ConnectionProfile) -> list[tuple[Endpoint, int]]:
    """(endpoint, probe command code) for every distinct endpoint that serves a probe command."""
    plan: dict[Endpoint, int] = {}
    for code in PROBES:
        ep = profile.endpoint_for(REGISTRY.get(code))
        plan.setdefault(ep, code)
    return list(plan.items())


def interpret(endpoint: Endpoint, exchange: Exchange, unmatched: list[UnmatchedReply]) -> Check:
    cmd = exchange.command
    pk = exchange.reply
    if pk is None:
        other = [u for u in unmatched if u.addr[0] == endpoint.host]
        hint = ""
        if other:
            hint = " " + QCoreApplication.translate(
                "ConnectionDoctor", "(a reply came from {addr} instead: {why})").format(
                addr=f"{other[0].addr[0]}:{other[0].addr[1]}", why=other[0].reason)
        return Check(FAIL, QCoreApplication.translate(
            "ConnectionDoctor", "No reply from {ep} to {cmd} within {ms} ms ({n} attempt(s))").format(
            ep=endpoint, cmd=cmd.hex, ms=int(exchange.timeout * 1000), n=exchange.attempts) + hint,
            QCoreApplication.translate(
                "ConnectionDoctor", "Check the cable and link lights, the vehicle's IP address and port, and the "
                "firewall of this PC (allow UDP in); the navigation unit answers on 17804, the logic unit on 17800."))
    rtt = (exchange.rtt or 0.0) * 1000
    if pk.exec_code == WRONG_AUTH:
        return Check(FAIL, QCoreApplication.translate(
            "ConnectionDoctor", "{ep} answered {cmd} with exec 0xFF: wrong authorisation code").format(
            ep=endpoint, cmd=cmd.hex),
            QCoreApplication.translate(
                "ConnectionDoctor", "Enter the controller's 32-digit auth code in the connection bar (eye button "
                "to check it); the spec's sample code only works where it was never changed."))
    if pk.exec_code not in (0, None):
        return Check(WARN, QCoreApplication.translate(
            "ConnectionDoctor", "{ep} is reachable: {cmd} answered exec 0x{code:02X} ({meaning}) in {rtt} ms").format(
            ep=endpoint, cmd=cmd.hex, code=pk.exec_code, meaning=pk.exec_meaning(), rtt=f"{rtt:.1f}"),
            QCoreApplication.translate(
                "ConnectionDoctor", "The link works; the controller refused this query in its current state."))
    retry = "" if exchange.attempts <= 1 else " " + QCoreApplication.translate(
        "ConnectionDoctor", "after {n} attempts").format(n=exchange.attempts)
    return Check(OK if exchange.attempts <= 1 else WARN,
                 QCoreApplication.translate("ConnectionDoctor", "{ep} answered {cmd} in {rtt} ms").format(
                     ep=endpoint, cmd=cmd.hex, rtt=f"{rtt:.1f}") + retry,
                 "" if exchange.attempts <= 1 else QCoreApplication.translate(
                     "ConnectionDoctor", "Some datagrams were lost: check the Wi-Fi or cabling."))


class _DoctorTag:
    """Marks the doctor's probe exchanges."""


class ConnectionDoctor(QObject):
    """Runs the checks for `profile` through `bridge`.

    Signals:
        finished(list): the `Check` results, one per line, static checks first.
    """

    finished = Signal(list)

    def __init__(self, bridge, local: list[LocalAddress], *, simulator: bool = False,
                 pre_checks: list[Check] | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.pre_checks = list(pre_checks or [])
        self.bridge = bridge
        self.local = local
        self.simulator = simulator
        self.checks: list[Check] = []
        self._tag = _DoctorTag()
        self._probes: dict[int, tuple[Endpoint, Exchange]] = {}
        self._unmatched: list[UnmatchedReply] = []
        self.done = False

    def run(self) -> None:
        profile = self.bridge.profile
        self.checks = [*self.pre_checks, adapter_check(profile, self.local), *host_checks(profile, self.local, self.simulator),
                       *port_checks(profile, self.simulator)]
        self.bridge.reply_received.connect(self.on_bridge_reply_received)
        self.bridge.timed_out.connect(self.on_bridge_timed_out)
        self.bridge.cancelled.connect(self.on_bridge_cancelled)
        self.bridge.anomaly.connect(self.on_bridge_anomaly)
        for ep, code in probe_plan(profile):
            try:
                ex = self.bridge.request(code, tag=self._tag)
            except LocalProtocolError as exc:
                self.checks.append(Check(FAIL, QCoreApplication.translate(
                    "ConnectionDoctor", "Probe {cmd} not sent: {why}").format(cmd=hex(code), why=exc)))
                continue
            self._probes[ex.id] = (ep, ex)
        self._maybe_finish()

    def on_bridge_reply_received(self, exchange: Exchange, _packet, _rtt: float) -> None:
        self._maybe_finish(exchange)

    def on_bridge_timed_out(self, exchange: Exchange) -> None:
        self._maybe_finish(exchange)

    def on_bridge_cancelled(self, exchange: Exchange) -> None:
        self._maybe_finish(exchange)

    def on_bridge_anomaly(self, event) -> None:
        if isinstance(event, UnmatchedReply):
            self._unmatched.append(event)

    def _maybe_finish(self, exchange: Exchange | None = None) -> None:
        if self.done or (exchange is not None and exchange.tag is not self._tag):
            return
        if not all(ex.done for _, ex in self._probes.values()):
            return
        self.done = True
        for ep, ex in self._probes.values():
            if ex.state is ExchangeState.CANCELLED:
                self.checks.append(Check(WARN, QCoreApplication.translate(
                    "ConnectionDoctor", "Probe to {ep} cancelled (the profile changed)").format(ep=ep)))
            else:
                self.checks.append(interpret(ep, ex, self._unmatched))
        for sig, slot in ((self.bridge.reply_received, self.on_bridge_reply_received),
                          (self.bridge.timed_out, self.on_bridge_timed_out),
                          (self.bridge.cancelled, self.on_bridge_cancelled),
                          (self.bridge.anomaly, self.on_bridge_anomaly)):
            sig.disconnect(slot)
        self.finished.emit(self.checks)

    def summary(self) -> str:
        return "\n".join(str(c) for c in self.checks)


_COLOURS = {OK: "#2e7d32", WARN: "#b26a00", FAIL: "#c62828"}


class DoctorDialog(QDialog):
    """One line per check: ✓ / ⚠ / ✗, what was found, and what to do."""

    def __init__(self, profile_name: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("doctorDialog")
        self.setWindowTitle(self.tr("Connection doctor — {name}").format(name=profile_name))
        self.checks: list[Check] = []
        self.label = QLabel(self.tr("Checking…"))
        self.label.setTextFormat(Qt.TextFormat.RichText)
        self.label.setWordWrap(True)
        self.label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.label.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(self.label)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        buttons.accepted.connect(self.accept)
        lay = QVBoxLayout(self)
        lay.addWidget(scroll, 1)
        lay.addWidget(buttons)
        self.resize(640, 360)

    def set_checks(self, checks: list[Check]) -> None:
        self.checks = list(checks)
        rows = []
        for c in checks:
            advice = f"<div style='color:#555; margin:1px 0 0 22px'>{_esc(c.advice)}</div>" if c.advice else ""
            rows.append(f"<div style='margin:4px 0'><span style='color:{_COLOURS[c.status]}; font-weight:700'>"
                        f"{c.mark}</span>&nbsp; {_esc(c.title)}{advice}</div>")
        self.label.setText("".join(rows))

    def text(self) -> str:
        return "\n".join(str(c) for c in self.checks)


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
