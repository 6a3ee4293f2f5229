"""One segment (or tag) checked alone with the codec's own rules.

The codec checks a whole packet and stops at the first bad field. The editors want every bad
field of one segment at once, so `record_problems` encodes the segment alone with its layout and,
after each `LocalProtocolError`, puts that field back to its default and tries again.
"""

from __future__ import annotations

from typing import Any

import construct as cs

from kctool.errors import LocalProtocolError
from kctool.protocol.layouts import encode_layout
from kctool.protocol.schema import schema_of
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text
from kctool.protocol.values import copy_values
from kctool.tasks.kinds import default_record

#: counts and sizes the codec derives; accepted in a record (decoded packets carry them) and ignored
DERIVED_KEYS = frozenset({"action_count", "param_size"})


def encode_record(layout: cs.Struct, record: Any) -> bytes:
    """The bytes of one segment/tag as the codec builds them; raises LocalProtocolError."""
    if not isinstance(record, dict):
        raise LocalProtocolError(_not_a_mapping(record))
    return encode_layout(layout, record)


def record_size(layout: cs.Struct, record: dict) -> int:
    return len(encode_record(layout, record))


def record_problems(layout: cs.Struct, record: Any, *, limit: int = 32) -> list[LocalProtocolError]:
    """Every field of `record` the codec refuses, each as its LocalProtocolError (`.field` set)."""
    if not isinstance(record, dict):
        return [LocalProtocolError(_not_a_mapping(record))]
    work = copy_values(record)
    defaults = default_record(layout)
    out: list[LocalProtocolError] = []
    for _ in range(limit):
        try:
            encode_layout(layout, work)
            break
        except LocalProtocolError as e:
            out.append(e)
            top = _top_field(e.field)
            if top is None or top not in work:
                break  # nothing we can reset: report what we have
            if top in defaults:
                work[top] = copy_values(defaults[top])
            else:
                del work[top]  # an unknown name, or a count
    order = {f.name: i for i, f in enumerate(schema_of(layout).fields)}
    return sorted(out, key=lambda e: order.get(_top_field(e.field) or "", -1))


def _not_a_mapping(record: Any) -> Text:
    return Text("kctool.tasks", QT_TRANSLATE_NOOP(
        "kctool.tasks", "expected a mapping of field names to values, got {type}"), type=type(record).__name__)


def _top_field(path: str | None) -> str | None:
    if not path:
        return None
    for sep in (".", "["):
        path = path.split(sep, 1)[0]
    return path or None
