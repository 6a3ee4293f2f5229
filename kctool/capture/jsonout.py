"""Records as JSON lines (``kctool decode --pcap --json``, ``kctool relay --json``)."""

from __future__ import annotations

from typing import Any

from kctool.capture.exchanges import Record
from kctool.protocol.jsonify import plain, struct_to_json
from kctool.protocol.schema import schema_of


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


def fields_json(record: Record, lang: str = "en") -> dict[str, Any]:
    pk = record.packet
    cmd = pk.command
    layout = cmd.layout(pk.message_type) if cmd is not None and pk.message_type in (0, 1) else None
    if layout is None:
        return _plain(pk.body)
    return struct_to_json(schema_of(layout), pk.body, None, lang)


def record_json(record: Record, lang: str = "en") -> dict[str, Any]:
    """time, src, dst, command, direction, sequence, exec, fields, diagnostics (+ rtt_ms, derived)."""
    pk = record.packet
    cmd = pk.command
    out: dict[str, Any] = {
        "time": round(record.time, 9),
        "src": f"{record.src[0]}:{record.src[1]}",
        "dst": f"{record.dst[0]}:{record.dst[1]}",
        "command": {"code": record.code, "key": cmd.key if cmd else None, "name": cmd.name(lang) if cmd else None},
        "direction": record.direction,
        "sequence": record.sequence,
        "exec": pk.exec_code if not record.is_request else None,
        "fields": fields_json(record, lang),
        "diagnostics": [{"severity": d.severity.label, "code": d.code, "offset": d.offset, "field": d.field,
                         "message": d.message} for d in pk.diagnostics],
    }
    if record.index:
        out["frame"] = record.index
    if record.rtt is not None:
        out["rtt_ms"] = round(record.rtt * 1000.0, 3)
    if pk.derived:
        out["derived"] = _plain(pk.derived)
    if record.pushed:
        out["pushed"] = True
    return out
