"""What the decoder noticed about a datagram, with where it noticed it."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from kctool.protocol.text import QT_TRANSLATE_NOOP, Text

_SEVERITY_TEXT = (QT_TRANSLATE_NOOP("kctool.protocol", "info"), QT_TRANSLATE_NOOP("kctool.protocol", "warning"),
                  QT_TRANSLATE_NOOP("kctool.protocol", "error"))


class Severity(enum.IntEnum):
    INFO = 0
    WARNING = 1
    ERROR = 2

    @property
    def label(self) -> str:
        return self.name.lower()

    @property
    def text(self) -> Text:
        """`label` as a `Text` the GUI shows translated."""
        return Text("kctool.protocol", _SEVERITY_TEXT[self.value])


@dataclass(frozen=True)
class Diagnostic:
    """One finding. `offset` is the byte offset in the whole datagram (header included)."""

    severity: Severity
    code: str  # stable identifier, e.g. "trailing-bytes"; tests and tools match on it
    message: str
    offset: int | None = None
    field: str | None = None

    def __init__(self, severity: Severity, code: str, message: str, offset: int | None = None,
                 field: str | None = None) -> None:
        # what the generated frozen __init__ does, at half its cost (one per finding on the decode path)
        self.__dict__.update(severity=severity, code=code, message=message, offset=offset, field=field)

    def escalated(self) -> "Diagnostic":
        """The strict-mode version: warnings become errors."""
        if self.severity is Severity.WARNING:
            return Diagnostic(Severity.ERROR, self.code, self.message, self.offset, self.field)
        return self

    def __str__(self) -> str:
        where = f" @0x{self.offset:02X}" if self.offset is not None else ""
        return f"{self.severity.label}{where} [{self.code}] {self.message}"


@dataclass(frozen=True)
class Span:
    """Where one decoded field sits in the datagram: what the hex view links to the tree."""

    path: str  # "header.sequence", "body.segments[2].speed"
    offset: int
    size: int
    meta: object  # FieldMeta (typed loosely to keep this module import-free)
    value: object
    wire: str  # spec type name: "U16", "FLOAT", "U8[16]", "struct Landmark"
    group: bool = False  # True for a whole struct/table, False for a leaf
