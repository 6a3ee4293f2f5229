"""Hypothesis strategies derived from the registry's own field view: valid values for any layout."""

from __future__ import annotations

import string

from hypothesis import strategies as st

from kctool.protocol import types as T
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case

ASCII = string.ascii_letters + string.digits + "_-."


def number(f: FieldInfo, meta=None):
    meta = meta or f.meta
    if meta.choices and not meta.open_choices:
        return st.sampled_from(sorted(meta.codes))
    r = meta.range or T.INT_LIMITS.get(f.code or "")
    if f.code == "f":
        floats = st.floats(width=32, allow_nan=False, allow_infinity=False)
        return floats if r is None else floats.filter(lambda x: r[0] <= x <= r[1])
    if f.code == "d":
        lo, hi = r if r else (None, None)
        return st.floats(min_value=lo, max_value=hi, allow_nan=False, allow_infinity=False)
    return st.integers(int(r[0]), int(r[1]))


def _max_items(info: StructInfo, f: FieldInfo, default: int) -> int:
    hi = default if f.capacity is None else f.capacity
    for c in info.fields:
        if c.shape == "count" and c.count_ref == f.name and c.meta.range is not None:
            hi = min(hi, int(c.meta.range[1]))
    return hi


def _min_items(info: StructInfo, f: FieldInfo) -> int:
    for c in info.fields:
        if c.shape == "count" and c.count_ref == f.name and c.meta.range is not None:
            return max(0, int(c.meta.range[0]))
    return 0


def draw_struct(draw, info: StructInfo, scope, max_table: int = 3) -> dict:
    value: dict = {}
    inner = (value, scope)
    for f in info.fields:
        if not f.settable:
            continue
        value[f.name] = draw_field(draw, info, f, inner, max_table)
    return value


def _nonzero_tail(items):
    def nz(v):
        if isinstance(v, dict):
            return any(nz(x) for x in v.values())
        if isinstance(v, (list, bytes, str)):
            return len(v) > 0 and (any(v) if not isinstance(v, str) else True)
        return bool(v)
    while items and not nz(items[-1]):
        items.pop()
    return items


def draw_field(draw, info: StructInfo, f: FieldInfo, scope, max_table: int):
    if f.shape == "number":
        return draw(number(f))
    if f.shape == "text":
        return draw(st.text(alphabet=ASCII, max_size=f.size))
    if f.shape == "bytes":
        if f.size is None:
            return draw(st.binary(max_size=16))
        if f.name == "auth_code":
            return draw(st.binary(min_size=f.size, max_size=f.size))
        # as decoded: no zero padding, and an all-zero value is one zero byte (never empty)
        return draw(st.binary(max_size=min(f.size, 24))).rstrip(b"\0") or b"\0"
    if f.shape == "bits":
        out = {}
        for b in f.bits:
            if b.meta.choices and not b.meta.open_choices:
                out[b.name] = draw(st.sampled_from(sorted(b.meta.codes)))
            else:
                out[b.name] = draw(st.integers(0, (1 << b.width) - 1))
        return out
    if f.shape == "list":
        hi = _max_items(info, f, f.capacity)
        items = draw(st.lists(number(f), min_size=_min_items(info, f), max_size=min(hi, 8)))
        return items if f.count_ref else _nonzero_tail(items)
    if f.shape == "struct":
        return draw_struct(draw, f.struct, scope, max_table)
    if f.shape == "variant":
        case = pick_case(f.variant, scope)
        if case is None:
            return draw(st.binary(max_size=8))
        return draw_struct(draw, case, scope, max_table)
    if f.shape == "table":
        hi = min(_max_items(info, f, max_table), max_table)
        lo = min(_min_items(info, f), hi)
        n = draw(st.integers(lo, hi))
        items = []
        for _ in range(n):
            el = f.element
            if isinstance(el, VariantInfo):
                el = pick_case(el, scope)
            items.append(draw_struct(draw, el, scope, max(1, max_table - 1)))
        return items if f.count_ref else _nonzero_tail(items)
    raise AssertionError(f.shape)


def values_for(info: StructInfo, max_table: int = 3):
    return st.composite(lambda draw: draw_struct(draw, info, None, max_table))()


def strip_derived(info: StructInfo, value, scope=None):
    """A decoded value without the fields the codec derives (counts, sizes)."""
    if not isinstance(value, dict):
        return value
    out = {}
    inner = (value, scope)
    for f in info.fields:
        if f.name not in value or not f.settable:
            continue
        v = value[f.name]
        if f.shape == "struct":
            v = strip_derived(f.struct, v, inner)
        elif f.shape == "variant":
            case = pick_case(f.variant, inner)
            v = strip_derived(case, v, inner) if case else v
        elif f.shape == "table":
            el = f.element
            v = [strip_derived(pick_case(el, inner) if isinstance(el, VariantInfo) else el, x, inner) for x in v]
        out[f.name] = v
    return out
