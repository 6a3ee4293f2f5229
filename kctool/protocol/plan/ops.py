"""Composite operations: a compiled struct (`StructPlan`), tables of structs, variants chosen by
an earlier field, nested structs. Leaf runs of fixed fields are `ChunkOp`s (`chunk.py`)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import construct as cs

from kctool.protocol.diagnostics import Severity, Span
from kctool.protocol.meta import FieldKind, FieldMeta
from kctool.protocol.plan.checks import _as_bytes, refused
from kctool.protocol.text import QT_TRANSLATE_NOOP
from kctool.protocol.plan.chunk import ChunkOp
from kctool.protocol.plan.state import _NO_META, DecodeState, EncodeState, _Truncated, resolve



class StructPlan:
    """A compiled struct: its operations in wire order."""

    def __init__(self, layout: cs.Struct) -> None:
        self.title = getattr(layout, "title", "struct")
        self.layout = layout
        self.ops: list = []
        self.fields: list[tuple[str, FieldMeta]] = []
        self.known: frozenset[str] = frozenset()
        self.fixed_size: int | None = None
        #: values used where a field is not given and something depends on it: variant keys
        #: (they choose a layout) and tables that must hold at least one element
        self.key_defaults: dict[str, Any] = {}
        #: (checked, unchecked) whole-struct packers for single-chunk structs (see _compile)
        self.fast_encode = None
        #: (buf, pos, base, diags, prefix) -> dict for single-chunk structs without bits/lists
        self.fast_value = None
        #: (checked, unchecked) whole-struct encoders value -> bytes | None, for structs of chunks
        #: and tables of fixed elements (see fastpath.struct_packer); None elsewhere
        self.fast_pack = None

    def decode(self, ds: DecodeState, pos: int, scope: tuple, prefix: str) -> tuple[dict, int]:
        if self.fast_value is not None and ds.spans is None and pos + self.fixed_size <= ds.end:
            return self.fast_value(ds.buf, pos, ds.base, ds.diags, prefix), pos + self.fixed_size
        obj: dict = {}
        inner = (obj, scope)
        start = pos
        if ds.spans is not None:
            group_at = len(ds.spans)
        try:
            for op in self.ops:
                pos = op.decode(ds, pos, obj, inner, prefix)
        except _Truncated as exc:
            exc.partial = obj  # the caller attaches what was decoded before the data ended
            raise
        finally:
            if ds.spans is not None and prefix:
                ds.spans.insert(group_at, Span(prefix.rstrip("."), ds.base + start, pos - start, _NO_META,
                                               obj, f"struct {self.title}", group=True))
        return obj, pos

    def encode(self, es: EncodeState, value: Any, scope: tuple, out: bytearray, prefix: str) -> None:
        if self.fast_encode is not None:
            data = self.fast_encode[es.unchecked](value)
            if data is not None:
                out += data
                return
        if not isinstance(value, Mapping):
            raise refused(prefix.rstrip(".") or "body", QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: expected a mapping of fields ({title}), got {value!r}"),
                          field=prefix.rstrip(".") or None, title=self.title, value=value)
        extra = value.keys() - self.known
        if extra:
            name = sorted(extra)[0]
            known = ", ".join(n for n, m in self.fields if m.kind is FieldKind.VALUE) or "(none)"
            raise refused(prefix + name, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: no such field in {title}; known fields: {known}"),
                          title=self.title, known=known)
        if self.key_defaults:
            value = {**self.key_defaults, **value}
        inner = (value, scope)
        for op in self.ops:
            op.encode(es, value, inner, out, prefix)

    def defaults(self) -> dict:
        """The value a form starts from: every settable field at its default."""
        return {name: _default_value(op) for op in self.ops for name, op in _named_ops(op)}


def _named_ops(op) -> list[tuple[str, Any]]:
    if isinstance(op, ChunkOp):
        return [(s.name, s) for s in op.slots if s.kind == "value"]
    if getattr(op, "kind", "value") != "value":
        return []
    return [(op.name, op)]


def _default_value(op) -> Any:
    d = op.default()
    return list(d) if isinstance(d, list) else (dict(d) if isinstance(d, dict) else d)


class TableOp:
    """A counted or fixed-capacity list of structs (or variants)."""

    kind = "value"

    def __init__(self, name: str, meta: FieldMeta, element, count_ref: str | None, capacity: int | None) -> None:
        self.name, self.meta, self.element = name, meta, element
        self.count_ref, self.capacity = count_ref, capacity
        self.count_meta: FieldMeta | None = None
        self.elem_size = getattr(element, "fixed_size", None)

    @property
    def min_count(self) -> int:
        r = self.count_meta.range if self.count_meta is not None else None
        return int(r[0]) if r is not None and r[0] > 0 else 0

    @property
    def limit(self) -> int | None:
        """The most elements an encode accepts: the capacity, or less where the count's range says."""
        limit = self.capacity
        if self.count_meta is not None and self.count_meta.range is not None:
            hi = int(self.count_meta.range[1])
            limit = hi if limit is None else min(limit, hi)
        return limit

    def default(self):
        """As many default elements as the count's range requires (0xF5: one segment)."""
        if not self.min_count or not isinstance(self.element, StructPlan):
            return []
        return [self.element.defaults() for _ in range(self.min_count)]

    def decode(self, ds, pos, obj, scope, prefix):
        path = prefix + self.name
        items: list = []
        obj[self.name] = items
        start = pos
        n = self.capacity if self.capacity is not None else (resolve(scope, self.count_ref) or 0)
        if self.capacity is None and self.elem_size:
            room = (ds.end - pos) // self.elem_size
            if n > room:
                ds.note(Severity.ERROR, "count-mismatch",
                        f"'{prefix}{self.count_ref}' says {n}, but the data holds only {room} "
                        f"element(s) of {self.elem_size} bytes for '{path}'", pos, path)
        group_at = len(ds.spans) if ds.spans is not None else 0
        try:
            for k in range(n):
                item, pos = self.element.decode(ds, pos, scope, f"{path}[{k}].")
                items.append(item)
        except _Truncated as exc:
            if getattr(exc, "partial", None) is not None:
                items.append(exc.partial)
                exc.partial = None
            raise
        finally:
            if ds.spans is not None:
                ds.spans.insert(group_at, Span(path, ds.base + start, pos - start, self.meta, items,
                                               f"{self.element.title}[{n}]", group=True))
        if self.capacity is not None:
            if self.count_ref is not None:
                c = resolve(scope, self.count_ref) or 0
                used = [i for i, it in enumerate(items) if _nonzero(it)]
                if c > self.capacity:
                    ds.note(Severity.ERROR, "count-mismatch",
                            f"'{prefix}{self.count_ref}' = {c} exceeds the {self.capacity} slots of '{path}'",
                            start, path)
                elif used and used[-1] >= c:
                    ds.note(Severity.WARNING, "count-mismatch",
                            f"'{prefix}{self.count_ref}' says {c}, but '{path}[{used[-1]}]' is in use",
                            start, path)
                del items[c:]
            else:
                while items and not _nonzero(items[-1]):
                    items.pop()
        return pos

    def encode(self, es, value, scope, out, prefix):
        path = prefix + self.name
        v = value.get(self.name)
        v = [] if v is None else v
        if not isinstance(v, (list, tuple)):
            raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: expected a list, got {value!r}"), value=v)
        limit = self.limit
        if limit is not None and len(v) > limit and not es.unchecked:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {n} entries given, at most {limit} allowed"),
                          n=len(v), limit=limit)
        if len(v) < self.min_count and not es.unchecked:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {n} entries given, at least {min} required"),
                          n=len(v), min=self.min_count)
        if self.capacity is not None and len(v) > self.capacity:
            raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: {n} entries do not fit {capacity} slots"),
                          n=len(v), capacity=self.capacity)
        enc = self.element.encode
        fast = getattr(self.element, "fast_encode", None)
        if fast is not None:
            fast = fast[es.unchecked]
            for k, item in enumerate(v):
                data = fast(item)
                if data is None:
                    enc(es, item, scope, out, f"{path}[{k}].")
                else:
                    out += data
        else:
            for k, item in enumerate(v):
                enc(es, item, scope, out, f"{path}[{k}].")
        if self.capacity is not None and len(v) < self.capacity:
            out += bytes(self.elem_size * (self.capacity - len(v)))


def _nonzero(item: Any) -> bool:
    if isinstance(item, dict):
        return any(_nonzero(v) for v in item.values())
    if isinstance(item, (list, tuple, bytes, str)):
        return any(item) if not isinstance(item, str) else bool(item)
    return bool(item)


class VariantPlan:
    """A table element or field whose layout is chosen by an earlier field."""

    def __init__(self, key: str, cases: dict[int, Any], default_raw: bool = True) -> None:
        self.key, self.cases = key, cases
        self.title = "/".join(sorted({p.title for p in cases.values()})) or "variant"
        sizes = {p.fixed_size for p in cases.values()}
        self.fixed_size = sizes.pop() if len(sizes) == 1 and None not in sizes else None

    def pick(self, scope: tuple):
        return self.cases.get(resolve(scope, self.key))

    def decode(self, ds, pos, scope, prefix):
        plan = self.pick(scope)
        if plan is None:
            raw = bytes(ds.buf[pos: ds.end])
            if ds.spans is not None:
                ds.spans.append(Span(prefix.rstrip("."), ds.base + pos, len(raw), _NO_META, raw, "bytes"))
            return raw, ds.end
        return plan.decode(ds, pos, scope, prefix)

    def encode(self, es, value, scope, out, prefix):
        plan = self.pick(scope)
        if plan is None:
            if isinstance(value, Mapping) and not value:
                value = b""
            out += _as_bytes(prefix.rstrip(".") or "value", value, None)
        else:
            plan.encode(es, value, scope, out, prefix)


class RawPlan:
    """Raw bytes to the end of the current area, as a value of its own (a sized area's content)."""

    title = "bytes"
    fixed_size = None

    def decode(self, ds, pos, scope, prefix):
        raw = bytes(ds.buf[pos: ds.end])
        if ds.spans is not None:
            ds.spans.append(Span(prefix.rstrip("."), ds.base + pos, len(raw), _NO_META, raw, "U8[]"))
        return raw, ds.end

    def encode(self, es, value, scope, out, prefix):
        if isinstance(value, Mapping) and not value:
            value = b""
        out += _as_bytes(prefix.rstrip(".") or "value", value, None)


class _NestedOp:
    """A named field whose value is decoded by a nested plan (a struct or a variant)."""

    kind = "value"

    def __init__(self, name: str, meta: FieldMeta, plan) -> None:
        self.name, self.meta, self.plan = name, meta, plan

    def decode(self, ds, pos, obj, scope, prefix):
        val, pos = _decode_named(self.plan, ds, pos, obj, self.name, scope, prefix)
        return pos

    def encode(self, es, value, scope, out, prefix):
        v = value.get(self.name)
        self.plan.encode(es, {} if v is None else v, scope, out, prefix + self.name + ".")


class VariantOp(_NestedOp):
    """A named field holding a `VariantPlan` value (its layout depends on an earlier field)."""

    def default(self):
        return {}


class StructOp(_NestedOp):
    """A named nested struct."""

    def default(self):
        return self.plan.defaults()


def _decode_named(plan, ds, pos, obj, name, scope, prefix):
    """Decode a nested value into obj[name], keeping the partial value if the data ends."""
    try:
        val, pos = plan.decode(ds, pos, scope, prefix + name + ".")
    except _Truncated as exc:
        obj[name] = getattr(exc, "partial", None)
        exc.partial = None
        raise
    obj[name] = val
    return val, pos


