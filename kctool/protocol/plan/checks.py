"""Value checks shared by the encoder, the general decoder and the presets: ranges, codes,
byte strings. Each refusal is a `LocalProtocolError` naming the field."""

from __future__ import annotations

import math
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta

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

