"""Dispatch orders (0xAE): the supplement's order id / task key / sequence-number rules,
driving the order's points and paths on the map, and their actions.

Rules checked (`check_order`, each violation is an 0xAF abnormal event):

* points carry even sequence numbers, paths odd, alternating point-path-point…
  (0x3006 point sequence error, 0x3007 path sequence error); one path fewer than points
  (0x3001 wrong task);
* a new order has task key 1 (0x3002), starts at sequence 0 (0x3006) on the point the
  vehicle stands on (0x3004 junction mismatch); an order id lower than the current one is
  stale (0x3001);
* a further task key of the same order is the previous key + 1 (0x3002) and starts at the
  previous key's last sequence number (0x3006) on the same point (0x3004);
* every point is on the map and every path is a map curve with that id from its point to
  the next (0x4001 unreachable); crab postures are refused on laser navigation (0x3009);
* navigation mode 1 (free navigation) is not supported: 0x4001, as the spec asks.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kctool.maps import RouteError
from kctool.protocol import events as E
from kctool.protocol.commands.dispatch import NavWay
from kctool.sim.motion import CurveLeg, Leg
from kctool.sim.tasks.base import COMPLETED, PAUSED, RUNNING, DriveTask, curve_legs

if TYPE_CHECKING:
    from kctool.sim.vehicle import Vehicle

SPLICE, FREE, TARGET = NavWay
POSTURES = {0: None, 1: "backward", 2: "leftward", 3: "rightward"}


class OrderRejected(Exception):
    """An order breaks a rule; `event` is the 0xAF event code to raise."""

    def __init__(self, event: int, message: str) -> None:
        super().__init__(message)
        self.event = event


def _check_sequences(points: list[dict], paths: list[dict], base: int, mode: int) -> None:
    if base % 2:
        raise OrderRejected(E.POINT_SEQUENCE_ERROR, f"first point sequence {base} is odd")
    for i, p in enumerate(points):
        if p.get("sequence") != base + 2 * i:
            raise OrderRejected(E.POINT_SEQUENCE_ERROR,
                                f"point {i} has sequence {p.get('sequence')}, expected {base + 2 * i}")
    if mode == SPLICE:
        for j, path in enumerate(paths):
            if path.get("sequence") != base + 2 * j + 1:
                raise OrderRejected(E.PATH_SEQUENCE_ERROR,
                                    f"path {j} has sequence {path.get('sequence')}, expected {base + 2 * j + 1}")


def _point_id(p: dict) -> int:
    if "point_id" in p:
        return int(p["point_id"])
    target = p.get("target") or {}
    return int(target.get("point_id", 0))


def check_order(vehicle: Vehicle, body: dict, current: OrderTask | None) -> bool:
    """Raise OrderRejected if `body` breaks a rule; return True if it extends `current`."""
    mode = body.get("navigation_mode", 0)
    points, paths = list(body.get("points", [])), list(body.get("paths", []))
    if mode == FREE:
        raise OrderRejected(E.TASK_POINT_UNREACHABLE, "free navigation is not supported")
    if not points:
        raise OrderRejected(E.WRONG_TASK, "an order needs at least one point")
    if mode == SPLICE and len(paths) != len(points) - 1:
        raise OrderRejected(E.WRONG_TASK, f"{len(points)} point(s) need {len(points) - 1} path(s), got {len(paths)}")
    order_id, task_key = body.get("order_id", 0), body.get("task_key", 0)
    base = points[0].get("sequence", 0)
    first = _point_id(points[0])
    extends = current is not None and order_id == current.order_id
    if extends:
        assert current is not None
        if task_key != current.task_key + 1:
            raise OrderRejected(E.TASK_KEY_SEQUENCE_ERROR,
                                f"task key {task_key} does not follow {current.task_key}")
        if current.state not in (RUNNING, PAUSED, COMPLETED):
            raise OrderRejected(0x3005, f"order {order_id} was {current.state}; it cannot be extended")
        if base != current.last_sequence:
            raise OrderRejected(E.POINT_SEQUENCE_ERROR,
                                f"task key {task_key} starts at sequence {base}, the previous key ended at "
                                f"{current.last_sequence}")
        if first != current.last_point_id:
            raise OrderRejected(E.TASK_JUNCTION_MISMATCH,
                                f"task key {task_key} starts at point {first}, the previous key ended at "
                                f"{current.last_point_id}")
    else:
        if current is not None and order_id < current.order_id:
            raise OrderRejected(E.WRONG_TASK, f"order id {order_id} is older than the current {current.order_id}")
        if order_id == 0:
            raise OrderRejected(E.WRONG_TASK, "order id 0 means no task")
        if task_key != 1:
            raise OrderRejected(E.TASK_KEY_SEQUENCE_ERROR, f"a new order starts with task key 1, not {task_key}")
        if base != 0:
            raise OrderRejected(E.POINT_SEQUENCE_ERROR, f"a new order starts at sequence 0, not {base}")
        if first != vehicle.point_id:
            raise OrderRejected(E.TASK_JUNCTION_MISMATCH,
                                f"the order starts at point {first}, the vehicle is at "
                                f"{vehicle.point_id or 'no point'}")
    _check_sequences(points, paths, base, mode)
    site = vehicle.site
    for p in points:
        if not site.has_point(_point_id(p)):
            raise OrderRejected(E.TASK_POINT_UNREACHABLE, f"point {_point_id(p)} is not on the map")
    if mode == SPLICE:
        for j, path in enumerate(paths):
            a, b = _point_id(points[j]), _point_id(points[j + 1])
            if site.curve_by_id_between(int(path.get("path_id", 0)), a, b) is None:
                raise OrderRejected(E.TASK_POINT_UNREACHABLE,
                                    f"path {path.get('path_id')} does not lead from point {a} to {b}")
            if path.get("posture", 0) in (2, 3):
                raise OrderRejected(0x3009, f"path {path.get('path_id')}: crabbing needs QR navigation")
    return extends


class OrderTask(DriveTask):
    kind = "order"

    def __init__(self, vehicle: Vehicle, body: dict) -> None:
        super().__init__(vehicle, [])
        self.order_id = int(body["order_id"])
        self.task_key = int(body["task_key"])
        first = body["points"][0]
        self.last_sequence = int(first.get("sequence", 0))
        self.last_point_id = _point_id(first)
        self.passed_sequence = self.last_sequence
        self.points: list[tuple[int, int]] = []  # (sequence, id) still to reach
        self.paths: list[tuple[int, int]] = []
        self._mine: list = []
        vehicle.point_sequence = self.last_sequence
        self.append(body, first_key=True)

    # -- building ----------------------------------------------------------------------------
    def append(self, body: dict, *, first_key: bool = False) -> None:
        """Add the points and paths of `body` (its first point is the junction, already reached)."""
        site = self.vehicle.site
        points, paths = list(body["points"]), list(body.get("paths", []))
        mode = body.get("navigation_mode", 0)
        legs: list[Leg] = []
        for j in range(len(points) - 1):
            a, b = points[j], points[j + 1]
            if mode == SPLICE:
                path = paths[j]
                ci = site.curve_by_id_between(int(path["path_id"]), _point_id(a), _point_id(b))
                hop = curve_legs(site, [ci], speed=float(path.get("max_speed", 0.0)),
                                 posture=POSTURES.get(path.get("posture", 0)))
                if path.get("fix_angle_mode") == 1:
                    for leg in hop:
                        assert isinstance(leg, CurveLeg)
                        leg.fixed_heading = float(path.get("fixed_angle", 0.0))
                hop[0].tag.update(path=path, path_sequence=path.get("sequence", 0))
                self.paths.append((int(path.get("sequence", 0)), int(path["path_id"])))
            else:
                try:
                    hop = curve_legs(site, site.route(_point_id(a), _point_id(b)))
                except RouteError as exc:
                    raise OrderRejected(E.TASK_POINT_UNREACHABLE, str(exc)) from None
            if hop:
                hop[-1].tag.update(point=b, point_sequence=b.get("sequence", 0))
                legs.extend(hop)
            self.points.append((int(b.get("sequence", 0)), _point_id(b)))
            self._announce(b.get("actions", []))
            if mode == SPLICE:
                self._announce(paths[j].get("actions", []))
        self.task_key = int(body["task_key"])
        last = points[-1]
        self.last_sequence = int(last.get("sequence", 0))
        self.last_point_id = _point_id(last)
        self.drive.extend(legs)
        if first_key:
            self._run(points[0].get("actions", []))
        if self.state == COMPLETED and legs:
            self.state = RUNNING

    def _announce(self, actions: list[dict]) -> None:
        for a in actions:
            self.vehicle.actions.announce(a)

    def _run(self, actions: list[dict]) -> None:
        for a in actions:
            self._mine.append(self.vehicle.run_action(a))

    # -- hooks -------------------------------------------------------------------------------
    def on_enter(self, index: int) -> None:
        path = self.drive.legs[index].tag.get("path")
        if path:
            self._run(path.get("actions", []))

    def on_arrive(self, index: int) -> None:
        leg = self.drive.legs[index]
        point = leg.tag.get("point")
        if point is None:
            return
        seq = int(leg.tag["point_sequence"])
        self.passed_sequence = seq
        self.vehicle.point_sequence = seq
        self.points = [p for p in self.points if p[0] > seq]
        self.paths = [p for p in self.paths if p[0] > seq]
        self._run(point.get("actions", []))

    def waiting(self) -> bool:
        self._mine = [ra for ra in self._mine if ra in self.vehicle.actions.running]
        return self.drive.done and bool(self._mine)

    def on_cancel(self) -> None:
        self.points.clear()
        self.paths.clear()

    @property
    def agv_state(self) -> int:
        """0xAF AGV state: 1 running, 2 paused, 0 idle (done / cancelled)."""
        if self.state == RUNNING:
            return 1
        if self.state == PAUSED:
            return 2
        return 0
