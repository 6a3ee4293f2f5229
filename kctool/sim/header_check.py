"""Which exec code a request's header earns before its command is even looked at.

Order: too short (ignored) → not a request (a reply is ignored, other types 0x04) → wrong
auth code 0xFF → wrong version 0x04 → wrong service 0x02 → unknown command 0x03 → data
length not matching the data, or over 512 bytes, 0x05.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from kctool import protocol as p
from kctool.protocol import types as T
from kctool.protocol.header import ExecCode, Header
from kctool.sim.guard import REPORTS

WRONG_SERVICE, WRONG_COMMAND, BAD_HEADER = ExecCode.WRONG_SERVICE, ExecCode.WRONG_COMMAND, ExecCode.BAD_HEADER
BAD_LENGTH, WRONG_AUTH = ExecCode.BAD_LENGTH, ExecCode.AUTH


class Verdict(NamedTuple):
    """`header` None: ignore the datagram. `exec_code` None: go on to the command. (A named
    tuple: one is made per datagram.)"""

    header: dict[str, Any] | None
    exec_code: int | None = None


def check_header(data: bytes, auth_code: bytes | None) -> Verdict:
    """`auth_code` None: any code is accepted (`SimConfig.accept_any_auth`)."""
    h = p.decode_header(data)
    if h is None:
        return Verdict(None)
    if h["message_type"] == p.REPLY:
        return Verdict(None)  # never answer a reply: two simulators would ping-pong
    if h["message_type"] != p.REQUEST:
        return Verdict(h, BAD_HEADER)
    if auth_code is not None and h["auth_code"] != auth_code:
        return Verdict(h, WRONG_AUTH)
    if h["version"] != p.VERSION:
        return Verdict(h, BAD_HEADER)
    if h["service"] != p.SERVICE_CODE:
        return Verdict(h, WRONG_SERVICE)
    if h["command"] not in p.REGISTRY:
        return Verdict(h, WRONG_COMMAND)
    actual = len(data) - p.HEADER_SIZE
    if h["data_length"] != actual or actual > p.MAX_DATA:
        return Verdict(h, BAD_LENGTH)
    return Verdict(h)


def clean_queries() -> tuple[dict[bytes, p.Command], bytes]:
    """For the status reports (`guard.REPORTS`: queries without data): ({the header bytes after
    the sequence number of a clean request: service, command, exec code 0, reserved 0, data
    length 0, reserved 0 -> the command}, the version and message-type bytes of a request).
    A datagram of 28 bytes whose tail is a key and whose version/type bytes match passes every
    check of `check_header` but the authorisation code's."""
    after = T.offset_of(Header, "sequence") + 2
    sample = p.build_datagram(REPORTS[0], p.REQUEST, b"")
    tails = {p.build_datagram(code, p.REQUEST, b"")[after:]: p.REGISTRY.get(code) for code in REPORTS}
    return tails, sample[T.offset_of(Header, "version"):T.offset_of(Header, "sequence")]
