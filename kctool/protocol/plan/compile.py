"""The compiler: one walk over a layout declared with `types.py` turns runs of fixed-size fields
into `ChunkOp`s and everything else into the operations of `ops.py` / `sized.py`. Plans are
cached per layout, one cache with fast paths and one without (see `fastpath.set_enabled`)."""

from __future__ import annotations

from typing import Any

import construct as cs

from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta
from kctool.protocol.plan import fastpath
from kctool.protocol.plan.chunk import ChunkOp
from kctool.protocol.plan.ops import StructOp, StructPlan, TableOp, VariantOp, VariantPlan, RawPlan
from kctool.protocol.plan.sized import PaddedBytesOp, RestOp, SizedOp, SizeOfOp
from kctool.protocol.plan.slots import (
    _AsciiSlot, _BitsSlot, _CountSlot, _ListSlot, _NumSlot, _RawSlot, _ReservedSlot, _Slot,
)
from kctool.protocol.plan.state import _NO_META


#: layout id -> plan; one cache with fast paths, one without (the plans differ only in them)
_caches: dict[bool, dict[int, Any]] = {True: {}, False: {}}
_variant_keys: set[str] = set()  # field names some Variant is keyed on


def compile_layout(layout: cs.Construct) -> StructPlan | VariantPlan:
    """Compile (once, cached) a struct or variant declared with `types.py`; the plan has
    generated fast paths unless they are switched off (`fastpath.set_enabled`)."""
    cache = _caches[fastpath.STATE.enabled]
    plan = cache.get(id(layout))
    if plan is None:
        plan = cache[id(layout)] = _compile(layout)
    return plan


def _compile(layout: cs.Construct):
    if isinstance(layout, T.Variant):
        _variant_keys.add(layout.key.rsplit(".", 1)[-1])
        return VariantPlan(layout.key, {k: compile_layout(v) for k, v in layout.cases.items()})
    if isinstance(layout, T.Rest):
        return RawPlan()
    if not isinstance(layout, cs.Struct):
        raise TypeError(f"cannot compile {layout!r}")
    plan = StructPlan(layout)
    ops: list = []
    run: list[_Slot] = []
    fields: list[tuple[str, FieldMeta]] = []
    counts: dict[str, FieldMeta] = {}
    sized_targets: dict[str, SizedOp] = {}
    pending_sizeof: list[SizeOfOp] = []

    def flush():
        if run:
            ops.append(ChunkOp(list(run), f"{plan.title}.{run[0].name}"))
            run.clear()

    for sc in layout.subcons:
        name, meta, sub = sc.name, getattr(sc, "meta", _NO_META), sc.subcon
        fields.append((name, meta))
        code = T.fmt_code(sub)
        if code is not None:
            run.append(_NumSlot(name, meta, code))
        elif isinstance(sub, T.Count):
            run.append(_CountSlot(name, meta, T.fmt_code(sub.subcon), sub.of))
            counts[sub.of] = meta
        elif isinstance(sub, T.Reserved):
            run.append(_ReservedSlot(name, meta, sub.size))
        elif isinstance(sub, T.Ascii):
            run.append(_AsciiSlot(name, meta, sub.size))
        elif isinstance(sub, T.RawBytes):
            run.append(_RawSlot(name, meta, sub.size))
        elif isinstance(sub, T.Bits):
            run.append(_BitsSlot(name, meta, sub))
        elif isinstance(sub, T.Table) and T.fmt_code(sub.element) is not None and sub.capacity is not None:
            slot = _ListSlot(name, meta, T.fmt_code(sub.element), sub.capacity, sub.count_ref)
            slot.count_meta = counts.get(name)
            run.append(slot)
        else:
            flush()
            if isinstance(sub, T.Table):
                op = TableOp(name, meta, compile_layout(sub.element), sub.count_ref, sub.capacity)
                op.count_meta = counts.get(name)
                if sub.capacity is not None and op.elem_size is None:
                    raise TypeError(f"{plan.title}.{name}: fixed-capacity tables need fixed-size elements")
            elif isinstance(sub, T.Variant):
                op = VariantOp(name, meta, compile_layout(sub))
            elif isinstance(sub, cs.Struct):
                op = StructOp(name, meta, compile_layout(sub))
            elif isinstance(sub, T.PaddedBytes):
                op = PaddedBytesOp(name, meta, sub.size)
            elif isinstance(sub, T.Rest):
                op = RestOp(name, meta)
            elif isinstance(sub, T.Sized):
                op = SizedOp(name, meta, sub.size_ref, compile_layout(sub.subcon), sub.align)
                sized_targets[name] = op
            elif isinstance(sub, T.SizeOf):
                op = SizeOfOp(name, meta, T.fmt_code(sub.subcon), None)
                op.of = sub.of
                pending_sizeof.append(op)
            else:
                raise TypeError(f"{plan.title}.{name}: no plan for {type(sub).__name__}")
            ops.append(op)
    flush()
    for op in pending_sizeof:
        op.target = sized_targets[op.of]
    for op in ops:  # counts declared after their table would be a declaration bug
        if isinstance(op, ChunkOp):
            for s in op.slots:
                if isinstance(s, _ListSlot) and s.count_meta is None:
                    s.count_meta = counts.get(s.name)
        elif isinstance(op, TableOp) and op.count_meta is None:
            op.count_meta = counts.get(op.name)
    plan.ops = ops
    plan.fields = fields
    plan.key_defaults = {n: d for n, d in plan.defaults().items()
                         if n in _variant_keys or (isinstance(d, list) and d)}
    plan.known = frozenset(n for n, _ in fields)
    if len(ops) == 1 and isinstance(ops[0], ChunkOp) and not plan.key_defaults:
        plan.fast_encode = ops[0].fast_exact
        plan.fast_value = ops[0].fast_value
    if fastpath.STATE.enabled:
        plan.fast_pack = fastpath.struct_packer(plan)
    plan.fixed_size = sum(op.size for op in ops) if all(isinstance(op, ChunkOp) for op in ops) else None
    if plan.fixed_size is None and all(isinstance(op, (ChunkOp, TableOp, StructOp)) for op in ops):
        sizes = [op.size if isinstance(op, ChunkOp) else
                 (op.plan.fixed_size if isinstance(op, StructOp) else
                  (op.elem_size * op.capacity if op.capacity is not None and op.elem_size else None))
                 for op in ops]
        if None not in sizes:
            plan.fixed_size = sum(sizes)
    return plan


