"""A generated decoder for a whole datagram of one command and direction whose data area is
one fixed chunk (0x17's run status, 0x15's position …), the replies a vehicle is polled for.

One ``unpack_from`` reads header, data area and declared padding together. The header's fixed
bytes (version and message type; service, command, exec code, reserved bytes and data_length)
are two integers compared with the clean header's, so the header dict is a literal of
constants; the body's field test is one expression, its checks merged where they can be
(codes 0..2ᵏ-1 of unsigned fields or-ed together, reserved bytes and padding read as integers
and or-ed into one zero test).

When a test fails nothing is decoded again: the packet is returned with the body already
built, and its findings are named when `Packet.diagnostics` is first read, by the general
path's own code over the raw bytes (the header notes in `kctool.protocol.codec`, the chunk's
generated findings in `fastpath.py`, which run each failed field's `take` from `slots.py`), so
they are the same findings, in the same order, as with fast paths off. A header whose area
would decode differently (another data_length, set reserved header bytes) goes to the general
decoder from the start.
"""

from __future__ import annotations

import functools
import re
import struct as st
from collections.abc import Callable
from typing import Any

from kctool.protocol.plan import diagnose, fastpath
from kctool.protocol.plan.compile import compile_layout
from kctool.protocol.plan.slots import _AsciiSlot, _CountSlot, _NumSlot, _RawSlot, _ReservedSlot

#: the header as this decoder reads it: auth code, version | message type << 8, sequence, and
#: service … reserved (0x14..0x1B) as one integer; checked against the codec's own header bytes
_HEADER_FMT = "<16sHHQ"
_SEQUENCE = 0x1234
_INT_OF_SIZE = {1: "B", 2: "H", 4: "I", 8: "Q"}
_UNSIGNED = frozenset("BHIQ")
_INTEGER = frozenset("bBhHiIqQ")


def _body_test(chunk: Any, first: int, ns: dict) -> tuple[str, list[str]]:
    """(struct format of the chunk, conditions over locals a<first+i>) testing exactly what the
    chunk's findings test: each condition is true only if none of its fields would be noted."""
    fmt, conds, zero, upto = "", [], [], {}
    for k, s in enumerate(chunk.slots):
        a, t = f"a{first + s.index}", type(s)
        if t is _ReservedSlot and s.size in _INT_OF_SIZE:
            fmt += _INT_OF_SIZE[s.size]  # zero bytes read as an integer are 0
            zero.append(a)
            continue
        fmt += s.fmt
        if t is _ReservedSlot:
            ns[f"Z{k}"] = s.zero
            conds.append(f"{a} == Z{k}")
        elif t is _AsciiSlot:
            conds.append(f"{a}.isascii()")
        elif (t is _NumSlot or t is _CountSlot) and s.check_codes is not None:
            codes = sorted(s.check_codes)
            contiguous = s.code in _INTEGER and codes == list(range(codes[0], codes[-1] + 1))
            lo, hi = codes[0], codes[-1]
            if contiguous and lo == 0 and s.code in _UNSIGNED and not hi & (hi + 1):
                upto.setdefault(hi, []).append(a)  # 0..2ᵏ-1: or-ed with the others of that k
            elif contiguous:
                conds.append(f"{lo} <= {a} <= {hi}")
            else:
                ns[f"C{k}"] = frozenset(s.check_codes)
                conds.append(f"{a} in C{k}")
        elif (t is _NumSlot or t is _CountSlot) and s.check_range is not None:
            ns[f"L{k}"], ns[f"H{k}"] = s.check_range
            conds.append(f"L{k} <= {a} <= H{k}")
        elif t not in (_NumSlot, _CountSlot, _RawSlot):
            raise TypeError(f"no whole-datagram test for {t.__name__}")
    conds += [f"({' | '.join(names)}) <= {hi}" if len(names) > 1 else f"{names[0]} <= {hi}"
              for hi, names in sorted(upto.items())]
    if zero:
        conds.append(f"({' | '.join(zero)}) == 0" if len(zero) > 1 else f"{zero[0]} == 0")
    return fmt, conds


def _body_findings(findings: Callable, unpack: Callable, head: int, data: bytes, diags: list) -> None:
    """The chunk's generated findings over its own unpack of `data`: only the failed fields are
    noted (into a scratch dict, so the packet's body is never touched)."""
    scratch: dict = {}
    findings(diagnose.in_place(data, 0, diags), unpack(data, head), head, scratch, (scratch, None), "body.")


def datagram_decoder(cmd: Any, mtype: int, *, build: Callable[..., bytes], header_of: Callable[[bytes], dict],
                     packet: type, quirk: Callable, late: Callable) -> Callable[[bytes], Any] | None:
    """``decode(data) -> Packet | None`` for `cmd`'s request (`mtype` 0) or reply (1), or None
    where this shape does not apply (no layout, not one fixed chunk, a reply hook, fast paths
    off). From the codec: `build` (its build_datagram) and `header_of` (decode_header) give the
    clean header's bytes and dict; `packet` is the Packet class; ``quirk(data, body, cmd,
    late)`` takes a datagram whose header is not the clean one; ``late(data, cmd,
    body_findings, fixed)`` names the findings of a packet whose checks failed."""
    layout = cmd.reply if mtype else cmd.request
    if layout is None or not fastpath.STATE.enabled or (mtype and cmd.reply_hook is not None):
        return None
    plan = compile_layout(layout)
    if len(plan.ops) != 1 or plan.fast_value is None or plan.ops[0].fast_parts is None:
        return None
    chunk = plan.ops[0]
    items, _, findings, _ = chunk.fast_parts
    pad = cmd.reply_padding if mtype else 0
    size = chunk.size + pad
    head = st.calcsize(_HEADER_FMT)
    sample = build(cmd.code, mtype, bytes(size), sequence=_SEQUENCE)
    hv = st.unpack_from(_HEADER_FMT, sample)
    template = header_of(sample)
    if len(sample) != head + size or hv[2] != _SEQUENCE or template.get("sequence") != _SEQUENCE:
        return None  # not the header this decoder knows
    nh = len(hv)
    ns: dict[str, Any] = {"new": packet, "CMD": cmd, "quirk": quirk}
    fmt, conds = _body_test(chunk, nh, ns)
    if pad:
        zp = f"a{nh + sum(s.n for s in chunk.slots)}"
        if pad in _INT_OF_SIZE:
            fmt += _INT_OF_SIZE[pad]
            conds.append(f"{zp} == 0")
        else:
            fmt += f"{pad}s"
            ns["ZP"] = bytes(pad)
            conds.append(f"{zp} == ZP")
    whole = st.Struct(_HEADER_FMT + fmt)
    if whole.size != head + size or st.calcsize("<" + fmt) != size:
        return None
    ns["unpack_from"] = whole.unpack_from
    unpack_chunk = functools.partial(st.Struct(chunk.struct.format).unpack_from)
    ns["LATE"] = functools.partial(late, cmd=cmd, fixed=chunk.size, body_findings=functools.partial(
        _body_findings, findings, unpack_chunk, head))
    body_local = functools.partial(re.compile(r"v\[(\d+)\]").sub, lambda m: f"a{int(m.group(1)) + nh}")
    n = len(whole.unpack(bytes(whole.size)))
    header = "{" + ", ".join(f"{k!r}: {'a0' if k == 'auth_code' else 'a2' if k == 'sequence' else repr(v)}"
                             for k, v in template.items()) + "}"
    name = fastpath._ident(f"{plan.title}_{'reply' if mtype else 'request'}")  # noqa: SLF001
    src = [f"def datagram_{name}(data):",
           f"    if len(data) != {whole.size}:",
           "        return None  # not this shape: the general decoder",
           "    " + ", ".join(f"a{j}" for j in range(n)) + " = unpack_from(data, 0)",
           "    body = {" + ", ".join(f"{key}: {body_local(expr)}" for key, expr in items) + "}",
           f"    if a1 == {hv[1]} and a3 == {hv[3]}:  # the clean header: its dict is constants",
           f"        return new(data, {header}, CMD, body, {'None if ' + ' and '.join(conds) + ' else LATE' if conds else 'None'})",
           "    return quirk(data, body, CMD, LATE)  # another header: the codec decides"]
    fastpath.define(f"{cmd.hex} {plan.title}", "datagram decode", src, ns)
    return ns[f"datagram_{name}"]
