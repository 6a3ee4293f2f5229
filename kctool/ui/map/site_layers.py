"""The drawn site: the canvas's static layers (areas, curves, direction arrows, points, labels),
made once per canvas, filled from a `PreparedMap`, themed and switched on and off by layer key.

    layers = SiteLayers(theme, add)      # add(item, z_key) puts an item on the canvas
    layers.show(prepared)                # a few assignments: the work was done in prepare_map
    layers.set_visible(view.layer_visible)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from PySide6.QtCore import QRectF

from kctool.ui.map import style
from kctool.ui.map.layers import AreaLayer, ArrowLayer, CurveLayer, LabelLayer, PointLayer
from kctool.ui.map.prepared import PreparedMap


class SiteLayers:
    """One canvas's static layers: `areas` (kind → layer), `curves`, `forbidden`, `arrows`,
    `points` (style class key → layer) and `labels`."""

    def __init__(self, theme: style.Theme, add: Callable[[Any, str], Any]) -> None:
        t = theme
        self.areas: dict[str, AreaLayer] = {}
        for kind in style.AREA_ORDER:
            fill, outline = style.AREA_STYLES[kind]
            self.areas[kind] = add(AreaLayer(fill, outline, t.area_label, t.label_back), "area")
        self.curves: CurveLayer = add(CurveLayer(t.curve), "curve")
        self.forbidden: CurveLayer = add(CurveLayer(t.curve_forbidden, dashed=True), "curve")
        self.arrows: ArrowLayer = add(ArrowLayer(t.arrow, t.curve_forbidden), "arrow")
        self.points: dict[str, PointLayer] = {}
        for cls in style.POINT_CLASS_ORDER:
            self.points[cls] = add(PointLayer(*style.POINT_STYLES[cls]), "point")
        self.labels: LabelLayer = add(LabelLayer(t.label, t.label_back), "label")

    def show(self, prepared: PreparedMap) -> None:
        """Draw `prepared` (replacing the map drawn before)."""
        for cls, layer in self.points.items():
            layer.set_points(prepared.points.get(cls, np.zeros((0, 2))))
        self.labels.set_points(prepared.point_xy, prepared.label_ids, prepared.label_names)
        self.curves.set_tiles(prepared.curves)
        self.forbidden.set_tiles(prepared.forbidden)
        self.arrows.set_arrows(prepared.arrows)
        for kind, layer in self.areas.items():
            layer.set_shapes(prepared.areas[kind])

    def set_theme(self, t: style.Theme) -> None:
        self.curves.set_colour(t.curve)
        self.forbidden.set_colour(t.curve_forbidden)
        self.arrows.set_colours(t.arrow, t.curve_forbidden)
        self.labels.set_colours(t.label, t.label_back)
        for layer in self.areas.values():
            layer.set_text_colours(t.area_label, t.label_back)

    def set_visible(self, visible: Callable[[str], bool]) -> None:
        """Show each layer whose key (`kctool.ui.map.view.LAYER_KEYS`) `visible` says is shown."""
        for cls, layer in self.points.items():
            layer.setVisible(visible(f"point:{cls}"))
        self.curves.setVisible(visible("curves:normal"))
        self.forbidden.setVisible(visible("curves:forbidden"))
        self.arrows.setVisible(visible("arrows"))
        self.labels.setVisible(visible("labels"))
        for kind, layer in self.areas.items():
            layer.setVisible(visible(f"area:{kind}"))

    def update_lod(self, rect: QRectF) -> None:
        """The points' level of detail for the view now shown (dots or symbols)."""
        for layer in self.points.values():
            layer.update_lod(rect)

    def counts(self) -> dict[str, Any]:
        """What is drawn: points by class key, curves, forbidden curves, areas by kind."""
        return {
            "points": {cls: layer.count for cls, layer in self.points.items()},
            "curves": self.curves.count,
            "forbidden": self.forbidden.count,
            "areas": {kind: layer.count for kind, layer in self.areas.items()},
        }


__all__ = ["SiteLayers"]
