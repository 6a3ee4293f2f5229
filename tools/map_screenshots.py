"""Render the map canvas to PNGs for the docs (offscreen).

    python3 tools/map_screenshots.py     # → docs/screenshots/map-demo.png, map-field.png

map-demo: the demo warehouse with two vehicles, one en route (route highlighted, trail), and
a picked target, path and pose; map-field: the real field sample from ../shared/ (skipped
with a note where it is absent).
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QApplication, QDockWidget, QMainWindow  # noqa: E402

from kctool.resources import resource_path  # noqa: E402
from kctool.ui.map import targets  # noqa: E402
from kctool.ui.map.dock import MapDock  # noqa: E402
from kctool.ui.map.overlays import route_polyline  # noqa: E402

OUT = REPO / "docs" / "screenshots"
FIELD = REPO.parent / "shared" / "maps" / "field-sample-small.xmap"


class Clock:
    now = 100.0

    def __call__(self) -> float:
        return self.now


def window(clock: Clock, qsettings: QSettings) -> tuple[QMainWindow, MapDock]:
    mw = QMainWindow()
    mw.resize(1500, 900)
    dock = MapDock(mw, qsettings=qsettings, clock=clock)
    dock.setFeatures(QDockWidget.DockWidgetFeature.NoDockWidgetFeatures)
    mw.setCentralWidget(dock)  # the dock alone fills the shot
    mw.show()
    QApplication.processEvents()
    return mw, dock


def demo(clock: Clock, qsettings: QSettings) -> Path:
    mw, dock = window(clock, qsettings)
    v = dock.view
    site = v.load_map(resource_path("maps", "demo-warehouse.xmap"))
    # AGV-1 drives 1 → 2 → 3 → 4 … → 7 along the south road; 8 s of it so far
    route = targets.expand_path(site, [1, 7])
    poly = route_polyline(site, route[:4])
    for i in range(0, len(poly), 3):
        x, y = poly[i]
        clock.now += 0.4
        nx, ny = poly[min(i + 3, len(poly) - 1)]
        v.update_vehicle("AGV-1", x, y, math.atan2(ny - y, nx - x) if (nx, ny) != (x, y) else 0.0,
                         confidence=0.96, task_status=2)
    v.set_route("AGV-1", route[:3], route[3:])
    # AGV-2 parked at a charge point
    cp = next(p for p in site.points if p.class_name == "ChargePoint")
    v.update_vehicle("AGV-2", cp.x + 0.9, cp.y, math.pi, confidence=0.88, task_status=0)
    # picks: a target with the Target tool, a pose
    t = site.point(97)
    v.set_tool("target")
    v.pick_at(t.x, t.y)
    v.set_tool("pose")
    v.drag_pose(40.0, 31.0, 41.0, 32.0, finished=True)
    v.set_tool("path")
    v.pick_at(site.point(64).x, site.point(64).y)
    v.pick_at(site.point(68).x, site.point(68).y)
    v.set_tool("target")
    dock.panel.on_cursor_moved(t.x, t.y)
    QApplication.processEvents()
    out = OUT / "map-demo.png"
    mw.grab().save(str(out))
    mw.close()
    return out


def field(clock: Clock, qsettings: QSettings) -> Path | None:
    if not FIELD.is_file():
        print(f"field sample not found at {FIELD}; map-field.png not written")
        return None
    mw, dock = window(clock, qsettings)
    mw.resize(1200, 760)
    QApplication.processEvents()
    v = dock.view
    site = v.load_map(FIELD)
    p = site.points[0]
    v.update_vehicle("AGV-1", p.x, p.y + 1.5, math.pi / 2, confidence=0.91, task_status=1)
    v.fit_to_map()
    QApplication.processEvents()
    out = OUT / "map-field.png"
    mw.grab().save(str(out))
    mw.close()
    return out


def main() -> int:
    app = QApplication.instance() or QApplication([])
    app.setStyle("Fusion")
    OUT.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        qs = QSettings(str(Path(tmp) / "shots.ini"), QSettings.Format.IniFormat)
        for path in (demo(Clock(), qs), field(Clock(), qs)):
            if path:
                print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
