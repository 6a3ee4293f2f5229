"""Running actions of the action set (0xAE point/path actions, 0xB2 instant actions, QR
turntable actions): each takes a while, has a state for 0xAF, and may stop the vehicle.

The effect of a finished action (fork height, loads) is applied by the owner through
`on_finish`; this module only keeps time and states.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

from kctool.protocol import actions as A
from kctool.protocol.commands.dispatch import ActionState

WAITING, INITIALISING, RUNNING, FINISHED, FAILED, CANCELLED, PAUSED = ActionState
#: How many action states 0xAF reports (most recent last).
REPORTED = 16
FORK_SPEED = 0.2  # m/s
TRAY_TIME = 2.0
DEFAULT_TIME = 1.0


def action_duration(action: dict, fork_height: float = 0.0) -> float:
    """Simulated seconds an action takes."""
    kind = action.get("action_type")
    params = action.get("params") if isinstance(action.get("params"), dict) else {}
    if kind in (A.PAUSE, A.RESUME, A.CANCEL):
        return 0.0
    if kind == A.FORK_LIFT:
        h = float(params.get("height", 0.0) or 0.0)
        target = h if params.get("height_mode") == 1 else fork_height + (h if params.get("move", 1) != 2 else -h)
        return max(DEFAULT_TIME, abs(target - fork_height) / FORK_SPEED)
    if kind == A.TRAY_LIFT:
        return TRAY_TIME
    return DEFAULT_TIME


@dataclass
class RunningAction:
    action: dict
    remaining: float
    state: int = RUNNING
    on_done: Callable[[RunningAction], None] | None = field(default=None, repr=False)

    @property
    def action_id(self) -> int:
        return int(self.action.get("action_id", 0))

    @property
    def stops_motion(self) -> bool:
        """Execution modes 1 and 2 do not allow movement while the action runs."""
        return self.action.get("exec_mode", 0) in (1, 2) and self.state in (RUNNING, PAUSED)


class ActionRunner:
    def __init__(self, on_finish: Callable[[dict], None]) -> None:
        self._on_finish = on_finish
        self.running: list[RunningAction] = []
        self.states: OrderedDict[int, int] = OrderedDict()

    def _set(self, action_id: int, state: int) -> None:
        if not action_id:
            return
        self.states[action_id] = state
        self.states.move_to_end(action_id)
        while len(self.states) > REPORTED:
            self.states.popitem(last=False)

    def announce(self, action: dict) -> None:
        """A received action that will run later (state 0 waiting)."""
        self._set(int(action.get("action_id", 0)), WAITING)

    def start(self, action: dict, duration: float,
              on_done: Callable[[RunningAction], None] | None = None) -> RunningAction:
        ra = RunningAction(action, duration, RUNNING, on_done)
        self._set(ra.action_id, RUNNING)
        self.running.append(ra)
        if duration <= 0:
            self._finish(ra)
        return ra

    def _finish(self, ra: RunningAction) -> None:
        if ra in self.running:
            self.running.remove(ra)
        ra.state = FINISHED
        self._set(ra.action_id, FINISHED)
        self._on_finish(ra.action)
        if ra.on_done:
            ra.on_done(ra)

    def advance(self, dt: float) -> None:
        for ra in list(self.running):
            if ra.state != RUNNING:
                continue
            ra.remaining -= dt
            if ra.remaining <= 1e-9:
                self._finish(ra)

    @property
    def busy(self) -> bool:
        return bool(self.running)

    @property
    def blocks_motion(self) -> bool:
        return any(ra.stops_motion for ra in self.running)

    def pause_all(self) -> None:
        for ra in self.running:
            ra.state = PAUSED
            self._set(ra.action_id, PAUSED)

    def resume_all(self) -> None:
        for ra in self.running:
            if ra.state == PAUSED:
                ra.state = RUNNING
                self._set(ra.action_id, RUNNING)

    def cancel_all(self, waiting_too: bool = True) -> None:
        for ra in self.running:
            self._set(ra.action_id, CANCELLED)
        self.running.clear()
        if waiting_too:
            for aid, st in list(self.states.items()):
                if st == WAITING:
                    self.states[aid] = CANCELLED

    def report(self) -> list[dict]:
        return [{"action_id": aid, "state": st} for aid, st in self.states.items()]
