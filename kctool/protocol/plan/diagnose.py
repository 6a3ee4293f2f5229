"""Diagnostics for a fast path whose checks failed.

A generated decoder (`fastpath.py`) unpacks a chunk once and tests every field in one
expression. Only when that expression is false does it call its generated ``findings_…``
function with the values it already has: that tests each field again on its own and runs the
failed field's `take` (`slots.py`), so only the fields that failed are noted, with the same
codes, messages, offsets and order as the general path. Nothing is unpacked twice and no
other fast path is tried.

A whole-datagram decoder (`datagram.py`) goes one step further: it does not name the findings
at all while decoding; `Packet.diagnostics` runs the same generated findings over the raw bytes
when first read.

The rules themselves (what is enum-unknown, reserved-nonzero, not-ascii, out-of-range) live
once, in the slots' `take` methods; the whole-datagram findings (length quirks, trailing bytes,
padding) in `kctool.protocol.codec`.
"""

from __future__ import annotations

from kctool.protocol.diagnostics import Diagnostic
from kctool.protocol.plan.state import DecodeState


class InPlace:
    """What a slot's `take` needs to note a finding (`DecodeState.note`), for a struct read in
    place from a datagram: findings append to `diags`, offsets count from `base`."""

    __slots__ = ("base", "diags")

    def __init__(self, base: int, diags: list[Diagnostic]) -> None:
        self.base, self.diags = base, diags

    note = DecodeState.note


def in_place(buf: bytes, base: int, diags: list[Diagnostic]) -> InPlace:
    """The note-taker for findings about a struct read in place from `buf`; `base` is the
    offset of ``buf[0]`` in the datagram."""
    return InPlace(base, diags)
