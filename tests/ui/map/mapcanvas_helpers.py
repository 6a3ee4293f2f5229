"""Shared helpers of the map canvas tests (a module of its own: tests are not packages)."""

from __future__ import annotations

from PySide6.QtCore import QPoint, QPointF

from kctool.resources import resource_path

WAREHOUSE = resource_path("maps", "demo-warehouse.xmap")
QR = resource_path("maps", "demo-qr.xmap")


class FakeClock:
    def __init__(self) -> None:
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now


def viewport_pos(view, x: float, y: float) -> QPoint:  # noqa: ANN001
    """Map coordinates → viewport pixel, the way a real click lands."""
    scene = view.view_box.mapViewToScene(QPointF(x, y))
    return view.mapFromScene(scene)
