"""How a pick on the map changes the request form's body. Qt-free (kctool.maps + targets).

The map integration (`kctool.ui.map.integration`) asks these for the body it then puts into
the form; nothing here sends anything.

* `navigate_body(new, current)` — a fresh 0x16 body from `targets`, keeping the settings the
  user chose in the 0x16 form that are not about *where* to go.
* `append_to_order(site, order, point_id)` — the 0xAE body with one more target at its end,
  the curves to it routed over the map (`targets.order_from_points`).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

from kctool.maps import SiteMap
from kctool.tasks import targets

#: 0x16 fields carried over from the form when a pick replaces the destination: how to drive,
#: not where to.
NAVIGATE_KEEP = ("traffic_control", "stop_at_next_point", "speed_factor", "forbidden_paths")
#: 0x16 operations a pick keeps (both create a task); any other (cancel, pause …) becomes start.
NAVIGATE_KEEP_OPERATIONS = (0, 4)
#: 0xAE header fields carried over when points are appended.
ORDER_KEEP = ("order_id", "task_key", "navigation_mode")


def navigate_body(new: Mapping[str, Any], current: Mapping[str, Any] | None = None) -> dict:
    """`new` (a `targets` 0x16 body) with `NAVIGATE_KEEP` taken from `current` (the 0x16 form's
    body, None when the form shows another command). Fields in neither stay out, so the form
    resets them to their defaults (a point target drops an old path and mode-1 coordinates)."""
    body = dict(new)
    if current:
        for key in NAVIGATE_KEEP:
            if key in current:
                body[key] = copy.deepcopy(current[key])
        if current.get("operation") in NAVIGATE_KEEP_OPERATIONS:
            body["operation"] = current["operation"]
    return body


def order_point_ids(order: Mapping[str, Any] | None) -> list[int]:
    """The point ids of a 0xAE body in sequence order."""
    points = (order or {}).get("points") or []
    return [int(p.get("point_id", 0)) for p in sorted(points, key=lambda p: p.get("sequence", 0))]


def append_to_order(site: SiteMap, order: Mapping[str, Any] | None, point_id: int) -> dict:
    """The 0xAE body `order` with `point_id` appended as its new last target.

    An empty order becomes the one-point order `targets.order_from_points(site, [point_id])`;
    otherwise the route from the order's last point to `point_id` is appended (points and the
    paths between them, sequence numbers going on from the last point's: points even, paths
    odd when the order was built this way). Entries already in the order are kept as they are,
    with whatever the user edited in them. Clicking the last point again changes nothing.

    Raises `kctool.maps.RouteError` for an unknown point or one the order's end cannot reach.
    """
    order = dict(order or {})
    points = sorted(order.get("points") or [], key=lambda p: p.get("sequence", 0))
    paths = sorted(order.get("paths") or [], key=lambda p: p.get("sequence", 0))
    head = {k: order[k] for k in ORDER_KEEP if k in order}
    if not points:
        body = targets.order_from_points(site, [point_id], **_ids(head))
        body.update(head)
        return body
    last = points[-1]
    if int(last.get("point_id", 0)) == int(point_id):
        return {**order, "points": copy.deepcopy(points), "paths": copy.deepcopy(paths)}
    step = targets.order_from_points(site, [int(last["point_id"]), int(point_id)])
    base = int(last.get("sequence", 2 * (len(points) - 1)))
    new_points = [{**p, "sequence": base + p["sequence"]} for p in step["points"][1:]]
    new_paths = [{**c, "sequence": base + c["sequence"]} for c in step["paths"]]
    return {**order, "points": copy.deepcopy(points) + new_points,
            "paths": copy.deepcopy(paths) + new_paths}


def _ids(head: Mapping[str, Any]) -> dict:
    return {k: head[k] for k in ("order_id", "task_key") if k in head}
