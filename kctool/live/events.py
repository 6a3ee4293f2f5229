"""0xAF abnormal events as they appear and clear, with their meanings from the registry.

`EventLog.update(events, now, wall)` takes the ``abnormal_events`` list of each 0xAF (reply or
push): a code not active before opens an `Occurrence` (its count is how often that code has
appeared), a code no longer listed closes it. `new_errors` of the last update tell the status
strip to flash.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from typing import Any

from kctool.protocol import REGISTRY
from kctool.protocol.events import EVENT_LEVELS, describe_event
from kctool.protocol.header import ExecCode

_AGV = REGISTRY.lookup("agv_status").code
_ERROR = next(c.code for c in EVENT_LEVELS if c.en == "error")
CSV_FIELDS = ("appeared", "cleared", "code", "level", "meaning_zh", "meaning_en", "count")


def level_text(level: int, lang: str = "en") -> str:
    for c in EVENT_LEVELS:
        if c.code == level:
            return c.label(lang)
    return str(level)


@dataclass
class Occurrence:
    code: int
    level: int
    appeared: float  # monotonic seconds
    appeared_wall: float
    count: int  # the how-many-th appearance of this code
    cleared: float | None = None
    cleared_wall: float | None = None

    @property
    def active(self) -> bool:
        return self.cleared is None

    @property
    def is_error(self) -> bool:
        return self.level == _ERROR

    def meaning(self, lang: str = "en") -> str:
        return describe_event(self.code, lang)

    @property
    def code_text(self) -> str:
        return f"0x{self.code:04X}"


class EventLog:
    """Every occurrence seen, oldest first; at most `limit` kept (the oldest cleared go first)."""

    def __init__(self, limit: int = 10_000) -> None:
        self.limit = limit
        self.occurrences: list[Occurrence] = []
        self.active: dict[int, Occurrence] = {}
        self.counts: dict[int, int] = {}
        self.new_errors: list[Occurrence] = []
        self.changed: list[Occurrence] = []

    def feed(self, packet: Any, now: float, wall: float) -> bool:
        """Take a decoded 0xAF; True if anything appeared or cleared."""
        cmd = packet.command
        if cmd is None or cmd.code != _AGV or packet.exec_code not in (ExecCode.OK, None) or not packet.is_reply:
            return False
        body = packet.body if isinstance(packet.body, dict) else {}
        events = body.get("abnormal_events")
        if not isinstance(events, list):
            return False
        pairs = []
        for e in events:
            if isinstance(e, dict) and isinstance(e.get("event_code"), int) and e["event_code"]:
                pairs.append((e["event_code"], int(e.get("level") or 0)))
        return self.update(pairs, now, wall)

    def update(self, events: list[tuple[int, int]], now: float, wall: float) -> bool:
        self.new_errors = []
        self.changed = []
        seen = {}
        for code, level in events:
            seen.setdefault(code, level)
        for code, occ in list(self.active.items()):
            if code not in seen:
                occ.cleared, occ.cleared_wall = now, wall
                del self.active[code]
                self.changed.append(occ)
        for code, level in seen.items():
            occ = self.active.get(code)
            if occ is not None and occ.level == level:
                continue
            if occ is not None:  # its level changed: the old one ends here
                occ.cleared, occ.cleared_wall = now, wall
                self.changed.append(occ)
            self.counts[code] = self.counts.get(code, 0) + 1
            occ = Occurrence(code, level, now, wall, self.counts[code])
            self.active[code] = occ
            self.occurrences.append(occ)
            self.changed.append(occ)
            if occ.is_error:
                self.new_errors.append(occ)
        self._trim()
        return bool(self.changed)

    def _trim(self) -> None:
        extra = len(self.occurrences) - self.limit
        if extra <= 0:
            return
        drop = {id(o) for o in self.occurrences if not o.active}
        kept = []
        for o in self.occurrences:
            if extra > 0 and id(o) in drop:
                extra -= 1
                continue
            kept.append(o)
        self.occurrences = kept

    def clear(self) -> None:
        """Forget cleared occurrences (active ones stay listed)."""
        self.occurrences = [o for o in self.occurrences if o.active]

    def csv_text(self, time_text) -> str:
        """The list as CSV (UTF-8 with BOM when written); `time_text(wall)` formats times."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\r\n")
        w.writerow(CSV_FIELDS)
        for o in self.occurrences:
            w.writerow([time_text(o.appeared_wall), "" if o.cleared_wall is None else time_text(o.cleared_wall),
                        o.code_text, level_text(o.level, "en"), o.meaning("zh"), o.meaning("en"), o.count])
        return "\ufeff" + buf.getvalue()
