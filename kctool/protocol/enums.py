"""A named enum for any choices table of the registry, generated from the table itself.

The tables code outside the protocol names often are declared as `CodeTable` enums with
hand-chosen names (`ExecCode`, `NavOperation`, `QrControl` …). Every other choices table —
``0x17 reply charging``, ``0xE2 reply run_status`` … — gets its enum here, on demand, with
member names made from the table's English labels::

    from kctool.protocol.enums import code_enum
    Charging = code_enum(0x17, "charging")           # reply field (the request if the reply has none)
    Charging.YES == 1; Charging(1).label("zh") == "正在充电"

A field declared with a `CodeTable` returns that very enum. Names are upper-case words of the
label ("heading to the target" → HEADING_TO_THE_TARGET); a name two codes would share gets
its code appended.
"""

from __future__ import annotations

import re
from functools import lru_cache

from kctool.protocol.fieldpath import parse_path
from kctool.protocol.meta import Choice, CodeTable, FieldMeta
from kctool.protocol.schema import schema_of


def member_name(label: str, code: int) -> str:
    words = re.findall(r"[A-Za-z0-9]+", label)
    name = "_".join(w.upper() for w in words) or f"CODE_{code}"
    return f"_{name}" if name[0].isdigit() else name


def _meta_at(layout, path: str) -> FieldMeta | None:
    info = schema_of(layout)
    f = None
    for part in parse_path(path):
        if isinstance(part, int):
            continue
        if info is None:
            return None
        f = info.field(part)
        if f is None:
            return None
        el = f.struct or f.element
        info = el if el is not None and hasattr(el, "field") else None
    return f.meta if f is not None else None


def enum_of(title: str, choices: tuple[Choice, ...]) -> type[CodeTable]:
    """A `CodeTable` with `choices` as members (names from their English labels)."""
    names: dict[str, int] = {}
    members = []
    for c in choices:
        name = member_name(c.en, c.code)
        if name in names:
            name = f"{name}_{c.code:X}"
        names[name] = c.code
        members.append((name, (c.code, c.zh, c.en)))
    return CodeTable(title, members)  # type: ignore[return-value]


@lru_cache(maxsize=None)
def code_enum(command: int | str, field: str, *, request: bool | None = None) -> type[CodeTable]:
    """The enum of `command`'s field `field` (a dotted path: ``"running.agv_state"``).

    `request` True/False picks the layout; None tries the reply, then the request. Raises
    KeyError when there is no such field, ValueError when it has no choices table.
    """
    from kctool.protocol.codec import REGISTRY

    cmd = REGISTRY.lookup(command)
    layouts = {True: (cmd.request,), False: (cmd.reply,), None: (cmd.reply, cmd.request)}[request]
    for layout in layouts:
        meta = _meta_at(layout, field) if layout is not None else None
        if meta is None:
            continue
        if not meta.choices:
            raise ValueError(f"{cmd.hex} {field} has no code table")
        declared = meta.extra.get("enum")
        if declared is not None:
            return declared
        return enum_of(f"{cmd.key}.{field}".replace(".", "_").title().replace("_", ""), meta.choices)
    raise KeyError(f"{cmd.hex} has no field {field!r}")
