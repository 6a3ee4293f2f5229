"""Checks a map for the mistakes that make vehicles stop or wander in the field.

Errors are things the controller or the router cannot work with (duplicate ids, curves to
missing points, zero-length curves, areas with fewer than 3 vertices, negative speeds);
warnings are suspicious but drivable (stale embedded endpoint copies, points no route reaches
or leaves, unknown curve types or postures, arcs drawn straight, repeated QR ids).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from kctool.maps.geometry import geometry_of
from kctool.maps.model import CURVE_TYPES, DIRECTIONS, SiteMap
from kctool.maps.routing import RouteGraph

Severity = Literal["error", "warning"]

#: Embedded endpoint copies further than this (metres) from their point are reported.
COORD_TOLERANCE = 1e-4
#: Issues listed per code; the rest are counted in one closing line ("and 999,990 more of this
#: kind"), so a map with a million bad points gives a readable report in bounded memory.
MAX_PER_KIND = 20


@dataclass(frozen=True, slots=True)
class Issue:
    severity: Severity
    code: str
    message: str
    line: int | None = None
    element: str | None = None
    #: the closing "and N more of this kind" line of a capped code
    summary: bool = False

    def format(self, path: str | None = None) -> str:
        where = f"{path or '<map>'}:{self.line}: " if self.line else f"{path or '<map>'}: "
        return f"{where}{self.severity}: {self.message} [{self.code}]"


@dataclass(frozen=True, slots=True)
class ValidationReport:
    """`issues`: at most `MAX_PER_KIND` of each code, each capped code closed by one line saying
    how many more there are; `suppressed`: code → how many were left out (`count` adds them)."""

    path: str | None
    issues: tuple[Issue, ...]
    suppressed: dict[str, int] = field(default_factory=dict, compare=False)

    def count(self, code: str) -> int:
        """How many issues of `code` the map has, listed or not."""
        listed = sum(1 for i in self.issues if i.code == code and not i.summary)
        return listed + self.suppressed.get(code, 0)

    @property
    def errors(self) -> tuple[Issue, ...]:
        return tuple(i for i in self.issues if i.severity == "error")

    @property
    def warnings(self) -> tuple[Issue, ...]:
        return tuple(i for i in self.issues if i.severity == "warning")

    @property
    def ok(self) -> bool:
        return not self.errors

    def codes(self) -> set[str]:
        return {i.code for i in self.issues}

    def lines(self) -> list[str]:
        return [i.format(self.path) for i in self.issues]


def validate(site: SiteMap, *, max_per_kind: int | None = MAX_PER_KIND) -> ValidationReport:
    """Check `site`; `max_per_kind` None lists every issue."""
    issues: list[Issue] = []
    counts: dict[str, int] = {}
    severity: dict[str, Severity] = {}

    def add(sev: Severity, code: str, msg: str, obj: object = None, element: str | None = None
            ) -> None:
        n = counts[code] = counts.get(code, 0) + 1
        if max_per_kind is not None and n > max_per_kind:
            severity[code] = "error" if "error" in (sev, severity.get(code)) else sev
            return  # counted, not built: a 1e6-point map must not make 1e6 Issue objects
        issues.append(Issue(sev, code, msg, getattr(obj, "line", None), element))

    _duplicates(site, add)
    _curves(site, add)
    _areas(site, add)
    _speeds(site, add)
    _reachability(site, add)
    _qr_ids(site, add)
    issues.sort(key=lambda i: (i.line is None, i.line or 0))
    suppressed = {code: n - max_per_kind for code, n in counts.items()
                  if max_per_kind is not None and n > max_per_kind}
    for code, more in suppressed.items():
        issues.append(Issue(severity[code], code, f"… and {more:,} more of this kind", None, None, summary=True))
    return ValidationReport(site.path, tuple(issues), suppressed)


def _duplicates(site: SiteMap, add) -> None:  # noqa: ANN001
    def check(objs, key, what, name):  # noqa: ANN001, ANN202
        first: dict = {}
        for obj in objs:
            k = key(obj)
            if k in first:
                seen = first[k]
                at = f" (first at line {seen.line})" if seen.line else ""
                add("error", "duplicate-id", f"duplicate {what} {name(obj)}{at}", obj)
            else:
                first[k] = obj

    check(site.points, lambda p: p.id, "point id", lambda p: p.id)
    check(site.curves, lambda c: c.key, "curve", _curve_name)
    check(site.templates, lambda t: t.id, "path_template id", lambda t: t.id)
    check(site.areas, lambda a: (a.tag, a.id), "area", lambda a: f"{a.tag} id={a.id}")


def _curve_name(c) -> str:  # noqa: ANN001
    sec = f" secondary_id={c.secondary_id}" if c.secondary_id else ""
    return f"id={c.id}{sec}"


def _curves(site: SiteMap, add) -> None:  # noqa: ANN001
    pts = site.points_by_id
    lengths = geometry_of(site).lengths
    template_ids = {t.id for t in site.templates}
    for i, c in enumerate(site.curves):
        name = f"curve {_curve_name(c)}"
        missing = False
        for label, end in (("start", c.start), ("end", c.end)):
            p = pts.get(end.point_id)
            if p is None:
                add("error", "missing-point",
                    f"{name}: {label} point {end.point_id} is not on the map", c)
                missing = True
            elif end.x is not None and end.y is not None:
                off = math.hypot(end.x - p.x, end.y - p.y)
                if off > COORD_TOLERANCE:
                    add("warning", "stale-endpoint",
                        f"{name}: embedded {label} ({end.x:g}, {end.y:g}) is {off:.4g} m from "
                        f"point {p.id} ({p.x:g}, {p.y:g})", c)
        if c.start.point_id == c.end.point_id:
            add("error", "zero-length", f"{name} starts and ends at point {c.start.point_id}", c)
        elif not missing and not lengths[i] > 1e-6:
            add("error", "zero-length", f"{name} has zero length", c)
        ctype = c.curve_type.lower()
        if ctype not in CURVE_TYPES:
            add("warning", "unknown-curve-type",
                f"{name}: curve_type {c.curve_type!r} is unknown, drawn straight", c)
        elif ctype in ("convex", "concave_arc") and not 0 < abs(c.radian) < 2 * math.pi:
            add("warning", "bad-radian",
                f"{name}: arc radian {c.radian:g} is outside (0, 2π), drawn straight", c)
        elif ctype == "bezier_curve" and (c.control1 is None or c.control2 is None):
            add("warning", "missing-control",
                f"{name}: bezier_curve without both control points, drawn straight", c)
        if c.direction.lower() not in DIRECTIONS:
            add("warning", "unknown-direction",
                f"{name}: Direction {c.direction!r} is not one of {', '.join(DIRECTIONS)}", c)
        if template_ids and c.path_template_id is not None \
                and c.path_template_id not in template_ids:
            add("warning", "missing-template",
                f"{name}: path_template_id {c.path_template_id} does not exist", c)
    for p in site.points:
        if template_ids and p.path_template_id is not None \
                and p.path_template_id not in template_ids:
            add("warning", "missing-template",
                f"point {p.id}: path_template_id {p.path_template_id} does not exist", p)


def _areas(site: SiteMap, add) -> None:  # noqa: ANN001
    for a in site.areas:
        if len(a.vertices) < 3:
            add("error", "degenerate-area",
                f"{a.tag} id={a.id} has {len(a.vertices)} vertices; an area needs at least 3", a)


def _speeds(site: SiteMap, add) -> None:  # noqa: ANN001
    h = site.header
    for f in ("map_line_speed", "map_angle_speed", "map_adjust_line_speed",
              "map_adjust_angle_speed"):
        if getattr(h, f) < 0:
            add("error", "negative-speed", f"header {f} is {getattr(h, f):g}", h)
    for c in site.curves:
        for f in ("line_velocity", "angle_velocity"):
            if getattr(c, f) < 0:
                add("error", "negative-speed",
                    f"curve {_curve_name(c)}: {f} is {getattr(c, f):g}", c)
        _prop_speeds(c.properties, f"curve {_curve_name(c)}", c, add)
    for p in site.points:
        if p.spin_vel < 0:
            add("error", "negative-speed", f"point {p.id}: spin_vel is {p.spin_vel:g}", p)
        rv = p.attrs.get_ci("rotate_vel")
        if rv and _negative(rv):
            add("error", "negative-speed", f"point {p.id}: rotate_vel is {rv}", p)
        _prop_speeds(p.properties, f"point {p.id}", p, add)
    for t in site.templates:
        _prop_speeds(t.properties, f"path_template id={t.id}", t, add)


def _negative(text: str) -> bool:
    try:
        return float(text) < 0
    except ValueError:
        return False


def _prop_speeds(props, name: str, obj, add) -> None:  # noqa: ANN001
    for prop in props:
        if prop.name.startswith("vel_") and _negative(prop.value):
            add("error", "negative-speed", f"{name}: property {prop.name} is {prop.value}", obj)


def _reachability(site: SiteMap, add) -> None:  # noqa: ANN001
    if len(site.points) < 2:
        return
    graph = RouteGraph(site)
    comps = graph.components()
    main = comps[0] if comps else set()
    incoming: set[int] = set()
    for edges in graph.adjacency.values():
        incoming.update(b for b, _, _ in edges)
    for p in site.points:
        if p.id in main or p.id not in graph.adjacency:
            continue
        out = bool(graph.adjacency[p.id])
        into = p.id in incoming
        if not out and not into:
            msg = f"point {p.id} is on no usable curve; no route reaches it"
        elif not into:
            msg = f"no route reaches point {p.id} (no usable curve ends there)"
        elif not out:
            msg = f"point {p.id} is a dead end: no usable curve leaves it"
        else:
            msg = f"point {p.id} is cut off from the main network ({len(main)} points)"
        add("warning", "unreachable", msg, p)


def _qr_ids(site: SiteMap, add) -> None:  # noqa: ANN001
    seen: dict[int, int] = {}
    for p in site.points:
        if p.qr_id:
            if p.qr_id in seen:
                add("warning", "duplicate-qr",
                    f"point {p.id}: qr_id {p.qr_id} is also on point {seen[p.qr_id]}", p)
            else:
                seen[p.qr_id] = p.id
