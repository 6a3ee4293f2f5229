"""What a run found, step by step: state, timing, values, checks and the packets exchanged."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

from kctool.checklists.expect import CheckResult
from kctool.checklists.model import Checklist, Step
from kctool.protocol.text import Text


class StepState(enum.Enum):
    PENDING = "pending"
    RUNNING = "running"
    PASSED = "passed"
    FAILED = "failed"
    SKIPPED = "skipped"


@dataclass(frozen=True)
class PacketRecord:
    """One exchange of a step: what went out and what came back, in hex."""

    command: str  # "0x17 get run status"
    sequence: int
    sent: bytes
    reply: bytes | None
    outcome: str  # "exec 0x00", "no reply after 3 attempt(s)", "cancelled", "refused: …"
    rtt_ms: float | None = None


@dataclass(frozen=True)
class Answer:
    """An engineer's answer to a prompt."""

    passed: bool
    comment: str = ""


@dataclass
class StepResult:
    """`text` is the outcome's sentence as a `Text` (the GUI shows it translated); `message` is
    its English (reports, the CLI)."""

    step: Step
    state: StepState = StepState.PENDING
    started: float | None = None  # wall clock (time.time) when it began
    elapsed: float = 0.0  # seconds
    text: Text = field(default_factory=lambda: Text.plain(""))
    body: dict[str, Any] = field(default_factory=dict)  # the request values sent
    checks: list[CheckResult] = field(default_factory=list)
    saved: dict[str, Any] = field(default_factory=dict)
    packets: list[PacketRecord] = field(default_factory=list)
    exchanges: int = 0  # all exchanges (a poll keeps only its first and last packets)
    answer: Answer | None = None
    #: a prompt's question as asked, its variables filled in (the step's `text` has ``${…}``)
    question: str | None = None

    @property
    def message(self) -> str:
        return str(self.text)

    @message.setter
    def message(self, value: Text | str) -> None:
        self.text = Text.plain(value)

    @property
    def failed_checks(self) -> list[CheckResult]:
        return [c for c in self.checks if not c.ok]

    def reset(self) -> None:
        self.state, self.started, self.elapsed, self.message = StepState.PENDING, None, 0.0, ""
        self.body, self.checks, self.saved, self.packets, self.exchanges, self.answer = {}, [], {}, [], 0, None
        self.question = None


@dataclass
class RunInfo:
    """Who ran what where, for the report's heading."""

    vehicle: str = ""
    site: str = ""
    profile: str = ""
    target: str = ""  # "127.0.0.1:17800"
    operator: str = ""
    started: float | None = None
    finished: float | None = None
    aborted: str = ""  # why the run was stopped, "" if it ran to its end
    variables: dict[str, Any] = field(default_factory=dict)
    stop_packets: list[PacketRecord] = field(default_factory=list)  # the cancels STOP sent


@dataclass
class Summary:
    passed: int
    failed: int
    skipped: int
    pending: int

    @property
    def ok(self) -> bool:
        return self.failed == 0 and self.pending == 0 and self.skipped == 0


def summarize(results: list[StepResult]) -> Summary:
    c = {s: 0 for s in StepState}
    for r in results:
        c[r.state] += 1
    return Summary(c[StepState.PASSED], c[StepState.FAILED], c[StepState.SKIPPED],
                   c[StepState.PENDING] + c[StepState.RUNNING])


@dataclass
class RunReport:
    checklist: Checklist
    results: list[StepResult]
    info: RunInfo

    @property
    def summary(self) -> Summary:
        return summarize(self.results)
