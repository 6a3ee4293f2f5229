"""QR-code navigation service, spec §6 (0xF0-0xF2, 0xF5-0xF8).

0xF1/0xF5/0xF6 load a task that 0xF0 starts; 0xF7 carries its own control code. Loading a
task while another QR task drives, or any task while a laser/magnetic/dispatch task drives,
is a state conflict (0x80). Where the map has QR tags the vehicle must stand on one to start
(else 0x80 and run status 0x04).
"""

from __future__ import annotations

import math

from kctool.protocol.commands.qr import QrControl
from kctool.protocol.header import ExecCode
from kctool.sim.handlers.context import Reply, Request
from kctool.sim.tasks import qr_upload as U
from kctool.sim.tasks.base import PAUSED, RUNNING
from kctool.sim.tasks.qr import QR_IDLE, QR_OFF_TAG, QrTask
from kctool.sim.vehicle import Vehicle

CONFLICT = ExecCode.CONFLICT
FAILED = ExecCode.FAILED

C = QrControl
PAUSE_AT_POINT, CONTINUE, CANCEL, START, PASS_TRAFFIC, CLEAR_FAULT = (C.PAUSE_AT_POINT, C.CONTINUE, C.CANCEL, C.START,
                                                                     C.PASS_TRAFFIC, C.CLEAR_FAULT)
CANCEL_AT_POINT, PAUSE_NOW, START_NO_ADJUST, FLEXIBLE = C.CANCEL_AT_POINT, C.PAUSE_NOW, C.START_NO_ADJUST, C.FLEXIBLE


def _qr_task(v: Vehicle) -> QrTask | None:
    return v.task if isinstance(v.task, QrTask) else None


def _can_load(v: Vehicle) -> bool:
    return not v.busy


def _off_tag(v: Vehicle) -> bool:
    return bool(v.site.points_by_tag) and not (v.point_id and v.site.point(v.point_id).qr_id)


def _control(req: Request, code: int, traffic: bool) -> int:
    """Apply a QR control code (0xF0, or the 0xF7 header) to the current QR task."""
    v = req.vehicle
    t = _qr_task(v)
    if code == CLEAR_FAULT:
        req.controller.qr_status_override = None
        return 0
    if t is None:
        return CONFLICT
    if code in (START, START_NO_ADJUST, FLEXIBLE):
        if not t.started:
            if v.busy:
                return CONFLICT
            if _off_tag(v):
                req.controller.qr_status_override = QR_OFF_TAG
                return CONFLICT
            req.controller.qr_status_override = None
            t.start(traffic_control=traffic)
            return 0
        return 0 if t.resume() or t.state == RUNNING else CONFLICT
    if code == CONTINUE:
        return 0 if t.resume() else CONFLICT
    if code == PASS_TRAFFIC:
        t.allow_pass()
        return 0
    if code in (PAUSE_AT_POINT, PAUSE_NOW) and not t.started:
        return 0  # stays loaded, not started
    if code == PAUSE_AT_POINT:
        return 0 if t.active and t.pause(at_next_point=True) else CONFLICT
    if code == PAUSE_NOW:
        return 0 if t.active and t.pause() else CONFLICT
    if code == CANCEL_AT_POINT:
        return 0 if t.cancel(at_next_point=True) or not t.started else CONFLICT
    # CANCEL and every other code cancel the task (spec: 其他: 取消任务)
    if not t.started:
        v.task = None
        return 0
    return 0 if t.cancel() else CONFLICT


def qr_control(req: Request, body: dict) -> Reply:
    traffic = bool(body.get("traffic_control"))
    req.controller.qr_traffic = traffic
    return _control(req, body.get("control", 0), traffic), None


def _load(req: Request, segments: list[dict], source: int, **kw) -> None:
    req.vehicle.task = QrTask(req.vehicle, segments, source=source, **kw)


def qr_task(req: Request, body: dict) -> Reply:
    segs = body.get("segments", [])
    if not 1 <= len(segs) <= U.MAX_F1:
        return U.TOO_MANY, None
    if not _can_load(req.vehicle):
        return CONFLICT, None
    _load(req, segs, 0xF1)
    return 0, None


def _long(req: Request, body: dict, assembler: U.LongTaskAssembler, source: int) -> Reply:
    echo = {k: body.get(k, 0) for k in ("total_segments", "angle_limit_enabled", "angle_limit")}
    if not _can_load(req.vehicle):
        return CONFLICT, echo
    code = assembler.add(body)
    if code == 0 and assembler.complete:
        _load(req, assembler.take(), source)
    return code, echo


def long_qr_task(req: Request, body: dict) -> Reply:
    return _long(req, body, req.controller.f5, 0xF5)


def long_qr_action_task(req: Request, body: dict) -> Reply:
    return _long(req, body, req.controller.f6, 0xF6)


def splice_qr_task(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = _qr_task(v)
    book = req.controller.splice
    segs = body.get("segments", [])
    opening = bool(segs) and body.get("path_sequence", 0) == 0
    if opening and v.busy:
        return CONFLICT, body
    code, new = book.add(body)
    if code:
        return code, body
    if new:
        _load(req, segs, 0xF7, task_sequence=body.get("task_sequence", 0), path_sequence=0)
    elif segs:
        t = _qr_task(v)
        if t is None or t.source != 0xF7:
            return U.TASK_SEQ_MISMATCH, body
        t.add_segments(segs, body.get("path_sequence", 0))
    code = _control(req, body.get("control", START), req.controller.qr_traffic)
    return code, body


def _heading_units(angle: float) -> int:
    return int(round(math.degrees(angle) * 10)) % 3600


def _offset_cm(v: Vehicle) -> tuple[float, float]:
    if v.last_tag_xy is None:
        return 0.0, 0.0
    return (v.pose.x - v.last_tag_xy[0]) * 100.0, (v.pose.y - v.last_tag_xy[1]) * 100.0


def _run_status(req: Request) -> int:
    override = req.controller.qr_status_override
    t = _qr_task(req.vehicle)
    if override is not None and (t is None or not t.started):
        return override
    return t.run_status if t is not None else QR_IDLE


def qr_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = _qr_task(v)
    dx, dy = _offset_cm(v)
    waiting = t is not None and t.state == PAUSED and t.waiting_tag != 0
    return 0, {"run_status": _run_status(req), "waiting": 1 if waiting else 0,
               "heading": _heading_units(v.pose.angle), "last_tag_id": v.last_tag_id, "dx": dx, "dy": dy,
               "waiting_tag_id": t.waiting_tag if waiting else 0}


def qr_segment_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    t = _qr_task(v)
    dx, dy = _offset_cm(v)
    waiting = t is not None and t.state == PAUSED and t.waiting_tag != 0
    return 0, {"task_sequence": t.task_sequence if t else 0, "path_sequence": t.path_sequence if t else 0,
               "run_status": _run_status(req), "heading": _heading_units(v.pose.angle),
               "last_tag_id": v.last_tag_id, "waiting_tag_id": t.waiting_tag if waiting else 0,
               "dx": dx, "dy": dy,
               "other": {"waiting": 1 if waiting else 0, "no_code_seen": 1 if v.speed > 0 and not v.point_id else 0}}


HANDLERS = {0xF0: qr_control, 0xF1: qr_task, 0xF2: qr_status, 0xF5: long_qr_task, 0xF6: long_qr_action_task,
            0xF7: splice_qr_task, 0xF8: qr_segment_status}
