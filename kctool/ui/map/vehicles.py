"""The vehicles on the canvas: each one's body and text box, fading trail and route, in its own
colour; its text box placed off the road; its pose, task status and route fed from decoded
replies.

    vehicles = Vehicles(view)                  # MapView makes one; its vehicle methods come here
    vehicles.update(vid, x, y, theta, confidence=0.9)
    vehicles.apply_status(vid, 0x17, body)
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from PySide6.QtCore import QCoreApplication, QRectF

from kctool.maps import geometry_of
from kctool.ui.map import label_place, style
from kctool.ui.map.layers import CurveLayer, rect_mask
from kctool.ui.map.overlays import RouteItem, TrailItem, VehicleItem
from kctool.ui.map.status import read_status, task_status_text

if TYPE_CHECKING:
    from kctool.ui.map.view import MapView


@dataclass
class Vehicle:
    """One vehicle's items and what its text box says."""

    colour: str
    item: VehicleItem
    trail: TrailItem
    route: RouteItem
    label: str = ""
    confidence: float | None = None
    task_status: int | str | None = None
    label_key: tuple | None = None  # where its text box side was last chosen (label_place)


class Vehicles:
    """The vehicles of one `MapView`, by id (created on first use, in the next free colour)."""

    def __init__(self, view: MapView) -> None:
        self._view = view
        self._by_id: dict[Hashable, Vehicle] = {}

    # -- the set ----------------------------------------------------------------------------------
    def ids(self) -> list[Hashable]:
        return list(self._by_id)

    def get(self, vehicle_id: Hashable) -> Vehicle | None:
        return self._by_id.get(vehicle_id)

    def __iter__(self):  # noqa: ANN204
        return iter(self._by_id.values())

    def _vehicle(self, vehicle_id: Hashable) -> Vehicle:
        v = self._by_id.get(vehicle_id)
        if v is None:
            used = {x.colour for x in self._by_id.values()}  # the first colour no vehicle wears
            spec = next((c for c in style.VEHICLE_COLOURS if c not in used),
                        style.VEHICLE_COLOURS[len(self._by_id) % len(style.VEHICLE_COLOURS)])
            view, t = self._view, self._view.theme
            item = view.add_item(VehicleItem(spec, view.footprint, t.text_vehicle, t.text_vehicle_back), "vehicle")
            trail = view.add_item(TrailItem(spec, view.clock), "trail")
            route = view.add_item(RouteItem(spec), "route")
            v = Vehicle(spec, item, trail, route, label=str(vehicle_id))
            self._by_id[vehicle_id] = v
            self.apply_visibility(v)
        return v

    def remove(self, vehicle_id: Hashable) -> None:
        v = self._by_id.pop(vehicle_id, None)
        if v is not None:
            for item in (v.item, v.trail, v.route):
                self._view.view_box.removeItem(item)

    def clear(self) -> None:
        for vid in list(self._by_id):
            self.remove(vid)

    # -- what they show ---------------------------------------------------------------------------
    def update(self, vehicle_id: Hashable, x: float, y: float, theta: float, *,
               confidence: float | None = None, task_status: int | str | None = None,
               label: str | None = None) -> None:
        """`MapView.update_vehicle`."""
        v = self._vehicle(vehicle_id)
        if confidence is not None:
            v.confidence = confidence
        if task_status is not None:
            v.task_status = task_status
        if label is not None:
            v.label = label
        v.item.set_pose(x, y, theta)
        v.trail.add(x, y)
        v.item.set_text(self._text(v))
        self._place_label(v)
        self._view.labels.reserved = [(w.item.x, w.item.y) for w in self._by_id.values()]  # labels give way

    def set_route(self, vehicle_id: Hashable, passed_point_ids: Sequence[int],
                  remaining_point_ids: Sequence[int]) -> None:
        """`MapView.set_route`."""
        v = self._vehicle(vehicle_id)
        v.route.set_route(self._view.site, [int(i) for i in passed_point_ids],
                          [int(i) for i in remaining_point_ids])

    def apply_status(self, vehicle_id: Hashable, command_code: int, body: dict) -> None:
        """`MapView.apply_status`."""
        upd = read_status(command_code, body)
        if upd.pose is not None:
            self.update(vehicle_id, *upd.pose, confidence=upd.confidence, task_status=upd.task_status)
        elif upd.task_status is not None and vehicle_id in self._by_id:
            v = self._by_id[vehicle_id]
            v.task_status = upd.task_status
            v.item.set_text(self._text(v))
            self._place_label(v)
        if upd.route is not None:
            self.set_route(vehicle_id, *upd.route)

    def on_map_changed(self) -> None:
        """A new map is shown: the routes are drawn again over its curves."""
        for v in self._by_id.values():
            v.route.set_route(self._view.site, v.route.passed_ids, v.route.remaining_ids)

    def refresh_trails(self) -> None:
        for v in self._by_id.values():
            v.trail.update()

    def apply_visibility(self, v: Vehicle | None = None) -> None:
        """Each vehicle's body, trail and route shown as the view's layer switches say."""
        visible = self._view.layer_visible
        for w in (self._by_id.values() if v is None else (v,)):
            w.item.setVisible(visible("vehicles"))
            w.trail.setVisible(visible("trail"))
            w.route.setVisible(visible("route"))

    def set_text_colours(self, text: str, back: str) -> None:
        for v in self._by_id.values():
            v.item.set_text_colours(text, back)

    # -- the text box -----------------------------------------------------------------------------
    def _place_label(self, v: Vehicle) -> None:
        """The text box off the road (`label_place.choose_side`, again once the vehicle moved a
        label cell, turned or the zoom changed), and the exact boxes point labels keep clear of."""
        it, labels = v.item, self._view.labels
        px = it.pixel()
        shown = self._view.view_box.viewRect()
        key = (round(it.x / (16 * px)), round(it.y / (16 * px)), round(it.theta / (math.pi / 8)) % 16,
               it.text_box_px("right")[2:], round(math.log(px), 2),
               round(shown.left() / (16 * px)), round(shown.top() / (16 * px)))
        if key != v.label_key:
            v.label_key = key
            others = [(w.item.x, w.item.y) for w in self._by_id.values() if w is not v]
            others += [(x, y) for _, x, y in self._view.picks.targets]
            it.set_label_side(label_place.choose_side(it, labels.xy, v.route.remaining, others, shown,
                                                      self.road_samples))
        boxes = label_place.vehicle_boxes(w.item for w in self._by_id.values())
        shape = [b[2:] for b in boxes]
        if shape != [b[2:] for b in labels.reserved_boxes]:  # a side or a box changed: thin again
            labels.update()
        labels.reserved_boxes = boxes

    def road_samples(self, near: QRectF) -> np.ndarray | None:
        """The curves passing `near` (found on the drawing's coarse samples) sampled finely
        (`label_place.ROAD_STEP`), as rows of x, y: only a few curves, even on a large map."""
        site = self._view.site
        if site is None or not site.curves:
            return None
        geo = geometry_of(site)
        step = CurveLayer.LEVELS[0]
        coarse = geo.paths(step)
        hit = rect_mask(coarse.x, coarse.y, near, margin=step)
        curves = np.unique(coarse.curve_index[hit])
        if not curves.size:
            return None
        fine = geo.sample(curves, label_place.ROAD_STEP)
        return np.column_stack([fine.x, fine.y])

    @staticmethod
    def _text(v: Vehicle) -> str:
        from kctool.ui.i18n import lang

        parts = []
        if v.confidence is not None:
            parts.append(f"{v.confidence * 100:.0f}%")
        if isinstance(v.task_status, int):
            parts.append(task_status_text(v.task_status, lang()))
        elif v.task_status:
            parts.append(str(v.task_status))
        return shown_name(v.label) + ("\n" + " · ".join(parts) if parts else "")


def shown_name(label: str) -> str:
    """The vehicle's name in the user's language (the built-in simulator's is translated)."""
    from kctool.ui.connection.profiles import SIMULATOR_NAME

    if label == SIMULATOR_NAME:
        return QCoreApplication.translate("ConnectionBar", "Built-in simulator")
    return label


__all__ = ["Vehicle", "Vehicles", "shown_name"]
