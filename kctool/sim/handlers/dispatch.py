"""Dispatch navigation, spec §8 (0xAE, 0xAF, 0xB0, 0xB1, 0xB2, 0xB7, 0xB9).

A rejected order or instant action is answered with exec code 0x01 *and* reported as an
0xAF abnormal event (supplement event codes) for EVENT_HOLD simulated seconds, or until the
next accepted order.
"""

from __future__ import annotations

import logging

from kctool.protocol import actions as A
from kctool.protocol import events as E
from kctool.protocol.header import ExecCode
from kctool.sim.handlers.context import Reply, Request
from kctool.sim.tasks.base import FAILED, PAUSED
from kctool.sim.tasks.order import OrderRejected, OrderTask, check_order
from kctool.sim.vehicle import AUTO, LOC_LOCATING, NEARBY_TTL, Vehicle

log = logging.getLogger(__name__)

CONFLICT = ExecCode.CONFLICT
FAILED_CODE = ExecCode.FAILED
EVENT_HOLD = 30.0
RESUME_SEQUENCE_ERROR = 0x3008
# 0xAF table caps, so that the reply stays within 512 bytes
MAX_POINTS, MAX_PATHS, MAX_EVENTS, MAX_ACTIONS = 16, 16, 4, 8


def _reject(v: Vehicle, r: OrderRejected) -> Reply:
    log.info("order rejected (event 0x%04X): %s", r.event, r)
    v.raise_event(r.event, 2, hold=EVENT_HOLD)
    return FAILED_CODE, None


def order(req: Request, body: dict) -> Reply:
    v = req.vehicle
    ctl = req.controller
    if not v.ready_to_navigate:
        return CONFLICT, None
    if v.busy and not isinstance(v.task, OrderTask):
        return CONFLICT, None
    current = ctl.order
    try:
        extends = check_order(v, body, current)
        if extends:
            assert current is not None
            current.append(body)
            if v.task is not current:
                v.task = current
        else:
            if current is not None and current.active:
                return CONFLICT, None  # a new order while one runs: cancel it first
            task = OrderTask(v, body)
            v.task = ctl.order = task
    except OrderRejected as r:
        return _reject(v, r)
    v.clear_task_events()
    return 0, None


def agv_state(v: Vehicle) -> int:
    if not v.confirmed or v.localisation == LOC_LOCATING:
        return 3  # initialising: cannot run tasks
    t = v.task
    if t is not None and t.active:
        return 2 if t.state == PAUSED else 1
    if t is not None and getattr(t, "state", None) == FAILED:
        return 6
    return 0


def agv_status(req: Request, body: dict) -> Reply:
    v = req.vehicle
    o = req.controller.order
    x, y, a = v.pose
    b = v.battery
    return 0, {
        "location": {"x": x, "y": y, "theta": a, "last_point_id": v.last_point_id, "last_path_id": v.last_path_id,
                     "point_sequence": v.point_sequence,
                     "confidence": 0 if v.localisation == LOC_LOCATING else 98},
        "running": {"speed": v.speed, "acceleration": max(-10.0, min(10.0, v.acceleration)),
                    "angular_speed": v.turn_speed, "work_mode": 3 if v.mode == AUTO else 1,
                    "agv_state": agv_state(v), "ability_configured": 1 if v.abilities else 0},
        "task": {"order_id": o.order_id if o else 0, "task_key": o.task_key if o else 0,
                 "points": [{"sequence": s, "id": i} for s, i in (o.points if o else [])][:MAX_POINTS],
                 "paths": [{"sequence": s, "id": i} for s, i in (o.paths if o else [])][:MAX_PATHS]},
        "battery": {"level": round(b.level, 4), "voltage": b.voltage, "current": b.current,
                    "charge_state": b.charge_state},
        "abnormal_events": [{"event_code": e.code, "level": e.level} for e in v.active_events()][:MAX_EVENTS],
        "actions": v.actions.report()[-MAX_ACTIONS:],
        "infos": [],
    }


def load_status(req: Request, body: dict) -> Reply:
    loads = req.vehicle.loads
    return 0, {"loads": [{"load_id": ld.load_id, "state": ld.state, "load_type": ld.load_type,
                          "position_index": ld.position_index} for ld in loads]
               or [{"load_id": "", "state": 0, "load_type": 0, "position_index": 0}]}


def subscribe(req: Request, body: dict) -> Reply:
    ok = True
    wanted = [s for s in body.get("subscriptions", []) if s.get("command")]
    for s in wanted:
        ok &= req.controller.subscriptions.subscribe(s["command"], req.addr, req.via, s.get("interval", 0),
                                                     s.get("duration", 0), req.now)
    return 0, {"uuid": body.get("uuid", ""), "errcode": 0 if ok and wanted else 1}


def instant_action(req: Request, body: dict) -> Reply:
    v = req.vehicle
    o = req.controller.order
    kind = body.get("action_type")
    params = body.get("params") if isinstance(body.get("params"), dict) else {}
    if kind in (A.PAUSE, A.RESUME, A.CANCEL):
        oid = params.get("order_id", 0)
        if o is None or oid not in (0, o.order_id):
            return _reject(v, OrderRejected(E.WRONG_TASK, f"instant action for unknown order {oid}"))
        if kind == A.PAUSE:
            if not o.active:
                return CONFLICT, None
            o.pause(at_next_point=params.get("stop_now", 1) == 0)
        elif kind == A.RESUME:
            if params.get("task_key", o.task_key) != o.task_key:
                return _reject(v, OrderRejected(RESUME_SEQUENCE_ERROR,
                                                f"resume names task key {params.get('task_key')}, "
                                                f"the order is at {o.task_key}"))
            if not o.resume():
                return CONFLICT, None
        elif not o.cancel(at_next_point=params.get("stop_now", 1) == 0):
            return CONFLICT, None
        v.run_action(body)
        return 0, None
    if kind == A.FORK_LIFT and params.get("task_op") in (2, 3, 4):
        {2: v.actions.pause_all, 3: v.actions.resume_all, 4: v.actions.cancel_all}[params["task_op"]]()
        return 0, None
    v.run_action(body)
    return 0, None


def set_abilities(req: Request, body: dict) -> Reply:
    req.vehicle.abilities = {a.get("ability_type", 0) for a in body.get("abilities", [])}
    return 0, None


def nearby_vehicles(req: Request, body: dict) -> Reply:
    v = req.vehicle
    v.nearby = [([(p["x"], p["y"]) for p in poly.get("vertices", [])], v.time + NEARBY_TTL)
                for poly in body.get("vehicles", []) if poly.get("vertices")]
    return 0, None


HANDLERS = {0xAE: order, 0xAF: agv_status, 0xB0: load_status, 0xB1: subscribe, 0xB2: instant_action,
            0xB7: set_abilities, 0xB9: nearby_vehicles}
