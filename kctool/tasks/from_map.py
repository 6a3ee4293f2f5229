"""QR segments from a chain of points picked on a QR site map.

One segment per hop between consecutive points (a hop is the map's curve from one point to
the next; points that are not neighbours are joined by the shortest route, one segment per
curve on it).

Frames and units (docs/tasks.md, "Building from the map"):

* **dx, dy** (mm) are the end point minus the start point, expressed in the *segment-start
  frame*: the vehicle's heading at the start of the hop. x points forward along that heading,
  y to its left (counter-clockwise, as the map frame). So the world delta is rotated by
  −heading. The heading at the start of a hop is the heading the previous hop ended with; for
  the first hop it is `start_heading` (radians, map frame) or, when not given, the heading the
  vehicle will have on the first curve (so a first straight hop reads dx = length, dy = 0).
* **heading** (0.1°, 0..3599): the vehicle's body heading at the end of the hop — the travel
  direction at the curve's end corrected for the curve's driving posture (backward: +180°)
  or its fixed angle. For 0xF1/0xF5/0xF6 it is the absolute map heading (the spec gives no
  frame); for 0xF7 it is relative to the segment-start frame, as §6.6 says "任务段起点二维码坐标系".
* **speed** (cm/s): the curve's line_velocity; if 0, the map default (the curve's path template
  ``vel_line_empty``, the header's ``map_line_speed``, the default line template's
  ``vel_line_empty``, in that order), else `default_speed` (m/s); else a TaskError.
* **end_tag_id** is the end point's ``qr_id``; **segment_id** the curve id.

The result is a list of plain dicts, editable like any stored segment.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from kctool.maps import RouteError, RouteGraph, SiteMap, body_heading, geometry_of
from kctool.maps.model import Curve, PathTemplate
from kctool.tasks.errors import TaskError
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, text_of
from kctool.tasks.kinds import TaskKind, default_record, resolve_kind, spec_of


def segments_from_map(site: SiteMap, point_ids: Sequence[int], kind: TaskKind | int | str, *,
                      start_heading: float | None = None, default_speed: float | None = None,
                      graph: RouteGraph | None = None) -> list[dict[str, Any]]:
    """Segments driving through `point_ids` in order (at least two points)."""
    kind = resolve_kind(kind)
    if kind is TaskKind.MAGNETIC:
        raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
            "kctool.tasks", "{kind} magnetic tasks are made of strip segments and tags, not QR hops; build them in "
            "the magnetic editor"), kind=kind.hex))
    if len(point_ids) < 2:
        raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "pick at least two points (a start and an end); got {n}"),
                             n=len(point_ids)))
    points = site.points_by_id
    for pid in point_ids:
        if pid not in points:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "point {id} is not on the map"), id=pid))
    graph = graph or RouteGraph(site)
    curves = _hops(site, graph, list(point_ids))
    geo = geometry_of(site)
    layout = spec_of(kind).segment_layout

    out: list[dict[str, Any]] = []
    heading = start_heading
    for curve in curves:
        shape = geo.shape(curve)
        if heading is None:
            heading = body_heading(curve, shape.point_at(0.0).angle)
        a, b = points[curve.start_id], points[curve.end_id]
        if not b.qr_id:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "point {id} has no QR tag (qr_id 0); a QR segment must end on a tag"), id=b.id))
        end_heading = body_heading(curve, shape.point_at(shape.length).angle)
        wx, wy = b.x - a.x, b.y - a.y
        c, s = math.cos(heading), math.sin(heading)
        dx, dy = c * wx + s * wy, -s * wx + c * wy
        shown = end_heading - heading if kind is TaskKind.SPLICE_QR else end_heading
        seg = default_record(layout)
        seg.update(end_tag_id=b.qr_id, segment_id=curve.id, dx=_mm(dx), dy=_mm(dy),
                   heading=tenth_degrees(shown), speed=_speed_cm_s(site, curve, default_speed))
        out.append(seg)
        heading = end_heading
    return out


def tenth_degrees(angle: float) -> int:
    """Radians to the protocol's 0.1° units, normalised to 0..3599."""
    return round(math.degrees(angle) * 10) % 3600


def _mm(metres: float) -> int:
    return round(metres * 1000)


def _hops(site: SiteMap, graph: RouteGraph, ids: list[int]) -> list[Curve]:
    out: list[Curve] = []
    for a, b in zip(ids, ids[1:]):
        if a == b:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
                "kctool.tasks", "point {id} is picked twice in a row; a segment needs two different points"), id=a))
        direct = [ci for nxt, _, ci in graph.adjacency.get(a, ()) if nxt == b]
        if direct:
            out.append(site.curves[min(direct, key=lambda ci: float(geometry_of(site).lengths[ci]))])
            continue
        try:
            r = graph.route(a, b)
        except RouteError as e:
            raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP("kctool.tasks", "no way from point {a} to point {b}: {error}"),
                                 a=a, b=b, error=text_of(e))) from None
        out.extend(site.curves[step.curve_index] for step in r.steps)
    return out


def _template_speed(t: PathTemplate | None) -> float:
    if t is None:
        return 0.0
    prop = t.prop("vel_line_empty")
    if prop is None or not prop.enable:
        return 0.0
    try:
        return max(0.0, float(prop.value))
    except ValueError:
        return 0.0


def _speed_cm_s(site: SiteMap, curve: Curve, default_speed: float | None) -> int:
    templates = {t.id: t for t in site.templates}
    default_line = next((t for t in site.templates if t.template_type == "line" and t.is_default), None)
    for v in (curve.line_velocity, _template_speed(templates.get(curve.path_template_id)),
              site.header.map_line_speed, _template_speed(default_line), default_speed or 0.0):
        if v and v > 0:
            return round(v * 100)
    raise TaskError(Text("kctool.tasks", QT_TRANSLATE_NOOP(
        "kctool.tasks", "curve {curve} has no speed and the map gives no default; pass default_speed (m/s)"),
        curve=curve.key))
