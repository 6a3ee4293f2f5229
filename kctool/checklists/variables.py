"""``${name}`` variables and request bodies built from a step's ``set:``.

A value that is exactly ``"${x}"`` takes the variable's own value (a number stays a number); a
variable inside other text is written into it (``"P${n}"``). Text set on a field with a code
table may be the code's English or Chinese label (``mode: manual``), as on the command line.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol.fieldpath import parse_value
from kctool.protocol.registry import Command
from kctool.protocol.schema import schema_of

VAR = re.compile(r"\$\{([A-Za-z_][A-Za-z0-9_.]*)\}")
NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def names_in(value: Any) -> list[str]:
    """Variable names used anywhere in `value` (text, lists, mappings)."""
    if isinstance(value, str):
        return VAR.findall(value)
    if isinstance(value, dict):
        return [n for v in value.values() for n in names_in(v)]
    if isinstance(value, (list, tuple)):
        return [n for v in value for n in names_in(v)]
    return []


def substitute(value: Any, variables: Mapping[str, Any]) -> Any:
    """`value` with every ``${name}`` replaced; raises KeyError(name) for an unknown one."""
    if isinstance(value, str):
        whole = VAR.fullmatch(value)
        if whole:
            return variables[whole.group(1)]
        return VAR.sub(lambda m: str(variables[m.group(1)]), value)
    if isinstance(value, dict):
        return {k: substitute(v, variables) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [substitute(v, variables) for v in value]
    return value


def parse_var(text: str) -> tuple[str, Any]:
    """``k=v`` from the command line; the value is a number where it reads as one."""
    name, sep, raw = text.partition("=")
    name = name.strip()
    if not sep or not NAME.fullmatch(name):
        raise LocalProtocolError(f"--var {text!r}: expected NAME=VALUE")
    return name, plain(raw)


def plain(raw: str) -> Any:
    t = raw.strip()
    for conv in (int, float):
        try:
            return conv(t, 0) if conv is int else conv(t)
        except ValueError:
            continue
    return raw


def request_body(command: Command, values: Mapping[str, Any]) -> dict[str, Any]:
    """Set values (variables already replaced) as the codec takes them: labels of code tables and
    hex text of byte fields converted by the field's declaration; unknown fields refused."""
    if command.request is None:
        if values:
            raise LocalProtocolError(f"{command.hex} {command.en} takes no request data; "
                                     f"got {', '.join(map(str, values))}", field=str(next(iter(values))))
        return {}
    info = schema_of(command.request)
    body: dict[str, Any] = {}
    for name, value in values.items():
        f = info.field(str(name))
        if f is None or not f.settable:
            known = ", ".join(x.name for x in info.settable_fields)
            raise LocalProtocolError(f"{command.hex} has no request field '{name}' (fields: {known})",
                                     field=str(name))
        if isinstance(value, str) and f.shape in ("number", "bytes", "list"):
            value = parse_value(f, value, str(name))
        elif f.shape == "text" and isinstance(value, (int, float)) and not isinstance(value, bool):
            value = str(value)  # --var target=2 on a text field (0x16 point_id)
        body[str(name)] = value
    return body
