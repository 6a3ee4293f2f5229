"""Problems found in a checklist file: each names the file, the line and the field.

A checklist is read whole and every problem is collected, so an engineer fixes a file in one
pass rather than one error per run. `ChecklistError` carries the list; its text is one line
per problem, fit for a terminal or a message box::

    site-a/first-drive.yaml:14: step 3: unknown key 'expct'; did you mean 'expect'?
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass

from kctool.errors import InputFileError


@dataclass(frozen=True)
class Problem:
    path: str  # the checklist file
    line: int | None  # 1-based
    where: str  # "step 3", "step 3 expect.x", "variables" …
    message: str

    def __str__(self) -> str:
        loc = f"{self.path}:{self.line}" if self.line else self.path
        return f"{loc}: {self.where}: {self.message}" if self.where else f"{loc}: {self.message}"


class ChecklistError(InputFileError):
    """The checklist cannot run; `problems` lists every finding (file, line, field)."""

    def __init__(self, problems: Iterable[Problem]) -> None:
        self.problems = list(problems)
        first = self.problems[0] if self.problems else None
        super().__init__("\n".join(str(p) for p in self.problems) or "invalid checklist")
        # InputFileError formats path:line itself; keep the per-problem text as the message
        self.args = ("\n".join(str(p) for p in self.problems),)
        self.path = first.path if first else None
        self.line = first.line if first else None

    def __str__(self) -> str:
        return self.args[0]


def did_you_mean(word: str, options: Iterable[str]) -> str:
    """"; did you mean 'expect'?" for the closest option, or ""."""
    close = difflib.get_close_matches(str(word), list(options), n=1, cutoff=0.5)
    return f"; did you mean '{close[0]}'?" if close else ""
