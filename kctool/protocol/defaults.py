"""A layout's default body — the one rule — and value carry-over, derived from the schema (no Qt).

`default_body(layout)` is what a form, a new task segment, a new table row and a preset start
from: every settable field at its declared default, else zero (``0.0`` for floats, ``""`` for
text, ``b""`` for bytes); bit fields as a dict of their bits; a nested struct as its own default
body; a variant as the default body of the case its key selects; a table with as many default
rows as its count's range requires (0xF1/0xF5: one segment), so the default body encodes.
Counts, sizes and reserved bytes are left out (the codec derives them).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case, schema_of
from kctool.protocol.values import copy_values


def field_default(f: FieldInfo, scope: tuple | None = None) -> Any:
    d = f.meta.default
    if f.shape == "number":
        if d is None:
            return 0.0 if f.is_float else 0
        return float(d) if f.is_float else d
    if f.shape == "text":
        return d or ""
    if f.shape == "bytes":
        return bytes(d) if d else b""
    if f.shape == "bits":
        return {b.name: (b.meta.default or 0) for b in f.bits}
    if f.shape in ("list", "table"):
        return list(d) if isinstance(d, list) else []
    if f.shape == "struct":
        return struct_default(f.struct, scope)
    if f.shape == "variant":
        return {}
    return None


def default_body(layout) -> dict:
    """The default body of a struct layout (a fresh copy each call)."""
    return copy_values(_default_body(layout))


@lru_cache(maxsize=None)
def _default_body(layout) -> dict:
    return struct_default(schema_of(layout))


def _min_rows(info: StructInfo, f: FieldInfo) -> int:
    count = info.field(f.count_ref) if f.count_ref and not f.count_ref.startswith("_.") else None
    r = count.meta.range if count is not None else None
    return int(r[0]) if r is not None and r[0] > 0 else 0


def struct_default(info: StructInfo, parent: tuple | None = None) -> dict:
    out: dict[str, Any] = {}
    scope = (out, parent)
    for f in info.fields:
        if not f.settable:
            continue
        if f.shape == "variant":
            case = pick_case(f.variant, scope)
            out[f.name] = struct_default(case, scope) if case is not None else b""
        elif f.shape == "table" and not f.meta.default:
            out[f.name] = [element_default(f, scope) for _ in range(_min_rows(info, f))]
        else:
            out[f.name] = field_default(f, scope)
    return out


def element_default(f: FieldInfo, scope: tuple | None) -> Any:
    """A new row for table/list `f`; `scope` is that of the struct holding the table."""
    el = f.element
    if isinstance(el, VariantInfo):
        case = pick_case(el, scope) if scope is not None else el.case(min(el.cases))
        return struct_default(case, scope) if case is not None else b""
    if isinstance(el, StructInfo):
        return struct_default(el, scope)
    return 0


def carry_over(old: Any, case: StructInfo | None, scope: tuple | None) -> Any:
    """A value for `case` that keeps the fields `old` shares with it (same name and shape)."""
    if case is None:
        return old if isinstance(old, (bytes, bytearray)) else b""
    new = struct_default(case, scope)
    if isinstance(old, dict):
        for f in case.fields:
            if f.settable and f.name in old and _same_kind(old[f.name], new.get(f.name)):
                new[f.name] = copy_values(old[f.name])
    return new


def _same_kind(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return False
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return isinstance(a, float) == isinstance(b, float) or isinstance(b, float)
    return type(a) is type(b)
