"""The map's labels give way by priority (issue 13 §6): the vehicle's text box sits off the road —
beside the body across its heading, on the side covering the fewest points — and no point label
is drawn over it, over the vehicle, or over a picked target's flag; the picked target keeps its
own label."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PySide6.QtCore import QPointF, QRectF

from kctool.ui.map import label_place


def _road_point(site, horizontal: bool):
    """A point with neighbours on both sides along a straight horizontal (or vertical) road."""
    xy = np.array([(p.x, p.y) for p in site.points])
    for p in site.points:
        a, b = (0, 1) if horizontal else (1, 0)
        same = np.abs(xy[:, b] - (p.y if horizontal else p.x)) < 0.05
        d = xy[same, a] - (p.x if horizontal else p.y)
        if ((d > 0.5) & (d < 6)).any() and ((d < -0.5) & (d > -6)).any():
            return p
    pytest.skip("no straight road in the demo map")


def _zoom(view, x, y, half=9.0):
    view.view_box.setRange(xRange=(x - half, x + half), yRange=(y - half * 0.7, y + half * 0.7), padding=0)
    view.grab()


def _device_box(view, x, y, box) -> QRectF:
    """A (left, top, right, bottom) px box around map (x, y), from the label layer's grid corner."""
    vr = view.labels.viewRect()
    c = view.view_box.mapViewToScene(QPointF(x, y))
    o = view.view_box.mapViewToScene(QPointF(vr.left(), vr.top()))
    left, top, right, bottom = box
    return QRectF(c.x() - o.x() + left, c.y() - o.y() + top, right - left, bottom - top)


def _map_box(item, side=None) -> QRectF:
    left, top, w, h = item.text_box_px(side)
    return item.screen_to_map(left, top, left + w, top + h)


@pytest.mark.parametrize("horizontal", [True, False])
def test_the_vehicle_label_sits_off_the_road(warehouse_view, horizontal):
    view = warehouse_view
    p = _road_point(view.site, horizontal)
    _zoom(view, p.x, p.y)
    theta = 0.0 if horizontal else math.pi / 2
    view.update_vehicle("agv", p.x, p.y, theta, confidence=0.98, task_status=2)
    view.grab()
    item = view.vehicle_item("agv")
    assert item.label_side in (("above", "below") if horizontal else ("right", "left"))
    box = _map_box(item)
    for k in np.linspace(-6, 6, 61):  # the road through the vehicle, ahead and behind
        on_road = QPointF(p.x + k, p.y) if horizontal else QPointF(p.x, p.y + k)
        assert not box.contains(on_road), (item.label_side, k)
    xy = view.labels.xy
    covered = {s: int(label_place._count(xy, _map_box(item, s))) for s in label_place.side_order(item)}
    assert covered[item.label_side] == min(covered.values()), covered
    roads = view.vehicles.road_samples(view.view_box.viewRect())  # nor over another road, where a side is free of them
    on_roads = {s: label_place._count(roads, _map_box(item, s)) > 0 for s in label_place.side_order(item)}
    assert not on_roads[item.label_side] or all(on_roads.values()), on_roads
    # no point label over the vehicle's text box or its body
    left, top, w, h = item.text_box_px()
    text_box = _device_box(view, item.x, item.y, (left, top, left + w, top + h))
    r = item._reach_px(item.pixel())
    body = _device_box(view, item.x, item.y, (-r, -r, r, r))
    drawn = view.labels.last_rects
    assert drawn, "labels are drawn at this zoom"
    bad = [pid for pid, rect in drawn.items() if rect.intersects(text_box) or rect.intersects(body)]
    assert not bad, bad
    # the box follows a turn: driving the other way round the sides swap roles
    view.update_vehicle("agv", p.x, p.y, theta + math.pi / 2)
    view.grab()
    assert item.label_side in (("right", "left") if horizontal else ("above", "below"))


def test_a_picked_target_keeps_its_label_and_its_flag_is_kept_clear(warehouse_view):
    """Zoomed out until labels crowd: for every picked point its own label is drawn and no other
    label covers its flag — where, with the flags' room not reserved, one did."""
    view = warehouse_view
    crowded = 0
    for p in view.site.points[:80]:
        _zoom(view, p.x, p.y, half=35.0)
        flag = _device_box(view, p.x, p.y, label_place.FLAG_BOX)

        def over_flag():
            view.grab()
            return [pid for pid, rect in view.labels.last_rects.items() if pid != str(p.id) and rect.intersects(flag)]

        view.set_targets([p.id])
        assert not over_flag() and str(p.id) in view.labels.last_rects, p.id
        view.labels.first_ids, view.labels.pick_boxes = set(), []  # what the flags would get without
        view.labels.update()
        crowded += bool(over_flag())
        view.set_targets([])
    assert crowded, "somewhere on the demo map a label lies under an unreserved flag"
    p = _road_point(view.site, True)
    _zoom(view, p.x, p.y, half=7.0)
    view.set_targets([p.id])
    view.update_vehicle("agv", p.x + 1.0, p.y, 0.0, confidence=0.9)
    view.grab()
    item = view.vehicle_item("agv")
    assert not _map_box(item).contains(QPointF(p.x, p.y))  # the vehicle's box avoids the pick


def test_point_labels_keep_clear_of_the_box_on_whichever_side_it_is(warehouse_view):
    """Forced onto the road (to the right, over the points ahead), the box still wins over the
    point labels there — which are drawn when nothing is reserved."""
    view = warehouse_view
    p = _road_point(view.site, True)
    _zoom(view, p.x, p.y)
    view.update_vehicle("agv", p.x, p.y, 0.0, confidence=0.98, task_status=2)
    item = view.vehicle_item("agv")
    item.set_label_side("right")
    left, top, w, h = item.text_box_px()
    text_box = _device_box(view, item.x, item.y, (left, top, left + w, top + h))

    def covered():
        view.labels.update()
        view.grab()
        return [pid for pid, rect in view.labels.last_rects.items() if rect.intersects(text_box)]

    view.labels.reserved, view.labels.reserved_boxes = [], []
    assert covered(), "a point label lies under the box when nothing is reserved"
    view.labels.reserved = [(item.x, item.y)]
    view.labels.reserved_boxes = label_place.vehicle_boxes([item])
    assert not covered()


def test_the_vehicle_label_stays_on_the_canvas(warehouse_view):
    """At the canvas's top edge, driving sideways, the box does not go above (off the canvas)."""
    view = warehouse_view
    p = _road_point(view.site, True)
    view.view_box.setRange(xRange=(p.x - 3, p.x + 3), yRange=(p.y - 20, p.y + 0.4), padding=0)
    assert view.view_box.viewRect().bottom() < p.y + 1.0  # the top edge just above the road (y up)
    view.grab()
    view.update_vehicle("agv", p.x, p.y, 0.0, confidence=0.98, task_status=2)
    view.grab()
    item = view.vehicle_item("agv")
    assert view.view_box.viewRect().contains(_map_box(item)), item.label_side
