"""MapPanel (toolbar, canvas, legend, status line) and MapDock, the dock widget around it.

Plugging it in::

    dock = MapDock(main_window, qsettings=settings.qsettings)
    main_window.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, dock)
    dock.view.point_picked.connect(...)          # see MapView's Signals
    dock.view.load_map(simulator.site)           # or the user opens a file / drops one
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QModelIndex, QSettings, QSize, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import (
    QCompleter, QDockWidget, QFileDialog, QHBoxLayout, QLabel, QLineEdit, QMenu, QSizePolicy,
    QProgressBar, QSplitter, QStyle, QToolBar, QToolButton, QTreeView, QVBoxLayout, QWidget,
)

from kctool.maps import SiteMap
from kctool.ui.live_text import Msg, render
from kctool.ui.map import style
from kctool.ui.map.models import (
    LayerModel, PointSearchModel, arrow_icon, flag_icon, path_icon, pose_icon, select_icon, spot_icon,
)
from kctool.ui.map.loader import MapLoader
from kctool.ui.map.notes import note
from kctool.ui.map.prepared import PreparedMap
from kctool.ui.map.recent import RecentMaps
from kctool.ui.map.view import CLEAR_KEY_TEXT, MapView, Tool

_TOOL_ICONS = {
    Tool.SELECT: lambda: select_icon("#e8eaed"),
    Tool.TARGET: lambda: flag_icon(style.TARGET),
    Tool.PATH: lambda: path_icon(style.PATH),
    Tool.POSE: lambda: pose_icon(style.POSE),
    Tool.POINT_ON_PATH: lambda: spot_icon(style.POINT_ON_PATH),
}


class MapPanel(QWidget):
    """Toolbar (open, recent, fit, picking tools, clear, search, legend), the `MapView`, the
    legend / layer tree and a status line with the cursor's coordinates.

    Signals:
        load_finished(bool): a file load (`open_file`) ended: True shown, False failed or
            cancelled (the map shown before stays).
    """

    load_finished = Signal(bool)

    def __init__(self, parent: QWidget | None = None, *, qsettings: QSettings | None = None,
                 theme: str = "dark", clock: Callable[[], float] = time.monotonic) -> None:
        super().__init__(parent)
        self.view = MapView(self, theme=theme, clock=clock)
        self.layers = LayerModel(style.THEMES.get(theme, style.DARK), self)
        self.search_model = PointSearchModel(self)
        self.recent = RecentMaps(qsettings, self)

        self._build_toolbar()
        self._build_legend()
        status = self._build_status()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(0)
        layout.addWidget(self.toolbar)
        layout.addWidget(self.splitter, 1)
        layout.addLayout(status)

        self.view.map_loaded.connect(self.on_map_loaded)
        self.view.load_failed.connect(self.on_load_failed)
        self.view.cursor_moved.connect(self.on_cursor_moved)
        self.view.message.connect(self.on_message)
        self.view.tool_changed.connect(self.on_tool_changed)
        self.layers.layer_toggled.connect(self.on_layer_toggled)
        self.recent.changed.connect(self.on_recent_changed)

        self._trail_timer = QTimer(self)
        self._trail_timer.setInterval(1000)
        self._trail_timer.timeout.connect(self.on_trail_timer)
        self._trail_timer.start()

        from kctool.ui.i18n import language

        language().changed.connect(self.retranslate)
        self.retranslate()
        self.on_recent_changed(self.recent.paths())
        from kctool.ui.map.extras import attach_extras  # follow, measure, full screen, map-name check

        self.view.map_extras = attach_extras(self)

    # -- construction ---------------------------------------------------------------------------
    def _build_toolbar(self) -> None:
        """Open (with recent maps), Fit, the picking tools, Clear, Vehicles ▸, then the search."""
        self.toolbar = QToolBar(self)
        self.toolbar.setIconSize(QSize(16, 16))
        self.toolbar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        icons = self.style()
        self.act_open = QAction(icons.standardIcon(QStyle.StandardPixmap.SP_DialogOpenButton), "", self)
        self.act_open.setShortcut(QKeySequence.StandardKey.Open)
        self.act_open.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        self.act_open.triggered.connect(self.open_dialog)
        self.recent_menu = QMenu(self)
        self.open_button = QToolButton(self)
        self.open_button.setDefaultAction(self.act_open)
        self.open_button.setMenu(self.recent_menu)
        self.open_button.setPopupMode(QToolButton.ToolButtonPopupMode.MenuButtonPopup)
        self.open_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.toolbar.addWidget(self.open_button)
        self.act_fit = self.toolbar.addAction(
            icons.standardIcon(QStyle.StandardPixmap.SP_TitleBarMaxButton), "", self.view.fit_to_map)
        self.toolbar.addSeparator()

        self.tool_group = QActionGroup(self)
        self.tool_group.setExclusive(True)
        self.tool_actions: dict[Tool, QAction] = {}
        for tool in Tool:
            act = QAction(_TOOL_ICONS[tool](), "", self)
            act.setCheckable(True)
            act.setData(tool.value)
            self.tool_group.addAction(act)
            self.toolbar.addAction(act)
            self.tool_actions[tool] = act
        self.tool_actions[Tool.SELECT].setChecked(True)
        self.tool_group.triggered.connect(self.on_tool_triggered)
        self.act_clear = self.toolbar.addAction(
            icons.standardIcon(QStyle.StandardPixmap.SP_DialogResetButton), "", self.view.clear_picks)
        self.toolbar.addSeparator()
        # Vehicles ▸ …: filled by whoever shows more vehicles (kctool.ui.map.fleet) when it opens
        self.vehicles_menu = QMenu(self)
        self.vehicles_button = QToolButton(self)
        self.vehicles_button.setIcon(arrow_icon(style.VEHICLE_COLOURS[1], with_body=True))
        self.vehicles_button.setMenu(self.vehicles_menu)
        self.vehicles_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.vehicles_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.toolbar.addWidget(self.vehicles_button)
        self.toolbar.addSeparator()
        self._build_search()

    def _build_search(self) -> None:
        """The point search box (a completer over the map's points) and the Legend toggle."""
        icons = self.style()
        self.search = QLineEdit(self)
        self.search.setObjectName("mapSearch")
        self.search.setClearButtonEnabled(True)
        self.search.setMinimumWidth(110)
        self.search.setMaximumWidth(260)
        self.completer = QCompleter(self.search_model, self)
        self.completer.setCaseSensitivity(Qt.CaseSensitivity.CaseInsensitive)
        self.completer.setFilterMode(Qt.MatchFlag.MatchContains)
        self.completer.setMaxVisibleItems(12)
        self.search.setCompleter(self.completer)
        self.search.returnPressed.connect(self.on_search_return_pressed)
        self.completer.activated[QModelIndex].connect(self.on_completer_activated)
        self.toolbar.addWidget(self.search)
        spacer = QWidget(self)
        spacer.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Preferred)
        self.toolbar.addWidget(spacer)
        self.act_legend = self.toolbar.addAction(
            icons.standardIcon(QStyle.StandardPixmap.SP_FileDialogListView), "")
        self.act_legend.setCheckable(True)
        self.act_legend.setChecked(True)

    def _build_legend(self) -> None:
        """The legend / layer tree beside the canvas, in a splitter with it."""
        self.legend = QTreeView(self)
        self.legend.setModel(self.layers)
        self.legend.setHeaderHidden(True)
        self.legend.setRootIsDecorated(True)
        self.legend.setUniformRowHeights(True)
        self.legend.setIconSize(QSize(16, 16))
        self.legend.expandAll()
        self.legend.collapse(self.layers.index_of("areas"))
        self.legend.setMinimumWidth(180)
        self.act_legend.toggled.connect(self.legend.setVisible)
        self._legend_chosen = False  # until the user toggles it, the legend follows the width
        self.act_legend.triggered.connect(self.on_act_legend_triggered)

        self.splitter = QSplitter(Qt.Orientation.Horizontal, self)
        self.splitter.addWidget(self.view)
        self.splitter.addWidget(self.legend)
        self.splitter.setStretchFactor(0, 1)
        self.splitter.setStretchFactor(1, 0)
        self.splitter.setCollapsible(0, False)
        self.splitter.setSizes([900, 230])

    def _build_status(self) -> QHBoxLayout:
        """The status line: the cursor's coordinates, the note, the load's progress and Cancel."""
        self.coords = QLabel(self)
        self.coords.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        font = self.coords.font()
        font.setFamily("monospace")
        font.setStyleHint(font.StyleHint.Monospace)
        self.coords.setFont(font)
        self.coords.setMinimumWidth(self.coords.fontMetrics().horizontalAdvance("x -0000.000  y -0000.000 m  "))
        self.info = QLabel(self)
        self.info.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self._info_record: tuple[Msg | str, bool] | None = None  # the status line: (text, is an error)
        status = QHBoxLayout()
        status.setContentsMargins(6, 2, 6, 2)
        status.addWidget(self.coords)
        status.addWidget(self.info, 1)
        # a map file loads in a worker thread (kctool.ui.map.loader): progress and Cancel here
        self.loader = MapLoader(self)
        self.load_progress = QProgressBar(self)
        self.load_progress.setRange(0, 100)
        self.load_progress.setMaximumWidth(160)
        self.load_progress.hide()
        self.cancel_button = QToolButton(self)
        self.cancel_button.clicked.connect(self.loader.cancel)
        self.cancel_button.hide()
        status.addWidget(self.load_progress)
        status.addWidget(self.cancel_button)
        self.loader.started.connect(self.on_loader_started)
        self.loader.progress.connect(self.load_progress.setValue)
        self.loader.loaded.connect(self.on_loader_loaded)
        self.loader.failed.connect(self.on_loader_failed)
        self.loader.cancelled.connect(self.on_loader_cancelled)
        self.loader.finished.connect(self.on_loader_finished)
        self.view.file_opener = self.open_file  # a file dropped on the canvas loads here too
        return status

    # -- text -----------------------------------------------------------------------------------
    def on_act_legend_triggered(self, _checked: bool) -> None:
        self._legend_chosen = True

    def resizeEvent(self, event) -> None:  # noqa: N802 - Qt override
        super().resizeEvent(event)
        if not self._legend_chosen:  # a narrow dock gives the canvas all the room
            self.act_legend.setChecked(self.width() >= 760)
        # every tool reachable in a narrow dock: icons with tooltips instead of the "»" overflow
        # (the open and vehicles buttons too; the search box gives up width before anything hides)
        wide = self.width() >= 1100
        tool_style = Qt.ToolButtonStyle.ToolButtonTextBesideIcon if wide else Qt.ToolButtonStyle.ToolButtonIconOnly
        self.toolbar.setToolButtonStyle(tool_style)
        self.open_button.setToolButtonStyle(tool_style)
        self.vehicles_button.setToolButtonStyle(tool_style)
        self.search.setMinimumWidth(110 if wide else 72)

    def retranslate(self, *args: object) -> None:
        self.act_open.setText(self.tr("Open map…"))
        self.act_open.setToolTip(self.tr("Open a site map (.xmap); the arrow lists recent maps. "
                                         "A map file can also be dropped onto the canvas."))
        self.act_fit.setText(self.tr("Fit"))
        self.act_fit.setToolTip(self.tr("Show the whole map"))
        texts = {
            Tool.SELECT: (self.tr("Select"), self.tr(
                "Drag to pan, wheel or right-drag to zoom; click a point to see what it is")),
            Tool.TARGET: (self.tr("Target"), self.tr(
                "Click a point: navigation target (0x16 to a point; several clicks make a 0xAE "
                "order in click order). Shift-click adds to a path.")),
            Tool.PATH: (self.tr("Path"), self.tr(
                "Click points in order: a specified path (0x16), routed over the map between "
                "the clicks")),
            Tool.POSE: (self.tr("Pose"), self.tr(
                "Press at the vehicle's position and drag towards its heading: relocation "
                "(0x14). The middle button still pans.")),
            Tool.POINT_ON_PATH: (self.tr("Point on path"), self.tr(
                "Click a path: the nearest spot on it, heading along the path (0x16 mode 1)")),
        }
        for tool, (text, tip) in texts.items():
            self.tool_actions[tool].setText(text)
            self.tool_actions[tool].setToolTip(f"<b>{text}</b><br>{tip}")
        self.act_clear.setText(self.tr("Clear"))
        self.act_clear.setToolTip(self.tr("Clear targets, path, pose and spot ({key}; Esc is STOP)").format(
            key=CLEAR_KEY_TEXT))
        self.vehicles_button.setText(self.tr("Vehicles"))
        self.vehicles_button.setToolTip(self.tr("Watch other vehicles on the map (status only)"))
        self.search.setPlaceholderText(self.tr("Find point: id or name"))
        self.search.setToolTip(self.tr("Find a point by its id or name; Enter centres the map on it"))
        self.act_legend.setText(self.tr("Legend"))
        self.act_legend.setToolTip(self.tr("Show or hide the legend and layer switches"))
        self.layers.retranslate()
        self.recent_menu.setTitle(self.tr("Recent maps"))
        self.cancel_button.setText(self.tr("Cancel"))
        self.cancel_button.setToolTip(self.tr("Stop loading this map; the map shown stays"))
        self.load_progress.setToolTip(self.tr("Reading the map file"))
        self.on_recent_changed(self.recent.paths())
        if not self.coords.text():
            self.coords.setText(self.tr("no map"))
        if self._info_record is not None:  # the status line, again in the new language
            self._show_info(*self._info_record)

    # -- opening --------------------------------------------------------------------------------
    def open_dialog(self) -> None:
        recent = self.recent.paths()
        start = os.path.dirname(recent[0]) if recent else ""
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open site map"), start,
                                              self.tr("Site maps (*.xmap);;All files (*)"))
        if path:
            self.open_file(path)

    def open_file(self, path: str | os.PathLike[str]) -> bool:
        """Start loading a map file in the worker (progress and Cancel in the status line); the
        GUI goes on meanwhile. The outcome: `view.map_loaded`, or the reason (file and line) in
        the status line and `view.load_failed`; then `load_finished(ok)`. The map shown stays
        until the new one is read. Returns True (the load started)."""
        self.loader.load(path)
        return True

    # -- the worker's reports ---------------------------------------------------------------------
    def on_loader_started(self, path: str) -> None:
        self.load_progress.setValue(0)
        self.load_progress.show()
        self.cancel_button.show()
        self.on_message(note("MapPanel", QT_TRANSLATE_NOOP("MapPanel", "Loading {0}…"), Path(path).name))

    def on_loader_loaded(self, prepared: PreparedMap) -> None:
        self.view.load_map(prepared)  # made ready to draw in the worker: only handed to the layers here
        self.load_finished.emit(True)

    def on_loader_failed(self, reason: str) -> None:
        self.view.load_failed.emit(reason)
        self.view.message.emit(Msg.plain(reason))
        self.load_finished.emit(False)

    def on_loader_cancelled(self, path: str) -> None:
        self.on_message(note("MapPanel", QT_TRANSLATE_NOOP(
            "MapPanel", "Loading {0} cancelled; the map shown is unchanged"), Path(path).name))
        self.load_finished.emit(False)

    def on_loader_finished(self) -> None:
        if not self.loader.busy:
            self.load_progress.hide()
            self.cancel_button.hide()

    def load_map(self, source: SiteMap | str | os.PathLike[str]) -> SiteMap:
        """`MapView.load_map` (raises MapFileError)."""
        return self.view.load_map(source)

    # -- slots ----------------------------------------------------------------------------------
    def on_map_loaded(self, site: SiteMap) -> None:
        if site.path:
            self.recent.add(site.path)
        prepared = self.view.prepared  # the search list and the counts were made with the layers
        assert prepared is not None and prepared.site is site
        self.search_model.set_rows(prepared.search_rows)
        self.layers.set_counts(prepared.layer_counts())
        self.coords.setText("x —  y —")
        name = site.header.name or (Path(site.path).name if site.path else "")
        self.on_message(note("MapPanel", QT_TRANSLATE_NOOP("MapPanel", "{0}: {1} points, {2} paths, {3} areas"),
                             name, len(site.points), len(site.curves), len(site.areas)))
        self.setWindowTitle(name)

    def on_load_failed(self, reason: str) -> None:
        self._show_info(Msg.plain(reason), True)

    def on_message(self, text: Msg | str) -> None:
        """The status line: a `Msg` is shown again in a new language, a plain str as it is."""
        self._show_info(text, False)

    def _show_info(self, text: Msg | str, error: bool) -> None:
        self._info_record = (text, error)
        shown = render(text)
        self.info.setStyleSheet("color: #e5484d;" if error else "")
        self.info.setText(shown)
        self.info.setToolTip(shown)

    def on_cursor_moved(self, x: float, y: float) -> None:
        self.coords.setText(f"x {x:9.3f}  y {y:9.3f} m")
        what = self.view.describe(x, y)
        if what:
            self.on_message(what)

    def on_tool_triggered(self, action: QAction) -> None:
        self.view.set_tool(Tool(action.data()))

    def on_tool_changed(self, value: str) -> None:
        act = self.tool_actions[Tool(value)]
        if not act.isChecked():
            act.setChecked(True)

    def on_layer_toggled(self, key: str, visible: bool) -> None:
        self.view.set_layer_visible(key, visible)

    def on_recent_changed(self, paths: list[str]) -> None:
        self.recent_menu.clear()
        self.recent_menu.setToolTipsVisible(True)
        for path in paths:
            missing = self.recent.missing(path)
            name = Path(path).name or path
            act = self.recent_menu.addAction(self.tr("{0} (not found)").format(name) if missing else name)
            tip = self.tr("{0}: the file is not there (any more)").format(path) if missing else path
            act.setToolTip(tip)
            act.setStatusTip(tip)
            act.setEnabled(not missing)
            act.triggered.connect(lambda _=False, p=path: self.open_file(p))
        problems = self.recent.problems()
        if problems:  # entries of a damaged list: named with their reason, dropped (as the presets dock does)
            act = self.recent_menu.addAction(self.tr("{n} entries could not be read").format(n=len(problems)))
            act.setToolTip("\n".join(problems[:20]))
            act.setEnabled(False)
        if paths:
            self.recent_menu.addSeparator()
            self.recent_menu.addAction(self.tr("Clear list"), self.recent.clear)
        else:
            act = self.recent_menu.addAction(self.tr("(no recent maps)"))
            act.setEnabled(False)

    def on_search_return_pressed(self) -> None:
        point = self.view.find_point(self.search.text())
        if point is None:
            self.on_message(note("MapPanel", QT_TRANSLATE_NOOP("MapPanel", "No point matches “{0}”"),
                                 self.search.text()))
            return
        self.view.centre_on_point(point.id)
        self.on_message(self.view.describe(point.x, point.y))

    def on_completer_activated(self, index: QModelIndex) -> None:
        pid = index.data(Qt.ItemDataRole.UserRole)
        if pid is not None and self.view.centre_on_point(int(pid)):
            p = self.view.site.points_by_id[int(pid)]
            self.on_message(self.view.describe(p.x, p.y))

    def on_trail_timer(self) -> None:
        if self.view.vehicle_ids():
            self.view.refresh_trails()


class MapDock(QDockWidget):
    """The map as a dock widget (object name ``map_dock`` for saveState/restoreState).
    `view` is the `MapView` (signals, vehicles, picking); `panel` the `MapPanel`."""

    def __init__(self, parent: QWidget | None = None, *, qsettings: QSettings | None = None,
                 theme: str = "dark", clock: Callable[[], float] = time.monotonic) -> None:
        super().__init__(parent)
        self.setObjectName("map_dock")
        self.panel = MapPanel(self, qsettings=qsettings, theme=theme, clock=clock)
        self.view = self.panel.view
        self.setWidget(self.panel)
        self.setAllowedAreas(Qt.DockWidgetArea.AllDockWidgetAreas)
        from kctool.ui.i18n import language

        language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *args: object) -> None:
        self.setWindowTitle(self.tr("Site map"))

    def load_map(self, source: SiteMap | str | os.PathLike[str]) -> SiteMap:
        return self.view.load_map(source)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt override
        return QSize(900, 640)


__all__ = ["MapDock", "MapPanel"]
