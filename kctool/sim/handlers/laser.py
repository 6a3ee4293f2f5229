"""Laser navigation service, spec §5 (0x11, 0x14, 0x15, 0x16, 0x17, 0x1D, 0x1F).

State conflicts (exec 0x80): relocating outside manual mode or while driving; navigating
before the position is confirmed, outside automatic mode, or while another kind of task
runs; pausing what is not running; resuming what is not paused; confirming while locating.
"""

from __future__ import annotations

import math

from kctool.maps import Pose, RouteError
from kctool.protocol import types as T
from kctool.protocol.commands.laser import MAP_NAME_WIDTH, NAV_POINT_SLOTS, NavMode, NavOperation, TaskStatus
from kctool.protocol.header import ExecCode
from kctool.sim.handlers.context import Reply, Request
from kctool.sim.motion import CurveLeg, Leg, line_leg
from kctool.sim.tasks.base import CANCELLED, COMPLETED, FAILED, PAUSED, RUNNING, curve_legs, partial_curve_leg
from kctool.sim.tasks.laser import FailedNav, LaserNav
from kctool.sim.vehicle import AUTO, LOC_LOCATING, MANUAL, Vehicle

U16_MAX = T.INT_LIMITS["H"][1]
CONFLICT = ExecCode.CONFLICT
FAILED_CODE = ExecCode.FAILED
START, CANCEL, PAUSE, RESUME, CREATE_PAUSED, RETURN_HOME, ONTO_PATH, CANCEL_NOW = NavOperation
TO_POINT, TO_PATH_POINT, FREE = NavMode


def task_status(v: Vehicle) -> int:
    """0x17 / 0x1D task status for whatever task the vehicle has."""
    t = v.task
    if t is None:
        return TaskStatus.NONE
    if isinstance(t, (LaserNav, FailedNav)):
        return t.status_code
    if getattr(t, "started", True) is False:
        return TaskStatus.NONE
    return {RUNNING: TaskStatus.HEADING, PAUSED: TaskStatus.PAUSED, COMPLETED: TaskStatus.COMPLETED,
            FAILED: TaskStatus.FAILED, CANCELLED: TaskStatus.NONE}.get(t.state, TaskStatus.NONE)


def target_id(v: Vehicle) -> int:
    t = v.task
    if isinstance(t, (LaserNav, FailedNav)):
        return t.target_id
    if t is not None and getattr(t, "drive", None) is not None and t.drive.legs:
        return t.drive.legs[-1].end_id
    return 0


# -- 0x11 / 0x14 / 0x1F -----------------------------------------------------------------------
def switch_mode(req: Request, body: dict) -> Reply:
    v = req.vehicle
    mode = body.get("mode", AUTO)
    if mode not in (MANUAL, AUTO):
        return FAILED_CODE, None
    if mode == MANUAL and v.busy and v.task.state == RUNNING:
        return CONFLICT, None
    v.mode = mode
    return 0, None


def relocate(req: Request, body: dict) -> Reply:
    v = req.vehicle
    if v.mode != MANUAL or v.busy:
        return CONFLICT, None
    x, y, a = (float(body.get(k, 0.0)) for k in ("x", "y", "angle"))
    if not all(math.isfinite(c) for c in (x, y, a)):
        return FAILED_CODE, None
    v.relocate_to(Pose(x, y, a))
    return 0, None


def confirm_position(req: Request, body: dict) -> Reply:
    v = req.vehicle
    if v.localisation == LOC_LOCATING or v.localisation == 0:
        return CONFLICT, None
    v.confirmed = True
    return 0, None


# -- 0x16 -------------------------------------------------------------------------------------
def _continuation(v: Vehicle) -> tuple[list[Leg], int] | None:
    """Where a new route can start: ([], point) on a point, or the rest of the curve the
    vehicle is on and that curve's end point. None when off the path network."""
    if v.point_id:
        return [], v.point_id
    t = v.task
    leg = getattr(getattr(t, "drive", None), "leg", None)
    if isinstance(leg, CurveLeg) and t.drive.s > 0:
        s = leg.s0 + t.drive.s
        ci = leg.curve_index
    else:
        hit = v.located_curve()
        if hit is None:
            return None
        ci, s = hit
    full = v.site.geometry.shape(ci).length
    c = v.site.site.curves[ci]
    return [partial_curve_leg(v.site, ci, s, full)], c.end_id


def _parse_point(text: str) -> int:
    text = (text or "").strip()
    return int(text) if text.isdigit() else -1


def _plan(v: Vehicle, body: dict, op: int) -> tuple[list[Leg], int, int]:
    """(legs, start point id, target point id); raises RouteError / ValueError."""
    site = v.site
    forbidden = {(f["start_id"], f["end_id"]) for f in body.get("forbidden_paths", [])}
    mode = body.get("mode", TO_POINT)
    if mode == FREE:
        x, y = float(body.get("target_x", 0.0)), float(body.get("target_y", 0.0))
        leg = line_leg(v.pose.x, v.pose.y, x, y, site.default_speed(),
                       end_heading=float(body.get("target_theta", 0.0)), start_id=v.point_id)
        return [leg], v.point_id, 0
    if op == ONTO_PATH:
        p = site.nearest_point(v.pose.x, v.pose.y)
        if p is None:
            raise RouteError("the map has no points")
        prefix: list[Leg] = [line_leg(v.pose.x, v.pose.y, p.x, p.y, site.default_speed(), end_id=p.id)]
        start = p.id
    else:
        cont = _continuation(v)
        if cont is None:
            raise ValueError("the vehicle is off the path network; use operation 6")
        prefix, start = cont
    if mode == TO_PATH_POINT:
        a, b = body.get("path_start_id", 0), body.get("path_end_id", 0)
        cis = [ci for ci in site.curves_between(a, b) if (a, b) not in forbidden]
        if not cis:
            raise RouteError(f"no path from point {a} to point {b}")
        ci = cis[0]
        s = site.project(ci, float(body.get("target_x", 0.0)), float(body.get("target_y", 0.0)))
        legs = curve_legs(site, site.route(start, a, forbidden)) if start != a else []
        legs.append(partial_curve_leg(site, ci, 0.0, s))
        return prefix + legs, start, b
    target = _parse_point(body.get("point_id", ""))
    if body.get("specify_path"):
        pts = list(body.get("path_points", []))
        if len(pts) < 2 or pts[0] != start:
            raise RouteError(f"the specified path must start at the vehicle's point {start}")
        if target >= 0 and target != pts[-1] and body.get("point_id", "").strip():
            raise RouteError(f"the specified path ends at {pts[-1]}, not at the target {target}")
        cis = []
        for a, b in zip(pts, pts[1:]):
            options = [ci for ci in site.curves_between(a, b) if (a, b) not in forbidden]
            if not options:
                raise RouteError(f"no usable path from point {a} to point {b}")
            cis.append(options[0])
        return prefix + curve_legs(site, cis), start, pts[-1]
    if target < 0 or not site.has_point(target):
        raise RouteError(f"target point {body.get('point_id')!r} is not on the map")
    return prefix + curve_legs(site, site.route(start, target, forbidden)), start, target


def navigate(req: Request, body: dict) -> Reply:
    v = req.vehicle
    op = body.get("operation", START)
    t = v.task
    mine = isinstance(t, LaserNav) and t.active
    if op in (CANCEL, CANCEL_NOW):
        if not mine:
            return CONFLICT, None
        t.cancel(at_next_point=op == CANCEL and bool(body.get("stop_at_next_point")))
        return 0, None
    if op == PAUSE:
        return (0, None) if mine and t.state == RUNNING and t.pause() else (CONFLICT, None)
    if op == RESUME:
        return (0, None) if mine and t.state == PAUSED and t.resume() else (CONFLICT, None)
    if op == RETURN_HOME:
        return FAILED_CODE, None  # inactive in the firmware this models (supplement)
    if op not in (START, CREATE_PAUSED, ONTO_PATH):
        return FAILED_CODE, None
    if not v.ready_to_navigate or (v.busy and not mine):
        return CONFLICT, None
    try:
        legs, start, target = _plan(v, body, op)
    except (RouteError, ValueError, KeyError):
        target = _parse_point(body.get("point_id", "")) if body.get("mode", 0) == 0 else 0
        # the failed target as 0x17 (U32) and 0x1D (U16) can report it; text like "abc" is 0
        v.task = FailedNav(target if 0 <= target <= U16_MAX else 0, v.point_id)
        return FAILED_CODE, None
    v.traffic.clear()
    factor = float(body.get("speed_factor", 0.0) or 0.0)
    v.speed_factor = factor if 0 < factor <= 2 else 1.0
    v.task = LaserNav(v, legs, target_id=target, traffic_control=bool(body.get("traffic_control")),
                      paused=op == CREATE_PAUSED, start_id=start)
    return 0, None


# -- queries ----------------------------------------------------------------------------------
def position(req: Request, body: dict) -> Reply:
    v = req.vehicle
    x, y, a = v.pose
    areas = v.site.advanced_areas_at(x, y)[:4]
    conf = 0.0 if v.localisation == LOC_LOCATING else 0.98
    return 0, {
        "x": x, "y": y, "angle": a, "confidence": conf,
        "laser_count": 1080, "valid_laser_count": 1024, "matched_laser_count": 960 if conf else 0,
        "matched_reflector_count": 0, "point_id": v.point_id & 0xFFFF, "path_id": v.path_id & 0xFFFF,
        "advanced_area_id": areas[0] if areas else 0, "avoid_group": 1 if areas else 0,
        "odom_x": x, "odom_y": y, "odom_angle": a, "advanced_area_ids": areas,
    }


#: the 0x17 fields a standing vehicle's clock still moves (battery drain, run times): a reused
#: reply packs these afresh from `run_status_live`, the function the handler takes them from
RUN_STATUS_LIVE = ("battery", "voltage", "run_time", "total_run_time")


def run_status_live(v: Vehicle) -> tuple[float, float, float, float]:
    b = v.battery
    return round(b.level, 4), b.voltage, v.time * 1000.0, v.total_run_ms


def run_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    x, y, a = v.pose
    battery, voltage, run_time, total_run_time = run_status_live(v)
    return 0, {
        "temperature": v.temperature, "x": x, "y": y, "angle": a, "battery": battery,
        "blocked": 1 if v.is_blocked else 0,
        "charging": 1 if v.battery.charging else 0, "mode": v.mode, "map_load_state": 0,
        "target_id": target_id(v), "speed": v.speed, "turn_speed": v.turn_speed,
        "voltage": voltage, "current": v.battery.current, "task_status": task_status(v),
        "localisation_method": 3, "map_version": v.site.site.header.map_version & 0xFFFF,
        "mileage": v.mileage, "run_time": run_time, "total_run_time": total_run_time,
        "localisation_state": v.localisation,
        "traffic_controlled": 1 if v.traffic.waiting else 0,
        "map_count": 1, "map_name": v.site.name.encode("ascii", "replace").decode()[:MAP_NAME_WIDTH],
        "confidence": 0.0 if v.localisation == LOC_LOCATING else 0.98,
    }


def nav_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = v.task
    passed = t.passed_ids() if t is not None else []
    remaining = t.remaining_ids() if t is not None and t.active else []
    return 0, {"status": task_status(v), "target_id": target_id(v) & 0xFFFF,
               "passed_points": [p & 0xFFFF for p in passed][-NAV_POINT_SLOTS:],
               "remaining_points": [p & 0xFFFF for p in remaining][:NAV_POINT_SLOTS]}


HANDLERS = {0x11: switch_mode, 0x14: relocate, 0x15: position, 0x16: navigate, 0x17: run_status,
            0x1D: nav_status, 0x1F: confirm_position}
