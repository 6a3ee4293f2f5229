"""Entry points used by the codec: one data area in, value and findings out; value in, bytes out."""

from __future__ import annotations

from typing import Any

from kctool.protocol.plan.ops import StructPlan
from kctool.protocol.plan.state import DecodeState, EncodeState, _Truncated



def decode_area(plan: StructPlan, data: bytes, base: int, want_spans: bool = False, prefix: str = ""):
    """Decode one data area. Returns (value, consumed, diagnostics, spans); `base` is the
    area's offset in the datagram, `prefix` starts every span path ("body.")."""
    if getattr(plan, "fast_value", None) is not None and not want_spans and plan.fixed_size <= len(data):
        diags: list = []
        return plan.fast_value(data, 0, base, diags, prefix), plan.fixed_size, diags, None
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
    fast = plan.fast_pack
    if fast is not None and not keep_counts:
        data = fast[unchecked](value)
        if data is not None:
            return data
    es = EncodeState(keep_counts, unchecked)
    out = bytearray()
    plan.encode(es, value, None, out, "")
    return bytes(out)

