"""Decoded values to JSON-ready data and back.

Out: enum values become ``{"code": 4, "label": "completed"}``, bytes become hex strings, keys
stay the snake_case field names. In: the same shapes are accepted again (a ``code`` object or a
bare number; hex strings for bytes), so ``kctool decode --json`` output feeds ``encode --from-json``.
"""

from __future__ import annotations

from typing import Any

from kctool.protocol.meta import FieldMeta
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case


def enum_value(meta: FieldMeta, v: Any, lang: str = "en") -> Any:
    if not meta.choices or not isinstance(v, int):
        return v
    c = meta.choice(v)
    return {"code": v, "label": c.label(lang) if c else None}


def _bytes(v: Any) -> Any:
    return v.hex(" ") if isinstance(v, (bytes, bytearray)) else v


def struct_to_json(info: StructInfo, value: dict, scope: tuple | None = None, lang: str = "en") -> dict:
    out: dict[str, Any] = {}
    inner = (value, scope)
    for f in info.fields:
        if f.name not in value:
            continue
        out[f.name] = field_to_json(f, value[f.name], inner, lang)
    for k, v in value.items():  # e.g. "trailing" bytes the codec kept
        if k not in out:
            out[k] = _plain(v)
    return out


def plain(v: Any) -> Any:
    """A JSON-ready copy of a codec value: bytes become hex text ("01 02 ff"), tuples lists.

    The one bytes-to-hex rule for every file and report kctool writes (presets, task files,
    CSV cells, checklist reports, ``--json`` output); `from_json` / the readers take it back.
    """
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    return _bytes(v)


_plain = plain


def field_to_json(f: FieldInfo, v: Any, scope: tuple, lang: str = "en") -> Any:
    if f.shape in ("number", "count", "size"):
        return enum_value(f.meta, v, lang)
    if f.shape in ("bytes", "reserved"):
        return _bytes(v)
    if f.shape == "bits":
        return {b.name: enum_value(b.meta, x, lang) for b in f.bits for x in [v.get(b.name, 0)]}
    if f.shape == "list":
        return list(v)
    if f.shape == "struct":
        return struct_to_json(f.struct, v, scope, lang) if isinstance(v, dict) else _plain(v)
    if f.shape == "variant":
        return _variant_to_json(f.variant, v, scope, lang)
    if f.shape == "table":
        el = f.element
        if isinstance(el, StructInfo):
            return [struct_to_json(el, item, scope, lang) if isinstance(item, dict) else _plain(item) for item in v]
        if isinstance(el, VariantInfo):
            return [_variant_to_json(el, item, scope, lang) for item in v]
        return _plain(v)
    return _plain(v)


def _variant_to_json(variant: VariantInfo, v: Any, scope: tuple, lang: str) -> Any:
    case = pick_case(variant, scope)
    if case is None or not isinstance(v, dict):
        return _plain(v)
    return struct_to_json(case, v, scope, lang)


def from_json(v: Any) -> Any:
    """Undo the JSON shapes: ``{"code": n, …}`` → n; everything else as is (recursively)."""
    if isinstance(v, dict):
        if "code" in v and set(v) <= {"code", "label", "label_zh"}:
            return v["code"]
        return {k: from_json(x) for k, x in v.items() if k != "trailing"}
    if isinstance(v, list):
        return [from_json(x) for x in v]
    return v
