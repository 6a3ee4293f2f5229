"""What an engineer types into a number field, read exactly — never clamped, rounded or truncated.

`read_number(text, ...)` returns the value that will be encoded, or a `Problem` saying why there
is none: ``required`` (empty), ``not_a_number``, ``not_whole`` (1.5 in an integer field) or
``out_of_range`` (with the range). Accepted: ``1e3``, ``0x1F`` (integer fields), a leading ``+``,
and a comma as the decimal separator where the locale writes one (``decimal_point=","``).

`InvalidValue` stands in a form's body for a field whose text is no value: the body can be
walked for them (`invalid_values`), so every invalid field is listed, in whichever table row it is,
and nothing holding one is ever encoded.

No Qt here: the editors translate the problems (kctool.ui.forms.editors).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from typing import Any

REQUIRED, NOT_A_NUMBER, NOT_WHOLE, OUT_OF_RANGE = "required", "not_a_number", "not_whole", "out_of_range"
#: float32 on the wire
F32_MAX = 3.4028234663852886e38

_HEX = re.compile(r"^([+-]?)0[xX]([0-9a-fA-F]+)$")
_DEC = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")


@dataclass(frozen=True)
class Problem:
    kind: str
    low: float | None = None
    high: float | None = None


@dataclass(frozen=True)
class InvalidValue:
    """A field's text that is not a value, with the reason shown to the user."""

    text: str
    reason: str

    def __str__(self) -> str:
        return f"⚠ {self.text}"


def invalid_values(value: Any, path: str = "") -> list[tuple[str, InvalidValue]]:
    """Every `InvalidValue` inside a body, with its codec path (``segments[2].speed``)."""
    out: list[tuple[str, InvalidValue]] = []
    if isinstance(value, InvalidValue):
        out.append((path, value))
    elif isinstance(value, dict):
        for k, v in value.items():
            out.extend(invalid_values(v, f"{path}.{k}" if path else str(k)))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            out.extend(invalid_values(v, f"{path}[{i}]"))
    return out


def _normalise(text: str, decimal_point: str) -> str | None:
    """`text` with a point as the decimal separator, or None where a separator is not allowed."""
    if "," in text:
        if decimal_point != "," or "." in text or text.count(",") > 1:
            return None
        return text.replace(",", ".")
    return text


def read_number(text: str, *, integer: bool, low: float | None, high: float | None,
                decimal_point: str = ".") -> tuple[int | float | None, Problem | None]:
    """(value, None) or (None, Problem). `low`/`high`: the inclusive range in the field's unit."""
    t = text.strip().replace("\u2212", "-")  # a typographic minus is a minus
    if not t:
        return None, Problem(REQUIRED)
    value: int | float
    m = _HEX.match(t)
    if m is not None:
        if not integer:
            return None, Problem(NOT_A_NUMBER)
        value = int(m.group(2), 16) * (-1 if m.group(1) == "-" else 1)
    else:
        t = _normalise(t, decimal_point)
        if t is None or not _DEC.match(t):
            return None, Problem(NOT_A_NUMBER)
        if integer:
            try:
                d = Decimal(t)
            except InvalidOperation:
                return None, Problem(NOT_A_NUMBER)
            if d.adjusted() > 40:  # 1e999999: out of every range, and never built as an int
                return None, Problem(OUT_OF_RANGE, low, high)
            if d != d.to_integral_value():
                return None, Problem(NOT_WHOLE)
            value = int(d)
        else:
            value = float(t)
            if not math.isfinite(value):
                return None, Problem(OUT_OF_RANGE, low, high)
    if (low is not None and value < low) or (high is not None and value > high):
        return None, Problem(OUT_OF_RANGE, low, high)
    return value, None


def format_bound(v: float) -> str:
    """A range end as people read it: −π, π/2, 65535, 0.5."""
    for mult, name in ((1, "π"), (2, "2π"), (0.5, "π/2")):
        if abs(abs(v) - mult * math.pi) < 1e-6:
            return ("−" if v < 0 else "") + name
    if float(v).is_integer():
        text = str(int(v))
    else:
        text = f"{v:.6g}"
    return text.replace("-", "−")


def format_range(low: float | None, high: float | None, unit: str | None) -> str:
    lo = "−∞" if low is None else format_bound(low)
    hi = "∞" if high is None else format_bound(high)
    return f"{lo}…{hi}" + (f" {unit}" if unit else "")


def format_value(v: float, integer: bool) -> str:
    """The text for a value set from code (defaults, presets): exact, shortest (Python's repr)."""
    if integer:
        return str(int(v))
    text = repr(float(v))
    if text.endswith(".0"):
        text = text[:-2]
    return "0" if text == "-0" else text
