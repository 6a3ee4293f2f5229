"""The dissector's view of the registry: every layout as a tree of named wire fields.

Built from the declarations themselves (`kctool.protocol.types` constructs with their
`FieldMeta`), so the Lua generator and the test that checks tshark against kctool's decoder walk
one and the same tree. Each leaf gets a Wireshark field name (``abbr``): ``kctool.`` + the
command key + ``req``/``rep`` + the field path without indices (``kctool.order.req.points.c0.sequence``;
``cN`` marks variant case N, so fields of different cases never share a name).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import construct as cs

from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta

PROTO = "kctool"


@dataclass
class Leaf:
    """A field Wireshark shows: number, count, size, text, bytes, padded, rest, reserved, bits, list."""

    kind: str
    name: str
    abbr: str
    meta: FieldMeta
    code: str | None = None  # struct code of numbers / list items / the bits word
    size: int | None = None  # bytes of text/bytes/padded/reserved
    capacity: int | None = None
    count_ref: str | None = None
    bits: list = field(default_factory=list)  # [(Leaf, shift, width)]


@dataclass
class Node:
    """A struct (`fields`), or a variant (`key`, `cases`), or a sized area around one."""

    title: str
    fields: list = field(default_factory=list)  # of Leaf | Group
    uid: int = 0


@dataclass
class Variant:
    key: str
    cases: dict[int, Node]
    raw: Leaf  # bytes of an unknown case
    uid: int = 0


@dataclass
class Group:
    """A named composite field: table, nested struct, named variant or sized area."""

    kind: str  # table | struct | variant | sized
    name: str
    abbr: str
    meta: FieldMeta
    inner: Node | Variant | Leaf | None = None  # Leaf: raw bytes of a sized area
    count_ref: str | None = None
    capacity: int | None = None
    elem_size: int | None = None
    size_ref: str | None = None
    align: int = 1


class Builder:
    def __init__(self) -> None:
        self.uid = 0
        self.leaves: list[Leaf] = []
        self.nodes: list[Node | Variant] = []

    def _next(self) -> int:
        self.uid += 1
        return self.uid

    def leaf(self, kind: str, name: str, base: str, meta: FieldMeta, **kw: Any) -> Leaf:
        lf = Leaf(kind, name, f"{base}.{name}", meta, **kw)
        self.leaves.append(lf)
        return lf

    def struct(self, layout: cs.Struct, base: str) -> Node:
        node = Node(getattr(layout, "title", "struct"), uid=self._next())
        self.nodes.append(node)
        for sc in layout.subcons:
            if getattr(sc, "name", None):
                node.fields.append(self.field(sc, base))
        return node

    def variant(self, v: T.Variant, base: str) -> Variant:
        cases = {k: self.struct(c, f"{base}.c{k}") if isinstance(c, cs.Struct) else None
                 for k, c in sorted(v.cases.items())}
        raw = self.leaf("rest", "raw", base, FieldMeta("原始数据", "raw bytes"))
        var = Variant(v.key, {k: c for k, c in cases.items() if c is not None}, raw, uid=self._next())
        self.nodes.append(var)
        return var

    def inner(self, sub: cs.Construct, base: str, name: str):
        if isinstance(sub, cs.Struct):
            return self.struct(sub, base)
        if isinstance(sub, T.Variant):
            return self.variant(sub, base)
        return self.leaf("rest", name, base.rsplit(".", 1)[0], FieldMeta(name, name))

    def field(self, r: cs.Renamed, base: str) -> Leaf | Group:
        name, meta, sub = r.name, r.meta, r.subcon
        code = T.fmt_code(sub) if isinstance(sub, cs.FormatField) else None
        if code is not None:
            return self.leaf("number", name, base, meta, code=code)
        if isinstance(sub, T.Count):
            return self.leaf("count", name, base, meta, code=T.fmt_code(sub.subcon))
        if isinstance(sub, T.SizeOf):
            return self.leaf("size", name, base, meta, code=T.fmt_code(sub.subcon))
        if isinstance(sub, T.Reserved):
            return self.leaf("reserved", name, base, meta, size=sub.size)
        if isinstance(sub, T.Ascii):
            return self.leaf("text", name, base, meta, size=sub.size)
        if isinstance(sub, T.RawBytes):
            return self.leaf("bytes", name, base, meta, size=sub.size)
        if isinstance(sub, T.PaddedBytes):
            return self.leaf("padded", name, base, meta, size=sub.size)
        if isinstance(sub, T.Rest):
            return self.leaf("rest", name, base, meta)
        if isinstance(sub, T.Bits):
            word = self.leaf("bits", name, base, meta, code=T.fmt_code(sub.subcon))
            shift = 0
            for b in sub.fields:
                word.bits.append((self.leaf("bit", b.name, word.abbr, b.meta, code=word.code), shift, b.width))
                shift += b.width
            return word
        path = f"{base}.{name}"
        if isinstance(sub, T.Table):
            el = sub.element
            if isinstance(el, cs.FormatField):
                return self.leaf("list", name, base, meta, code=T.fmt_code(el), capacity=sub.capacity,
                                 count_ref=sub.count_ref)
            elem_size = None
            if sub.capacity is not None:
                elem_size = el.sizeof()
            return Group("table", name, path, meta, self.inner(el, path, name), count_ref=sub.count_ref,
                         capacity=sub.capacity, elem_size=elem_size)
        if isinstance(sub, cs.Struct):
            return Group("struct", name, path, meta, self.struct(sub, path))
        if isinstance(sub, T.Variant):
            return Group("variant", name, path, meta, self.variant(sub, path))
        if isinstance(sub, T.Sized):
            return Group("sized", name, path, meta, self.inner(sub.subcon, path, name), size_ref=sub.size_ref,
                         align=sub.align)
        raise TypeError(f"{path}: the dissector generator does not know {type(sub).__name__}")


def abbr_base(command_key: str, message_type: int) -> str:
    return f"{PROTO}.{command_key}.{'rep' if message_type else 'req'}"
