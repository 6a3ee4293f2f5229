"""A generated decoder for a whole datagram of one command and direction whose data area is
one fixed chunk (0x17's run status, 0x15's position …), the replies a vehicle is polled for.

One ``unpack_from`` reads header, data area and declared padding together; the header test
(version, service, reserved bytes, data_length, exec code 0, zero padding) and the body's
field test are one expression each. Anything the header test rejects returns None and the
general decoder (`kctool.protocol.codec.decode`) takes the datagram from the start, so every
header finding keeps its one place there; a body field that fails its test is reported by the
chunk's generated findings (`diagnose.py`), as on every other path.
"""

from __future__ import annotations

import functools
import re
import struct as st
from collections.abc import Callable
from typing import Any

from kctool.protocol.plan import diagnose, fastpath
from kctool.protocol.plan.compile import compile_layout

#: (name, unpacked index) of the header fields a decoded header holds (reserved ones are left out)
_HEADER_FIELDS = (("auth_code", 0), ("version", 1), ("message_type", 2), ("sequence", 3), ("service", 4),
                  ("command", 5), ("exec_code", 6), ("data_length", 8))


def datagram_decoder(cmd: Any, mtype: int, header_fmt: str, version: int, service: int,
                     make_packet: Callable[..., Any]) -> Callable[[bytes], Any] | None:
    """``decode(data) -> Packet | None`` for `cmd`'s request (`mtype` 0) or reply (1), or None
    where this shape does not apply (no layout, not one fixed chunk, a reply hook, fast paths
    off). `make_packet(raw, header, command, body, diagnostics)` builds the result (the Packet
    class itself: no extra call).

    The header layout is the codec's (`header_fmt`: auth code, version, message type, sequence,
    service, command, exec code, reserved, data_length at 0x18, reserved)."""
    layout = cmd.reply if mtype else cmd.request
    if layout is None or not fastpath.STATE.enabled or (mtype and cmd.reply_hook is not None):
        return None
    plan = compile_layout(layout)
    if len(plan.ops) != 1 or plan.fast_value is None or plan.ops[0].fast_parts is None:
        return None
    chunk = plan.ops[0]
    items, test, findings, chunk_ns = chunk.fast_parts
    pad = cmd.reply_padding if mtype else 0
    head = st.calcsize(header_fmt)
    nh = len(st.Struct(header_fmt).unpack(bytes(head)))
    fmt = header_fmt + chunk.struct.format.lstrip("<") + (f"{pad}s" if pad else "")
    whole = st.Struct(fmt)
    nb = sum(s.n for s in chunk.slots)
    ns: dict[str, Any] = dict(chunk_ns)
    ns.update(unpack_from=whole.unpack_from, FIND=findings, in_place=diagnose.in_place, make=make_packet,
              CMD=cmd, ZP=bytes(pad))
    body_local = functools.partial(re.compile(r"v\[(\d+)\]").sub, lambda m: f"a{int(m.group(1)) + nh}")
    names = ", ".join(f"a{j}" for j in range(nh + nb + (1 if pad else 0)))
    checks = [f"a1 == {version}", f"a2 == {mtype}", f"a4 == {service}", "a6 == 0", "a7 == b'\\0'",
              f"a8 == {chunk.size + pad}", "a9 == b'\\0\\0'"] + ([f"a{nh + nb} == ZP"] if pad else [])
    name = fastpath._ident(f"{plan.title}_{'reply' if mtype else 'request'}")  # noqa: SLF001
    src = [f"def datagram_{name}(data):",
           f"    if len(data) != {whole.size} or data[0x18] | data[0x19] << 8 != {chunk.size + pad}:",
           "        return None  # not this shape, or a data_length quirk: the general decoder",
           "    v = unpack_from(data, 0)",
           f"    {names} = v",
           f"    if not ({' and '.join(checks)}):",
           "        return None  # a header or padding finding: the general decoder reports it",
           "    header = {" + ", ".join(f"{k!r}: a{i}" for k, i in _HEADER_FIELDS) + "}",
           "    body = {" + ", ".join(f"{key}: {body_local(expr)}" for key, expr in items) + "}",
           "    diags = []"]
    if test:
        src += [f"    if not ({body_local(test)}):",
                f"        FIND(in_place(data, 0, diags), v[{nh}:{nh + nb}], {head}, body, (body, None), 'body.')"]
    src.append("    return make(data, header, CMD, body, diags)")
    fastpath.define(f"{cmd.hex} {plan.title}", "datagram decode", src, ns)
    return ns[f"datagram_{name}"]
