"""A uniform, read-only view of a layout's fields, for everything that is not the codec.

GUI forms, the CLI's ``--set`` paths and help, JSON labels, ``kctool commands --json``, the
hypothesis strategies and exporters all walk layouts; they walk this view instead of construct
internals or the codec's plan. It is derived from the compiled plan, so it cannot drift.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from kctool.protocol import plan as P
from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta


@dataclass(frozen=True)
class FieldInfo:
    name: str
    meta: FieldMeta
    #: number | text | bytes | bits | list | table | struct | variant | reserved | count | size
    shape: str
    wire: str
    code: str | None = None  # struct code of a number, or of a list's items
    size: int | None = None  # bytes of text/bytes/reserved fields (None: variable)
    capacity: int | None = None
    count_ref: str | None = None
    element: "StructInfo | VariantInfo | None" = None
    struct: "StructInfo | None" = None
    variant: "VariantInfo | None" = None
    bits: tuple = ()
    offset: int | None = None  # byte offset inside its struct, where fixed

    @property
    def settable(self) -> bool:
        """False for what the codec derives or zero-fills (counts, sizes, reserved)."""
        return self.shape not in ("reserved", "count", "size")

    @property
    def is_float(self) -> bool:
        return self.code in T.FLOAT_CODES

    def value_range(self) -> tuple[float, float] | None:
        if self.meta.range is not None:
            return self.meta.range
        return T.INT_LIMITS.get(self.code or "")


@dataclass(frozen=True)
class StructInfo:
    title: str
    fields: tuple[FieldInfo, ...]
    fixed_size: int | None

    def field(self, name: str) -> FieldInfo | None:
        for f in self.fields:
            if f.name == name:
                return f
        return None

    @property
    def settable_fields(self) -> tuple[FieldInfo, ...]:
        return tuple(f for f in self.fields if f.settable)


@dataclass(frozen=True)
class VariantInfo:
    key: str  # "name" or "_.name", as in the declaration
    cases: dict[int, "StructInfo"] = field(hash=False)
    title: str = "variant"

    def case(self, key_value: Any) -> "StructInfo | None":
        return self.cases.get(key_value)


def _plan_info(plan) -> StructInfo | VariantInfo | None:
    if isinstance(plan, P.StructPlan):
        return _struct_info(plan)
    if isinstance(plan, P.VariantPlan):
        return VariantInfo(plan.key, {k: _struct_info(v) for k, v in plan.cases.items()}, plan.title)
    return None  # RawPlan: raw bytes


def _struct_info(plan: P.StructPlan) -> StructInfo:
    out: list[FieldInfo] = []
    offset: int | None = 0
    for op in plan.ops:
        if isinstance(op, P.ChunkOp):
            for s in op.slots:
                out.append(_slot_info(s, None if offset is None else offset + s.rel))
            offset = None if offset is None else offset + op.size
            continue
        name, meta = op.name, op.meta
        if isinstance(op, P.TableOp):
            fi = FieldInfo(name, meta, "table", f"{op.element.title}[]", capacity=op.capacity,
                           count_ref=op.count_ref, element=_plan_info(op.element), offset=offset)
        elif isinstance(op, P.StructOp):
            fi = FieldInfo(name, meta, "struct", f"struct {op.plan.title}", struct=_struct_info(op.plan),
                           offset=offset)
        elif isinstance(op, P.VariantOp):
            fi = FieldInfo(name, meta, "variant", op.plan.title, variant=_plan_info(op.plan), offset=offset)
        elif isinstance(op, P.SizedOp):
            inner = _plan_info(op.inner)
            if isinstance(inner, VariantInfo):
                fi = FieldInfo(name, meta, "variant", inner.title, variant=inner, offset=offset)
            elif isinstance(inner, StructInfo):
                fi = FieldInfo(name, meta, "struct", f"struct {inner.title}", struct=inner, offset=offset)
            else:
                fi = FieldInfo(name, meta, "bytes", "U8[]", offset=offset)
        elif isinstance(op, P.SizeOfOp):
            fi = FieldInfo(name, meta, "size", T.SPEC_TYPE_NAMES[op.code], code=op.code, offset=offset)
        elif isinstance(op, P.PaddedBytesOp):
            fi = FieldInfo(name, meta, "bytes", f"U8[{op.size}]", size=op.size, offset=offset)
        elif isinstance(op, P.RestOp):
            fi = FieldInfo(name, meta, "bytes", "U8[]", offset=offset)
        else:  # pragma: no cover - the compiler knows no other op
            raise TypeError(op)
        out.append(fi)
        size = plan_size(op)
        offset = None if (offset is None or size is None) else offset + size
    return StructInfo(plan.title, tuple(out), plan.fixed_size)


def plan_size(op) -> int | None:
    if isinstance(op, P.StructOp):
        return op.plan.fixed_size
    if isinstance(op, P.TableOp) and op.capacity is not None:
        return op.elem_size * op.capacity
    if isinstance(op, P.PaddedBytesOp):
        return op.size
    if isinstance(op, P.SizeOfOp):
        return op.struct.size
    return None


def _slot_info(s, offset: int | None) -> FieldInfo:
    if isinstance(s, P._CountSlot):
        return FieldInfo(s.name, s.meta, "count", s.wire, code=s.code, count_ref=s.of, offset=offset)
    if isinstance(s, P._NumSlot):
        return FieldInfo(s.name, s.meta, "number", s.wire, code=s.code, offset=offset)
    if isinstance(s, P._ReservedSlot):
        return FieldInfo(s.name, s.meta, "reserved", s.wire, size=s.size, offset=offset)
    if isinstance(s, P._AsciiSlot):
        return FieldInfo(s.name, s.meta, "text", s.wire, size=s.size, offset=offset)
    if isinstance(s, P._RawSlot):
        return FieldInfo(s.name, s.meta, "bytes", s.wire, size=s.size, offset=offset)
    if isinstance(s, P._BitsSlot):
        return FieldInfo(s.name, s.meta, "bits", s.wire, code=T.fmt_code(s.bits.subcon), bits=s.bits.fields,
                         offset=offset)
    if isinstance(s, P._ListSlot):
        return FieldInfo(s.name, s.meta, "list", s.wire, code=s.code, capacity=s.capacity,
                         count_ref=s.count_ref, offset=offset)
    raise TypeError(s)  # pragma: no cover


@lru_cache(maxsize=None)
def schema_of(layout) -> StructInfo:
    """The field view of a struct layout (cached per layout object)."""
    info = _plan_info(P.compile_layout(layout))
    assert isinstance(info, StructInfo)
    return info


def pick_case(variant: VariantInfo, scope: tuple) -> StructInfo | None:
    """The case a value selects; `scope` is (obj, parent_scope) as in the codec.

    A key not set yet selects the lowest case, which is what every key field's declared default
    selects (a test keeps it so).
    """
    key = P.resolve(scope, variant.key)
    if key is None:
        key = min(variant.cases)
    return variant.case(key)
