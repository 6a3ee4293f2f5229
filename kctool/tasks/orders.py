"""Dispatch orders (0xAE, spec §8.1) and the instant actions that steer them (0xB2, §8.5).

The bookkeeping the protocol leaves to the caller (supplement, "Later-edition fields"):

* order ids count up from 1, one per order;
* task keys start at 1 in each order and go up by 1 with each further 0xAE of the same order;
* sequence numbers place points and paths in the whole order: points even (0, 2, 4 …),
  paths odd (1, 3, 5 …);
* a new task key of the same order starts at the last sequence number of the previous key:
  its first point repeats the previous key's last point (same point id, same sequence number),
  so the two join.

Points are picked by map point id; consecutive picks are joined by the shortest route on the
map (`kctool.maps` routing), and every curve on it becomes a path (path id = curve id, posture
from the curve's driving direction). Without a map, give the path ids yourself.

Actions (supplement "Action set") go on points and paths as plain dicts in the codec's field
names; `action()` fills the execution mode and a fresh action id.
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.maps import RouteError, RouteGraph, SiteMap
from kctool.protocol import actions as A
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.tasks.errors import TaskError

ORDER = 0xAE
INSTANT_ACTION = 0xB2
CTX = "kctool.tasks"  # the catalogue context of the task tools' sentences
#: map curve driving direction → 0xAE path posture
POSTURES = {"forward": 0, "backward": 1, "leftward": 2, "rightward": 3}


@dataclass
class OrderKey:
    """One 0xAE message: a task key of an order, with its points and paths (plain dicts)."""

    order_id: int
    task_key: int
    points: list[dict[str, Any]]
    paths: list[dict[str, Any]] = field(default_factory=list)
    navigation_mode: int = 0
    #: True when the first point repeats the previous key's last one (join rule)
    joins_previous: bool = False

    def body(self) -> dict[str, Any]:
        """The 0xAE request body; checked with the codec (≤512 bytes, U8 counts, ranges)."""
        b = {"order_id": self.order_id, "task_key": self.task_key, "navigation_mode": self.navigation_mode,
             "points": copy.deepcopy(self.points), "paths": copy.deepcopy(self.paths)}
        try:
            p.encode_body(ORDER, p.REQUEST, b)
        except LocalProtocolError as e:
            raise TaskError(_t(QT_TRANSLATE_NOOP(
                "kctool.tasks", "order {order} key {key} ({points} points, {paths} paths): {why} — send fewer points "
                     "now and the rest with OrderBuilder.extend"), order=self.order_id, key=self.task_key,
                points=len(self.points), paths=len(self.paths), why=text_of(e)), field=e.field) from None
        return b

    @property
    def last_sequence(self) -> int:
        return self.points[-1]["sequence"]

    def point_at(self, point_id: int, occurrence: int = 0) -> dict[str, Any]:
        hits = [pt for pt in self.points if pt["point_id"] == point_id]
        if len(hits) <= occurrence:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "point {point} is not in order {order} key {key}"),
                               point=point_id, order=self.order_id, key=self.task_key))
        return hits[occurrence]

    def add_point_action(self, index: int, action: Mapping[str, Any]) -> None:
        """Attach an action to the point at `index` (0-based, in this key)."""
        self._at(self.points, index, "point")["actions"].append(copy.deepcopy(dict(action)))

    def add_path_action(self, index: int, action: Mapping[str, Any]) -> None:
        self._at(self.paths, index, "path")["actions"].append(copy.deepcopy(dict(action)))

    def set_point_angle(self, index: int, angle: float | None) -> None:
        """Ask for a heading (rad, map frame) at a point; None: free."""
        pt = self._at(self.points, index, "point")
        pt["angle"], pt["angle_specified"] = (0.0, 0) if angle is None else (float(angle), 1)

    @staticmethod
    def _at(rows: list, index: int, what: str) -> dict:
        if not -len(rows) <= index < len(rows):
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "there is no {what} {index} (this key has {count})"),
                               what=what, index=index, count=len(rows)), index=index)
        return rows[index]


class OrderBuilder:
    """Builds the 0xAE messages of successive orders and the 0xB2 actions for the active one.

    ``b = OrderBuilder(site)``; ``k1 = b.new_order([1, 5, 9])``; send ``k1.body()``;
    ``k2 = b.extend([12])`` starts at point 9 with 9's sequence number; ``b.pause()`` etc.
    """

    def __init__(self, site: SiteMap | None = None, *, graph: RouteGraph | None = None,
                 first_order_id: int = 1, first_action_id: int = 1) -> None:
        if first_order_id < 1:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "order ids count up from 1")))
        self.site = site
        self.graph = graph if graph is not None else (RouteGraph(site) if site is not None else None)
        self._next_order = first_order_id
        self._action_ids = itertools.count(first_action_id)
        #: the keys sent for the active order, oldest first
        self.keys: list[OrderKey] = []

    @property
    def order_id(self) -> int | None:
        """The active order, or None before the first."""
        return self.keys[-1].order_id if self.keys else None

    @property
    def task_key(self) -> int | None:
        return self.keys[-1].task_key if self.keys else None

    # -- 0xAE ----------------------------------------------------------------------------------

    def new_order(self, point_ids: Sequence[int], *, path_ids: Sequence[int] | None = None) -> OrderKey:
        """A new order (next id) with task key 1; the first point has sequence number 0."""
        points, paths = self._expand(list(point_ids), path_ids)
        key = OrderKey(self._next_order, 1, *_number(points, paths, 0))
        self._next_order += 1
        self.keys = [key]
        return key

    def extend(self, point_ids: Sequence[int], *, path_ids: Sequence[int] | None = None) -> OrderKey:
        """The next task key of the active order, joined on: its first point is the previous key's
        last point, with the same sequence number (prepended when `point_ids` does not start
        there; then `path_ids`, if given, must include the joining path)."""
        if not self.keys:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "there is no order to extend; start one with new_order")))
        prev = self.keys[-1]
        last = prev.points[-1]["point_id"]
        ids = list(point_ids)
        if not ids:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "extend the order by at least one point")))
        if ids[0] != last:
            ids.insert(0, last)
        points, paths = self._expand(ids, path_ids)
        key = OrderKey(prev.order_id, prev.task_key + 1, *_number(points, paths, prev.last_sequence),
                       joins_previous=True)
        self.keys.append(key)
        return key

    def action(self, action_type: int, params: Mapping[str, Any] | bytes | None = None, *,
               exec_mode: int = 0, action_id: int | None = None) -> dict[str, Any]:
        """An action of the action set (fork lift 0x12, tray lift 0x16 …) with a fresh action id."""
        a = {"action_type": action_type, "exec_mode": exec_mode,
             "action_id": next(self._action_ids) if action_id is None else action_id,
             "params": copy.deepcopy(params) if params is not None else {}}
        if isinstance(a["params"], dict) and action_type in A.ACTION_PARAMS:
            a["params"] = {**_defaults(A.ACTION_PARAMS[action_type]), **a["params"]}
        try:
            p.encode_body(INSTANT_ACTION, p.REQUEST, a)
        except LocalProtocolError as e:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "action 0x{code:02X}: {why}"), code=action_type,
                               why=text_of(e)), field=e.field) from None
        return a

    # -- 0xB2 for the active order -------------------------------------------------------------

    def pause(self, *, stop_now: bool = False) -> dict[str, Any]:
        """0xB2 pause: stop at the next point (or at once, gently, with `stop_now`)."""
        return self.action(A.PAUSE, {"order_id": self._active(), "stop_now": int(stop_now)})

    def resume(self) -> dict[str, Any]:
        return self.action(A.RESUME, {"order_id": self._active(), "task_key": self.keys[-1].task_key})

    def cancel(self, *, stop_now: bool = False) -> dict[str, Any]:
        """0xB2 cancel the active order; after it, extend() refuses and new_order() opens the next."""
        body = self.action(A.CANCEL, {"order_id": self._active(), "stop_now": int(stop_now)})
        return body

    def finish(self) -> None:
        """Forget the active order (it was cancelled or completed)."""
        self.keys = []

    # -- internals -----------------------------------------------------------------------------

    def _active(self) -> int:
        if not self.keys:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "no active order")))
        return self.keys[-1].order_id

    def _expand(self, ids: list[int], path_ids: Sequence[int] | None) -> tuple[list[dict], list[dict]]:
        if not ids:
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "an order needs at least one point")))
        if path_ids is not None:
            if len(path_ids) != len(ids) - 1:
                raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "{points} points need {need} path ids between them, got {got}"),
                                   points=len(ids), need=len(ids) - 1, got=len(path_ids)))
            return [_point(i) for i in ids], [_path(pid) for pid in path_ids]
        if self.graph is None:
            if len(ids) == 1:
                return [_point(ids[0])], []
            raise TaskError(_t(QT_TRANSLATE_NOOP("kctool.tasks", "without a map, give the path ids between the points (path_ids=)")))
        points = [_point(ids[0])]
        paths: list[dict] = []
        for a, b in zip(ids, ids[1:]):
            if a == b:
                continue
            try:
                r = self.graph.route(a, b)
            except RouteError as e:
                raise TaskError(_route_refused(a, b, e, self.site)) from None
            for step in r.steps:
                curve = self.site.curves[step.curve_index]
                paths.append(_path(curve.id, POSTURES.get(curve.direction.lower(), 0)))
                points.append(_point(step.end))
        if len(ids) == 1 and self.site is not None and ids[0] not in self.site.points_by_id:
            raise TaskError(_not_on_map(ids[0]))
        return points, paths


def _t(source: str, **args: Any) -> Text:
    return Text(CTX, source, **args)


def _not_on_map(point_id: int) -> Text:
    return _t(QT_TRANSLATE_NOOP("kctool.tasks", "point {point} is not on the map"), point=point_id)


def _route_refused(a: int, b: int, e: RouteError, site: SiteMap | None) -> Text:
    """The routing error as a sentence the GUI translates (the map package words its errors in
    English only): an unknown point, or no route (with the curves left out, as the router says)."""
    for pid in (a, b):
        if site is not None and pid not in site.points_by_id:
            return _t(QT_TRANSLATE_NOOP("kctool.tasks", "no route from point {a} to point {b}: {why}"), a=a, b=b,
                      why=_not_on_map(pid))
    return _t(QT_TRANSLATE_NOOP("kctool.tasks", "no route from point {a} to point {b}: {why}"), a=a, b=b,
              why=Text.plain(str(e)))


def _defaults(layout) -> dict[str, Any]:
    from kctool.tasks.kinds import default_record

    return default_record(layout)


def _point(point_id: int) -> dict[str, Any]:
    return {"sequence": 0, "point_id": point_id, "angle": 0.0, "angle_specified": 0, "actions": []}


def _path(path_id: int, posture: int = 0) -> dict[str, Any]:
    return {"sequence": 1, "path_id": path_id, "fixed_angle": 0.0, "fix_angle_mode": 0, "posture": posture,
            "max_speed": 0.0, "max_angular_speed": 0.0, "actions": []}


def _number(points: list[dict], paths: list[dict], start: int) -> tuple[list[dict], list[dict]]:
    """Points start, start+2 …; the path after point k gets the odd number between."""
    for k, pt in enumerate(points):
        pt["sequence"] = start + 2 * k
    for k, pa in enumerate(paths):
        pa["sequence"] = start + 2 * k + 1
    return points, paths
