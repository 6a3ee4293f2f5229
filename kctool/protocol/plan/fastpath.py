"""Generated fast paths, as ``dataclasses`` generates ``__init__``: source text compiled once per
chunk or struct, registered with `linecache` under a name saying what it decodes, so tracebacks,
``inspect.getsource`` and debuggers show it.

A fast decoder unpacks once and evaluates every check in one expression. When a check fails it
does not start again elsewhere: it hands the values it already unpacked to `diagnose.py`, which
notes only the fields that failed, exactly as the general path would. Fast encoders return None
for anything unusual and the general path (`chunk.py`, `ops.py`) names the problem.

Fast paths can be switched off to debug the general code or to test both:
``KCTOOL_NO_FASTPATH=1`` in the environment, or `set_enabled(False)`.
"""

from __future__ import annotations

import functools
import itertools
import linecache
import os
import re
import struct as st
from operator import itemgetter
from typing import TYPE_CHECKING, Any

from kctool.protocol import types as T
from kctool.protocol.plan import diagnose
from kctool.protocol.plan.checks import _range_of
from kctool.protocol.plan.slots import (
    _AsciiSlot, _CountSlot, _NumSlot, _RawSlot, _ReservedSlot,
)

if TYPE_CHECKING:
    from kctool.protocol.plan.chunk import ChunkOp
    from kctool.protocol.plan.ops import StructPlan


class _State:
    """Whether plans compiled from now on get fast paths (`compile.py` keeps a cache for each)."""

    __slots__ = ("enabled",)

    def __init__(self) -> None:
        self.enabled = os.environ.get("KCTOOL_NO_FASTPATH", "") in ("", "0")


STATE = _State()


def enabled() -> bool:
    return STATE.enabled


def set_enabled(on: bool) -> bool:
    """Switch fast paths on or off for every encode/decode from now on; returns the old
    setting. Off, every datagram goes through the general, diagnosing code."""
    old, STATE.enabled = STATE.enabled, bool(on)
    return old


_serial = itertools.count(1)


def _define(label: str, kind: str, lines: list[str], ns: dict) -> dict:
    """exec the generated source under a filename that says what it is, kept in linecache."""
    filename = f"<kctool fast path #{next(_serial)}: {kind} {label}>"
    text = "\n".join(lines) + "\n"
    linecache.cache[filename] = (len(text), None, text.splitlines(True), filename)
    exec(compile(text, filename, "exec"), ns)
    return ns


def _ident(label: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in label)


def chunk_decoders(chunk: ChunkOp):
    """(decode, value): source-generated decoders for one chunk. ``decode(ds, pos, obj, scope,
    prefix) -> end`` stores into the struct's dict in wire order; ``value(buf, pos, base, diags,
    prefix) -> dict`` builds a whole single-chunk struct as a dict literal (None where a slot
    needs its own take(): bit fields, lists). Both unpack once and test every field in one
    expression; if it fails, `diagnose.py` notes the fields that failed from the same values."""
    ns: dict[str, Any] = {"unpack_from": chunk.struct.unpack_from, "in_place": diagnose.in_place}
    conds, items, takes, finds = [], [], [], []
    for k, s in enumerate(chunk.slots):
        i, t, key = s.index, type(s), repr(s.name)
        cond, own_take = None, False
        if t is _NumSlot or t is _CountSlot:
            if s.check_codes is not None:
                ns[f"C{k}"] = frozenset(s.check_codes)
                cond = f"v[{i}] in C{k}"
            elif s.check_range is not None:
                ns[f"L{k}"], ns[f"H{k}"] = s.check_range
                cond = f"L{k} <= v[{i}] <= H{k}"
            items.append((key, f"v[{i}]"))
        elif t is _RawSlot:
            items.append((key, f"v[{i}]"))
        elif t is _ReservedSlot:
            ns[f"Z{k}"] = s.zero
            cond = f"v[{i}] == Z{k}"
        elif t is _AsciiSlot:  # non-ASCII is escaped here and noted by the slot's take()
            cond = f"v[{i}].isascii()"
            items.append((key, f"v[{i}].split(b'\\0', 1)[0].decode('ascii', 'backslashreplace')"))
        else:  # bits, lists: their own take(), after the wire-ordered keys
            items.append((key, "None"))
            own_take = True
        if cond is not None or own_take:
            ns[f"S{k}"] = s
            call = f"S{k}.take(ds, v, {i}, obj, scope, pos, prefix)"
            if cond is None:
                takes.append(call)
                finds.append(call)
            else:
                conds.append(cond)
                finds += [f"if not ({cond}):", f"    {call}"]
    test = " and ".join(conds)
    name = _ident(chunk.label)
    # findings: called only when the one-expression test failed; each failed field's own take()
    # notes it, in wire order, exactly as the general path (slots.py) would
    src = [f"def findings_{name}(ds, v, pos, obj, scope, prefix):"]
    src += [f"    {line}" for line in finds] or ["    pass"]
    src += ["", "", f"def decode_{name}(ds, pos, obj, scope, prefix):", "    v = unpack_from(ds.buf, pos)"]
    src += [f"    obj[{key}] = {expr}" for key, expr in items]
    if conds:
        src.append(f"    if not ({test}):")
        src.append(f"        findings_{name}(ds, v, pos, obj, scope, prefix)")
        if takes:
            src.append("    else:")
            src += [f"        {line}" for line in takes]
    else:
        src += [f"    {line}" for line in takes]
    src.append(f"    return pos + {chunk.size}")
    if not takes:  # a whole single-chunk struct can also return its dict directly
        # the unpacked items as locals a0, a1, ...: cheaper than indexing the tuple per use
        n = sum(s.n for s in chunk.slots)
        local = functools.partial(re.compile(r"v\[(\d+)\]").sub, r"a\1")
        src += ["", "", f"def value_{name}(buf, pos, base, diags, prefix):", "    v = unpack_from(buf, pos)"]
        src.append("    " + ", ".join(f"a{j}" for j in range(n)) + (", = v" if n == 1 else " = v"))
        src.append("    obj = {" + ", ".join(f"{key}: {local(expr)}" for key, expr in items) + "}")
        if conds:
            src.append(f"    if not ({local(test)}):")
            src.append(f"        findings_{name}(in_place(buf, base, diags), v, pos, obj, (obj, None), prefix)")
        src.append("    return obj")
    _define(chunk.label, "decode", src, ns)
    # for whole-datagram decoders (kctool.protocol.codec): the field expressions over the
    # unpacked tuple `v`, the one-expression test, its findings, and the constants they use
    chunk.fast_parts = (items, test, ns[f"findings_{name}"], ns) if not takes else None
    return ns[f"decode_{name}"], ns.get(f"value_{name}")


define = _define  # for the codec's whole-datagram decoders


_F32_MAX = 3.4028234663852886e38


def _pack_check(k: int, s: _NumSlot, var: str, ns: dict) -> str | None:
    """An expression true when check_number would accept `var` for slot s (None: no check)."""
    if s.check_codes is None and s.check_range is None:
        return None  # put() does not check these; pack() rejects what does not fit
    if s.code in T.FLOAT_CODES:
        parts = [f"(type({var}) is float or type({var}) is int)"]
    else:  # no type test: pack() refuses non-integers, and the general path then names them
        parts = []
    lo_hi = _range_of(s.code, s.meta)
    if lo_hi is not None:
        lo, hi = lo_hi
        if s.code == "f":
            lo, hi = max(lo, -_F32_MAX), min(hi, _F32_MAX)
        ns[f"L{k}"], ns[f"H{k}"] = lo, hi
        parts.append(f"L{k} <= {var} <= H{k}")
    if s.meta.choices and not s.meta.open_choices:
        ns[f"C{k}"] = frozenset(s.meta.codes)
        parts.append(f"{var} in C{k}")
    return " and ".join(parts)


def chunk_packer(chunk: ChunkOp, exact: bool):
    """(checked, unchecked) functions value -> bytes | None, or None where not applicable.

    exact=True: `value` must be a dict holding exactly the chunk's value fields (a whole
    single-chunk struct, e.g. a table element); no counts, no reserved overrides.
    exact=False: `value.get` per field, as the general path; reserved overrides, keep_counts
    and '_.' count refs are left to the general path."""
    fmt, args, names, counts, reserved, texts = "<", [], [], [], [], []
    ns: dict[str, Any] = {"error": st.error}
    for k, s in enumerate(chunk.slots):
        t = type(s)
        if t is _NumSlot:
            fmt += s.fmt
            names.append((k, s))
            args.append(f"x{k}")
        elif t is _AsciiSlot and not exact:
            fmt += s.fmt
            texts.append((k, s))
            args.append(f"t{k}")
        elif t is _ReservedSlot:
            fmt += f"{s.size}x"
            reserved.append(s.name)
        elif t is _CountSlot and not exact and not s.of.startswith("_."):
            fmt += s.fmt
            counts.append((k, s))
            args.append(f"n{k}")
        else:
            return None
    if exact and not names:
        return None
    ns["P"] = st.Struct(fmt).pack
    fn = f"pack_{'exact_' if exact else ''}{_ident(chunk.label)}"
    src: list[str] = []
    for checked in (True, False):
        src += ["", ""] if src else []
        src.append(f"def {fn}{'' if checked else '_unchecked'}(value):")
        if exact:
            ns["G"] = itemgetter(*[s.name for _, s in names])
            src.append(f"    if type(value) is not dict or len(value) != {len(names)}:")
            src.append("        return None")
            src.append("    try:")
            tgt = ", ".join(f"x{k}" for k, _ in names)  # itemgetter of one name: the value itself
            src.append(f"        {tgt} = G(value)")
            src.append("    except KeyError:")
            src.append("        return None")
        else:
            if reserved:
                ns["RES"] = frozenset(reserved)
                src.append("    if not RES.isdisjoint(value):")
                src.append("        return None")
            src.append("    get = value.get")
            for k, s in names:
                ns[f"D{k}"] = s.default()
                src.append(f"    x{k} = get({s.name!r}, D{k})")
            for k, s in texts:  # ASCII that fits; anything else goes to the general path to be named
                src.append(f"    t{k} = get({s.name!r}, '')")
                src.append(f"    if type(t{k}) is not str or not t{k}.isascii() or len(t{k}) > {s.size}:")
                src.append("        return None")
                src.append(f"    t{k} = t{k}.encode('ascii')")
            for k, s in counts:  # as _CountSlot.put without keep_counts; odd targets: general path
                src.append(f"    c{k} = get({s.of!r})")
                src.append(f"    if c{k} is None:")
                src.append(f"        n{k} = 0")
                src.append(f"    elif type(c{k}) is list or type(c{k}) is tuple:")
                src.append(f"        n{k} = len(c{k})")
                src.append("    else:")
                src.append("        return None")
        if checked:
            conds = [c for c in (_pack_check(k, s, f"x{k}", ns) for k, s in names) if c]
            if conds:  # a value that cannot even be compared: the general path names it
                src.append("    try:")
                src.append(f"        if not ({' and '.join(conds)}):")
                src.append("            return None")
                src.append("    except TypeError:")
                src.append("        return None")
        src.append("    try:")
        src.append(f"        return P({', '.join(args)})")
        src.append("    except (error, OverflowError, TypeError):")
        src.append("        return None")
    _define(chunk.label, "exact pack" if exact else "pack", src, ns)
    return ns[fn], ns[fn + "_unchecked"]  # indexed by es.unchecked: [False] checked, [True] unchecked



def struct_packer(plan: StructPlan):
    """(checked, unchecked) whole-struct encoders ``value -> bytes | None`` for a struct made of
    chunks and tables of fixed single-chunk elements (0xF5's 30 segments, magnetic paths …), or
    None for other shapes. One call instead of the general walk; None for anything unusual
    (unknown or missing keys, a non-list table, too many entries, an element the exact packer
    refuses), and the general path then encodes it or names the problem."""
    from kctool.protocol.plan.chunk import ChunkOp
    from kctool.protocol.plan.ops import StructPlan as _Struct, TableOp

    ns: dict[str, Any] = {"KNOWN": plan.known, "NEED": frozenset(plan.key_defaults), "join": b"".join}
    steps: list[tuple[str, Any]] = []
    for k, op in enumerate(plan.ops):
        if isinstance(op, ChunkOp) and op.fast_get is not None:
            steps.append(("chunk", op))
        elif (isinstance(op, TableOp) and isinstance(op.element, _Struct)
              and op.element.fast_encode is not None and op.count_ref is not None):
            steps.append(("table", op))
        else:
            return None
    name = _ident(plan.title)
    src: list[str] = []
    for checked in (True, False):
        src += ["", ""] if src else []
        src.append(f"def pack_{name}{'' if checked else '_unchecked'}(value):")
        src.append("    if type(value) is not dict or not KNOWN.issuperset(value) or not NEED.issubset(value):")
        src.append("        return None")
        parts = []
        u = "" if checked else "u"  # each version's packers under their own names
        for k, (kind, op) in enumerate(steps):
            if kind == "chunk":
                ns[f"P{u}{k}"] = op.fast_get[not checked]
                src.append(f"    p{k} = P{u}{k}(value)")
                src.append(f"    if p{k} is None:")
                src.append("        return None")
                parts.append(f"p{k}")
                continue
            ns[f"E{u}{k}"] = op.element.fast_encode[not checked]
            lim = op.limit if checked else op.capacity
            lo = op.min_count if checked else 0
            src.append(f"    t{k} = value.get({op.name!r})")
            src.append(f"    if t{k} is None:")
            src.append(f"        t{k} = ()")
            src.append(f"    elif type(t{k}) is not list and type(t{k}) is not tuple:")
            src.append("        return None")
            bounds = [f"len(t{k}) < {lo}"] if lo else []
            bounds += [f"len(t{k}) > {lim}"] if lim is not None else []
            if bounds:
                src.append(f"    if {' or '.join(bounds)}:")
                src.append("        return None")
            src.append(f"    e{k} = [E{u}{k}(item) for item in t{k}]")
            src.append(f"    if None in e{k}:")
            src.append("        return None")
            parts.append(f"join(e{k})")
            if op.capacity is not None:
                src.append(f"    z{k} = bytes({op.elem_size} * ({op.capacity} - len(t{k})))")
                parts.append(f"z{k}")
        src.append(f"    return {' + '.join(parts)}")
    _define(plan.title, "struct pack", src, ns)
    return ns[f"pack_{name}"], ns[f"pack_{name}_unchecked"]
