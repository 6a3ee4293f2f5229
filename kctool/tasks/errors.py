"""Errors of the task tools, as project error types (never a bare Exception).

`TaskError` is a `LocalProtocolError`: the task, as given, cannot be sent (too long, a value the
protocol refuses). `index` is the 0-based segment index when one segment is to blame; messages
count segments from 1, as the vendor tool's "路段 1" does. `TaskFileError` is an `InputFileError`
for JSON/CSV files and lists every problem found, each naming its file line and column.
"""

from __future__ import annotations

from dataclasses import dataclass

from kctool.errors import InputFileError, LocalProtocolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, WithText


class TaskError(LocalProtocolError):
    def __init__(self, message: str, *, index: int | None = None, field: str | None = None) -> None:
        super().__init__(message, field=field)
        self.index = index


@dataclass(frozen=True)
class FileProblem(WithText):
    """One bad place in a task file: `line` is the file line (1-based), `column` a header name;
    `text` the sentence as a `Text` (the GUI shows it translated), `message` its English."""

    line: int | None
    column: str | None
    text: Text

    def __str__(self) -> str:
        return self.describe(with_line=True)

    def describe(self, *, with_line: bool) -> str:
        return str(self.describe_text(with_line=with_line))

    def describe_text(self, *, with_line: bool) -> Text:
        """"line 4, column 'speed': …" as a `Text`."""
        where: list[Text] = []
        if with_line and self.line is not None:
            where.append(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "line {n}"), n=self.line))
        if self.column is not None:
            where.append(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "column {name!r}"), name=self.column))
        if not where:
            return self.text
        return Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "{where}: {message}"),
                    where=Text.join(", ", where), message=self.text)


class TaskFileError(InputFileError):
    """A task file (JSON or CSV) could not be read; `problems` holds every finding (up to a cap)."""

    def __init__(self, problems: list[FileProblem], *, path: str | None = None) -> None:
        first = problems[0]
        more = len(problems) - 1
        # with a path, InputFileError writes "path:line: "; without one the line goes in the text
        text = first.describe(with_line=path is None)
        text += f" (and {more} more problem{'s' if more > 1 else ''})" if more else ""
        super().__init__(text, path=path, line=first.line if path is not None else None)
        self.first_line = first.line
        self.problems = problems

    def report(self) -> str:
        """Every problem, one a line, for a dialog or the terminal."""
        return str(self.report_text())

    def report_text(self) -> Text:
        """`report` as a `Text` (the GUI shows it translated)."""
        if not self.path:
            return Text.join("\n", [p.describe_text(with_line=True) for p in self.problems])
        return Text.join("\n", [
            Text(None, "{path}:{line}: {problem}", path=self.path, line=p.line, problem=p.describe_text(with_line=False))
            if p.line is not None else Text(None, "{path}: {problem}", path=self.path, problem=p.describe_text(with_line=True))
            for p in self.problems])
