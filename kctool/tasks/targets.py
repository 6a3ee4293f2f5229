"""Request bodies built from what was picked on the map. Qt-free: kctool.maps and the protocol.

Each function returns the plain ``dict`` that ``kctool.protocol.encode_request`` takes for one
command; counts (``point_count``, ``path_count``, ``path_point_count``) are left out because
the codec derives them. Nothing here sends anything.

* 0x16 navigate: `navigate_to_point_body` (mode 0), `specified_path_body` (mode 0 with
  ``specify_path`` = 1), `point_on_path_body` (mode 1).
* 0x14 relocate: `relocate_body`.
* 0xAE order: `order_from_points` — the clicked points in click order, with the curves between
  them routed over the map graph (`kctool.maps.RouteGraph`: forbidden curves and closed
  examine areas avoided).

Errors: an unknown point id or two points with no drivable route between them raise
`kctool.maps.RouteError`; an empty list raises ValueError. Field ranges (8-character point id
text, 128 path points, 255 order points …) are checked by the codec, not repeated here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from kctool.maps import Curve, RouteError, RouteGraph, SiteMap, geometry_of, nearest_curve
from kctool.protocol.commands.dispatch import NavWay, Posture
from kctool.protocol.commands.laser import NavMode, NavOperation

#: Curve.direction (driving posture) → OrderRequest path ``posture`` code (spec §8.1).
POSTURE_CODES = {"forward": Posture.FORWARD, "backward": Posture.BACKWARD, "leftward": Posture.CRAB_LEFT,
                 "rightward": Posture.CRAB_RIGHT}

START = int(NavOperation.START)
_TO_POINT, _TO_PATH_POINT = int(NavMode.TO_POINT), int(NavMode.TO_PATH_POINT)


def _graph(site: SiteMap, graph: RouteGraph | None) -> RouteGraph:
    if graph is not None:
        return graph
    cache = site.__dict__  # one graph per (immutable) map, as kctool.maps.geometry_of does
    g = cache.get("_kctool_ui_route_graph")
    if g is None:
        g = RouteGraph(site)
        cache["_kctool_ui_route_graph"] = g
    return g


def _dedupe(point_ids: Sequence[int]) -> list[int]:
    out: list[int] = []
    for pid in point_ids:
        pid = int(pid)
        if not out or out[-1] != pid:
            out.append(pid)
    return out


@dataclass(frozen=True, slots=True)
class RoutedPath:
    """`points`: every point passed, waypoints included, in order; `curves`: the curve taken
    between points[i] and points[i + 1] (one fewer than points)."""

    points: tuple[int, ...]
    curves: tuple[Curve, ...]
    length: float


def route_through(site: SiteMap, waypoints: Sequence[int], *,
                  graph: RouteGraph | None = None) -> RoutedPath:
    """The shortest drivable way through `waypoints` in order (consecutive duplicates
    dropped). Raises RouteError (unknown id, no route) or ValueError (no waypoint)."""
    ids = _dedupe(waypoints)
    if not ids:
        raise ValueError("no point given")
    g = _graph(site, graph)
    if ids[0] not in g.adjacency:
        raise RouteError(f"point {ids[0]} is not on the map")
    points = [ids[0]]
    curves: list[Curve] = []
    length = 0.0
    for a, b in zip(ids, ids[1:]):
        r = g.route(a, b)
        points.extend(r.points[1:])
        curves.extend(site.curves[s.curve_index] for s in r.steps)
        length += r.length
    return RoutedPath(tuple(points), tuple(curves), length)


def expand_path(site: SiteMap, waypoints: Sequence[int], *,
                graph: RouteGraph | None = None) -> list[int]:
    """Every point id from the first waypoint to the last along the map graph (what 0x16
    ``path_points`` wants: adjacent points, start and end included)."""
    return list(route_through(site, waypoints, graph=graph).points)


def navigate_to_point_body(point_id: int | str, *, operation: int = START) -> dict:
    """0x16, mode 0: go to one point. The spec carries the id as text (8 characters)."""
    return {"operation": operation, "mode": _TO_POINT, "specify_path": 0, "point_id": str(point_id)}


def specified_path_body(point_ids: Sequence[int], *, operation: int = START) -> dict:
    """0x16, mode 0 with ``specify_path`` = 1: go to the last point along exactly these points
    (adjacent on the map, start and end included — see `expand_path`)."""
    ids = [int(p) for p in point_ids]
    if not ids:
        raise ValueError("a specified path needs at least one point")
    return {"operation": operation, "mode": _TO_POINT, "specify_path": 1, "point_id": str(ids[-1]),
            "path_points": ids}


def point_on_path_body(curve: Curve | tuple[int, int], x: float, y: float, theta: float, *,
                       operation: int = START) -> dict:
    """0x16, mode 1: go to (x, y) on the curve from ``path_start_id`` to ``path_end_id``,
    arriving with heading `theta` (rad)."""
    if isinstance(curve, Curve):
        start_id, end_id = curve.start_id, curve.end_id
    else:
        start_id, end_id = curve
    return {"operation": operation, "mode": _TO_PATH_POINT, "specify_path": 0,
            "path_start_id": int(start_id), "path_end_id": int(end_id),
            "target_x": float(x), "target_y": float(y), "target_theta": float(theta)}


def relocate_body(x: float, y: float, theta: float) -> dict:
    """0x14: tell the vehicle where it is (metres, heading in rad)."""
    return {"x": float(x), "y": float(y), "angle": float(theta)}


def order_from_points(site: SiteMap, point_ids: Sequence[int], *, order_id: int = 1,
                      task_key: int = 1, graph: RouteGraph | None = None) -> dict:
    """0xAE body through `point_ids` in click order, the route between them from the map.

    ``points`` get even sequence numbers (0, 2, 4 …), ``paths`` odd ones (1, 3, 5 …), each path
    lying between the points numbered one below and one above it. A path's ``path_id`` is the
    curve's ``id``; its ``posture`` and fixed-angle settings are copied from the curve so the
    order agrees with the map; speeds stay 0 (map default).

    The data area is limited to 512 bytes (12 + 20 per point + 28 per path): a route of more
    than eleven points does not fit in one datagram and the codec refuses it; send such an order
    in parts (raising ``task_key``) — this function does not split.
    """
    routed = route_through(site, point_ids, graph=graph)
    points = [{"sequence": 2 * i, "point_id": pid} for i, pid in enumerate(routed.points)]
    paths = []
    for i, c in enumerate(routed.curves):
        path = {"sequence": 2 * i + 1, "path_id": c.id,
                "posture": int(POSTURE_CODES.get(c.direction.lower(), Posture.FORWARD))}
        if c.is_navi_fix_angle in (1, 2):
            path["fix_angle_mode"] = c.is_navi_fix_angle
            path["fixed_angle"] = math.remainder(c.nav_fix_angle, 2 * math.pi)
        paths.append(path)
    return {"order_id": order_id, "task_key": task_key, "navigation_mode": int(NavWay.SPLICE),
            "points": points, "paths": paths}


@dataclass(frozen=True, slots=True)
class CurveSpot:
    """A spot on a curve: the curve, the position, the travel heading there (rad), the
    distance from the query position (m) and the arc length from the curve's start (m)."""

    curve: Curve
    x: float
    y: float
    theta: float
    distance: float
    s: float


def spot_on_curve(site: SiteMap, x: float, y: float) -> CurveSpot | None:
    """The nearest spot to (x, y) on the nearest curve; None on a map without curves."""
    hit = nearest_curve(site, x, y)
    if hit is None:
        return None
    curve, distance, s = hit
    pose = geometry_of(site).shape(curve).point_at(s)
    return CurveSpot(curve, pose.x, pose.y, pose.angle, distance, s)
