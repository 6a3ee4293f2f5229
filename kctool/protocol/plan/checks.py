"""Value checks shared by the encoder, the general decoder and the presets: ranges, codes,
byte strings. Each refusal is a `LocalProtocolError` naming the field, its sentence a `Text`
(context ``kctool.protocol``) the GUI shows translated (`refused`); only the raising paths build it."""

from __future__ import annotations

import math
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text

_UNSET = object()


def refused(path: str | None, source: str, *, field: Any = _UNSET, **args: Any) -> LocalProtocolError:
    """The encoder's refusal of the value at `path`: `source` (marked with QT_TRANSLATE_NOOP in the
    context "kctool.protocol") formatted with ``path`` and `args`; `field` defaults to `path`."""
    return LocalProtocolError(Text("kctool.protocol", source, path=path, **args),
                              field=path if field is _UNSET else field)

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
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: expected a number, got {value!r}"), value=v)
        if code == "f" and math.isfinite(v) and abs(v) > 3.4028234663852886e38:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {value!r} does not fit a FLOAT (32-bit)"), value=v)
    elif not isinstance(v, int):
        raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: expected an integer, got {value!r}"), value=v)
    r = _range_of(code, meta)
    if r is not None and not (r[0] <= v <= r[1]):
        raise refused(path, QT_TRANSLATE_NOOP(
            "kctool.protocol", "{path}: {value!r} is out of range {range}{unit}"), value=v,
                      range=_fmt_range(r), unit=f" {meta.unit}" if meta.unit else "")
    if meta.choices and not meta.open_choices and v not in meta.codes:
        choices = meta.choices
        raise refused(path, QT_TRANSLATE_NOOP(
            "kctool.protocol", "{path}: {value!r} is not one of its codes: {allowed}"), value=v,
                      allowed=lambda lang: ", ".join(f"{c.code} ({c.label(lang)})" for c in choices))



def _as_bytes(path: str, v: Any, size: int | None, exact: bool = False) -> bytes:
    if isinstance(v, str):
        try:
            v = bytes.fromhex(v.replace(":", " "))
        except ValueError:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {value!r} is not hex bytes"), value=v) from None
    if not isinstance(v, (bytes, bytearray, memoryview)):
        raise refused(path, QT_TRANSLATE_NOOP("kctool.protocol", "{path}: expected bytes, got {value!r}"), value=v)
    v = bytes(v)
    if size is not None and (len(v) > size or (exact and len(v) != size)):
        if exact:
            raise refused(path, QT_TRANSLATE_NOOP(
                "kctool.protocol", "{path}: {n} bytes given, the field takes exactly {size}"),
                          n=len(v), size=size)
        raise refused(path, QT_TRANSLATE_NOOP(
            "kctool.protocol", "{path}: {n} bytes given, the field takes at most {size}"),
                      n=len(v), size=size)
    return v

