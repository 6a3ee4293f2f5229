"""The motion planner: a drive is a list of legs; given how far along it the vehicle is,
it says where the vehicle is. No time and no state machine here — the tasks decide when to
move and how fast, this module only turns distance into pose.

A leg is either a stretch of a map curve (driven at the curve's speed, the body heading
following the curve's posture) or a straight line between two coordinates (QR and magnetic
segments without a map counterpart, free navigation, getting onto the path network).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from kctool.maps import Curve, Pose
from kctool.maps.geometry import POSTURE_OFFSET, Shape, body_heading


def wrap(angle: float) -> float:
    """An angle folded into [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


@dataclass
class Leg:
    """One stretch of a drive. `start_id`/`end_id` are the ids the task reports (map point
    ids, QR tag ids, magnetic tag ids; 0 when there is none); `path_id` likewise."""

    length: float
    speed: float
    start_id: int = 0
    end_id: int = 0
    path_id: int = 0
    #: the task's own bookkeeping for this leg (order sequence numbers, segment index …)
    tag: dict = field(default_factory=dict)

    def pose_at(self, s: float) -> Pose:  # pragma: no cover - abstract
        raise NotImplementedError


@dataclass
class CurveLeg(Leg):
    """Along a map curve from arc length `s0` to `s1` (s0 < s1)."""

    shape: Shape | None = None
    curve: Curve | None = None
    curve_index: int = -1
    s0: float = 0.0
    #: overrides the curve's posture: "forward", "backward", "leftward", "rightward"
    posture: str | None = None
    #: a fixed map heading (rad) overriding posture and curve (0xAE fix_angle_mode 1)
    fixed_heading: float | None = None

    def pose_at(self, s: float) -> Pose:
        assert self.shape is not None and self.curve is not None
        x, y, travel = self.shape.point_at(self.s0 + min(max(s, 0.0), self.length))
        if self.fixed_heading is not None:
            heading = self.fixed_heading
        elif self.posture is not None:
            heading = wrap(travel + POSTURE_OFFSET.get(self.posture, 0.0))
        else:
            heading = body_heading(self.curve, travel)
        return Pose(x, y, heading)


@dataclass
class LineLeg(Leg):
    """A straight line; the body keeps `heading` (None: faces the way of travel, or keeps
    `posture_offset` to it)."""

    x0: float = 0.0
    y0: float = 0.0
    x1: float = 0.0
    y1: float = 0.0
    heading: float | None = None
    posture_offset: float = 0.0
    #: heading at the end of the leg (QR segments give one); None: unchanged
    end_heading: float | None = None

    def pose_at(self, s: float) -> Pose:
        f = 0.0 if self.length <= 0 else min(max(s / self.length, 0.0), 1.0)
        x = self.x0 + (self.x1 - self.x0) * f
        y = self.y0 + (self.y1 - self.y0) * f
        if f >= 1.0 and self.end_heading is not None:
            return Pose(x, y, self.end_heading)
        if self.heading is not None:
            h = self.heading
        else:
            h = wrap(math.atan2(self.y1 - self.y0, self.x1 - self.x0) + self.posture_offset)
        return Pose(x, y, h)


def line_leg(x0: float, y0: float, x1: float, y1: float, speed: float, *, heading: float | None = None,
             end_heading: float | None = None, start_id: int = 0, end_id: int = 0, path_id: int = 0,
             tag: dict | None = None, posture_offset: float = 0.0) -> LineLeg:
    """A straight leg; one of no length turns on the spot to `end_heading`. (One positional
    call into the dataclass: a long QR task's last packet builds thousands before its reply.)"""
    length = math.hypot(x1 - x0, y1 - y0)
    if heading is None and length < 1e-9:
        heading, end_heading = end_heading or 0.0, None
    return LineLeg(length, speed, start_id, end_id, path_id, {} if tag is None else tag, x0, y0, x1, y1, heading,
                   posture_offset, end_heading)


class Drive:
    """Progress along a list of legs: the leg being driven and the distance into it."""

    def __init__(self, legs: list[Leg] | None = None) -> None:
        self.legs: list[Leg] = list(legs or [])
        self.index = 0
        self.s = 0.0

    @property
    def done(self) -> bool:
        return self.index >= len(self.legs)

    @property
    def leg(self) -> Leg | None:
        return None if self.done else self.legs[self.index]

    def extend(self, legs: list[Leg]) -> None:
        self.legs.extend(legs)

    def truncate_after_current(self) -> None:
        """Drop every leg after the one being driven (stop at the next point)."""
        del self.legs[self.index + 1:]

    def pose(self) -> Pose | None:
        if not self.legs:
            return None
        if self.done:
            last = self.legs[-1]
            return last.pose_at(last.length)
        return self.legs[self.index].pose_at(self.s)

    def move(self, distance: float) -> tuple[float, bool]:
        """Advance up to `distance` metres within the current leg; returns (moved, reached
        the leg's end)."""
        leg = self.leg
        if leg is None:
            return 0.0, False
        room = leg.length - self.s
        if distance >= room - 1e-9:
            self.s = leg.length
            return max(room, 0.0), True
        self.s += distance
        return distance, False

    def next_leg(self) -> None:
        self.index += 1
        self.s = 0.0

    @property
    def total_length(self) -> float:
        return sum(leg.length for leg in self.legs)

    @property
    def distance_done(self) -> float:
        return sum(leg.length for leg in self.legs[:self.index]) + (0.0 if self.done else self.s)

    def lookahead(self, distance: float, step: float = 0.25) -> list[Pose]:
        """Poses from here to `distance` metres ahead (for obstacle checks)."""
        out: list[Pose] = []
        i, s, left = self.index, self.s, distance
        while i < len(self.legs) and left > 0:
            leg = self.legs[i]
            while s <= leg.length and left > 0:
                out.append(leg.pose_at(s))
                s += step
                left -= step
            i, s = i + 1, 0.0
        return out
