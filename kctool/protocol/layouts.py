"""The supported way to use one declared layout on its own, outside a whole datagram.

For code outside `kctool/protocol` (forms, task records, presets) that works with one struct
of the registry — a segment, a request body — without reaching into the codec engine
(`kctool.protocol.plan`, whose classes may change). A layout's default body is
`kctool.protocol.defaults.default_body`. Each function takes a layout as declared
in `kctool.protocol.commands` (``command.request``, ``command.reply`` or a nested struct).

- `encode_layout(layout, value)`: its bytes, or `LocalProtocolError` naming the field;
- `decode_layout(layout, data)`: (value, diagnostics) for bytes of that layout alone;
- `check_field_value(path, code, meta, value)`: one numeric field's range/code check;
- `fast_paths_enabled()` / `set_fast_paths(on)`: the codec's generated fast paths
  (off: everything goes through the general, diagnosing code; also ``KCTOOL_NO_FASTPATH=1``).
"""

from __future__ import annotations

from typing import Any

import construct as cs

from kctool.protocol.diagnostics import Diagnostic
from kctool.protocol.meta import FieldMeta
from kctool.protocol.plan import checks as _checks
from kctool.protocol.plan import compile_layout, decode_area, encode_area, fastpath

__all__ = ["check_field_value", "decode_layout", "encode_layout", "fast_paths_enabled",
           "set_fast_paths"]


def encode_layout(layout: cs.Construct, value: Any, *, keep_counts: bool = False, unchecked: bool = False) -> bytes:
    """The bytes of `value` laid out as `layout`; counts and sizes are derived unless
    `keep_counts`. Raises `LocalProtocolError` (with ``.field``) for what the protocol refuses;
    `unchecked` skips range/code checks (fault testing)."""
    return encode_area(compile_layout(layout), value, keep_counts=keep_counts, unchecked=unchecked)


def decode_layout(layout: cs.Construct, data: bytes, *, base: int = 0) -> tuple[Any, list[Diagnostic]]:
    """Decode `data` as `layout` alone; never raises. `base` is added to every finding's
    offset (the position of `data` in a datagram)."""
    value, consumed, diags, _ = decode_area(compile_layout(layout), bytes(data), base)
    return value, list(diags)


def check_field_value(path: str, code: str, meta: FieldMeta, value: Any) -> None:
    """Raise `LocalProtocolError` naming `path` unless `value` fits a numeric field of struct
    format `code` ("B", "H", "i", "f", "d" …) with `meta`'s range and codes."""
    _checks.check_number(path, code, meta, value)


def fast_paths_enabled() -> bool:
    return fastpath.enabled()


def set_fast_paths(on: bool) -> bool:
    """Switch the codec's generated fast paths on or off from now on; returns the old setting."""
    return fastpath.set_enabled(on)
