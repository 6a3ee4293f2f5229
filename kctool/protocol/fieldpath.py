"""Field paths (``segments[2].speed``) and text values, for ``--set`` and presets.

`set_field(body, info, "segments[2].speed", "120")` converts the text by the field's own
declaration (integers in decimal or 0x hex, floats, enum labels in English or Chinese, hex
bytes, comma-separated lists) and stores it, growing tables as needed.
"""

from __future__ import annotations

import re
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case

_PART = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)")


def parse_path(path: str) -> list[str | int]:
    """``"a.b[2].c"`` → ``["a", "b", 2, "c"]``."""
    out: list[str | int] = []
    for piece in path.split("."):
        m = _PART.fullmatch(piece.strip())
        if not m:
            raise LocalProtocolError(f"{path!r}: not a field path (expected e.g. segments[0].speed)")
        out.append(m.group(1))
        out.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
    return out


def parse_number(f: FieldInfo, text: str, where: str) -> int | float:
    t = text.strip()
    if f.meta.choices:
        low = t.lower()
        for c in f.meta.choices:
            if low in (c.en.lower(), c.zh.lower()):
                return c.code
    try:
        if f.is_float:
            return float(t)
        return int(t, 0)
    except ValueError:
        kind = "a number" if f.is_float else "an integer"
        hint = ""
        if f.meta.choices:
            hint = "; or one of: " + ", ".join(f"{c.code}={c.en}" for c in f.meta.choices)
        raise LocalProtocolError(f"{where}: {text!r} is not {kind}{hint}", field=where) from None


def parse_value(f: FieldInfo, text: str, where: str) -> Any:
    if f.shape in ("number", "count", "size"):
        return parse_number(f, text, where)
    if f.shape == "text":
        return text
    if f.shape in ("bytes", "reserved"):
        try:
            return bytes.fromhex(text.replace(":", " ").replace("0x", ""))
        except ValueError:
            raise LocalProtocolError(f"{where}: {text!r} is not hex bytes", field=where) from None
    if f.shape == "list":
        items = [x for x in re.split(r"[,\s]+", text.strip()) if x]
        return [parse_number(f, x, f"{where}[{i}]") for i, x in enumerate(items)]
    raise LocalProtocolError(f"{where}: is a {f.shape}; set its fields one by one "
                             f"(e.g. {where}[0].… or {where}.…)", field=where)


def _known(info: StructInfo) -> str:
    return ", ".join(f.name for f in info.settable_fields)


def set_field(body: dict, info: StructInfo, path: str, text: str) -> None:
    """Set the field at `path` in `body` (in place) from its text form."""
    parts = parse_path(path)
    obj: Any = body
    cur: StructInfo = info
    scope: tuple | None = None
    i = 0
    while True:
        name = parts[i]
        if not isinstance(name, str):
            raise LocalProtocolError(f"{path}: an index must follow a table name")
        f = cur.field(name)
        if f is None or not f.settable and f.shape != "count":
            raise LocalProtocolError(f"{path}: no field {name!r} in {cur.title}; known: {_known(cur)}")
        i += 1
        last = i == len(parts)
        if f.shape == "bits":
            bits = obj.setdefault(name, {})
            if last or not isinstance(parts[i], str) or i + 1 != len(parts):
                raise LocalProtocolError(f"{path}: name one bit field: "
                                         + ", ".join(f"{name}.{b.name}" for b in f.bits))
            bf = next((b for b in f.bits if b.name == parts[i]), None)
            if bf is None:
                raise LocalProtocolError(f"{path}: no bit field {parts[i]!r}; known: "
                                         + ", ".join(b.name for b in f.bits))
            fi = FieldInfo(bf.name, bf.meta, "number", "bits", code="B")
            bits[bf.name] = parse_number(fi, text, path)
            return
        if last:
            if f.shape in ("struct", "variant", "table"):
                parse_value(f, text, path)  # raises: not a leaf
            obj[name] = parse_value(f, text, path)
            return
        scope = (obj, scope)
        if f.shape == "table":
            idx = parts[i]
            if not isinstance(idx, int):
                raise LocalProtocolError(f"{path}: {name} is a table; index it, e.g. {name}[0]")
            i += 1
            items = obj.setdefault(name, [])
            while len(items) <= idx:
                items.append({})
            el = f.element
            if isinstance(el, VariantInfo):
                el = pick_case(el, scope) or _missing_case(el, path)
            if i == len(parts):
                raise LocalProtocolError(f"{path}: {name}[{idx}] is a {el.title}; set one of its fields: "
                                         f"{_known(el)}")
            obj, cur = items[idx], el
        elif f.shape == "struct":
            obj, cur = obj.setdefault(name, {}), f.struct
        elif f.shape == "variant":
            case = pick_case(f.variant, scope) or _missing_case(f.variant, path)
            obj, cur = obj.setdefault(name, {}), case
        else:
            raise LocalProtocolError(f"{path}: {name} is a {f.shape} and has no sub-fields")


def _missing_case(v: VariantInfo, path: str):
    raise LocalProtocolError(f"{path}: set '{v.key.split('.')[-1]}' first; its value chooses the layout "
                             f"(known: {', '.join(str(k) for k in v.cases)})")
