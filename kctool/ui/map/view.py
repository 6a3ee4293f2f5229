"""MapView: the site map canvas (pyqtgraph, metres, y up, aspect locked).

It draws a `kctool.maps.SiteMap`, live vehicles, and lets the user pick targets, paths, poses
and points on paths. It never sends anything: picks leave as signals, and the bodies for the
requests are built by the Qt-free `kctool.tasks.targets`.

Mouse: wheel zooms, left-drag pans (except with the Pose tool, where it sets the pose; the
middle button still pans), right-drag zooms, right-click opens a small menu. Esc clears picks.
"""

from __future__ import annotations

import enum
import math
import os
import time
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QGuiApplication, QKeyEvent
from PySide6.QtWidgets import QGraphicsItem, QMenu, QWidget

from kctool.maps import MapFileError, Point, RouteError, SiteMap, geometry_of, load_map
from kctool.maps.model import AREA_CLASSES
from kctool.tasks import targets
from kctool.ui.map import label_place, style
from kctool.ui.map.layers import AreaLayer, ArrowLayer, CurveLayer, LabelLayer, PointLayer, colour, rect_mask
from kctool.ui.map.overlays import PickOverlay, RouteItem, TrailItem, VehicleItem, route_polyline
from kctool.ui.map.status import read_status, task_status_text


class Tool(str, enum.Enum):
    """What a left click (or drag, for POSE) on the canvas does."""

    SELECT = "select"                #: pan; a click selects a point (no signal beyond hover)
    TARGET = "target"                #: click a point → point_picked; shift-click extends a path
    PATH = "path"                    #: click successive points → path_picked
    POSE = "pose"                    #: press at the position, drag towards the heading → pose_picked
    POINT_ON_PATH = "point_on_path"  #: click a curve → point_on_path_picked


#: Layer keys for `MapView.set_layer_visible`; a group key ("points", "curves", "areas")
#: hides its members too.
#: the canvas key that clears targets, path, pose and spot (Esc is STOP everywhere)
CLEAR_KEY, CLEAR_KEY_TEXT = Qt.Key.Key_Backspace, "Backspace"
POINT_LAYERS = tuple(f"point:{c}" for c in style.POINT_CLASS_ORDER)
AREA_LAYERS = tuple(f"area:{k}" for k in style.AREA_ORDER)
LAYER_GROUPS: dict[str, tuple[str, ...]] = {
    "points": POINT_LAYERS,
    "curves": ("curves:normal", "curves:forbidden"),
    "areas": AREA_LAYERS,
}
LAYER_KEYS: tuple[str, ...] = (
    "points", *POINT_LAYERS, "labels", "curves", "curves:normal", "curves:forbidden", "arrows",
    "areas", *AREA_LAYERS, "vehicles", "trail", "route", "picks",
)
_GROUP_OF = {leaf: group for group, leaves in LAYER_GROUPS.items() for leaf in leaves}

Z = {"area": -30, "curve": -20, "arrow": -19, "route": -10, "trail": -9, "point": 0,
     "label": 5, "vehicle": 10, "picks": 20}


def point_class_key(class_name: str) -> str:
    return class_name if class_name in style.POINT_STYLES else "other"


@dataclass
class _Vehicle:
    colour: str
    item: VehicleItem
    trail: TrailItem
    route: RouteItem
    label: str = ""
    confidence: float | None = None
    task_status: int | str | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    label_key: tuple | None = None  # where its text box side was last chosen (label_place)


class MapViewBox(pg.ViewBox):
    """Routes left clicks and (with the Pose tool) left drags to the MapView."""

    def __init__(self, owner: MapView) -> None:
        super().__init__(enableMenu=False)
        self._owner = owner

    def mouseClickEvent(self, ev) -> None:  # noqa: N802, ANN001 - pyqtgraph hook
        pos = self.mapSceneToView(ev.scenePos())
        if ev.button() == Qt.MouseButton.LeftButton:
            ev.accept()
            self._owner.pick_at(pos.x(), pos.y(), ev.modifiers())
        elif ev.button() == Qt.MouseButton.RightButton:
            ev.accept()
            self._owner._context_menu(pos, ev.screenPos())
        else:
            super().mouseClickEvent(ev)

    def mouseDragEvent(self, ev, axis=None) -> None:  # noqa: N802, ANN001
        if self._owner.tool is Tool.POSE and ev.button() == Qt.MouseButton.LeftButton:
            ev.accept()
            a = self.mapSceneToView(ev.buttonDownScenePos(Qt.MouseButton.LeftButton))
            b = self.mapSceneToView(ev.scenePos())
            self._owner.drag_pose(a.x(), a.y(), b.x(), b.y(), finished=ev.isFinish())
            return
        super().mouseDragEvent(ev, axis)


class MapView(pg.PlotWidget):
    """The site map canvas.

    Signals:
        point_picked(int): Target tool, a point clicked (its id).
        targets_changed(list): Target tool, every target picked so far in click order (ids),
            what `targets.order_from_points` turns into a 0xAE order.
        path_picked(list): Path tool (or shift-click with the Target tool), every point id of
            the path so far, start and end included, routed over the map between the clicked
            points (what 0x16 ``path_points`` takes); emitted from the second point on.
        pose_picked(float, float, float): Pose tool, x, y (m) at the press and the heading
            (rad, map frame) of the drag, for 0x14.
        point_on_path_picked(int, int, float, float, float): Point-on-path tool, the curve's
            start and end point ids and the nearest spot on it: x, y (m), tangent (rad).
        cursor_moved(float, float): the map coordinates under the mouse.
        map_loaded(object): the SiteMap now shown.
        load_failed(str): why a file could not be opened.
        tool_changed(str): the `Tool` value now active.
        message(str): a short note for a status bar (e.g. "no route between 3 and 9").
    """

    point_picked = Signal(int)
    targets_changed = Signal(list)
    path_picked = Signal(list)
    pose_picked = Signal(float, float, float)
    point_on_path_picked = Signal(int, int, float, float, float)
    cursor_moved = Signal(float, float)
    map_loaded = Signal(object)
    load_failed = Signal(str)
    tool_changed = Signal(str)
    message = Signal(str)

    def __init__(self, parent: QWidget | None = None, *, theme: str = "dark",
                 clock: Callable[[], float] = time.monotonic,
                 footprint: tuple[float, float] = style.FOOTPRINT) -> None:
        self._theme = style.THEMES.get(theme, style.DARK)
        self._vb = MapViewBox(self)
        super().__init__(parent, background=self._theme.background, viewBox=self._vb)
        self.clock = clock
        self.footprint = footprint
        self.site: SiteMap | None = None
        self._tool = Tool.SELECT
        self._flags: dict[str, bool] = dict.fromkeys(LAYER_KEYS, True)
        self._vehicles: dict[Hashable, _Vehicle] = {}
        self._targets: list[int] = []
        self._waypoints: list[int] = []
        self._index_of_id: dict[int, int] = {}

        pi = self.getPlotItem()
        pi.setMenuEnabled(False)
        pi.hideButtons()
        pi.showGrid(x=True, y=True, alpha=self._theme.grid_alpha)
        self.setAspectLocked(True, ratio=1.0)
        self._vb.disableAutoRange()
        self._style_axes()
        self.setAcceptDrops(True)
        self.setAntialiasing(False)

        t = self._theme
        self.areas: dict[str, AreaLayer] = {}
        for kind in style.AREA_ORDER:
            fill, outline = style.AREA_STYLES[kind]
            self.areas[kind] = self._add(AreaLayer(fill, outline, t.area_label, t.label_back), "area")
        self.curves = self._add(CurveLayer(t.curve), "curve")
        self.forbidden = self._add(CurveLayer(t.curve_forbidden, dashed=True), "curve")
        self.arrows = self._add(ArrowLayer(t.arrow, t.curve_forbidden), "arrow")
        self.points: dict[str, PointLayer] = {}
        for cls in style.POINT_CLASS_ORDER:
            self.points[cls] = self._add(PointLayer(*style.POINT_STYLES[cls]), "point")
        self.labels = self._add(LabelLayer(t.label, t.label_back), "label")
        self.picks = self._add(PickOverlay(), "picks")
        self.picks.on_changed = self._reserve_for_picks  # point labels give way to the flags

        self._vb.sigRangeChanged.connect(self.on_range_changed)
        self.scene().sigMouseMoved.connect(self.on_mouse_moved)
        self.setRange(QRectF(-10, -10, 20, 20))

    # -- construction helpers ------------------------------------------------------------------
    def _add(self, item: pg.GraphicsObject, z: str) -> Any:
        item.setZValue(Z[z])
        self._vb.addItem(item, ignoreBounds=True)
        return item

    def _style_axes(self) -> None:
        pi = self.getPlotItem()
        for name in ("left", "bottom"):
            ax = pi.getAxis(name)
            ax.setPen(pg.mkPen(colour(self._theme.axis)))
            ax.setTextPen(pg.mkPen(colour(self._theme.axis)))
            ax.setStyle(tickLength=-5)
            # the grid is drawn by the axes over the whole canvas: blitted from a cache when a
            # vehicle moves, drawn again when the range or the pens change
            ax.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        self.setBackground(colour(self._theme.background))

    def set_theme(self, name: str) -> None:
        """"dark" or "light" canvas."""
        self._theme = t = style.THEMES.get(name, style.DARK)
        self._style_axes()
        self.getPlotItem().showGrid(x=True, y=True, alpha=t.grid_alpha)
        self.curves.set_colour(t.curve)
        self.forbidden.set_colour(t.curve_forbidden)
        self.arrows.set_colours(t.arrow, t.curve_forbidden)
        self.labels.set_colours(t.label, t.label_back)
        for layer in self.areas.values():
            layer.set_text_colours(t.area_label, t.label_back)
        for v in self._vehicles.values():
            v.item.set_text_colours(t.text_vehicle, t.text_vehicle_back)

    @property
    def view_box(self) -> MapViewBox:
        return self._vb

    # -- the map -------------------------------------------------------------------------------
    def load_map(self, source: SiteMap | str | os.PathLike[str]) -> SiteMap:
        """Show a map: a SiteMap (e.g. the simulator's) or an ``.xmap`` path.

        Raises MapFileError for a file that cannot be read or parsed (the view is unchanged).
        Picks are cleared; vehicles stay, their routes are redrawn on the new map.
        """
        site = source if isinstance(source, SiteMap) else load_map(source)
        self.site = site
        geo = geometry_of(site)
        xy = geo.point_xy
        classes = np.array([point_class_key(p.class_name) for p in site.points], dtype=object)
        for cls, layer in self.points.items():
            layer.set_points(xy[classes == cls] if len(classes) else np.zeros((0, 2)))
        self.labels.set_points(xy, [str(p.id) for p in site.points], [p.name for p in site.points])
        self._index_of_id = {}
        for i, p in enumerate(site.points):
            self._index_of_id.setdefault(p.id, i)
        forbidden = np.array([c.is_forbidden for c in site.curves], dtype=bool)
        self.curves.set_curves(geo, ~forbidden)
        self.forbidden.set_curves(geo, forbidden)
        self.arrows.set_curves(geo, forbidden)
        for kind, layer in self.areas.items():
            layer.set_areas(site.areas_of(AREA_CLASSES[kind]))
        self.clear_picks()
        for v in self._vehicles.values():
            v.route.set_route(site, v.route.passed_ids, v.route.remaining_ids)
        self.fit_to_map()
        self.map_loaded.emit(site)
        return site

    def open_file(self, path: str | os.PathLike[str]) -> bool:
        """`load_map` for a user action: errors go to `load_failed` instead of raising."""
        try:
            self.load_map(path)
        except MapFileError as exc:
            self.load_failed.emit(str(exc))
            self.message.emit(str(exc))
            return False
        return True

    def counts(self) -> dict[str, Any]:
        """What is drawn: points by class key, curves, forbidden curves, areas by kind."""
        return {
            "points": {cls: layer.count for cls, layer in self.points.items()},
            "curves": self.curves.count,
            "forbidden": self.forbidden.count,
            "areas": {kind: layer.count for kind, layer in self.areas.items()},
        }

    def map_bounds(self) -> QRectF | None:
        if self.site is None:
            return None
        b = geometry_of(self.site).bounds()
        if b is None:
            return None
        return QRectF(b.min_x, b.min_y, max(b.width, 1.0), max(b.height, 1.0))

    def fit_to_map(self) -> None:
        rect = self.map_bounds()
        if rect is not None:
            m = max(0.05 * max(rect.width(), rect.height()), 1.0)  # room for labels at the edge
            self._vb.setRange(rect=rect.adjusted(-m, -m, m, m), padding=0)

    def pixel_size(self) -> float:
        """Metres per screen pixel."""
        sx, sy = self._vb.viewPixelSize()
        return float(max(sx, sy)) if sx and sy else 1.0

    # -- level of detail ------------------------------------------------------------------------
    def on_range_changed(self, *args: object) -> None:
        rect = self._vb.viewRect()
        for layer in self.points.values():
            layer.update_lod(rect)

    # -- layers ---------------------------------------------------------------------------------
    def layer_visible(self, key: str) -> bool:
        group = _GROUP_OF.get(key)
        return self._flags[key] and (group is None or self._flags[group])

    def set_layer_visible(self, key: str, visible: bool) -> None:
        """Show or hide a layer by key (`LAYER_KEYS`). KeyError for an unknown key."""
        if key not in self._flags:
            raise KeyError(key)
        self._flags[key] = bool(visible)
        for cls, layer in self.points.items():
            layer.setVisible(self.layer_visible(f"point:{cls}"))
        self.curves.setVisible(self.layer_visible("curves:normal"))
        self.forbidden.setVisible(self.layer_visible("curves:forbidden"))
        self.arrows.setVisible(self.layer_visible("arrows"))
        self.labels.setVisible(self.layer_visible("labels"))
        for kind, layer in self.areas.items():
            layer.setVisible(self.layer_visible(f"area:{kind}"))
        self.picks.setVisible(self.layer_visible("picks"))
        for v in self._vehicles.values():
            self._apply_vehicle_visibility(v)

    def _apply_vehicle_visibility(self, v: _Vehicle) -> None:
        v.item.setVisible(self._flags["vehicles"])
        v.trail.setVisible(self._flags["trail"])
        v.route.setVisible(self._flags["route"])

    # -- lookup ---------------------------------------------------------------------------------
    def point_near(self, x: float, y: float, tolerance_px: float = style.PICK_TOLERANCE_PX
                   ) -> Point | None:
        """The point nearest (x, y) if within `tolerance_px` screen pixels."""
        if self.site is None:
            return None
        hit = geometry_of(self.site).nearest_point(x, y)
        if hit is None or hit[1] > tolerance_px * self.pixel_size():
            return None
        return hit[0]

    def find_point(self, text: str) -> Point | None:
        """A point by id (digits) or name: exact name first (case-insensitive), then prefix,
        then substring. None if nothing matches."""
        if self.site is None:
            return None
        text = text.strip()
        if not text:
            return None
        head = text.split()[0]
        if head.isdigit() and int(head) in self.site.points_by_id:
            return self.site.points_by_id[int(head)]
        low = text.lower()
        for test in (lambda n: n == low, lambda n: n.startswith(low), lambda n: low in n):
            for p in self.site.points:
                if p.name and test(p.name.lower()):
                    return p
        return None

    def centre_on_point(self, point_id: int, *, highlight: bool = True, span: float = 24.0) -> bool:
        """Centre the view on a point, zooming in to about `span` metres if further out, and
        ring it. False if the id is unknown."""
        if self.site is None or point_id not in self.site.points_by_id:
            return False
        p = self.site.points_by_id[point_id]
        (x0, x1), (y0, y1) = self._vb.viewRange()
        w, h = x1 - x0, y1 - y0
        if max(w, h) > span * 2:
            k = span / max(w, h)
            w, h = w * k, h * k
        self._vb.setRange(rect=QRectF(p.x - w / 2, p.y - h / 2, w, h), padding=0)
        if highlight:
            self.picks.highlight = (p.x, p.y)
            self.picks.changed()
        return True

    def describe(self, x: float, y: float) -> str:
        """One line about what is under (x, y): a point's id, name and class, if any."""
        p = self.point_near(x, y)
        if p is None:
            return ""
        name = f" “{p.name}”" if p.name else ""
        qr = f" QR {p.qr_id}" if p.qr_id else ""
        return f"#{p.id}{name} · {p.class_name}{qr}"

    # -- tools and picking ----------------------------------------------------------------------
    @property
    def tool(self) -> Tool:
        return self._tool

    def set_tool(self, tool: Tool | str) -> None:
        tool = Tool(tool)
        if tool is self._tool:
            return
        self._tool = tool
        cursors = {Tool.SELECT: Qt.CursorShape.OpenHandCursor,
                   Tool.TARGET: Qt.CursorShape.PointingHandCursor,
                   Tool.PATH: Qt.CursorShape.PointingHandCursor,
                   Tool.POSE: Qt.CursorShape.CrossCursor,
                   Tool.POINT_ON_PATH: Qt.CursorShape.CrossCursor}
        self.viewport().setCursor(cursors[tool])
        self.tool_changed.emit(tool.value)

    @property
    def picked_targets(self) -> list[int]:
        return list(self._targets)

    @property
    def path_waypoints(self) -> list[int]:
        return list(self._waypoints)

    def clear_picks(self) -> None:
        self._targets.clear()
        self._waypoints.clear()
        self.picks.clear()

    def set_targets(self, point_ids: Sequence[int]) -> None:
        """Replace the target flags (e.g. by what a request form now holds) without emitting
        anything; ids not on the map are skipped. Path, pose and spot picks stay."""
        site = self.site
        ids = [int(i) for i in point_ids if site is not None and int(i) in site.points_by_id]
        self._targets = ids
        self.picks.targets = [(i, site.point(i).x, site.point(i).y) for i in ids] if site else []
        self.picks.changed()

    def pick_at(self, x: float, y: float,
                modifiers: Qt.KeyboardModifier = Qt.KeyboardModifier.NoModifier) -> None:
        """What a left click at map position (x, y) does with the current tool; real clicks
        come through here."""
        if self.site is None:
            return
        tool = self._tool
        shift = bool(modifiers & Qt.KeyboardModifier.ShiftModifier)
        if tool is Tool.POINT_ON_PATH:
            self._pick_spot(x, y)
            return
        if tool is Tool.POSE:
            self.message.emit(self.tr("Press at the position and drag towards the heading"))
            return
        point = self.point_near(x, y)
        if point is None:
            if tool is not Tool.SELECT:
                self.message.emit(self.tr("No point here"))
            return
        if tool is Tool.PATH or (tool is Tool.TARGET and shift):
            self._extend_path(point)
        elif tool is Tool.TARGET:
            self._targets.append(point.id)
            self.picks.targets.append((point.id, point.x, point.y))
            self.picks.changed()
            self.point_picked.emit(point.id)
            self.targets_changed.emit(list(self._targets))
        else:
            self.picks.highlight = (point.x, point.y)
            self.picks.changed()
            self.message.emit(self.describe(point.x, point.y))

    def _extend_path(self, point: Point) -> None:
        assert self.site is not None
        if self._waypoints and self._waypoints[-1] == point.id:
            return
        waypoints = [*self._waypoints, point.id]
        try:
            full = targets.expand_path(self.site, waypoints)
        except RouteError as exc:
            self.message.emit(str(exc))
            return
        self._waypoints = waypoints
        self.picks.path_waypoints = [(pid, self.site.point(pid).x, self.site.point(pid).y)
                                     for pid in waypoints]
        self.picks.path_xy = route_polyline(self.site, full)
        self.picks.changed()
        if len(full) >= 2:
            self.path_picked.emit(full)

    def _pick_spot(self, x: float, y: float) -> None:
        assert self.site is not None
        spot = targets.spot_on_curve(self.site, x, y)
        if spot is None or spot.distance > style.PICK_TOLERANCE_PX * self.pixel_size():
            self.message.emit(self.tr("No path here"))
            return
        self.picks.spot = (spot.x, spot.y, spot.theta)
        self.picks.changed()
        self.point_on_path_picked.emit(spot.curve.start_id, spot.curve.end_id,
                                       spot.x, spot.y, spot.theta)

    def drag_pose(self, x0: float, y0: float, x1: float, y1: float, *, finished: bool) -> None:
        """Pose tool: the drag from (x0, y0) to (x1, y1); emits pose_picked when `finished`
        and the drag was long enough to give a heading (6 px)."""
        theta = math.atan2(y1 - y0, x1 - x0)
        long_enough = math.hypot(x1 - x0, y1 - y0) >= 6 * self.pixel_size()
        if long_enough:
            self.picks.pose = (x0, y0, theta)
            self.picks.changed()
        if finished:
            if long_enough:
                self.pose_picked.emit(x0, y0, theta)
            else:
                self.message.emit(self.tr("Drag further to give the heading"))

    # -- vehicles -------------------------------------------------------------------------------
    def _vehicle(self, vehicle_id: Hashable) -> _Vehicle:
        v = self._vehicles.get(vehicle_id)
        if v is None:
            used = {x.colour for x in self._vehicles.values()}  # the first colour no vehicle wears
            spec = next((c for c in style.VEHICLE_COLOURS if c not in used),
                        style.VEHICLE_COLOURS[len(self._vehicles) % len(style.VEHICLE_COLOURS)])
            t = self._theme
            item = self._add(VehicleItem(spec, self.footprint, t.text_vehicle, t.text_vehicle_back),
                             "vehicle")
            trail = self._add(TrailItem(spec, self.clock), "trail")
            route = self._add(RouteItem(spec), "route")
            v = _Vehicle(spec, item, trail, route, label=str(vehicle_id))
            self._vehicles[vehicle_id] = v
            self._apply_vehicle_visibility(v)
        return v

    def vehicle_ids(self) -> list[Hashable]:
        return list(self._vehicles)

    def vehicle_item(self, vehicle_id: Hashable) -> VehicleItem | None:
        v = self._vehicles.get(vehicle_id)
        return None if v is None else v.item

    def vehicle_trail(self, vehicle_id: Hashable) -> TrailItem | None:
        v = self._vehicles.get(vehicle_id)
        return None if v is None else v.trail

    def vehicle_route(self, vehicle_id: Hashable) -> RouteItem | None:
        v = self._vehicles.get(vehicle_id)
        return None if v is None else v.route

    def update_vehicle(self, vehicle_id: Hashable, x: float, y: float, theta: float, *,
                       confidence: float | None = None, task_status: int | str | None = None,
                       label: str | None = None) -> None:
        """Move a vehicle (created on first use, in the next free colour) to x, y (m), heading
        theta (rad), and add the position to its trail.

        `confidence` is a fraction 0..1, `task_status` a 0x17 task status code or a text;
        None keeps the last value given. `label` replaces the name shown (default: the id).
        """
        v = self._vehicle(vehicle_id)
        if confidence is not None:
            v.confidence = confidence
        if task_status is not None:
            v.task_status = task_status
        if label is not None:
            v.label = label
        v.item.set_pose(x, y, theta)
        v.trail.add(x, y)
        v.item.set_text(self._vehicle_text(v))
        self._place_vehicle_label(v)
        self.labels.reserved = [(w.item.x, w.item.y) for w in self._vehicles.values()]  # labels give way

    def _place_vehicle_label(self, v: _Vehicle) -> None:
        """The text box off the road (`label_place.choose_side`, again once the vehicle moved a
        label cell, turned or the zoom changed), and the exact boxes point labels keep clear of."""
        it = v.item
        px = it.pixel()
        shown = self._vb.viewRect()
        key = (round(it.x / (16 * px)), round(it.y / (16 * px)), round(it.theta / (math.pi / 8)) % 16,
               it.text_box_px("right")[2:], round(math.log(px), 2),
               round(shown.left() / (16 * px)), round(shown.top() / (16 * px)))
        if key != v.label_key:
            v.label_key = key
            others = [(w.item.x, w.item.y) for w in self._vehicles.values() if w is not v]
            others += [(x, y) for _, x, y in self.picks.targets]
            it.set_label_side(label_place.choose_side(it, self.labels.xy, v.route.remaining, others, shown,
                                                      self._road_samples))
        boxes = label_place.vehicle_boxes(w.item for w in self._vehicles.values())
        shape = [b[2:] for b in boxes]
        if shape != [b[2:] for b in self.labels.reserved_boxes]:  # a side or a box changed: thin again
            self.labels.update()
        self.labels.reserved_boxes = boxes

    def _road_samples(self, near: QRectF) -> np.ndarray | None:
        """The curves passing `near` (found on the drawing's coarse samples) sampled finely
        (`label_place.ROAD_STEP`), as rows of x, y: only a few curves, even on a large map."""
        if self.site is None or not self.site.curves:
            return None
        geo = geometry_of(self.site)
        step = CurveLayer.LEVELS[0]
        coarse = geo.paths(step)
        hit = rect_mask(coarse.x, coarse.y, near, margin=step)
        curves = np.unique(coarse.curve_index[hit])
        if not curves.size:
            return None
        fine = geo.sample(curves, label_place.ROAD_STEP)
        return np.column_stack([fine.x, fine.y])

    def _reserve_for_picks(self) -> None:
        ids, boxes = label_place.pick_boxes(self.picks)
        if ids != self.labels.first_ids or boxes != self.labels.pick_boxes:
            self.labels.first_ids, self.labels.pick_boxes = ids, boxes
            self.labels.update()

    def _vehicle_text(self, v: _Vehicle) -> str:
        from kctool.ui.i18n import lang

        parts = []
        if v.confidence is not None:
            parts.append(f"{v.confidence * 100:.0f}%")
        if isinstance(v.task_status, int):
            parts.append(task_status_text(v.task_status, lang()))
        elif v.task_status:
            parts.append(str(v.task_status))
        return _shown_name(v.label) + ("\n" + " · ".join(parts) if parts else "")

    def set_route(self, vehicle_id: Hashable, passed_point_ids: Sequence[int],
                  remaining_point_ids: Sequence[int]) -> None:
        """Highlight a vehicle's route: passed points in grey, remaining ones in its colour,
        following the map's curves between consecutive points. Empty lists clear it."""
        v = self._vehicle(vehicle_id)
        v.route.set_route(self.site, [int(i) for i in passed_point_ids],
                          [int(i) for i in remaining_point_ids])

    def apply_status(self, vehicle_id: Hashable, command_code: int, body: dict) -> None:
        """Feed a decoded reply body: 0x15, 0x17 (pose), 0x1D (route), 0xAF (pose + route).
        Raises ValueError for another command."""
        upd = read_status(command_code, body)
        if upd.pose is not None:
            self.update_vehicle(vehicle_id, *upd.pose, confidence=upd.confidence,
                                task_status=upd.task_status)
        elif upd.task_status is not None and vehicle_id in self._vehicles:
            v = self._vehicles[vehicle_id]
            v.task_status = upd.task_status
            v.item.set_text(self._vehicle_text(v))
            self._place_vehicle_label(v)
        if upd.route is not None:
            self.set_route(vehicle_id, *upd.route)

    def remove_vehicle(self, vehicle_id: Hashable) -> None:
        v = self._vehicles.pop(vehicle_id, None)
        if v is not None:
            for item in (v.item, v.trail, v.route):
                self._vb.removeItem(item)

    def clear_vehicles(self) -> None:
        for vid in list(self._vehicles):
            self.remove_vehicle(vid)

    def refresh_trails(self) -> None:
        """Repaint trails so they keep fading while no new position arrives."""
        for v in self._vehicles.values():
            v.trail.update()

    # -- Qt events ------------------------------------------------------------------------------
    def on_mouse_moved(self, scene_pos: QPointF) -> None:
        if self._vb.sceneBoundingRect().contains(scene_pos):
            p = self._vb.mapSceneToView(scene_pos)
            self.cursor_moved.emit(p.x(), p.y())

    def _context_menu(self, pos: QPointF, screen_pos: QPointF) -> None:
        menu = QMenu(self)
        menu.addAction(self.tr("Fit to map"), self.fit_to_map)
        text = f"{pos.x():.3f}, {pos.y():.3f}"
        menu.addAction(self.tr("Copy coordinates {0}").format(text),
                       lambda: QGuiApplication.clipboard().setText(text))
        menu.addAction(self.tr("Clear picks"), self.clear_picks)
        menu.popup(screen_pos.toPoint())

    # The scene leaves presses on empty canvas unaccepted (no item takes them), but the canvas
    # does handle them (picking, panning): accept, so they do not travel on to the parents.
    def mousePressEvent(self, ev) -> None:  # noqa: N802, ANN001 - Qt override
        super().mousePressEvent(ev)
        ev.accept()

    def mouseReleaseEvent(self, ev) -> None:  # noqa: N802, ANN001
        super().mouseReleaseEvent(ev)
        ev.accept()

    def keyPressEvent(self, ev: QKeyEvent) -> None:  # noqa: N802 - Qt override
        if ev.key() == CLEAR_KEY:  # Esc is STOP everywhere (kctool.ui.stopkeys)
            self.clear_picks()
            ev.accept()
            return
        super().keyPressEvent(ev)

    @staticmethod
    def _map_file(ev) -> str | None:  # noqa: ANN001 - QDragEnterEvent / QDropEvent
        md = ev.mimeData()
        if not md.hasUrls():
            return None
        for url in md.urls():
            if url.isLocalFile() and url.toLocalFile().lower().endswith(".xmap"):
                return url.toLocalFile()
        return None

    def dragEnterEvent(self, ev) -> None:  # noqa: N802, ANN001
        if self._map_file(ev):
            ev.acceptProposedAction()
        else:
            ev.ignore()

    def dragMoveEvent(self, ev) -> None:  # noqa: N802, ANN001
        if self._map_file(ev):
            ev.acceptProposedAction()
        else:
            ev.ignore()

    def dropEvent(self, ev) -> None:  # noqa: N802, ANN001
        path = self._map_file(ev)
        if path:
            ev.acceptProposedAction()
            # the panel's worker-thread loader when there is one (kctool.ui.map.loader)
            (getattr(self, "file_opener", None) or self.open_file)(path)
        else:
            ev.ignore()


def _shown_name(label: str) -> str:
    """The vehicle's name in the user's language (the built-in simulator's is translated)."""
    from kctool.ui.connection.profiles import SIMULATOR_NAME

    if label == SIMULATOR_NAME:
        from PySide6.QtCore import QCoreApplication

        return QCoreApplication.translate("ConnectionBar", "Built-in simulator")
    return label
