"""The codec engine: a fast, diagnosing codec derived from the construct declarations.

`compile_layout(struct)` walks a layout declared with `types.py` once and turns runs of
fixed-size fields into single precompiled ``struct.Struct`` chunks, so decoding a fixed reply
is one ``unpack_from`` into a dict and encoding 30 QR segments is 30 ``pack`` calls. The same
walk gives, for free, what construct alone cannot: lenient decoding that keeps going past
problems and reports them (`Diagnostic`) with byte offsets, field spans for the hex view, and
encode errors that name the field, the value and the allowed range.

One idea per module:

- `compile.py`   the walk from a declaration to a plan (cached per layout);
- `chunk.py`, `slots.py`   runs of fixed-size fields and the fields inside them;
- `ops.py`, `sized.py`   structs, tables, variants, nested and sized areas;
- `fastpath.py`  generated fast decoders/packers (visible in tracebacks; ``KCTOOL_NO_FASTPATH=1``);
- `datagram.py`  a generated decoder for a whole polled fixed reply (header + data + padding);
- `diagnose.py`  findings for the fields a fast path's checks rejected;
- `checks.py`    value checks shared with the presets; `state.py` what a decode carries;
- `entry.py`     `decode_area` / `encode_area`, what the codec calls.

The construct objects remain the reference: tests check that this plan and construct's own
``parse``/``build`` agree on every command, with fast paths on and off.

Values are plain Python: dicts for structs, lists for tables, int/float/str/bytes for leaves.
Reserved bytes do not appear in decoded values (they are checked, and shown by explain).
Code outside `kctool/protocol` uses the public functions of `kctool.protocol.layouts`, not these.
"""

from kctool.protocol.plan.checks import _as_bytes, _fmt_range, _range_of, check_number
from kctool.protocol.plan.chunk import ChunkOp
from kctool.protocol.plan.compile import compile_layout
from kctool.protocol.plan.entry import decode_area, encode_area
from kctool.protocol.plan.ops import (
    RawPlan, StructOp, StructPlan, TableOp, VariantOp, VariantPlan,
)
from kctool.protocol.plan.sized import PaddedBytesOp, RestOp, SizedOp, SizeOfOp
from kctool.protocol.plan.slots import (
    _AsciiSlot, _BitsSlot, _CountSlot, _ListSlot, _NumSlot, _RawSlot, _ReservedSlot, _Slot,
)
from kctool.protocol.plan.state import _NO_META, DecodeState, EncodeState, _Truncated, resolve

__all__ = [
    "ChunkOp", "DecodeState", "EncodeState", "PaddedBytesOp", "RawPlan", "RestOp", "SizeOfOp", "SizedOp",
    "StructOp", "StructPlan", "TableOp", "VariantOp", "VariantPlan", "check_number", "compile_layout",
    "decode_area", "encode_area", "resolve",
    # used by kctool.protocol.schema, which describes plans for forms and tools
    "_AsciiSlot", "_BitsSlot", "_CountSlot", "_ListSlot", "_NumSlot", "_RawSlot", "_ReservedSlot", "_Slot",
    "_NO_META", "_Truncated", "_as_bytes", "_fmt_range", "_range_of",
]
