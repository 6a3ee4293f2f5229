"""Field metadata: what a human needs to know about a field, beside how it is laid out.

Every field of every packet carries one `FieldMeta`. The GUI builds its forms from it (labels,
units, ranges, combo boxes), the CLI its help, the hex view its tooltips, the JSON output its
enum labels and the codec its range checks — so none of them re-types a label or a limit.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from kctool.protocol import labels


@dataclass(frozen=True)
class Choice:
    """One allowed code of an enumerated field, with its bilingual label."""

    code: int
    zh: str
    en: str

    def label(self, lang: str = "en") -> str:
        return labels.text(self.zh, self.en, lang)


class FieldKind(enum.Enum):
    VALUE = "value"  # an ordinary value the user sets or reads
    RESERVED = "reserved"  # must be zero; hidden in forms, checked on decode
    COUNT = "count"  # derived from the length of another field on encode
    SIZE = "size"  # derived from the byte size of another field on encode


@dataclass(frozen=True)
class Required:
    """A field that selects a target (point id, path ids, variable name) must be given — non-empty
    text or a non-empty list — always, or only while every sibling field named in `when` holds one
    of its codes: ``Required.when(operation={0, 4}, mode={0})``. Forms refuse to send without it."""

    conditions: tuple[tuple[str, frozenset[int]], ...] = ()

    @classmethod
    def when(cls, **conditions: Any) -> "Required":
        return cls(tuple((name, frozenset(int(c) for c in codes)) for name, codes in conditions.items()))

    def applies(self, siblings: Any) -> bool:
        """Whether the field is required given its struct's values (a mapping)."""
        return all(siblings.get(name) in codes for name, codes in self.conditions)

    @staticmethod
    def missing(value: Any) -> bool:
        return value is None or (isinstance(value, (str, bytes, list, tuple)) and len(value) == 0)


@dataclass(frozen=True)
class FieldMeta:
    zh: str
    en: str
    unit: str | None = None
    #: inclusive (low, high); None means "whatever the wire type holds"
    range: tuple[float, float] | None = None
    choices: tuple[Choice, ...] = ()
    #: True where codes beyond `choices` are legal (e.g. "others: cancel task")
    open_choices: bool = False
    default: Any = None
    help_zh: str = ""
    help_en: str = ""
    kind: FieldKind = FieldKind.VALUE
    #: set on fields a later edition put into bytes our spec reserves (supplement, last section)
    later_edition: bool = False
    #: codes people read in hex (command codes, event codes, action types)
    hex: bool = False
    #: the field selects a target and must be given (where its command's mode needs it)
    required: Required | None = None
    extra: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    def label(self, lang: str = "en") -> str:
        return labels.text(self.zh, self.en, lang)

    def help(self, lang: str = "en") -> str:
        return labels.text(self.help_zh, self.help_en, lang)

    def choice(self, code: int) -> Choice | None:
        for c in self.choices:
            if c.code == code:
                return c
        return None

    @cached_property
    def codes(self) -> frozenset[int]:
        return frozenset(c.code for c in self.choices)


class CodeTable(enum.IntEnum):
    """A spec code table with names: each member is a code carrying its bilingual label.

    ::

        class QrControl(CodeTable):
            PAUSE_AT_POINT = 0x00, "到点暂停任务", "pause at the next point"
            CANCEL = 0x02, "取消任务", "cancel"

    The enum *is* the table: ``choices(QrControl)`` gives the field's `Choice` tuple, so forms,
    JSON labels and the codec's code checks see exactly the names code uses
    (``QrControl.CANCEL`` instead of ``0x02``). Members are ints on the wire and in bodies.
    """

    zh: str
    en: str

    def __new__(cls, code: int, zh: str = "", en: str = "") -> "CodeTable":
        obj = int.__new__(cls, code)
        obj._value_ = code
        obj.zh, obj.en = zh, en
        return obj

    def label(self, lang: str = "en") -> str:
        return labels.text(self.zh, self.en, lang)

    @classmethod
    def choices(cls, *members: "CodeTable") -> tuple[Choice, ...]:
        """The table as choices; with `members`, only those (a command that accepts a subset)."""
        return tuple(Choice(int(m), m.zh, m.en) for m in (members or tuple(cls)))

    @classmethod
    def codes(cls) -> frozenset[int]:
        return frozenset(int(m) for m in cls)


def choices(table: "dict[int, tuple[str, str]] | type[CodeTable]") -> tuple[Choice, ...]:
    """Build choices from ``{code: (zh, en)}`` (the shape the spec's tables have) or a `CodeTable`."""
    if isinstance(table, type) and issubclass(table, CodeTable):
        return table.choices()
    return tuple(Choice(code, zh, en) for code, (zh, en) in table.items())


#: 0/1 flags that read "no/yes".
NO_YES = choices({0: ("否", "no"), 1: ("是", "yes")})
DISABLE_ENABLE = choices({0: ("不启用", "disabled"), 1: ("启用", "enabled")})
