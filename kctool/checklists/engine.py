"""Running a checklist, sans-I/O: the engine says what to do, an adapter does it.

The engine never touches a socket, a clock it did not get, or a terminal. It hands out one
*operation* at a time and is given its result::

    run = ChecklistRun(checklist)
    op = run.start()                      # or start(index) ("run from here"), step(index)
    while op is not None:
        op = run.resume(adapter.fulfil(op))   # Send → Exchange | Refused, Sleep → None,
                                              # Ask → Answer, Upload → UploadOutcome

`run.abort(reason)` (STOP) ends the step that runs as failed and skips the rest; the adapter
sends the cancels (STOP's, through the same code as the GUI's). Adapters: `kctool.checklists.
blocking` for the CLI (a `BlockingClient`), `kctool.ui.checklists` for the GUI (the controller's
bridge, its arming gate and its STOP). Arming is the adapter's: it answers a `Send` it may not
make with `Refused(reason)`, before anything is sent.

`listener(index, result)` hears every change of a step's state (the dock's live list).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Generator
from dataclasses import dataclass, replace
from typing import Any

from kctool.checklists.expect import CheckResult, check, field_value
from kctool.checklists.model import Checklist, Condition, Step
from kctool.checklists.results import Answer, PacketRecord, RunInfo, RunReport, StepResult, StepState
from kctool.checklists.schema import EXEC
from kctool.checklists.variables import names_in, request_body, substitute
from kctool.errors import KctoolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.protocol.registry import Command
from kctool.session.events import Exchange, ExchangeState

#: a poll keeps its first and this many last packets for the report
POLL_PACKETS_KEPT = 3


# -- operations the adapter carries out -------------------------------------------------------
@dataclass(frozen=True)
class Send:
    command: Command
    body: dict[str, Any]
    timeout_ms: int | None = None


@dataclass(frozen=True)
class Sleep:
    seconds: float


@dataclass(frozen=True)
class Ask:
    text: str
    step: Step


@dataclass(frozen=True)
class Upload:
    command: Command
    packets: list[dict[str, Any]]
    timeout_ms: int | None = None


Op = Send | Sleep | Ask | Upload


@dataclass(frozen=True)
class Refused:
    """The adapter did not send (arming, not connected …): nothing left."""

    reason: str


@dataclass(frozen=True)
class UploadOutcome:
    ok: bool
    message: Text | str
    exchanges: list[Exchange]


#: the catalogue context of a run's messages (kctool_zh_CN.ts)
CTX = "kctool.checklists"


class ChecklistRun:
    def __init__(self, checklist: Checklist, *, info: RunInfo | None = None, presets=None,
                 listener: Callable[[int, StepResult], None] | None = None,
                 clock: Callable[[], float] = time.monotonic, wall: Callable[[], float] = time.time) -> None:
        self.checklist = checklist
        self.results = [StepResult(s) for s in checklist.steps]
        self.info = info or RunInfo(vehicle=checklist.vehicle, site=checklist.site)
        self.info.variables = dict(checklist.variables)
        self.variables: dict[str, Any] = dict(checklist.variables)
        self.presets = presets
        self.listener = listener
        self.clock, self.wall = clock, wall
        self._gen: Generator[Op, Any, None] | None = None
        self._current: int | None = None
        self._span = range(0)  # the steps the current run covers
        self._t0 = 0.0

    # -- driving ---------------------------------------------------------------------------------
    @property
    def running(self) -> bool:
        return self._gen is not None

    @property
    def current(self) -> int | None:
        return self._current

    def start(self, index: int = 0) -> Op | None:
        """Run from step `index` to the end (earlier steps keep their results)."""
        return self._begin(range(index, len(self.results)))

    def step(self, index: int) -> Op | None:
        """Run step `index` alone."""
        return self._begin(range(index, index + 1))

    def resume(self, result: Any) -> Op | None:
        assert self._gen is not None, "nothing is running"
        try:
            return self._gen.send(result)
        except StopIteration:
            self._gen = None
            return None

    def abort(self, reason: str = "stopped") -> None:
        """STOP: the running step fails with `reason`; steps not reached are skipped."""
        if self._gen is not None:
            self._gen.close()
            self._gen = None
        if self._current is not None:
            r = self.results[self._current]
            if r.state is StepState.RUNNING:
                self._finish(self._current, StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "aborted: {reason}"), reason=reason))
        for i, r in enumerate(self.results):
            if r.state is StepState.PENDING and i in self._span:
                r.state = StepState.SKIPPED
                r.message = Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "not run: {reason}"), reason=reason)
                self._tell(i)
        self.info.aborted = reason
        self.info.finished = self.wall()
        self._current = None
        self._span = range(0)

    def report(self) -> RunReport:
        return RunReport(self.checklist, self.results, self.info)

    # -- internals -------------------------------------------------------------------------------
    def _begin(self, indices: range) -> Op | None:
        assert self._gen is None, "a run is already going"
        self._span = indices
        for i in indices:
            self.results[i].reset()
            self._tell(i)
        if self.info.started is None or indices.start == 0:
            self.info.started = self.wall()
        self.info.aborted = ""
        self._gen = self._run(indices)
        return self.resume(None)

    def _run(self, indices: range) -> Generator[Op, Any, None]:
        yield from ()  # a generator even for an empty range
        for i in indices:
            self._current = i
            r = self.results[i]
            r.state, r.started = StepState.RUNNING, self.wall()
            self._t0 = self.clock()
            self._tell(i)
            try:
                state, message = yield from self._execute(r)
            except KctoolError as exc:  # a value the protocol refuses at run time (a saved variable …)
                state, message = StepState.FAILED, text_of(exc)
            except KeyError as exc:  # a variable no step saved (its step failed before saving)
                state, message = StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.checklists", "variable ${{{name}}} has no value"), name=exc.args[0])
            except (TypeError, ValueError) as exc:  # a saved value of the wrong shape for this field
                state, message = StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.checklists", "cannot build the request: {error}"), error=str(exc))
            self._finish(i, state, message)
        self._current = None
        self.info.finished = self.wall()

    def _finish(self, i: int, state: StepState, message: Text | str) -> None:
        r = self.results[i]
        r.state, r.message = state, message
        r.elapsed = self.clock() - self._t0
        self._tell(i)

    def _tell(self, i: int) -> None:
        if self.listener is not None:
            self.listener(i, self.results[i])

    def _scope(self, step: Step) -> dict[str, Any]:
        return {**self.variables, **substitute(step.scope, self.variables)} if step.scope else self.variables

    def _execute(self, r: StepResult) -> Generator[Op, Any, tuple[StepState, Text]]:
        s = r.step
        if s.kind == "wait":
            yield Sleep(s.seconds)
            return StepState.PASSED, Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "waited {s} s"), s=f"{s.seconds:g}")
        if s.kind == "prompt":
            r.question = substitute(s.text, self._scope(s))
            ans = yield Ask(r.question, s)
            r.answer = ans if isinstance(ans, Answer) else Answer(False, "no answer")
            return (StepState.PASSED if r.answer.passed else StepState.FAILED), _answer_text(r.answer)
        if s.kind == "send":
            body = request_body(s.command, substitute(s.set, self._scope(s)))
            return (yield from self._send_and_check(r, s.command, body, s.expect))
        if s.kind == "poll":
            return (yield from self._poll(r))
        if s.kind == "task":
            from kctool.checklists.tasks import load_task_packets

            cmd, packets = load_task_packets(s.task_path)
            return (yield from self._upload(r, cmd, packets))
        if s.kind == "preset":
            return (yield from self._preset(r))
        return StepState.FAILED, Text.plain(f"unknown step kind {s.kind!r}")  # the loader lets none through

    def _timeout_ms(self, s: Step) -> int | None:
        return None if s.reply_timeout is None else max(1, int(s.reply_timeout * 1000))

    def _exchange(self, r: StepResult, command: Command, body: dict) -> Generator[Op, Any, Exchange | Refused]:
        r.body = body
        res = yield Send(command, body, self._timeout_ms(r.step))
        r.exchanges += 1
        if isinstance(res, Refused):
            return res
        self._record(r, res)
        return res

    def _send_and_check(self, r: StepResult, command: Command, body: dict,
                        expect: list[Condition]) -> Generator[Op, Any, tuple[StepState, Text]]:
        res = yield from self._exchange(r, command, body)
        if isinstance(res, Refused):
            return StepState.FAILED, _refused(res)
        if res.state is not ExchangeState.ANSWERED:
            return StepState.FAILED, _no_reply(res)
        conds = expect if any(c.path == EXEC for c in expect) else [Condition(EXEC, "eq", 0)] + list(expect)
        r.checks = check(self._resolved(conds, r.step), res.reply)
        bad = r.failed_checks
        if bad:
            return StepState.FAILED, Text.join("; ", [Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.checklists", "expected {expected}, got {got}"), expected=c.expected, got=c.got_text) for c in bad])
        self._save(r, res)
        return StepState.PASSED, Text.plain(", ".join(c.expected for c in r.checks) + " ✓")

    def _poll(self, r: StepResult) -> Generator[Op, Any, tuple[StepState, Text]]:
        s = r.step
        deadline = self.clock() + s.timeout
        last: Exchange | None = None
        while True:
            body = request_body(s.command, substitute(s.set, self._scope(s)))
            tick = self.clock()
            res = yield from self._exchange(r, s.command, body)
            if isinstance(res, Refused):
                return StepState.FAILED, _refused(res)
            if res.state is ExchangeState.ANSWERED:
                last = res
                r.checks = check(self._resolved(s.until, s), res.reply)
                if not r.failed_checks:
                    self._save(r, res)
                    return StepState.PASSED, Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "met after {n} request(s)"), n=r.exchanges)
            now = self.clock()
            if now >= deadline:
                break
            wait = min(s.every - (now - tick), deadline - now)
            if wait > 0:
                yield Sleep(wait)
        if last is None:
            r.checks = check(s.until, None)
            return StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.checklists", "timed out after {s} s: no reply to any of {n} request(s)"),
                s=f"{s.timeout:g}", n=r.exchanges)
        return StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP(
            "kctool.checklists", "timed out after {s} s ({n} request(s)); the last reply is checked"),
            s=f"{s.timeout:g}", n=r.exchanges)

    def _upload(self, r: StepResult, command: Command, packets: list[dict]) -> Generator[Op, Any, tuple[StepState, Text]]:
        r.body = {"packets": len(packets)}
        res = yield Upload(command, packets, self._timeout_ms(r.step))
        if isinstance(res, Refused):
            return StepState.FAILED, _refused(res)
        for ex in res.exchanges:
            r.exchanges += 1
            self._record(r, ex, keep_all=True)
        return (StepState.PASSED if res.ok else StepState.FAILED), Text.plain(res.message)

    def _preset(self, r: StepResult) -> Generator[Op, Any, tuple[StepState, Text]]:
        from kctool.presets import resolve

        if self.presets is None:
            return StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "no preset store to read presets from"))
        folder, _, name = r.step.preset.rpartition("/")
        preset = self.presets.get(folder, name)
        if preset.is_task:
            from kctool.checklists.tasks import task_packets

            cmd, packets = task_packets(preset.task)
            return (yield from self._upload(r, cmd, packets))
        res = resolve(preset)
        if res.command is None or res.dropped:
            why = Text.plain("; ".join(str(d) for d in res.dropped)) if res.dropped \
                else Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "its command is gone"))
            return StepState.FAILED, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.checklists", "preset {name} no longer fits the protocol: {why}"), name=r.step.preset, why=why)
        return (yield from self._send_and_check(r, res.command, res.body, r.step.expect))

    def _resolved(self, conditions: list[Condition], step: Step) -> list[Condition]:
        """Conditions with the values of variables saved earlier in this run put in."""
        if not any(names_in(c.value) for c in conditions):
            return conditions
        scope = self._scope(step)
        return [replace(c, value=substitute(c.value, scope)) if names_in(c.value) else c for c in conditions]

    def _save(self, r: StepResult, ex: Exchange) -> None:
        for var, path in r.step.save.items():
            value = field_value(ex.reply, path)
            if isinstance(value, str):
                value = value.rstrip("\0")
            self.variables[var] = value
            r.saved[var] = value

    def _record(self, r: StepResult, ex: Exchange, keep_all: bool = False) -> None:
        rec = PacketRecord(f"{ex.command.hex} {ex.command.en}", ex.sequence, ex.datagram,
                           ex.reply.raw if ex.reply is not None else None, _outcome(ex),
                           None if ex.rtt is None else ex.rtt * 1000.0)
        if not keep_all and len(r.packets) > POLL_PACKETS_KEPT:
            del r.packets[1]  # keep the first and the latest few
        r.packets.append(rec)


def _outcome(ex: Exchange) -> str:
    if ex.state is ExchangeState.ANSWERED and ex.reply is not None:
        code = ex.reply.exec_code or 0
        return f"exec 0x{code:02X} {ex.reply.exec_meaning()}"
    return str(_no_reply(ex))


def _no_reply(ex: Exchange) -> Text:
    if ex.state is ExchangeState.CANCELLED:
        return Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "cancelled before a reply came"))
    return Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "no reply from {endpoint} within {ms} ms ({n} attempt(s))"),
                endpoint=ex.endpoint, ms=f"{ex.timeout * 1000:.0f}", n=ex.attempts)


def _refused(res: Refused) -> Text:
    return Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "refused: {reason}"), reason=res.reason)


def _answer_text(answer: Answer) -> Text:
    """"passed", "failed", or either with the engineer's comment."""
    if answer.comment:
        source = QT_TRANSLATE_NOOP("kctool.checklists", "passed: {comment}") if answer.passed \
            else QT_TRANSLATE_NOOP("kctool.checklists", "failed: {comment}")
        return Text(CTX, source, comment=answer.comment)
    return Text(CTX, QT_TRANSLATE_NOOP("kctool.checklists", "passed") if answer.passed
                else QT_TRANSLATE_NOOP("kctool.checklists", "failed"))


__all__ = ["Answer", "Ask", "ChecklistRun", "CheckResult", "Op", "Refused", "Send", "Sleep", "Upload",
           "UploadOutcome"]
