"""Live values in the main window: the hub on the controller's bridge, the plot and events docks
(the Drive workspace's), the status strip under the connection bar, and every "Plot this
field" (reply panel, traffic log detail, status strip) wired to the plot dock."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QToolBar

from kctool.ui.events.dock import EventsDock
from kctool.ui.plots.dock import PlotDock
from kctool.ui.plots.live import LiveValues
from kctool.ui.status.strip import StatusStrip


@dataclass
class LiveParts:
    live: LiveValues
    plots: PlotDock
    events: EventsDock
    strip: StatusStrip
    strip_bar: QToolBar


def _title(text: str):
    return lambda: QCoreApplication.translate("MainWindow", text)


def attach_live(window: Any, controller: Any, settings: Any, traffic_log: Any = None) -> LiveParts:
    """`traffic_log`: the traffic log dock, whose detail pane's "Plot this field" feeds the plots."""
    live = LiveValues(settings.get("plots/buffer_samples"), window)
    live.attach(controller.bridge)
    plots = PlotDock(live, settings)
    events = EventsDock(live)
    bottom = Qt.DockWidgetArea.BottomDockWidgetArea
    QCoreApplication.translate("MainWindow", "Plots")  # for lupdate: the titles below
    QCoreApplication.translate("MainWindow", "Events")
    # placed by the window's workspaces (Drive: tabbed behind the map)
    window.add_dock("plots", _title("Plots"), plots, bottom)
    window.add_dock("events", _title("Events"), events, bottom)

    strip = StatusStrip(live, settings)
    strip.set_bridge(controller.bridge, lambda: controller.connected()[0])
    bar = QToolBar()
    bar.setObjectName("statusStripBar")
    bar.setMovable(False)
    bar.setFloatable(False)
    bar.toggleViewAction().setVisible(False)
    bar.setContextMenuPolicy(Qt.ContextMenuPolicy.PreventContextMenu)
    bar.addWidget(strip)
    window.addToolBarBreak(Qt.ToolBarArea.TopToolBarArea)
    window.addToolBar(Qt.ToolBarArea.TopToolBarArea, bar)

    window.workbench.reply_panel.plot_requested.connect(plots.plot_field)
    strip.plot_requested.connect(plots.plot_field)
    if traffic_log is not None:
        traffic_log.detail.plot_requested.connect(plots.plot_field)
    plots.message.connect(lambda text: window.show_status(text, 8000))  # a Msg follows a language switch
    controller.profile_changed.connect(live.forget_vehicle)
    controller.on_shutdown(live.detach)
    return LiveParts(live, plots, events, strip, bar)
