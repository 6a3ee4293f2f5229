"""The controller's variable table (spec §4): typed variables addressed by name, and by
member offset/length for 0x02/0x03.

The table is read from a JSON file the user can replace::

    {"variables": [
        {"name": "QR_ID",   "type": "U32",    "value": 1},
        {"name": "IsCarry", "type": "U8",     "value": 0},
        {"name": "Speeds",  "type": "FLOAT[4]", "value": [0.5, 1.0, 0, 0]},
        {"name": "Pose",    "type": "struct", "fields": [{"name": "x", "type": "DOUBLE"}, …]}
    ]}

Types: U8 S8 U16 S16 U32 S32 U64 S64 FLOAT DOUBLE BOOL, an array ``T[n]``, ``STRING[n]``
(ASCII, zero-padded) and ``struct`` with `fields`. A variable is kept as its little-endian
byte image; reads and writes by offset work on that image.
"""

from __future__ import annotations

import json
import re
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kctool.errors import InputFileError
from kctool.resources import resource_path

_SCALARS = {
    "U8": "B", "S8": "b", "BOOL": "?", "U16": "H", "S16": "h", "U32": "I", "S32": "i",
    "U64": "Q", "S64": "q", "FLOAT": "f", "DOUBLE": "d",
}
_ARRAY = re.compile(r"^([A-Z0-9]+)\[(\d+)\]$")
NAME_SIZE = 16


def default_variables_path() -> Path:
    return resource_path("sim", "variables.json")


class UnknownVariable(KeyError):
    """No variable of that name (answered with exec code 0x01)."""


@dataclass
class Variable:
    name: str
    type: str
    data: bytearray

    @property
    def size(self) -> int:
        return len(self.data)

    def value(self) -> Any:
        """The decoded value (scalars and arrays; structs give a dict)."""
        return _unpack(self.type, bytes(self.data), self._fields)

    _fields: list | None = None


def _size_of(typ: str, fields: list | None) -> int:
    t = typ.upper()
    if t in _SCALARS:
        return struct.calcsize("<" + _SCALARS[t])
    m = _ARRAY.match(t)
    if m:
        inner, n = m.group(1), int(m.group(2))
        return n if inner == "STRING" else _size_of(inner, None) * n
    if t == "STRUCT":
        return sum(_size_of(f["type"], f.get("fields")) for f in fields or [])
    raise ValueError(f"unknown variable type {typ!r}")


def _pack(typ: str, value: Any, fields: list | None) -> bytes:
    t = typ.upper()
    if t in _SCALARS:
        return struct.pack("<" + _SCALARS[t], value if value is not None else 0)
    m = _ARRAY.match(t)
    if m:
        inner, n = m.group(1), int(m.group(2))
        if inner == "STRING":
            raw = (value or "").encode("ascii")
            return raw[:n].ljust(n, b"\0")
        values = list(value or [])
        values += [0] * (n - len(values))
        return b"".join(_pack(inner, v, None) for v in values[:n])
    if t == "STRUCT":
        value = value or {}
        return b"".join(_pack(f["type"], value.get(f["name"]), f.get("fields")) for f in fields or [])
    raise ValueError(f"unknown variable type {typ!r}")


def _unpack(typ: str, data: bytes, fields: list | None) -> Any:
    t = typ.upper()
    if t in _SCALARS:
        return struct.unpack("<" + _SCALARS[t], data)[0]
    m = _ARRAY.match(t)
    if m:
        inner, n = m.group(1), int(m.group(2))
        if inner == "STRING":
            return data.split(b"\0", 1)[0].decode("ascii", "replace")
        w = _size_of(inner, None)
        return [_unpack(inner, data[i * w:(i + 1) * w], None) for i in range(n)]
    out, pos = {}, 0
    for f in fields or []:
        w = _size_of(f["type"], f.get("fields"))
        out[f["name"]] = _unpack(f["type"], data[pos:pos + w], f.get("fields"))
        pos += w
    return out


class VariableTable:
    """Variables by name (names are compared as sent: ASCII, at most 16 bytes)."""

    def __init__(self, variables: list[Variable] | None = None) -> None:
        self._vars: dict[str, Variable] = {v.name: v for v in variables or []}

    @classmethod
    def from_json(cls, text: str, *, path: str | None = None) -> VariableTable:
        """Parse a variables file; raises InputFileError naming the file and entry."""
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputFileError(f"not JSON: {exc.msg}", path=path, line=exc.lineno) from None
        entries = doc.get("variables") if isinstance(doc, dict) else doc
        if not isinstance(entries, list):
            raise InputFileError('expected {"variables": [ … ]}', path=path)
        out = []
        for i, e in enumerate(entries):
            where = f"variables[{i}]"
            if not isinstance(e, dict) or not isinstance(e.get("name"), str) or "type" not in e:
                raise InputFileError(f"{where}: needs a 'name' and a 'type'", path=path)
            name = e["name"]
            if not name.isascii() or len(name.encode()) > NAME_SIZE:
                raise InputFileError(f"{where}: name {name!r} must be ASCII, at most 16 bytes", path=path)
            try:
                data = bytearray(_pack(e["type"], e.get("value"), e.get("fields")))
            except (ValueError, TypeError, struct.error, KeyError, UnicodeEncodeError) as exc:
                raise InputFileError(f"{where} ({name}): {exc}", path=path) from None
            var = Variable(name, e["type"], data)
            var._fields = e.get("fields")
            out.append(var)
        return cls(out)

    @classmethod
    def load(cls, path: str | Path | None = None) -> VariableTable:
        p = Path(path) if path else default_variables_path()
        try:
            text = p.read_text(encoding="utf-8")
        except OSError as exc:
            raise InputFileError(f"cannot read: {exc.strerror}", path=str(p)) from None
        return cls.from_json(text, path=str(p))

    def __contains__(self, name: str) -> bool:
        return name in self._vars

    def __iter__(self):
        return iter(self._vars.values())

    def get(self, name: str) -> Variable:
        try:
            return self._vars[name]
        except KeyError:
            raise UnknownVariable(name) from None

    def read(self, name: str) -> bytes:
        return bytes(self.get(name).data)

    def write(self, name: str, value: bytes) -> None:
        """Write from the start of the variable; shorter values leave the rest zero
        (the 0x00 value area is zero-padded), longer ones are cut to the variable's size."""
        var = self.get(name)
        var.data[:] = value[:var.size].ljust(var.size, b"\0")

    def read_member(self, name: str, offset: int, length: int) -> bytes:
        """`length` bytes at `offset`; bytes beyond the variable read as zero."""
        data = self.get(name).data
        return bytes(data[offset:offset + length]).ljust(length, b"\0")

    def write_member(self, name: str, offset: int, length: int, value: int) -> None:
        var = self.get(name)
        if offset + length > var.size:
            raise ValueError(f"{name}: member {offset}+{length} lies beyond its {var.size} byte(s)")
        var.data[offset:offset + length] = (value & ((1 << (8 * length)) - 1)).to_bytes(length, "little")

    def set_value(self, name: str, value: Any) -> None:
        """Set from a Python value (runtime control, tests)."""
        var = self.get(name)
        var.data[:] = _pack(var.type, value, var._fields)
