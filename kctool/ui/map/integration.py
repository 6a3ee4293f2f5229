"""The map dock wired into the main window and the session: picks fill request forms, replies
move the vehicles, and a live status source keeps the pose current while the map is shown.

The controller calls, once its bridge exists::

    self.map = attach_map(window, self.bridge, site=server.sim.site.site if server else None,
                          vehicle_id=profile.name)
    self.profile_changed.connect(self.map.on_profile_changed)      # after bridge.set_profile
    self.simulator_changed.connect(self.map.on_simulator_changed)  # loads the simulator's map
    # and, with window.set_connected(...):  self.map.set_connected(connected)

Picking never sends: a pick selects the command in the window and fills its form (the live hex
view follows at once); the user presses Send.

=================  =============================================================================
Target tool        form 0xAE: the point is appended to the order (route from its last point
                   over the map graph); any other form: 0x16 to that point, keeping the 0x16
                   form's traffic management, speed factor, forbidden paths, stop-at-next-point
Path tool          0x16 specified path (the routed point list, start and end included)
Pose tool          0x14 relocation (position at the press, heading of the drag)
Point on path      0x16 mode 1 (the spot on the curve, heading along it)
=================  =============================================================================

Live status: every reply or push the bridge hands over with 0x15, 0x17, 0x1D or 0xAF goes to
`MapView.apply_status` (whoever asked for it). While the window's map dock is visible and
the vehicle is connected, `VehicleFeed` also keeps a source of its own running: a 0xB1
subscription to 0xAF every 200 ms (renewed by the session core) plus 0x1D once a second (the
route of a 0x16 navigation is not in 0xAF); if the controller refuses the subscription, leaves
it unanswered or pushes nothing for `NO_PUSH_S`, it polls 0x17 + 0x1D at 2.5 Hz instead, and
goes back to the pushes if they start arriving. All of it is tagged ``("map", …)``, so a reply
panel that shows only its own exchanges ignores it.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Hashable
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QTimer, Signal
from PySide6.QtWidgets import QDockWidget, QWidget

from kctool.maps import RouteError, SiteMap
from kctool.tasks import targets
from kctool.ui.live_text import Msg, render
from kctool.ui.map import formfill
from kctool.ui.map.dock import MapDock
from kctool.ui.map.notes import note
from kctool.ui.map.status import AGV_STATUS, NAVIGATE_STATUS, RUN_STATUS, STATUS_COMMANDS, read_status
from kctool.ui.map.view import MapView

NAVIGATE, RELOCATE, ORDER, SUBSCRIBE = 0x16, 0x14, 0xAE, 0xB1

#: 0xAF push interval asked for (ms) and the subscription's duration (ms; the session renews
#: it at 60 %). A short duration means a crashed tool stops the pushes soon.
PUSH_INTERVAL_MS = 200
PUSH_DURATION_MS = 10_000
#: no push for this long (s) after subscribing or since the last one: poll instead
NO_PUSH_S = 2.0
#: polling period (ms) when there are no pushes: 0x17 + 0x1D each time (2.5 Hz)
POLL_MS = 400
#: 0x1D period (ms) alongside the pushes, for the route
ROUTE_POLL_MS = 1000
#: how often (ms) the push watchdog looks
WATCH_MS = 250

LIVE_OFF, LIVE_SUBSCRIPTION, LIVE_POLLING = "off", "subscription", "polling"


class VehicleFeed(QObject):
    """One vehicle on the map, fed by one bridge: its replies and pushes move the marker, and
    the live status source runs while `active` (map shown and connected).

    Signals:
        live_mode_changed(str): "off", "subscription" or "polling".
    """

    live_mode_changed = Signal(str)

    def __init__(self, view: MapView, bridge: Any, vehicle_id: Hashable, *, live: bool = True,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.view = view
        self.bridge = bridge
        self.vehicle_id = vehicle_id
        self.live = live
        self._visible = False
        self._connected = True
        self._mode = LIVE_OFF
        self._sub: Any = None
        self._sub_started = 0.0
        self._last_push: float | None = None
        self._polls: list[Any] = []
        self._route_from: int | None = None  # the command whose route is drawn (0x1D or 0xAF)
        self._wired = False
        self.tag_live = ("map", "live", vehicle_id)
        self.tag_poll = ("map", "poll", vehicle_id)

        self._poll_timer = QTimer(self)
        self._poll_timer.setInterval(POLL_MS)
        self._poll_timer.timeout.connect(self.on_poll_timer_timeout)
        self._route_timer = QTimer(self)
        self._route_timer.setInterval(ROUTE_POLL_MS)
        self._route_timer.timeout.connect(self.on_route_timer_timeout)
        self._watch_timer = QTimer(self)
        self._watch_timer.setInterval(WATCH_MS)
        self._watch_timer.timeout.connect(self.on_watch_timer_timeout)
        self._connect_bridge()

    # -- state ----------------------------------------------------------------------------------
    @property
    def live_mode(self) -> str:
        return self._mode

    @property
    def subscription(self) -> Any:
        """The session's `Subscription` while one is held, else None."""
        return self._sub

    @property
    def active(self) -> bool:
        return self.live and self._visible and self._connected and self.bridge is not None

    def set_visible(self, visible: bool) -> None:
        self._visible = bool(visible)
        self._update()

    def set_connected(self, connected: bool) -> None:
        self._connected = bool(connected)
        self._update()

    def set_live(self, live: bool) -> None:
        self.live = bool(live)
        self._update()

    def set_bridge(self, bridge: Any) -> None:
        """Feed from another bridge (None: none); the live source starts over."""
        self.stop()
        self._disconnect_bridge()
        self.bridge = bridge
        self._connect_bridge()
        self._update()

    def restart(self, *, forget: bool = False) -> None:
        """Start the live source over (e.g. after the bridge's profile changed). `forget`: the
        session that held the subscription is gone, so do not unsubscribe through it."""
        if forget:
            self._sub = None
            self._polls = []
        self.stop()
        self._update()

    def reset_vehicle(self) -> None:
        """Take the marker, its trail and route off the map (it reappears with the next pose)."""
        self.view.remove_vehicle(self.vehicle_id)
        self._route_from = None

    def stop(self) -> None:
        """Stop the live source: timers off, the subscription cancelled, queued polls dropped."""
        for t in (self._poll_timer, self._route_timer, self._watch_timer):
            t.stop()
        if self._sub is not None and self.bridge is not None and getattr(self._sub, "active", False):
            self.bridge.unsubscribe(self._sub)
        self._sub = None
        if self.bridge is not None:
            for ex in self._polls:
                if not ex.done:
                    self.bridge.cancel(ex)
        self._polls = []
        self._set_mode(LIVE_OFF)

    def close(self) -> None:
        self.stop()
        self._disconnect_bridge()

    # -- internals ------------------------------------------------------------------------------
    def _connect_bridge(self) -> None:
        b = self.bridge
        if b is None or self._wired:
            return
        self._wired = True
        b.reply_received.connect(self.on_bridge_reply_received)
        b.pushed.connect(self.on_bridge_pushed)
        b.subscription_changed.connect(self.on_bridge_subscription_changed)

    def _disconnect_bridge(self) -> None:
        b = self.bridge
        if b is None or not self._wired:
            return
        self._wired = False
        for signal, slot in ((b.reply_received, self.on_bridge_reply_received),
                             (b.pushed, self.on_bridge_pushed),
                             (b.subscription_changed, self.on_bridge_subscription_changed)):
            try:
                signal.disconnect(slot)
            except (RuntimeError, TypeError):  # already gone with the bridge
                pass

    def _set_mode(self, mode: str) -> None:
        if mode != self._mode:
            self._mode = mode
            self.live_mode_changed.emit(mode)

    def _update(self) -> None:
        if self.active and self._mode == LIVE_OFF:
            self._start()
        elif not self.active and self._mode != LIVE_OFF:
            self.stop()

    def _start(self) -> None:
        self._sub = self.bridge.subscribe([(AGV_STATUS, PUSH_INTERVAL_MS, PUSH_DURATION_MS)],
                                          tag=self.tag_live)
        self._sub_started = self.bridge.now()
        self._last_push = None
        self._set_mode(LIVE_SUBSCRIPTION)
        self._poll((RUN_STATUS, NAVIGATE_STATUS))  # a first pose and route without waiting
        self._route_timer.start()
        self._watch_timer.start()

    def _fall_back(self) -> None:
        if self._mode == LIVE_POLLING:
            return
        self._route_timer.stop()
        self._set_mode(LIVE_POLLING)
        self._poll((RUN_STATUS, NAVIGATE_STATUS))
        self._poll_timer.start()

    def _back_to_pushes(self) -> None:
        self._poll_timer.stop()
        self._set_mode(LIVE_SUBSCRIPTION)
        self._route_timer.start()

    def _poll(self, codes: tuple[int, ...]) -> None:
        self._polls = [ex for ex in self._polls if not ex.done]
        if self._polls:  # the last round is still out (slow link, dead vehicle): do not pile up
            return
        for code in codes:
            self._polls.append(self.bridge.request(code, retries=0, tag=self.tag_poll))

    def feed(self, packet: Any) -> bool:
        """Show what a decoded reply says about the vehicle; False if it says nothing usable."""
        cmd = packet.command
        if cmd is None or cmd.code not in STATUS_COMMANDS or packet.exec_code not in (0, None):
            return False
        code = cmd.code
        try:
            upd = read_status(code, packet.body)
        except (KeyError, TypeError, ValueError):
            return False
        if upd.pose is not None and not all(math.isfinite(v) for v in upd.pose):
            return False
        if code == AGV_STATUS and upd.route is not None and not upd.route[1] \
                and self._route_from != AGV_STATUS:
            # 0xAF lists only an order's points: with no order it says nothing about the route
            # of a 0x16 navigation (that is 0x1D's), so only the pose is taken
            if upd.pose is not None:
                self.view.update_vehicle(self.vehicle_id, *upd.pose, confidence=upd.confidence)
            return True
        self.view.apply_status(self.vehicle_id, code, packet.body)
        extras = getattr(self.view, "map_extras", None)
        if extras is not None and code == RUN_STATUS:  # the vehicle's map against the one shown
            extras.report_map_name(self.vehicle_id, packet.body.get("map_name"))
        if upd.route is not None:
            self._route_from = code if upd.route[1] else None
        return True

    # -- slots ----------------------------------------------------------------------------------
    def on_bridge_reply_received(self, exchange: Any, packet: Any, rtt_s: float) -> None:
        self.feed(packet)

    def on_bridge_pushed(self, subscription: Any, packet: Any) -> None:
        self.feed(packet)
        if subscription is self._sub and self._sub is not None:
            self._last_push = self.bridge.now()
            if self._mode == LIVE_POLLING:
                self._back_to_pushes()

    def on_bridge_subscription_changed(self, ev: Any) -> None:
        if ev.subscription is not self._sub or self._sub is None:
            return
        if ev.what == "refused":
            self._sub = None  # the session dropped it; polling from now on
            self._fall_back()
        elif ev.what in ("unanswered", "expired") and self._mode == LIVE_SUBSCRIPTION:
            self._fall_back()  # kept: the session renews it, and pushes bring us back

    def on_watch_timer_timeout(self) -> None:
        if self._mode != LIVE_SUBSCRIPTION:
            return
        since = self._last_push if self._last_push is not None else self._sub_started
        if self.bridge.now() - since > NO_PUSH_S:
            self._fall_back()

    def on_poll_timer_timeout(self) -> None:
        self._poll((RUN_STATUS, NAVIGATE_STATUS))

    def on_route_timer_timeout(self) -> None:
        self._poll((NAVIGATE_STATUS,))


class MapIntegration(QObject):
    """The map dock in a main window: picks → request forms, bridges → vehicles.

    `dock` is the `MapDock` (inside the window's "map" dock, `window_dock`), `view` its
    `MapView`. One `VehicleFeed` per bridge (`feeds`); `attach_map` makes the first.

    Signals:
        form_filled(int, dict): a pick put this command code and body into the form.
    """

    form_filled = Signal(int, dict)

    def __init__(self, window: Any, dock: MapDock, window_dock: QDockWidget | None) -> None:
        super().__init__(window)
        self.window = window
        self.dock = dock
        self.view: MapView = dock.view
        self.window_dock = window_dock
        self.feeds: dict[Hashable, VehicleFeed] = {}
        self._connected = True
        self._fit_on_show = True
        self._last_command = _code(window.current_command())
        self._links: list[tuple[Any, Callable]] = []
        v = self.view
        for signal, slot in ((v.point_picked, self.on_view_point_picked),
                             (v.path_picked, self.on_view_path_picked),
                             (v.pose_picked, self.on_view_pose_picked),
                             (v.point_on_path_picked, self.on_view_point_on_path_picked),
                             (window.command_changed, self.on_window_command_changed)):
            signal.connect(slot)
            self._links.append((signal, slot))
        if window_dock is not None:
            window_dock.visibilityChanged.connect(self.on_window_dock_visibility_changed)
            self._links.append((window_dock.visibilityChanged, self.on_window_dock_visibility_changed))

    # -- vehicles ---------------------------------------------------------------------------------
    def add_vehicle(self, bridge: Any, vehicle_id: Hashable = "vehicle", *, live: bool = True) -> VehicleFeed:
        """Show the vehicle behind `bridge` (a `SessionBridge`) as `vehicle_id`, in the next free
        colour. ValueError if the id is taken."""
        if vehicle_id in self.feeds:
            raise ValueError(f"vehicle {vehicle_id!r} is already on the map")
        feed = VehicleFeed(self.view, bridge, vehicle_id, live=live, parent=self)
        self.feeds[vehicle_id] = feed
        extras = getattr(self.view, "map_extras", None)
        if extras is not None and extras.vehicle_id is None:  # the first is the controller's vehicle
            extras.vehicle_id = vehicle_id
        feed.set_connected(self._connected)
        feed.set_visible(self.map_visible())
        return feed

    def remove_vehicle(self, vehicle_id: Hashable) -> None:
        feed = self.feeds.pop(vehicle_id, None)
        if feed is not None:
            feed.close()
            feed.reset_vehicle()
            feed.deleteLater()

    def feed(self, vehicle_id: Hashable | None = None) -> VehicleFeed | None:
        """The feed of `vehicle_id`, or the first one."""
        if vehicle_id is None:
            return next(iter(self.feeds.values()), None)
        return self.feeds.get(vehicle_id)

    def set_connected(self, connected: bool) -> None:
        """Whether the vehicles can be talked to; the live sources run only while they can."""
        self._connected = bool(connected)
        for feed in self.feeds.values():
            feed.set_connected(connected)

    def map_visible(self) -> bool:
        """The map dock is shown (not hidden, not a hidden tab)."""
        d = self.window_dock if self.window_dock is not None else self.dock
        return d.isVisible()

    # -- the map ----------------------------------------------------------------------------------
    def load_site(self, source: SiteMap | str | os.PathLike[str]) -> SiteMap:
        """Show a map (a SiteMap or an .xmap path). Raises MapFileError."""
        return self.view.load_map(source)

    # -- slots for the controller -----------------------------------------------------------------
    def on_profile_changed(self, profile: Any = None) -> None:
        """The bridge now talks to another vehicle (call after `bridge.set_profile`): the old
        marker goes, the live sources start over on the new session."""
        extras = getattr(self.view, "map_extras", None)
        if extras is not None:  # the new vehicle has not said which map it runs yet
            extras.report_map_name(extras.vehicle_id, "")
        for feed in self.feeds.values():
            feed.reset_vehicle()
            feed.restart(forget=True)

    def on_simulator_changed(self, server: Any = None) -> None:
        """A simulator started (its map is shown) or stopped (None: the map stays)."""
        site = _site_of(server)
        if site is not None:
            self.view.load_map(site)

    def detach(self) -> None:
        """Disconnect from the window and the bridges and stop the live sources. The dock
        stays where it is, showing the last state."""
        for signal, slot in self._links:
            try:
                signal.disconnect(slot)
            except (RuntimeError, TypeError):
                pass
        self._links = []
        for feed in self.feeds.values():
            feed.close()

    # -- picking → forms --------------------------------------------------------------------------
    def _fill(self, code: int, body: dict, what: Msg) -> None:
        self.window.select_command(code, body)
        self._say(what)
        self.form_filled.emit(code, body)

    def _say(self, text: Msg) -> None:
        """The map's status line and the window's, both kept as the record: a language switch
        shows the note again in the new language (issue 13 §7)."""
        self.dock.panel.on_message(text)
        show_status = getattr(self.window, "show_status", None)
        if callable(show_status):
            show_status(text, 6000)
            return
        bar = getattr(self.window, "statusBar", None)
        if callable(bar):
            bar().showMessage(render(text), 6000)

    def _current_nav(self) -> dict | None:
        return self.window.current_body() if _code(self.window.current_command()) == NAVIGATE else None

    def on_view_point_picked(self, point_id: int) -> None:
        site = self.view.site
        if site is None:
            return
        if _code(self.window.current_command()) == ORDER:
            current = self.window.current_body()
            try:
                body = formfill.append_to_order(site, current, point_id)
            except RouteError as exc:
                self.view.set_targets(self.view.picked_targets[:-1])
                self._say(Msg.plain(str(exc)))
                return
            n = len(body["points"])
            if n == len(current.get("points") or ()):
                self.view.set_targets(self.view.picked_targets[:-1])
                self._say(note("MapIntegration", QT_TRANSLATE_NOOP("MapIntegration", "Point {0} already ends the order"),
                               point_id))
                return
            self._fill(ORDER, body, note("MapIntegration", QT_TRANSLATE_NOOP(
                "MapIntegration", "Order: point {0} added ({1} points) — press Send to send it"), point_id, n))
            return
        body = formfill.navigate_body(targets.navigate_to_point_body(point_id), self._current_nav())
        self._fill(NAVIGATE, body, note("MapIntegration", QT_TRANSLATE_NOOP(
            "MapIntegration", "Navigate to point {0} filled in — press Send to send it"), point_id))
        self.view.set_targets([point_id])  # one goal: the flags of earlier clicks go

    def on_view_path_picked(self, point_ids: list) -> None:
        body = formfill.navigate_body(targets.specified_path_body(point_ids), self._current_nav())
        self._fill(NAVIGATE, body, note("MapIntegration", QT_TRANSLATE_NOOP(
            "MapIntegration", "Specified path {0} → {1} ({2} points) filled in — press Send to send it"),
            point_ids[0], point_ids[-1], len(point_ids)))

    def on_view_pose_picked(self, x: float, y: float, theta: float) -> None:
        self._fill(RELOCATE, targets.relocate_body(x, y, theta),
                   note("MapIntegration", QT_TRANSLATE_NOOP(
                       "MapIntegration", "Relocation to x {0:.3f} y {1:.3f} m, {2:.1f}° filled in — press Send "
                                         "to send it"),
                       x, y, math.degrees(theta)))

    def on_view_point_on_path_picked(self, start_id: int, end_id: int, x: float, y: float,
                                     theta: float) -> None:
        body = formfill.navigate_body(targets.point_on_path_body((start_id, end_id), x, y, theta),
                                      self._current_nav())
        self._fill(NAVIGATE, body, note("MapIntegration", QT_TRANSLATE_NOOP(
            "MapIntegration", "Navigate to x {0:.3f} y {1:.3f} m on path {2} → {3} filled in — press Send "
                              "to send it"),
            x, y, start_id, end_id))

    def on_window_command_changed(self, command: Any) -> None:
        code = _code(command)
        if (code == ORDER) != (self._last_command == ORDER):
            self.view.set_targets([])  # flags mean order members in 0xAE, one goal elsewhere
        self._last_command = code

    def on_window_dock_visibility_changed(self, visible: bool) -> None:
        if visible and self._fit_on_show and self.view.site is not None:
            # a map loaded while the dock was hidden or not laid out yet was fitted to a
            # viewport of the wrong size: fit it once more when the dock has its own
            self._fit_on_show = False
            QTimer.singleShot(0, self.view.fit_to_map)
        for feed in self.feeds.values():
            feed.set_visible(visible)


def _code(command: Any) -> int | None:
    return None if command is None else getattr(command, "code", command)


def _site_of(source: Any) -> SiteMap | None:
    """A SimServer's (or Simulator's) map, or None."""
    if source is None:
        return None
    if isinstance(source, SiteMap):
        return source
    sim = getattr(source, "sim", source)
    view = getattr(sim, "site", None)
    site = getattr(view, "site", None)
    return site if isinstance(site, SiteMap) else None


def attach_map(window: Any, bridge: Any, *, site: SiteMap | str | os.PathLike[str] | Any = None,
               vehicle_id: Hashable = "vehicle", live: bool = True, connected: bool = True,
               qsettings: Any = None) -> MapIntegration:
    """Put a `MapDock` into `window`'s "map" dock (shown) and wire it; returns the integration.

    `window`: the `MainWindow` (`set_dock_widget`, `select_command`, `current_command`,
    `current_body`, `command_changed`). `bridge`: its `SessionBridge`, or None to add vehicles
    later (`add_vehicle`). `site`: a SiteMap, an .xmap path or a `SimServer` whose map to show;
    a path that cannot be read is reported in the dock's status line, not raised. `vehicle_id`
    names the vehicle on the map. `live` False: no status source of its own (only the replies
    the session receives anyway). `connected`: whether the bridge's vehicle is reachable now
    (later: `set_connected`). `qsettings` (recent maps) defaults to the window's.
    """
    if qsettings is None:
        qsettings = getattr(getattr(window, "settings", None), "qsettings", None)
    dock = MapDock(window, qsettings=qsettings)
    # The window's own "map" dock is the one that docks, floats, tabs and is remembered; this
    # one is only the frame around the panel, so it shows no title bar of its own.
    dock.setFeatures(QDockWidget.DockWidgetFeature.NoDockWidgetFeatures)
    dock.setTitleBarWidget(QWidget(dock))
    window_dock = window.set_dock_widget("map", dock)
    integration = MapIntegration(window, dock, window_dock)
    integration.set_connected(connected)
    src = _site_of(site) or site
    if isinstance(src, SiteMap):
        dock.view.load_map(src)
    elif src is not None:
        dock.panel.open_file(src)
    if integration.map_visible():
        integration.on_window_dock_visibility_changed(True)
    if bridge is not None:
        integration.add_vehicle(bridge, vehicle_id, live=live)
    return integration


__all__ = ["LIVE_OFF", "LIVE_POLLING", "LIVE_SUBSCRIPTION", "MapIntegration", "VehicleFeed",
           "attach_map"]
