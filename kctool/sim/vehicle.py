"""The vehicle model: pose, mode, localisation, battery, loads, fork, injected conditions,
abnormal events, and the one navigation task it is running. Time comes in as `advance(dt)`
(simulated seconds); nothing here knows about datagrams.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from kctool.maps import Pose
from kctool.protocol import actions as A
from kctool.protocol.commands.laser import LocalisationState, Mode
from kctool.sim.actions import ActionRunner, action_duration
from kctool.sim.battery import Battery
from kctool.sim.sitemap import SiteView
from kctool.sim.traffic import TrafficGate
from kctool.sim.variables import VariableTable

SUBSTEP = 0.05  # simulated seconds per integration step
RELOCATION_TIME = 1.0  # 0x14 / 0xE3: "locating" for this long, then "done"
OBSTACLE_SCALE = 0.3  # speed factor while an obstacle is in the field
NEARBY_TTL = 5.0  # a 0xB9 outline counts for this long unless renewed
NEARBY_MARGIN = 0.5  # m: an outline this close to the path ahead blocks the vehicle
LOOKAHEAD = 2.0  # m

# localisation states (0x17 0x70)
LOC_FAILED, LOC_OK, LOC_LOCATING, LOC_DONE = LocalisationState
MANUAL, AUTO = Mode

EVENT_BLOCKED = 0x200D  # non-contact safety: mid-field stop
EVENT_OBSTACLE = 0x011F  # slowing for an obstacle
EVENT_NEARBY = 0x2009  # obstacle in a zone that cannot be switched
EVENT_BATTERY_LOW = 0x500C  # SOC low
BATTERY_LOW = 0.15


@dataclass
class Load:
    load_id: str = ""
    state: int = 1
    load_type: int = 1
    position_index: int = 0


@dataclass
class Event:
    code: int
    level: int
    #: simulated time it stops being reported; None while its condition lasts
    until: float | None = None


@dataclass
class Vehicle:
    site: SiteView
    pose: Pose
    variables: VariableTable = field(default_factory=VariableTable)
    mode: int = MANUAL
    localisation: int = LOC_OK
    confirmed: bool = False
    battery: Battery = field(default_factory=Battery)
    temperature: float = 36.5
    point_id: int = 0
    path_id: int = 0

    def __post_init__(self) -> None:
        self.time = 0.0
        self.task = None  # a DriveTask (or FailedNav); the last one stays for status reports
        self.actions = ActionRunner(self._apply_action)
        self.traffic = TrafficGate()
        self.blocked = False
        self.obstacle = False
        self.speed = 0.0
        self.turn_speed = 0.0
        self.acceleration = 0.0
        self.mileage = 1234.5
        self.total_run_ms = 3.6e8
        self.relocate_left = 0.0
        self.fork_height = 0.0
        self.tray_up = False
        self.loads: list[Load] = []
        #: loads standing on map points, waiting to be picked up (point id → load id)
        self.loads_at: dict[int, str] = {}
        self.abilities: set[int] = set()
        self.nearby: list[tuple[list[tuple[float, float]], float]] = []
        self.events: dict[int, Event] = {}
        self.last_point_id = 0
        self.last_path_id = 0
        self.point_sequence = 0
        self.speed_factor = 1.0
        #: QR/magnetic localisation on a tag (last tag read)
        self.last_tag_id = 0
        self.last_tag_xy: tuple[float, float] | None = None
        self._relocated_magnetic = False
        self.relocate_to(self.pose, keep_state=True)

    # -- placement ---------------------------------------------------------------------------
    def relocate_to(self, pose: Pose, *, keep_state: bool = False) -> None:
        """Put the vehicle at `pose`; unless `keep_state`, localisation restarts ("locating",
        then "done" after RELOCATION_TIME) and the position needs confirming again."""
        self.pose = Pose(float(pose.x), float(pose.y), float(pose.angle))
        loc = self.site.locate(self.pose.x, self.pose.y)
        self.point_id = loc.point_id
        self.path_id = self.site.site.curves[loc.curve_index].id if loc.curve_index >= 0 else 0
        if loc.point_id:
            self.last_point_id = loc.point_id
            p = self.site.point(loc.point_id)
            if p is not None and p.qr_id:
                self.last_tag_id = p.qr_id
                self.last_tag_xy = (p.x, p.y)
        if not keep_state:
            self.localisation = LOC_LOCATING
            self.relocate_left = RELOCATION_TIME
            self.confirmed = False

    @property
    def ready_to_navigate(self) -> bool:
        return self.mode == AUTO and self.confirmed and self.localisation in (LOC_OK, LOC_DONE)

    @property
    def is_blocked(self) -> bool:
        """Stopped by an injected block or by a nearby vehicle's outline on the path."""
        return self.blocked or EVENT_NEARBY in self.events

    @property
    def busy(self) -> bool:
        return self.task is not None and self.task.active

    def located_curve(self) -> tuple[int, float] | None:
        """(curve index, s) if the vehicle stands part-way along a curve."""
        loc = self.site.locate(self.pose.x, self.pose.y)
        if loc.point_id or loc.curve_index < 0:
            return None
        return loc.curve_index, loc.s

    # -- events ------------------------------------------------------------------------------
    def raise_event(self, code: int, level: int = 2, *, hold: float | None = 30.0) -> None:
        """Report `code` in 0xAF for `hold` simulated seconds (None: until cleared)."""
        self.events[code] = Event(code, level, None if hold is None else self.time + hold)

    def clear_event(self, code: int) -> None:
        self.events.pop(code, None)

    def clear_task_events(self) -> None:
        for code in list(self.events):
            if 0x3001 <= code <= 0x3FFF or 0x4001 <= code <= 0x4FFF:
                del self.events[code]

    def active_events(self) -> list[Event]:
        return sorted(self.events.values(), key=lambda e: e.code)

    # -- actions -----------------------------------------------------------------------------
    def run_action(self, action: dict, on_done=None):
        """Start an action of the action set now."""
        return self.actions.start(action, action_duration(action, self.fork_height), on_done)

    def _apply_action(self, action: dict) -> None:
        kind = action.get("action_type")
        params = action.get("params") if isinstance(action.get("params"), dict) else {}
        if kind == A.FORK_LIFT:
            h = float(params.get("height", 0.0) or 0.0)
            up = params.get("move", 1) != 2
            if params.get("height_mode") == 1:
                self.fork_height = max(0.0, h)
            else:
                self.fork_height = max(0.0, self.fork_height + (h if up else -h))
            self._lift(up)
        elif kind == A.TRAY_LIFT:
            up = params.get("move", 1) != 2
            self.tray_up = up
            self._lift(up)

    def _lift(self, up: bool) -> None:
        """Lifting on a point picks up a load (the point's own, or a new one); lowering puts
        it down on the point."""
        here = self.point_id
        if up and not self.loads:
            load_id = self.loads_at.pop(here, None) or (f"LOAD-{here}" if here else "LOAD")
            self.loads.append(Load(load_id=load_id))
        elif not up and self.loads:
            load = self.loads.pop()
            if here:
                self.loads_at[here] = load.load_id
        self._sync_carry_variable()

    def _sync_carry_variable(self) -> None:
        if "IsCarry" in self.variables:
            self.variables.set_value("IsCarry", 1 if self.loads else 0)

    # -- time --------------------------------------------------------------------------------
    def advance(self, dt: float) -> bool:
        """Let `dt` simulated seconds pass. False when only the clocks ran and the battery
        drained as it does standing still (nothing else a status report shows changed).
        (`busy` and `actions.busy` written out: this runs for every datagram.)"""
        task = self.task
        if (task is None or not task.active) and not self.actions.running and self.localisation != LOC_LOCATING:
            # nothing moves: one step is exact, and no motion to compute (`_step` for a vehicle
            # standing still with nothing running: time, battery, events)
            if dt <= 1e-12:
                return False
            self.time += dt
            self.total_run_ms += dt * 1000.0
            changed = False
            if self.speed or self.turn_speed or self.acceleration:
                self.acceleration = -self.speed / dt
                self.speed = self.turn_speed = 0.0
                changed = True
            if self.battery.stand(dt, on_charger=self.point_id in self.site.charge_point_ids):
                changed = True
            if self.events or self.blocked or self.obstacle or self.battery.level < BATTERY_LOW:
                changed |= self._condition_events()  # else: no event to raise, none to expire
            return changed
        while dt > 1e-12:
            h = min(SUBSTEP, dt)
            self._step(h)
            dt -= h
        return True

    def _speed_scale(self) -> float:
        if self.blocked or self._nearby_blocks():
            return 0.0
        scale = self.speed_factor if self.speed_factor > 0 else 1.0
        return scale * (OBSTACLE_SCALE if self.obstacle else 1.0)

    def _nearby_blocks(self) -> bool:
        self.nearby = [(poly, until) for poly, until in self.nearby if until > self.time]
        if not self.nearby or not self.busy or not hasattr(self.task, "drive"):
            self.clear_event(EVENT_NEARBY)
            return False
        ahead = self.task.drive.lookahead(LOOKAHEAD)
        for poly, _ in self.nearby:
            for pose in ahead[1:]:
                if _near_polygon(pose.x, pose.y, poly, NEARBY_MARGIN):
                    self.raise_event(EVENT_NEARBY, 1, hold=None)
                    return True
        self.clear_event(EVENT_NEARBY)
        return False

    def _step(self, h: float) -> None:
        self.time += h
        self.total_run_ms += h * 1000.0
        if self.localisation == LOC_LOCATING:
            self.relocate_left -= h
            if self.relocate_left <= 1e-9:
                self.localisation = LOC_DONE
        self.actions.advance(h)
        before = self.pose
        old_speed = self.speed
        moved = 0.0
        task = self.task
        if task is not None and task.active:
            moved = task.step(h, self._speed_scale())
            if hasattr(task, "drive"):
                pose = task.drive.pose()
                if pose is not None:
                    self.pose = pose
                pid, path = task.where()
                self.point_id, self.path_id = pid, path
                if pid:
                    self.last_point_id = pid
                if path:
                    self.last_path_id = path
        self.speed = moved / h
        self.acceleration = (self.speed - old_speed) / h
        dth = (self.pose.angle - before.angle + math.pi) % (2 * math.pi) - math.pi
        self.turn_speed = dth / h
        self.mileage += moved
        self.battery.update(h, driving=moved > 0,
                            on_charger=self.point_id in self.site.charge_point_ids)
        self._condition_events()

    def _condition_events(self) -> bool:
        """Raise and clear the events of conditions; expire timed ones. True if any changed."""
        n, before = len(self.events), list(self.events.values())
        for cond, code, level in ((self.blocked, EVENT_BLOCKED, 2), (self.obstacle, EVENT_OBSTACLE, 1),
                                  (self.battery.level < BATTERY_LOW, EVENT_BATTERY_LOW, 1)):
            if cond:
                if code not in self.events:
                    self.raise_event(code, level, hold=None)
            elif code in self.events and self.events[code].until is None:
                del self.events[code]
        for code, ev in list(self.events.items()):
            if ev.until is not None and ev.until <= self.time:
                del self.events[code]
        return len(self.events) != n or any(a is not b for a, b in zip(before, self.events.values()))


def _near_polygon(x: float, y: float, poly: list[tuple[float, float]], margin: float) -> bool:
    if len(poly) >= 3:
        inside = False
        xj, yj = poly[-1]
        for xi, yi in poly:
            if (yi > y) != (yj > y) and x < (xj - xi) * (y - yi) / ((yj - yi) or 1e-12) + xi:
                inside = not inside
            xj, yj = xi, yi
        if inside:
            return True
    for i, (ax, ay) in enumerate(poly):
        bx, by = poly[(i + 1) % len(poly)]
        dx, dy = bx - ax, by - ay
        seg = dx * dx + dy * dy
        f = 0.0 if seg <= 0 else max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / seg))
        if math.hypot(ax + f * dx - x, ay + f * dy - y) <= margin:
            return True
    return False


__all__ = ["AUTO", "Load", "MANUAL", "Vehicle"]
