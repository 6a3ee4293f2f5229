"""The site map canvas (issue 6): a dock with the map, live vehicles and picking tools.

* `MapDock` / `MapPanel` (kctool.ui.map.dock) — the dock, its toolbar, legend and status line.
* `MapView` (kctool.ui.map.view) — the canvas: `load_map`, `update_vehicle`, `set_route`,
  `apply_status`, picking signals (see its docstring).
* `kctool.ui.map.targets` — Qt-free builders of 0x14 / 0x16 / 0xAE bodies from picks.
* `kctool.ui.map.status`, `kctool.ui.map.trail`, `kctool.ui.map.style` — Qt-free too.

The Qt classes are imported lazily, so ``import kctool.ui.map.targets`` loads no Qt.
See docs/map-canvas.md.
"""

from __future__ import annotations

from typing import Any

__all__ = ["LAYER_KEYS", "MapDock", "MapPanel", "MapView", "Tool"]


def __getattr__(name: str) -> Any:
    if name in ("MapDock", "MapPanel"):
        from kctool.ui.map import dock

        return getattr(dock, name)
    if name in ("MapView", "Tool", "LAYER_KEYS"):
        from kctool.ui.map import view

        return getattr(view, name)
    raise AttributeError(name)
