"""The ordered, editable list of segments behind each task editor.

It mirrors the vendor tool's workflow: fill one segment's fields, press 存入任务段参数
("store segment parameters") to append it, repeat. Here `store` appends, and the list can
also be edited in place: update, insert, delete, move up/down, duplicate. Values are plain
dicts keyed by the codec's field names (``end_tag_id``, ``dx``, ``heading`` …); a stored
segment is checked with the codec at once, so a bad value is refused with a
`LocalProtocolError` naming the field, and the list never holds a segment that cannot be sent.

Listeners (``list.listen(callback)``) hear every change as a `Change`; the GUI's item model
uses that instead of re-reading the list.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

import construct as cs

from kctool.errors import LocalProtocolError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.protocol.values import copy_values
from kctool.tasks.errors import TaskError
from kctool.tasks.kinds import TaskKind, default_record, spec_of
from kctool.tasks.packets import Totals, task_header, totals
from kctool.tasks.records import encode_record


@dataclass(frozen=True)
class Change:
    """`what` is "insert", "update", "remove", "move" or "reset"; `index` the row it touched
    (for "move", `to` is where the row went)."""

    what: str
    index: int | None = None
    to: int | None = None


class SegmentList:
    """Segments (or, for 0xE0, tagmarks: ``SegmentList(kind, tags=True)``) of one task."""

    def __init__(self, kind: TaskKind | int | str, items: Iterable[Mapping[str, Any]] = (), *,
                 tags: bool = False, check: bool = True) -> None:
        self.spec = spec_of(kind)
        self.kind = self.spec.kind
        self.tags = tags
        if tags and self.spec.tag_layout is None:
            raise TaskError(f"{self.kind.hex} has no tag list; only 0xE0 carries tagmarks")
        self.layout: cs.Struct = self.spec.tag_layout if tags else self.spec.segment_layout
        self.check = check
        self._items: list[dict[str, Any]] = []
        self._listeners: list[Callable[[Change], None]] = []
        for item in items:
            self._items.append(self._accept(self._complete(item), len(self._items)))

    # -- reading -------------------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, index: int) -> dict[str, Any]:
        """A copy of the segment at `index`: edit it and `update` it back."""
        return copy_values(self._items[self._index(index)])

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return (copy_values(s) for s in self._items)

    def to_list(self) -> list[dict[str, Any]]:
        return copy_values(self._items)

    def new(self, **fields: Any) -> dict[str, Any]:
        """A fresh segment at the defaults, with `fields` filled in (not stored)."""
        return self._complete(fields)

    # -- editing -------------------------------------------------------------------------------

    def store(self, segment: Mapping[str, Any] | None = None, **fields: Any) -> int:
        """存入任务段参数: append a segment (defaults for fields not given); returns its index."""
        return self.insert(len(self._items), segment, **fields)

    def insert(self, index: int, segment: Mapping[str, Any] | None = None, **fields: Any) -> int:
        rec = self._complete({**dict(segment or {}), **fields})
        index = max(0, min(index, len(self._items)))
        self._items.insert(index, self._accept(rec, index))
        self._notify(Change("insert", index))
        return index

    def update(self, index: int, segment: Mapping[str, Any] | None = None, **changes: Any) -> None:
        """Replace the segment at `index` (when `segment` is given) and/or change some fields."""
        i = self._index(index)
        rec = dict(segment) if segment is not None else copy_values(self._items[i])
        for k, v in changes.items():  # a bit field given in part keeps its other bits
            rec[k] = {**rec[k], **v} if isinstance(v, dict) and isinstance(rec.get(k), dict) else v
        self._items[i] = self._accept(self._complete(rec), i)
        self._notify(Change("update", i))

    def delete(self, index: int) -> dict[str, Any]:
        i = self._index(index)
        rec = self._items.pop(i)
        self._notify(Change("remove", i))
        return rec

    def move(self, index: int, to: int) -> int:
        i = self._index(index)
        to = max(0, min(to, len(self._items) - 1))
        if to != i:
            self._items.insert(to, self._items.pop(i))
            self._notify(Change("move", i, to))
        return to

    def move_up(self, index: int) -> int:
        """Swap with the segment before; returns the new index (unchanged at the top)."""
        return self.move(index, self._index(index) - 1)

    def move_down(self, index: int) -> int:
        return self.move(index, self._index(index) + 1)

    def duplicate(self, index: int) -> int:
        """Insert a copy right after `index`; returns the copy's index. (Two equal segments in a
        row will not run on a QR vehicle — `check_task` says so — so edit the copy.)"""
        i = self._index(index)
        return self.insert(i + 1, copy_values(self._items[i]))

    def replace_all(self, items: Iterable[Mapping[str, Any]]) -> None:
        """Load a whole list at once (file import); all or nothing."""
        new = [self._accept(self._complete(it), i) for i, it in enumerate(items)]
        self._items = new
        self._notify(Change("reset"))

    def clear(self) -> None:
        self._items = []
        self._notify(Change("reset"))

    # -- totals --------------------------------------------------------------------------------

    def totals(self, **params: Any) -> Totals:
        """How the list will go out: segments, packets and bytes per packet (data area).
        `params` are the task's parameters. An empty list gives zeros; a list the command cannot
        carry raises TaskError (`check_task` explains). For 0xE0 use `Task.totals()`, which
        counts the landmarks and the tagmarks together."""
        if self.tags:
            raise TaskError("tagmarks travel with their landmarks: ask the task (Task.totals())")
        spec = spec_of(self.kind)
        unknown = set(params) - set(spec.params) - set(spec.derived)
        if unknown:
            raise TaskError(f"{self.kind.hex} has no task parameter {', '.join(sorted(unknown))}; "
                            f"it takes {', '.join(spec.params)}", field=sorted(unknown)[0])
        segs = self.to_list()
        return totals(self.kind, task_header(self.kind, params, segs), segs)

    # -- listeners -----------------------------------------------------------------------------

    def listen(self, callback: Callable[[Change], None]) -> Callable[[], None]:
        """Call `callback(change)` after every change; returns a function that stops it."""
        self._listeners.append(callback)
        return lambda: self._listeners.remove(callback) if callback in self._listeners else None

    # -- internals -----------------------------------------------------------------------------

    def _index(self, index: int) -> int:
        n = len(self._items)
        i = index + n if index < 0 else index
        if not 0 <= i < n:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "there is no segment {n} (the list holds {count})"),
                                 n=index + 1 if index >= 0 else index, count=n), index=index)
        return i

    def _complete(self, given: Mapping[str, Any]) -> dict[str, Any]:
        """`given` over the defaults; a bit field given in part gets the other bits at 0."""
        if not isinstance(given, Mapping):
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "a segment is a mapping of field names to values, not {type}"),
                                 type=type(given).__name__))
        rec = default_record(self.layout)
        for k, v in copy_values(dict(given)).items():
            rec[k] = {**rec[k], **v} if isinstance(v, dict) and isinstance(rec.get(k), dict) else v
        return rec

    def _accept(self, rec: Mapping[str, Any], index: int) -> dict[str, Any]:
        rec = copy_values(dict(rec))
        if self.check:
            try:
                encode_record(self.layout, rec)
            except LocalProtocolError as e:
                where = QT_TRANSLATE_NOOP("kctool.tasks", "tag {n}: {error}") if self.tags \
                    else QT_TRANSLATE_NOOP("kctool.tasks", "segment {n}: {error}")
                raise TaskError(Text("kctool.tasks", where, n=index + 1, error=text_of(e)),
                                index=index, field=e.field) from None
        return rec

    def _notify(self, change: Change) -> None:
        for cb in list(self._listeners):
            cb(change)

    def __repr__(self) -> str:
        return f"SegmentList({self.kind.hex}, {len(self._items)} {'tags' if self.tags else 'segments'})"


