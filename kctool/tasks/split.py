"""Cutting a task into the packets that carry it, with every offset and sequence number filled.

==========  ====================================================================================
0xF1        one packet, at most 30 segments (more: use 0xF5)
0xF5        30 segments a packet at offsets 0, 30, 60 …; at most 2048 segments (69 packets)
0xF6        as many segments as fit in 512 bytes with their actions, at most 20 a packet;
            each offset is where the previous packet ended; at most 2048 segments
0xF7        as many as fit in 512 bytes; path sequence 0, 1, 2 … a packet, one task sequence;
            at most 1392 segments
(the limits are the commands' declared `protocol.Limits`; the planning is `tasks.packets`)
0xE0        one packet: all landmarks and tagmarks, at most 512 bytes
==========  ====================================================================================

Sizes are measured with the codec (each segment encoded alone, the header encoded with no
segments), never from a table typed here; every body returned has been encoded by
`protocol.encode_body` once, so it is known to be sendable.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import TaskKind
from kctool.tasks.packets import plan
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
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "packet {n} of {total}: {error}"), n=i + 1,
                                 total=len(bodies), error=text_of(e)), field=e.field) from None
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




def _plan(t: Task, first_path_sequence: int) -> list[tuple[dict[str, Any], int]]:
    tags = t.tagmarks.to_list() if t.tagmarks is not None else []
    return plan(t.kind, t.header(), t.segments.to_list(), tags, first_path_sequence)
