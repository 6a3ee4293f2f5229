"""A task saved as JSON: readable (indented, sorted keys, Chinese kept as is) and versioned.

::

    {
      "format": "kctool-task",
      "version": 1,
      "kind": "0xF5",
      "params": {"angle_limit": 0, "angle_limit_enabled": 0},
      "segments": [{"dx": 1200, "dy": 0, "end_tag_id": 1002, ...}, ...],
      "tagmarks": [...]                       (0xE0 only)
    }

Values are the codec's field names and plain numbers; bytes (raw parameters of an action type
the action set does not declare) are hex text, which the codec reads back. Derived header fields
(offsets, totals, the 0xF7 end tag) are not stored: they are recomputed when the task is split.
Reading checks every segment with the codec and reports all problems at once
(`TaskFileError`); a newer format version is refused rather than half-read.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from kctool.errors import InputFileError, LocalProtocolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.fileio import atomic_write_text, decode_text, loads_json
from kctool.protocol.jsonify import plain
from kctool.tasks.errors import FileProblem, TaskFileError
from kctool.tasks.kinds import resolve_kind, spec_of
from kctool.tasks.records import record_problems
from kctool.tasks.task import Task

FORMAT = "kctool-task"
VERSION = 1
#: version n → function turning a version-n document into version n+1 (none yet)
MIGRATIONS: dict[int, Any] = {}


def task_to_dict(task: Task) -> dict[str, Any]:
    d: dict[str, Any] = {
        "format": FORMAT, "version": VERSION, "kind": task.kind.hex,
        "params": {k: v for k, v in task.params.items() if k in task.spec.params},
        "segments": _plain(task.segments.to_list()),
    }
    if task.tagmarks is not None:
        d["tagmarks"] = _plain(task.tagmarks.to_list())
    return d


def dumps_task(task: Task) -> str:
    return json.dumps(task_to_dict(task), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def save_task(task: Task, path: str | Path) -> None:
    """Atomically (`kctool.fileio`): a crash leaves the old file or the new one."""
    atomic_write_text(path, dumps_task(task))


def loads_task(text: str, *, path: str | None = None) -> Task:
    try:
        doc = loads_json(text)
    except InputFileError as e:  # bad syntax (with its line), too deep, unusable numbers
        raise TaskFileError([FileProblem(e.line, None, str(e))], path=path) from None
    return task_from_dict(doc, path=path)


def _t(source: str, **args: Any) -> Text:
    return Text("kctool.tasks", source, **args)


def _read_text(path: str | Path) -> str:
    """A task or order file's text; a file that cannot be read or decoded is a `TaskFileError`."""
    p = Path(path)
    try:
        return decode_text(p.read_bytes(), path=None)
    except OSError as e:
        raise TaskFileError([FileProblem(None, None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "cannot read the file: {why}"), why=e.strerror or str(e)))],
                            path=str(p)) from None
    except InputFileError as e:
        raise TaskFileError([FileProblem(None, None, str(e))], path=str(p)) from None


def load_task(path: str | Path) -> Task:
    return loads_task(_read_text(path), path=str(Path(path)))


def task_from_dict(doc: Any, *, path: str | None = None) -> Task:
    def fail(msg: Text | str, where: str | None = None) -> TaskFileError:
        return TaskFileError([FileProblem(None, where, msg)], path=path)

    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise fail(_t(QT_TRANSLATE_NOOP("kctool.tasks", "not a kctool task file (expected \"format\": \"{format}\")"), format=FORMAT))
    version = doc.get("version")
    if not isinstance(version, int) or version < 1:
        raise fail(_t(QT_TRANSLATE_NOOP("kctool.tasks", "bad format version {version!r}"), version=version), "version")
    if version > VERSION:
        raise fail(_t(QT_TRANSLATE_NOOP("kctool.tasks", "format version {version} is newer than this kctool reads ({known}); update kctool"),
                      version=version, known=VERSION), "version")
    while version < VERSION:
        doc = MIGRATIONS[version](doc)
        version += 1
    try:
        kind = resolve_kind(doc.get("kind", ""))
    except LocalProtocolError as e:
        raise fail(text_of(e), "kind") from None
    spec = spec_of(kind)
    params = doc.get("params", {})
    segs = doc.get("segments", [])
    tags = doc.get("tagmarks", [])
    problems: list[FileProblem] = []
    if not isinstance(params, dict):
        problems.append(FileProblem(None, "params", _t(QT_TRANSLATE_NOOP("kctool.tasks", "must be an object"))))
        params = {}
    for name in params:
        if name not in spec.params:
            problems.append(FileProblem(None, f"params.{name}",
                                        _t(QT_TRANSLATE_NOOP("kctool.tasks", "{kind} has no task parameter {name!r}; it takes {names}"),
                                           kind=kind.hex, name=name, names=", ".join(spec.params))))
    for key, rows, layout in (("segments", segs, spec.segment_layout), ("tagmarks", tags, spec.tag_layout)):
        if not isinstance(rows, list):
            problems.append(FileProblem(None, key, _t(QT_TRANSLATE_NOOP("kctool.tasks", "must be a list"))))
            continue
        if rows and layout is None:
            problems.append(FileProblem(None, key, _t(QT_TRANSLATE_NOOP("kctool.tasks", "{kind} carries no {key}"), kind=kind.hex, key=key)))
            continue
        for i, row in enumerate(rows):
            for e in record_problems(layout, row):
                problems.append(FileProblem(None, f"{key}[{i}].{e.field}" if e.field else f"{key}[{i}]", text_of(e)))
    if problems:
        raise TaskFileError(problems, path=path)
    try:
        return Task.new(kind, segs, tags, **params)
    except LocalProtocolError as e:  # pragma: no cover - every row was checked above
        raise fail(str(e)) from None


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


# ---------------------------------------------------------------------------------------------
# Dispatch orders (0xAE): one task key with its points, paths and actions, in the same style.
#
#     {"format": "kctool-order", "version": 1, "order_id": 1, "task_key": 1, "navigation_mode": 0,
#      "joins_previous": false, "points": [{"sequence": 0, "point_id": 1, "actions": [...]}, ...],
#      "paths": [{"sequence": 1, "path_id": 7, "posture": 0, ...}, ...]}
#
# Reading checks the body with the codec; every problem names its file line when the text is
# at hand (`loads_order` / `load_order`).

ORDER_FORMAT = "kctool-order"
ORDER_VERSION = 1
ORDER_MIGRATIONS: dict[int, Any] = {}


def order_to_dict(key: Any) -> dict[str, Any]:
    """`key` is an `OrderKey` (kctool.tasks.orders)."""
    return {"format": ORDER_FORMAT, "version": ORDER_VERSION, "order_id": key.order_id,
            "task_key": key.task_key, "navigation_mode": key.navigation_mode,
            "joins_previous": bool(key.joins_previous),
            "points": _plain(key.points), "paths": _plain(key.paths)}


def dumps_order(key: Any) -> str:
    return json.dumps(order_to_dict(key), indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def save_order(key: Any, path: str | Path) -> None:
    """Atomically, as `save_task`."""
    atomic_write_text(path, dumps_order(key))


def loads_order(text: str, *, path: str | None = None):
    try:
        doc = loads_json(text)
    except InputFileError as e:  # bad syntax (with its line), too deep, unusable numbers
        raise TaskFileError([FileProblem(e.line, None, str(e))], path=path) from None
    return order_from_dict(doc, path=path, lines=json_lines(text))


def load_order(path: str | Path):
    return loads_order(_read_text(path), path=str(Path(path)))


def order_from_dict(doc: Any, *, path: str | None = None, lines: dict[str, int] | None = None):
    """An `OrderKey` from its JSON form; `lines` (from `json_lines`) puts file lines on problems."""
    from kctool import protocol as P
    from kctool.tasks.orders import ORDER, OrderKey

    lines = lines or {}

    def problem(where: str | None, msg: Text | str) -> FileProblem:
        return FileProblem(_line_of(lines, where), where, msg)

    if not isinstance(doc, dict) or doc.get("format") != ORDER_FORMAT:
        raise TaskFileError([problem(None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "not a kctool order file (expected \"format\": \"{format}\")"), format=ORDER_FORMAT))],
                            path=path)
    version = doc.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise TaskFileError([problem("version", _t(QT_TRANSLATE_NOOP("kctool.tasks", "bad format version {version!r}"), version=version))], path=path)
    if version > ORDER_VERSION:
        raise TaskFileError([problem("version", _t(QT_TRANSLATE_NOOP("kctool.tasks", "format version {version} is newer than this kctool reads ({known}); update kctool"),
                                                   version=version, known=ORDER_VERSION))], path=path)
    while version < ORDER_VERSION:
        doc = ORDER_MIGRATIONS[version](doc)
        version += 1
    problems: list[FileProblem] = []
    ints: dict[str, int] = {}
    for name, low, default in (("order_id", 1, None), ("task_key", 1, None), ("navigation_mode", 0, 0)):
        v = doc.get(name, default)
        if not isinstance(v, int) or isinstance(v, bool) or v < low:
            problems.append(problem(name if name in doc else None,
                                    _t(QT_TRANSLATE_NOOP("kctool.tasks", "{name} must be a whole number of at least {low}, found {value!r}"),
                                       name=name, low=low, value=v)))
        else:
            ints[name] = v
    rows: dict[str, list] = {}
    for name in ("points", "paths"):
        v = doc.get(name, [])
        if not isinstance(v, list) or not all(isinstance(r, dict) for r in v):
            problems.append(problem(name if name in doc else None, _t(QT_TRANSLATE_NOOP("kctool.tasks", "{name} must be a list of objects"), name=name)))
        else:
            rows[name] = v
    if "points" in rows and not rows["points"]:
        problems.append(problem("points", _t(QT_TRANSLATE_NOOP("kctool.tasks", "an order needs at least one point"))))
    if not problems:
        for i, r in enumerate(rows["points"] + rows["paths"]):
            if not isinstance(r.get("actions", []), list):
                kind, j = ("points", i) if i < len(rows["points"]) else ("paths", i - len(rows["points"]))
                problems.append(problem(f"{kind}[{j}].actions", _t(QT_TRANSLATE_NOOP("kctool.tasks", "actions must be a list"))))
    if not problems:
        body = {**ints, "points": rows["points"], "paths": rows["paths"]}
        try:
            P.encode_body(ORDER, P.REQUEST, body)
        except LocalProtocolError as e:
            problems.append(problem(e.field, text_of(e)))
    if problems:
        raise TaskFileError(problems, path=path)
    points = [{**r, "actions": list(r.get("actions", []))} for r in rows["points"]]
    paths = [{**r, "actions": list(r.get("actions", []))} for r in rows["paths"]]
    return OrderKey(ints["order_id"], ints["task_key"], points, paths, ints["navigation_mode"],
                    bool(doc.get("joins_previous", False)))


def _line_of(lines: dict[str, int], where: str | None) -> int | None:
    """The file line of `where` ("points[1].actions[0].params.height") or of its nearest parent."""
    if not lines:
        return None
    w = where or ""
    while True:
        if w in lines:
            return lines[w]
        if not w:
            return None
        cut = max(w.rfind("."), w.rfind("["))
        w = w[:cut] if cut > 0 else ""


def json_lines(text: str) -> dict[str, int]:
    """Where each value of a (valid) JSON text starts: {"points[0].point_id": 7, "": 1, …}."""
    import bisect
    import re
    from json.decoder import scanstring

    ws = re.compile(r"[ \t\n\r]*")
    newlines = [i for i, c in enumerate(text) if c == "\n"]
    out: dict[str, int] = {}
    dec = json.JSONDecoder()

    def skip(i: int) -> int:
        return ws.match(text, i).end()

    def value(i: int, path: str) -> int:
        i = skip(i)
        out.setdefault(path, bisect.bisect_left(newlines, i) + 1)
        c = text[i]
        if c == "{":
            i = skip(i + 1)
            if text[i] == "}":
                return i + 1
            while True:
                key, i = scanstring(text, i + 1)
                i = skip(i) + 1  # past ':'
                i = skip(value(i, f"{path}.{key}" if path else key))
                if text[i] == ",":
                    i = skip(i + 1)
                    continue
                return i + 1
        if c == "[":
            i = skip(i + 1)
            if text[i] == "]":
                return i + 1
            n = 0
            while True:
                i = skip(value(i, f"{path}[{n}]"))
                n += 1
                if text[i] == ",":
                    i += 1
                    continue
                return i + 1
        _, end = dec.raw_decode(text, i)
        return end

    try:
        value(0, "")
    except (ValueError, IndexError):  # not valid JSON after all: no lines, the messages still stand
        return {}
    return out
