"""Where the map's labels go (issue 13 §6): the vehicle's text box off the road, and the boxes
point labels keep clear of (priority: vehicles, picked targets, then points).

A vehicle drives along its heading, so the road it is on runs through its body in that direction:
the text box goes beside the body *across* the heading on screen (above/below a vehicle driving
sideways, right/left of one driving up or down), behind it next, ahead of it (over the path it is
about to take) last. Of those sides the one covering least wins — map points, any road (curve
samples), its remaining route, picked targets and other vehicles, and a box cut off by the
canvas's edge worst of all — the preference order breaking ties.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence

import numpy as np
from PySide6.QtCore import QRectF

from kctool.ui.map.layers import rect_mask
from kctool.ui.map.overlays import PickOverlay, VehicleItem

#: what a box covering each costs: a map point (a station on a road), the vehicle's remaining
#: route (any sample under the box), a picked target or another vehicle
POINT_COST, ROUTE_COST, TARGET_COST = 1.0, 6.0, 20.0
#: a road (a sample of any curve of the map) under the box
ROAD_COST = 4.0
#: how finely the roads near the vehicle are sampled for that (m)
ROAD_STEP = 0.25
#: a box (partly) outside the canvas is cut off: worse than covering a few points
OFF_CANVAS_COST = 50.0

#: the device-px box a picked target's flag (and its number) takes around the point
FLAG_BOX = (-4.0, -34.0, 22.0, 5.0)
#: a path waypoint's numbered disc
WAYPOINT_BOX = (-9.0, -9.0, 9.0, 9.0)


def side_order(item: VehicleItem) -> list[str]:
    """The sides to try, best first: across the heading on screen, then behind, ahead last."""
    sx = 1.0 if item.x_grows_right() else -1.0
    sy = -1.0 if item.y_grows_up() else 1.0
    hx, hy = math.cos(item.theta) * sx, math.sin(item.theta) * sy  # the heading on screen, y down
    if abs(hx) >= abs(hy):  # driving sideways on screen
        return ["above", "below", "left" if hx > 0 else "right", "right" if hx > 0 else "left"]
    return ["right", "left", "above" if hy > 0 else "below", "below" if hy > 0 else "above"]


def _count(xy: np.ndarray, rect) -> int:
    if xy is None or not len(xy):
        return 0
    return int(np.count_nonzero(rect_mask(xy[:, 0], xy[:, 1], rect)))


def _near(xy: np.ndarray | None, rect: QRectF) -> np.ndarray | None:
    """The rows of `xy` inside `rect` (one pass over a large array, not one per side)."""
    if xy is None or not len(xy):
        return None
    return xy[rect_mask(xy[:, 0], xy[:, 1], rect)]


def choose_side(item: VehicleItem, points_xy: np.ndarray, route_xy: np.ndarray | None = None,
                avoid_xy: Sequence[tuple[float, float]] = (), visible: QRectF | None = None,
                road_xy: np.ndarray | Callable[[QRectF], np.ndarray | None] | None = None) -> str:
    """The side of `item`'s body its text box covers least of the map on (see the module doc);
    a side whose box leaves `visible` (the canvas's map rect) is taken only if all do."""
    order = side_order(item)
    if not item.text:
        return order[0]
    avoid = np.array(avoid_xy, dtype=float).reshape(-1, 2)
    rects = {}
    for side in order:
        left, top, w, h = item.text_box_px(side)
        rects[side] = item.screen_to_map(left, top, left + w, top + h)
    around = QRectF(rects[order[0]])
    for r in rects.values():
        around = around.united(r)
    if callable(road_xy):  # the roads near the candidate boxes, sampled on demand
        road_xy = road_xy(around)
    points_xy, route_xy, road_xy = _near(points_xy, around), _near(route_xy, around), _near(road_xy, around)
    best, best_cost = order[0], math.inf
    for side in order:
        rect = rects[side]
        cost = (POINT_COST * _count(points_xy, rect)
                + (ROAD_COST if _count(road_xy, rect) else 0.0)
                + (ROUTE_COST if _count(route_xy, rect) else 0.0)
                + TARGET_COST * _count(avoid, rect)
                + (OFF_CANVAS_COST if visible is not None and not visible.contains(rect) else 0.0))
        if cost < best_cost - 1e-9:  # a later side must be strictly better
            best, best_cost = side, cost
        if best_cost == 0.0:
            break
    return best


def vehicle_boxes(items: Iterable[VehicleItem]) -> list[tuple[float, float, float, float, float, float]]:
    """Each vehicle's body and (where shown) text box as (x, y, left, top, right, bottom): a map
    anchor and a box around it in screen px — what point labels must not cover."""
    out = []
    for it in items:
        if not it.isVisible():
            continue
        r = it._reach_px(it.pixel()) + it.PAD_PX
        out.append((it.x, it.y, -r, -r, r, r))
        if it.text and VehicleItem.labels_visible:
            left, top, w, h = it.text_box_px()
            out.append((it.x, it.y, left - 2, top - 2, left + w + 2, top + h + 2))
    return out


def pick_boxes(picks: PickOverlay) -> tuple[set[str], list[tuple[float, float, float, float, float, float]]]:
    """The picked points' ids (labelled before other points) and the boxes their flags and
    numbered discs keep free."""
    ids = {str(i) for i, _, _ in picks.targets} | {str(i) for i, _, _ in picks.path_waypoints}
    boxes = [(x, y, *FLAG_BOX) for _, x, y in picks.targets]
    boxes += [(x, y, *WAYPOINT_BOX) for _, x, y in picks.path_waypoints]
    return ids, boxes
