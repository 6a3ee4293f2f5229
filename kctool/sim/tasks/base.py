"""The common life of a navigation task: drive legs in order, wait at gates (traffic,
blocking actions, stop flags), pause, resume, cancel, complete.

Subclasses decide what a gate is (`can_enter`), what happens on entering a leg
(`on_enter`) and on reaching its end (`on_arrive`), and what they report.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kctool.sim.motion import CurveLeg, Drive, Leg

if TYPE_CHECKING:
    from kctool.sim.sitemap import SiteView
    from kctool.sim.vehicle import Vehicle

RUNNING, PAUSED, COMPLETED, FAILED, CANCELLED = "running", "paused", "completed", "failed", "cancelled"


class DriveTask:
    kind = "task"

    def __init__(self, vehicle: Vehicle, legs: list[Leg], *, paused: bool = False) -> None:
        self.vehicle = vehicle
        self.drive = Drive(legs)
        self.state = PAUSED if paused else RUNNING
        self.pause_at_next = False
        self.cancel_at_next = False
        self._entered = -1
        #: why the vehicle is standing still although running ("traffic", "action", …)
        self.holding = ""

    # -- state -------------------------------------------------------------------------------
    @property
    def active(self) -> bool:
        """Running or paused (not finished, failed or cancelled)."""
        return self.state in (RUNNING, PAUSED)

    def pause(self, *, at_next_point: bool = False) -> bool:
        if not self.active:
            return False
        if at_next_point and self.drive.s > 0:
            self.pause_at_next = True
        else:
            self.state = PAUSED
        return True

    def resume(self) -> bool:
        if self.state != PAUSED and not self.pause_at_next:
            return False
        self.pause_at_next = False
        self.state = RUNNING
        return True

    def cancel(self, *, at_next_point: bool = False) -> bool:
        if not self.active:
            return False
        if at_next_point and self.drive.s > 0 and self.state == RUNNING:
            self.cancel_at_next = True
            return True
        self.state = CANCELLED
        self.vehicle.actions.cancel_all()
        self.on_cancel()
        return True

    def fail(self) -> None:
        self.state = FAILED

    # -- hooks -------------------------------------------------------------------------------
    def can_enter(self, index: int) -> bool:
        return True

    def on_enter(self, index: int) -> None:
        pass

    def on_arrive(self, index: int) -> None:
        pass

    def waiting(self) -> bool:
        """True while the task holds the vehicle for its own reasons (actions at a point)."""
        return False

    def on_complete(self) -> None:
        pass

    def on_cancel(self) -> None:
        pass

    # -- driving -----------------------------------------------------------------------------
    def step(self, dt: float, speed_scale: float) -> float:
        """Drive for `dt` simulated seconds at `speed_scale` × the legs' speeds; returns the
        distance covered (m)."""
        moved_total = 0.0
        t = dt
        guard = 0
        while self.state == RUNNING and guard < 10000:
            guard += 1
            self.holding = ""
            if self.waiting():
                self.holding = "task"
                break
            if self.vehicle.actions.blocks_motion:
                self.holding = "action"
                break
            if self.drive.done:
                self.state = COMPLETED
                self.on_complete()
                break
            i = self.drive.index
            if self._entered < i:
                if not self.can_enter(i):
                    self.holding = self.holding or "gate"
                    break
                self._entered = i
                self.on_enter(i)
                continue
            if t <= 1e-12:
                break
            leg = self.drive.leg
            assert leg is not None
            v = leg.speed * speed_scale
            if v <= 0:
                self.holding = "stopped"
                break
            moved, reached = self.drive.move(v * t)
            moved_total += moved
            t = max(0.0, t - moved / v)
            if reached:
                self.drive.next_leg()
                self.on_arrive(i)
                if self.cancel_at_next:
                    self.cancel_at_next = False
                    self.cancel()
                    break
                if self.pause_at_next:
                    self.pause_at_next = False
                    self.state = PAUSED
        return moved_total

    # -- where -------------------------------------------------------------------------------
    def where(self) -> tuple[int, int]:
        """(point id the vehicle stands on or 0, path id it is on or 0)."""
        d = self.drive
        if not d.legs:
            return self.start_point_id(), 0
        if d.done:
            last = d.legs[-1]
            return (last.end_id, 0) if last.end_id else (0, last.path_id)
        if d.s <= 1e-9:
            return d.leg.start_id, 0  # type: ignore[union-attr]
        return 0, d.leg.path_id  # type: ignore[union-attr]

    def start_point_id(self) -> int:
        return self.drive.legs[0].start_id if self.drive.legs else 0

    def passed_ids(self) -> list[int]:
        d = self.drive
        if not d.legs:
            return [self.start_point_id()] if self.start_point_id() else []
        return [d.legs[0].start_id] + [leg.end_id for leg in d.legs[:d.index]]

    def remaining_ids(self) -> list[int]:
        return [leg.end_id for leg in self.drive.legs[self.drive.index:]]


def curve_legs(site: SiteView, curve_indices: list[int], *, speed: float = 0.0,
               posture: str | None = None, speed_scale: float = 1.0) -> list[Leg]:
    """A CurveLeg per map curve; `speed` > 0 caps the curve's own speed."""
    out: list[Leg] = []
    for ci in curve_indices:
        c = site.site.curves[ci]
        shape = site.geometry.shape(ci)
        v = site.curve_speed(c)
        if speed > 0:
            v = min(v, speed)
        out.append(CurveLeg(length=shape.length, speed=v * speed_scale, start_id=c.start_id, end_id=c.end_id,
                            path_id=c.id, shape=shape, curve=c, curve_index=ci, posture=posture))
    return out


def partial_curve_leg(site: SiteView, ci: int, s0: float, s1: float, **kw) -> CurveLeg:
    """A CurveLeg from arc length s0 to s1 of one curve; start/end ids are 0 for ends that are
    not the curve's own points."""
    c = site.site.curves[ci]
    shape = site.geometry.shape(ci)
    return CurveLeg(length=max(0.0, s1 - s0), speed=site.curve_speed(c),
                    start_id=c.start_id if s0 <= 1e-6 else 0,
                    end_id=c.end_id if s1 >= shape.length - 1e-6 else 0,
                    path_id=c.id, shape=shape, curve=c, curve_index=ci, s0=s0, **kw)
