"""Curve shapes, lengths, sampling and picking for a map, in metres and radians.

A curve runs between the *points'* coordinates (the copy embedded in the curve is only a
fallback when the point is missing). Shapes:

* ``straight_line`` (and any unknown type): the chord; control points are ignored.
* ``bezier_curve``: the cubic through start, control1, control2, end.
* ``convex`` / ``concave_arc``: a circular arc whose central angle is ``|radian|``. The bulge
  side is taken from the control points when they lie off the chord; otherwise ``convex``
  bulges to the left of the start→end direction and ``concave_arc`` to the right (a negative
  radian flips the side). The spec does not say; see docs/maps.md.

`MapGeometry` does the whole map at once with numpy (60k curves in tens of ms) and is cached
per map by `geometry_of`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from kctool.maps.model import Curve, Point, Pose, SiteMap, Vec2

LINE, BEZIER, ARC = 0, 1, 2

# 16-point Gauss-Legendre on [0, 1], applied on 4 sub-intervals: exact enough (≪1 µm) for the
# cubic Bézier speeds seen on maps, and cheap when vectorised over every curve.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_SUB = 4
_GL_T = ((np.arange(_SUB)[:, None] + (_GL_X[None, :] + 1) / 2) / _SUB).ravel()
_GL_WT = np.tile(_GL_W / 2 / _SUB, _SUB)

#: Body heading minus travel heading for each driving posture (leftward = crabbing to the
#: vehicle's left, so its nose points 90° right of the way it moves).
POSTURE_OFFSET = {
    "forward": 0.0,
    "backward": math.pi,
    "leftward": -math.pi / 2,
    "rightward": math.pi / 2,
}


class Bounds(NamedTuple):
    min_x: float
    min_y: float
    max_x: float
    max_y: float

    @property
    def width(self) -> float:
        return self.max_x - self.min_x

    @property
    def height(self) -> float:
        return self.max_y - self.min_y


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _bezier_xy(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    """p: (4, 2) control polygon; t: (n,) → (n, 2)."""
    u = 1.0 - t
    return (
        (u**3)[:, None] * p[0]
        + (3 * u * u * t)[:, None] * p[1]
        + (3 * u * t * t)[:, None] * p[2]
        + (t**3)[:, None] * p[3]
    )


def _bezier_dxy(p: np.ndarray, t: np.ndarray) -> np.ndarray:
    u = 1.0 - t
    return (
        (3 * u * u)[:, None] * (p[1] - p[0])
        + (6 * u * t)[:, None] * (p[2] - p[1])
        + (3 * t * t)[:, None] * (p[3] - p[2])
    )


@dataclass(frozen=True, slots=True)
class Shape:
    """The drawn and driven shape of one curve, parametrised by arc length `s` (metres)."""

    kind: int
    start: Vec2
    end: Vec2
    length: float
    #: Bézier: (4, 2) control polygon. Arc: centre, radius, start angle, signed sweep (rad).
    control: tuple[Vec2, ...] = ()
    center: Vec2 | None = None
    radius: float = 0.0
    start_angle: float = 0.0
    sweep: float = 0.0
    # Bézier arc-length table: s at uniform t, for s → t inversion.
    _s_table: np.ndarray | None = field(default=None, repr=False, compare=False)

    def _t_of(self, s: np.ndarray) -> np.ndarray:
        if self.kind != BEZIER or self._s_table is None or self.length <= 0:
            return s / self.length if self.length > 0 else np.zeros_like(s)
        grid = np.linspace(0.0, 1.0, self._s_table.size)
        return np.interp(s, self._s_table, grid)

    def points_at(self, s: np.ndarray) -> np.ndarray:
        """(n, 3) array of x, y, travel heading at arc lengths `s` (clipped to the curve)."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length)
        out = np.empty((s.size, 3))
        if self.kind == ARC and self.center is not None:
            frac = s / self.length if self.length > 0 else np.zeros_like(s)
            ang = self.start_angle + self.sweep * frac
            out[:, 0] = self.center[0] + self.radius * np.cos(ang)
            out[:, 1] = self.center[1] + self.radius * np.sin(ang)
            out[:, 2] = ang + math.copysign(math.pi / 2, self.sweep)
        elif self.kind == BEZIER:
            p = np.asarray(self.control, dtype=float)
            t = self._t_of(s)
            out[:, :2] = _bezier_xy(p, t)
            d = _bezier_dxy(p, t)
            out[:, 2] = np.arctan2(d[:, 1], d[:, 0])
        else:
            frac = s / self.length if self.length > 0 else np.zeros_like(s)
            out[:, 0] = self.start[0] + (self.end[0] - self.start[0]) * frac
            out[:, 1] = self.start[1] + (self.end[1] - self.start[1]) * frac
            out[:, 2] = math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])
        out[:, 2] = (out[:, 2] + math.pi) % (2 * math.pi) - math.pi
        return out

    def point_at(self, s: float) -> Pose:
        """Position and travel heading `s` metres from the start (clipped to [0, length])."""
        x, y, h = self.points_at(np.array([s]))[0]
        return Pose(float(x), float(y), float(h))

    def polyline(self, step: float = 0.05) -> np.ndarray:
        """(n, 2) points at most `step` metres apart along the curve, both ends included."""
        n = max(1, math.ceil(self.length / step)) if step > 0 else 1
        return self.points_at(np.linspace(0.0, self.length, n + 1))[:, :2]


def body_heading(curve: Curve, travel_heading: float) -> float:
    """Where the vehicle's nose points on `curve` when travelling at `travel_heading`:
    the posture offset, or the fixed angle when ``is_navi_fix_angle`` is 1 (map angle) or 2
    (angle to the path)."""
    if curve.is_navi_fix_angle == 1:
        return _wrap(curve.nav_fix_angle)
    if curve.is_navi_fix_angle == 2:
        return _wrap(travel_heading + curve.nav_fix_angle)
    return _wrap(travel_heading + POSTURE_OFFSET.get(curve.direction.lower(), 0.0))


class CurvePaths(NamedTuple):
    """Every curve sampled, concatenated for batched drawing (pyqtgraph ``connect=``).

    `x`, `y`: all samples; `connect[i]` is False where sample i ends a curve; curve k owns
    samples ``offsets[k]:offsets[k + 1]``; `curve_index[i]` is the curve of sample i.
    """

    x: np.ndarray
    y: np.ndarray
    connect: np.ndarray
    offsets: np.ndarray
    curve_index: np.ndarray

    def with_nan_breaks(self) -> tuple[np.ndarray, np.ndarray]:
        """x, y with a NaN after each curve, for APIs that break lines at NaN."""
        ends = self.offsets[1:]
        return np.insert(self.x, ends, np.nan), np.insert(self.y, ends, np.nan)


class MapGeometry:
    """Shapes and spatial queries for one map. Build with `geometry_of(site)` (cached)."""

    def __init__(self, site: SiteMap) -> None:
        # the map's element tuples, not the map: the map caches its geometry, and a back reference
        # would make every map a reference cycle that only a full garbage collection frees (a
        # replaced 50k map, ~700k objects, would wait for one); this way reference counting does
        self.points, self.curves, self.areas = site.points, site.curves, site.areas
        pts = site.points
        self.point_xy = np.array([(p.x, p.y) for p in pts], dtype=float).reshape(-1, 2)
        by_id = site.points_by_id
        k = len(site.curves)
        kind = np.zeros(k, dtype=np.int8)
        ctrl = np.full((k, 4, 2), np.nan)
        radian = np.zeros(k)
        ctype = np.zeros(k, dtype=np.int8)  # 1 convex, -1 concave
        for i, c in enumerate(site.curves):
            a = by_id.get(c.start.point_id)
            b = by_id.get(c.end.point_id)
            ctrl[i, 0] = (a.x, a.y) if a else (_nan(c.start.x), _nan(c.start.y))
            ctrl[i, 3] = (b.x, b.y) if b else (_nan(c.end.x), _nan(c.end.y))
            t = c.curve_type.lower()
            if t == "bezier_curve" and c.control1 is not None and c.control2 is not None:
                kind[i] = BEZIER
                ctrl[i, 1] = c.control1
                ctrl[i, 2] = c.control2
            elif t in ("convex", "concave_arc") and c.radian != 0.0:
                kind[i] = ARC
                radian[i] = c.radian
                ctype[i] = 1 if t == "convex" else -1
                if c.control1 is not None and c.control2 is not None:
                    ctrl[i, 1] = c.control1
                    ctrl[i, 2] = c.control2
        self.kind = kind
        self.control = ctrl
        self._arc_setup(radian, ctype)
        self.lengths = self._lengths()
        self._shapes: dict[int, Shape] = {}
        self._paths: dict[float, CurvePaths] = {}

    # -- construction ---------------------------------------------------------------------
    def _arc_setup(self, radian: np.ndarray, ctype: np.ndarray) -> None:
        k = len(self.kind)
        self.center = np.full((k, 2), np.nan)
        self.radius = np.zeros(k)
        self.start_angle = np.zeros(k)
        self.sweep = np.zeros(k)
        idx = np.nonzero(self.kind == ARC)[0]
        if idx.size == 0:
            return
        a = self.control[idx, 0]
        b = self.control[idx, 3]
        chord = b - a
        c = np.hypot(chord[:, 0], chord[:, 1])
        theta = np.minimum(np.abs(radian[idx]), 2 * math.pi - 1e-9)
        ok = (c > 1e-9) & (theta > 1e-9)
        with np.errstate(invalid="ignore", divide="ignore"):
            u = chord / c[:, None]
            left = np.stack([-u[:, 1], u[:, 0]], axis=1)
            # Side: +1 bulges left of start→end. Control points off the chord decide; else type.
            cp = self.control[idx, 1:3] - a[:, None, :]
            cross = (u[:, None, 0] * cp[..., 1] - u[:, None, 1] * cp[..., 0]).mean(axis=1)
            side = np.where(
                np.isfinite(cross) & (np.abs(cross) > 1e-6 * np.maximum(c, 1.0)),
                np.sign(cross),
                ctype[idx].astype(float),
            )
            side = side * np.where(radian[idx] < 0, -1.0, 1.0)
            r = c / (2 * np.sin(theta / 2))
            mid = (a + b) / 2
            center = mid - (side * r * np.cos(theta / 2))[:, None] * left
            rel = a - center
        good = idx[ok]
        self.kind[idx[~ok]] = LINE
        self.center[good] = center[ok]
        self.radius[good] = r[ok]
        self.start_angle[good] = np.arctan2(rel[ok, 1], rel[ok, 0])
        self.sweep[good] = -side[ok] * theta[ok]  # bulging left means turning clockwise

    def _lengths(self) -> np.ndarray:
        p = self.control
        d = p[:, 3] - p[:, 0]
        out = np.hypot(d[:, 0], d[:, 1])
        arc = self.kind == ARC
        out[arc] = self.radius[arc] * np.abs(self.sweep[arc])
        bez = np.nonzero(self.kind == BEZIER)[0]
        for chunk in np.array_split(bez, max(1, bez.size // 20000)):
            if chunk.size:
                out[chunk] = _bezier_lengths(p[chunk])
        return out

    # -- per curve ------------------------------------------------------------------------
    def index_of(self, curve: Curve) -> int:
        """Position of `curve` (the same object, or an equal one) in ``site.curves``."""
        for i, c in enumerate(self.curves):
            if c is curve:
                return i
        return self.curves.index(curve)

    def shape(self, curve: Curve | int) -> Shape:
        i = curve if isinstance(curve, int) else self.index_of(curve)
        shape = self._shapes.get(i)
        if shape is None:
            shape = self._make_shape(i)
            self._shapes[i] = shape
        return shape

    def _make_shape(self, i: int) -> Shape:
        p = self.control[i]
        start, end = Vec2(*map(float, p[0])), Vec2(*map(float, p[3]))
        kind = int(self.kind[i])
        length = float(self.lengths[i])
        if kind == BEZIER:
            t = np.linspace(0.0, 1.0, 257)
            xy = _bezier_xy(p, t)
            seg = np.hypot(*np.diff(xy, axis=0).T)
            table = np.concatenate([[0.0], np.cumsum(seg)])
            table *= length / table[-1] if table[-1] > 0 else 1.0
            return Shape(BEZIER, start, end, length,
                         control=tuple(Vec2(*map(float, q)) for q in p), _s_table=table)
        if kind == ARC:
            return Shape(ARC, start, end, length, center=Vec2(*map(float, self.center[i])),
                         radius=float(self.radius[i]), start_angle=float(self.start_angle[i]),
                         sweep=float(self.sweep[i]))
        return Shape(LINE, start, end, length)

    # -- whole map ------------------------------------------------------------------------
    def paths(self, step: float = 0.1, max_segments: int = 256) -> CurvePaths:
        """All curves sampled at most `step` metres apart (Bézier/arc evenly in parameter),
        cached per step."""
        cached = self._paths.get(step)
        if cached is not None:
            return cached
        out = self.sample(None, step, max_segments)
        self._paths[step] = out
        return out

    def sample(self, curves: np.ndarray | None, step: float = 0.1, max_segments: int = 256) -> CurvePaths:
        """The curves with indices `curves` (all if None) sampled as `paths` does, not cached:
        the canvas tessellates one tile of curves at a time. `curve_index` holds the indices
        into the whole map's curves."""
        sel = np.arange(len(self.kind)) if curves is None else np.asarray(curves, dtype=np.int64)
        k = len(sel)
        nseg = np.ones(k, dtype=np.int64)
        curved = self.kind[sel] != LINE
        with np.errstate(invalid="ignore"):
            want = np.ceil(np.nan_to_num(self.lengths[sel][curved]) / step)
        nseg[curved] = np.clip(want, 1, max_segments).astype(np.int64)
        npts = nseg + 1
        offsets = np.zeros(k + 1, dtype=np.int64)
        np.cumsum(npts, out=offsets[1:])
        total = int(offsets[-1])
        local = np.repeat(np.arange(k), npts)
        t = (np.arange(total) - offsets[:-1][local]) / nseg[local]
        cidx = sel[local]
        kind = self.kind[cidx]
        xy = np.empty((total, 2))
        p = self.control
        m = kind == LINE
        ci, tt = cidx[m], t[m][:, None]
        xy[m] = p[ci, 0] + (p[ci, 3] - p[ci, 0]) * tt
        m = kind == BEZIER
        ci, tt = cidx[m], t[m][:, None]
        u = 1.0 - tt
        xy[m] = (u**3 * p[ci, 0] + 3 * u * u * tt * p[ci, 1]
                 + 3 * u * tt * tt * p[ci, 2] + tt**3 * p[ci, 3])
        m = kind == ARC
        ci = cidx[m]
        ang = self.start_angle[ci] + self.sweep[ci] * t[m]
        xy[m, 0] = self.center[ci, 0] + self.radius[ci] * np.cos(ang)
        xy[m, 1] = self.center[ci, 1] + self.radius[ci] * np.sin(ang)
        connect = np.ones(total, dtype=bool)
        connect[offsets[1:] - 1] = False
        return CurvePaths(xy[:, 0].copy(), xy[:, 1].copy(), connect, offsets, cidx)

    def nearest_point(self, x: float, y: float) -> tuple[Point, float] | None:
        """The closest point to (x, y) and its distance in metres; None on an empty map."""
        if not len(self.point_xy):
            return None
        with np.errstate(over="ignore"):  # a position far beyond the map (a float near 1e308): inf
            d2 = (self.point_xy[:, 0] - x) ** 2 + (self.point_xy[:, 1] - y) ** 2
        i = int(np.argmin(d2))
        return self.points[i], math.sqrt(float(d2[i]))

    def nearest_curve(
        self, x: float, y: float, step: float = 0.05
    ) -> tuple[Curve, float, float] | None:
        """The closest curve to (x, y): (curve, distance, s along the curve), s ± `step`.
        Of two coincident curves (a road's two directions) the first in the file wins."""
        if not len(self.kind):
            return None
        px = self.paths(step)
        x0, y0, x1, y1 = px.x[:-1], px.y[:-1], px.x[1:], px.y[1:]
        dx, dy = x1 - x0, y1 - y0
        seg2 = dx * dx + dy * dy
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # far beyond the map: inf
            f = np.clip(((x - x0) * dx + (y - y0) * dy) / seg2, 0.0, 1.0)
            f = np.where(seg2 > 0, f, 0.0)
            d2 = (x0 + f * dx - x) ** 2 + (y0 + f * dy - y) ** 2
        d2[~px.connect[:-1]] = np.inf  # the jump from one curve's end to the next's start
        d2[np.isnan(d2)] = np.inf  # curves whose endpoints are missing from the map
        if not np.isfinite(d2).any():
            return None
        j = int(np.argmin(d2))
        k = int(px.curve_index[j])
        start = int(px.offsets[k])
        seglen = np.sqrt(seg2[start:j]) if j > start else np.zeros(0)
        s_poly = float(seglen.sum() + math.sqrt(seg2[j]) * f[j]) if seg2.size else 0.0
        poly_len = float(np.sqrt(seg2[start:int(px.offsets[k + 1]) - 1]).sum())
        s = s_poly * (float(self.lengths[k]) / poly_len) if poly_len > 0 else 0.0
        return self.curves[k], math.sqrt(float(d2[j])), s

    def bounds(self, step: float = 0.1) -> Bounds | None:
        """Extent of points, sampled curves and area vertices (not the header's min/max_pos,
        whose max is often a placeholder). None for an empty map."""
        xs = [self.point_xy[:, 0]]
        ys = [self.point_xy[:, 1]]
        if len(self.kind):
            px = self.paths(step)
            xs.append(px.x)
            ys.append(px.y)
        for area in self.areas:
            if area.vertices:
                v = np.asarray(area.vertices, dtype=float)
                xs.append(v[:, 0])
                ys.append(v[:, 1])
        x = np.concatenate(xs)
        y = np.concatenate(ys)
        if not np.isfinite(x).any():
            return None
        return Bounds(float(np.nanmin(x)), float(np.nanmin(y)),
                      float(np.nanmax(x)), float(np.nanmax(y)))

    def curves_touching(self, polygon: tuple[Vec2, ...], step: float = 0.05) -> np.ndarray:
        """Bool per curve: does it enter or cross `polygon` (3+ vertices)?"""
        k = len(self.kind)
        if len(polygon) < 3 or k == 0:
            return np.zeros(k, dtype=bool)
        px = self.paths(step)
        poly = np.asarray(polygon, dtype=float)
        hit_pt = points_in_polygon(px.x, px.y, poly)
        hits = np.zeros(k, dtype=bool)
        np.logical_or.at(hits, px.curve_index, hit_pt)
        # A segment can cross a thin corner with both ends outside: test edges too.
        a = np.stack([px.x[:-1], px.y[:-1]], axis=1)[px.connect[:-1]]
        b = np.stack([px.x[1:], px.y[1:]], axis=1)[px.connect[:-1]]
        seg_curve = px.curve_index[:-1][px.connect[:-1]]
        crossing = np.zeros(len(a), dtype=bool)
        for e0, e1 in zip(poly, np.roll(poly, -1, axis=0)):
            crossing |= _segments_cross(a, b, e0, e1)
        np.logical_or.at(hits, seg_curve, crossing)
        return hits


def _nan(v: float | None) -> float:
    return math.nan if v is None else v


def _bezier_lengths(p: np.ndarray) -> np.ndarray:
    """Arc lengths of cubic Béziers, p: (k, 4, 2) → (k,)."""
    t = _GL_T[None, :, None]
    u = 1.0 - t
    d = (3 * u * u * (p[:, 1] - p[:, 0])[:, None, :]
         + 6 * u * t * (p[:, 2] - p[:, 1])[:, None, :]
         + 3 * t * t * (p[:, 3] - p[:, 2])[:, None, :])
    speed = np.hypot(d[..., 0], d[..., 1])
    return speed @ _GL_WT


def points_in_polygon(x: np.ndarray, y: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd rule; points exactly on an edge may fall either way."""
    inside = np.zeros(x.shape, dtype=bool)
    xj, yj = poly[-1]
    for xi, yi in poly:
        cond = (yi > y) != (yj > y)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            xc = (xj - xi) * (y - yi) / (yj - yi) + xi
        inside ^= cond & (x < xc)
        xj, yj = xi, yi
    return inside


def _segments_cross(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    def orient(p, q, r):  # noqa: ANN001, ANN202
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (
            q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])

    o1 = orient(a, b, c)
    o2 = orient(a, b, d)
    o3 = orient(c, d, a)
    o4 = orient(c, d, b)
    return (o1 * o2 < 0) & (o3 * o4 < 0)


def geometry_of(site: SiteMap) -> MapGeometry:
    """The (cached) MapGeometry of `site`; the map is immutable, so the cache never goes stale."""
    cache = site.__dict__
    geo = cache.get("_kctool_geometry")
    if geo is None:
        geo = MapGeometry(site)
        cache["_kctool_geometry"] = geo  # as functools.cached_property does on frozen classes
    return geo


def shape_of(site: SiteMap, curve: Curve) -> Shape:
    return geometry_of(site).shape(curve)


def curve_length(site: SiteMap, curve: Curve) -> float:
    return shape_of(site, curve).length


def curve_paths(site: SiteMap, step: float = 0.1) -> CurvePaths:
    return geometry_of(site).paths(step)


def nearest_point(site: SiteMap, x: float, y: float) -> tuple[Point, float] | None:
    return geometry_of(site).nearest_point(x, y)


def nearest_curve(site: SiteMap, x: float, y: float) -> tuple[Curve, float, float] | None:
    return geometry_of(site).nearest_curve(x, y)


def bounds(site: SiteMap) -> Bounds | None:
    return geometry_of(site).bounds()
