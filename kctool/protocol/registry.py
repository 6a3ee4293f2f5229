"""The command registry: every UDP 2.0 command, declared once.

A `Command` ties a command code to its service group, its names and its request and reply
layouts. Everything that speaks the protocol (codec, session, simulator, GUI forms, CLI,
exporters) looks commands up here; nothing else declares a layout.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import construct as cs

from kctool.errors import LocalProtocolError
from kctool.protocol import labels


class ServiceGroup(enum.Enum):
    """Which unit of a vehicle serves a command; a connection profile has an endpoint per group."""

    VARIABLES = ("variables", "变量操作服务", "variables")
    LASER = ("laser", "激光导航服务", "laser navigation")
    QR = ("qr", "二维码导航服务", "QR-code navigation")
    MAGNETIC = ("magnetic", "磁导航服务", "magnetic navigation")
    DISPATCH = ("dispatch", "调度导航", "dispatch navigation")
    TRAFFIC = ("traffic", "交通资源", "traffic resources")

    def __init__(self, key: str, zh: str, en: str) -> None:
        self.key, self.zh, self.en = key, zh, en

    def label(self, lang: str = "en") -> str:
        return labels.text(self.zh, self.en, lang)


class Effect(enum.Enum):
    """What sending a command does to the vehicle: decides retries and arming."""

    READ = "read"  # a query: safe to retry automatically
    WRITE = "write"  # changes stored state (variables, mode, position estimate)
    MOTION = "motion"  # can make the vehicle move (or stop moving)


class NavKind(enum.StrEnum):
    """The navigations a controller runs (one at a time); each has a cancel that STOP sends."""

    LASER = "laser"  # 0x16
    QR = "qr"  # 0xF0-0xF7
    MAGNETIC = "magnetic"  # 0xE0/0xE1
    ORDER = "order"  # 0xAE dispatch orders, cancelled by 0xB2


@dataclass(frozen=True)
class Navigation:
    """What a MOTION command does to the vehicle's navigation, declared with the command.

    - `code_field`: the request field whose code decides (0x16 ``operation``, 0xF0 ``control`` …);
      None: every send starts a navigation of `kind` (task uploads, 0xAE orders).
    - `starts` / `ends`: codes of `code_field` that start / end the navigation; other codes (pause,
      clear fault) change nothing — unless `others_end`, for tables whose spec says any code
      beyond the table cancels ("其他: 取消任务", §6.1).
    - `cancel`: the request body that cancels the `kind` navigation; set on the one command that
      is that navigation's STOP. For orders the navigation module adds the order and action ids.
    - `order_id`: where the body names its order (0xAE ``order_id``, 0xB2 ``params.order_id``).

    `kctool.protocol.navigation` derives motion effects and STOP's cancels from these.
    """

    kind: NavKind
    code_field: str | None = None
    starts: frozenset[int] = frozenset()
    ends: frozenset[int] = frozenset()
    others_end: bool = False
    cancel: Mapping[str, Any] | None = field(default=None, compare=False)
    order_id: str | None = None


@dataclass(frozen=True)
class Limits:
    """Limits the spec states in prose rather than in a field's range.

    - `segments`: most segments one task may have in all (0xF1 30, 0xF5/0xF6 2048, 0xF7 1392);
    - `segments_per_packet`: most segments in one datagram (0xF5 30, 0xF6 20; 0xF7: as many as
      fit in the data area);
    - `slots`: fixed slots of a table (0xB1: 8 subscriptions).
    """

    segments: int | None = None
    segments_per_packet: int | None = None
    slots: int | None = None


#: reply_hook(reply_body, request_body_or_None) -> (extra fields, diagnostics)
ReplyHook = Callable[[dict, "dict | None"], tuple[dict[str, Any], list]]


@dataclass(frozen=True)
class Command:
    code: int
    key: str  # snake_case English name, used by CLI and JSON ("run_status")
    group: ServiceGroup
    zh: str
    en: str
    request: cs.Struct | None  # None: the spec says 无 (no data)
    reply: cs.Struct | None
    effect: Effect
    section: str  # spec section, e.g. "5.5"
    help_en: str = ""
    help_zh: str = ""
    reply_hook: ReplyHook | None = field(default=None, compare=False)
    #: the simulator may push this reply unasked (0xB1 subscriptions)
    pushable: bool = False
    #: what this command does to navigation (MOTION commands), see `Navigation`
    navigation: Navigation | None = field(default=None, compare=False)
    limits: Limits = field(default_factory=lambda: Limits())
    #: zero bytes real controllers append after the reply table (0x17: 188-byte table, 192 sent;
    #: docs/protocol-notes.md finding 7). The encoder appends them; the decoder accepts the reply
    #: with or without them, silently when they are zero (non-zero: `reserved-nonzero`).
    reply_padding: int = 0

    @property
    def hex(self) -> str:
        return f"0x{self.code:02X}"

    def name(self, lang: str = "en") -> str:
        return labels.text(self.zh, self.en, lang)

    def help(self, lang: str = "en") -> str:
        return labels.text(self.help_zh, self.help_en, lang)

    def layout(self, message_type: int) -> cs.Struct | None:
        return self.request if message_type == 0 else self.reply


class Registry:
    """Commands by code, with lookup by code, hex text or key."""

    def __init__(self, commands: list[Command]) -> None:
        self._by_code: dict[int, Command] = {}
        self._by_key: dict[str, Command] = {}
        for c in commands:
            if c.code in self._by_code or c.key in self._by_key:
                raise ValueError(f"command {c.hex} / {c.key} declared twice")
            self._by_code[c.code] = c
            self._by_key[c.key] = c

    def __iter__(self) -> Iterator[Command]:
        return iter(sorted(self._by_code.values(), key=lambda c: (list(ServiceGroup).index(c.group), c.code)))

    def __len__(self) -> int:
        return len(self._by_code)

    def __contains__(self, code: int) -> bool:
        return code in self._by_code

    def get(self, code: int) -> Command | None:
        return self._by_code.get(code)

    def lookup(self, text: str | int) -> Command:
        """Find a command by code (0x17, "0x17", "17", "17h": hex, as the spec writes codes) or key."""
        if isinstance(text, int):
            cmd = self._by_code.get(text)
        else:
            t = text.strip().lower().replace("-", "_")
            cmd = self._by_key.get(t)
            if cmd is None:
                try:
                    code = int(t[:-1] if t.endswith("h") else t, 16)
                except ValueError:
                    code = None
                cmd = self._by_code.get(code) if code is not None else None
        if cmd is None:
            raise LocalProtocolError(f"unknown command {text!r}; `kctool commands` lists them")
        return cmd
