"""Whole datagrams: header + data area, both ways.

`decode` never raises on any input bytes: it returns a `Packet` holding whatever could be
decoded and the `Diagnostic`s that say what was wrong and where. `Packet.raise_for_errors()`
turns error-level findings into a `RemoteProtocolError` for callers that want one. Encoding
refuses anything the protocol does not allow with a `LocalProtocolError` naming the field,
the value and the allowed range.
"""

from __future__ import annotations

import dataclasses
import struct
from collections.abc import Callable
from typing import Any

from kctool.errors import LocalProtocolError, RemoteProtocolError
from kctool.protocol.commands import ALL
from kctool.protocol.diagnostics import Diagnostic, Severity, Span
from kctool.protocol.header import (
    HEADER_SIZE, MAX_DATA, REPLY, REQUEST, SERVICE_CODE, SPEC_AUTH_CODE, VERSION, Header, exec_meaning,
)
from kctool.protocol.plan import compile_layout, decode_area, encode_area
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text
from kctool.protocol.plan.datagram import datagram_decoder
from kctool.protocol.plan.fastpath import STATE as FAST
from kctool.protocol.registry import Command, Registry

REGISTRY = Registry(ALL)
_HEADER_PLAN = compile_layout(Header)
_HEADER_STRUCT = _HEADER_PLAN.ops[0].struct  # the header is one fixed chunk


class Packet:
    """A decoded datagram.

    `diagnostics` may be built when first read: a whole-datagram decoder (plan/datagram.py)
    whose checks failed keeps only the function that names its findings, and that function
    runs the general path's own finding code over `raw` (immutable), so a reader sees exactly
    what the general decoder reports, and a reply no one inspects pays nothing for them."""

    __slots__ = ("raw", "header", "command", "body", "spans", "_diags", "_derived")

    def __init__(self, raw: bytes, header: dict[str, Any] | None, command: Command | None, body: dict[str, Any],
                 diagnostics: list[Diagnostic] | Callable[[bytes], list[Diagnostic]] | None,
                 spans: list[Span] | None = None, derived: dict[str, Any] | None = None) -> None:
        self.raw, self.header, self.command, self.body, self.spans = raw, header, command, body, spans
        self._diags = diagnostics  # a list; None: none; a callable: findings(raw), not yet named
        self._derived = derived

    @property
    def diagnostics(self) -> list[Diagnostic]:
        d = self._diags
        if type(d) is not list:
            d = self._diags = [] if d is None else d(self.raw)
        return d

    @diagnostics.setter
    def diagnostics(self, value: list[Diagnostic]) -> None:
        self._diags = value

    @property
    def derived(self) -> dict[str, Any]:
        """Values a command's reply hook derived (0x02: values split by the request's members)."""
        d = self._derived
        if d is None:
            d = self._derived = {}
        return d

    @derived.setter
    def derived(self, value: dict[str, Any]) -> None:
        self._derived = value

    def _fields(self) -> tuple:
        return self.raw, self.header, self.command, self.body, self.diagnostics, self.spans, self.derived

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return self._fields() == other._fields()  # type: ignore[attr-defined]

    __hash__ = None  # type: ignore[assignment]  # mutable, as the dataclass was

    def __repr__(self) -> str:
        names = ("raw", "header", "command", "body", "diagnostics", "spans", "derived")
        return "Packet(" + ", ".join(f"{k}={v!r}" for k, v in zip(names, self._fields())) + ")"

    @property
    def message_type(self) -> int | None:
        return None if self.header is None else self.header.get("message_type")

    @property
    def is_reply(self) -> bool:
        return self.message_type == REPLY

    @property
    def exec_code(self) -> int | None:
        return None if self.header is None else self.header.get("exec_code")

    def exec_meaning(self, lang: str = "en") -> str:
        return "" if self.exec_code is None else exec_meaning(self.exec_code, lang)

    @property
    def ok(self) -> bool:
        """True when no finding is an error."""
        return not any(d.severity is Severity.ERROR for d in self.diagnostics)

    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity is Severity.ERROR]

    def raise_for_errors(self) -> None:
        errs = self.errors()
        if errs:
            raise RemoteProtocolError(str(errs[0]), offset=errs[0].offset)

    def summary(self, lang: str = "en") -> str:
        """One line for logs: command, direction, sequence, exec code. Never raises: a truncated
        header shows "?" for what is missing; a reply with error findings never reads "success"."""
        h = self.header or {}
        if not isinstance(h.get("command"), int):
            return f"{len(self.raw)}-byte datagram, " + ("header incomplete" if h else "no header")

        def num(key: str, fmt: str) -> str:
            v = h.get(key)
            return format(v, fmt) if isinstance(v, int) else "?"

        name = self.command.name(lang) if self.command else "?"
        direction = {REQUEST: "request", REPLY: "reply"}.get(h.get("message_type"),
                                                             f"message_type={num('message_type', 'd')}")
        s = f"0x{num('command', '02X')} {name} {direction} seq={num('sequence', 'd')}"
        if self.is_reply:
            s += f" exec=0x{num('exec_code', '02X')}"
            if isinstance(self.exec_code, int) and (self.exec_code or self.ok):
                s += f" {self.exec_meaning(lang)}"
        if not self.ok:
            n = len(self.errors())
            s += f" — not decodable ({n} error{'s' if n != 1 else ''})"
        return s


def _as_mapping(body: Any) -> dict:
    if body is None:
        return {}
    if dataclasses.is_dataclass(body) and not isinstance(body, type):
        return dataclasses.asdict(body)
    return body


def resolve_command(command: Command | int | str) -> Command:
    return command if isinstance(command, Command) else REGISTRY.lookup(command)


def encode_body(command: Command | int | str, message_type: int, body: Any = None, *,
                keep_counts: bool = False, unchecked: bool = False) -> bytes:
    """The data area of a request (message_type 0) or reply (1) from plain values."""
    cmd = resolve_command(command)
    layout = cmd.layout(message_type)
    body = _as_mapping(body)
    if layout is None:
        if body:
            raise LocalProtocolError(Text("kctool.protocol", QT_TRANSLATE_NOOP(
                "kctool.protocol", "{cmd} {name}: the spec defines no data for this reply; got fields {fields}")
                if message_type else QT_TRANSLATE_NOOP(
                "kctool.protocol", "{cmd} {name}: the spec defines no data for this request; got fields {fields}"),
                cmd=cmd.hex, name=cmd.name, fields=sorted(body)))
        return b""
    data = encode_area(compile_layout(layout), body, keep_counts=keep_counts, unchecked=unchecked)
    if message_type == REPLY and cmd.reply_padding:
        data += bytes(cmd.reply_padding)  # what real controllers send (Command.reply_padding)
    if len(data) > MAX_DATA and not unchecked:
        raise LocalProtocolError(Text("kctool.protocol", QT_TRANSLATE_NOOP(
            "kctool.protocol", "{cmd} {name}: the data area would be {n} bytes; the protocol allows at most {max} "
            "(header field data_length, spec §3.1)"), cmd=cmd.hex, name=cmd.name, n=len(data), max=MAX_DATA))
    return data


def build_datagram(command: int, message_type: int, data: bytes, *, sequence: int = 0,
                   auth_code: bytes = SPEC_AUTH_CODE, exec_code: int = 0,
                   overrides: dict[str, Any] | None = None, big_endian_length: bool = False) -> bytes:
    """Header + data. `overrides` replaces header fields (fault testing: version, service,
    data_length, reserved bytes …)."""
    if len(auth_code) != 16:
        raise LocalProtocolError(f"auth_code: {len(auth_code)} bytes given, the header takes exactly 16",
                                 field="auth_code")
    if not 0 <= sequence <= 0xFFFF:
        raise LocalProtocolError(f"sequence: {sequence} is out of range 0..65535", field="sequence")
    length = len(data)
    if big_endian_length:
        length = int.from_bytes(length.to_bytes(2, "big"), "little")
    if not overrides:
        try:
            return _HEADER_STRUCT.pack(auth_code, VERSION, message_type, sequence, SERVICE_CODE, command,
                                       exec_code, b"\0", length, b"\0\0") + data
        except (struct.error, TypeError, OverflowError):
            pass  # the general path below names the field
    h = {"auth_code": auth_code, "version": VERSION, "message_type": message_type, "sequence": sequence,
         "service": SERVICE_CODE, "command": command, "exec_code": exec_code, "data_length": length}
    if overrides:
        h.update(overrides)
    return encode_area(_HEADER_PLAN, h, unchecked=True) + data


def _fast_datagram(cmd: Command, message_type: int, body: Any, sequence: int, auth_code: bytes,
                   exec_code: int, unchecked: bool) -> bytes | None:
    """The whole datagram in one generated call (`Plan.fast_pack`) and one header pack, for a
    plain dict body without overrides; None for anything else, and the general path below
    (encode_body, build_datagram) encodes it or names what is wrong."""
    layout = cmd.reply if message_type else cmd.request
    if layout is None or type(body) is not dict or len(auth_code) != 16:
        return None
    fast = compile_layout(layout).fast_pack
    if fast is None:
        return None
    data = fast[unchecked](body)
    if data is None:
        return None
    if message_type and cmd.reply_padding:
        data += bytes(cmd.reply_padding)
    if len(data) > MAX_DATA:
        return None
    try:
        return _HEADER_STRUCT.pack(auth_code, VERSION, message_type, sequence, SERVICE_CODE, cmd.code,
                                   exec_code, b"\0", len(data), b"\0\0") + data
    except (struct.error, TypeError, OverflowError):
        return None


def encode_request(command: Command | int | str, body: Any = None, *, sequence: int = 0,
                   auth_code: bytes = SPEC_AUTH_CODE, keep_counts: bool = False, unchecked: bool = False,
                   overrides: dict[str, Any] | None = None) -> bytes:
    cmd = command if type(command) is Command else resolve_command(command)
    if not keep_counts and not overrides:
        out = _fast_datagram(cmd, REQUEST, body, sequence, auth_code, 0, unchecked)
        if out is not None:
            return out
    data = encode_body(cmd, REQUEST, body, keep_counts=keep_counts, unchecked=unchecked)
    return build_datagram(cmd.code, REQUEST, data, sequence=sequence, auth_code=auth_code, overrides=overrides)


def encode_reply(command: Command | int | str, body: Any = None, *, sequence: int = 0,
                 auth_code: bytes = SPEC_AUTH_CODE, exec_code: int = 0, keep_counts: bool = False,
                 unchecked: bool = False, big_endian_length: bool = False,
                 overrides: dict[str, Any] | None = None) -> bytes:
    cmd = command if type(command) is Command else resolve_command(command)
    if not keep_counts and not overrides and not big_endian_length:
        out = _fast_datagram(cmd, REPLY, body, sequence, auth_code, exec_code, unchecked)
        if out is not None:
            return out
    data = encode_body(cmd, REPLY, body, keep_counts=keep_counts, unchecked=unchecked)
    return build_datagram(cmd.code, REPLY, data, sequence=sequence, auth_code=auth_code, exec_code=exec_code,
                          overrides=overrides, big_endian_length=big_endian_length)


def _note(diags: list, sev: Severity, code: str, msg: str, offset: int | None, fld: str | None = None) -> None:
    diags.append(Diagnostic(sev, code, msg, offset, fld))


def decode_header(data: bytes) -> dict[str, Any] | None:
    """The header fields alone (fast path for matching replies), or None if too short."""
    if len(data) < HEADER_SIZE:
        return None
    vals = _HEADER_STRUCT.unpack_from(data, 0)
    return {"auth_code": vals[0], "version": vals[1], "message_type": vals[2], "sequence": vals[3],
            "service": vals[4], "command": vals[5], "exec_code": vals[6], "data_length": vals[8]}


def decode(data: bytes, *, strict: bool = False, request: dict | Packet | None = None,
           explain: bool = False) -> Packet:
    """Decode a datagram. `request` (its body or Packet) lets a 0x02 reply split its values;
    `explain` records field spans; `strict` turns warnings into errors."""
    if type(data) is not bytes:
        data = bytes(data)
    if len(data) < HEADER_SIZE:
        return _decode_short(data, strict, explain)
    if not explain:  # a polled fixed reply, whole, in one generated call (plan/datagram.py)
        fast = _DATAGRAMS[FAST.enabled][data[0x15] | data[0x11] << 8]
        if fast is not None:
            packet = fast(data)
            if packet is not None:
                return _finish(packet, strict) if strict else packet
    diags: list[Diagnostic] = []
    spans: list[Span] | None = [] if explain else None
    hv = _HEADER_STRUCT.unpack_from(data, 0)
    if spans is None and hv[7] == b"\0" and hv[9] == b"\0\0" and FAST.enabled:  # nothing to report here
        header = {"auth_code": hv[0], "version": hv[1], "message_type": hv[2], "sequence": hv[3],
                  "service": hv[4], "command": hv[5], "exec_code": hv[6], "data_length": hv[8]}
    else:
        header, _, hdiags, hspans = decode_area(_HEADER_PLAN, data[:HEADER_SIZE], 0, explain, prefix="header.")
        diags.extend(d for d in hdiags if d.code != "enum-unknown")  # exec codes are checked below
        if spans is not None:
            spans.extend(hspans)
    actual = len(data) - HEADER_SIZE
    mtype, exec_code = hv[2], hv[6]
    if hv[1] != VERSION or hv[4] != SERVICE_CODE or mtype > REPLY or hv[8] != actual or actual > MAX_DATA \
            or exec_code:
        area_len = _header_findings(header, actual, diags)
    else:
        area_len = actual
    cmd = REGISTRY.get(hv[5])
    packet = Packet(data, header, cmd, {}, diags, spans)
    if cmd is None:
        _note(diags, Severity.ERROR, "unknown-command",
              f"command code 0x{header['command']:02X} is not in the protocol", 0x15, "header.command")
        packet.body["raw"] = data[HEADER_SIZE:HEADER_SIZE + area_len]
    elif mtype == REQUEST or mtype == REPLY:
        layout = cmd.reply if mtype else cmd.request
        plan = None if layout is None or spans is not None else compile_layout(layout)
        fast = None if plan is None else plan.fast_value
        pad = -1 if fast is None else area_len - plan.fixed_size  # the padding a reply may declare
        if pad == 0 or (pad > 0 and mtype and pad == cmd.reply_padding
                        and data.count(0, HEADER_SIZE + area_len - pad, HEADER_SIZE + area_len) == pad):
            # the common case, a fixed area (and its zero padding) read in place; findings for
            # fields that fail their checks go to diags
            packet.body = fast(data, HEADER_SIZE, 0, diags, "body.")
        else:
            _decode_body(packet, cmd, layout, plan, exec_code, data, area_len, explain)
        if mtype == REPLY and cmd.reply_hook is not None and cmd.reply is not None:
            req = request.body if isinstance(request, Packet) else request
            extra, hdiags2 = cmd.reply_hook(packet.body, req)
            packet.derived.update(extra)
            diags.extend(hdiags2)
    if area_len < actual:
        _note(diags, Severity.WARNING, "trailing-bytes",
              f"{actual - area_len} byte(s) beyond data_length", HEADER_SIZE + area_len)
    if diags:
        _keep_inside(diags, len(data))
    return _finish(packet, strict) if strict else packet


def _keep_inside(diags: list[Diagnostic], size: int) -> None:
    """Every finding points at a byte of the datagram: "data ends here" findings (offset = the
    length, or a layout offset past a short datagram) point at its last byte; an empty datagram
    has no byte to point at."""
    for i, d in enumerate(diags):
        if d.offset is not None and not 0 <= d.offset < size:
            diags[i] = dataclasses.replace(d, offset=min(max(d.offset, 0), size - 1) if size else None)


class _Decoders(dict):
    """(message type << 8 | command) -> whole-datagram decoder, or None; built on first use."""

    def __missing__(self, key: int):  # noqa: ANN204
        self[key] = fn = _datagram_decoder(key & 0xFF, key >> 8)
        return fn


#: one table per fast-path mode (a decoder is only built with fast paths on)
_DATAGRAMS: dict[bool, _Decoders] = {True: _Decoders(), False: _Decoders()}


def _datagram_decoder(code: int, mtype: int):  # noqa: ANN202
    cmd = REGISTRY.get(code)
    if cmd is None or mtype not in (REQUEST, REPLY) or not FAST.enabled:
        return None
    return datagram_decoder(cmd, mtype, build=build_datagram, header_of=decode_header, packet=Packet,
                            quirk=_quirky_datagram, late=_datagram_findings)


def _quirky_datagram(data: bytes, body: dict, cmd: Command, late: Callable) -> Packet | None:
    """A whole-datagram decoder's header was not the clean one: a Packet (findings named when
    read) where only a header value the general path merely notes is off (version, service,
    exec code, data_length written big-endian); None where the area to decode would differ or
    the header's reserved bytes are set, and the general decoder takes the datagram."""
    hv = _HEADER_STRUCT.unpack_from(data, 0)
    actual = len(data) - HEADER_SIZE
    if hv[7] != b"\0" or hv[9] != b"\0\0" or (hv[8] != actual and hv[8] != _swapped16(actual)):
        return None
    header = {"auth_code": hv[0], "version": hv[1], "message_type": hv[2], "sequence": hv[3],
              "service": hv[4], "command": hv[5], "exec_code": hv[6], "data_length": hv[8]}
    return Packet(data, header, cmd, body, late)


def _swapped16(n: int) -> int:
    return int.from_bytes(n.to_bytes(2, "little"), "big")


def _datagram_findings(data: bytes, cmd: Command, body_findings: Callable[[bytes, list], None],
                       fixed: int) -> list[Diagnostic]:
    """The findings of a datagram a whole-datagram decoder read (its checks failed), named when
    `Packet.diagnostics` is first read: the general path's own code over the raw bytes, in its
    order — header notes, the body's failed fields, non-zero padding after `fixed` bytes."""
    diags: list[Diagnostic] = []
    _header_findings(decode_header(data), len(data) - HEADER_SIZE, diags)
    body_findings(data, diags)
    area = data[HEADER_SIZE:]
    if len(area) > fixed:
        _padding(diags, cmd, area, fixed)
    _keep_inside(diags, len(data))
    return diags


def _decode_short(data: bytes, strict: bool, explain: bool) -> Packet:
    """A datagram shorter than the header: what there is of the header, and an error."""
    header, _, diags, spans = decode_area(_HEADER_PLAN, data, 0, explain, prefix="header.")
    _note(diags, Severity.ERROR, "truncated",
          f"datagram is {len(data)} byte(s); the header alone is {HEADER_SIZE}", len(data) or 0)
    _keep_inside(diags, len(data))
    return _finish(Packet(data, header or None, None, {}, diags, spans if explain else None), strict)


def _header_findings(header: dict, actual: int, diags: list) -> int:
    """Notes on the header fields (version, service, message type, data_length against the
    `actual` data bytes, exec code). Returns the length of the data area to decode."""
    if header["version"] != VERSION:
        _note(diags, Severity.WARNING, "bad-version",
              f"protocol version is 0x{header['version']:02X}, should be 0x01", 0x10, "header.version")
    if header["service"] != SERVICE_CODE:
        _note(diags, Severity.WARNING, "bad-service",
              f"service code is 0x{header['service']:02X}, should be 0x10", 0x14, "header.service")
    mtype = header["message_type"]
    if mtype not in (REQUEST, REPLY):
        _note(diags, Severity.ERROR, "bad-message-type",
              f"message type is 0x{mtype:02X}; 0x00 is a request, 0x01 a reply", 0x11, "header.message_type")
    declared = header["data_length"]
    area_len = actual
    if declared != actual:
        swapped = int.from_bytes(declared.to_bytes(2, "little"), "big")
        if swapped == actual:
            _note(diags, Severity.WARNING, "big-endian-length",
                  f"data_length bytes {declared.to_bytes(2, 'little').hex(' ')} read little-endian give "
                  f"{declared}; only big-endian ({swapped}) matches the {actual} data byte(s)",
                  0x18, "header.data_length")
        elif declared < actual:
            _note(diags, Severity.WARNING, "length-mismatch",
                  f"data_length says {declared}, the datagram carries {actual} data byte(s)",
                  0x18, "header.data_length")
            area_len = declared
        else:
            _note(diags, Severity.ERROR, "length-mismatch",
                  f"data_length says {declared}, only {actual} data byte(s) arrived", 0x18, "header.data_length")
    if actual > MAX_DATA:
        _note(diags, Severity.WARNING, "too-long",
              f"data area is {actual} bytes; the protocol allows at most {MAX_DATA}", HEADER_SIZE)
    exec_code = header["exec_code"]
    if mtype == REPLY and exec_code != 0:
        _note(diags, Severity.INFO, "exec-code", f"exec code 0x{exec_code:02X}: {exec_meaning(exec_code)}",
              0x16, "header.exec_code")
    elif mtype == REQUEST and exec_code != 0:
        _note(diags, Severity.WARNING, "exec-code", f"requests carry exec code 0, this one 0x{exec_code:02X}",
              0x16, "header.exec_code")
    return area_len


def _decode_body(packet: Packet, cmd: Command, layout: Any, plan: Any, exec_code: int, data: bytes,
                 area_len: int, explain: bool) -> None:
    """The data area of a known command into `packet.body`, with its findings and spans; `plan`
    is the layout's, or None where decode did not compile it (explain, no layout)."""
    diags, spans = packet.diagnostics, packet.spans
    mtype = packet.header["message_type"]
    end = HEADER_SIZE + area_len
    if layout is None:
        if area_len:
            _note(diags, Severity.WARNING, "trailing-bytes",
                  f"{cmd.hex} {'reply' if mtype else 'request'} has no data in the spec, "
                  f"but {area_len} byte(s) follow the header", HEADER_SIZE)
            packet.body["trailing"] = data[HEADER_SIZE:end]
        return
    if not area_len and mtype == REPLY and exec_code != 0:
        return  # a refusal without data
    plan = plan or compile_layout(layout)
    fast = plan.fast_value if spans is None else None
    if fast is not None and plan.fixed_size <= area_len:
        # a fixed area read in place; findings for fields that fail their checks go to diags
        body, consumed = fast(data, HEADER_SIZE, 0, diags, "body."), plan.fixed_size
    else:
        body, consumed, bdiags, bspans = decode_area(plan, data[HEADER_SIZE:end], HEADER_SIZE, explain,
                                                     prefix="body.")
        diags.extend(bdiags)
        if spans is not None:
            spans.extend(bspans)
    packet.body = body
    if consumed < area_len:
        area = data[HEADER_SIZE:end]
        if mtype == REPLY and cmd.reply_padding:
            consumed = _padding(diags, cmd, area, consumed)
        if consumed < area_len:
            _note(diags, Severity.WARNING, "trailing-bytes",
                  f"{area_len - consumed} byte(s) after the end of the {plan.title} layout "
                  f"({consumed} byte(s))" + _trailing_hint(plan, body, area_len - consumed),
                  HEADER_SIZE + consumed)
            body["trailing"] = area[consumed:]


def _padding(diags: list, cmd: Command, area: bytes, consumed: int) -> int:
    """Consume the reply padding a command declares (`Command.reply_padding`): zero bytes pass
    silently, non-zero ones are reported. Returns the new consumed count."""
    pad = area[consumed:consumed + cmd.reply_padding]
    if len(pad) < cmd.reply_padding:
        return consumed  # not the padded form: the bytes are reported as trailing
    if pad.count(0) != len(pad):
        _note(diags, Severity.WARNING, "reserved-nonzero",
              f"the {len(pad)} padding byte(s) after the {cmd.hex} reply table are {pad.hex(' ')}, should be 0",
              HEADER_SIZE + consumed, "body.padding")
    return consumed + len(pad)


def _trailing_hint(plan, body: dict, extra: int) -> str:
    """Name the likely cause when trailing bytes would be whole table elements."""
    from kctool.protocol.plan import TableOp

    for op in plan.ops:
        if isinstance(op, TableOp) and op.count_ref and op.elem_size and extra % op.elem_size == 0:
            return (f": as many as {extra // op.elem_size} more '{op.name}' element(s) than "
                    f"'{op.count_ref}' = {body.get(op.count_ref)} says")
    return ""


def _finish(packet: Packet, strict: bool) -> Packet:
    if strict:
        packet.diagnostics = [d.escalated() for d in packet.diagnostics]
    return packet
