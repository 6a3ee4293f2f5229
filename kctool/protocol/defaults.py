"""Starting values and value carry-over for forms, derived from the schema (no Qt).

The top level starts from the codec's own ``compile_layout(layout).defaults()``; nested values
(a new table row, a variant case that was just chosen) start from the same field defaults.
"""

from __future__ import annotations

import copy
from typing import Any

from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case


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


def struct_default(info: StructInfo, parent: tuple | None = None) -> dict:
    out: dict[str, Any] = {}
    scope = (out, parent)
    for f in info.fields:
        if not f.settable:
            continue
        if f.shape == "variant":
            case = pick_case(f.variant, scope)
            out[f.name] = struct_default(case, scope) if case is not None else b""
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
                new[f.name] = copy.deepcopy(old[f.name])
    return new


def _same_kind(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool):
        return False
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return isinstance(a, float) == isinstance(b, float) or isinstance(b, float)
    return type(a) is type(b)
