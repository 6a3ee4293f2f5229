"""The controller's variable table (spec §4): typed variables addressed by name, and by
member offset/length for 0x02/0x03.

The table is read from a file the user can replace (`kctool sim --variables FILE`), JSON::

    {"variables": [
        {"name": "QR_ID",          "type": "U32",    "value": 1},
        {"name": "Screen.ForkUp",  "type": "U8",     "size": 4, "value": 0},
        {"name": "Speeds",         "type": "FLOAT[4]", "value": [0.5, 1.0, 0, 0]},
        {"name": "Pose",           "type": "struct", "fields": [{"name": "x", "type": "DOUBLE"}, …]}
    ]}

or CSV with a header row ``name,type,size,value`` (`size` and `value` may be left empty)::

    name,type,size,value
    Screen.ForkUp,U8,4,0
    B2GW,U32,,1

Types: U8 S8 U16 S16 U32 S32 U64 S64 FLOAT DOUBLE BOOL, an array ``T[n]``, ``STRING[n]``
(ASCII, zero-padded; ``STRING`` with a `size` is ``STRING[size]``) and ``struct`` with `fields`
(JSON only). `size` (bytes, optional) pads the variable beyond its type, as field controllers
declare e.g. a one-byte flag in a 4-byte slot; it may not be smaller than the type. A value left
out is the type's zero. Names are ASCII, at most 16 bytes, each once. A variable is kept as its
little-endian byte image; reads and writes by offset work on that image.
"""

from __future__ import annotations

import csv
import io
import json
import re
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kctool.errors import InputFileError
from kctool.fileio import loads_json
from kctool.protocol import types as T
from kctool.protocol.commands import variables as V
from kctool.resources import resource_path

_SCALARS = {
    "U8": "B", "S8": "b", "BOOL": "?", "U16": "H", "S16": "h", "U32": "I", "S32": "i",
    "U64": "Q", "S64": "q", "FLOAT": "f", "DOUBLE": "d",
}
_ARRAY = re.compile(r"^([A-Z0-9]+)\[(\d+)\]$")


def _field_size(layout, name: str) -> int:
    return next(f.subcon.size for f in T.fields_of(layout) if f.name == name)


#: a variable name's field (U8[16]) and the 0x00/0x01 value area (U8[256]), from the registry
NAME_SIZE = _field_size(V.WriteVariableRequest, "name")
MAX_VALUE = _field_size(V.WriteVariableRequest, "value")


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
        """The decoded value (scalars and arrays; structs give a dict); padding beyond the
        type's own size is not part of it."""
        return _unpack(self.type, bytes(self.data[:_size_of(self.type, self._fields)]), self._fields)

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


def _csv_value(typ: str, text: str) -> Any:
    """A CSV cell as the value for `typ`: numbers, JSON lists for arrays, text for STRING."""
    if text == "":
        return None
    t = typ.strip().upper()
    if t.startswith("STRING"):
        return text
    try:
        return json.loads(text.lower() if text.lower() in ("true", "false") else text)
    except (ValueError, RecursionError):  # not JSON, a number of thousands of digits, nested 100k deep
        return text  # _make names the type it does not fit


def _make(where: str, name: str, typ: str, size: Any, value: Any, fields: list | None,
          path: str | None) -> Variable:
    if not name or not name.isascii() or len(name.encode()) > NAME_SIZE or "\0" in name:
        raise InputFileError(f"{where}: name {name!r} must be ASCII, 1 to {NAME_SIZE} bytes", path=path)
    t = typ.strip().upper()
    if t == "STRING" and isinstance(size, int):
        typ = t = f"STRING[{size}]"
    try:
        natural = _size_of(t, fields)
        if isinstance(value, bool) and t not in ("BOOL",) and t in _SCALARS:
            value = int(value)
        data = bytearray(_pack(t, value, fields))
    except (ValueError, TypeError, struct.error, KeyError, UnicodeEncodeError, AttributeError) as exc:
        raise InputFileError(f"{where} ({name}): {exc}", path=path) from None
    if size is not None:
        if isinstance(size, bool) or not isinstance(size, int) or not natural <= size <= MAX_VALUE:
            raise InputFileError(f"{where} ({name}): size {size!r} must be a whole number from the type's "
                                 f"{natural} byte(s) to {MAX_VALUE}", path=path)
        data = data.ljust(size, b"\0")
    var = Variable(name, t if t != "STRUCT" else "struct", data)
    var._fields = fields
    return var


def _unique(variables: list[Variable], path: str | None) -> list[Variable]:
    seen: set[str] = set()
    for v in variables:
        if v.name in seen:
            raise InputFileError(f"variable {v.name!r} is declared twice", path=path)
        seen.add(v.name)
    return variables


class VariableTable:
    """Variables by name (names are compared as sent: ASCII, at most 16 bytes)."""

    def __init__(self, variables: list[Variable] | None = None) -> None:
        self._vars: dict[str, Variable] = {v.name: v for v in variables or []}

    @classmethod
    def from_json(cls, text: str, *, path: str | None = None) -> VariableTable:
        """Parse a JSON variables file; raises InputFileError naming the file, line and entry."""
        doc = loads_json(text, path=path)  # InputFileError only, whatever the text (syntax, depth)
        entries = doc.get("variables") if isinstance(doc, dict) else doc
        if not isinstance(entries, list):
            raise InputFileError('expected {"variables": [ … ]}', path=path)
        out = []
        for i, e in enumerate(entries):
            where = f"variables[{i}]"
            if not isinstance(e, dict) or not isinstance(e.get("name"), str) or not isinstance(e.get("type"), str):
                raise InputFileError(f"{where}: needs a 'name' and a 'type' (text)", path=path)
            out.append(_make(where, e["name"], e["type"], e.get("size"), e.get("value"), e.get("fields"), path))
        return cls(_unique(out, path))

    @classmethod
    def from_csv(cls, text: str, *, path: str | None = None) -> VariableTable:
        """Parse a CSV variables file (header ``name,type,size,value``); errors name the line."""
        reader = csv.reader(io.StringIO(text.lstrip("\ufeff")))
        lines: list[tuple[int, list[str]]] = []  # (the file line a row starts on, its cells)
        start = 1
        try:
            for r in reader:
                if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#"):
                    lines.append((start, r))
                start = reader.line_num + 1
        except csv.Error as exc:  # a cell past the csv module's limit, a NUL byte …
            raise InputFileError(f"not a CSV table: {exc}", path=path, line=reader.line_num or 1) from None
        if not lines:
            raise InputFileError("empty: expected a header row name,type,size,value", path=path)
        head_line, head = lines[0]
        cols = [c.strip().lower() for c in head]
        if "name" not in cols or "type" not in cols:
            raise InputFileError(f"the header row needs 'name' and 'type' columns, got {head}", path=path,
                                 line=head_line)
        out = []
        for line, row in lines[1:]:
            cell = dict(zip(cols, (c.strip() for c in row)))
            if len(row) > len(cols):
                raise InputFileError(f"{len(row)} cells, the header has {len(cols)}", path=path, line=line)
            size = cell.get("size") or None
            if size is not None:
                try:
                    size = int(size, 0)
                except ValueError:
                    raise InputFileError(f"size {size!r} is not a whole number", path=path, line=line) from None
            typ = cell.get("type", "")
            value = _csv_value(typ, cell.get("value", ""))
            try:
                out.append(_make("variable", cell.get("name", ""), typ, size, value, None, None))
            except InputFileError as exc:
                raise InputFileError(str(exc), path=path, line=line) from None
        return cls(_unique(out, path))

    @classmethod
    def load(cls, path: str | Path | None = None) -> VariableTable:
        """Read a variables file: CSV by its .csv suffix, JSON otherwise."""
        p = Path(path) if path else default_variables_path()
        try:
            text = p.read_text(encoding="utf-8-sig")
        except UnicodeDecodeError as exc:
            raise InputFileError(f"not UTF-8 text ({exc.reason} at byte {exc.start})", path=str(p)) from None
        except OSError as exc:
            raise InputFileError(f"cannot read: {exc.strerror}", path=str(p)) from None
        if p.suffix.lower() == ".csv":
            return cls.from_csv(text, path=str(p))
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
        """Set from a Python value (runtime control, tests); a declared padding stays zero."""
        var = self.get(name)
        var.data[:] = _pack(var.type, value, var._fields).ljust(var.size, b"\0")
