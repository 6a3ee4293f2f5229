"""The UDP 2.0 protocol: declarations, registry and codec. No I/O, no Qt.

Typical use::

    from kctool import protocol as p
    data = p.encode_request(0x17, sequence=1)
    packet = p.decode(reply_bytes)
    packet.body["x"], packet.diagnostics
"""

from kctool.protocol.codec import (
    REGISTRY, Packet, build_datagram, decode, decode_header, encode_body, encode_reply, encode_request,
    resolve_command,
)
from kctool.protocol.diagnostics import Diagnostic, Severity, Span
from kctool.protocol.header import (
    EXEC_CODES, HEADER_SIZE, MAX_DATA, REPLY, REQUEST, SERVICE_CODE, SPEC_AUTH_CODE, VERSION, ExecCode,
    exec_meaning,
)
from kctool.protocol.layouts import (
    check_field_value, decode_layout, encode_layout, fast_paths_enabled, set_fast_paths,
)
from kctool.protocol.meta import CodeTable
from kctool.protocol.registry import Command, Effect, Limits, Navigation, NavKind, ServiceGroup

__all__ = [
    "REGISTRY", "Packet", "build_datagram", "decode", "decode_header", "encode_body", "encode_reply",
    "encode_request", "resolve_command", "Diagnostic", "Severity", "Span", "EXEC_CODES", "HEADER_SIZE",
    "MAX_DATA", "REPLY", "REQUEST", "SPEC_AUTH_CODE", "exec_meaning", "Command", "Effect", "ServiceGroup",
    "ExecCode", "SERVICE_CODE", "VERSION", "CodeTable", "Limits", "Navigation", "NavKind",
    "check_field_value", "decode_layout", "encode_layout", "fast_paths_enabled", "set_fast_paths",
]
