"""Render the map canvas to PNGs for the docs (offscreen).

    python3 tools/map_screenshots.py     # → docs/screenshots/map-demo.png, map-field.png,
                                         #   map-dock.png

map-demo: the demo warehouse with two vehicles, one en route (route highlighted, trail), and
a picked target, path and pose; map-field: the real field sample from ../shared/ (skipped
with a note where it is absent); map-dock: the main window's map dock (`attach_map`) on a
real simulator over UDP, the vehicle halfway through a 0x16 navigation picked with the
Target tool and sent, its position from the 0xAF subscription.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from PySide6.QtCore import QSettings, Qt  # noqa: E402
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


def wait_until(app: QApplication, condition, timeout: float, what: str) -> None:  # noqa: ANN001
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise SystemExit(f"map-dock: timed out waiting for {what}")
        app.processEvents()
        time.sleep(0.005)


def dock_in_window(tmp: Path) -> Path:
    """The main window's map dock while the simulated vehicle drives a 0x16 navigation."""
    from kctool.presets import PresetStore
    from kctool.session.profile import ConnectionProfile
    from kctool.sim import SimConfig, SimServer
    from kctool.ui.main_window import MainWindow
    from kctool.ui.map.integration import attach_map
    from kctool.ui.map.view import Tool
    from kctool.ui.session_bridge import SessionBridge
    from kctool.ui.settings import Settings

    app = QApplication.instance()
    demo_map = resource_path("maps", "demo-warehouse.xmap")
    with SimServer(SimConfig(map_path=demo_map, ready=True, time_scale=4.0), ports=[0]) as server:
        host, port = server.addresses[0]
        bridge = SessionBridge(ConnectionProfile.single(host, port, name="sim-1"))
        window = MainWindow(Settings(path=tmp / "dock.ini"), PresetStore(tmp / "presets"))
        window.resize(1920, 1000)
        window.show()
        m = attach_map(window, bridge, site=server, vehicle_id="sim-1")
        # room for the map: the default layout stacks it small under the presets
        window.resizeDocks([window.docks["map"]], [1180], Qt.Orientation.Horizontal)
        window.resizeDocks([window.docks["presets"], window.docks["map"]], [100, 860],
                           Qt.Orientation.Vertical)
        app.processEvents()
        m.view.fit_to_map()
        wait_until(app, lambda: m.view.vehicle_item("sim-1") is not None, 5, "the first pose")
        # what the user does: Target tool, click the goal, Send
        goal = m.view.site.point(68)
        m.view.set_tool(Tool.TARGET)
        m.view.pick_at(goal.x, goal.y)
        bridge.reply_received.connect(
            lambda ex, packet, rtt: window.show_reply(packet, rtt * 1000) if ex.tag == "user" else None)
        bridge.request(0x16, window.current_body(), tag="user")
        window.show_sending(window.current_command())
        route = m.view.vehicle_route("sim-1")
        # on the last leg, northwards up x = 20: its label (to the right) hides none of the route
        wait_until(app, lambda: 64 in route.passed_ids and len(route.remaining_ids) >= 3, 30,
                   "the vehicle to be under way")
        item = m.view.vehicle_item("sim-1")
        dock = m.window_dock
        m.dock.panel.on_cursor_moved(goal.x, goal.y)
        app.processEvents()
        out = OUT / "map-dock.png"
        dock.grab().save(str(out))
        print(f"map-dock: dock {dock.width()}×{dock.height()}, vehicle at {item.x:.2f}, {item.y:.2f}; passed {route.passed_ids}, "
              f"remaining {route.remaining_ids}; live source {m.feed().live_mode}")
        m.detach()
        bridge.close()
        window.close()
    return out


def main() -> int:
    app = QApplication.instance() or QApplication([])
    app.setStyle("Fusion")
    OUT.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        qs = QSettings(str(Path(tmp) / "shots.ini"), QSettings.Format.IniFormat)
        for path in (demo(Clock(), qs), field(Clock(), qs), dock_in_window(Path(tmp))):
            if path:
                print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
