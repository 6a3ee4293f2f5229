"""The Checklists dock (issue 16): runs `kctool.checklists` through the controller's bridge."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, Qt

from kctool.ui.checklists.dock import ChecklistDock
from kctool.ui.checklists.driver import ChecklistDriver

__all__ = ["ChecklistDock", "ChecklistDriver", "attach_checklists"]


def attach_checklists(window, controller) -> ChecklistDock:
    """The dock, added to `window` (bottom, tabbed with the traffic log where there is one); the
    presets dock's "Append to checklist" feeds it."""
    dock = ChecklistDock(window, controller)
    dock.message.connect(lambda text: window.show_status(text, 8000))  # a Msg follows a language switch
    qd = window.add_dock("checklists", lambda: QCoreApplication.translate("MainWindow", "Checklists"), dock,
                         Qt.DockWidgetArea.BottomDockWidgetArea)
    if "traffic_log" in window.docks and not window.docks["traffic_log"].isHidden():
        window.tabifyDockWidget(window.docks["traffic_log"], qd)
    window.presets.append_requested.connect(dock.append_preset)
    controller.on_shutdown(lambda: dock.driver.stop("the application closed"))
    return dock
