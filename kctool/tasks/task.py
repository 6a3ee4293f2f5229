"""A task: its kind, the few parameters the user sets once, and its segment list(s).

The header fields that the spec says must agree with the list, or that only say where a
packet sits in the task, are derived here and never typed by the user:

=============  =================================================================================
0xF1           segment_count (the codec counts)
0xF5 / 0xF6    total_segments = len(segments); segment_offset per packet (split); the angle
               limit is set once and repeated in every packet
0xF7           end_tag_id = the last segment's end tag; control and task_sequence set once and
               repeated in every packet; path_sequence 0, 1, 2 … per packet (split)
0xE0           landmark_count / tagmark_count (the codec counts)
=============  =================================================================================

``angle_limit_enabled`` follows ``angle_limit`` unless given: a non-zero limit enables it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from kctool.protocol.values import copy_values
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import TaskKind, resolve_kind, spec_of
from kctool.tasks.packets import Totals, task_header, totals
from kctool.tasks.segments import SegmentList


@dataclass
class Task:
    kind: TaskKind
    params: dict[str, Any] = field(default_factory=dict)
    segments: SegmentList | None = None
    #: 0xE0 only
    tagmarks: SegmentList | None = None

    def __post_init__(self) -> None:
        self.kind = resolve_kind(self.kind)
        spec = spec_of(self.kind)
        unknown = set(self.params) - set(spec.params) - set(spec.derived)
        if unknown:
            raise TaskError(f"{self.kind.hex} has no task parameter {', '.join(sorted(unknown))}; "
                            f"it takes {', '.join(spec.params)}", field=sorted(unknown)[0])
        if self.segments is None:
            self.segments = SegmentList(self.kind)
        if self.tagmarks is None and spec.tag_layout is not None:
            self.tagmarks = SegmentList(self.kind, tags=True)

    @classmethod
    def new(cls, kind: TaskKind | int | str, segments: Iterable[Mapping[str, Any]] = (),
            tagmarks: Iterable[Mapping[str, Any]] = (), **params: Any) -> "Task":
        kind = resolve_kind(kind)
        spec = spec_of(kind)
        segs = SegmentList(kind, segments)
        tags = None
        if spec.tag_layout is not None:
            tags = SegmentList(kind, tagmarks, tags=True)
        elif list(tagmarks):
            raise TaskError(f"{kind.hex} carries no tagmarks; only 0xE0 does")
        return cls(kind, dict(params), segs, tags)

    @classmethod
    def coerce(cls, kind: TaskKind | int | str | None, task: "Task | Mapping[str, Any]") -> "Task":
        """A Task from a Task or a plain dict ``{"segments": [...], "tagmarks": [...], **params}``
        (the 0xE0 segments may also be called "landmarks")."""
        if isinstance(task, Task):
            if kind is not None and resolve_kind(kind) != task.kind:
                raise TaskError(f"the task is a {task.kind.hex} task, not {resolve_kind(kind).hex}")
            return task
        if kind is None:
            raise TaskError("say which task command the segments are for (0xF1, 0xF5, 0xF6, 0xF7 or 0xE0)")
        d = dict(task)
        kind = resolve_kind(kind)
        spec = spec_of(kind)
        segs = d.pop("segments", None)
        if segs is None:
            segs = d.pop(spec.table, [])
        tags = d.pop("tagmarks", [])
        return cls.new(kind, segs, tags, **d)

    # ----------------------------------------------------------------------------------------

    @property
    def spec(self):
        return spec_of(self.kind)

    def header(self) -> dict[str, Any]:
        """The header fields every packet of this task carries (per-packet ones excluded)."""
        return task_header(self.kind, self.params, self.segments)  # reads its length and last segment: no copy

    def totals(self) -> Totals:
        """Segments, packets and data-area bytes per packet; zeros for an empty task."""
        tags = self.tagmarks.to_list() if self.tagmarks is not None else []
        return totals(self.kind, self.header(), self.segments.to_list(), tags)

    def copy(self) -> "Task":
        return Task.new(self.kind, self.segments.to_list(),
                        self.tagmarks.to_list() if self.tagmarks is not None else (), **copy_values(self.params))
