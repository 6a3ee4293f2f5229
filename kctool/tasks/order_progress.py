"""What a 0xAF AGV status says about one dispatch order (Qt-free, so it is tested alone).

`read_progress(body, order_id)` turns a decoded 0xAF reply body into a `Progress`: the AGV
state, the last point/path passed, the order's points and paths still to go (task.points /
task.paths), action states by action id, and abnormal events with their labels.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from kctool.protocol import labels
from kctool.protocol.commands.dispatch import ActionState, ActionStatus, AgvState, RunningStatus
from kctool.protocol.events import describe_event
from kctool.protocol.schema import schema_of

AGV_IDLE = int(AgvState.IDLE)


def _label_table(layout, name: str) -> dict[int, tuple[str, str]]:
    """code → (zh, en) of an enumerated field, from the protocol schema (never retyped)."""
    f = next(f for f in schema_of(layout).fields if f.name == name)
    return {c.code: (c.zh, c.en) for c in (f.meta.choices or ())}


AGV_STATES = _label_table(RunningStatus, "agv_state")
ACTION_STATES = _label_table(ActionStatus, "state")
ACTION_FINISHED, ACTION_FAILED, ACTION_CANCELLED = (int(s) for s in (ActionState.FINISHED, ActionState.FAILED,
                                                                     ActionState.CANCELLED))


def label(table: dict[int, tuple[str, str]], code: int, lang: str = "en") -> str:
    zh_en = table.get(code)
    if zh_en is None:
        return f"0x{code:02X}"
    return labels.text(*zh_en, lang)


@dataclass
class Progress:
    """One 0xAF reply read for the order `order_id` (None: whatever the vehicle runs)."""

    agv_state: int
    order_id: int
    task_key: int
    last_point_id: int
    last_path_id: int
    point_sequence: int
    #: (sequence, id) still to go, as the vehicle reports them
    points_to_go: list[tuple[int, int]] = field(default_factory=list)
    paths_to_go: list[tuple[int, int]] = field(default_factory=list)
    #: action id → state code (0 waiting … 6 paused)
    actions: dict[int, int] = field(default_factory=dict)
    #: (event code, level, label)
    events: list[tuple[int, int, str]] = field(default_factory=list)
    #: True when the report concerns the order asked about
    ours: bool = True

    @property
    def done(self) -> bool:
        """The order has nothing left to go and the vehicle is idle."""
        return self.ours and self.agv_state == AGV_IDLE and not self.points_to_go and not self.paths_to_go

    def passed(self, sequence: int) -> bool:
        """Whether the row with this sequence number is behind the vehicle."""
        if not self.ours:
            return False
        if self.done:
            return True
        pending = [s for s, _ in self.points_to_go] + [s for s, _ in self.paths_to_go]
        return bool(pending) and sequence < min(pending)


def read_progress(body: dict[str, Any], order_id: int | None = None, lang: str = "en") -> Progress:
    loc, run, task = body.get("location", {}), body.get("running", {}), body.get("task", {})
    vehicle_order = int(task.get("order_id", 0))
    return Progress(
        agv_state=int(run.get("agv_state", 0)),
        order_id=vehicle_order,
        task_key=int(task.get("task_key", 0)),
        last_point_id=int(loc.get("last_point_id", 0)),
        last_path_id=int(loc.get("last_path_id", 0)),
        point_sequence=int(loc.get("point_sequence", 0)),
        points_to_go=[(int(p["sequence"]), int(p["id"])) for p in task.get("points", [])],
        paths_to_go=[(int(p["sequence"]), int(p["id"])) for p in task.get("paths", [])],
        actions={int(a["action_id"]): int(a["state"]) for a in body.get("actions", []) if a.get("action_id")},
        events=[(int(e["event_code"]), int(e.get("level", 0)), describe_event(int(e["event_code"]), lang))
                for e in body.get("abnormal_events", []) if e.get("event_code")],
        ours=order_id is None or vehicle_order == order_id,
    )
