"""A loaded checklist: steps with their command, values and conditions, and where they came from."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from kctool.protocol.registry import Command


@dataclass(frozen=True)
class Condition:
    """One check on a reply: `path` is ``exec`` or a reply field path (``members[0].value``)."""

    path: str
    op: str  # eq ne in not_in gt ge lt le approx
    value: Any
    tol: float = 1e-6
    line: int = 0

    def describe(self) -> str:
        v = self.value
        if self.path == "exec" and isinstance(v, int):
            v = f"0x{v:02X}"
        if self.op == "eq":
            return f"{self.path} == {v}"
        if self.op == "approx":
            return f"{self.path} ≈ {v} ± {self.tol}"
        sym = {"ne": "!=", "in": "in", "not_in": "not in", "gt": ">", "ge": ">=", "lt": "<", "le": "<="}[self.op]
        return f"{self.path} {sym} {v}"


@dataclass
class Step:
    """One step. `kind` is send, poll, wait, prompt, preset or task (includes are expanded)."""

    kind: str
    name: str
    source: Path
    line: int
    number: str  # "3", or "5.2" for the second step of the include that is step 5
    command: Command | None = None
    set: dict[str, Any] = field(default_factory=dict)  # may hold ${var} text, replaced at run time
    expect: list[Condition] = field(default_factory=list)
    until: list[Condition] = field(default_factory=list)
    save: dict[str, str] = field(default_factory=dict)  # variable -> reply field path
    every: float = 0.5
    timeout: float = 30.0
    reply_timeout: float | None = None
    seconds: float = 0.0  # wait
    text: str = ""  # prompt
    preset: str = ""  # "folder/name"
    task_path: Path | None = None
    note: str = ""
    #: the include chain's variables for this step (an include's `variables:`)
    scope: dict[str, Any] = field(default_factory=dict)

    @property
    def title(self) -> str:
        return self.name or self.default_name()

    def default_name(self) -> str:
        if self.kind in ("send", "poll") and self.command is not None:
            return f"{self.kind} {self.command.hex} {self.command.en}"
        if self.kind == "wait":
            return f"wait {self.seconds:g} s"
        if self.kind == "prompt":
            return self.text
        if self.kind == "preset":
            return f"preset {self.preset}"
        if self.kind == "task":
            return f"task {self.task_path.name if self.task_path else ''}"
        return self.kind


@dataclass
class Checklist:
    title: str
    path: Path
    steps: list[Step]
    description: str = ""
    site: str = ""
    vehicle: str = ""
    variables: dict[str, Any] = field(default_factory=dict)
