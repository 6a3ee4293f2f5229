"""The GUI entry point: ``kctool`` / ``kctool --demo``, ``python -m kctool.ui.app [--demo]`` or `run(argv)`.

``--demo`` starts the built-in simulator in-process on free loopback ports with the demo
warehouse and selects its profile, so a newcomer sees a connected vehicle at once. Without it the
last profile is selected; on a first start (no profile yet) that is the simulator too.
"""

from __future__ import annotations

import argparse
import sys

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QApplication

from kctool.ui import gc_guard, i18n
from kctool.ui.parts import AppParts, DockParts
from kctool.ui.settings import APPLICATION, ORGANISATION, Settings
from kctool.ui.style import apply_style


def make_app(argv: list[str] | None = None) -> QApplication:
    app = QApplication.instance() or QApplication(list(argv or sys.argv))
    app.setOrganizationName(ORGANISATION)
    app.setApplicationName(APPLICATION)
    app.setApplicationDisplayName("kctool")
    apply_style(app)
    gc_guard.install(app)  # cyclic garbage is collected on this thread only (see gc_guard)
    return app


def start_language(settings: Settings) -> str:
    """The stored language, else the system's (Chinese locales get Chinese)."""
    code = settings.get("ui/language") or i18n.system_language()
    i18n.set_language(code)
    return code


def parse_args(argv: list[str]) -> argparse.Namespace:
    """The GUI's own options (Qt's, such as ``-platform``, were taken out by QApplication)."""
    parser = argparse.ArgumentParser(prog="kctool", add_help=False)
    parser.add_argument("--demo", action="store_true")
    parser.add_argument("--self-test", action="store_true")  # kctool.ui.support.selftest
    args, _unknown = parser.parse_known_args(argv)
    return args


def create_main(settings: Settings | None = None, *, demo: bool = False, store=None,
                docks: bool = True) -> AppParts:
    """The main window with its controller, started (`demo`: on the built-in simulator), and the
    docks around them: the application's parts, built here once (kctool.ui.parts).
    `docks=False` leaves out the traffic log and the map (whose live status adds its own
    traffic), for tests of the controller alone. Call ``parts.controller.shutdown()`` when done."""
    from kctool.ui.controller import AppController
    from kctool.ui.main_window import MainWindow

    settings = settings or Settings()
    window = MainWindow(settings, store)
    controller = AppController(window, settings)
    controller.start(demo=demo)
    parts = AppParts(window, controller, attach_docks(window, controller, settings) if docks else None)
    from kctool.ui.startup_files import start_files  # bad settings listed, crash leftovers removed

    start_files(window, settings)
    return parts


def attach_docks(window, controller, settings: Settings) -> DockParts:
    """The traffic log and the site map, both fed by the controller's session bridge; the map
    also shows the watched vehicles (`DockParts.fleet`, kctool.ui.map.fleet)."""
    from kctool.resources import resource_path
    from kctool.ui.map.fleet import MapFleet
    from kctool.ui.tasks import TaskDock
    from kctool.ui.tasks.order_editor import OrderEditor
    from kctool.ui.map.integration import attach_map
    from kctool.ui.traffic import TrafficLogDock

    log = TrafficLogDock(window)
    log.attach(controller.bridge)
    window.set_dock_widget("traffic_log", log)
    site = controller.server or resource_path("maps", "demo-warehouse.xmap")
    site_map = attach_map(window, controller.bridge, site=site, vehicle_id=controller.profile.name,
                          connected=controller.connected()[0], qsettings=settings.qsettings)
    # other vehicles (watched profiles, the simulator's fleet): the fleet passes the profile and
    # connection changes on to the map, after taking care of its own vehicles
    fleet = MapFleet(site_map, controller.profiles, controller.simulator)
    controller.on_shutdown(fleet.close)  # watched vehicles' sockets and subscriptions end with the app
    controller.profile_changed.connect(fleet.on_profile_changed)
    controller.simulator_changed.connect(site_map.on_simulator_changed)
    controller.simulator_changed.connect(fleet.on_simulator_changed)
    controller.connected_changed.connect(fleet.set_connected)

    # the task editors (QR and magnetic segments, dispatch orders), tabbed with the traffic log
    tasks = TaskDock(controller.bridge, site_map.view)
    orders = OrderEditor(controller.bridge, lambda: site_map.view.site)
    orders.connect_map(site_map.view)
    tasks.add_tab(orders, lambda: QCoreApplication.translate("MainWindow", "Dispatch order"))
    controller.on_shutdown(orders.shutdown)
    from kctool.ui.presets.tasks import attach_task_presets  # task presets: editors ↔ Presets dock

    attach_task_presets(window, window.presets, tasks, [tasks.qr, tasks.magnetic, orders])
    window.add_dock("tasks", lambda: QCoreApplication.translate("MainWindow", "Tasks"), tasks,
                    Qt.DockWidgetArea.BottomDockWidgetArea)
    from kctool.ui.plots.attach import attach_live  # plots, events, status strip (issue 15)

    live = attach_live(window, controller, settings, log)
    log.capture.set_views(site_map, live.live)  # imports, replays, relays: map and plots too
    controller.on_shutdown(log.capture.shutdown)
    from kctool.ui.checklists import attach_checklists  # the Checklists dock (issue 16)

    checklists = attach_checklists(window, controller)
    window.workspaces.apply()  # every dock exists now: the workspace's saved or default layout
    return DockParts(traffic_log=log, map=site_map, fleet=fleet, tasks=tasks, orders=orders, live=live,
                     checklists=checklists)


def run(argv: list[str] | None = None) -> int:
    """Start the GUI; returns the process exit code."""
    from kctool.support.logs import setup_logging

    setup_logging()  # the rotating log file and faulthandler; a windowed build's None streams made safe
    argv = list(argv if argv is not None else sys.argv)
    app = make_app(argv)
    args = parse_args(app.arguments()[1:])
    settings = Settings()
    start_language(settings)
    parts = create_main(settings, demo=args.demo)
    from kctool.ui.support import attach_support  # crash dialog, Help ▸ Create support bundle…

    attach_support(parts)
    if args.self_test:
        from kctool.ui.support.selftest import arm_self_test

        arm_self_test(parts)
    parts.window.show()
    try:
        return app.exec()
    finally:
        parts.controller.shutdown()


def main() -> None:  # console-script entry point
    sys.exit(run(sys.argv))


if __name__ == "__main__":
    main()
