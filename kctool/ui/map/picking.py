"""Picking on the canvas: the tool a left click uses, and what it picked — targets (flags), a path
routed over the map between clicked points, a pose dragged out, a spot on a curve.

`Picker` keeps the picks and draws them on the view's `PickOverlay`; what it picked leaves as the
`MapView`'s signals (it never sends anything), and what it has to say (no point here, no route)
as the view's `message` — a `Msg`, so a status line shows it again in a new language.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt

from kctool.maps import Point, RouteError
from kctool.tasks import targets
from kctool.ui.live_text import Msg
from kctool.ui.map import label_place, style
from kctool.ui.map.notes import note
from kctool.ui.map.overlays import route_polyline

if TYPE_CHECKING:
    from kctool.ui.map.view import MapView

class Tool(str, enum.Enum):
    """What a left click (or drag, for POSE) on the canvas does."""

    SELECT = "select"                #: pan; a click selects a point (no signal beyond hover)
    TARGET = "target"                #: click a point → point_picked; shift-click extends a path
    PATH = "path"                    #: click successive points → path_picked
    POSE = "pose"                    #: press at the position, drag towards the heading → pose_picked
    POINT_ON_PATH = "point_on_path"  #: click a curve → point_on_path_picked


_CURSORS = {Tool.SELECT: Qt.CursorShape.OpenHandCursor,
            Tool.TARGET: Qt.CursorShape.PointingHandCursor,
            Tool.PATH: Qt.CursorShape.PointingHandCursor,
            Tool.POSE: Qt.CursorShape.CrossCursor,
            Tool.POINT_ON_PATH: Qt.CursorShape.CrossCursor}


class Picker:
    """The tool and the picks of one `MapView` (its `picker`)."""

    def __init__(self, view: MapView) -> None:
        self._view = view
        self.tool = Tool.SELECT
        self.targets: list[int] = []
        self.waypoints: list[int] = []
        view.picks.on_changed = self.reserve_labels  # point labels give way to the flags

    def set_tool(self, tool: Tool | str) -> None:
        tool = Tool(tool)
        if tool is self.tool:
            return
        self.tool = tool
        self._view.viewport().setCursor(_CURSORS[tool])
        self._view.tool_changed.emit(tool.value)

    def clear(self) -> None:
        self.targets.clear()
        self.waypoints.clear()
        self._view.picks.clear()

    def set_targets(self, point_ids: Sequence[int]) -> None:
        """`MapView.set_targets`."""
        site, picks = self._view.site, self._view.picks
        ids = [int(i) for i in point_ids if site is not None and int(i) in site.points_by_id]
        self.targets = ids
        picks.targets = [(i, site.point(i).x, site.point(i).y) for i in ids] if site else []
        picks.changed()

    def pick_at(self, x: float, y: float,
                modifiers: Qt.KeyboardModifier = Qt.KeyboardModifier.NoModifier) -> None:
        """`MapView.pick_at`: what a left click at map position (x, y) does with the tool."""
        view = self._view
        if view.site is None:
            return
        tool = self.tool
        shift = bool(modifiers & Qt.KeyboardModifier.ShiftModifier)
        if tool is Tool.POINT_ON_PATH:
            self._pick_spot(x, y)
            return
        if tool is Tool.POSE:
            view.message.emit(note("MapView", QT_TRANSLATE_NOOP(
                "MapView", "Press at the position and drag towards the heading")))
            return
        point = view.point_near(x, y)
        if point is None:
            if tool is not Tool.SELECT:
                view.message.emit(note("MapView", QT_TRANSLATE_NOOP("MapView", "No point here")))
            return
        if tool is Tool.PATH or (tool is Tool.TARGET and shift):
            self._extend_path(point)
        elif tool is Tool.TARGET:
            self.targets.append(point.id)
            view.picks.targets.append((point.id, point.x, point.y))
            view.picks.changed()
            view.point_picked.emit(point.id)
            view.targets_changed.emit(list(self.targets))
        else:
            view.picks.highlight = (point.x, point.y)
            view.picks.changed()
            view.message.emit(view.describe(point.x, point.y))

    def _extend_path(self, point: Point) -> None:
        view = self._view
        site = view.site
        assert site is not None
        if self.waypoints and self.waypoints[-1] == point.id:
            return
        waypoints = [*self.waypoints, point.id]
        try:
            full = targets.expand_path(site, waypoints)
        except RouteError as exc:
            view.message.emit(Msg.plain(str(exc)))
            return
        self.waypoints = waypoints
        view.picks.path_waypoints = [(pid, site.point(pid).x, site.point(pid).y) for pid in waypoints]
        view.picks.path_xy = route_polyline(site, full)
        view.picks.changed()
        if len(full) >= 2:
            view.path_picked.emit(full)

    def _pick_spot(self, x: float, y: float) -> None:
        view = self._view
        assert view.site is not None
        spot = targets.spot_on_curve(view.site, x, y)
        if spot is None or spot.distance > style.PICK_TOLERANCE_PX * view.pixel_size():
            view.message.emit(note("MapView", QT_TRANSLATE_NOOP("MapView", "No path here")))
            return
        view.picks.spot = (spot.x, spot.y, spot.theta)
        view.picks.changed()
        view.point_on_path_picked.emit(spot.curve.start_id, spot.curve.end_id, spot.x, spot.y, spot.theta)

    def drag_pose(self, x0: float, y0: float, x1: float, y1: float, *, finished: bool) -> None:
        """`MapView.drag_pose`."""
        view = self._view
        theta = math.atan2(y1 - y0, x1 - x0)
        long_enough = math.hypot(x1 - x0, y1 - y0) >= 6 * view.pixel_size()
        if long_enough:
            view.picks.pose = (x0, y0, theta)
            view.picks.changed()
        if finished:
            if long_enough:
                view.pose_picked.emit(x0, y0, theta)
            else:
                view.message.emit(note("MapView", QT_TRANSLATE_NOOP("MapView", "Drag further to give the heading")))

    def reserve_labels(self) -> None:
        """The picked targets' labels first, and their flags kept free of the other labels."""
        labels = self._view.labels
        ids, boxes = label_place.pick_boxes(self._view.picks)
        if ids != labels.first_ids or boxes != labels.pick_boxes:
            labels.first_ids, labels.pick_boxes = ids, boxes
            labels.update()


__all__ = ["Picker", "Tool"]
