"""Magnetic navigation service, spec §7 (0xE0-0xE3)."""

from __future__ import annotations

import math

from kctool.maps import Pose
from kctool.protocol.commands.magnetic import MagneticControl
from kctool.protocol.header import ExecCode
from kctool.sim.handlers.context import Reply, Request
from kctool.sim.motion import wrap
from kctool.sim.tasks.base import RUNNING
from kctool.sim.tasks.magnetic import MagneticTask, segment_tags
from kctool.sim.vehicle import LOC_LOCATING

CONFLICT = ExecCode.CONFLICT
FAILED = ExecCode.FAILED
PAUSE, CONTINUE, CANCEL, START = (MagneticControl.PAUSE, MagneticControl.CONTINUE, MagneticControl.CANCEL,
                                 MagneticControl.START)
CLEAR_FAULT, CANCEL_AFTER_TURN = MagneticControl.CLEAR_FAULT, MagneticControl.CANCEL_AFTER_TURN


def _task(req: Request) -> MagneticTask | None:
    t = req.vehicle.task
    return t if isinstance(t, MagneticTask) else None


def magnetic_task(req: Request, body: dict) -> Reply:
    v = req.vehicle
    if v.busy:
        return CONFLICT, None
    if not body.get("landmarks"):
        return FAILED, None
    ids = {lm["segment_id"] for lm in body["landmarks"]}
    if any(sid not in ids for sid in segment_tags(body)):
        return FAILED, None  # a tag names a segment the task does not have
    v.task = MagneticTask(v, body)
    return 0, None


def magnetic_control(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = _task(req)
    code = body.get("control", 0)
    if code == CLEAR_FAULT:
        return 0, None
    if t is None:
        return CONFLICT, None
    if code == START:
        if not t.started and v.busy:
            return CONFLICT, None
        if v.localisation == LOC_LOCATING:
            return CONFLICT, None
        return (0, None) if t.start() or t.state == RUNNING else (CONFLICT, None)
    if code == CONTINUE:
        return (0, None) if t.resume() else (CONFLICT, None)
    if code == PAUSE:
        return (0, None) if t.active and t.pause() else (CONFLICT, None)
    if code in (CANCEL, CANCEL_AFTER_TURN):
        if not t.started:
            v.task = None
            return 0, None
        return (0, None) if t.cancel(at_next_point=code == CANCEL_AFTER_TURN) else (CONFLICT, None)
    return FAILED, None


def magnetic_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = _task(req)
    seg, dist, start = t.segment() if t is not None else (0, 0.0, v.point_id)
    heading = int(round(math.degrees(wrap(v.pose.angle))))
    heading = max(-180, min(180, heading))
    loc = {0: 1, 1: 0, 2: 2, 3: 3}.get(v.localisation, 0)
    return 0, {"run_status": 0, "nav_status": t.nav_status if t is not None else 0,
               "tag_detected": 1 if v.point_id else 0, "segment_id": seg & 0xFFFF, "nav_blocked": 0,
               "traffic_waiting": 1 if v.traffic.waiting else 0, "distance": dist, "heading": heading,
               "heading_valid": 1, "localisation_state": loc, "traffic_segment_id": 0,
               "path_start_id": start & 0xFFFF}


def magnetic_relocate(req: Request, body: dict) -> Reply:
    v = req.vehicle
    if v.busy:
        return CONFLICT, {"status": 1}
    start = body.get("start_point_id", 0)
    p = v.site.point(start)
    if p is None:
        return 0, {"status": 1}  # unreasonable relocation data: the relocation fails
    heading = math.radians(body.get("heading", 0))
    dist = float(body.get("distance", 0.0)) / 100.0
    pose = Pose(p.x, p.y, heading)
    for ci in range(len(v.site.site.curves)):
        c = v.site.site.curves[ci]
        if c.id == body.get("segment_id") and c.start_id == start:
            shape = v.site.geometry.shape(ci)
            x, y, _ = shape.point_at(min(dist, shape.length))
            pose = Pose(x, y, heading)
            break
    else:
        pose = Pose(p.x + dist * math.cos(heading), p.y + dist * math.sin(heading), heading)
    v.relocate_to(pose)
    v.confirmed = True  # magnetic relocation needs no separate confirmation
    return 0, {"status": 0}


HANDLERS = {0xE0: magnetic_task, 0xE1: magnetic_control, 0xE2: magnetic_status, 0xE3: magnetic_relocate}
