"""Magnetic navigation (0xE0 task, 0xE1 control, 0xE2 status).

A segment runs from its first tag to its last (tags between two segments are sent twice).
Where both tags are map points joined by a curve the vehicle drives that curve; otherwise it
drives the segment's length straight ahead, turning or crabbing as its motion code says.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from kctool.protocol.commands.magnetic import MagneticNavStatus
from kctool.sim.motion import Leg, line_leg, wrap
from kctool.sim.tasks.base import CANCELLED, COMPLETED, PAUSED, RUNNING, DriveTask, curve_legs

if TYPE_CHECKING:
    from kctool.sim.vehicle import Vehicle

# 0xE2 navigation status
IDLE, PAUSED_CODE, RUNNING_CODE, CANCELLED_CODE, DONE = MagneticNavStatus

_TURN_AFTER = {0x01: math.pi / 2, 0x02: -math.pi / 2, 0x04: math.pi / 2, 0x05: -math.pi / 2}
_TURN_BEFORE = {0x06: math.pi / 2, 0x07: -math.pi / 2, 0x08: math.pi / 2, 0x09: -math.pi / 2}
_BACKWARD = {0x03, 0x04, 0x05, 0x08, 0x09}
_CRAB = {0x0A: -math.pi / 2, 0x0B: math.pi / 2}


def segment_tags(body: dict) -> dict[int, list[int]]:
    tags: dict[int, list[int]] = {}
    for t in body.get("tagmarks", []):
        tags.setdefault(int(t["segment_id"]), []).append(int(t["tag_id"]))
    return tags


class MagneticTask(DriveTask):
    kind = "magnetic"

    def __init__(self, vehicle: Vehicle, body: dict) -> None:
        self.started = False
        super().__init__(vehicle, [], paused=True)
        self.stop_distance = float(body.get("stop_distance", 0.0))
        self.drive.extend(self._legs(body))

    def _legs(self, body: dict) -> list[Leg]:
        site = self.vehicle.site
        tags = segment_tags(body)
        v = self.vehicle
        x, y, h = v.pose
        legs: list[Leg] = []
        for lm in body.get("landmarks", []):
            sid = int(lm["segment_id"])
            seg_tags = tags.get(sid, [])
            start = seg_tags[0] if seg_tags else 0
            end = seg_tags[-1] if seg_tags else 0
            speed = lm.get("speed", 0) / 100.0 or site.default_speed()
            motion = (lm.get("motion_control") or {}).get("motion", 0)
            curves = site.curves_between(start, end) if start and end and start != end else []
            if curves:
                leg = curve_legs(site, curves[:1], speed=speed)[0]
                leg.start_id, leg.end_id, leg.path_id = start, end, sid
                end_pose = leg.pose_at(leg.length)
                x, y, h = end_pose
            else:
                h = wrap(h + _TURN_BEFORE.get(motion, 0.0))
                travel = h + (math.pi if motion in _BACKWARD else 0.0) + _CRAB.get(motion, 0.0)
                length = lm.get("length", 0) / 100.0
                x1, y1 = x + length * math.cos(travel), y + length * math.sin(travel)
                end_h = wrap(h + _TURN_AFTER.get(motion, 0.0))
                leg = line_leg(x, y, x1, y1, speed, heading=h, end_heading=end_h, start_id=start, end_id=end,
                               path_id=sid)
                x, y, h = x1, y1, end_h
            leg.tag["landmark"] = lm
            legs.append(leg)
        return legs

    @property
    def active(self) -> bool:
        return self.started and super().active

    def start(self) -> bool:
        if self.started:
            return self.resume()
        self.started = True
        self.state = RUNNING
        return True

    @property
    def nav_status(self) -> int:
        if not self.started:
            return IDLE
        return {RUNNING: RUNNING_CODE, PAUSED: PAUSED_CODE, CANCELLED: CANCELLED_CODE,
                COMPLETED: DONE}.get(self.state, IDLE)

    def segment(self) -> tuple[int, float, int]:
        """(segment id, distance from its start in cm, its start tag)."""
        d = self.drive
        if not d.legs:
            return 0, 0.0, 0
        if d.done:
            last = d.legs[-1]
            return last.path_id, last.length * 100.0, last.start_id
        return d.leg.path_id, d.s * 100.0, d.leg.start_id  # type: ignore[union-attr]
