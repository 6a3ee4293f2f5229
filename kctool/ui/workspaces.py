"""Workspaces: one window, five jobs — Commands, Drive, Tasks, Traffic, Checklists (Ctrl+1 … Ctrl+5).

Each workspace is a dock layout of the same main window, so all of them share one connection,
one session and one STOP. Switching saves the layout the engineer left (which docks, where, how
big, and whether the command workbench in the middle is shown) and restores the one of the
workspace chosen; View ▸ Reset layout puts the current workspace back to its default, in which
every dock that belongs to it is visible.

`DEFAULTS` is the one declaration of the default layouts, designed for 1280×720 first. A dock
added later through `MainWindow.add_dock` (the plots, events and checklists docks of other
parts) joins the workspace `DOCK_HOME` names for it, else Commands, at the bottom.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from PySide6.QtCore import QCoreApplication, QT_TRANSLATE_NOOP, Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QMainWindow, QTabBar

L, R, B = Qt.DockWidgetArea.LeftDockWidgetArea, Qt.DockWidgetArea.RightDockWidgetArea, \
    Qt.DockWidgetArea.BottomDockWidgetArea


@dataclass(frozen=True)
class Layout:
    """A workspace's default: the workbench (central widget) shown or not; docks per area, the
    first of each group shown, the others tabbed behind it; `sizes` share of the width/height."""

    title: str
    central: bool
    areas: tuple[tuple[Qt.DockWidgetArea, tuple[str, ...]], ...]
    widths: dict[str, float] = field(default_factory=dict)  # share of the window width
    heights: dict[str, float] = field(default_factory=dict)  # share of the window height
    # the workbench stacked (form and Send over the reply, the request bytes a tab beside it)
    compact: bool = False


WORKSPACES = ("commands", "drive", "tasks", "traffic", "checklists")
DEFAULTS: dict[str, Layout] = {
    "commands": Layout(QT_TRANSLATE_NOOP("Workspaces", "Commands"), True,
                       ((L, ("commands", "presets")),), widths={"commands": 0.2}),
    # the map large beside the drive form and its reply; the events and plots tabbed under the
    # map, not under the workbench, where they took the reply's height at 1280×720 (and not
    # behind the map: the map, whose 0xAF subscription feeds them, stays shown)
    "drive": Layout(QT_TRANSLATE_NOOP("Workspaces", "Drive"), True,
                    ((R, ("map",)), (R, ("events", "plots"))),
                    widths={"map": 0.55}, heights={"events": 0.22}, compact=True),
    "tasks": Layout(QT_TRANSLATE_NOOP("Workspaces", "Tasks"), False,
                    ((L, ("tasks", "checklists")), (R, ("map",))), widths={"tasks": 0.64}),
    "traffic": Layout(QT_TRANSLATE_NOOP("Workspaces", "Traffic"), False,
                      ((L, ("traffic_log",)),)),
    # a run beside the form its steps open ("send this by hand") and the vehicle on the map: the
    # run the window's full height at the left (under the workbench, whose minimum height wins,
    # the list kept 2-5 rows at 1280×720), the workbench stacked between it and the map
    "checklists": Layout(QT_TRANSLATE_NOOP("Workspaces", "Checklists"), True,
                         ((L, ("checklists",)), (R, ("map",))),
                         widths={"checklists": 0.38, "map": 0.27}, compact=True),
}
#: docks added by other parts, and the workspace they belong to
DOCK_HOME = {"plots": "drive", "events": "drive", "checklists": "tasks"}


def _tr(text: str) -> str:
    return QCoreApplication.translate("Workspaces", text)


class Workspaces:
    """The window's workspaces: `switch(name)`, `reset()`, `save()`; the tab bar in the menu
    bar's corner and the View ▸ Workspace actions (Ctrl+1 … Ctrl+5)."""

    def __init__(self, window: QMainWindow, settings) -> None:
        self.window = window
        self.settings = settings
        self.current = settings.get("workspace/current") or "commands"
        if self.current not in WORKSPACES:
            self.current = "commands"
        self._applying = False
        self.tabs = QTabBar()
        self.tabs.setObjectName("workspaceTabs")
        self.tabs.setDrawBase(False)
        self.tabs.setExpanding(False)
        for _ in WORKSPACES:
            self.tabs.addTab("")
        self.tabs.setCurrentIndex(WORKSPACES.index(self.current))
        self.tabs.currentChanged.connect(self.on_tabs_currentChanged)
        self.group = QActionGroup(window)
        self.actions: dict[str, QAction] = {}
        for i, name in enumerate(WORKSPACES, start=1):
            a = QAction(window, checkable=True)
            a.setShortcut(QKeySequence(f"Ctrl+{i}"))
            a.setShortcutContext(Qt.ShortcutContext.ApplicationShortcut)
            a.setChecked(name == self.current)
            a.triggered.connect(lambda _c=False, n=name: self.switch(n))
            self.group.addAction(a)
            window.addAction(a)
            self.actions[name] = a
        self.retranslate()

    # names ------------------------------------------------------------------------------------
    def members(self, name: str) -> list[str]:
        """The docks of workspace `name` that exist (declared ones, then those homed there)."""
        docks = self.window.docks
        keys = [k for _area, group in DEFAULTS[name].areas for k in group if k in docks]
        extra = [k for k in docks if k not in {k2 for lay in DEFAULTS.values() for _a, g in lay.areas for k2 in g}
                 and DOCK_HOME.get(k, "commands") == name]
        return keys + extra

    def retranslate(self) -> None:
        for i, name in enumerate(WORKSPACES):
            title = _tr(DEFAULTS[name].title)
            self.tabs.setTabText(i, title)
            self.tabs.setTabToolTip(i, QCoreApplication.translate("Workspaces", "Workspace “{name}” (Ctrl+{n}): its own dock layout; the connection and STOP are shared").format(name=title, n=i + 1))
            self.actions[name].setText(f"{title}\tCtrl+{i + 1}")

    # switching --------------------------------------------------------------------------------
    def _key(self, name: str) -> str:
        from kctool.ui.settings import LAYOUT_VERSION

        return f"workspace/{name}/state_v{LAYOUT_VERSION}"

    def save(self) -> None:
        """Remember the current workspace's layout (on a switch and on close)."""
        w = self.window
        self.settings.set(self._key(self.current), w.saveState(self._version()))
        self.settings.set(f"workspace/{self.current}/central", w.centralWidget().isVisibleTo(w))
        self.settings.set("workspace/current", self.current)

    @staticmethod
    def _version() -> int:
        from kctool.ui.settings import LAYOUT_VERSION

        return LAYOUT_VERSION

    def switch(self, name: str) -> None:
        if name not in WORKSPACES:
            raise ValueError(f"no workspace {name!r}")
        if name != self.current:
            self.save()
            self.current = name
        self.apply()

    def _workbench_mode(self) -> None:
        bench = getattr(self.window, "workbench", None)
        if bench is not None and hasattr(bench, "set_compact"):
            bench.set_compact(DEFAULTS[self.current].compact)

    def apply(self) -> None:
        """Show the current workspace: its saved layout, else its default."""
        state = self.settings.get(self._key(self.current))
        self._sync_controls()
        self._workbench_mode()
        size = self.window.size()
        if state is None or not self._restore(state):
            self.reset()
        elif self.window.size() != size and not self.window.isMaximized() and not self.window.isFullScreen():
            self.window.resize(size)

    def _restore(self, state) -> bool:
        w = self.window
        self._applying = True
        try:
            ok = w.restoreState(state, self._version())
            if ok:
                central = self.settings.get(f"workspace/{self.current}/central")
                w.centralWidget().setVisible(DEFAULTS[self.current].central if central is None else bool(central))
                # a dock added since (a new part) that belongs here is shown
                for key in self.members(self.current):
                    if not w.restoreDockWidget(w.docks[key]) and w.docks[key].isHidden():
                        w.docks[key].show()
            return ok
        finally:
            self._applying = False

    def reset(self) -> None:
        """The current workspace's default layout: every dock of it visible, the rest hidden."""
        w = self.window
        lay = DEFAULTS[self.current]
        members = self.members(self.current)
        size = w.size()
        self._workbench_mode()
        self._applying = True
        try:
            for key, dock in w.docks.items():
                dock.setFloating(False)
                if key not in members:
                    dock.hide()
            placed: dict[str, Qt.DockWidgetArea] = {}
            for area, group in lay.areas:
                present = [k for k in group if k in w.docks]
                first = None
                for key in present:
                    dock = w.docks[key]
                    w.addDockWidget(area, dock)
                    dock.show()
                    placed[key] = area
                    if first is None:
                        first = dock
                    else:
                        w.tabifyDockWidget(first, dock)
                if first is not None:
                    first.raise_()
            extra = [k for k in members if k not in placed]
            first = None
            for key in extra:
                dock = w.docks[key]
                w.addDockWidget(B, dock)
                dock.show()
                if first is None:
                    first = dock
                else:
                    w.tabifyDockWidget(first, dock)
            w.centralWidget().setVisible(lay.central)
            w.layout().activate()
            if w.size() != size and not w.isMaximized() and not w.isFullScreen():
                w.resize(size)  # a dock moved to a side brings its own width: the window keeps its size
            self._sizes(lay)
        finally:
            self._applying = False
        self._sync_controls()

    def _sizes(self, lay: Layout) -> None:
        w = self.window
        width, height = max(w.width(), 800), max(w.height(), 500)
        hd = [(w.docks[k], int(width * share)) for k, share in lay.widths.items() if k in w.docks]
        if hd:
            w.resizeDocks([d for d, _ in hd], [s for _, s in hd], Qt.Orientation.Horizontal)
        vd = [(w.docks[k], int(height * share)) for k, share in lay.heights.items() if k in w.docks]
        if vd:
            w.resizeDocks([d for d, _ in vd], [s for _, s in vd], Qt.Orientation.Vertical)

    def on_dock_added(self, key: str) -> None:
        """A part added a dock after the window was built: place it as its workspace wants."""
        if self._applying:
            return
        if key in self.members(self.current):
            self.apply()
        else:
            self.window.docks[key].hide()

    def _sync_controls(self) -> None:
        i = WORKSPACES.index(self.current)
        if self.tabs.currentIndex() != i:
            self.tabs.blockSignals(True)
            self.tabs.setCurrentIndex(i)
            self.tabs.blockSignals(False)
        self.actions[self.current].setChecked(True)

    def on_tabs_currentChanged(self, index: int) -> None:
        if 0 <= index < len(WORKSPACES):
            self.switch(WORKSPACES[index])
