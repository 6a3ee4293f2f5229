"""The application's parts, built in one place (`kctool.ui.app.create_main`) and handed to what
needs them, instead of being set onto the controller from outside.

`AppParts` is the main window and its `AppController`; `docks` holds the docks built around them
(`DockParts`: traffic log, map and its fleet, task editors, live values, checklists), or ``None``
for a window built without them (``create_main(docks=False)``, tests of the controller alone).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the parts' modules import Qt widgets; only their names are needed here
    from kctool.ui.checklists.dock import ChecklistDock
    from kctool.ui.controller import AppController
    from kctool.ui.main_window import MainWindow
    from kctool.ui.map.fleet import MapFleet
    from kctool.ui.map.integration import MapIntegration
    from kctool.ui.plots.attach import LiveParts
    from kctool.ui.tasks.dock import TaskDock
    from kctool.ui.tasks.order_editor import OrderEditor
    from kctool.ui.traffic import TrafficLogDock


@dataclass(frozen=True)
class DockParts:
    """The docks around the main window, all fed by the controller's session bridge."""

    traffic_log: TrafficLogDock
    map: MapIntegration  # the site map dock and its live feed of the controller's vehicle
    fleet: MapFleet  # the other vehicles on the map (watched profiles, the simulator's fleet)
    tasks: TaskDock  # QR / magnetic segment editors and the order editor, tabbed
    orders: OrderEditor
    live: LiveParts  # plots, events, status strip
    checklists: ChecklistDock


@dataclass(frozen=True)
class AppParts:
    window: MainWindow
    controller: AppController
    docks: DockParts | None = None

    def require_docks(self) -> DockParts:
        """The docks, for callers that only exist in a window built with them."""
        if self.docks is None:
            raise LookupError("this window was built without its docks (create_main(docks=False))")
        return self.docks
