"""The five task commands kctool edits, and what each allows (spec §6.2, §6.4-6.6, §7.1).

Everything layout-related comes from the protocol declarations (`kctool.protocol.commands`);
this module only adds the limits the spec states in prose and which header fields the
task tools derive rather than ask for.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any

import construct as cs

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol import types as T
from kctool.protocol.commands.magnetic import MagneticLandmark, Tagmark
from kctool.protocol.commands.qr import QrActionLandmark, QrControl, QrLandmark, SpliceLandmark
from kctool.protocol.defaults import default_body
from kctool.protocol.header import MAX_DATA
from kctool.protocol.registry import Command
from kctool.protocol.schema import StructInfo, schema_of


class TaskKind(enum.IntEnum):
    """A task command, by its command code."""

    QR = 0xF1  # ≤30 segments, one packet
    LONG_QR = 0xF5  # ≤2048 segments, 30 a packet
    LONG_QR_ACTIONS = 0xF6  # ≤2048 segments with actions, ≤20 a packet and ≤512 bytes
    SPLICE_QR = 0xF7  # ≤1392 segments, packets spliced by path sequence number
    MAGNETIC = 0xE0  # landmarks + tagmarks, one packet

    @property
    def command(self) -> Command:
        return p.REGISTRY.get(int(self))

    @property
    def hex(self) -> str:
        return f"0x{int(self):02X}"

    def label(self, lang: str = "en") -> str:
        return f"{self.hex} {self.command.name(lang)}"


@dataclass(frozen=True)
class KindSpec:
    kind: TaskKind
    segment_layout: cs.Struct
    #: the body field holding the segments ("segments"; "landmarks" for 0xE0)
    table: str
    #: 0xE0 only: the second table, its layout
    tag_layout: cs.Struct | None
    max_total: int
    max_per_packet: int | None  # None: as many as fit in 512 bytes
    #: header fields the user sets once per task (every packet repeats them)
    params: tuple[str, ...]
    #: header fields the task tools compute; a value given for one of these is ignored
    derived: tuple[str, ...]
    #: what the user gets when a parameter is not given
    defaults: dict[str, Any]

    @property
    def command(self) -> Command:
        return self.kind.command

    @property
    def segment_schema(self) -> StructInfo:
        return schema_of(self.segment_layout)

    @property
    def tag_schema(self) -> StructInfo | None:
        return None if self.tag_layout is None else schema_of(self.tag_layout)

    @property
    def header_schema(self) -> StructInfo:
        return schema_of(self.command.request)

    @property
    def single_packet(self) -> bool:
        return self.kind in (TaskKind.QR, TaskKind.MAGNETIC)


#: Max data area of one datagram (spec §3.1).
PACKET_LIMIT = MAX_DATA

_ANGLE = ("angle_limit_enabled", "angle_limit")
_ANGLE_DEFAULTS = {"angle_limit_enabled": None, "angle_limit": 0}
#: 0xE0 counts its landmarks in a U16; in practice the 512-byte packet is the limit (about 40
#: segments with their tags)
_U16_MAX = T.INT_LIMITS["H"][1]


def _spec(kind: TaskKind, layout: cs.Struct, table: str, tags: cs.Struct | None, params: tuple[str, ...],
          derived: tuple[str, ...], defaults: dict[str, Any]) -> KindSpec:
    """A kind's spec with the segment limits its command declares (`protocol.Limits`)."""
    limits = kind.command.limits
    return KindSpec(kind, layout, table, tags, limits.segments or _U16_MAX, limits.segments_per_packet,
                    params, derived, defaults)


_SPECS = {
    TaskKind.QR: _spec(TaskKind.QR, QrLandmark, "segments", None, _ANGLE, (), _ANGLE_DEFAULTS),
    TaskKind.LONG_QR: _spec(TaskKind.LONG_QR, QrLandmark, "segments", None, _ANGLE,
                            ("total_segments", "segment_offset"), _ANGLE_DEFAULTS),
    TaskKind.LONG_QR_ACTIONS: _spec(TaskKind.LONG_QR_ACTIONS, QrActionLandmark, "segments", None, _ANGLE,
                                    ("total_segments", "segment_offset"), _ANGLE_DEFAULTS),
    TaskKind.SPLICE_QR: _spec(TaskKind.SPLICE_QR, SpliceLandmark, "segments", None,
                              ("control", "task_sequence"), ("end_tag_id", "path_sequence"),
                              {"control": int(QrControl.START), "task_sequence": 1}),
    TaskKind.MAGNETIC: _spec(TaskKind.MAGNETIC, MagneticLandmark, "landmarks", Tagmark,
                             ("stop_distance",), (), {"stop_distance": 0.0}),
}


def resolve_kind(kind: TaskKind | int | str) -> TaskKind:
    """A task kind from a TaskKind, a command code (0xF5), hex text ("0xF5", "F5") or a
    command key ("long_qr_task")."""
    if isinstance(kind, TaskKind):
        return kind
    try:
        cmd = p.resolve_command(kind)
    except LocalProtocolError:
        raise LocalProtocolError(f"{kind!r} is not a task command; use one of "
                                 + ", ".join(k.hex for k in TaskKind)) from None
    try:
        return TaskKind(cmd.code)
    except ValueError:
        raise LocalProtocolError(f"{cmd.hex} {cmd.en} is not a task command kctool edits as segments; use one of "
                                 + ", ".join(k.hex for k in TaskKind)) from None


def spec_of(kind: TaskKind | int | str) -> KindSpec:
    return _SPECS[resolve_kind(kind)]


def default_record(layout: cs.Struct) -> dict[str, Any]:
    """A new segment / tag: the layout's default body (`kctool.protocol.defaults`, the one rule)."""
    return default_body(layout)
