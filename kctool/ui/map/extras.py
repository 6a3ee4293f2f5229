"""Map tools beyond picking (issue 13 §6), attached to a `MapPanel`:

- **map-name check**: the map the vehicle reports (0x17 ``map_name``) against the opened map's
  name; a mismatch is a warning banner on the canvas, not a silent draw (`report_map_name`);
- **Follow vehicle**: the view keeps the vehicle in its centre;
- **Measure**: two clicks give the distance (m) and the angle (° and rad) between them, drawn;
- **Full screen** (F11): the map alone on the screen, F11 again to come back;
- **Vehicle label**: shown or hidden.

    extras = MapExtras(panel)        # once; panel.extras
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pyqtgraph as pg
from PySide6.QtCore import QEvent, QObject, QPointF, Qt, QTimer
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QDockWidget, QLabel, QToolBar, QWidget

FOLLOW_MS = 200


def site_name(site: Any) -> str:
    """The opened map's name as a controller reports it: the header's, else the file's stem."""
    if site is None:
        return ""
    name = getattr(getattr(site, "header", None), "name", "") or ""
    if not name and getattr(site, "path", None):
        name = Path(site.path).stem
    return name


def same_map(reported: str, opened: str) -> bool:
    return reported.strip().casefold() == opened.strip().casefold()


class MapExtras(QObject):
    def __init__(self, panel: Any) -> None:
        super().__init__(panel)
        self.panel = panel
        self.view = panel.view
        self.vehicle_id: Any = None  # the vehicle followed and checked (the controller's)
        self.reported: str | None = None
        self.banner = QLabel(self.view)
        self.banner.setObjectName("mapNameWarning")
        self.banner.setWordWrap(True)
        self.banner.setStyleSheet("QLabel#mapNameWarning { background: #b71c1c; color: white; "
                                  "border-radius: 4px; padding: 6px 10px; font-weight: 600; }")
        self.banner.hide()
        self.view.installEventFilter(self)
        self.view.map_loaded.connect(self.on_view_map_loaded)

        tb = panel.toolbar
        self.act_follow = QAction(self)
        self.act_follow.setObjectName("follow_vehicle")
        self.act_follow.setCheckable(True)
        self.act_measure = QAction(self)
        self.act_measure.setObjectName("measure")
        self.act_measure.setCheckable(True)
        self.act_measure.toggled.connect(self.on_act_measure_toggled)
        self.act_label = QAction(self)
        self.act_label.setObjectName("vehicle_label")
        self.act_label.setCheckable(True)
        self.act_label.setChecked(True)
        self.act_label.toggled.connect(self.on_act_label_toggled)
        self.act_full = QAction(self)
        self.act_full.setObjectName("map_full_screen")
        self.act_full.setShortcut(QKeySequence("F11"))
        self.act_full.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
        self.act_full.setCheckable(True)
        self.act_full.toggled.connect(self.on_act_full_toggled)
        # a second row under the picking tools, so every tool stays reachable in a narrow dock
        self.toolbar = QToolBar(panel)
        self.toolbar.setObjectName("mapToolsRow2")
        self.toolbar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.toolbar.setIconSize(tb.iconSize())
        for a in (self.act_follow, self.act_measure, self.act_label, self.act_full):
            self.toolbar.addAction(a)
        lay = panel.layout()
        lay.insertWidget(lay.indexOf(tb) + 1, self.toolbar)
        self._follow_timer = QTimer(self)
        self._follow_timer.setInterval(FOLLOW_MS)
        self._follow_timer.timeout.connect(self.on_follow_timer_timeout)
        self.act_follow.toggled.connect(lambda on: self._follow_timer.start() if on else self._follow_timer.stop())

        self._measure_from: QPointF | None = None
        self.measure_line = pg.PlotDataItem(pen=pg.mkPen("#ffd54f", width=2))
        self.measure_text = pg.TextItem(color="#ffd54f", anchor=(0, 1))
        self.measured: tuple[float, float] | None = None  # (metres, radians) of the last measure
        self._dock_parent: QDockWidget | None = None
        from kctool.ui.i18n import language

        language().changed.connect(self.retranslate)
        self.retranslate()

    # text -------------------------------------------------------------------------------------
    def retranslate(self, *_args) -> None:
        self.act_follow.setText(self.tr("Follow"))
        self.act_follow.setToolTip(self.tr("Keep the vehicle in the centre of the map"))
        self.act_measure.setText(self.tr("Measure"))
        self.act_measure.setToolTip(self.tr("Click two places: the distance and the angle between them"))
        self.act_label.setText(self.tr("Vehicle label"))
        self.act_label.setToolTip(self.tr("Show or hide the vehicle's text box"))
        self.act_full.setText(self.tr("Full screen"))
        self.act_full.setToolTip(self.tr("The map alone on the screen (F11; F11 again to come back)"))
        self._update_banner()
        if self.measured is not None:
            self._show_measure(*self.measured)

    # the map-name check -------------------------------------------------------------------------
    def report_map_name(self, vehicle_id: Any, name: str | None) -> None:
        """The map name a 0x17 reply of `vehicle_id` carries."""
        if vehicle_id != self.vehicle_id or name is None:
            return
        self.reported = str(name)
        self._update_banner()

    def mismatch(self) -> bool:
        opened = site_name(self.view.site)
        return bool(self.reported and opened and not same_map(self.reported, opened))

    def _update_banner(self) -> None:
        if self.mismatch():
            self.banner.setText(self.tr("⚠ Not the vehicle's map: the vehicle reports “{reported}”, the map "
                                        "shown is “{opened}”. Positions and point ids may not match.").format(
                reported=self.reported, opened=site_name(self.view.site)))
            self._place_banner()
            self.banner.show()
            self.banner.raise_()
        else:
            self.banner.hide()

    def _place_banner(self) -> None:
        w = max(200, self.view.width() - 24)
        self.banner.setFixedWidth(w)
        self.banner.adjustSize()
        self.banner.move(12, 8)

    def on_view_map_loaded(self, _site: Any) -> None:
        self._update_banner()

    # follow -----------------------------------------------------------------------------------
    def on_follow_timer_timeout(self) -> None:
        item = self.view.vehicle_item(self.vehicle_id) if self.vehicle_id is not None else None
        if item is None:
            return
        vb = self.view.view_box
        (x0, x1), (y0, y1) = vb.viewRange()
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        if abs(item.x - cx) > 1e-3 or abs(item.y - cy) > 1e-3:
            vb.translateBy(x=item.x - cx, y=item.y - cy)

    # vehicle label ----------------------------------------------------------------------------
    def on_act_label_toggled(self, on: bool) -> None:
        from kctool.ui.map.overlays import VehicleItem

        VehicleItem.labels_visible = on
        for vid in self.view.vehicle_ids():
            item = self.view.vehicle_item(vid)
            if item is not None:
                item.update()

    # measure ----------------------------------------------------------------------------------
    def on_act_measure_toggled(self, on: bool) -> None:
        vb = self.view.view_box
        self._measure_from = None
        if on:
            for it in (self.measure_line, self.measure_text):
                if it.scene() is None:
                    vb.addItem(it, ignoreBounds=True)
            self.view.viewport().setCursor(Qt.CursorShape.CrossCursor)
        else:
            self.view.viewport().unsetCursor()

    def measure(self, a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
        """Distance (m) and angle (rad, from +x, counter-clockwise) from a to b; drawn."""
        dist = math.hypot(b[0] - a[0], b[1] - a[1])
        angle = math.atan2(b[1] - a[1], b[0] - a[0])
        self.measure_line.setData([a[0], b[0]], [a[1], b[1]])
        self.measure_text.setPos(b[0], b[1])
        self.measured = (dist, angle)
        self._show_measure(dist, angle)
        return dist, angle

    def _show_measure(self, dist: float, angle: float) -> None:
        text = self.tr("{d:.3f} m · {deg:.1f}° ({rad:.4f} rad)").format(d=dist, deg=math.degrees(angle), rad=angle)
        self.measure_text.setText(text)
        self.panel.info.setText(self.tr("Measure: {text}").format(text=text))

    def _map_point(self, pos) -> tuple[float, float]:
        p = self.view.view_box.mapSceneToView(self.view.mapToScene(pos))
        return p.x(), p.y()

    # full screen ------------------------------------------------------------------------------
    def on_act_full_toggled(self, on: bool) -> None:
        dock, w = None, self.panel.parentWidget()
        while w is not None:  # the outermost dock: the one in the main window
            if isinstance(w, QDockWidget):
                dock = w
            w = w.parentWidget()
        target: QWidget = dock if dock is not None else self.panel
        if on:
            if dock is not None:
                dock.setFloating(True)
            target.showFullScreen()
        else:
            target.showNormal()
            if dock is not None:
                dock.setFloating(False)

    # events -----------------------------------------------------------------------------------
    def eventFilter(self, obj: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt override
        if obj is self.view and event.type() == QEvent.Type.Resize and self.banner.isVisible():
            self._place_banner()
        return False

    def viewport_press(self, pos) -> bool:
        """A press on the canvas while measuring: True when taken."""
        if not self.act_measure.isChecked():
            return False
        pt = self._map_point(pos)
        if self._measure_from is None:
            self._measure_from = QPointF(*pt)
            self.measure_line.setData([pt[0]], [pt[1]])
        else:
            a = (self._measure_from.x(), self._measure_from.y())
            self.measure(a, pt)
            self._measure_from = None
        return True


class _ViewportPresses(QObject):
    """Hands canvas presses to the measure tool first."""

    def __init__(self, extras: MapExtras) -> None:
        super().__init__(extras)
        self.extras = extras
        extras.view.viewport().installEventFilter(self)

    def eventFilter(self, obj: QObject, event: QEvent) -> bool:  # noqa: N802
        if event.type() == QEvent.Type.MouseButtonPress and event.button() == Qt.MouseButton.LeftButton:
            return self.extras.viewport_press(event.position().toPoint())
        return False


def attach_extras(panel: Any) -> MapExtras:
    extras = MapExtras(panel)
    extras._presses = _ViewportPresses(extras)  # noqa: SLF001 - kept alive with the extras
    panel.extras = extras
    return extras
