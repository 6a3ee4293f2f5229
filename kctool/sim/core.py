"""The sans-I/O simulator: datagrams and time in, datagrams out.

    sim = Simulator(SimConfig(ready=True))
    out = sim.receive_datagram(data, ("127.0.0.1", 5000), now=time.monotonic())
    when = sim.next_timer()            # call handle_timer(now) then (or earlier)
    out += sim.handle_timer(now)

No sockets, threads or clocks: `now` is monotonic seconds chosen by the caller, so tests drive
the clock. Every request gets exactly one reply (before faults) unless it is too short to
carry a header or is itself a reply. Nothing a peer sends can stop the simulator: our own
errors become exec codes, anything unexpected is logged and answered 0x01.
"""

from __future__ import annotations

import logging
from typing import Any

from kctool import protocol as p
from kctool.errors import KctoolError
from kctool.maps import Pose
from kctool.protocol.header import ExecCode
from kctool.session.deferred_log import DeferredLog
from kctool.sim.config import SimConfig
from kctool.sim.faults import FaultConfig, FaultInjector
from kctool.sim import replies
from kctool.sim.handlers import HANDLERS, LIVE, Controller, Request
from kctool.sim.guard import REPORTS, changes_state, report_problem, request_problem, restore, snapshot
from kctool.sim.header_check import BAD_LENGTH, WRONG_AUTH, check_header, clean_queries
from kctool.sim.outgoing import Outgoing
from kctool.sim.sitemap import SiteView
from kctool.sim.variables import VariableTable
from kctool.sim.vehicle import AUTO, LOC_DONE, Vehicle

log = logging.getLogger("kctool.sim")

FAILED = ExecCode.FAILED
#: real seconds between motion updates while something moves (for next_timer)
TICK = 0.05
#: an idle vehicle is brought up to date only once this much time has passed (s)
IDLE_STEP = 0.001
#: distinct authorisation codes counted one by one (status, log); more are counted together
AUTH_KEPT = 16
#: at most this much simulated time per update (a paused debugger must not run a marathon)
MAX_SIM_STEP = 3600.0
INFO = logging.INFO
#: the reports whose handlers only read (kctool.sim.guard): they leave the state version alone
PURE_REPORTS = frozenset(REPORTS)
AUTH_SIZE, SEQ_AT = replies.AUTH_SIZE, replies.SEQ_AT
_new = tuple.__new__  # Outgoing(reply, addr, via) straight from C (all fields given)


class Simulator:
    """One simulated vehicle controller (both service groups; every command)."""

    def __init__(self, config: SimConfig | None = None, *, site: SiteView | None = None,
                 variables: VariableTable | None = None) -> None:
        self.config = config or SimConfig()
        self._version = 0  # goes up with every change a status report could show
        self.site = site or SiteView.load(self.config.map_path)
        table = variables or VariableTable.load(self.config.variables_path)
        start = self._start_pose(self.config.start_point)
        self.vehicle = Vehicle(self.site, start, table)
        self.vehicle.battery.level = self.config.battery
        if self.config.ready:
            self.make_ready()
        self.controller = Controller(self.vehicle)
        self.faults = FaultInjector(self.config.faults, self.config.seed)
        self._last: float | None = None
        self.received = 0
        self.answered = 0
        self.ignored = 0
        #: authorisation codes seen in requests (code -> count), and the last one
        self.auth_seen: dict[bytes, int] = {}
        self.auth_others = 0
        self.last_auth: bytes | None = None
        self._logged: set[str] = set()
        #: the per-datagram log lines; the server turns `lines.defer` on and writes them after
        #: sending the reply (kctool.session.deferred_log: a line costs more than the answer)
        self.lines = DeferredLog(log)
        #: answer status reports from the bytes made for the current state (kctool/sim/replies.py);
        #: the server turns it on: every outside change there goes through `SimServer.locked()`
        self.reuse_replies = False
        self._plans = replies.plans(LIVE, REPORTS)
        self._reused: dict[int, replies.ReusedReply] = {}
        #: header bytes after the sequence number of a clean request without data -> its command;
        #: the bytes before it: the authorisation code, then version and message type
        self._queries, self._version_type = clean_queries()

    def _start_pose(self, point_id: int | None) -> Pose:
        if point_id is not None:
            pt = self.site.point(point_id)
            if pt is None:
                raise KctoolError(f"start point {point_id} is not on the map {self.site.name!r}")
            return pt.pose
        if self.site.site.points:
            return self.site.site.points[0].pose
        return Pose(0.0, 0.0, 0.0)

    # -- time ---------------------------------------------------------------------------------
    def _advance(self, now: float) -> bool:
        """Bring the vehicle up to `now`. True when it stands quiet: nothing runs, moves or
        relocates, so only its clock (and battery) went on — the state a reused status reply
        may show (kctool/sim/replies.py)."""
        last = self._last
        if last is None or now - last <= 0:
            self._last = now if last is None else last
            return not self._needs_ticks()
        dt = now - last
        if dt < IDLE_STEP and not self._needs_ticks():
            return True  # standing still: let short moments add up (the server calls this per datagram)
        self._last = now
        if self.vehicle.advance(min(dt * self.config.time_scale, MAX_SIM_STEP)):
            self._version += 1  # more than an idle clock ran
            return not self._needs_ticks()
        return True

    def next_timer(self) -> float | None:
        """When `handle_timer` should next run (monotonic seconds), or None if nothing waits."""
        times = [t for t in (self.faults.next_due(), self.controller.subscriptions.next_time()) if t is not None]
        if self._last is not None and self._needs_ticks():
            times.append(self._last + TICK)
        return min(times, default=None)

    def _needs_ticks(self) -> bool:
        v = self.vehicle
        return v.busy or v.actions.busy or v.localisation == 2 or v.battery.charging

    def handle_timer(self, now: float) -> list[Outgoing]:
        """Advance the vehicle to `now`, push due subscriptions, release delayed output. Every
        step is isolated: a failure is logged and the rest goes on."""
        try:
            self._advance(now)
        except Exception:  # noqa: BLE001 - the loop must survive anything
            self._last = now  # do not retry the same step forever
            self._version += 1  # whatever the step got to, reused replies are made again
            self._log_once("advance", "simulator: the vehicle update failed")
        pushes = []
        for sub in self.controller.subscriptions.due(now):
            try:
                data = self._encode(sub.command, 0, 0, self._query(sub.command, sub.addr, sub.via, now))
            except Exception:  # noqa: BLE001
                self._log_once(f"push-{sub.command}", f"simulator: the 0x{sub.command:02X} push failed; skipped")
                continue
            pushes.append(Outgoing(data, sub.addr, sub.via))
        return self.faults.process(pushes, now)

    def _log_once(self, key: str, message: str) -> None:
        """log.exception the first time per key (then at debug): a broken timer must not flood."""
        if key in self._logged:
            log.debug(message, exc_info=True)
        else:
            self._logged.add(key)
            log.exception(message)

    def _query(self, command: int, addr: Any, via: Any, now: float) -> dict | None:
        req = Request(self.controller, addr, via, now, 0)
        return HANDLERS[command](req, {})[1]

    # -- datagrams ----------------------------------------------------------------------------
    def receive_datagram(self, data: bytes, addr: Any, now: float, via: Any = None) -> list[Outgoing]:
        """Handle one datagram from `addr` (arrived on local endpoint `via`); returns what to
        send now (delayed fault output comes from later `handle_timer` calls).

        A clean status query without data (its header one byte comparison away from the one
        the simulator expects, its code already counted) goes the short way: `_report`."""
        self.received += 1
        if type(data) is not bytes:
            data = bytes(data)
        try:
            quiet = self._advance(now)
        except Exception:  # noqa: BLE001
            self._last, quiet = now, False
            self._version += 1
            self._log_once("advance", "simulator: the vehicle update failed")
        cmd = self._queries.get(data[SEQ_AT + 2:])
        if cmd is not None and data[AUTH_SIZE:SEQ_AT] == self._version_type:
            cfg = self.config
            auth = data[:AUTH_SIZE]
            n = self.auth_seen.get(auth)
            if n is not None and auth == cfg.auth_code and not cfg.accept_any_auth:
                reply = self._report(cmd, auth, data[SEQ_AT] | data[SEQ_AT + 1] << 8, addr, via, now, quiet)
                if reply is not None:
                    self.auth_seen[auth] = n + 1
                    self.last_auth = auth
                    self.answered += 1
                    return self.faults.process([_new(Outgoing, (reply, addr, via))], now)
        try:
            reply = self._answer(data, addr, via, now)
        except Exception:  # noqa: BLE001 - the loop must survive anything
            self._version += 1
            log.exception("simulator: unexpected error on a %d-byte datagram from %s", len(data), addr)
            reply = None
            h = p.decode_header(data)
            if h is not None and h["message_type"] == p.REQUEST:
                reply = self._error(h, FAILED)
        if reply is None:
            self.ignored += 1
            return self.faults.due(now)
        self.answered += 1
        return self.faults.process([Outgoing(reply, addr, via)], now)

    def _report(self, cmd: p.Command, auth: bytes, seq: int, addr: Any, via: Any, now: float,
                quiet: bool) -> bytes | None:
        """A status query's reply (the handler only reads): with replies reused and the vehicle
        `quiet`, the bytes made for the current state, else made now. None when anything fails
        (the full path then answers, and logs why)."""
        code = cmd.code
        quiet = quiet and self.reuse_replies and not self.faults.config.big_endian_length
        try:
            reused = self._reused.get(code) if quiet else None
            out = None
            if reused is not None and reused.version == self._version:
                out = reused.render(auth, seq, self.vehicle)
                if replies.VERIFY and out is not None:
                    out = replies.verified(out, self._fresh(cmd, seq, addr, via, now), code)
            if out is None:
                out = self._fresh(cmd, seq, addr, via, now)
                plan = self._plans.get(code) if quiet else None
                if plan is not None:
                    kept = plan.reuse(self._version, out, self.vehicle)
                    if kept is None:
                        del self._plans[code]  # its live fields do not match its handler: made afresh
                    else:
                        self._reused[code] = kept
        except Exception:  # noqa: BLE001 - the full path answers it and says why
            self._reused.pop(code, None)
            return None
        self.lines.log(INFO, "0x%02X seq=%d from %s: accepted, reply exec 0x%02X", code, seq, addr, 0)
        return out

    def _fresh(self, cmd: p.Command, seq: int, addr: Any, via: Any, now: float) -> bytes:
        code, body = HANDLERS[cmd.code](Request(self.controller, addr, via, now, seq), {})
        if code:
            raise KctoolError(f"{cmd.hex}: the handler answered exec 0x{code:02X}")
        return self._encode(cmd.code, seq, 0, body)

    def _see_auth(self, h: dict, addr: Any) -> None:
        """Count the authorisation codes requests carry; each new one is logged (at most
        AUTH_KEPT of them: a flood of random codes must not fill memory or the log)."""
        code = h["auth_code"]
        self.last_auth = code
        n = self.auth_seen.get(code)
        if n is not None:
            self.auth_seen[code] = n + 1
            return
        if len(self.auth_seen) >= AUTH_KEPT:
            self.auth_others += 1
            if self.auth_others == 1:
                log.warning("more than %d different auth codes seen; further new codes are counted, not logged",
                            AUTH_KEPT)
            return
        self.auth_seen[code] = 1
        level = logging.WARNING  # worth seeing at the default level: a code the simulator does not expect
        if self.config.accept_any_auth:
            verdict = "accepted (--accept-any-auth)"
        elif code == self.config.auth_code:
            verdict, level = "accepted", logging.INFO
        else:
            verdict = f"refused with exec 0x{WRONG_AUTH:02X} (the simulator's code is {self.config.auth_code.hex()})"
        log.log(level, "auth code %s first seen from %s: %s", code.hex(), addr, verdict)

    def _answer(self, data: bytes, addr: Any, via: Any, now: float) -> bytes | None:
        any_auth = self.config.accept_any_auth
        verdict = check_header(data, None if any_auth else self.config.auth_code)
        h = verdict.header
        if h is None:
            self.lines.log(logging.DEBUG, "ignored a %d-byte datagram from %s", len(data), addr)
            return None
        self._see_auth(h, addr)
        if verdict.exec_code is not None:
            self.lines.log(logging.INFO, "0x%02X seq=%d from %s: header refused, exec 0x%02X", h["command"],
                           h["sequence"], addr, verdict.exec_code)
            return self._error(h, verdict.exec_code)
        cmd = p.REGISTRY.get(h["command"])
        if cmd.request is None and h["data_length"] == 0:
            body: dict = {}  # a query without data (0x17 …): the checked header says it all
        else:
            packet = p.decode(data)
            if not packet.ok:
                self.lines.log(logging.INFO, "0x%02X seq=%d from %s: body not decodable: %s", h["command"],
                               h["sequence"], addr, packet.errors()[0])
                return self._error(h, BAD_LENGTH)
            problem = request_problem(packet)
            if problem is not None:
                self.lines.log(logging.INFO, "0x%02X seq=%d from %s: refused, exec 0x%02X: %s", cmd.code,
                               h["sequence"], addr, FAILED, problem)
                return self._error(h, FAILED)
            body = packet.body
            if "trailing" in body:
                body = {k: v for k, v in body.items() if k != "trailing"}
        code, reply = self._run(cmd, h, body, addr, via, now)
        self.lines.log(logging.INFO, "0x%02X seq=%d from %s: accepted, reply exec 0x%02X", cmd.code, h["sequence"],
                       addr, code)
        return reply

    def _run(self, cmd: p.Command, h: dict, body: dict, addr: Any, via: Any, now: float) -> tuple[int, bytes]:
        """Run the handler; state-changing commands on a snapshot that is restored when the
        handler fails, its reply cannot be encoded or the new state breaks a status reply."""
        if cmd.code not in PURE_REPORTS:
            self._version += 1  # reused status replies are made again
        snap = snapshot(self.controller) if changes_state(cmd) else None
        req = Request(self.controller, addr, via, now, h["sequence"])
        why = None
        try:
            code, reply_body = HANDLERS[cmd.code](req, body)
        except KctoolError as exc:
            code, reply_body, why = FAILED, None, str(exc)
        except Exception as exc:  # noqa: BLE001 - a handler bug: refuse, log, go on
            log.exception("0x%02X seq=%d: handler error; answering 0x%02X", cmd.code, h["sequence"], FAILED)
            code, reply_body, why = FAILED, None, f"{type(exc).__name__}: {exc}"
        if cmd.reply is None:
            reply_body = None
        elif reply_body is None and code == 0:
            reply_body = {}
        auth = h["auth_code"] if self.config.accept_any_auth else None
        try:
            out = self._encode(cmd.code, h["sequence"], code, reply_body, auth)
        except KctoolError as exc:
            if code != 0 and why is None:  # a refusal whose echo of request values cannot be encoded
                return code, self._error(h, code)
            why = why or f"reply not encodable: {exc}"
            code, out = FAILED, b""
        if snap is not None and why is None and code == 0:
            why = report_problem(lambda c: self._query(c, addr, via, now))
            if why is not None:
                code = FAILED
        if code == FAILED and why is not None:
            if snap is not None:
                restore(self.controller, snap)
            self.lines.log(logging.INFO, "0x%02X seq=%d from %s: refused with exec 0x%02X, nothing changed: %s",
                           cmd.code, h["sequence"], addr, FAILED, why)
            return FAILED, self._error(h, FAILED)
        return code, out

    def _encode(self, command: int, sequence: int, exec_code: int, body: dict | None,
                auth: bytes | None = None) -> bytes:
        """A reply datagram. `auth` None: the simulator's code (with accept_any_auth: the code
        last seen, so pushes reach a client with the code it uses)."""
        if auth is None:
            auth = (self.last_auth or self.config.auth_code) if self.config.accept_any_auth else self.config.auth_code
        cmd = p.REGISTRY.get(command)
        big = self.faults.config.big_endian_length
        if body is None or cmd is None or cmd.reply is None:
            return p.build_datagram(command, p.REPLY, b"", sequence=sequence, auth_code=auth,
                                    exec_code=exec_code, big_endian_length=big)
        return p.encode_reply(cmd, body, sequence=sequence, auth_code=auth, exec_code=exec_code,
                              big_endian_length=big)

    def _error(self, header: dict, exec_code: int) -> bytes:
        """A reply carrying the exec code alone. With accept_any_auth it repeats the request's
        authorisation code, else it carries the simulator's own."""
        auth = header["auth_code"] if self.config.accept_any_auth else None
        return self._encode(header["command"], header["sequence"], exec_code, None, auth)

    # -- control (runtime API for tests, the GUI and the `kctool sim` prompt) -------------------
    def set_faults(self, faults: FaultConfig | None = None, **changes: object) -> FaultConfig:
        """Replace the fault settings, or change some: ``sim.set_faults(drop=100)``."""
        cfg = faults or self.faults.config
        if changes:
            cfg = cfg.changed(**changes)
        self.faults.config = cfg
        self.changed()
        return cfg

    def changed(self) -> None:
        """Something outside the core changed the vehicle or the controller: status replies
        are made afresh (`SimServer.locked()` calls this; so does every method below)."""
        self._version += 1

    def make_ready(self) -> None:
        """Relocated, confirmed, automatic: the state a real vehicle reports after the
        commissioning sequence 0x11 manual → 0x14 relocate (locating, then done) → 0x1F confirm
        → 0x11 automatic — 0x17 mode 1, localisation state 3 "done", confidence 0.98; 0xAF work
        mode 3 (automatic), AGV state 0 (idle), confidence 98. The pose stays where it is."""
        v = self.vehicle
        v.mode = AUTO
        v.localisation = LOC_DONE
        v.relocate_left = 0.0
        v.confirmed = True
        self.changed()

    def set_blocked(self, on: bool) -> None:
        self.vehicle.blocked = bool(on)
        self.changed()

    def set_obstacle(self, on: bool) -> None:
        self.vehicle.obstacle = bool(on)
        self.changed()

    def set_battery(self, level: float) -> None:
        """Battery level 0..1 (values above 1 are read as percent)."""
        level = level / 100.0 if level > 1.0 else level
        self.vehicle.battery.level = max(0.0, min(1.0, level))
        self.changed()

    def place(self, point_id: int) -> None:
        """Put the vehicle on a map point (as if pushed there; localisation stays good)."""
        if self.vehicle.busy:
            raise KctoolError("the vehicle is running a task; cancel it first")
        self.vehicle.relocate_to(self._start_pose(point_id), keep_state=True)
        self.changed()

    def raise_event(self, code: int, level: int = 2, hold: float | None = 30.0) -> None:
        self.vehicle.raise_event(code, level, hold=hold)
        self.changed()

    def status(self) -> dict[str, Any]:
        """A one-glance summary (the prompt's `status`)."""
        v = self.vehicle
        t = v.task
        return {
            "name": self.config.name, "x": round(v.pose.x, 3), "y": round(v.pose.y, 3),
            "angle": round(v.pose.angle, 3), "point": v.point_id, "path": v.path_id,
            "mode": "auto" if v.mode == AUTO else "manual", "confirmed": v.confirmed,
            "localisation": v.localisation, "battery": round(v.battery.level, 3),
            "task": f"{t.kind}:{getattr(t, 'state', '-')}" if t is not None else "none",
            "speed": round(v.speed, 3), "blocked": v.blocked, "obstacle": v.obstacle,
            "loads": [ld.load_id for ld in v.loads], "faults": self.faults.config.describe(),
            "subscriptions": len(self.controller.subscriptions),
            "auth": "any" if self.config.accept_any_auth else self.config.auth_code.hex(),
            "auth_seen": ",".join(f"{c.hex()}x{n}" for c, n in self.auth_seen.items()) or "none",
            "auth_other_codes": self.auth_others,
            "received": self.received, "answered": self.answered, "ignored": self.ignored,
        }
