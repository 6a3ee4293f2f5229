"""Chunk slots: one fixed-size field inside a run of fields decoded by a single
``struct.Struct``. Each slot knows how to take its value out of the unpacked tuple (noting what
is wrong with it), put it back for packing, and describe its bytes for the hex view."""

from __future__ import annotations

import struct as st
from collections.abc import Mapping
from typing import Any

from kctool.protocol import types as T
from kctool.protocol.diagnostics import Severity, Span
from kctool.protocol.meta import FieldMeta
from kctool.protocol.plan.checks import _as_bytes, _fmt_range, check_number, refused
from kctool.protocol.text import QT_TRANSLATE_NOOP
from kctool.protocol.plan.state import DecodeState, EncodeState, resolve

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
        self.codes_text = ", ".join(str(c) for c in sorted(self.check_codes or ()))

    def take(self, ds, vals, i, obj, scope, pos, prefix):
        v = obj[self.name] = vals[i]
        if self.check_codes is not None and v not in self.check_codes:
            ds.note(Severity.WARNING, "enum-unknown",
                    f"'{prefix}{self.name}' = {v} is not one of its codes "
                    f"({self.codes_text})",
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
                raise refused(path, QT_TRANSLATE_NOOP(
                    "kctool.protocol", "{path}: expected a list, got {value!r}"), value=target)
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
            raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: expected text, got {value!r}"), value=v)
        try:
            data = v.encode("ascii")
        except UnicodeEncodeError:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {value!r} is not ASCII (the protocol sends ASCII only)"),
                          value=v) from None
        if len(data) > self.size:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {value!r} is {n} bytes; the field holds {size}"),
                          value=v, n=len(data), size=self.size)
        args.append(data)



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
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: expected a mapping of bit fields, got {value!r}"), value=v)
        known = {f.name: f for f in self.bits.fields}
        for k, b in v.items():
            f = known.get(k)
            if f is None:
                raise refused(path, QT_TRANSLATE_NOOP(
                    "kctool.protocol", "{path}: unknown bit field {name!r}; known: {known}"),
                              name=k, known=", ".join(known))
            if not isinstance(b, int) or not 0 <= b < (1 << f.width):
                raise refused(f"{path}.{k}", QT_TRANSLATE_NOOP(
                    "kctool.protocol", "{path}: {value!r} does not fit {n} bit(s)"),
                              field=path, value=b, n=f.width)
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
            raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: expected a list, got {value!r}"), value=v)
        limit = self.capacity
        if self.count_meta is not None and self.count_meta.range is not None:
            limit = min(limit, int(self.count_meta.range[1]))
        if len(v) > limit and not es.unchecked:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {n} entries given, at most {limit} allowed"),
                          n=len(v), limit=limit)
        if len(v) > self.capacity:
            raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: {n} entries do not fit {capacity} slots"),
                          n=len(v), capacity=self.capacity)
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

