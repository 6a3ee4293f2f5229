"""The declaration language: construct objects with field metadata attached.

Every packet layout is written once with these helpers. Each helper returns an ordinary
construct object (so ``layout.parse(data)`` and ``layout.build(value)`` work as construct users
expect) and attaches a `FieldMeta` to the named field as ``.meta``. The codec (`plan.py`) derives
a fast ``struct`` plan from the same objects; forms, hex view, CLI help and JSON labels read the
metadata. Nothing here knows about any particular command.

Context references (``count="segment_count"``) name an earlier field of the same struct, or
with a ``_.`` prefix a field of the enclosing struct — construct's own ``this`` / ``this._``.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from typing import Any

import construct as cs

from kctool.protocol.meta import Choice, CodeTable, FieldKind, FieldMeta

# Wire types. Little-endian throughout (spec §2, §3.1).
U8, U16, U32 = cs.Int8ul, cs.Int16ul, cs.Int32ul
S8, S16, S32 = cs.Int8sl, cs.Int16sl, cs.Int32sl
F32, F64 = cs.Float32l, cs.Float64l

INT_LIMITS = {
    "B": (0, 0xFF),
    "H": (0, 0xFFFF),
    "I": (0, 0xFFFFFFFF),
    "b": (-0x80, 0x7F),
    "h": (-0x8000, 0x7FFF),
    "i": (-0x80000000, 0x7FFFFFFF),
}
FLOAT_CODES = frozenset("fd")
#: spec type names, for docs and the hex view ("U16", "FLOAT" …)
SPEC_TYPE_NAMES = {"B": "U8", "H": "U16", "I": "U32", "b": "S8", "h": "S16", "i": "S32", "f": "FLOAT", "d": "DOUBLE"}


def fmt_code(subcon: cs.Construct) -> str | None:
    """The struct code ('H', 'f' …) of a little-endian FormatField, else None."""
    if isinstance(subcon, cs.FormatField):
        if subcon.fmtstr[0] not in "<=":
            raise ValueError(f"{subcon.fmtstr}: the protocol is little-endian")
        code = subcon.fmtstr[-1]
        return {"L": "I", "l": "i"}.get(code, code)
    return None


def resolve(context: Mapping[str, Any], ref: str) -> Any:
    """Look up ``name`` or ``_.name`` in a construct context."""
    while ref.startswith("_."):
        context = context["_"]
        ref = ref[2:]
    return context[ref]


def align4(n: int) -> int:
    return (n + 3) & ~3


# --------------------------------------------------------------------------------------------
# Custom constructs. Each is a complete construct citizen (parse, build, sizeof); the codec's plan
# reads their attributes.


class Reserved(cs.Construct):
    """Bytes the spec says to set to 0. Builds zeros unless given bytes (fault testing)."""

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size
        self.flagbuildnone = True  # after Construct.__init__, which sets it False per instance

    def _parse(self, stream, context, path):
        return cs.stream_read(stream, self.size, path)

    def _build(self, obj, stream, context, path):
        data = bytes(self.size) if obj is None else bytes(obj)
        if len(data) != self.size:
            raise cs.StreamError(f"reserved needs {self.size} bytes", path=path)
        cs.stream_write(stream, data, self.size, path)
        return data

    def _sizeof(self, context, path):
        return self.size


class Ascii(cs.Construct):
    """ASCII text in a fixed number of bytes, zero-padded (spec: "采用 ascii 编码")."""

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size

    def _parse(self, stream, context, path):
        raw = cs.stream_read(stream, self.size, path)
        try:
            return raw.split(b"\0", 1)[0].decode("ascii")
        except UnicodeDecodeError as exc:
            raise cs.StringError(str(exc), path=path) from None

    def _build(self, obj, stream, context, path):
        data = obj.encode("ascii")
        if len(data) > self.size:
            raise cs.StringError(f"string longer than {self.size} bytes", path=path)
        data = data.ljust(self.size, b"\0")
        cs.stream_write(stream, data, self.size, path)
        return obj

    def _sizeof(self, context, path):
        return self.size


class RawBytes(cs.Construct):
    """Opaque bytes of a fixed size (auth code)."""

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size

    def _parse(self, stream, context, path):
        return cs.stream_read(stream, self.size, path)

    def _build(self, obj, stream, context, path):
        cs.stream_write(stream, bytes(obj), self.size, path)
        return obj

    def _sizeof(self, context, path):
        return self.size


class PaddedBytes(cs.Construct):
    """A value area of up to `size` bytes, zero-padded to `size` on the wire.

    Parsing keeps the bytes up to the last non-zero one (the padding carries nothing).
    """

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size

    def _parse(self, stream, context, path):
        raw = cs.stream_read(stream, self.size, path)
        return raw.rstrip(b"\0") or raw[:1]  # an all-zero value is the zero byte, never empty

    def _build(self, obj, stream, context, path):
        data = bytes(obj)
        if len(data) > self.size:
            raise cs.StreamError(f"value longer than {self.size} bytes", path=path)
        cs.stream_write(stream, data.ljust(self.size, b"\0"), self.size, path)
        return obj

    def _sizeof(self, context, path):
        return self.size


class Rest(cs.Construct):
    """All remaining bytes of the enclosing area."""

    def _parse(self, stream, context, path):
        return cs.stream_read_entire(stream, path)

    def _build(self, obj, stream, context, path):
        data = bytes(obj)
        cs.stream_write(stream, data, len(data), path)
        return obj

    def _sizeof(self, context, path):
        raise cs.SizeofError("Rest has no fixed size", path=path)


class Count(cs.Subconstruct):
    """A count derived on build from ``len()`` of another field (`of`).

    Build with ``keep_counts=True`` in the context (``layout.build(v, keep_counts=True)``) to
    write the given value instead — the override for fault testing.
    """

    def __init__(self, subcon: cs.Construct, of: str) -> None:
        super().__init__(subcon)
        self.of = of
        self.flagbuildnone = True

    def _build(self, obj, stream, context, path):
        if obj is None or not context._params.get("keep_counts", False):
            obj = len(resolve(context, self.of))
        return self.subcon._build(obj, stream, context, path)


class SizeOf(cs.Subconstruct):
    """A byte length derived on build from the encoded size of the `Sized` field `of`."""

    def __init__(self, subcon: cs.Construct, of: str, target: "Sized") -> None:
        super().__init__(subcon)
        self.of = of
        self.target = target
        self.flagbuildnone = True

    def _build(self, obj, stream, context, path):
        if obj is None or not context._params.get("keep_counts", False):
            obj = len(self.target.inner_bytes(resolve(context, self.of), context, path))
        return self.subcon._build(obj, stream, context, path)


class Sized(cs.Subconstruct):
    """A sub-area whose byte length is given by an earlier field (`size`), padded to `align`."""

    def __init__(self, subcon: cs.Construct, size: str, align: int = 4) -> None:
        super().__init__(subcon)
        self.size_ref = size
        self.align = align

    def inner_bytes(self, obj, context, path) -> bytes:
        buf = io.BytesIO()
        self.subcon._build(obj, buf, context, path)
        return buf.getvalue()

    def _padded(self, n: int) -> int:
        return -(-n // self.align) * self.align if self.align > 1 else n

    def _parse(self, stream, context, path):
        n = resolve(context, self.size_ref)
        data = cs.stream_read(stream, self._padded(n), path)
        return self.subcon._parsereport(io.BytesIO(data[:n]), context, path)

    def _build(self, obj, stream, context, path):
        data = self.inner_bytes(obj, context, path)
        padded = data.ljust(self._padded(len(data)), b"\0")
        cs.stream_write(stream, padded, len(padded), path)
        return obj

    def _sizeof(self, context, path):
        raise cs.SizeofError("Sized has no fixed size", path=path)


class Table(cs.Construct):
    """A list of elements (numbers or structs).

    - ``count`` only: exactly that many elements follow (``Array(this.count, …)``).
    - ``capacity`` only: always `capacity` slots on the wire; trailing all-zero slots mean
      "unused" and are dropped on parse, added on build.
    - both: `capacity` slots, of which the first `count` are used.
    """

    def __init__(self, element: cs.Construct, count: str | None = None, capacity: int | None = None) -> None:
        super().__init__()
        if count is None and capacity is None:
            raise ValueError("a Table needs a count or a capacity")
        self.element = element
        self.count_ref = count
        self.capacity = capacity

    def _zero_bytes(self) -> bytes:
        return bytes(self.element.sizeof())

    def _parse(self, stream, context, path):
        n = self.capacity if self.capacity is not None else resolve(context, self.count_ref)
        items = [self.element._parsereport(stream, context, path) for _ in range(n)]
        if self.capacity is None:
            return cs.ListContainer(items)
        if self.count_ref is not None:
            return cs.ListContainer(items[: resolve(context, self.count_ref)])
        zero = self.element.parse(self._zero_bytes())
        while items and items[-1] == zero:
            items.pop()
        return cs.ListContainer(items)

    def _build(self, obj, stream, context, path):
        items = list(obj)
        if self.capacity is not None and len(items) > self.capacity:
            raise cs.RangeError(f"more than {self.capacity} elements", path=path)
        for item in items:
            self.element._build(item, stream, context, path)
        if self.capacity is not None:
            pad = self._zero_bytes() * (self.capacity - len(items))
            cs.stream_write(stream, pad, len(pad), path)
        return obj

    def _sizeof(self, context, path):
        if self.capacity is None:
            raise cs.SizeofError("counted table has no fixed size", path=path)
        return self.capacity * self.element._sizeof(context, path)


class Variant(cs.Construct):
    """One of several layouts chosen by an earlier field (`key`); unknown keys stay raw bytes."""

    def __init__(self, key: str, cases: Mapping[int, cs.Construct], default: cs.Construct | None = None) -> None:
        super().__init__()
        self.key = key
        self.cases = dict(cases)
        self.default = default if default is not None else Rest()

    def pick(self, context) -> cs.Construct:
        return self.cases.get(resolve(context, self.key), self.default)

    def _parse(self, stream, context, path):
        return self.pick(context)._parsereport(stream, context, path)

    def _build(self, obj, stream, context, path):
        return self.pick(context)._build(obj, stream, context, path)

    def _sizeof(self, context, path):
        return self.pick(context)._sizeof(context, path)


class Bits(cs.Construct):
    """Bit fields packed in one integer, least significant bit first."""

    def __init__(self, subcon: cs.FormatField, fields: Sequence[BitField]) -> None:
        super().__init__()
        self.subcon = subcon
        self.fields = tuple(fields)
        used = sum(f.width for f in self.fields)
        if used > 8 * subcon.sizeof():
            raise ValueError("bit fields exceed their integer")

    def unpack(self, word: int) -> dict[str, int]:
        out, shift = {}, 0
        for f in self.fields:
            out[f.name] = (word >> shift) & ((1 << f.width) - 1)
            shift += f.width
        return out

    def pack(self, values: Mapping[str, int]) -> int:
        word, shift = 0, 0
        for f in self.fields:
            word |= (int(values.get(f.name, 0)) & ((1 << f.width) - 1)) << shift
            shift += f.width
        return word

    def _parse(self, stream, context, path):
        return cs.Container(self.unpack(self.subcon._parsereport(stream, context, path)))

    def _build(self, obj, stream, context, path):
        self.subcon._build(self.pack(obj), stream, context, path)
        return obj

    def _sizeof(self, context, path):
        return self.subcon.sizeof()


class BitField:
    """One named run of bits inside `Bits`."""

    def __init__(self, name: str, width: int, meta: FieldMeta) -> None:
        self.name, self.width, self.meta = name, width, meta


# --------------------------------------------------------------------------------------------
# Declaration helpers. ``zh``/``en`` are the field's labels; keywords go to FieldMeta.


def named(name: str, subcon: cs.Construct, meta: FieldMeta) -> cs.Renamed:
    r = cs.Renamed(subcon, newname=name)
    r.meta = meta
    return r


def _meta(zh: str, en: str, kw: dict[str, Any]) -> FieldMeta:
    ch = kw.pop("choices", ())
    if isinstance(ch, type) and issubclass(ch, CodeTable):
        kw["extra"] = {**kw.get("extra", {}), "enum": ch}  # `protocol.enums.code_enum` returns it
        ch = ch.choices()
    elif isinstance(ch, Mapping):
        ch = tuple(Choice(code, z, e) for code, (z, e) in ch.items())
    return FieldMeta(zh=zh, en=en, choices=tuple(ch), **kw)


def num(name: str, wire: cs.FormatField, zh: str, en: str, **kw: Any) -> cs.Renamed:
    return named(name, wire, _meta(zh, en, kw))


def u8(name, zh, en, **kw):
    return num(name, U8, zh, en, **kw)


def u16(name, zh, en, **kw):
    return num(name, U16, zh, en, **kw)


def u32(name, zh, en, **kw):
    return num(name, U32, zh, en, **kw)


def s8(name, zh, en, **kw):
    return num(name, S8, zh, en, **kw)


def s16(name, zh, en, **kw):
    return num(name, S16, zh, en, **kw)


def f32(name, zh, en, **kw):
    return num(name, F32, zh, en, **kw)


def f64(name, zh, en, **kw):
    return num(name, F64, zh, en, **kw)


def reserved(size: int) -> cs.Renamed:
    """Reserved bytes; `struct()` names them reserved, reserved_2, …"""
    return named("reserved", Reserved(size), FieldMeta("保留", "reserved", kind=FieldKind.RESERVED))


def ascii_text(name: str, size: int, zh: str, en: str, **kw: Any) -> cs.Renamed:
    kw.setdefault("default", "")
    return named(name, Ascii(size), _meta(zh, en, kw))


def raw_bytes(name: str, size: int, zh: str, en: str, **kw: Any) -> cs.Renamed:
    return named(name, RawBytes(size), _meta(zh, en, kw))


def padded_bytes(name: str, size: int, zh: str, en: str, **kw: Any) -> cs.Renamed:
    kw.setdefault("default", b"")
    return named(name, PaddedBytes(size), _meta(zh, en, kw))


def rest_bytes(name: str, zh: str, en: str, **kw: Any) -> cs.Renamed:
    kw.setdefault("default", b"")
    return named(name, Rest(), _meta(zh, en, kw))


def count(name: str, wire: cs.FormatField, of: str, zh: str, en: str, **kw: Any) -> cs.Renamed:
    """A count of the table `of`; its `range` (if given) limits that table's length."""
    return named(name, Count(wire, of), _meta(zh, en, dict(kw, kind=FieldKind.COUNT)))


def table(name: str, element: cs.Construct, zh: str, en: str, *, count: str | None = None,
          capacity: int | None = None, **kw: Any) -> cs.Renamed:
    kw.setdefault("default", [])
    return named(name, Table(element, count=count, capacity=capacity), _meta(zh, en, kw))


def variant(name: str, key: str, cases: Mapping[int, cs.Construct], zh: str, en: str, *,
            default: cs.Construct | None = None, **kw: Any) -> cs.Renamed:
    return named(name, Variant(key, cases, default), _meta(zh, en, kw))


def sized(size_name: str, size_wire: cs.FormatField, name: str, inner: cs.Construct,
          size_zh: str, size_en: str, zh: str, en: str, *, align: int = 4,
          **kw: Any) -> tuple[cs.Renamed, cs.Renamed]:
    """A (size field, sized area) pair; the size is derived from the area's encoding."""
    target = Sized(inner, size=size_name, align=align)
    size_field = named(size_name, SizeOf(size_wire, name, target),
                       FieldMeta(size_zh, size_en, unit="B", kind=FieldKind.SIZE))
    return size_field, named(name, target, _meta(zh, en, kw))


def nested(name: str, layout: cs.Struct, zh: str, en: str, **kw: Any) -> cs.Renamed:
    """A named field holding a whole struct."""
    return named(name, layout, _meta(zh, en, kw))


def bit(name: str, width: int, zh: str, en: str, **kw: Any) -> BitField:
    return BitField(name, width, _meta(zh, en, kw))


def bits(name: str, wire: cs.FormatField, fields: Sequence[BitField], zh: str, en: str, **kw: Any) -> cs.Renamed:
    return named(name, Bits(wire, fields), _meta(zh, en, kw))


def struct(title: str, *fields: cs.Construct) -> cs.Struct:
    """A layout. `title` names it in docs and the hex view (e.g. "Landmark")."""
    seen: dict[str, int] = {}
    out = []
    for f in fields:
        if f.name == "reserved":
            seen["reserved"] = seen.get("reserved", 0) + 1
            if seen["reserved"] > 1:
                f = named(f"reserved_{seen['reserved']}", f.subcon, f.meta)
        elif f.name in seen:
            raise ValueError(f"{title}: field {f.name!r} declared twice")
        seen.setdefault(f.name, 1)
        out.append(f)
    layout = cs.Struct(*out)
    layout.title = title
    return layout


def offset_of(layout: cs.Struct, name: str) -> int:
    """Byte offset of field `name` in `layout`; every field before it must have a fixed size."""
    pos = 0
    for sc in layout.subcons:
        if getattr(sc, "name", None) == name:
            return pos
        pos += sc.sizeof()
    raise KeyError(f"{getattr(layout, 'title', 'layout')} has no field {name!r}")


def fields_of(layout: cs.Struct) -> list[cs.Renamed]:
    return [sc for sc in layout.subcons if getattr(sc, "name", None)]
