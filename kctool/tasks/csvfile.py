"""Segments to and from CSV, for long QR tasks prepared in a spreadsheet.

Columns come from the segment layout's field view (`protocol.schema`), never typed here:

* one column per field, named by the codec's field name (``end_tag_id``, ``dx`` …);
* a bit field gives one column per bit, ``adjust.no_adjust_angle``;
* the action table of 0xF6/0xF7 segments is one column ``actions`` holding JSON
  (``[{"turntable": 2, "blocking": 1, "action": {"action_type": 18, "params": {"height": 0.5}}}]``).

``header="zh"`` writes the Chinese labels of the spec instead (任务段终点二维码标签ID …). On import
either style is recognised, column by column, with an optional unit suffix ("dx (mm)",
"旋转速度（0.02 rad/s）"). Cells: integers (also 0x… hex); a coded field also takes its label in
either language ("顺时针", "clockwise"); an empty cell takes the field's default.

Import reads UTF-8 (with or without BOM) and falls back to GB18030, which is what Excel on a
Chinese Windows saves. Every bad cell, unknown column or ragged row is reported with its file
line and column in one `TaskFileError`; nothing is dropped silently. Export writes UTF-8 with a
BOM so that Excel shows the Chinese labels.
"""

from __future__ import annotations

import csv
import io
import json
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import construct as cs

from kctool.fileio import atomic_write_text
from kctool.protocol.jsonify import plain
from kctool.protocol.schema import FieldInfo, schema_of
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.tasks.errors import FileProblem, TaskFileError
from kctool.tasks.kinds import TaskKind, default_record, resolve_kind, spec_of
from kctool.tasks.records import record_problems

MAX_PROBLEMS = 50


@dataclass(frozen=True)
class Column:
    name: str  # field name, or "field.bit"
    zh: str
    field: FieldInfo
    bit: Any = None  # the bit's declaration, for bit columns

    @property
    def meta(self):
        return self.bit.meta if self.bit is not None else self.field.meta

    def header(self, style: str) -> str:
        """`style` "zh": the spec's Chinese field name (the vendor tool's column headers, a file
        format choice, whatever the UI language is); else the codec's field name."""
        return self.zh if style == "zh" else self.name


def columns(layout: cs.Struct) -> list[Column]:
    out: list[Column] = []
    for f in schema_of(layout).settable_fields:
        if f.shape == "bits":
            out.extend(Column(f"{f.name}.{b.name}", b.meta.zh, f, b) for b in f.bits)
        elif f.shape in ("number", "table"):
            out.append(Column(f.name, f.meta.zh, f))
    return out


def _t(source: str, **args: Any) -> Text:
    return Text("kctool.tasks", source, **args)


def _layout(kind: TaskKind | int | str, tags: bool) -> cs.Struct:
    spec = spec_of(kind)
    if tags:
        if spec.tag_layout is None:
            raise TaskFileError([FileProblem(None, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "{kind} has no tag list"), kind=spec.kind.hex))])
        return spec.tag_layout
    return spec.segment_layout


# -- export -----------------------------------------------------------------------------------


def format_segments_csv(kind: TaskKind | int | str, segments: Iterable[Mapping[str, Any]], *,
                        header: str = "names", tags: bool = False) -> str:
    """CSV text of `segments` (a SegmentList or dicts); `header` "names" or "zh"."""
    if header not in ("names", "zh"):
        raise ValueError("header is 'names' or 'zh'")
    cols = columns(_layout(kind, tags))
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([c.header(header) for c in cols])
    defaults = default_record(_layout(kind, tags))
    for given in segments:
        seg = {**defaults, **given}
        row = []
        for c in cols:
            if c.bit is not None:
                row.append(_cell(seg.get(c.field.name, {}).get(c.bit.name, 0)))
            elif c.field.shape == "table":
                v = seg.get(c.name) or []
                row.append(json.dumps(_plain(v), ensure_ascii=False, separators=(",", ":")) if v else "")
            else:
                row.append(_cell(seg.get(c.name, "")))
        w.writerow(row)
    return buf.getvalue()


def write_segments_csv(kind, segments, path: str | Path, *, header: str = "names", tags: bool = False) -> None:
    """Atomically (`kctool.fileio`): a crash leaves the old file or the new one."""
    atomic_write_text(path, format_segments_csv(kind, segments, header=header, tags=tags), encoding="utf-8-sig",
                      newline="")


def _cell(v: Any) -> str:
    if isinstance(v, float) and v.is_integer():
        return repr(v)
    return str(v)


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


# -- import -----------------------------------------------------------------------------------


def read_segments_csv(kind: TaskKind | int | str, path: str | Path, *, tags: bool = False) -> list[dict[str, Any]]:
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as e:
        raise TaskFileError([FileProblem(None, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "cannot read the file: {why}"), why=str(e)))], path=str(p)) from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        try:
            text = data.decode("gb18030")
        except UnicodeDecodeError:
            raise TaskFileError([FileProblem(None, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "the file is neither UTF-8 nor GB18030 text")))],
                                path=str(p)) from None
    return parse_segments_csv(kind, text, tags=tags, path=str(p))


_UNIT = re.compile(r"\s*[(（][^()（）]*[)）]\s*$")


def _norm(h: str) -> str:
    return _UNIT.sub("", h.strip().lstrip("\ufeff")).strip().lower()


def parse_segments_csv(kind: TaskKind | int | str, text: str, *, tags: bool = False,
                       path: str | None = None) -> list[dict[str, Any]]:
    """Segments (plain dicts, each checked with the codec) from CSV text."""
    kind = resolve_kind(kind)
    layout = _layout(kind, tags)
    cols = columns(layout)
    problems: list[FileProblem] = []

    def fail() -> TaskFileError:
        return TaskFileError(problems[:MAX_PROBLEMS], path=path)

    header_line, header, rows = _read_rows(text, problems)
    if problems:
        raise fail()
    mapping = _map_header(header, header_line, cols, problems)
    if problems:
        raise fail()
    out: list[dict[str, Any]] = []
    for start, row in rows:
        rec = _read_record(layout, header, mapping, start, row, problems)
        if rec is not None:
            out.append(rec)
        if len(problems) >= MAX_PROBLEMS:
            break
    if problems:
        raise fail()
    return out


def _read_rows(text: str, problems: list[FileProblem]) -> tuple[int, list[str], list[tuple[int, list[str]]]]:
    """(header line, header cells, [(line, cells)]) of the non-blank rows; problems appended."""
    reader = csv.reader(io.StringIO(text.lstrip("\ufeff")), strict=True)
    line, header_line = 0, 0
    header: list[str] | None = None
    rows: list[tuple[int, list[str]]] = []
    try:
        for row in reader:
            start, line = line + 1, reader.line_num
            if not any(cell.strip() for cell in row):
                continue
            if header is None:
                header, header_line = row, start
            else:
                rows.append((start, row))
    except csv.Error as e:
        problems.append(FileProblem(reader.line_num, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "not valid CSV: {why}"), why=str(e))))
        return 0, [], []
    if header is None:
        problems.append(FileProblem(None, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "the file is empty; the first row must name the columns"))))
        return 0, [], []
    return header_line, header, rows


def _map_header(header: list[str], header_line: int, cols: list[Column],
                problems: list[FileProblem]) -> list[Column | None]:
    """The column each header cell names (English name or the spec's Chinese), None for none."""
    by_header: dict[str, Column] = {}
    for c in cols:
        by_header[_norm(c.name)] = c
        by_header.setdefault(_norm(c.zh), c)
    mapping: list[Column | None] = []
    seen: dict[str, str] = {}
    for h in header:
        c = by_header.get(_norm(h))
        if c is None:
            if h.strip():
                problems.append(FileProblem(header_line, h, _t(QT_TRANSLATE_NOOP("kctool.tasks", "unknown column; known: {names}"),
                                                               names=", ".join(x.name for x in cols))))
            mapping.append(None)
            continue
        if c.name in seen:
            problems.append(FileProblem(header_line, h, _t(QT_TRANSLATE_NOOP("kctool.tasks", "names the same field as column {other!r}"),
                                                           other=seen[c.name])))
        seen[c.name] = h
        mapping.append(c)
    return mapping


def _read_record(layout, header: list[str], mapping: list[Column | None], start: int, row: list[str],
                 problems: list[FileProblem]) -> dict[str, Any] | None:
    """One row as a record over the defaults, every cell and the codec's verdict checked."""
    if len(row) > len(header):
        extra = [c for c in row[len(header):] if c.strip()]
        if extra:
            problems.append(FileProblem(start, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "{cells} cells but the header has {columns} columns (extra: {extra})"),
                                                        cells=len(row), columns=len(header),
                                                        extra=", ".join(map(repr, extra[:3])))))
            return None
    rec = default_record(layout)
    where: dict[str, str] = {}
    for h, c, cell in zip(header, mapping, row):
        if c is None:
            if cell.strip():  # a cell under an unnamed column
                problems.append(FileProblem(start, f"column {header.index(h) + 1}",
                                            _t(QT_TRANSLATE_NOOP("kctool.tasks", "value {cell!r} under a column with no name"), cell=cell)))
            continue
        where[c.name] = h
        where.setdefault(c.field.name, h)  # a bit field's errors name the field, not the bit
        try:
            value = _parse_cell(c, cell)
        except ValueError as e:
            problems.append(FileProblem(start, h, text_of(e)))
            continue
        if value is _DEFAULT:
            continue
        if c.bit is not None:
            rec[c.field.name][c.bit.name] = value
        else:
            rec[c.name] = value
    for e in record_problems(layout, rec):
        problems.append(FileProblem(start, _column_for(e.field, where), text_of(e)))
    return rec


_DEFAULT = object()


def _parse_cell(c: Column, cell: str) -> Any:
    text = cell.strip()
    if text == "":
        return _DEFAULT
    if c.field.shape == "table":
        try:
            v = json.loads(text)
        except json.JSONDecodeError as e:
            raise ValueError(f"{text[:40]!r} is not JSON ({e.msg}); write a list such as "
                             '[{"turntable": 2, "action": {"action_type": 18}}]') from None
        if not isinstance(v, list):
            raise ValueError("must be a JSON list of actions")
        return v
    meta = c.meta
    low = text.lower()
    for ch in meta.choices:
        if low in (ch.zh.lower(), ch.en.lower()):
            return ch.code
    if c.bit is None and c.field.is_float:
        try:
            return float(text)
        except ValueError:
            raise ValueError(f"{text!r} is not a number") from None
    try:
        return int(text, 0) if low.startswith(("0x", "-0x")) else int(text)
    except ValueError:
        pass
    try:
        f = float(text)
    except ValueError:
        f = None
    if f is not None and f.is_integer():
        return int(f)
    if f is not None:
        raise ValueError(f"{text!r} is not a whole number" + (f" ({meta.unit})" if meta.unit else ""))
    if meta.choices:
        raise ValueError(f"{text!r} is not one of: " + ", ".join(f"{ch.code} {ch.zh}/{ch.en}" for ch in meta.choices))
    raise ValueError(f"{text!r} is not a number")


def _column_for(field: str | None, where: dict[str, str]) -> str | None:
    if not field:
        return None
    if field in where:
        return where[field]
    top = re.split(r"[.\[]", field, maxsplit=1)[0]
    return where.get(top, field)
