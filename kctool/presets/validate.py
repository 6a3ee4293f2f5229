"""A preset's stored body against today's registry: what still fits, and what had to go.

Presets outlive protocol edits: a field is renamed, a range tightened, a command withdrawn.
`resolve(preset)` keeps every value that still fits the command's declaration and lists the
others as `Dropped` (path + reason) instead of failing the whole preset. The check walks the
schema (`kctool.protocol.schema`) field by field, then asks the codec itself to encode the
result, so a preset that loads is a preset that sends.

JSON shapes (`body_to_json` / `body_from_json`): values as the codec takes them, except bytes,
which are hex strings ("01 02 ff") so the files stay readable and diff cleanly.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from kctool.errors import LocalProtocolError
from kctool.protocol import REGISTRY, encode_request
from kctool.protocol.fieldpath import parse_path
from kctool.protocol.jsonify import plain
from kctool.protocol.layouts import check_field_value
from kctool.protocol.registry import Command
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, pick_case, schema_of

if TYPE_CHECKING:
    from kctool.presets.store import Preset


@dataclass(frozen=True)
class Dropped:
    """A stored value left out on load; the form uses the field's default instead."""

    path: str  # "segments[2].speed", or "command" when the command itself is gone
    reason: str

    def __str__(self) -> str:
        return f"{self.path}: {self.reason}"


@dataclass
class Resolved:
    command: Command | None  # None: the preset names a command the registry no longer has
    body: dict[str, Any]
    dropped: list[Dropped] = field(default_factory=list)


_SKIP = object()


def _join(prefix: str, name: str) -> str:
    return f"{prefix}.{name}" if prefix else name


# ---------------------------------------------------------------------------------------------
# Out: codec values → JSON values


def body_to_json(info: StructInfo | None, body: dict) -> dict:
    """Codec values to JSON-ready values: bytes become hex text; everything else is already plain."""
    return _plain(body)


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


# ---------------------------------------------------------------------------------------------
# In: JSON values → codec values, checked field by field


def body_from_json(info: StructInfo, data: Any) -> tuple[dict, list[Dropped]]:
    dropped: list[Dropped] = []
    body = _struct(info, data, "", None, dropped)
    return body, dropped


def _struct(info: StructInfo, data: Any, path: str, parent: tuple | None, dropped: list[Dropped]) -> dict:
    out: dict[str, Any] = {}
    if not isinstance(data, dict):
        dropped.append(Dropped(path or "body", f"expected an object of fields, found {type(data).__name__}"))
        return out
    scope = (out, parent)
    for f in info.fields:  # declaration order: variant keys come before their variants
        if f.name not in data or not f.settable:
            continue
        v = _field(f, data[f.name], _join(path, f.name), scope, dropped)
        if v is not _SKIP:
            out[f.name] = v
    for k in data:
        f = info.field(k)
        if f is None:
            dropped.append(Dropped(_join(path, k), f"no field '{k}' in {info.title} any more"))
        elif not f.settable:
            dropped.append(Dropped(_join(path, k), f"a {f.shape} field, derived when encoding; ignored"))
    return out


def _number(f: FieldInfo, v: Any, path: str, dropped: list[Dropped]) -> Any:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or (isinstance(v, float) and not f.is_float):
        dropped.append(Dropped(path, f"{v!r} is not {'a number' if f.is_float else 'an integer'}"))
        return _SKIP
    try:
        check_field_value(path, f.code or "B", f.meta, v)
    except LocalProtocolError as exc:
        dropped.append(Dropped(path, _reason(exc, path)))
        return _SKIP
    return float(v) if f.is_float else v


def _reason(exc: Exception, path: str) -> str:
    text = str(exc)
    return text[len(path) + 2:] if text.startswith(path + ": ") else text


def _hex(v: Any, path: str, size: int | None, dropped: list[Dropped]) -> Any:
    if not isinstance(v, str):
        dropped.append(Dropped(path, f"expected hex text, found {v!r}"))
        return _SKIP
    try:
        data = bytes.fromhex(v.replace(":", " "))
    except ValueError:
        dropped.append(Dropped(path, f"{v!r} is not hex bytes"))
        return _SKIP
    if size is not None and len(data) > size:
        dropped.append(Dropped(path, f"{len(data)} bytes do not fit {size}"))
        return _SKIP
    return data


def _field(f: FieldInfo, v: Any, path: str, scope: tuple, dropped: list[Dropped]) -> Any:
    shape = f.shape
    if shape == "number":
        return _number(f, v, path, dropped)
    if shape == "text":
        if not isinstance(v, str):
            dropped.append(Dropped(path, f"expected text, found {v!r}"))
            return _SKIP
        if not v.isascii() or (f.size is not None and len(v) > f.size):
            dropped.append(Dropped(path, f"{v!r} is not ASCII of at most {f.size} characters"))
            return _SKIP
        return v
    if shape == "bytes":
        return _hex(v, path, f.size, dropped)
    if shape == "bits":
        if not isinstance(v, dict):
            dropped.append(Dropped(path, f"expected bit fields, found {v!r}"))
            return _SKIP
        out = {}
        for b in f.bits:
            if b.name not in v:
                continue
            x = v[b.name]
            ok = isinstance(x, int) and not isinstance(x, bool) and 0 <= x < (1 << b.width)
            if ok and b.meta.choices and not b.meta.open_choices:
                ok = x in b.meta.codes
            if ok:
                out[b.name] = x
            else:
                dropped.append(Dropped(f"{path}.{b.name}", f"{x!r} does not fit {b.width} bit(s)"
                                       + (" or is not one of its codes" if b.meta.choices else "")))
        for k in v:
            if all(b.name != k for b in f.bits):
                dropped.append(Dropped(f"{path}.{k}", "no such bit field any more"))
        return out
    if shape == "list":
        if not isinstance(v, list):
            dropped.append(Dropped(path, f"expected a list, found {v!r}"))
            return _SKIP
        item = FieldInfo(f.name, f.meta, "number", f.wire, code=f.code)
        out = []
        for i, x in enumerate(v):
            y = _number(item, x, f"{path}[{i}]", dropped)
            if y is not _SKIP:
                out.append(y)
        return _cap(f, out, path, dropped)
    if shape == "struct":
        return _struct(f.struct, v, path, scope, dropped)
    if shape == "variant":
        return _variant(f.variant, v, path, scope, dropped)
    if shape == "table":
        if not isinstance(v, list):
            dropped.append(Dropped(path, f"expected a list of rows, found {type(v).__name__}"))
            return _SKIP
        el = f.element
        out = []
        for i, item in enumerate(v):
            p = f"{path}[{i}]"
            if isinstance(el, VariantInfo):
                out.append(_variant(el, item, p, scope, dropped))
            elif isinstance(el, StructInfo):
                out.append(_struct(el, item, p, scope, dropped))
            else:
                out.append(item)
        return _cap(f, out, path, dropped)
    return _SKIP  # reserved/count/size: never stored


def _cap(f: FieldInfo, items: list, path: str, dropped: list[Dropped]) -> list:
    if f.capacity is not None and len(items) > f.capacity:
        dropped.append(Dropped(path, f"{len(items)} entries; only the first {f.capacity} fit"))
        return items[: f.capacity]
    return items


def _variant(v: VariantInfo, data: Any, path: str, scope: tuple, dropped: list[Dropped]) -> Any:
    case = pick_case(v, scope)
    if case is None:  # a key without a declared layout carries raw bytes
        if isinstance(data, dict) and not data:
            return b""
        got = _hex(data, path, None, dropped)
        return b"" if got is _SKIP else got
    return _struct(case, data, path, scope, dropped)


# ---------------------------------------------------------------------------------------------


def find_command(key: str | None, code: int | None) -> tuple[Command | None, list[Dropped]]:
    """The command a preset names: by key first (codes are stable, keys are what people read);
    a key/code disagreement is reported."""
    notes: list[Dropped] = []
    by_key = None
    if key:
        by_key = next((c for c in REGISTRY if c.key == key), None)
    by_code = REGISTRY.get(code) if isinstance(code, int) else None
    cmd = by_key or by_code
    if cmd is None:
        notes.append(Dropped("command", f"no command {key or '?'} (code {code!r}) in the protocol any more"))
    elif by_key is not None and by_code is not None and by_key is not by_code:
        notes.append(Dropped("command", f"key {key} is {by_key.hex} now, not 0x{code:02X}; using {by_key.hex}"))
    elif by_key is None and key:
        notes.append(Dropped("command", f"key {key!r} is now {cmd.key!r}; found by code {cmd.hex}"))
    return cmd, notes


def _delete_path(body: dict, path: str) -> bool:
    try:
        parts = parse_path(path)
    except LocalProtocolError:
        return False
    obj: Any = body
    for p in parts[:-1]:
        try:
            obj = obj[p]
        except (KeyError, IndexError, TypeError):
            return False
    last = parts[-1]
    try:
        if isinstance(obj, list) and isinstance(last, int):
            obj.pop(last)
        else:
            del obj[last]
    except (KeyError, IndexError, TypeError):
        return False
    return True


def check_with_codec(command: Command, body: dict, dropped: list[Dropped], limit: int = 64) -> dict:
    """Encode; drop each field the codec refuses (its `.field`) until it encodes or cannot say."""
    for _ in range(limit):
        try:
            encode_request(command, body)
            return body
        except LocalProtocolError as exc:
            where = exc.field
            if not where or not _delete_path(body, where):
                dropped.append(Dropped(where or "body", str(exc)))
                return body
            dropped.append(Dropped(where, _reason(exc, where)))
    return body


def resolve_json(key: str | None, code: int | None, data: Any) -> Resolved:
    cmd, dropped = find_command(key, code)
    if cmd is None:
        return Resolved(None, {}, dropped)
    if cmd.request is None:
        if data:
            dropped.append(Dropped("body", f"{cmd.hex} takes no request data now; values ignored"))
        return Resolved(cmd, {}, dropped)
    body, more = body_from_json(schema_of(cmd.request), data if data is not None else {})
    dropped.extend(more)
    body = check_with_codec(cmd, body, dropped)
    return Resolved(cmd, body, dropped)


def resolve(preset: "Preset") -> Resolved:
    """The command and codec body a preset stands for today, with what no longer fits. A task
    preset has no single body: it opens in the Tasks dock (kctool.ui.presets.tasks)."""
    if getattr(preset, "task", None) is not None:
        cmd, _ = find_command(preset.command_key, preset.command_code)
        return Resolved(None, {}, [Dropped("task", f"a task preset ({cmd.hex if cmd else '?'}); "
                                                   "it opens in the Tasks dock")])
    return resolve_json(preset.command_key, preset.command_code, preset.body)
