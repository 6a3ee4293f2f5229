"""A packet, field by field: offset, size, raw bytes, name and value.

The same rows serve the CLI (``kctool decode --explain``), the GUI hex view (which links rows
and bytes both ways) and bug reports.
"""

from __future__ import annotations

from dataclasses import dataclass

from kctool.protocol import labels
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
    shown = f"0x{value:02X}" if isinstance(value, int) and meta.hex else value
    if isinstance(value, int) and meta.choices:
        c = meta.choice(value)
        label = c.label(lang) if c else labels.phrase(labels.UNDEFINED, lang)
        return f"{shown} ({label})"
    if meta.hex and isinstance(value, int):
        return str(shown)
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


def _walk(info, value, scope, lang, depth, out, prefix=""):
    from kctool.protocol.schema import StructInfo, VariantInfo, pick_case

    inner = (value, scope)
    for f in info.fields:
        if f.name not in value or f.shape == "reserved":
            continue
        v = value[f.name]
        label = f.meta.label(lang) or f.name
        pad = "  " * depth
        if f.shape == "struct" and isinstance(v, dict):
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label}:"))
            _walk(f.struct, v, inner, lang, depth + 1, out, f"{prefix}{f.name}.")
        elif f.shape == "variant" and isinstance(v, dict):
            case = pick_case(f.variant, inner)
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label}:"))
            if case is not None:
                _walk(case, v, inner, lang, depth + 1, out, f"{prefix}{f.name}.")
        elif f.shape == "table":
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label}: {len(v)}"))
            for i, item in enumerate(v):
                el = f.element
                if isinstance(el, VariantInfo):
                    el = pick_case(el, inner)
                if isinstance(el, StructInfo) and isinstance(item, dict):
                    out.append((depth + 1, f"{prefix}{f.name}[{i}]", f"{pad}  [{i}]"))
                    _walk(el, item, inner, lang, depth + 2, out, f"{prefix}{f.name}[{i}].")
        elif f.shape == "bits" and isinstance(v, dict):
            parts = [f"{b.meta.label(lang)}={value_text(b.meta, v.get(b.name, 0), lang)}" for b in f.bits]
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label}: " + ", ".join(parts)))
        elif f.shape == "list":
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label}: {list(v)}"))
        else:
            out.append((depth, f"{prefix}{f.name}", f"{pad}{label} = {value_text(f.meta, v, lang)}"))


def body_lines(packet: Packet, lang: str = "en") -> list[str]:
    """The body as indented "label = value" lines (CLI output, bug reports)."""
    from kctool.protocol.schema import schema_of

    cmd = packet.command
    if cmd is None or packet.message_type not in (0, 1) or cmd.layout(packet.message_type) is None:
        return [f"{k} = {value_text(FieldMeta('', ''), v, lang)}" for k, v in packet.body.items()]
    out: list = []
    _walk(schema_of(cmd.layout(packet.message_type)), packet.body, None, lang, 0, out)
    lines = [text for _, _, text in out]
    if "trailing" in packet.body:
        lines.append(f"trailing = {packet.body['trailing'].hex(' ')}")
    return lines


def body_line(packet: Packet, lang: str = "en", fields: list[str] | None = None, width: int = 160) -> str:
    """One line of top-level values for logs and `kctool poll` (enums by label, units dropped)."""
    from kctool.protocol.schema import schema_of

    cmd = packet.command
    if cmd is None or packet.message_type not in (0, 1) or cmd.layout(packet.message_type) is None:
        return ""
    out: list = []
    _walk(schema_of(cmd.layout(packet.message_type)), packet.body, None, lang, 0, out)
    items = []
    for depth, path, text in out:
        if fields is not None and path not in fields:
            continue
        if fields is None and (depth > 1 or text.endswith(":")):
            continue
        name = path.rsplit(".", 1)[-1]
        val = text.split(" = ", 1)[1] if " = " in text else text.split(": ", 1)[-1]
        items.append(f"{path if fields is not None else name}={val}")
    line = " ".join(items)
    return line if len(line) <= width else line[: width - 1] + "…"
