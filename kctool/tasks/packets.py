"""Planning the packets of a task from plain data: header fields, segments, tagmarks.

The lowest layer of the task tools, below `SegmentList` and `Task` (which both ask it for
totals) and `split` (which returns its bodies): it knows the kinds and the codec, not the
classes above it, so the list does not build its owner to count itself.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.protocol.values import copy_values
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import PACKET_LIMIT, TaskKind, spec_of
from kctool.tasks.records import encode_record


@dataclass(frozen=True)
class Totals:
    segments: int
    packets: int
    #: data-area bytes of each packet, header fields included (≤512 each)
    packet_bytes: tuple[int, ...]


def task_header(kind: TaskKind, params: Mapping[str, Any], segments: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """The header fields every packet of a task carries (per-packet ones excluded)."""
    spec = spec_of(kind)
    out = {k: copy_values(params.get(k, spec.defaults.get(k))) for k in spec.params}
    if "angle_limit" in out:
        limit = out["angle_limit"] or 0
        if out.get("angle_limit_enabled") is None:
            out["angle_limit_enabled"] = 1 if limit else 0
        out["angle_limit"] = limit
    if kind in (TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS):
        out["total_segments"] = len(segments)
    if kind is TaskKind.SPLICE_QR:
        out["end_tag_id"] = segments[-1]["end_tag_id"] if len(segments) else 0
    return out


def totals(kind: TaskKind, header: dict[str, Any], segments: list[dict], tags: list[dict] | None = None) -> Totals:
    """Segments, packets and data-area bytes per packet; zeros for an empty task."""
    if not segments:
        return Totals(0, 0, ())
    sizes = [size for _, size in plan(kind, header, segments, tags or [], 0)]
    return Totals(len(segments), len(sizes), tuple(sizes))


def plan(kind: TaskKind, header: dict[str, Any], segs: list[dict], tags: list[dict],
         first_path_sequence: int) -> list[tuple[dict[str, Any], int]]:
    """(body, data-area bytes) of each packet, in sending order; raises TaskError."""
    spec = spec_of(kind)
    n = len(segs)
    magnetic = kind is TaskKind.MAGNETIC
    if n == 0:
        raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
            "kctool.tasks", "{kind}: the task has no landmarks (segments); store at least one") if magnetic
            else QT_TRANSLATE_NOOP("kctool.tasks", "{kind}: the task has no segments; store at least one"),
            kind=kind.label))
    if n > spec.max_total:
        long_qr = spec_of(TaskKind.LONG_QR)
        if kind is TaskKind.QR:
            msg = Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "{kind}: {n} segments; the command takes at most {max} (use {long} for up to "
                "{long_max})"), long=long_qr.kind.hex, long_max=long_qr.max_total, kind=kind.label, n=n,
                max=spec.max_total)
        else:
            msg = Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "{kind}: {n} landmarks (segments); the command takes at most {max}") if magnetic
                else QT_TRANSLATE_NOOP("kctool.tasks", "{kind}: {n} segments; the command takes at most {max}"),
                kind=kind.label, n=n, max=spec.max_total)
        raise TaskError(msg, field=spec.table)
    sizes = [_segment_size(spec.segment_layout, s, i) for i, s in enumerate(segs)]

    if kind is TaskKind.MAGNETIC:
        for i, tag in enumerate(tags):
            _segment_size(spec.tag_layout, tag, i, what="tag")
        body = {**header, "landmarks": segs, "tagmarks": tags}
        size = _body_size(kind, body)
        if size > PACKET_LIMIT:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "{kind}: {n} landmarks and {tags} tagmarks make {size} bytes; one packet holds at "
                "most {limit}"), kind=kind.label, n=n, tags=len(tags), size=size, limit=PACKET_LIMIT))
        return [(body, size)]

    if kind is TaskKind.QR:
        body = {**header, "segments": segs}
        return [(body, _body_size(kind, body))]

    fixed = _fixed_size(kind, header)
    out: list[tuple[dict[str, Any], int]] = []
    start = 0
    while start < n:
        count, size = 0, fixed
        while start + count < n:
            nxt = size + sizes[start + count]
            if nxt > PACKET_LIMIT or (spec.max_per_packet is not None and count >= spec.max_per_packet):
                break
            size, count = nxt, count + 1
        if count == 0:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "{kind}: segment {n} alone is {size} bytes with its actions; with the {fixed}-byte "
                "packet header it does not fit in {limit}"), kind=kind.label, n=start + 1, size=sizes[start],
                fixed=fixed, limit=PACKET_LIMIT), index=start, field="actions")
        chunk = segs[start:start + count]
        if kind is TaskKind.SPLICE_QR:
            body = {**copy_values(header), "path_sequence": first_path_sequence + len(out), "segments": chunk}
        else:
            body = {**copy_values(header), "segment_offset": start, "segments": chunk}
        out.append((body, size))
        start += count
    return out


def _segment_size(layout, seg: dict, index: int, what: str = "segment") -> int:
    try:
        return len(encode_record(layout, seg))
    except LocalProtocolError as e:
        where = QT_TRANSLATE_NOOP("kctool.tasks", "tag {n}: {error}") if what == "tag" \
            else QT_TRANSLATE_NOOP("kctool.tasks", "segment {n}: {error}")
        raise TaskError(Text("kctool.tasks", where, n=index + 1, error=text_of(e)),
                        index=index, field=e.field) from None


def _body_size(kind: TaskKind, body: dict, *, unchecked: bool = False) -> int:
    try:
        return len(p.encode_body(kind.command, p.REQUEST, body, unchecked=unchecked))
    except LocalProtocolError as e:
        raise TaskError(Text(None, "{kind}: {error}", kind=kind.label, error=text_of(e)), field=e.field) from None


def _fixed_size(kind: TaskKind, header: dict) -> int:
    """The packet's own fields, measured by encoding it with no segments."""
    position = {"path_sequence": 0} if kind is TaskKind.SPLICE_QR else {"segment_offset": 0}
    # unchecked: an empty table is below the count's minimum, which is beside the point here
    return _body_size(kind, {**header, **position, "segments": []}, unchecked=True)
