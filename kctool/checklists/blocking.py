"""The CLI's adapter: a checklist run over a `BlockingClient`, with arming and STOP.

Arming follows the GUI's rule, with the command line's way of saying "armed": a command that
moves the vehicle or writes its state (`Effect.MOTION`, `Effect.WRITE`) goes out only when the
target is the simulator — here: every endpoint is a loopback address — or the engineer passed
``--arm``. A cancel (what STOP sends) is never gated. A refused step fails before anything is
sent; the steps after it still run (reads), as they would in the GUI.

STOP (`stop()`, thread-safe; Ctrl+C in the CLI) aborts the run: what is queued is dropped, and
the cancels of `kctool.protocol.navigation.MotionTracker` — the same rules as the GUI's STOP,
fed with every exchange of this run — go out on the session's urgent lane, at once.
"""

from __future__ import annotations

import ipaddress
import threading
from collections.abc import Callable
from typing import Any

from kctool.checklists.engine import Ask, ChecklistRun, Refused, Send, Sleep, Upload, UploadOutcome
from kctool.checklists.results import Answer, PacketRecord, RunReport
from kctool.errors import KctoolError
from kctool.protocol.navigation import MotionTracker, is_cancel
from kctool.protocol.registry import Command, Effect
from kctool.session.events import Exchange, ReplyReceived, TimedOut
from kctool.session.profile import ConnectionProfile
from kctool.transport.blocking import BlockingClient

GATED = frozenset({Effect.MOTION, Effect.WRITE})
#: the longest the runner waits on the socket before it looks at the STOP flag again (s)
STOP_CHECK_S = 0.02
#: how long STOP waits for the cancels' replies (s)
STOP_WAIT_S = 3.0


def is_loopback_target(profile: ConnectionProfile) -> bool:
    """True when every endpoint of `profile` is a loopback address (the CLI's "simulator")."""
    for ep in profile.endpoints.values():
        host = ep.host.strip("[]")
        if host == "localhost":
            continue
        try:
            if not ipaddress.ip_address(host).is_loopback:
                return False
        except ValueError:
            return False
    return True


def gate_reason(command: Command, body: dict, *, armed: bool, exempt: bool, target: str) -> str:
    """Why `command` may not be sent ("" if it may)."""
    if command.effect not in GATED or armed or exempt or is_cancel(command, body):
        return ""
    what = "moves the vehicle" if command.effect is Effect.MOTION else "writes the vehicle's state"
    return (f"disarmed: {command.hex} {command.en} {what}; {target} is not the simulator, so it needs --arm")


class BlockingRunner:
    """Carries out a `ChecklistRun`'s operations with `client`; `ask` answers prompts."""

    def __init__(self, client: BlockingClient, run: ChecklistRun, *, ask: Callable[[Ask], Answer],
                 armed: bool = False, exempt: bool | None = None) -> None:
        self.client, self.run, self.ask = client, run, ask
        self.armed = armed
        self.exempt = is_loopback_target(client.profile) if exempt is None else exempt
        self.tracker = MotionTracker()
        self.stop_exchanges: list[Exchange] = []
        self.stop_requested_at: float | None = None
        self._stop = threading.Event()
        self._stop_reason = ""
        self._pending: Exchange | None = None
        previous = client.on_event

        def on_event(ev: Any) -> None:
            if previous is not None:
                previous(ev)
            if isinstance(ev, ReplyReceived):
                code = ev.packet.exec_code
                self.tracker.observe(ev.exchange.command, ev.exchange.body, "ok" if code in (0, None) else "failed")
            elif isinstance(ev, TimedOut):
                self.tracker.observe(ev.exchange.command, ev.exchange.body, "timeout")

        client.on_event = on_event

    # -- public ----------------------------------------------------------------------------------
    def stop(self, reason: str = "STOP") -> None:
        """Abort the run as soon as the loop looks (within STOP_CHECK_S); safe from any thread."""
        if not self._stop.is_set():
            self.stop_requested_at = self.client.clock()
            self._stop_reason = reason
            self._stop.set()

    @property
    def stopped(self) -> bool:
        return self._stop.is_set()

    def execute(self, start: int = 0, *, single: bool = False) -> RunReport:
        run = self.run
        try:
            op = run.step(start) if single else run.start(start)
            while op is not None:
                if self.stopped:
                    break
                result = self._fulfil(op)
                if self.stopped:
                    break
                op = run.resume(result)
        except KeyboardInterrupt:
            self.stop("interrupted (Ctrl+C)")
        if self.stopped:
            self._send_stop()
            run.abort(self._stop_reason)
        return run.report()

    # -- operations ------------------------------------------------------------------------------
    def _fulfil(self, op: Any) -> Any:
        if isinstance(op, Send):
            return self._send(op)
        if isinstance(op, Sleep):
            self._wait_until(lambda: False, op.seconds)
            return None
        if isinstance(op, Ask):
            return self.ask(op)
        if isinstance(op, Upload):
            return self._upload(op)
        raise TypeError(op)  # pragma: no cover - the engine has no other operation

    def _target(self) -> str:
        eps = sorted({str(ep) for ep in self.client.profile.endpoints.values()})
        return ", ".join(eps)

    def _send(self, op: Send) -> Exchange | Refused:
        why = gate_reason(op.command, op.body, armed=self.armed, exempt=self.exempt, target=self._target())
        if why:
            return Refused(why)
        ex = self.client.session.request(op.command, op.body, now=self.client.clock(), timeout_ms=op.timeout_ms)
        self._pending = ex
        self._wait_until(lambda: ex.done)
        self._pending = None
        return ex

    def _upload(self, op: Upload) -> UploadOutcome | Refused:
        from kctool.tasks import Uploader

        why = gate_reason(op.command, op.packets[0] if op.packets else {}, armed=self.armed, exempt=self.exempt,
                          target=self._target())
        if why:
            return Refused(why)
        up = Uploader(self.client.session, op.packets, kind=op.command, timeout_ms=op.timeout_ms)
        previous = self.client.on_event

        def feed(ev: Any) -> None:
            if previous is not None:
                previous(ev)
            up.handle(ev, self.client.clock())

        self.client.on_event = feed
        try:
            up.start(self.client.clock())
            self._wait_until(lambda: up.finished)
            if not up.finished:
                up.cancel(self.client.clock())
        finally:
            self.client.on_event = previous
        exchanges = [st.exchange for st in up.status if st.exchange is not None]
        return UploadOutcome(up.ok, up.result.message if up.result else "upload stopped", exchanges)

    def _wait_until(self, done: Callable[[], bool], seconds: float | None = None) -> None:
        """Drive the client until `done()`, `seconds` pass or STOP, looking at STOP often."""
        c = self.client
        end = None if seconds is None else c.clock() + seconds
        while not done() and not self.stopped:
            left = STOP_CHECK_S if end is None else min(STOP_CHECK_S, end - c.clock())
            if left <= 0:
                return
            c.run_until(lambda: done() or self.stopped, limit=left)

    # -- STOP ------------------------------------------------------------------------------------
    def _send_stop(self) -> None:
        c = self.client
        now = c.clock()
        c.session.cancel_all(now)
        for code, body in self.tracker.cancels():
            try:
                self.stop_exchanges.append(c.session.request(code, body, now=now, urgent=True))
            except KctoolError:  # our own bodies encode; never let STOP die on one
                continue
        end = c.clock() + STOP_WAIT_S
        while not all(ex.done for ex in self.stop_exchanges) and c.clock() < end:
            c.run_until(lambda: all(ex.done for ex in self.stop_exchanges), limit=STOP_CHECK_S)
        self.run.info.aborted = self._stop_reason
        self.run.info.stop_packets = [PacketRecord(f"{ex.command.hex} {ex.command.en}", ex.sequence, ex.datagram,
                                                   ex.reply.raw if ex.reply is not None else None,
                                                   "answered" if ex.reply is not None else ex.state.value)
                                      for ex in self.stop_exchanges]
