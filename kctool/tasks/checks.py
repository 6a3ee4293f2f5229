"""What is wrong with a task before it is sent, as a list the editor can show beside the rows.

`check_task` never raises for a bad task; it returns `Finding`s:

* every value the codec refuses, per segment and field (the codec's own range/choice checks);
* a task too long (or empty) for its command, or a packet that cannot be cut under 512 bytes;
* two consecutive QR segments with the same end tag and the same heading — the spec (§6.4–6.6):
  "两条任务之间必须有不同的ID点或不同的角度，任务才会正常执行" (between two tasks there must be a
  different tag or a different angle, or the task does not run);
* 0xE0: a tag between two segments must be sent for each of them (§7.1: "路段之间切换需要把前一个
  路段的终点和下一路段的起点都要发送"): the last tag of segment k must also be a tag of k+1;
* warnings for values that are legal but surely unintended (movement at speed 0, an angle
  limit value while the limit is off, a derived header field given by hand).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol.diagnostics import Severity
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, WithText, text_of
from kctool.tasks.kinds import TaskKind, resolve_kind
from kctool.tasks.records import record_problems
from kctool.tasks.task import Task


#: the catalogue context of the task tools' messages (kctool_zh_CN.ts)
CTX = "kctool.tasks"

_WHERE = {
    "segments": QT_TRANSLATE_NOOP("kctool.tasks", "segment {n}"),
    "landmarks": QT_TRANSLATE_NOOP("kctool.tasks", "landmark {n}"),
    "tagmarks": QT_TRANSLATE_NOOP("kctool.tasks", "tagmark {n}"),
}


@dataclass(frozen=True)
class Finding(WithText):
    """`index`: 0-based segment (None: the task as a whole); `field`: the field's path inside the
    segment (``heading``, ``actions[0].action.params.height``) or a task parameter; `table` is
    "segments" ("landmarks"/"tagmarks" for 0xE0). `text` is the sentence as a `Text` (the GUI
    shows it translated); `message` is its English."""

    severity: Severity
    index: int | None
    field: str | None
    text: Text
    table: str = "segments"

    def describe(self) -> Text:
        """"error: segment 3: …" as a `Text`."""
        if self.index is None:
            where = Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "task"))
        elif self.table in _WHERE:
            where = Text(CTX, _WHERE[self.table], n=self.index + 1)
        else:
            where = Text.plain(f"{self.table} {self.index + 1}")
        return Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "{severity}: {where}: {message}"),
                    severity=self.severity.text, where=where, message=self.text)

    def __str__(self) -> str:
        return str(self.describe())


_QR = (TaskKind.QR, TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS, TaskKind.SPLICE_QR)


def check_task(kind: TaskKind | int | str | None, task: Task | Mapping[str, Any]) -> list[Finding]:
    """All findings for `task`, errors first within each segment, in segment order."""
    if isinstance(task, Task):
        t = task
    else:
        d = dict(task)
        # raw dicts may hold anything: check them record by record, without building a SegmentList
        return _check_raw(resolve_kind(kind), d)
    if kind is not None and resolve_kind(kind) != t.kind:
        return [Finding(Severity.ERROR, None, None, Text(CTX, QT_TRANSLATE_NOOP(
            "kctool.tasks", "the task is a {kind} task, not {expected}"), kind=t.kind.hex, expected=resolve_kind(kind).hex))]
    tags = t.tagmarks.to_list() if t.tagmarks is not None else []
    return _check(t.kind, t.params, t.segments.to_list(), tags)


def _check_raw(kind: TaskKind, d: dict) -> list[Finding]:
    from kctool.tasks.kinds import spec_of

    spec = spec_of(kind)
    segs = d.pop("segments", None)
    if segs is None:
        segs = d.pop(spec.table, [])
    tags = d.pop("tagmarks", [])
    return _check(kind, d, list(segs), list(tags))


def _check(kind: TaskKind, params: dict, segs: list, tags: list) -> list[Finding]:
    from kctool.tasks.kinds import spec_of

    spec = spec_of(kind)
    table = spec.table
    out: list[Finding] = []
    E, W = Severity.ERROR, Severity.WARNING

    # task parameters
    for name in params:
        if name in spec.derived:
            out.append(Finding(W, None, name, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "'{name}' is derived from the segments; the value given ({value!r}) is not sent"),
                name=name, value=params[name])))
        elif name not in spec.params:
            out.append(Finding(E, None, name, Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "{kind} has no task parameter '{name}'; it takes {known}"),
                kind=kind.hex, name=name, known=", ".join(spec.params))))
    good_params = {k: v for k, v in params.items() if k in spec.params}
    header = Task(kind, params=good_params).header()
    # derived fields are checked by the length rules below; give them a legal stand-in here
    header.update({name: 1 if name == "total_segments" else 0 for name in spec.derived})
    try:
        p.encode_body(kind.command, p.REQUEST, {**header, table: [{}]})  # the header alone; segments below
    except LocalProtocolError as e:
        out.append(Finding(E, None, e.field, text_of(e)))
    if header.get("angle_limit_enabled") == 0 and header.get("angle_limit"):
        out.append(Finding(W, None, "angle_limit", Text(CTX, QT_TRANSLATE_NOOP(
            "kctool.tasks", "angle limit {value}° is set but the limit is not enabled; the controller ignores it"),
            value=header["angle_limit"])))

    # length
    n = len(segs)
    if n == 0:
        out.append(Finding(E, None, table, Text(CTX, QT_TRANSLATE_NOOP(
            "kctool.tasks", "the task has no segments; store at least one"))))
    elif n > spec.max_total:
        if kind is TaskKind.QR:
            long_qr = spec_of(TaskKind.LONG_QR)
            msg = Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "{n} segments; {kind} takes at most {max} — use "
                                                              "{long} for up to {long_max}"),
                       n=n, kind=kind.hex, max=spec.max_total, long=long_qr.kind.hex, long_max=long_qr.max_total)
        else:
            msg = Text(CTX, QT_TRANSLATE_NOOP("kctool.tasks", "{n} segments; {kind} takes at most {max}"),
                       n=n, kind=kind.hex, max=spec.max_total)
        out.append(Finding(E, None, table, msg))

    # each segment, with the codec's own checks
    bad = set()
    for i, seg in enumerate(segs):
        for e in record_problems(spec.segment_layout, seg):
            bad.add(i)
            out.append(Finding(E, i, e.field, text_of(e), table))
    if spec.tag_layout is not None:
        for i, tag in enumerate(tags):
            for e in record_problems(spec.tag_layout, tag):
                out.append(Finding(E, i, e.field, text_of(e), "tagmarks"))

    if kind in _QR:
        out.extend(_qr_rules(segs))
    if kind is TaskKind.MAGNETIC:
        out.extend(_magnetic_rules(segs, tags))

    # packets: only worth trying when every segment encodes
    if not any(f.severity is E for f in out):
        from kctool.tasks.split import packet_sizes

        try:
            packet_sizes(Task.new(kind, segs, tags, **good_params))
        except LocalProtocolError as e:
            out.append(Finding(E, getattr(e, "index", None), e.field, text_of(e), table))
    out.sort(key=lambda f: (f.table != table, -1 if f.index is None else f.index, -int(f.severity)))
    return out


def _get(seg: Any, name: str) -> Any:
    return seg.get(name) if isinstance(seg, dict) else None


def _qr_rules(segs: list) -> list[Finding]:
    out = []
    for i, seg in enumerate(segs):
        if not isinstance(seg, dict):
            continue
        if i > 0:
            prev = segs[i - 1]
            tag, heading = _get(seg, "end_tag_id"), _get(seg, "heading") or 0
            if tag is not None and tag == _get(prev, "end_tag_id") and heading == (_get(prev, "heading") or 0):
                out.append(Finding(Severity.ERROR, i, "end_tag_id", Text(CTX, QT_TRANSLATE_NOOP(
                    "kctool.tasks", "same end tag {tag} and heading {heading} as segment {prev}: the vehicle will "
                    "not run it (两条任务之间必须有不同的ID点或不同的角度) — change the tag or the heading, or delete it"),
                    tag=tag, heading=_deg(heading), prev=i)))
        moves = bool(_get(seg, "dx") or _get(seg, "dy"))
        if moves and not _get(seg, "speed"):
            out.append(Finding(Severity.WARNING, i, "speed", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "the segment moves (dx/dy set) at speed 0 cm/s"))))
    return out


def _deg(heading: Any) -> str:
    return f"{heading / 10:g}°" if isinstance(heading, (int, float)) else repr(heading)


def _magnetic_rules(landmarks: list, tags: list) -> list[Finding]:
    out = []
    ids = [_get(s, "segment_id") for s in landmarks]
    by_segment: dict[Any, list[int]] = {}
    for j, tag in enumerate(tags):
        sid = _get(tag, "segment_id")
        if sid not in ids:
            out.append(Finding(Severity.ERROR, j, "segment_id", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "tag {tag} belongs to segment id {sid}, which is not in the task"),
                tag=_get(tag, "tag_id"), sid=sid), "tagmarks"))
            continue
        by_segment.setdefault(sid, []).append(_get(tag, "tag_id"))
    for i, sid in enumerate(ids):
        if ids.count(sid) > 1 and ids.index(sid) == i:
            out.append(Finding(Severity.WARNING, i, "segment_id", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "segment id {sid} appears {n} times; tagmarks name segments by id, so their tags "
                "cannot be told apart"), sid=sid, n=ids.count(sid)), "landmarks"))
        if sid not in by_segment:
            out.append(Finding(Severity.ERROR, i, "segment_id", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "segment id {sid} has no tags; send its start and end tags"), sid=sid), "landmarks"))
    for i in range(len(ids) - 1):
        a, b = by_segment.get(ids[i]), by_segment.get(ids[i + 1])
        if not a or not b or ids[i] == ids[i + 1]:
            continue
        junction = a[-1]
        if junction not in b:
            out.append(Finding(Severity.ERROR, i + 1, "tagmarks", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "tag {tag} ends segment id {sid} and must be sent again for segment id {next} (a tag "
                "between two segments counts once for each, §7.1)"), tag=junction, sid=ids[i], next=ids[i + 1]),
                "landmarks"))
        elif b[0] != junction:
            out.append(Finding(Severity.WARNING, i + 1, "tagmarks", Text(CTX, QT_TRANSLATE_NOOP(
                "kctool.tasks", "segment id {sid} should start with tag {tag}, where segment id {prev} ends; its "
                "first tag is {first}"), sid=ids[i + 1], tag=junction, prev=ids[i], first=b[0]), "landmarks"))
    return out
