"""Directed routing over a map's curves: which curves a vehicle may take, and the shortest way.

Each curve is one directed edge from its start point to its end point; a two-way road is two
curves (in real maps one `id` with two `secondary_id`s). The curve's `direction` is the driving
posture (forward, backward, …) and never reverses the edge; a graph may be limited to the
postures a vehicle can drive. Forbidden curves and curves touching a closed examine area are
left out, and `excluded` says why, so a caller can explain a missing route.

Used by the simulator, 0x16 specified paths (point ids as strings), 0xAE orders (U32 ids)
and QR segments (see `Route.steps`).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable
from dataclasses import dataclass

from kctool.maps.errors import RouteError
from kctool.maps.geometry import geometry_of
from kctool.maps.model import CurveKey, ExamineArea, SiteMap


@dataclass(frozen=True, slots=True)
class Step:
    """One curve of a route: from point `start` to `end`, `length` metres, driven `direction`."""

    curve: CurveKey
    start: int
    end: int
    length: float
    direction: str
    curve_index: int


@dataclass(frozen=True, slots=True)
class Route:
    """`points` visited in order (start and goal included), the `curves` between them
    (one fewer), total `length` in metres."""

    points: tuple[int, ...]
    curves: tuple[CurveKey, ...]
    length: float
    steps: tuple[Step, ...] = ()


class RouteGraph:
    """The drivable graph of a map under given rules; build once, query many times.

    `postures`: driving postures allowed (None = all); `include_forbidden`: also use curves
    marked ``is_forbidden``; `respect_examine_areas`: leave out curves that touch a closed
    examine area.
    """

    def __init__(
        self,
        site: SiteMap,
        *,
        postures: Iterable[str] | None = None,
        include_forbidden: bool = False,
        respect_examine_areas: bool = True,
    ) -> None:
        self.site = site
        geo = geometry_of(site)
        allowed = None if postures is None else {p.lower() for p in postures}
        known = site.points_by_id
        blocked: dict[int, str] = {}
        if respect_examine_areas:
            for area in site.areas:
                if isinstance(area, ExamineArea) and area.closed and len(area.vertices) >= 3:
                    for i in map(int, geo.curves_touching(area.vertices).nonzero()[0]):
                        blocked.setdefault(i, f"crosses closed examine_area id={area.id}")
        self.excluded: dict[int, str] = {}
        self.adjacency: dict[int, list[tuple[int, float, int]]] = {pid: [] for pid in known}
        for i, c in enumerate(site.curves):
            a, b = c.start.point_id, c.end.point_id
            if a not in known or b not in known:
                self.excluded[i] = "an endpoint is not on the map"
            elif c.is_forbidden and not include_forbidden:
                self.excluded[i] = "is_forbidden"
            elif allowed is not None and c.direction.lower() not in allowed:
                self.excluded[i] = f"posture {c.direction!r} not allowed"
            elif i in blocked:
                self.excluded[i] = blocked[i]
            elif not math.isfinite(float(geo.lengths[i])):
                self.excluded[i] = "shape could not be computed"
            else:
                self.adjacency[a].append((b, float(geo.lengths[i]), i))

    def route(self, from_id: int, to_id: int) -> Route:
        """Shortest route by length. Raises RouteError if an id is unknown or no route exists."""
        for pid in (from_id, to_id):
            if pid not in self.adjacency:
                raise RouteError(f"point {pid} is not on the map")
        if from_id == to_id:
            return Route(points=(from_id,), curves=(), length=0.0)
        dist = {from_id: 0.0}
        back: dict[int, tuple[int, int]] = {}
        heap = [(0.0, from_id)]
        done: set[int] = set()
        while heap:
            d, node = heapq.heappop(heap)
            if node in done:
                continue
            if node == to_id:
                break
            done.add(node)
            for nxt, length, ci in self.adjacency[node]:
                nd = d + length
                if nd < dist.get(nxt, math.inf):
                    dist[nxt] = nd
                    back[nxt] = (node, ci)
                    heapq.heappush(heap, (nd, nxt))
        if to_id not in back:
            raise RouteError(f"no route from point {from_id} to point {to_id}{self._why()}")
        steps: list[Step] = []
        node = to_id
        while node != from_id:
            prev, ci = back[node]
            c = self.site.curves[ci]
            steps.append(Step(c.key, prev, node, float(geometry_of(self.site).lengths[ci]),
                              c.direction, ci))
            node = prev
        steps.reverse()
        return Route(
            points=(from_id, *(s.end for s in steps)),
            curves=tuple(s.curve for s in steps),
            length=dist[to_id],
            steps=tuple(steps),
        )

    def _why(self) -> str:
        if not self.excluded:
            return ""
        reasons: dict[str, int] = {}
        for reason in self.excluded.values():
            reasons[reason] = reasons.get(reason, 0) + 1
        parts = ", ".join(f"{n} {r}" for r, n in sorted(reasons.items()))
        return f" (curves left out: {parts})"

    def reachable_from(self, point_id: int) -> set[int]:
        seen = {point_id}
        stack = [point_id]
        while stack:
            for nxt, _, _ in self.adjacency.get(stack.pop(), ()):
                if nxt not in seen:
                    seen.add(nxt)
                    stack.append(nxt)
        return seen

    def components(self) -> list[set[int]]:
        """Strongly connected components (iterative Tarjan), largest first: within one, every
        point can reach every other."""
        index: dict[int, int] = {}
        low: dict[int, int] = {}
        on_stack: set[int] = set()
        stack: list[int] = []
        out: list[set[int]] = []
        counter = 0
        for root in self.adjacency:
            if root in index:
                continue
            work = [(root, iter(self.adjacency[root]))]
            index[root] = low[root] = counter
            counter += 1
            stack.append(root)
            on_stack.add(root)
            while work:
                node, it = work[-1]
                advanced = False
                for nxt, _, _ in it:
                    if nxt not in index:
                        index[nxt] = low[nxt] = counter
                        counter += 1
                        stack.append(nxt)
                        on_stack.add(nxt)
                        work.append((nxt, iter(self.adjacency[nxt])))
                        advanced = True
                        break
                    if nxt in on_stack:
                        low[node] = min(low[node], index[nxt])
                if advanced:
                    continue
                work.pop()
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[node])
                if low[node] == index[node]:
                    comp: set[int] = set()
                    while True:
                        w = stack.pop()
                        on_stack.discard(w)
                        comp.add(w)
                        if w == node:
                            break
                    out.append(comp)
        out.sort(key=len, reverse=True)
        return out


def route(site: SiteMap, from_id: int, to_id: int, **options: object) -> Route:
    """Shortest route between two point ids; `options` as for RouteGraph."""
    return RouteGraph(site, **options).route(from_id, to_id)  # type: ignore[arg-type]
