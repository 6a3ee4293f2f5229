"""What one decode or encode carries along: the buffer and its findings, the encode options,
and how field references ("count", "_.count") find their value."""

from __future__ import annotations

from typing import Any

from kctool.protocol.diagnostics import Diagnostic, Severity, Span
from kctool.protocol.meta import FieldMeta

__all__ = ["DecodeState", "EncodeState", "resolve", "_NO_META", "_Truncated", "Span"]

_NO_META = FieldMeta("", "")


class _Truncated(Exception):
    """Raised inside a decode when the data ends; the partial value is already in place."""


class DecodeState:
    __slots__ = ("buf", "end", "base", "diags", "spans")

    def __init__(self, buf: bytes, base: int, want_spans: bool) -> None:
        self.buf = buf
        self.end = len(buf)
        self.base = base  # offset of buf[0] inside the datagram, for reporting
        self.diags: list[Diagnostic] = []
        self.spans: list[Span] | None = [] if want_spans else None

    def note(self, severity: Severity, code: str, message: str, pos: int | None, field: str | None) -> None:
        off = None if pos is None else self.base + pos
        self.diags.append(Diagnostic(severity, code, message, off, field))

    def truncated(self, pos: int, need: int, path: str) -> None:
        have = self.end - pos
        self.note(Severity.ERROR, "truncated",
                  f"data ends inside '{path}': it needs {need} byte(s), {max(have, 0)} left",
                  pos, path)
        raise _Truncated


class EncodeState:
    __slots__ = ("keep_counts", "unchecked")

    def __init__(self, keep_counts: bool = False, unchecked: bool = False) -> None:
        self.keep_counts = keep_counts  # write given counts/sizes instead of deriving them
        self.unchecked = unchecked  # skip range/choice checks (fault testing)


def resolve(scope: tuple, ref: str) -> Any:
    """`scope` is (obj, parent_scope); refs are "name" or "_.name"."""
    while ref.startswith("_."):
        scope = scope[1]
        ref = ref[2:]
    return scope[0].get(ref)

