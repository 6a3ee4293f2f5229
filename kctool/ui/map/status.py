"""What the map shows of a vehicle, read from decoded reply bodies. Qt-free.

`read_status(command_code, body)` understands:

* 0x15 position: x, y, angle, confidence;
* 0x17 run status: x, y, angle, confidence (0..1), task_status, target_id;
* 0x1D navigation status: passed_points / remaining_points (0 marks an unused slot);
* 0xAF AGV status: location {x, y, theta, last_point_id, confidence (%)}, task {points}.

Confidence is always handed on as a fraction 0..1 (the 0xAF percent is divided by 100; a
0x15 value above 1 is taken as percent too).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from kctool.protocol.commands.laser import TASK_STATUS

POSITION, NAVIGATE_STATUS, RUN_STATUS, AGV_STATUS = 0x15, 0x1D, 0x17, 0xAF
#: The commands `read_status` understands.
STATUS_COMMANDS = (POSITION, RUN_STATUS, NAVIGATE_STATUS, AGV_STATUS)


@dataclass(frozen=True, slots=True)
class StatusUpdate:
    """`pose` (x, y, theta) or None; `route` (passed ids, remaining ids) or None."""

    pose: tuple[float, float, float] | None = None
    confidence: float | None = None
    task_status: int | None = None
    target_id: int | None = None
    route: tuple[tuple[int, ...], tuple[int, ...]] | None = None


def _ids(values: Sequence[Any] | None) -> tuple[int, ...]:
    return tuple(int(v) for v in (values or ()) if int(v) != 0)


def _fraction(value: Any) -> float | None:
    if value is None:
        return None
    v = float(value)
    return v / 100.0 if v > 1.0 else v


def read_status(command_code: int, body: Mapping[str, Any]) -> StatusUpdate:
    """Raises ValueError for a command this module does not read."""
    if command_code == POSITION:
        return StatusUpdate(pose=(float(body["x"]), float(body["y"]), float(body["angle"])),
                            confidence=_fraction(body.get("confidence")))
    if command_code == RUN_STATUS:
        return StatusUpdate(pose=(float(body["x"]), float(body["y"]), float(body["angle"])),
                            confidence=_fraction(body.get("confidence")),
                            task_status=body.get("task_status"),
                            target_id=body.get("target_id") or None)
    if command_code == NAVIGATE_STATUS:
        return StatusUpdate(route=(_ids(body.get("passed_points")),
                                   _ids(body.get("remaining_points"))),
                            task_status=body.get("status"),
                            target_id=body.get("target_id") or None)
    if command_code == AGV_STATUS:
        loc = body.get("location") or {}
        task = body.get("task") or {}
        pose = None
        if loc:
            pose = (float(loc["x"]), float(loc["y"]), float(loc["theta"]))
        conf = loc.get("confidence")
        remaining = tuple(int(p["id"]) for p in sorted(task.get("points") or (),
                                                       key=lambda p: p.get("sequence", 0))
                          if int(p["id"]) != 0)
        last = int(loc.get("last_point_id") or 0)
        route = ((last,) if last else (), remaining) if (remaining or last) else None
        return StatusUpdate(pose=pose, confidence=None if conf is None else float(conf) / 100.0,
                            route=route)
    raise ValueError(f"0x{command_code:02X} carries no vehicle position or route")


def task_status_text(code: int | None, lang: str = "en") -> str:
    """The spec's name of a 0x17/0x1D task status, in "en" or "zh"; "" for None."""
    if code is None:
        return ""
    for choice in TASK_STATUS:
        if choice.code == code:
            return choice.label(lang)
    return f"status {code}"
