"""Field paths of decoded bodies, resolved against the registry: what can be plotted.

A series is named by its command and the field path the registry gives it
(``0x17`` + ``battery``, ``0xAF`` + ``location.x``, ``0xF5`` + ``segments[3].speed``); the reply
panel's span paths are the same with a ``body.`` prefix. `field_of` finds the declaration (label,
unit, enum choices), `read` takes the value out of a decoded body, `plottable_paths` lists every
numeric leaf of a layout (tables by their first element).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol import REGISTRY, REPLY, Command
from kctool.protocol.fieldpath import parse_path
from kctool.protocol.meta import FieldMeta
from kctool.protocol.schema import FieldInfo, StructInfo, VariantInfo, schema_of

BODY_PREFIX = "body."
_NUMERIC = ("number", "count", "size")


def strip_body(path: str) -> str:
    """``body.location.x`` → ``location.x`` (span paths carry the area's prefix)."""
    return path[len(BODY_PREFIX):] if path.startswith(BODY_PREFIX) else path


@dataclass(frozen=True)
class FieldRef:
    """A plottable field: the command that carries it, its path and its declaration."""

    command: Command
    path: str
    meta: FieldMeta

    @property
    def key(self) -> str:
        """``0x17:battery``: one series per key."""
        return f"{self.command.hex}:{self.path}"

    @property
    def is_enum(self) -> bool:
        return bool(self.meta.choices)

    def label(self, lang: str = "en") -> str:
        text = self.meta.label(lang) or self.path
        return f"{self.command.hex} {text}" + (f" [{self._index()}]" if "[" in self.path else "")

    def _index(self) -> str:
        return self.path[self.path.index("["):].split(".")[0] if "[" in self.path else ""

    def unit(self) -> str:
        return self.meta.unit or ""


def _cases(info: StructInfo | VariantInfo | None) -> list[StructInfo]:
    if isinstance(info, StructInfo):
        return [info]
    if isinstance(info, VariantInfo):
        return list(info.cases.values())
    return []


def _find(structs: list[StructInfo], parts: list[str | int]) -> FieldInfo | None:
    if not parts or not isinstance(parts[0], str):
        return None
    name, rest = parts[0], parts[1:]
    for st in structs:
        f = st.field(name)
        if f is None:
            continue
        if f.shape == "table":
            if not rest or not isinstance(rest[0], int):
                return f if not rest else None
            if f.capacity is not None and rest[0] >= f.capacity:
                return None
            if len(rest) == 1:
                return f if f.element is None else None
            found = _find(_cases(f.element), rest[1:])
        elif f.shape == "list":
            found = f if len(rest) == 1 and isinstance(rest[0], int) else (f if not rest else None)
        elif f.shape == "struct":
            found = _find([f.struct], rest) if rest else f
        elif f.shape == "variant":
            found = _find(_cases(f.variant), rest) if rest else f
        elif f.shape == "bits":
            bf = next((b for b in f.bits if len(rest) == 1 and b.name == rest[0]), None)
            found = FieldInfo(bf.name, bf.meta, "number", "bits", code="B") if bf is not None else None
        else:
            found = f if not rest else None
        if found is not None:
            return found
    return None


def field_of(command: Command | int | str, path: str) -> FieldRef:
    """The numeric field at `path` of `command`'s reply; LocalProtocolError names what is wrong."""
    cmd = command if isinstance(command, Command) else REGISTRY.lookup(command)
    path = strip_body(path)
    layout = cmd.layout(REPLY)
    if layout is None:
        raise LocalProtocolError(f"{cmd.hex} {cmd.en}: its reply carries no fields to plot")
    parts = parse_path(path)
    f = _find([schema_of(layout)], parts)
    if f is None:
        raise LocalProtocolError(f"{cmd.hex} {cmd.en}: no field {path!r} in its reply")
    if f.shape not in _NUMERIC and not (f.shape == "list" and isinstance(parts[-1], int)):
        raise LocalProtocolError(f"{cmd.hex} {cmd.en}: {path!r} is a {f.shape}, not a number")
    return FieldRef(cmd, path, f.meta)


def plottable(command: Command | int | str, path: str) -> FieldRef | None:
    try:
        return field_of(command, path)
    except LocalProtocolError:
        return None


def read(body: Any, parts: list[str | int]) -> float | None:
    """The number at `parts` (from `parse_path`) in a decoded body, else None."""
    obj = body
    for p in parts:
        try:
            obj = obj[p]
        except (KeyError, IndexError, TypeError):
            return None
    if isinstance(obj, bool):
        return float(obj)
    if isinstance(obj, (int, float)):
        return float(obj)
    return None


def plottable_paths(command: Command | int | str) -> Iterator[FieldRef]:
    """Every numeric leaf of `command`'s reply (tables and lists by their first element)."""
    cmd = command if isinstance(command, Command) else REGISTRY.lookup(command)
    layout = cmd.layout(REPLY)
    if layout is None:
        return
    yield from _walk(cmd, schema_of(layout), "")


def _walk(cmd: Command, st: StructInfo, prefix: str) -> Iterator[FieldRef]:
    for f in st.fields:
        path = prefix + f.name
        if f.shape == "number":
            yield FieldRef(cmd, path, f.meta)
        elif f.shape == "list":
            yield FieldRef(cmd, path + "[0]", f.meta)
        elif f.shape == "bits":
            for b in f.bits:
                yield FieldRef(cmd, f"{path}.{b.name}", b.meta)
        elif f.shape == "struct":
            yield from _walk(cmd, f.struct, path + ".")
        elif f.shape == "table":
            for case in _cases(f.element):
                yield from _walk(cmd, case, path + "[0].")
