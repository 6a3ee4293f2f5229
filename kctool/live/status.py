"""What the session has seen of the vehicle: mode, localisation, task, battery, speed, blocked,
e-stop — taken from replies and pushes it already receives (0xAF, 0x17, 0x15, 0x1D, 0xF2, 0xE2).

`VehicleStatus.apply(packet, now)` updates the items the packet carries; each item keeps the
command it came from, so its label is that field's own registry label. Where a state needs
attention is read from the registry's labels too (no code is typed here).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from kctool.live.fields import read
from kctool.protocol import REGISTRY
from kctool.protocol.events import EMERGENCY_STOP_EVENTS, EVENT_LEVELS
from kctool.protocol.fieldpath import parse_path
from kctool.protocol.header import ExecCode
from kctool.protocol.meta import FieldMeta

#: stale after this many seconds without a new value (the strip greys it)
STALE_S = 2.0
#: battery below this fraction needs attention
BATTERY_LOW = 0.2
#: labels (English, from the registry) of states that are fine
_LOCALISED = ("succeeded", "done")
_CHARGING = ("yes", "charging", "full")
_ERROR = next(c.code for c in EVENT_LEVELS if c.en == "error")

ITEMS = ("mode", "localisation", "confidence", "task", "target", "battery", "charging", "speed",
         "blocked", "estop")

#: item → [(command key, field path, scale)]: the newest of them wins
SOURCES: dict[str, list[tuple[str, str, float]]] = {
    "mode": [("run_status", "mode", 1.0), ("agv_status", "running.work_mode", 1.0)],
    "localisation": [("run_status", "localisation_state", 1.0), ("magnetic_status", "localisation_state", 1.0)],
    "confidence": [("run_status", "confidence", 1.0), ("position", "confidence", 1.0),
                   ("agv_status", "location.confidence", 0.01)],
    "task": [("run_status", "task_status", 1.0), ("nav_status", "status", 1.0),
             ("qr_status", "run_status", 1.0), ("magnetic_status", "nav_status", 1.0)],
    "target": [("run_status", "target_id", 1.0), ("nav_status", "target_id", 1.0)],
    "battery": [("run_status", "battery", 1.0), ("agv_status", "battery.level", 1.0)],
    "charging": [("run_status", "charging", 1.0), ("agv_status", "battery.charge_state", 1.0)],
    "speed": [("run_status", "speed", 1.0), ("agv_status", "running.speed", 1.0)],
    "blocked": [("run_status", "blocked", 1.0)],
}


@dataclass
class Item:
    value: float
    meta: FieldMeta
    code: int  # the command it came from
    path: str
    time: float

    def choice_en(self) -> str:
        c = self.meta.choice(int(self.value)) if self.meta.choices else None
        return c.en if c is not None else ""

    def text(self, lang: str = "en") -> str:
        if self.meta.choices:
            c = self.meta.choice(int(self.value))
            return c.label(lang) if c else f"{int(self.value)}"
        return f"{self.value:g}"


def _meta(code: int, path: str) -> FieldMeta:
    from kctool.live.fields import field_of

    return field_of(code, path).meta


def _compile() -> dict[int, list[tuple[str, list, FieldMeta, float, str]]]:
    table: dict[int, list] = {}
    for item, sources in SOURCES.items():
        for key, path, scale in sources:
            cmd = REGISTRY.lookup(key)
            table.setdefault(cmd.code, []).append((item, parse_path(path), _meta(cmd.code, path), scale, path))
    return table


_TABLE = _compile()
_AGV = REGISTRY.lookup("agv_status").code


class VehicleStatus:
    """The newest value of each item, with its time (monotonic seconds) and source."""

    def __init__(self) -> None:
        self.items: dict[str, Item] = {}
        self.estop: list[int] = []  # e-stop event codes active in the newest 0xAF
        self.estop_time: float | None = None
        self.last_time: float | None = None

    def apply(self, packet: Any, now: float) -> bool:
        """Take what `packet` carries; True if it carried anything for the strip."""
        cmd = packet.command
        if cmd is None or packet.exec_code not in (ExecCode.OK, None) or not packet.is_reply:
            return False
        sources = _TABLE.get(cmd.code)
        if sources is None:
            return False
        body = packet.body
        took = False
        for item, parts, meta, scale, path in sources:
            v = read(body, parts)
            if v is None:
                continue
            self.items[item] = Item(v * scale, meta, cmd.code, path, now)
            took = True
        if cmd.code == _AGV:
            events = body.get("abnormal_events") if isinstance(body, dict) else None
            codes = [e.get("event_code") for e in events or [] if isinstance(e, dict)]
            self.estop = [c for c in codes if c in EMERGENCY_STOP_EVENTS]
            self.estop_time = now
            took = True
        if took:
            self.last_time = now
        return took

    def get(self, item: str) -> Item | None:
        return self.items.get(item)

    def age(self, now: float) -> float | None:
        return None if self.last_time is None else max(0.0, now - self.last_time)

    def stale(self, now: float, item: str | None = None) -> bool:
        t = self.last_time if item is None else (self.items[item].time if item in self.items else None)
        return t is None or now - t > STALE_S

    # what needs attention ------------------------------------------------------------------
    def not_localised(self) -> bool:
        it = self.items.get("localisation")
        return it is not None and it.choice_en() not in _LOCALISED

    def is_blocked(self) -> bool:
        it = self.items.get("blocked")
        return it is not None and it.value != 0

    def is_estop(self) -> bool:
        return bool(self.estop)

    def battery_low(self) -> bool:
        it = self.items.get("battery")
        return it is not None and it.value < BATTERY_LOW and not self.is_charging()

    def is_charging(self) -> bool:
        it = self.items.get("charging")
        return it is not None and it.choice_en() in _CHARGING and it.value != 0

    def attention(self) -> list[str]:
        out = []
        if self.is_estop():
            out.append("estop")
        if self.is_blocked():
            out.append("blocked")
        if self.not_localised():
            out.append("localisation")
        if self.battery_low():
            out.append("battery")
        return out


def error_level(level: int) -> bool:
    return level == _ERROR
