"""The condition language of ``expect:`` and ``until:``, and reading reply fields by path.

::

    expect:
      exec: 0x00                        # the reply's execution code
      task_status: {in: [2, 4]}
      x: {approx: 5.0, tol: 0.05}
      battery: {gt: 0.2}
      mode: 1                           # a plain value means equal

A field path reaches into tables and derived values: ``members[0].value`` (0x02's split values),
``advanced_area_ids[1]``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from kctool.checklists.model import Condition
from kctool.checklists.schema import EXEC
from kctool.errors import LocalProtocolError
from kctool.protocol.codec import Packet
from kctool.protocol.fieldpath import parse_path

_MISSING = object()


@dataclass(frozen=True)
class CheckResult:
    condition: Condition
    got: Any
    ok: bool

    @property
    def expected(self) -> str:
        return self.condition.describe()

    @property
    def got_text(self) -> str:
        return got_text(self.condition.path, self.got)


def got_text(path: str, value: Any) -> str:
    if value is _MISSING:
        return "(no such field in the reply)"
    if value is None:
        return "(no reply)"
    if path == EXEC and isinstance(value, int):
        return f"0x{value:02X}"
    if isinstance(value, (bytes, bytearray)):
        return bytes(value).hex(" ")
    if isinstance(value, float):
        return f"{value:.6g}"
    return repr(value) if isinstance(value, str) else str(value)


def field_value(packet: Packet | None, path: str) -> Any:
    """The value at `path` in a reply (body, then derived values); `_MISSING` if absent."""
    if packet is None:
        return None
    if path == EXEC:
        return packet.exec_code
    try:
        parts = parse_path(path)
    except LocalProtocolError:
        return _MISSING
    cur: Any = {**packet.derived, **packet.body}
    for part in parts:
        if isinstance(part, int):
            if not isinstance(cur, (list, tuple)) or part >= len(cur):
                return _MISSING
            cur = cur[part]
        else:
            if not isinstance(cur, dict) or part not in cur:
                return _MISSING
            cur = cur[part]
    return cur


def _num(v: Any) -> float | None:
    if isinstance(v, bool):
        return float(v)
    if isinstance(v, (int, float)):
        return float(v)
    return None


def _as_number(v: Any) -> float | None:
    """A number, or text that reads as one ("2": a point id kept as text in a variable)."""
    n = _num(v)
    if n is None and isinstance(v, str):
        try:
            return float(int(v, 0)) if v.strip().lower().startswith("0x") else float(v)
        except ValueError:
            return None
    return n


def holds(cond: Condition, got: Any) -> bool:
    if got is _MISSING or got is None:
        return False
    op, want = cond.op, cond.value
    if isinstance(got, (bytes, bytearray)):
        # padded byte fields (0x00/0x01 values) come back without their zero padding
        got = bytes(got).rstrip(b"\0")
        want = [_hex(w) for w in want] if op in ("in", "not_in") and isinstance(want, list) else _hex(want)
    if op == "eq":
        return _equal(got, want)
    if op == "ne":
        return not _equal(got, want)
    if op in ("in", "not_in"):
        if not isinstance(want, (list, tuple)):  # a saved variable that turned out not to be a list
            return False
        found = any(_equal(got, w) for w in want)
        return found if op == "in" else not found
    g, w = _num(got), _as_number(want)
    if g is None or w is None or math.isnan(g):
        return False
    if op == "approx":
        return abs(g - w) <= cond.tol
    return {"gt": g > w, "ge": g >= w, "lt": g < w, "le": g <= w}[op]


def _hex(want: Any) -> Any:
    """Hex text ("2a 00 00 00") as bytes without trailing zeros; anything else unchanged."""
    if isinstance(want, str):
        try:
            return bytes.fromhex(want.replace(":", " ")).rstrip(b"\0")
        except ValueError:
            return want
    return want


def _equal(got: Any, want: Any) -> bool:
    g, w = _num(got), _num(want)
    if g is not None and w is None:
        w = _as_number(want)
    if g is not None and w is not None:
        return g == w
    if isinstance(got, str) and isinstance(want, str):
        return got.rstrip("\0") == want
    return got == want


def check(conditions: list[Condition], packet: Packet | None) -> list[CheckResult]:
    out = []
    for c in conditions:
        got = field_value(packet, c.path)
        out.append(CheckResult(c, got, holds(c, got)))
    return out
