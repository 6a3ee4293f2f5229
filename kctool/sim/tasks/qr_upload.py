"""Receiving QR tasks in pieces: 0xF5/0xF6 chunks assembled by offset and count, 0xF7
packets spliced by task and path sequence numbers. Each `add` returns the exec code; a
rejected packet changes nothing."""

from __future__ import annotations

from kctool.protocol.commands import qr as Q
from kctool.protocol.header import ExecCode

OK = ExecCode.OK
TOO_MANY = ExecCode.TOO_MANY_POINTS
OFFSET_MISMATCH = ExecCode.SPLICE_OFFSET_MISMATCH
PATH_SEQ_MISMATCH = ExecCode.PATH_SEQUENCE_MISMATCH
TASK_SEQ_MISMATCH = ExecCode.TASK_SEQUENCE_MISMATCH
SPLICE_TOO_LONG = ExecCode.SPLICE_TOO_LONG

MAX_F1 = Q.QR_TASK_SEGMENTS
MAX_LONG_TOTAL = Q.LONG_TASK_SEGMENTS
MAX_F5_PACKET = Q.LONG_PACKET_SEGMENTS
MAX_F6_PACKET = Q.ACTION_PACKET_SEGMENTS
MAX_SPLICED = Q.SPLICE_SEGMENTS


class LongTaskAssembler:
    """0xF5 / 0xF6: the first packet has offset 0; each next one starts where the last ended
    and repeats the same total; the task is ready when `total` segments have arrived."""

    def __init__(self, max_packet: int) -> None:
        self.max_packet = max_packet
        self.total = 0
        self.segments: list[dict] = []

    def add(self, body: dict) -> int:
        total = int(body.get("total_segments", 0))
        offset = int(body.get("segment_offset", 0))
        segs = list(body.get("segments", []))
        if not 1 <= total <= MAX_LONG_TOTAL or len(segs) > self.max_packet:
            return TOO_MANY
        if offset == 0:
            if len(segs) > total:
                return TOO_MANY
            self.total, self.segments = total, segs
            return OK
        if not self.segments or offset != len(self.segments) or total != self.total:
            return OFFSET_MISMATCH
        if offset + len(segs) > self.total:
            return TOO_MANY
        self.segments.extend(segs)
        return OK

    @property
    def complete(self) -> bool:
        return self.total > 0 and len(self.segments) == self.total

    def take(self) -> list[dict]:
        segs, self.segments, self.total = self.segments, [], 0
        return segs


class SpliceBook:
    """0xF7: path sequence 0 opens task `task_sequence`; each further packet of that task
    has the next path sequence number; at most MAX_SPLICED segments in all. A packet with no
    segments only carries its control code (it must name the current task)."""

    def __init__(self) -> None:
        self.task_sequence: int | None = None
        self.path_sequence = -1
        self.count = 0

    def add(self, body: dict) -> tuple[int, bool]:
        """(exec code, opens a new task)."""
        ts = int(body.get("task_sequence", 0))
        ps = int(body.get("path_sequence", 0))
        n = len(body.get("segments", []))
        if n == 0:
            if self.task_sequence is None or ts != self.task_sequence:
                return TASK_SEQ_MISMATCH, False
            return OK, False
        if ps == 0:
            if n > MAX_SPLICED:
                return SPLICE_TOO_LONG, False
            self.task_sequence, self.path_sequence, self.count = ts, 0, n
            return OK, True
        if self.task_sequence is None or ts != self.task_sequence:
            return TASK_SEQ_MISMATCH, False
        if ps != self.path_sequence + 1:
            return PATH_SEQ_MISMATCH, False
        if self.count + n > MAX_SPLICED:
            return SPLICE_TOO_LONG, False
        self.path_sequence, self.count = ps, self.count + n
        return OK, False
