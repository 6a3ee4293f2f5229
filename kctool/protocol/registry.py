"""The command registry: every UDP 2.0 command, declared once.

A `Command` ties a command code to its service group, its names and its request and reply
layouts. Everything that speaks the protocol (codec, session, simulator, GUI forms, CLI,
exporters) looks commands up here; nothing else declares a layout.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import construct as cs

from kctool.errors import LocalProtocolError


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
        return self.zh if lang == "zh" else self.en


class Effect(enum.Enum):
    """What sending a command does to the vehicle: decides retries and arming."""

    READ = "read"  # a query: safe to retry automatically
    WRITE = "write"  # changes stored state (variables, mode, position estimate)
    MOTION = "motion"  # can make the vehicle move (or stop moving)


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

    @property
    def hex(self) -> str:
        return f"0x{self.code:02X}"

    def name(self, lang: str = "en") -> str:
        return self.zh if lang == "zh" else self.en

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
