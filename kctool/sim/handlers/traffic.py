"""Traffic resources 0x70/0x71 (supplement): the vehicle's outstanding path requests, and
the dispatcher's answer."""

from __future__ import annotations

from kctool.sim.handlers.context import Reply, Request


def traffic_request(req: Request, body: dict) -> Reply:
    pending = req.vehicle.traffic.pending()
    return 0, {"request": 1 if pending else 0,
               "paths": [{"path_id": p & 0xFFFF, "end_point_id": e & 0xFFFF} for p, e in pending]}


def traffic_result(req: Request, body: dict) -> Reply:
    paths = [(p["path_id"], p["end_point_id"]) for p in body.get("paths", [])]
    req.vehicle.traffic.result(body.get("result") == 1, paths)
    return 0, None


HANDLERS = {0x70: traffic_request, 0x71: traffic_result}
