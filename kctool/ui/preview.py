"""The request preview: form values → datagram bytes and field spans, via the protocol core.

Kept apart from the widgets (they display; this encodes). Fast enough to run on every keystroke:
a 512-byte request encodes and re-decodes with spans in well under a millisecond or two.
"""

from __future__ import annotations

from dataclasses import dataclass

from kctool.errors import LocalProtocolError
from kctool.protocol import SPEC_AUTH_CODE, decode, encode_request
from kctool.protocol.codec import Packet
from kctool.protocol.registry import Command


@dataclass
class Preview:
    data: bytes | None  # None when the values cannot be encoded
    packet: Packet | None  # decoded with spans, for the hex view
    error_path: str | None = None  # the codec's `LocalProtocolError.field`
    error: str = ""


def build_preview(command: Command, body: dict, *, sequence: int = 0,
                  auth_code: bytes = SPEC_AUTH_CODE) -> Preview:
    try:
        data = encode_request(command, body, sequence=sequence, auth_code=auth_code)
    except LocalProtocolError as exc:
        return Preview(None, None, exc.field, str(exc))
    except (ValueError, TypeError, OverflowError) as exc:  # the codec's contract says it cannot; be safe
        return Preview(None, None, None, f"cannot encode: {exc}")
    return Preview(data, decode(data, explain=True))
