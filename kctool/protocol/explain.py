"""A packet, field by field: offset, size, raw bytes, name and value.

The same rows serve the CLI (``kctool decode --explain``), the GUI hex view (which links rows
and bytes both ways) and bug reports.
"""

from __future__ import annotations

from dataclasses import dataclass

from kctool.protocol.codec import Packet, decode
from kctool.protocol.diagnostics import Span
from kctool.protocol.meta import FieldMeta


@dataclass(frozen=True)
class ExplainRow:
    path: str
    offset: int
    size: int
    raw: bytes
    label: str
    value: str
    wire: str
    group: bool


def value_text(meta: FieldMeta, value: object, lang: str = "en") -> str:
    """A value as a person reads it: enum label, unit, bytes in hex."""
    if isinstance(value, (bytes, bytearray)):
        return value.hex(" ") if value else "(empty)"
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, int) and meta.choices:
        c = meta.choice(value)
        label = (c.zh if lang == "zh" else c.en) if c else ("未定义" if lang == "zh" else "undefined")
        return f"{value} ({label})"
    if isinstance(value, float):
        text = f"{value:.6g}"
    elif isinstance(value, (dict, list)):
        return ""
    else:
        text = str(value) if not isinstance(value, str) else repr(value)
    return f"{text} {meta.unit}" if meta.unit and not isinstance(value, str) else text


def rows(packet: Packet, lang: str = "en") -> list[ExplainRow]:
    if packet.spans is None:
        packet = decode(packet.raw, explain=True)
    out = []
    for s in packet.spans:
        meta = s.meta if isinstance(s.meta, FieldMeta) else FieldMeta("", "")
        label = meta.label(lang) or s.path.rsplit(".", 1)[-1]
        out.append(ExplainRow(s.path, s.offset, s.size, packet.raw[s.offset:s.offset + s.size], label,
                              value_text(meta, s.value, lang), s.wire, s.group))
    return out


def spans_at(spans: list[Span], offset: int) -> list[Span]:
    """The spans covering a byte, outermost first (the hex view's hover)."""
    return [s for s in spans if s.offset <= offset < s.offset + s.size]


def explain_text(packet: Packet, lang: str = "en") -> str:
    lines = [f"{'offset':>6}  {'size':>4}  {'bytes':<24}  field"]
    for r in rows(packet, lang):
        raw = r.raw.hex(" ")
        if len(raw) > 23:
            raw = raw[:20] + "…"
        indent = "  " * r.path.count(".")
        name = r.path.rsplit(".", 1)[-1]
        text = f"{indent}{name} [{r.wire}] {r.label}"
        if r.value:
            text += f" = {r.value}"
        lines.append(f"0x{r.offset:04X}  {r.size:>4}  {raw:<24}  {text}")
    for d in packet.diagnostics:
        lines.append(str(d))
    return "\n".join(lines)
