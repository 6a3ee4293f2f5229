"""The site map canvas (issue 6): a dock with the map, live vehicles and picking tools.

* `MapDock` / `MapPanel` (kctool.ui.map.dock) — the dock, its toolbar, legend and status line.
* `MapView` (kctool.ui.map.view) — the canvas: `load_map`, `update_vehicle`, `set_route`,
  `apply_status`, picking signals (see its docstring).
* `kctool.tasks.targets` — Qt-free builders of 0x14 / 0x16 / 0xAE bodies from picks (below
  ``kctool/ui`` since it needs no widget).
* `kctool.ui.map.status`, `kctool.ui.map.trail`, `kctool.ui.map.style` — Qt-free helpers of the
  canvas.

Import the modules themselves (``from kctool.ui.map.view import MapView``); this package
imports nothing, so importing one of its Qt-free modules loads no Qt.
See docs/map-canvas.md.
"""
