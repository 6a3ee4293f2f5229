"""A fast, diagnosing codec derived from the construct declarations.

`compile_layout(struct)` walks a layout declared with `types.py` once and turns runs of
fixed-size fields into single precompiled ``struct.Struct`` chunks, so decoding a fixed reply
is one ``unpack_from`` plus a ``zip`` and encoding 30 QR segments is 30 ``pack`` calls. The same
walk gives, for free, what construct alone cannot: lenient decoding that keeps going past
problems and reports them (`Diagnostic`) with byte offsets, field spans for the hex view, and
encode errors that name the field, the value and the allowed range.

The construct objects remain the reference: tests check that this plan and construct's own
``parse``/``build`` agree on every command.

Values are plain Python: dicts for structs, lists for tables, int/float/str/bytes for leaves.
Reserved bytes do not appear in decoded values (they are checked, and shown by explain).
"""

from __future__ import annotations

import math
import struct as st
from collections.abc import Mapping
from operator import itemgetter
from typing import Any

import construct as cs

from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.diagnostics import Diagnostic, Severity, Span
from kctool.protocol.meta import FieldKind, FieldMeta

_NO_META = FieldMeta("", "")


class _Truncated(Exception):
    """Raised inside a decode when the data ends; the partial value is already in place."""


class DecodeState:
    __slots__ = ("buf", "end", "base", "diags", "spans")

    def __init__(self, buf: bytes, base: int, want_spans: bool) -> None:
        self.buf = buf
        self.end = len(buf)
        self.base = base  # offset of buf[0] inside the datagram, for reporting
        self.diags: list[Diagnostic] = []
        self.spans: list[Span] | None = [] if want_spans else None

    def note(self, severity: Severity, code: str, message: str, pos: int | None, field: str | None) -> None:
        off = None if pos is None else self.base + pos
        self.diags.append(Diagnostic(severity, code, message, off, field))

    def truncated(self, pos: int, need: int, path: str) -> None:
        have = self.end - pos
        self.note(Severity.ERROR, "truncated",
                  f"data ends inside '{path}': it needs {need} byte(s), {max(have, 0)} left",
                  pos, path)
        raise _Truncated


class EncodeState:
    __slots__ = ("keep_counts", "unchecked")

    def __init__(self, keep_counts: bool = False, unchecked: bool = False) -> None:
        self.keep_counts = keep_counts  # write given counts/sizes instead of deriving them
        self.unchecked = unchecked  # skip range/choice checks (fault testing)


def resolve(scope: tuple, ref: str) -> Any:
    """`scope` is (obj, parent_scope); refs are "name" or "_.name"."""
    while ref.startswith("_."):
        scope = scope[1]
        ref = ref[2:]
    return scope[0].get(ref)


def _range_of(code: str, meta: FieldMeta) -> tuple[float, float] | None:
    if meta.range is not None:
        return meta.range
    return T.INT_LIMITS.get(code)


def _fmt_range(r: tuple[float, float] | None) -> str:
    if r is None:
        return "any"
    lo, hi = r
    return f"{lo:g}..{hi:g}" if isinstance(lo, float) or isinstance(hi, float) else f"{lo}..{hi}"


def check_number(path: str, code: str, meta: FieldMeta, v: Any) -> None:
    """Raise LocalProtocolError if `v` cannot be a value of this numeric field."""
    if code in T.FLOAT_CODES:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise LocalProtocolError(f"{path}: expected a number, got {v!r}", field=path)
        if code == "f" and math.isfinite(v) and abs(v) > 3.4028234663852886e38:
            raise LocalProtocolError(f"{path}: {v!r} does not fit a FLOAT (32-bit)", field=path)
    elif not isinstance(v, int):
        raise LocalProtocolError(f"{path}: expected an integer, got {v!r}", field=path)
    r = _range_of(code, meta)
    if r is not None and not (r[0] <= v <= r[1]):
        raise LocalProtocolError(f"{path}: {v!r} is out of range {_fmt_range(r)}"
                                 + (f" {meta.unit}" if meta.unit else ""), field=path)
    if meta.choices and not meta.open_choices and v not in meta.codes:
        allowed = ", ".join(f"{c.code} ({c.en})" for c in meta.choices)
        raise LocalProtocolError(f"{path}: {v!r} is not one of its codes: {allowed}", field=path)


# --------------------------------------------------------------------------------------------
# Chunk slots: one fixed-size field inside a run decoded by a single struct.Struct.


class _Slot:
    """Base: a field of `size` bytes at `rel` inside its chunk, `n` items of the unpacked tuple."""

    kind = "value"
    n = 1

    def __init__(self, name: str, meta: FieldMeta, fmt: str, wire: str) -> None:
        self.name, self.meta, self.fmt, self.wire = name, meta, fmt, wire
        self.size = st.calcsize("<" + fmt)
        self.single = st.Struct("<" + fmt)
        self.rel = 0
        self.index = 0

    def take(self, ds: DecodeState, vals: tuple, i: int, obj: dict, scope: tuple, pos: int, prefix: str) -> None:
        obj[self.name] = vals[i]

    def put(self, es: EncodeState, args: list, value: Mapping, scope: tuple, prefix: str) -> None:
        args.append(value.get(self.name, 0))

    def default(self) -> Any:
        return self.meta.default if self.meta.default is not None else 0

    def span(self, ds: DecodeState, pos: int, obj: dict, prefix: str) -> None:
        ds.spans.append(Span(prefix + self.name, ds.base + pos + self.rel, self.size, self.meta,
                             obj.get(self.name), self.wire))


class _NumSlot(_Slot):
    def __init__(self, name: str, meta: FieldMeta, code: str) -> None:
        super().__init__(name, meta, code, T.SPEC_TYPE_NAMES[code])
        self.code = code
        self.check_codes = meta.codes if (meta.choices and not meta.open_choices) else None
        self.check_range = meta.range

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        v = obj[self.name] = vals[i]
        if self.check_codes is not None and v not in self.check_codes:
            ds.note(Severity.WARNING, "enum-unknown",
                    f"'{prefix}{self.name}' = {v} is not one of its codes "
                    f"({', '.join(str(c) for c in sorted(self.check_codes))})",
                    pos + self.rel, prefix + self.name)
        elif self.check_range is not None and not (self.check_range[0] <= v <= self.check_range[1]):
            ds.note(Severity.WARNING, "out-of-range",
                    f"'{prefix}{self.name}' = {v!r} is outside {_fmt_range(self.check_range)}",
                    pos + self.rel, prefix + self.name)

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        if v is None:
            v = self.default()
        elif not es.unchecked and (self.check_codes is not None or self.check_range is not None):
            check_number(prefix + self.name, self.code, self.meta, v)
        args.append(v)


class _CountSlot(_NumSlot):
    kind = "count"

    def __init__(self, name: str, meta: FieldMeta, code: str, of: str) -> None:
        super().__init__(name, meta, code)
        self.of = of
        self.check_codes = None
        # on decode a count outside its range is reported; on encode the range limits the table
        self.check_range = meta.range

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        if v is None or not es.keep_counts:
            target = resolve(scope, self.of)
            if target is not None and not isinstance(target, (list, tuple)):
                path = prefix + self.of
                raise LocalProtocolError(f"{path}: expected a list, got {target!r}", field=path)
            v = len(target) if target is not None else 0
        args.append(v)


class _ReservedSlot(_Slot):
    kind = "reserved"

    def __init__(self, name: str, meta: FieldMeta, size: int) -> None:
        super().__init__(name, meta, f"{size}s", f"U8[{size}]")
        self.zero = bytes(size)

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        if vals[i] != self.zero:
            ds.note(Severity.WARNING, "reserved-nonzero",
                    f"reserved bytes at '{prefix}{self.name}' are {vals[i].hex(' ')}, should be 0",
                    pos + self.rel, prefix + self.name)

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        args.append(self.zero if v is None else _as_bytes(prefix + self.name, v, self.size, exact=True))

    def span(self, ds, pos, obj, prefix):
        raw = ds.buf[pos + self.rel: pos + self.rel + self.size]
        ds.spans.append(Span(prefix + self.name, ds.base + pos + self.rel, self.size, self.meta,
                             bytes(raw), self.wire))


class _AsciiSlot(_Slot):
    def __init__(self, name: str, meta: FieldMeta, size: int) -> None:
        super().__init__(name, meta, f"{size}s", f"U8[{size}]")

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        raw = vals[i].split(b"\0", 1)[0]
        try:
            obj[self.name] = raw.decode("ascii")
        except UnicodeDecodeError:
            obj[self.name] = raw.decode("ascii", "backslashreplace")
            ds.note(Severity.WARNING, "not-ascii", f"'{prefix}{self.name}' holds non-ASCII bytes",
                    pos + self.rel, prefix + self.name)

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        if v is None:
            v = self.default() or ""
        path = prefix + self.name
        if not isinstance(v, str):
            raise LocalProtocolError(f"{path}: expected text, got {v!r}", field=path)
        try:
            data = v.encode("ascii")
        except UnicodeEncodeError:
            raise LocalProtocolError(f"{path}: {v!r} is not ASCII (the protocol sends ASCII only)",
                                     field=path) from None
        if len(data) > self.size:
            raise LocalProtocolError(f"{path}: {v!r} is {len(data)} bytes; the field holds {self.size}",
                                     field=path)
        args.append(data)


def _as_bytes(path: str, v: Any, size: int | None, exact: bool = False) -> bytes:
    if isinstance(v, str):
        try:
            v = bytes.fromhex(v.replace(":", " "))
        except ValueError:
            raise LocalProtocolError(f"{path}: {v!r} is not hex bytes", field=path) from None
    if not isinstance(v, (bytes, bytearray, memoryview)):
        raise LocalProtocolError(f"{path}: expected bytes, got {v!r}", field=path)
    v = bytes(v)
    if size is not None and (len(v) > size or (exact and len(v) != size)):
        need = f"exactly {size}" if exact else f"at most {size}"
        raise LocalProtocolError(f"{path}: {len(v)} bytes given, the field takes {need}", field=path)
    return v


class _RawSlot(_Slot):
    def __init__(self, name: str, meta: FieldMeta, size: int) -> None:
        super().__init__(name, meta, f"{size}s", f"U8[{size}]")

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        obj[self.name] = vals[i]

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        if v is None:
            v = self.meta.default if self.meta.default is not None else bytes(self.size)
        args.append(_as_bytes(prefix + self.name, v, self.size, exact=True))


class _BitsSlot(_Slot):
    def __init__(self, name: str, meta: FieldMeta, bits: T.Bits) -> None:
        code = T.fmt_code(bits.subcon)
        super().__init__(name, meta, code, T.SPEC_TYPE_NAMES[code])
        self.bits = bits

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        obj[self.name] = self.bits.unpack(vals[i])
        used = sum(f.width for f in self.bits.fields)
        if vals[i] >> used:
            ds.note(Severity.WARNING, "reserved-nonzero",
                    f"'{prefix}{self.name}' = 0x{vals[i]:X} sets bits beyond bit {used - 1}",
                    pos + self.rel, prefix + self.name)

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name) or {}
        path = prefix + self.name
        if not isinstance(v, Mapping):
            raise LocalProtocolError(f"{path}: expected a mapping of bit fields, got {v!r}", field=path)
        known = {f.name: f for f in self.bits.fields}
        for k, b in v.items():
            f = known.get(k)
            if f is None:
                raise LocalProtocolError(f"{path}: unknown bit field {k!r}; known: {', '.join(known)}",
                                         field=path)
            if not isinstance(b, int) or not 0 <= b < (1 << f.width):
                raise LocalProtocolError(f"{path}.{k}: {b!r} does not fit {f.width} bit(s)", field=path)
        args.append(self.bits.pack(v))

    def default(self):
        return {}

    def span(self, ds, pos, obj, prefix):
        super().span(ds, pos, obj, prefix)


class _ListSlot(_Slot):
    """A fixed-capacity list of numbers, optionally with a count field."""

    def __init__(self, name: str, meta: FieldMeta, code: str, capacity: int, count_ref: str | None) -> None:
        super().__init__(name, meta, f"{capacity}{code}", f"{T.SPEC_TYPE_NAMES[code]}[{capacity}]")
        self.code, self.n, self.capacity, self.count_ref = code, capacity, capacity, count_ref
        self.item_size = st.calcsize("<" + code)
        self.count_meta: FieldMeta | None = None

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        items = list(vals[i: i + self.n])
        path = prefix + self.name
        if self.count_ref is not None:
            c = resolve(scope, self.count_ref) or 0
            if c > self.capacity:
                ds.note(Severity.ERROR, "count-mismatch",
                        f"'{prefix}{self.count_ref}' = {c} exceeds the {self.capacity} slots of '{path}'",
                        pos + self.rel, path)
                c = self.capacity
            extra = [k for k in range(c, self.capacity) if items[k]]
            if extra:
                k = extra[0]
                ds.note(Severity.WARNING, "count-mismatch",
                        f"'{prefix}{self.count_ref}' says {c}, but '{path}' has {c + len(extra)} "
                        f"non-zero entries (first unused one at [{k}] = {items[k]})",
                        pos + self.rel + k * self.item_size, path)
            items = items[:c]
        else:
            while items and not items[-1]:
                items.pop()
        obj[self.name] = items

    def put(self, es, args, value, scope, prefix):
        v = value.get(self.name)
        v = [] if v is None else v
        path = prefix + self.name
        if not isinstance(v, (list, tuple)):
            raise LocalProtocolError(f"{path}: expected a list, got {v!r}", field=path)
        limit = self.capacity
        if self.count_meta is not None and self.count_meta.range is not None:
            limit = min(limit, int(self.count_meta.range[1]))
        if len(v) > limit and not es.unchecked:
            raise LocalProtocolError(f"{path}: {len(v)} entries given, at most {limit} allowed", field=path)
        if len(v) > self.capacity:
            raise LocalProtocolError(f"{path}: {len(v)} entries do not fit {self.capacity} slots", field=path)
        if not es.unchecked:
            for k, item in enumerate(v):
                check_number(f"{path}[{k}]", self.code, self.meta, item)
        args.extend(v)
        args.extend([0] * (self.capacity - len(v)))

    def default(self):
        return []

    def span(self, ds, pos, obj, prefix):
        items = obj.get(self.name) or []
        ds.spans.append(Span(prefix + self.name, ds.base + pos + self.rel, self.size, self.meta,
                             items, self.wire, group=True))
        item_wire = T.SPEC_TYPE_NAMES[self.code]
        for k in range(len(items)):
            ds.spans.append(Span(f"{prefix}{self.name}[{k}]", ds.base + pos + self.rel + k * self.item_size,
                                 self.item_size, self.meta, items[k], item_wire))


class ChunkOp:
    """A run of fixed-size fields decoded/encoded by one struct.Struct."""

    def __init__(self, slots: list[_Slot]) -> None:
        self.slots = slots
        fmt, idx, rel = "<", 0, 0
        for s in slots:
            s.index, s.rel = idx, rel
            fmt += s.fmt
            idx += s.n
            rel += s.size
        self.struct = st.Struct(fmt)
        self.size = self.struct.size
        plain = [s for s in slots if type(s) in (_NumSlot, _CountSlot)
                 and s.check_codes is None and s.check_range is None]
        self.plain_names = tuple(s.name for s in plain)
        self.plain_get = itemgetter(*[s.index for s in plain]) if plain else None
        self.special = [s for s in slots if s not in plain]
        #: keys in wire order, so decoded dicts read like the spec's tables
        self.template = {s.name: None for s in slots if s.kind != "reserved"}
        self.simple_encode = all(type(s) is _NumSlot and s.check_codes is None and s.check_range is None
                                 for s in slots)
        self.name_defaults = tuple((s.name, s.default()) for s in slots)
        self.fast_decode = _gen_chunk_decoder(self)
        #: (checked, unchecked) packers taking the struct's mapping, or None (see _gen_chunk_packer)
        self.fast_get = _gen_chunk_packer(self, exact=False)
        self.fast_exact = _gen_chunk_packer(self, exact=True)

    # decode ----------------------------------------------------------------------------------
    def decode(self, ds: DecodeState, pos: int, obj: dict, scope: tuple, prefix: str) -> int:
        end = pos + self.size
        if end > ds.end:
            return self._decode_partial(ds, pos, obj, scope, prefix)
        if ds.spans is None:
            done = self.fast_decode(ds, pos, obj, scope, prefix)
            if done >= 0:
                return done
        vals = self.struct.unpack_from(ds.buf, pos)
        obj.update(self.template)
        if self.plain_get is not None:
            got = self.plain_get(vals)
            if len(self.plain_names) == 1:
                obj[self.plain_names[0]] = got
            else:
                obj.update(zip(self.plain_names, got))
        for s in self.special:
            s.take(ds, vals, s.index, obj, scope, pos, prefix)
        if ds.spans is not None:
            for s in self.slots:
                s.span(ds, pos, obj, prefix)
        return end

    def _decode_partial(self, ds, pos, obj, scope, prefix):
        for s in self.slots:
            p = pos + s.rel
            if p + s.size > ds.end:
                ds.truncated(p, s.size, prefix + s.name)
            s.take(ds, s.single.unpack_from(ds.buf, p), 0, obj, scope, pos, prefix)
            if ds.spans is not None:
                s.span(ds, pos, obj, prefix)
        return pos + self.size  # not reached: the data ended inside this chunk

    # encode ----------------------------------------------------------------------------------
    def encode(self, es: EncodeState, value: Mapping, scope: tuple, out: bytearray, prefix: str) -> None:
        if self.fast_get is not None and not es.keep_counts:
            data = self.fast_get[es.unchecked](value)
            if data is not None:
                out += data
                return
        if self.simple_encode:
            get = value.get
            args = [get(n, d) for n, d in self.name_defaults]
        else:
            args = []
            for s in self.slots:
                s.put(es, args, value, scope, prefix)
        try:
            out += self.struct.pack(*args)
        except (st.error, OverflowError, TypeError):
            self._explain_pack_error(value, prefix)
            raise

    def _explain_pack_error(self, value: Mapping, prefix: str) -> None:
        for s in self.slots:
            if isinstance(s, (_NumSlot,)) and not isinstance(s, _CountSlot):
                v = value.get(s.name)
                check_number(prefix + s.name, s.code, s.meta, s.default() if v is None else v)
        raise LocalProtocolError(f"{prefix or 'body'}: values do not fit the layout")




# Generated fast paths. Each handles only the common, valid case and returns a "not handled"
# marker (-1 / None) for anything else, so the general code above still produces every
# diagnostic and error exactly as before.


def _gen_chunk_decoder(chunk: "ChunkOp"):
    """Source-generated decoder for one chunk (as dataclasses generates __init__): one unpack,
    every check in one expression, stores in wire order. Also sets ``chunk.fast_value`` for
    whole-struct use where no slot needs its own take()."""
    ns: dict[str, Any] = {"unpack_from": chunk.struct.unpack_from}
    conds, body, takes = [], [], []
    for k, s in enumerate(chunk.slots):
        i, t, key = s.index, type(s), repr(s.name)
        if t is _NumSlot or t is _CountSlot:
            if s.check_codes is not None:
                ns[f"C{k}"] = frozenset(s.check_codes)
                conds.append(f"v[{i}] in C{k}")
            elif s.check_range is not None:
                ns[f"L{k}"], ns[f"H{k}"] = s.check_range
                conds.append(f"L{k} <= v[{i}] <= H{k}")
            body.append(f"obj[{key}] = v[{i}]")
        elif t is _RawSlot:
            body.append(f"obj[{key}] = v[{i}]")
        elif t is _ReservedSlot:
            ns[f"Z{k}"] = s.zero
            conds.append(f"v[{i}] == Z{k}")
        elif t is _AsciiSlot:
            conds.append(f"v[{i}].isascii()")
            body.append(f"obj[{key}] = v[{i}].split(b'\\0', 1)[0].decode('ascii')")
        else:  # bits, lists: keep their own take(), after the template-ordered keys
            ns[f"S{k}"] = s
            body.append(f"obj[{key}] = None")
            takes.append(f"S{k}.take(ds, v, {i}, obj, scope, pos, prefix)")
    src = ["def fast(ds, pos, obj, scope, prefix):", "    v = unpack_from(ds.buf, pos)"]
    if conds:
        src.append(f"    if not ({' and '.join(conds)}):")
        src.append("        return -1")
    src += [f"    {line}" for line in body + takes]
    src.append(f"    return pos + {chunk.size}")
    if not takes:  # a whole single-chunk struct can also return its dict directly
        src += ["def value(buf, pos):", "    v = unpack_from(buf, pos)"]
        if conds:
            src.append(f"    if not ({' and '.join(conds)}):")
            src.append("        return None")
        src.append("    obj = {}")
        src += [f"    {line}" for line in body]
        src.append("    return obj")
    exec("\n".join(src), ns)
    chunk.fast_value = ns.get("value")
    return ns["fast"]


_F32_MAX = 3.4028234663852886e38


def _pack_check(k: int, s: "_NumSlot", var: str, ns: dict) -> str | None:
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


def _gen_chunk_packer(chunk: "ChunkOp", exact: bool):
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
    ns["P"] = st.Struct(fmt).pack
    out = []
    for checked in (True, False):
        src = ["def fast(value):"]
        if exact:
            if not names:
                return None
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
        exec("\n".join(src), ns)
        out.append(ns.pop("fast"))
    return out[0], out[1]  # indexed by es.unchecked: [False] checked, [True] unchecked

# --------------------------------------------------------------------------------------------
# Other operations.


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
        #: (buf, pos) -> dict | None for single-chunk structs without bits/lists
        self.fast_value = None

    def decode(self, ds: DecodeState, pos: int, scope: tuple, prefix: str) -> tuple[dict, int]:
        if self.fast_value is not None and ds.spans is None and pos + self.fixed_size <= ds.end:
            obj = self.fast_value(ds.buf, pos)
            if obj is not None:
                return obj, pos + self.fixed_size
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
            raise LocalProtocolError(f"{prefix.rstrip('.') or 'body'}: expected a mapping of fields "
                                     f"({self.title}), got {value!r}", field=prefix.rstrip(".") or None)
        extra = value.keys() - self.known
        if extra:
            name = sorted(extra)[0]
            known = ", ".join(n for n, m in self.fields if m.kind is FieldKind.VALUE) or "(none)"
            raise LocalProtocolError(f"{prefix}{name}: no such field in {self.title}; known fields: {known}",
                                     field=prefix + name)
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
            raise LocalProtocolError(f"{path}: expected a list, got {v!r}", field=path)
        limit = self.capacity
        if self.count_meta is not None and self.count_meta.range is not None:
            hi = int(self.count_meta.range[1])
            limit = hi if limit is None else min(limit, hi)
        if limit is not None and len(v) > limit and not es.unchecked:
            raise LocalProtocolError(f"{path}: {len(v)} entries given, at most {limit} allowed", field=path)
        if len(v) < self.min_count and not es.unchecked:
            raise LocalProtocolError(f"{path}: {len(v)} entries given, at least {self.min_count} required",
                                     field=path)
        if self.capacity is not None and len(v) > self.capacity:
            raise LocalProtocolError(f"{path}: {len(v)} entries do not fit {self.capacity} slots", field=path)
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


class PaddedBytesOp:
    """A value area of up to `size` bytes (zero-padded). A shorter area at the end of the data
    is accepted with a warning: real controllers send a variable's own size."""

    kind = "value"

    def __init__(self, name: str, meta: FieldMeta, size: int) -> None:
        self.name, self.meta, self.size = name, meta, size

    def default(self):
        return b""

    def decode(self, ds, pos, obj, scope, prefix):
        have = min(self.size, ds.end - pos)
        path = prefix + self.name
        raw = bytes(ds.buf[pos: pos + have])
        if have < self.size:
            ds.note(Severity.WARNING, "short-value",
                    f"'{path}' is {have} byte(s); the field table defines {self.size} (zero-padded)",
                    pos, path)
        obj[self.name] = raw.rstrip(b"\0")
        if ds.spans is not None:
            ds.spans.append(Span(path, ds.base + pos, have, self.meta, obj[self.name], f"U8[{self.size}]"))
        return pos + have

    def encode(self, es, value, scope, out, prefix):
        v = value.get(self.name)
        data = b"" if v is None else _as_bytes(prefix + self.name, v, self.size)
        out += data.ljust(self.size, b"\0")


class RestOp:
    """All remaining bytes of the current area."""

    kind = "value"

    def __init__(self, name: str, meta: FieldMeta) -> None:
        self.name, self.meta = name, meta

    def default(self):
        return b""

    def decode(self, ds, pos, obj, scope, prefix):
        raw = bytes(ds.buf[pos: ds.end])
        obj[self.name] = raw
        if ds.spans is not None:
            ds.spans.append(Span(prefix + self.name, ds.base + pos, len(raw), self.meta, raw, "U8[]"))
        return ds.end

    def encode(self, es, value, scope, out, prefix):
        v = value.get(self.name)
        out += b"" if v is None else _as_bytes(prefix + self.name, v, None)


class SizedOp:
    """A sub-area whose length comes from an earlier size field, padded to `align`."""

    kind = "value"

    def __init__(self, name: str, meta: FieldMeta, size_ref: str, inner: VariantPlan | StructPlan, align: int) -> None:
        self.name, self.meta, self.size_ref, self.inner, self.align = name, meta, size_ref, inner, align

    def default(self):
        return {}

    def padded(self, n: int) -> int:
        return -(-n // self.align) * self.align

    def decode(self, ds, pos, obj, scope, prefix):
        n = resolve(scope, self.size_ref) or 0
        path = prefix + self.name
        padded = self.padded(n)
        if pos + padded > ds.end:
            ds.note(Severity.ERROR, "truncated",
                    f"'{prefix}{self.size_ref}' = {n}, but only {ds.end - pos} byte(s) remain for '{path}'",
                    pos, path)
            padded = n = ds.end - pos
        saved = ds.end
        ds.end = pos + n
        try:
            val, used = _decode_named(self.inner, ds, pos, obj, self.name, scope, prefix)
        finally:
            ds.end = saved
        if used < pos + n:
            ds.note(Severity.WARNING, "trailing-bytes",
                    f"'{path}' leaves {pos + n - used} of its {n} byte(s) unused", used, path)
        pad = ds.buf[pos + n: pos + padded]
        if any(pad):
            ds.note(Severity.WARNING, "reserved-nonzero", f"padding after '{path}' is not zero", pos + n, path)
        return pos + padded

    def encoded_inner(self, es, value, scope, prefix) -> bytes:
        tmp = bytearray()
        v = value.get(self.name)
        self.inner.encode(es, {} if v is None else v, scope, tmp, prefix + self.name + ".")
        return bytes(tmp)

    def encode(self, es, value, scope, out, prefix):
        data = self.encoded_inner(es, value, scope, prefix)
        out += data
        out += bytes(self.padded(len(data)) - len(data))


class SizeOfOp:
    kind = "size"

    def __init__(self, name: str, meta: FieldMeta, code: str, target: SizedOp | None) -> None:
        self.name, self.meta, self.code, self.target = name, meta, code, target
        self.struct = st.Struct("<" + code)

    def default(self):
        return 0

    def decode(self, ds, pos, obj, scope, prefix):
        if pos + self.struct.size > ds.end:
            ds.truncated(pos, self.struct.size, prefix + self.name)
        obj[self.name] = self.struct.unpack_from(ds.buf, pos)[0]
        if ds.spans is not None:
            ds.spans.append(Span(prefix + self.name, ds.base + pos, self.struct.size, self.meta,
                                 obj[self.name], T.SPEC_TYPE_NAMES[self.code]))
        return pos + self.struct.size

    def encode(self, es, value, scope, out, prefix):
        v = value.get(self.name)
        if v is None or not es.keep_counts:
            v = len(self.target.encoded_inner(es, value, scope, prefix))
        try:
            out += self.struct.pack(v)
        except st.error:
            raise LocalProtocolError(f"{prefix}{self.name}: size {v} does not fit "
                                     f"{T.SPEC_TYPE_NAMES[self.code]}", field=prefix + self.name) from None


# --------------------------------------------------------------------------------------------
# The compiler.

_cache: dict[int, Any] = {}
_variant_keys: set[str] = set()  # field names some Variant is keyed on


def compile_layout(layout: cs.Construct) -> StructPlan | VariantPlan:
    """Compile (once, cached) a struct or variant declared with `types.py`."""
    key = id(layout)
    plan = _cache.get(key)
    if plan is None:
        plan = _compile(layout)
        _cache[key] = plan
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
            ops.append(ChunkOp(list(run)))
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
    plan.fixed_size = sum(op.size for op in ops) if all(isinstance(op, ChunkOp) for op in ops) else None
    if plan.fixed_size is None and all(isinstance(op, (ChunkOp, TableOp, StructOp)) for op in ops):
        sizes = [op.size if isinstance(op, ChunkOp) else
                 (op.plan.fixed_size if isinstance(op, StructOp) else
                  (op.elem_size * op.capacity if op.capacity is not None and op.elem_size else None))
                 for op in ops]
        if None not in sizes:
            plan.fixed_size = sum(sizes)
    return plan


# --------------------------------------------------------------------------------------------
# Entry points used by the codec.


def decode_area(plan: StructPlan, data: bytes, base: int, want_spans: bool = False, prefix: str = ""):
    """Decode one data area. Returns (value, consumed, diagnostics, spans); `base` is the
    area's offset in the datagram, `prefix` starts every span path ("body.")."""
    if getattr(plan, "fast_value", None) is not None and not want_spans and plan.fixed_size <= len(data):
        obj = plan.fast_value(data, 0)
        if obj is not None:
            return obj, plan.fixed_size, [], None
    ds = DecodeState(data, base, want_spans)
    obj: dict = {}
    consumed = 0
    try:
        inner = (obj, None)
        for op in plan.ops:
            consumed = op.decode(ds, consumed, obj, inner, prefix)
    except _Truncated:
        consumed = len(data)
    return obj, consumed, ds.diags, ds.spans


def encode_area(plan: StructPlan, value: Any, *, keep_counts: bool = False, unchecked: bool = False) -> bytes:
    es = EncodeState(keep_counts, unchecked)
    out = bytearray()
    plan.encode(es, value, None, out, "")
    return bytes(out)
