"""A map made ready to draw: everything the canvas layers need, computed from a `SiteMap` without
touching a widget, so that a large map's work happens in the loader's worker thread and the GUI
thread only hands the results to its layers.

    prepared = prepare_map(site, levels=CurveLayer.PREBUILT)   # worker thread: ~0.5 s for 50k points
    view.load_map(prepared)                                    # GUI thread: a few ms of assignments

What is built here: the points grouped by style class, the label texts, the curves' spatial tiles
(and, with `levels`, their tessellation at those levels of detail, so the first whole-map frame
builds nothing), the direction arrows' mid-points, the area outlines, the map's extent, the
search list and the legend's counts. Only numpy arrays, Python values and Qt value types
(QRectF, QPainterPath, QPolygonF: reentrant) — nothing that belongs to a thread.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from PySide6.QtCore import QRectF

from kctool.maps import SiteMap, geometry_of
from kctool.maps.model import AREA_CLASSES
from kctool.ui.map import style
from kctool.ui.map.layers import AreaLayer, AreaShapes, ArrowData, ArrowLayer, CurveLayer, CurveTiles
from kctool.ui.map.models import search_rows


@dataclass(frozen=True, eq=False)
class PreparedMap:
    """One map's drawing data (see the module docstring); `site` is the map itself."""

    site: SiteMap
    point_xy: np.ndarray  #: (n, 2) every point's position, in `site.points` order
    points: dict[str, np.ndarray]  #: style class key → (n, 2) positions
    label_ids: list[str]
    label_names: list[str]
    curves: CurveTiles  #: the curves a vehicle may drive
    forbidden: CurveTiles  #: the forbidden ones (drawn dashed)
    arrows: ArrowData
    areas: dict[str, AreaShapes]  #: area kind → its outlines
    bounds: QRectF | None  #: extent of points, curves and areas (m); None for an empty map
    search_rows: list[tuple[int, str]]  #: (point id, "id  name") for the point search
    class_counts: dict[str, int]  #: style class key → points of it

    def layer_counts(self) -> dict[str, int]:
        """The legend's count per layer key (`kctool.ui.map.view.LAYER_KEYS`)."""
        counts = {f"point:{cls}": n for cls, n in self.class_counts.items()}
        counts["points"] = len(self.site.points)
        counts["curves"] = len(self.site.curves)
        counts["curves:normal"] = int(self.curves.mask.sum())
        counts["curves:forbidden"] = int(self.forbidden.mask.sum())
        for kind, shapes in self.areas.items():
            counts[f"area:{kind}"] = shapes.count
        counts["areas"] = sum(shapes.count for shapes in self.areas.values())
        return counts


def _no_check() -> None:
    return None


def prepare_map(site: SiteMap, *, levels: tuple[float, ...] = (),
                check: Callable[[], None] = _no_check) -> PreparedMap:
    """`site` made ready to draw. `levels`: curve levels of detail to tessellate now (a worker
    passes `CurveLayer.PREBUILT`; the GUI thread passes none and tessellates what a frame shows).
    `check` is called between the steps; a worker's raises to stop (its cancel)."""
    geo = geometry_of(site)
    check()
    xy = geo.point_xy
    classes = np.array([style.point_class_key(p.class_name) for p in site.points], dtype=object)
    points = {cls: xy[classes == cls] if len(classes) else np.zeros((0, 2)) for cls in style.POINT_CLASS_ORDER}
    class_counts = {cls: int(np.count_nonzero(classes == cls)) for cls in style.POINT_CLASS_ORDER}
    class_counts = {cls: n for cls, n in class_counts.items() if n}
    ids = [str(p.id) for p in site.points]
    names = [p.name for p in site.points]
    rows = search_rows(site)
    check()
    forbidden = np.array([c.is_forbidden for c in site.curves], dtype=bool)
    curves = CurveLayer.prepare(geo, ~forbidden, levels)
    check()
    dashed = CurveLayer.prepare(geo, forbidden, levels)
    check()
    arrows = ArrowLayer.prepare(geo, forbidden)
    check()
    areas = {kind: AreaLayer.prepare(site.areas_of(AREA_CLASSES[kind])) for kind in style.AREA_ORDER}
    b = geo.bounds()
    bounds = None if b is None else QRectF(b.min_x, b.min_y, max(b.width, 1.0), max(b.height, 1.0))
    return PreparedMap(site, xy, points, ids, names, curves, dashed, arrows, areas, bounds,
                       rows, class_counts)


__all__ = ["PreparedMap", "prepare_map"]
