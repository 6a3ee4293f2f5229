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

from kctool.errors import LocalProtocolError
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
    Path(path).write_text(dumps_task(task), encoding="utf-8")


def loads_task(text: str, *, path: str | None = None) -> Task:
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise TaskFileError([FileProblem(e.lineno, None, f"not JSON: {e.msg} (column {e.colno})")],
                            path=path) from None
    return task_from_dict(doc, path=path)


def load_task(path: str | Path) -> Task:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as e:
        raise TaskFileError([FileProblem(None, None, f"cannot read the file: {e}")], path=str(p)) from None
    return loads_task(text, path=str(p))


def task_from_dict(doc: Any, *, path: str | None = None) -> Task:
    def fail(msg: str, where: str | None = None) -> TaskFileError:
        return TaskFileError([FileProblem(None, where, msg)], path=path)

    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise fail(f"not a kctool task file (expected \"format\": \"{FORMAT}\")")
    version = doc.get("version")
    if not isinstance(version, int) or version < 1:
        raise fail(f"bad format version {version!r}", "version")
    if version > VERSION:
        raise fail(f"format version {version} is newer than this kctool reads ({VERSION}); update kctool",
                   "version")
    while version < VERSION:
        doc = MIGRATIONS[version](doc)
        version += 1
    try:
        kind = resolve_kind(doc.get("kind", ""))
    except LocalProtocolError as e:
        raise fail(str(e), "kind") from None
    spec = spec_of(kind)
    params = doc.get("params", {})
    segs = doc.get("segments", [])
    tags = doc.get("tagmarks", [])
    problems: list[FileProblem] = []
    if not isinstance(params, dict):
        problems.append(FileProblem(None, "params", "must be an object"))
        params = {}
    for name in params:
        if name not in spec.params:
            problems.append(FileProblem(None, f"params.{name}",
                                        f"{kind.hex} has no task parameter {name!r}; it takes {', '.join(spec.params)}"))
    for key, rows, layout in (("segments", segs, spec.segment_layout), ("tagmarks", tags, spec.tag_layout)):
        if not isinstance(rows, list):
            problems.append(FileProblem(None, key, "must be a list"))
            continue
        if rows and layout is None:
            problems.append(FileProblem(None, key, f"{kind.hex} carries no {key}"))
            continue
        for i, row in enumerate(rows):
            for e in record_problems(layout, row):
                problems.append(FileProblem(None, f"{key}[{i}].{e.field}" if e.field else f"{key}[{i}]", str(e)))
    if problems:
        raise TaskFileError(problems, path=path)
    try:
        return Task.new(kind, segs, tags, **params)
    except LocalProtocolError as e:  # pragma: no cover - every row was checked above
        raise fail(str(e)) from None


def _plain(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, (bytes, bytearray)):
        return bytes(v).hex(" ")
    return v
