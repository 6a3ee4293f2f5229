"""Laser navigation (0x16): to a point, to a point on a path, along a specified path, free
navigation to a coordinate; reported by 0x17 / 0x1D with the spec's task status codes."""

from __future__ import annotations

from typing import TYPE_CHECKING

from kctool.protocol.commands.laser import TaskStatus
from kctool.sim.motion import Leg
from kctool.sim.tasks.base import CANCELLED, COMPLETED, FAILED, PAUSED, DriveTask

if TYPE_CHECKING:
    from kctool.sim.vehicle import Vehicle

# 0x17 / 0x1D task status
NONE, WAITING, HEADING, PAUSED_CODE, DONE, FAILED_CODE, EXITED = tuple(TaskStatus)[:7]


class LaserNav(DriveTask):
    kind = "laser"

    def __init__(self, vehicle: Vehicle, legs: list[Leg], *, target_id: int, traffic_control: bool = False,
                 paused: bool = False, start_id: int = 0) -> None:
        super().__init__(vehicle, legs, paused=paused)
        self.target_id = target_id
        self.traffic_control = traffic_control
        self._start_id = start_id

    def start_point_id(self) -> int:
        return self._start_id or super().start_point_id()

    def can_enter(self, index: int) -> bool:
        if not self.traffic_control:
            return True
        leg = self.drive.legs[index]
        if self.vehicle.traffic.admit(leg.path_id, leg.end_id):
            return True
        self.holding = "traffic"
        return False

    def on_cancel(self) -> None:
        self.vehicle.traffic.clear()

    @property
    def status_code(self) -> int:
        if self.state == PAUSED:
            return PAUSED_CODE
        return {COMPLETED: DONE, FAILED: FAILED_CODE, CANCELLED: NONE}.get(self.state, HEADING)


class FailedNav:
    """A navigation request that could not even start (unknown or unreachable target):
    0x17/0x1D report status 5 until the next task."""

    kind = "laser"
    active = False
    status_code = FAILED_CODE
    holding = ""

    def __init__(self, target_id: int, start_id: int) -> None:
        self.target_id = target_id
        self._start = start_id

    def where(self) -> tuple[int, int]:
        return self._start, 0

    def passed_ids(self) -> list[int]:
        return []

    def remaining_ids(self) -> list[int]:
        return []

    def step(self, dt: float, speed_scale: float) -> float:
        return 0.0
