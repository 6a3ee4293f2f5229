"""Cutting a task into the packets that carry it, with every offset and sequence number filled.

==========  ====================================================================================
0xF1        one packet, at most 30 segments (more: use 0xF5)
0xF5        30 segments a packet at offsets 0, 30, 60 …; at most 2048 segments (69 packets)
0xF6        as many segments as fit in 512 bytes with their actions, at most 20 a packet;
            each offset is where the previous packet ended; at most 2048 segments
0xF7        as many as fit in 512 bytes; path sequence 0, 1, 2 … a packet, one task sequence;
            at most 1392 segments
0xE0        one packet: all landmarks and tagmarks, at most 512 bytes
==========  ====================================================================================

Sizes are measured with the codec (each segment encoded alone, the header encoded with no
segments), never from a table typed here; every body returned has been encoded by
`protocol.encode_body` once, so it is known to be sendable.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import PACKET_LIMIT, TaskKind
from kctool.tasks.records import encode_record
from kctool.tasks.task import Task


def split_task(kind: TaskKind | int | str | None, task: Task | Mapping[str, Any], *,
               first_path_sequence: int = 0) -> list[dict[str, Any]]:
    """The request bodies of `task` in sending order (plain dicts in the codec's field names).

    `first_path_sequence` (0xF7 only) numbers the first packet, to splice more segments onto a
    task already sent. Raises `TaskError` (a LocalProtocolError) when the task cannot be sent:
    no segments, too many for the command, or a segment the codec refuses (its `index` and
    `field` say which).
    """
    t = Task.coerce(kind, task)
    bodies = [b for b, _ in _plan(t, first_path_sequence)]
    for i, body in enumerate(bodies):
        try:
            p.encode_body(t.kind.command, p.REQUEST, body)
        except LocalProtocolError as e:  # pragma: no cover - the plan measured with the same codec
            raise TaskError(f"packet {i + 1} of {len(bodies)}: {e}", field=e.field) from None
    return bodies


def packet_sizes(task: Task) -> list[int]:
    """Data-area bytes of each packet `split_task` would produce."""
    return [size for _, size in _plan(task, 0)]


def packet_ranges(task: Task) -> list[range]:
    """Which segments (0-based indices) each packet carries."""
    out, start = [], 0
    for body, _ in _plan(task, 0):
        n = len(body[task.spec.table])
        out.append(range(start, start + n))
        start += n
    return out


# ----------------------------------------------------------------------------------------------


def _plan(t: Task, first_path_sequence: int) -> list[tuple[dict[str, Any], int]]:
    spec = t.spec
    segs = t.segments.to_list()
    n = len(segs)
    what = "landmarks (segments)" if t.kind is TaskKind.MAGNETIC else "segments"
    if n == 0:
        raise TaskError(f"{t.kind.label()}: the task has no {what}; store at least one")
    if n > spec.max_total:
        hint = " (use 0xF5 for up to 2048)" if t.kind is TaskKind.QR else ""
        raise TaskError(f"{t.kind.label()}: {n} {what}; the command takes at most {spec.max_total}{hint}",
                        field=spec.table)
    header = t.header()
    sizes = [_segment_size(spec.segment_layout, s, i) for i, s in enumerate(segs)]

    if t.kind is TaskKind.MAGNETIC:
        tags = t.tagmarks.to_list()
        for i, tag in enumerate(tags):
            _segment_size(spec.tag_layout, tag, i, what="tag")
        body = {**header, "landmarks": segs, "tagmarks": tags}
        size = _body_size(t, body)
        if size > PACKET_LIMIT:
            raise TaskError(f"{t.kind.label()}: {n} landmarks and {len(tags)} tagmarks make {size} bytes; "
                            f"one packet holds at most {PACKET_LIMIT}")
        return [(body, size)]

    if t.kind is TaskKind.QR:
        body = {**header, "segments": segs}
        return [(body, _body_size(t, body))]

    fixed = _fixed_size(t, header)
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
            raise TaskError(f"{t.kind.label()}: segment {start + 1} alone is {sizes[start]} bytes with its "
                            f"actions; with the {fixed}-byte packet header it does not fit in {PACKET_LIMIT}",
                            index=start, field="actions")
        chunk = segs[start:start + count]
        if t.kind is TaskKind.SPLICE_QR:
            body = {**copy.deepcopy(header), "path_sequence": first_path_sequence + len(out), "segments": chunk}
        else:
            body = {**copy.deepcopy(header), "segment_offset": start, "segments": chunk}
        out.append((body, size))
        start += count
    return out


def _segment_size(layout, seg: dict, index: int, what: str = "segment") -> int:
    try:
        return len(encode_record(layout, seg))
    except LocalProtocolError as e:
        raise TaskError(f"{what} {index + 1}: {e}", index=index, field=e.field) from None


def _body_size(t: Task, body: dict, *, unchecked: bool = False) -> int:
    try:
        return len(p.encode_body(t.kind.command, p.REQUEST, body, unchecked=unchecked))
    except LocalProtocolError as e:
        raise TaskError(f"{t.kind.label()}: {e}", field=e.field) from None


def _fixed_size(t: Task, header: dict) -> int:
    """The packet's own fields, measured by encoding it with no segments."""
    position = {"path_sequence": 0} if t.kind is TaskKind.SPLICE_QR else {"segment_offset": 0}
    # unchecked: an empty table is below the count's minimum, which is beside the point here
    return _body_size(t, {**header, **position, "segments": []}, unchecked=True)
