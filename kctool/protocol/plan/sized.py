"""Areas whose length is not fixed by the layout: a zero-padded value area, the rest of the
data, and a sub-area measured by an earlier size field (with that size field itself)."""

from __future__ import annotations

import struct as st

from kctool.protocol import types as T
from kctool.protocol.diagnostics import Severity, Span
from kctool.protocol.meta import FieldMeta
from kctool.protocol.plan.checks import _as_bytes, refused
from kctool.protocol.text import QT_TRANSLATE_NOOP
from kctool.protocol.plan.ops import StructPlan, VariantPlan, _decode_named
from kctool.protocol.plan.state import resolve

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
        obj[self.name] = raw.rstrip(b"\0") or raw[:1]  # an all-zero value is the zero byte, never empty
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
            raise refused(prefix + self.name, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: size {size} does not fit {type}"),
                          size=v, type=T.SPEC_TYPE_NAMES[self.code]) from None


