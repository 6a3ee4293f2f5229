"""MapView: the site map canvas (pyqtgraph, metres, y up, aspect locked).

It draws a `kctool.maps.SiteMap`, live vehicles, and lets the user pick targets, paths, poses
and points on paths. It never sends anything: picks leave as signals, and the bodies for the
requests are built by the Qt-free `kctool.tasks.targets`.

Mouse: wheel zooms, left-drag pans (except with the Pose tool, where it sets the pose; the
middle button still pans), right-drag zooms, right-click opens a small menu. Backspace clears
picks (Esc is STOP everywhere).

The widget composes its parts, one file each: the static layers (`site_layers.SiteLayers`, filled
from `prepared.PreparedMap`, which a worker thread builds for a file), the picking tools
(`picking.Picker`) and the vehicles (`vehicles.Vehicles`); its methods are the one API callers use.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Hashable, Sequence
from typing import Any

import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication, QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QGuiApplication, QKeyEvent
from PySide6.QtWidgets import QGraphicsItem, QMenu, QWidget

from kctool.maps import MapFileError, Point, SiteMap, geometry_of, load_map
from kctool.ui.live_text import Msg
from kctool.ui.map import style
from kctool.ui.map.axes import GridLayer, MapAxis
from kctool.ui.map.layers import colour
from kctool.ui.map.overlays import PickOverlay, RouteItem, TrailItem, VehicleItem
from kctool.ui.map.picking import Picker, Tool
from kctool.ui.map.prepared import PreparedMap, prepare_map
from kctool.ui.map.site_layers import SiteLayers
from kctool.ui.map.style import point_class_key
from kctool.ui.map.vehicles import Vehicles

#: the canvas key that clears targets, path, pose and spot (Esc is STOP everywhere)
CLEAR_KEY, CLEAR_KEY_TEXT = Qt.Key.Key_Backspace, "Backspace"
#: Layer keys for `MapView.set_layer_visible`; a group key ("points", "curves", "areas")
#: hides its members too.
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
     "label": 5, "vehicle": 10, "picks": 20, "grid": 100}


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
        message(object): a short note for a status bar (e.g. "no route between 3 and 9"): a
            `Msg` (shown again in a new language) or, for what is under the mouse, a plain str.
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
    message = Signal(object)

    def __init__(self, parent: QWidget | None = None, *, theme: str = "dark",
                 clock: Callable[[], float] = time.monotonic,
                 footprint: tuple[float, float] = style.FOOTPRINT) -> None:
        self._theme = style.THEMES.get(theme, style.DARK)
        self._vb = MapViewBox(self)
        super().__init__(parent, background=self._theme.background, viewBox=self._vb,
                         axisItems={"left": MapAxis("left"), "bottom": MapAxis("bottom")})
        self.clock = clock
        self.footprint = footprint
        self.site: SiteMap | None = None
        #: the drawing data of the map shown (`kctool.ui.map.prepared`), None before the first
        self.prepared: PreparedMap | None = None
        self._flags: dict[str, bool] = dict.fromkeys(LAYER_KEYS, True)

        pi = self.getPlotItem()
        pi.setMenuEnabled(False)
        pi.hideButtons()
        pi.showGrid(x=True, y=True, alpha=self._theme.grid_alpha)
        self.setAspectLocked(True, ratio=1.0)
        self._vb.disableAutoRange()
        self._style_axes()
        self.setAcceptDrops(True)
        self.setAntialiasing(False)

        self.site_layers = layers = SiteLayers(self._theme, self.add_item)
        self.areas, self.curves, self.forbidden = layers.areas, layers.curves, layers.forbidden
        self.arrows, self.points, self.labels = layers.arrows, layers.points, layers.labels
        self.picks = self.add_item(PickOverlay(), "picks")
        # the axes' grid, over everything on the canvas as pyqtgraph's axes draw it
        self.grid_lines = self.add_item(GridLayer([pi.getAxis("bottom"), pi.getAxis("left")]), "grid")
        self.picker = Picker(self)
        self.vehicles = Vehicles(self)

        self._vb.sigRangeChanged.connect(self.on_range_changed)
        self.scene().sigMouseMoved.connect(self.on_mouse_moved)
        self.setRange(QRectF(-10, -10, 20, 20))

    # -- construction helpers ------------------------------------------------------------------
    def add_item(self, item: pg.GraphicsObject, z: str) -> Any:
        """Put `item` on the canvas at the depth of `z` (a key of `Z`); returns it."""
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
            # the axis (its line and labels; the grid lines are `grid_lines`'): blitted from a
            # cache on other repaints, drawn again when the range or the pens change
            ax.setCacheMode(QGraphicsItem.CacheMode.DeviceCoordinateCache)
        self.setBackground(colour(self._theme.background))

    @property
    def theme(self) -> style.Theme:
        return self._theme

    def set_theme(self, name: str) -> None:
        """"dark" or "light" canvas."""
        self._theme = t = style.THEMES.get(name, style.DARK)
        self._style_axes()
        self.getPlotItem().showGrid(x=True, y=True, alpha=t.grid_alpha)
        self.site_layers.set_theme(t)
        self.vehicles.set_text_colours(t.text_vehicle, t.text_vehicle_back)

    @property
    def view_box(self) -> MapViewBox:
        return self._vb

    # -- the map -------------------------------------------------------------------------------
    def load_map(self, source: PreparedMap | SiteMap | str | os.PathLike[str]) -> SiteMap:
        """Show a map: a SiteMap (e.g. the simulator's), an ``.xmap`` path, or a map a worker
        thread made ready to draw (`prepare_map`; the map loader does for every file opened).

        Raises MapFileError for a file that cannot be read or parsed (the view is unchanged).
        Picks are cleared; vehicles stay, their routes are redrawn on the new map.
        """
        if not isinstance(source, PreparedMap):
            source = prepare_map(source if isinstance(source, SiteMap) else load_map(source))
        self.prepared, self.site = source, source.site
        self.site_layers.show(source)
        self.clear_picks()
        self.vehicles.on_map_changed()
        self.fit_to_map()
        self.map_loaded.emit(self.site)
        return self.site

    def open_file(self, path: str | os.PathLike[str]) -> bool:
        """`load_map` for a user action: errors go to `load_failed` instead of raising."""
        try:
            self.load_map(path)
        except MapFileError as exc:
            self.load_failed.emit(str(exc))
            self.message.emit(Msg.plain(str(exc)))
            return False
        return True

    def counts(self) -> dict[str, Any]:
        """What is drawn: points by class key, curves, forbidden curves, areas by kind."""
        return self.site_layers.counts()

    def map_bounds(self) -> QRectF | None:
        return None if self.prepared is None or self.prepared.bounds is None else QRectF(self.prepared.bounds)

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
        self.site_layers.update_lod(self._vb.viewRect())

    # -- layers ---------------------------------------------------------------------------------
    def layer_visible(self, key: str) -> bool:
        group = _GROUP_OF.get(key)
        return self._flags[key] and (group is None or self._flags[group])

    def set_layer_visible(self, key: str, visible: bool) -> None:
        """Show or hide a layer by key (`LAYER_KEYS`). KeyError for an unknown key."""
        if key not in self._flags:
            raise KeyError(key)
        self._flags[key] = bool(visible)
        self.site_layers.set_visible(self.layer_visible)
        self.picks.setVisible(self.layer_visible("picks"))
        self.vehicles.apply_visibility()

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

    # -- tools and picking (kctool.ui.map.picking) -------------------------------------------------
    @property
    def tool(self) -> Tool:
        return self.picker.tool

    def set_tool(self, tool: Tool | str) -> None:
        self.picker.set_tool(tool)

    @property
    def picked_targets(self) -> list[int]:
        return list(self.picker.targets)

    @property
    def path_waypoints(self) -> list[int]:
        return list(self.picker.waypoints)

    def clear_picks(self) -> None:
        self.picker.clear()

    def set_targets(self, point_ids: Sequence[int]) -> None:
        """Replace the target flags (e.g. by what a request form now holds) without emitting
        anything; ids not on the map are skipped. Path, pose and spot picks stay."""
        self.picker.set_targets(point_ids)

    def pick_at(self, x: float, y: float,
                modifiers: Qt.KeyboardModifier = Qt.KeyboardModifier.NoModifier) -> None:
        """What a left click at map position (x, y) does with the current tool; real clicks
        come through here."""
        self.picker.pick_at(x, y, modifiers)

    def drag_pose(self, x0: float, y0: float, x1: float, y1: float, *, finished: bool) -> None:
        """Pose tool: the drag from (x0, y0) to (x1, y1); emits pose_picked when `finished`
        and the drag was long enough to give a heading (6 px)."""
        self.picker.drag_pose(x0, y0, x1, y1, finished=finished)

    # -- vehicles (kctool.ui.map.vehicles) --------------------------------------------------------
    def vehicle_ids(self) -> list[Hashable]:
        return self.vehicles.ids()

    def vehicle_item(self, vehicle_id: Hashable) -> VehicleItem | None:
        v = self.vehicles.get(vehicle_id)
        return None if v is None else v.item

    def vehicle_trail(self, vehicle_id: Hashable) -> TrailItem | None:
        v = self.vehicles.get(vehicle_id)
        return None if v is None else v.trail

    def vehicle_route(self, vehicle_id: Hashable) -> RouteItem | None:
        v = self.vehicles.get(vehicle_id)
        return None if v is None else v.route

    def update_vehicle(self, vehicle_id: Hashable, x: float, y: float, theta: float, *,
                       confidence: float | None = None, task_status: int | str | None = None,
                       label: str | None = None) -> None:
        """Move a vehicle (created on first use, in the next free colour) to x, y (m), heading
        theta (rad), and add the position to its trail.

        `confidence` is a fraction 0..1, `task_status` a 0x17 task status code or a text;
        None keeps the last value given. `label` replaces the name shown (default: the id).
        """
        self.vehicles.update(vehicle_id, x, y, theta, confidence=confidence, task_status=task_status,
                             label=label)

    def set_route(self, vehicle_id: Hashable, passed_point_ids: Sequence[int],
                  remaining_point_ids: Sequence[int]) -> None:
        """Highlight a vehicle's route: passed points in grey, remaining ones in its colour,
        following the map's curves between consecutive points. Empty lists clear it."""
        self.vehicles.set_route(vehicle_id, passed_point_ids, remaining_point_ids)

    def apply_status(self, vehicle_id: Hashable, command_code: int, body: dict) -> None:
        """Feed a decoded reply body: 0x15, 0x17 (pose), 0x1D (route), 0xAF (pose + route).
        Raises ValueError for another command."""
        self.vehicles.apply_status(vehicle_id, command_code, body)

    def remove_vehicle(self, vehicle_id: Hashable) -> None:
        self.vehicles.remove(vehicle_id)

    def clear_vehicles(self) -> None:
        self.vehicles.clear()

    def refresh_trails(self) -> None:
        """Repaint trails so they keep fading while no new position arrives."""
        self.vehicles.refresh_trails()

    # -- Qt events ------------------------------------------------------------------------------
    def on_mouse_moved(self, scene_pos: QPointF) -> None:
        if self._vb.sceneBoundingRect().contains(scene_pos):
            p = self._vb.mapSceneToView(scene_pos)
            self.cursor_moved.emit(p.x(), p.y())

    def _context_menu(self, pos: QPointF, screen_pos: QPointF) -> None:
        menu = QMenu(self)
        menu.addAction(QCoreApplication.translate("MapView", "Fit to map"), self.fit_to_map)
        text = f"{pos.x():.3f}, {pos.y():.3f}"
        menu.addAction(QCoreApplication.translate("MapView", "Copy coordinates {0}").format(text),
                       lambda: QGuiApplication.clipboard().setText(text))
        menu.addAction(QCoreApplication.translate("MapView", "Clear picks"), self.clear_picks)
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


__all__ = ["CLEAR_KEY", "CLEAR_KEY_TEXT", "LAYER_KEYS", "MapView", "Tool", "point_class_key"]
