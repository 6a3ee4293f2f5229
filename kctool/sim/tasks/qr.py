"""QR-code navigation tasks (0xF1/0xF5/0xF6/0xF7, controlled by 0xF0 or the 0xF7 control
field, reported by 0xF2/0xF8).

Each segment ends on a QR tag. Where the map has a point with that `qr_id` the vehicle
drives straight to it; otherwise it dead-reckons the segment's dx/dy (mm, map axes). The
heading at the segment's end is the segment's heading (0.1°).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from kctool.protocol.commands.qr import QrRunStatus
from kctool.sim.motion import Leg, line_leg, wrap
from kctool.sim.tasks.base import CANCELLED, COMPLETED, FAILED, PAUSED, RUNNING, DriveTask

if TYPE_CHECKING:
    from kctool.sim.vehicle import Vehicle

# 0xF2 / 0xF8 run status
S = QrRunStatus
QR_DONE, QR_RUNNING, QR_PAUSED, QR_TOO_MANY, QR_OFF_TAG = S.DONE, S.RUNNING, S.PAUSED, S.TOO_MANY, S.OFF_TAG
QR_DOWNLOAD_FAILED, QR_BAD_TASK, QR_IDLE = S.DOWNLOAD_FAILED, S.BAD_TASK, S.IDLE


class QrTask(DriveTask):
    kind = "qr"

    def __init__(self, vehicle: Vehicle, segments: list[dict], *, source: int, task_sequence: int = 0,
                 path_sequence: int = 0) -> None:
        self.started = False
        self.source = source
        self.task_sequence = task_sequence
        self.traffic_control = False
        self.passes = 0
        self.waiting_tag = 0
        self._blocking: list = []
        self.start_tag = vehicle.last_tag_id
        super().__init__(vehicle, [], paused=True)
        # legs run between map point ids (what 0x15/0x17/0xAF report); tags are read off the segments
        self._end = (vehicle.pose.x, vehicle.pose.y, vehicle.pose.angle, vehicle.point_id)
        self.add_segments(segments, path_sequence)
        for seg in segments:
            for act in seg.get("actions", []):
                vehicle.actions.announce(act.get("action", {}))

    # -- building ----------------------------------------------------------------------------
    def add_segments(self, segments: list[dict], path_sequence: int = 0) -> None:
        """One straight leg per segment (a long task's last packet builds thousands at once,
        before its reply: lookups bound once)."""
        site = self.vehicle.site
        by_tag, default_speed = site.points_by_tag, site.default_speed()
        radians = math.radians
        x0, y0, h0, point0 = self._end
        legs: list[Leg] = []
        for seg in segments:
            get = seg.get
            p = by_tag.get(int(get("end_tag_id", 0)))
            if p is not None:
                x1, y1, point1 = p.x, p.y, p.id
            else:  # a tag the map does not know: drive the offsets, on no map point
                x1, y1, point1 = x0 + get("dx", 0) / 1000.0, y0 + get("dy", 0) / 1000.0, 0
            speed = get("speed", 0) / 100.0 or default_speed
            end_h = wrap(radians(get("heading", 0) / 10.0))
            legs.append(line_leg(x0, y0, x1, y1, speed, end_heading=end_h, start_id=point0, end_id=point1,
                                 path_id=int(get("segment_id", 0)),
                                 tag={"segment": seg, "path_sequence": path_sequence}))
            x0, y0, h0, point0 = x1, y1, end_h, point1
        self._end = (x0, y0, h0, point0)
        self.drive.extend(legs)
        if self.state == COMPLETED and legs:  # spliced onto a finished task: carry on
            self.state = RUNNING

    # -- control -----------------------------------------------------------------------------
    @property
    def active(self) -> bool:
        return self.started and super().active

    def start(self, traffic_control: bool = False) -> bool:
        if self.started and self.active:
            return self.resume() or True
        if self.state in (CANCELLED, FAILED, COMPLETED) and self.started:
            return False
        self.started = True
        self.state = RUNNING
        self.traffic_control = traffic_control
        return True

    def resume(self) -> bool:
        self.waiting_tag = 0
        return super().resume()

    def allow_pass(self) -> None:
        self.passes += 1

    # -- hooks -------------------------------------------------------------------------------
    def can_enter(self, index: int) -> bool:
        if not self.traffic_control:
            return True
        if self.passes > 0:
            self.passes -= 1
            return True
        self.holding = "traffic"
        return False

    def _run_actions(self, seg: dict, order: int) -> None:
        if seg.get("action_order", 0) != order:
            return
        for act in seg.get("actions", []):
            ra = self.vehicle.run_action(act.get("action", {}))
            if act.get("blocking") or seg.get("action_mode", 1) == 0:
                self._blocking.append(ra)

    def on_enter(self, index: int) -> None:
        self._run_actions(self.drive.legs[index].tag["segment"], 0)

    def on_arrive(self, index: int) -> None:
        leg = self.drive.legs[index]
        seg = leg.tag["segment"]
        self.vehicle.last_tag_id = int(seg.get("end_tag_id", 0))
        end = leg.pose_at(leg.length)
        self.vehicle.last_tag_xy = (end.x, end.y)
        self._run_actions(seg, 1)
        if seg.get("stop"):
            self.state = PAUSED
            self.waiting_tag = self.vehicle.last_tag_id

    def waiting(self) -> bool:
        self._blocking = [ra for ra in self._blocking if ra in self.vehicle.actions.running]
        return bool(self._blocking)

    # -- reporting ---------------------------------------------------------------------------
    @property
    def run_status(self) -> int:
        if not self.started:
            return QR_IDLE
        return {RUNNING: QR_RUNNING, PAUSED: QR_PAUSED, COMPLETED: QR_DONE, CANCELLED: QR_IDLE,
                FAILED: QR_BAD_TASK}[self.state]

    @property
    def path_sequence(self) -> int:
        leg = self.drive.leg or (self.drive.legs[-1] if self.drive.legs else None)
        return leg.tag.get("path_sequence", 0) if leg else 0
