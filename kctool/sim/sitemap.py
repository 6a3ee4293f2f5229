"""The simulator's view of a site map: a thin adapter over `kctool.maps`.

It adds what the simulator needs and the map package does not offer (yet): routing that
avoids a caller's forbidden paths, finding an order's path by curve id between two points,
each curve's driving speed with the map's fallbacks, projecting a coordinate onto one curve,
and "which point / curve / area is the vehicle on".
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from kctool.maps import (
    AdvancedArea, Curve, MapFileError, Point, RouteError, RouteGraph, SiteMap, geometry_of, load_map,
)
from kctool.maps.geometry import points_in_polygon
from kctool.resources import resource_path

#: Speed when neither the curve nor the map header gives one (m/s).
FALLBACK_SPEED = 0.5
#: How close (m) the vehicle must be to count as standing on a point or a curve.
ON_POINT_TOLERANCE = 0.05
ON_CURVE_TOLERANCE = 0.10


def default_map_path() -> Path:
    return resource_path("maps", "demo-warehouse.xmap")


@dataclass(frozen=True)
class Located:
    """Where a pose is on the map: a point id (0: none), a curve index (-1: none) and the
    arc length along that curve."""

    point_id: int = 0
    curve_index: int = -1
    s: float = 0.0


class SiteView:
    """A loaded map plus the queries the vehicle model asks of it."""

    def __init__(self, site: SiteMap) -> None:
        self.site = site
        self.geometry = geometry_of(site)
        self.graph = RouteGraph(site)

    @classmethod
    def load(cls, path: str | Path | None = None) -> SiteView:
        """Load `path` (default: the bundled demo warehouse). Raises MapFileError."""
        return cls(load_map(path or default_map_path()))

    @property
    def name(self) -> str:
        return self.site.header.name or (Path(self.site.path).stem if self.site.path else "")

    # -- points ------------------------------------------------------------------------------
    def point(self, point_id: int) -> Point | None:
        return self.site.points_by_id.get(point_id)

    def has_point(self, point_id: int) -> bool:
        return point_id in self.site.points_by_id

    @cached_property
    def points_by_tag(self) -> dict[int, Point]:
        """QR tag number → point, for maps that carry `qr_id`s."""
        return {p.qr_id: p for p in self.site.points if p.qr_id}

    @cached_property
    def charge_point_ids(self) -> frozenset[int]:
        return frozenset(p.id for p in self.site.points if p.class_name == "ChargePoint")

    def start_points(self, n: int) -> list[Point]:
        """`n` different points to start vehicles on: charge and home points first, then the
        rest, spread over the map's point list."""
        pts = list(self.site.points)
        if not pts:
            return []
        preferred = [p for p in pts if p.class_name in ("LandMark",)] or pts
        step = max(1, len(preferred) // max(n, 1))
        chosen = preferred[::step][:n]
        while len(chosen) < n:  # more vehicles than points: reuse
            chosen.append(pts[len(chosen) % len(pts)])
        return chosen

    # -- curves ------------------------------------------------------------------------------
    def curve_speed(self, curve: Curve) -> float:
        """The curve's line velocity, else the map default, else FALLBACK_SPEED (m/s)."""
        for v in (curve.line_velocity, self.site.header.map_line_speed):
            if v and v > 0 and math.isfinite(v):
                return float(v)
        return FALLBACK_SPEED

    def default_speed(self) -> float:
        v = self.site.header.map_line_speed
        return float(v) if v and v > 0 else FALLBACK_SPEED

    def curve_index(self, curve: Curve) -> int:
        return self.geometry.index_of(curve)

    def curves_between(self, start_id: int, end_id: int) -> list[int]:
        """Indices of drivable curves from `start_id` to `end_id`."""
        return [ci for nxt, _, ci in self.graph.adjacency.get(start_id, ()) if nxt == end_id]

    def curve_by_id_between(self, curve_id: int, start_id: int, end_id: int) -> int | None:
        """The index of a curve with this id (any secondary id) from start to end, if any."""
        for ci in self.curves_between(start_id, end_id):
            if self.site.curves[ci].id == curve_id:
                return ci
        return None

    def route(self, from_id: int, to_id: int,
              forbidden: set[tuple[int, int]] | None = None) -> list[int]:
        """Curve indices of the shortest route; `forbidden` (start id, end id) pairs are not
        used. Raises RouteError."""
        graph = self.graph
        if forbidden:
            graph = copy.copy(self.graph)
            graph.adjacency = {a: [e for e in edges if (a, e[0]) not in forbidden]
                               for a, edges in self.graph.adjacency.items()}
        r = graph.route(from_id, to_id)
        return [s.curve_index for s in r.steps]

    def project(self, curve_index: int, x: float, y: float) -> float:
        """Arc length along the curve of the sample nearest to (x, y)."""
        shape = self.geometry.shape(curve_index)
        n = max(2, min(2000, int(shape.length / 0.01) + 1))
        s = np.linspace(0.0, shape.length, n)
        xy = shape.points_at(s)
        d2 = (xy[:, 0] - x) ** 2 + (xy[:, 1] - y) ** 2
        return float(s[int(np.argmin(d2))])

    # -- where is a pose ---------------------------------------------------------------------
    def locate(self, x: float, y: float) -> Located:
        near = self.geometry.nearest_point(x, y)
        if near is not None and near[1] <= ON_POINT_TOLERANCE:
            return Located(point_id=near[0].id)
        hit = self.geometry.nearest_curve(x, y)
        if hit is not None and hit[1] <= ON_CURVE_TOLERANCE:
            return Located(curve_index=self.curve_index(hit[0]), s=hit[2])
        return Located()

    def nearest_point(self, x: float, y: float) -> Point | None:
        near = self.geometry.nearest_point(x, y)
        return near[0] if near else None

    def advanced_areas_at(self, x: float, y: float) -> list[int]:
        out = []
        for area in self.site.areas:
            if isinstance(area, AdvancedArea) and len(area.vertices) >= 3:
                poly = np.asarray(area.vertices, dtype=float)
                if bool(points_in_polygon(np.array([x]), np.array([y]), poly)[0]):
                    out.append(area.id)
        return out


__all__ = ["FALLBACK_SPEED", "Located", "MapFileError", "RouteError", "SiteView", "default_map_path"]
