"""The main window: command list | workbench | presets, the STOP button, menus and layout memory.

It composes its parts: the menu bar is `kctool.ui.window_menus.WindowMenus`, the status-bar line
kept as its record `kctool.ui.window_status.StatusLine`, the dock layouts per workspace
`kctool.ui.workspaces.Workspaces`.

Public API for the session wiring (the lead's `session_bridge`)::

    Signals
        send_requested(object, dict)    Send / Ctrl+Enter: (Command, request body)
        repeat_changed(bool, int)       the Repeat toggle: (enabled, interval ms)
        stop_requested()                STOP button, Esc or F12 — always enabled
        command_changed(object)         the selected Command (or None)

    Methods
        show_sending(command, sequence=None)    reply panel: waiting
        show_reply(packet, rtt_ms=None)         reply panel: a decoded reply
        show_timeout(command, after_ms, attempts=1)
        show_failure(command, message)          not sent (socket error …)
        set_connection_widget(widget)           fills the connection slot of the top toolbar
        set_dock_widget(key, widget)            fills the "traffic_log" or "map" dock (and shows it)
        add_dock(key, title, widget, area)      any further dock, with its state remembered
        set_connected(connected, reason="")     gates Send for every command
        set_armed(armed, reason="", effects=None)  gates Send for Effect.MOTION (or `effects`) commands
        set_preview_header(sequence=, auth_code=)
        current_command(), current_body(), current_request() -> (Command, body) | None
        select_command(command_or_code, body=None), load_preset(preset) -> list[Dropped]
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, Signal
from PySide6.QtGui import QCloseEvent, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QDockWidget, QLabel, QMainWindow, QPushButton, QSizePolicy, QToolBar, QWidget,
)

from kctool.presets import Dropped, Preset, PresetStore, resolve
from kctool.protocol import REGISTRY
from kctool.protocol.codec import Packet
from kctool.protocol.registry import Command
from kctool.ui import i18n
from kctool.ui.commands.view import CommandTree
from kctool.ui.live_text import Msg
from kctool.ui.presets.dock import PresetsPanel
from kctool.ui.settings import LAYOUT_VERSION, Settings
from kctool.ui.stopkeys import StopKeyFilter
from kctool.ui.window_menus import WindowMenus
from kctool.ui.window_status import StatusLine
from kctool.ui.workbench import Workbench
from kctool.ui.workspaces import Workspaces

STATE_KEY = f"window/state_v{LAYOUT_VERSION}"
#: STOP: Esc is the reflex, F12 is never taken by an input widget; both work in every window and
#: dialog (kctool.ui.stopkeys)
STOP_SHORTCUTS = ("Esc", "F12")
PLACEHOLDER_DOCKS = ("traffic_log", "map")


class MainWindow(QMainWindow):
    send_requested = Signal(object, dict)
    repeat_changed = Signal(bool, int)
    stop_requested = Signal()
    command_changed = Signal(object)

    def __init__(self, settings: Settings | None = None, store: PresetStore | None = None,
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.settings = settings or Settings()
        if store is None:
            root = self.settings.get("presets/root")
            store = PresetStore(root or None)
        self.store = store
        self.setObjectName("MainWindow")
        self.setDockOptions(QMainWindow.DockOption.AnimatedDocks | QMainWindow.DockOption.AllowTabbedDocks)
        self.docks: dict[str, QDockWidget] = {}
        self._dock_titles: dict[str, callable] = {}
        self._selecting = False

        self.workbench = Workbench()
        self.workbench.send_requested.connect(self.send_requested)
        self.workbench.repeat_changed.connect(self.repeat_changed)
        self.workbench.command_picked.connect(self.select_command)  # Drive's picker
        self.workbench.interval_spin.setValue(self.settings.get("send/repeat_interval_ms"))
        self.setCentralWidget(self.workbench)

        self.command_tree = CommandTree()
        self.command_tree.command_selected.connect(self.on_command_tree_command_selected)
        self.presets = PresetsPanel(self.store)
        self.presets.set_current_provider(self.current_request)
        self.presets.preset_activated.connect(self.on_presets_preset_activated)
        self.presets.message.connect(self.on_presets_message)

        self._build_toolbar()
        self.add_dock("commands", lambda: self.tr("Commands"), self.command_tree, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.add_dock("presets", lambda: self.tr("Presets"), self.presets, Qt.DockWidgetArea.RightDockWidgetArea)
        self._add_placeholder_docks()
        self.workspaces = Workspaces(self, self.settings)
        menus = self.menus = WindowMenus(self)
        # the entries other parts reach: the support bundle and the simulator add to Help
        self.file_menu, self.help_menu, self.about_action = menus.file_menu, menus.help_menu, menus.about_action
        self.reset_layout_action, self.language_actions = menus.reset_layout_action, menus.language_actions
        self._build_shortcuts()
        self.status_line = StatusLine(self.statusBar())
        self.status_label = QLabel()
        self.statusBar().addPermanentWidget(self.status_label)
        self.resize(1280, 720)  # designed for a 13-inch laptop first; it grows
        self._default_state = self.saveState(LAYOUT_VERSION)
        self._default_splitters = (self.workbench.main_splitter.saveState(),
                                   self.workbench.right_splitter.saveState())
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self.restore_layout()
        last = REGISTRY.get(0x17)
        key = self.settings.get("workbench/last_command")
        last = next((c for c in REGISTRY if c.key == key), last)
        self.select_command(last)

    # construction -----------------------------------------------------------------------------

    def _build_toolbar(self) -> None:
        tb = QToolBar()
        tb.setObjectName("top_toolbar")
        tb.setMovable(False)
        tb.setFloatable(False)
        tb.toggleViewAction().setVisible(False)
        tb.setContextMenuPolicy(Qt.ContextMenuPolicy.PreventContextMenu)
        self.connection_placeholder = QLabel()
        self.connection_placeholder.setObjectName("dimLabel")
        self.connection_placeholder.setContentsMargins(8, 0, 8, 0)
        self._connection_action = tb.addWidget(self.connection_placeholder)
        spacer = QWidget()
        spacer.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Preferred)
        tb.addWidget(spacer)
        self.stop_button = QPushButton()
        self.stop_button.setObjectName("stopButton")
        self.stop_button.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.stop_button.setMinimumSize(132, 40)
        self.stop_button.clicked.connect(self.on_stop_button_clicked)
        tb.addWidget(self.stop_button)
        self.top_toolbar = tb
        self.addToolBar(Qt.ToolBarArea.TopToolBarArea, tb)

    def _add_placeholder_docks(self) -> None:
        """The traffic log and map docks, holding a placeholder until their widgets are set."""
        for key, title in (("traffic_log", lambda: self.tr("Traffic log")), ("map", lambda: self.tr("Map"))):
            ph = QLabel()
            ph.setObjectName("dimLabel")
            ph.setAlignment(Qt.AlignmentFlag.AlignCenter)
            area = Qt.DockWidgetArea.BottomDockWidgetArea if key == "traffic_log" else Qt.DockWidgetArea.RightDockWidgetArea
            dock = self.add_dock(key, title, ph, area)
            dock.hide()
        self._placeholders = {k: self.docks[k].widget() for k in PLACEHOLDER_DOCKS}

    def _build_shortcuts(self) -> None:
        # STOP keys: an application-wide filter, so they work in every window and modal dialog
        self.stop_keys = StopKeyFilter(self.on_stop_button_clicked, self)
        self.send_shortcuts = []
        for key in ("Ctrl+Return", "Ctrl+Enter"):
            sc = QShortcut(QKeySequence(key), self)
            sc.setContext(Qt.ShortcutContext.WindowShortcut)
            sc.activated.connect(self.workbench.send)
            self.send_shortcuts.append(sc)
        sc = QShortcut(QKeySequence("Ctrl+F"), self)
        sc.activated.connect(self.on_find_shortcut_activated)
        self.find_shortcut = sc

    def add_dock(self, key: str, title, widget: QWidget,
                 area: Qt.DockWidgetArea = Qt.DockWidgetArea.RightDockWidgetArea) -> QDockWidget:
        """A dock whose visibility and place are remembered under `key` (its objectName).

        `title` is a string or a callable returning the (translated) title."""
        dock = QDockWidget()
        dock.setObjectName(f"dock_{key}")
        dock.setWidget(widget)
        dock.setFeatures(QDockWidget.DockWidgetFeature.DockWidgetMovable
                         | QDockWidget.DockWidgetFeature.DockWidgetFloatable
                         | QDockWidget.DockWidgetFeature.DockWidgetClosable)
        self._dock_titles[key] = title if callable(title) else (lambda t=title: t)
        dock.setWindowTitle(self._dock_titles[key]())
        self.addDockWidget(area, dock)
        self.docks[key] = dock
        if hasattr(self, "menus"):
            self.menus.add_dock_toggle(dock)
        if getattr(self, "_layout_restored", None) is not None:  # added after the window was built
            self.workspaces.on_dock_added(key)
        return dock

    def set_dock_widget(self, key: str, widget: QWidget) -> QDockWidget:
        """Put `widget` into the reserved dock `key` ("traffic_log", "map") and show it."""
        dock = self.docks[key]
        old = dock.widget()
        dock.setWidget(widget)
        if old is not None and old is not widget:
            old.deleteLater()
        self._placeholders.pop(key, None)
        if getattr(self, "_layout_restored", None) is not None:
            self.workspaces.on_dock_added(key)  # shown where its workspace wants it
        else:
            dock.show()
        return dock

    def set_connection_widget(self, widget: QWidget) -> None:
        """Fill the connection slot at the left of the top toolbar (the STOP button stays right)."""
        tb = self.top_toolbar
        before = self._connection_action
        self._connection_action = tb.insertWidget(before, widget)
        tb.removeAction(before)
        self.connection_placeholder = None

    # public API -------------------------------------------------------------------------------

    def current_command(self) -> Command | None:
        return self.workbench.command()

    def current_body(self) -> dict:
        return self.workbench.body()

    def current_request(self) -> tuple[Command, dict] | None:
        cmd = self.workbench.command()
        return None if cmd is None else (cmd, self.workbench.body())

    def select_command(self, command: Command | int | None, body: dict | None = None) -> None:
        if isinstance(command, int):
            command = REGISTRY.get(command)
        self._selecting = True
        try:
            if command is not None:
                self.command_tree.select_command(command)
        finally:
            self._selecting = False
        self.workbench.set_command(command, body)
        self.command_changed.emit(command)

    def load_preset(self, preset: Preset) -> list[Dropped]:
        """Fill the form from `preset`; returns (and shows) what no longer fits the protocol."""
        res = resolve(preset)
        if res.command is None:
            self.workbench.notice.show_notice(
                self.tr("Preset “{name}” cannot be loaded: {why}").format(
                    name=preset.name, why="; ".join(str(d) for d in res.dropped)), "error")
            return res.dropped
        self.select_command(res.command, res.body)
        self._show_dropped_values(preset, res.dropped)
        if res.dropped:
            items = "".join(f"<li>{_esc(str(d))}</li>" for d in res.dropped[:8])
            more = "" if len(res.dropped) <= 8 else f"<li>… +{len(res.dropped) - 8}</li>"
            self.workbench.notice.show_notice(
                self.tr("Preset “{name}” loaded; {n} value(s) no longer fit: they are marked in the "
                        "form and block Send until fixed:").format(name=_esc(preset.name), n=len(res.dropped))
                + f"<ul style='margin:2px 0 0 -20px'>{items}{more}</ul>", "warning")
        self.show_status(Msg("MainWindow", QT_TRANSLATE_NOOP("MainWindow", "Loaded preset “{name}”"),
                             name=preset.name), 5000)
        return res.dropped

    def _show_dropped_values(self, preset: Preset, dropped: list[Dropped]) -> None:
        """Put what the preset stored but no longer fits back into its field, where it is marked
        with its reason and blocks Send — never a default sent in its place unseen."""
        form = self.workbench.form
        for d in dropped:
            raw = _json_at(preset.body, d.path)
            if raw is _MISSING or isinstance(raw, (dict, list)):
                continue
            ed = form.locate(d.path, True)
            if ed is not None and getattr(ed, "kc_path", None) is not None and hasattr(ed, "set_value") \
                    and not hasattr(ed, "row_count"):
                ed.set_value(raw)

    def show_sending(self, command: Command, sequence: int | None = None) -> None:
        self.workbench.reply_panel.show_sending(command, sequence)

    def show_reply(self, packet: Packet, rtt_ms: float | None = None) -> None:
        self.workbench.reply_panel.show_reply(packet, rtt_ms)

    def show_timeout(self, command: Command, after_ms: float, attempts: int = 1) -> None:
        self.workbench.reply_panel.show_timeout(command, after_ms, attempts)

    def show_failure(self, command: Command | None, message: str) -> None:
        self.workbench.reply_panel.show_failure(command, message)

    def set_connected(self, connected: bool, reason: str = "") -> None:
        self.workbench.set_connected(connected, reason)

    def set_armed(self, armed: bool, reason: str = "", effects=None) -> None:
        """`effects`: the command effects arming gates (default: Effect.MOTION; the controller
        passes MOTION and WRITE)."""
        self.workbench.set_armed(armed, reason, effects)

    def set_preview_header(self, *, sequence: int | None = None, auth_code: bytes | None = None) -> None:
        self.workbench.set_preview_header(sequence=sequence, auth_code=auth_code)

    def set_language(self, code: str) -> None:
        self.settings.set("ui/language", code)
        i18n.set_language(code)

    # layout memory ----------------------------------------------------------------------------

    def restore_layout(self) -> None:
        geo = self.settings.get("window/geometry")
        if geo is not None:
            self.restoreGeometry(geo)
        state = self.settings.get(self.workspaces._key(self.workspaces.current))
        for key, splitter in (("workbench/splitter_main", self.workbench.main_splitter),
                              ("workbench/splitter_right", self.workbench.right_splitter)):
            s = self.settings.get(key)
            if s is not None:
                splitter.restoreState(s)
        self._layout_restored = state is not None
        if state is None:
            self._default_proportions()
        self.workspaces.apply()

    def _default_proportions(self) -> None:
        right = 560 if self.docks["map"].widget() is not None and "map" not in self._placeholders else 210
        self.resizeDocks([self.docks["commands"], self.docks["presets"]], [240, right], Qt.Orientation.Horizontal)
        if right > 210:  # the site map wants most of the right column; presets keep a strip
            self.resizeDocks([self.docks["presets"], self.docks["map"]], [170, 700], Qt.Orientation.Vertical)
        self.workbench.default_sizes()

    def save_layout(self) -> None:
        self.settings.set("window/geometry", self.saveGeometry())
        self.workspaces.save()
        main, right = self.workbench.splitter_states()
        self.settings.set("workbench/splitter_main", main)
        self.settings.set("workbench/splitter_right", right)
        cmd = self.current_command()
        if cmd is not None:
            self.settings.set("workbench/last_command", cmd.key)
        self.settings.set("send/repeat_interval_ms", self.workbench.interval_spin.value())
        self.settings.sync()

    def reset_layout(self) -> None:
        """View → Reset layout: the current workspace as on first start — every dock of it shown."""
        self.workspaces.reset()
        self.workbench.default_sizes()  # side by side, the reply tree ≥ 15 rows; stacked in Drive

    def closeEvent(self, event: QCloseEvent) -> None:
        self.save_layout()
        super().closeEvent(event)

    # translation ------------------------------------------------------------------------------

    def show_status(self, text: Msg | str, timeout_ms: int = 0) -> None:
        """A status-bar line kept as its record (a `Msg`): a language switch shows it again in the
        new language, for the time it has left (`StatusLine`)."""
        self.status_line.show(text, timeout_ms)

    def retranslate(self, *_args) -> None:
        # a status line kept as a record is shown in the new language; a plain one goes
        # (owners that can re-write theirs: STOP's outcome)
        self.status_line.retranslate()
        self.setWindowTitle(self.tr("kctool — MRC workbench (UDP 2.0)"))
        for key, dock in self.docks.items():
            dock.setWindowTitle(self._dock_titles[key]())
        if self.connection_placeholder is not None:
            self.connection_placeholder.setText(self.tr("Not connected — the connection bar goes here"))
        for key, ph in self._placeholders.items():
            ph.setText(self.tr("Not available yet"))
        self.stop_button.setText(self.tr("STOP"))
        self.stop_button.setToolTip(self.tr("Stop the vehicle now (Esc or F12). Always enabled; "
                                            "also ends Repeat."))
        self.menus.retranslate()
        self.workspaces.retranslate()
        self.status_label.setText(i18n.language_name(i18n.lang()))

    # slots ------------------------------------------------------------------------------------

    def on_command_tree_command_selected(self, command: Command) -> None:
        if self._selecting or command is self.workbench.command():
            return
        self.workbench.set_command(command)
        self.command_changed.emit(command)

    def on_presets_preset_activated(self, preset: Preset) -> None:
        self.load_preset(preset)

    def on_presets_message(self, text) -> None:
        self.show_status(text, 5000)  # a Msg follows a language switch

    def on_stop_button_clicked(self) -> None:
        self.workbench.stop_repeat()
        self.show_status(Msg("MainWindow", QT_TRANSLATE_NOOP("MainWindow", "STOP requested")))  # what was sent replaces it
        self.stop_requested.emit()

    def on_find_shortcut_activated(self) -> None:
        self.docks["commands"].show()
        self.command_tree.filter_edit.setFocus()
        self.command_tree.filter_edit.selectAll()

    def on_about_action_triggered(self) -> None:
        from kctool.ui.support.about import AboutDialog  # version, build, Qt/Python, licences

        self.about_dialog = AboutDialog(self)
        self.about_dialog.open()


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


_MISSING = object()


def _json_at(body, path: str):
    """The value a preset's JSON body stores at a codec path, or _MISSING."""
    from kctool.protocol.fieldpath import parse_path

    try:
        parts = parse_path(path)
    except Exception:  # noqa: BLE001 - "command", "body": no field path
        return _MISSING
    cur = body
    for part in parts:
        if isinstance(part, int) and isinstance(cur, list) and 0 <= part < len(cur):
            cur = cur[part]
        elif isinstance(part, str) and isinstance(cur, dict) and part in cur:
            cur = cur[part]
        else:
            return _MISSING
    return cur
