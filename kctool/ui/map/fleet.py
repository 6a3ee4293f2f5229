"""More vehicles on the map: other connection profiles watched read-only, and vehicles 2..N of
the built-in simulator's fleet.

`attach_docks` (kctool.ui.app) wires it::

    fleet = MapFleet(site_map, controller.profiles, controller.simulator)  # DockParts.fleet
    controller.profile_changed.connect(fleet.on_profile_changed)      # calls map.on_profile_changed
    controller.connected_changed.connect(fleet.set_connected)         # calls map.set_connected
    controller.simulator_changed.connect(fleet.on_simulator_changed)  # after map.on_simulator_changed

The map toolbar's "Vehicles" menu lists "Watch profile ▸" (every stored profile but the active
one and those watched already; the built-in simulator while it runs) and "Stop watching ▸".

A watched vehicle is a `FleetMember`: its own `ReadOnlyBridge` (a `SessionBridge` that refuses
every request but the status queries the map makes) and a `VehicleFeed` added with
`MapIntegration.add_vehicle`, so it gets the next colour and follows the map's visibility. Its id
on the map is a `FleetId`, shown as the profile's name (with the task status the feed reads).
Watching lasts for the session; a watched profile that becomes the active one is dropped (it is
the main vehicle then), as is one deleted or renamed; an edited one is watched anew.

With the simulator running N > 1 vehicles (`SimulatorControl.fleet`), vehicles 2..N are watched
as ``builtin:sim-2`` … (name "sim-2" …) with profiles built from their addresses; a stop or a
restart drops them (a restart watches the new ones).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QMenu

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.session.profile import ConnectionProfile
from kctool.ui.connection.profiles import SIMULATOR_KEY, simulator_profile
from kctool.ui.map.status import STATUS_COMMANDS
from kctool.ui.session_bridge import SessionBridge

#: key prefix of the simulator fleet's vehicles 2..N (stored profile keys always hold a "/")
SIM_FLEET_PREFIX = "builtin:"


@dataclass(frozen=True)
class FleetId:
    """A watched vehicle's id on the map: unique by `key`, shown as `name`."""

    key: str
    name: str

    def __str__(self) -> str:
        return self.name


class ReadOnlyBridge(SessionBridge):
    """A `SessionBridge` for watching: `request` takes only the status queries (0x15, 0x17,
    0x1D, 0xAF); anything else raises LocalProtocolError. Subscriptions (0xB1) are allowed."""

    def request(self, command, body: Any = None, **kw: Any):  # noqa: ANN001
        cmd = p.resolve_command(command)
        if cmd.code not in STATUS_COMMANDS:
            raise LocalProtocolError(f"{cmd.hex}: a watched vehicle is only asked for its status")
        return super().request(cmd, body, **kw)


class FleetMember(QObject):
    """One watched vehicle: `bridge` (its own, read-only) and `feed` on the map."""

    def __init__(self, integration: Any, key: str, profile: ConnectionProfile,
                 parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.key = key
        self.profile = profile
        self.vehicle_id = FleetId(key, profile.name)
        self.closed = False
        self._map = integration
        self.bridge = ReadOnlyBridge(profile, self)
        self.feed = integration.add_vehicle(self.bridge, self.vehicle_id)
        self.feed.set_connected(self.reachable)

    @property
    def reachable(self) -> bool:
        """Its socket is open (a profile's local adapter that is not this machine's: not)."""
        return not self.closed and self.bridge.local_port != 0

    def close(self) -> None:
        """Off the map (its subscription cancelled) and the bridge's socket closed."""
        if self.closed:
            return
        self._map.remove_vehicle(self.vehicle_id)
        self.bridge.close()
        self.closed = True


class MapFleet(QObject):
    """The watched vehicles of one `MapIntegration` (`members`, by key) and its Vehicles menu.

    Signals:
        changed(): a vehicle was watched or dropped.
    """

    changed = Signal()

    def __init__(self, integration: Any, profiles: Any = None, simulator: Any = None,
                 parent: QObject | None = None) -> None:
        super().__init__(parent if parent is not None else integration)
        self.map = integration
        self.profiles = profiles
        self.simulator = simulator
        self.members: dict[str, FleetMember] = {}
        self.menu: QMenu = integration.dock.panel.vehicles_menu
        self.watch_menu = self.menu.addMenu("")
        self.stop_menu = self.menu.addMenu("")
        self.menu.aboutToShow.connect(self.refresh_menu)
        if profiles is not None:
            profiles.profiles_changed.connect(self.on_profiles_changed)
            profiles.profile_updated.connect(self.on_profiles_profile_updated)
        from kctool.ui.i18n import language

        language().changed.connect(self.refresh_menu)
        self.changed.connect(self.refresh_menu)
        self.refresh_menu()
        if simulator is not None and simulator.server is not None:
            self.on_simulator_changed(simulator.server)  # a fleet started before the map

    # -- watching -------------------------------------------------------------------------------
    def watched(self) -> list[str]:
        return list(self.members)

    def watchable(self) -> list[str]:
        """Stored profiles that could be watched now: not active, not watched, and the
        simulator only while it runs."""
        if self.profiles is None:
            return []
        pr = self.profiles
        return [k for k in pr.keys() if k != pr.current_key and k not in self.members
                and (k != SIMULATOR_KEY or pr.simulator_running)]

    def watch(self, key: str) -> FleetMember:
        """Watch the stored profile `key` (KeyError if there is none)."""
        if key in self.members:
            return self.members[key]
        return self.watch_profile(key, self.profiles.get(key))

    def watch_profile(self, key: str, profile: ConnectionProfile) -> FleetMember:
        """Watch the vehicle `profile` reaches, as `key`; one watched already is replaced."""
        self.unwatch(key, quiet=True)
        member = FleetMember(self.map, key, profile, self)
        self.members[key] = member
        self.changed.emit()
        return member

    def unwatch(self, key: str, *, quiet: bool = False) -> bool:
        member = self.members.pop(key, None)
        if member is None:
            return False
        member.close()
        member.deleteLater()
        if not quiet:
            self.changed.emit()
        return True

    def unwatch_all(self) -> None:
        for key in list(self.members):
            self.unwatch(key, quiet=True)
        self.changed.emit()

    close = unwatch_all

    # -- the controller's signals (see the module docstring) ------------------------------------
    def on_profile_changed(self, profile: Any = None) -> None:
        """The main bridge talks to another vehicle: a watched profile that is now the active one
        is dropped; then `MapIntegration.on_profile_changed` starts every marker over, after the
        watched feeds unsubscribed on their own sessions (which go on)."""
        if self.profiles is not None:
            self.unwatch(self.profiles.current_key)
        for member in self.members.values():
            member.feed.stop()
        self.map.on_profile_changed(profile)

    def set_connected(self, connected: bool) -> None:
        """The main vehicle's reachability; each watched one has its own bridge."""
        self.map.set_connected(connected)
        for member in self.members.values():
            member.feed.set_connected(member.reachable)

    def on_simulator_changed(self, server: Any = None) -> None:
        """Vehicles 2..N of the simulator's fleet are watched while it runs."""
        for key in [k for k in self.members if k.startswith(SIM_FLEET_PREFIX)]:
            self.unwatch(key, quiet=True)
        if server is None:
            self.unwatch(SIMULATOR_KEY, quiet=True)
        elif self.simulator is not None:
            base = self.profiles.get(SIMULATOR_KEY) if self.profiles is not None else None
            for other in self.simulator.fleet[1:]:
                name = other.config.name
                profile = replace(simulator_profile(other.addresses, base), name=name)
                self.watch_profile(SIM_FLEET_PREFIX + name, profile)
        self.changed.emit()

    def on_profiles_changed(self) -> None:
        """Profiles deleted or renamed: their vehicles go."""
        keys = set(self.profiles.keys())
        for key in [k for k in self.members if not k.startswith(SIM_FLEET_PREFIX) and k not in keys]:
            self.unwatch(key)

    def on_profiles_profile_updated(self, key: str) -> None:
        member = self.members.get(key)
        if member is None:
            return
        if key == SIMULATOR_KEY and not self.profiles.simulator_running:
            self.unwatch(key)
        elif self.profiles.get(key) != member.profile:
            self.watch_profile(key, self.profiles.get(key))

    # -- the menu -------------------------------------------------------------------------------
    def _title(self, key: str) -> str:
        member = self.members.get(key)
        profile = member.profile if member is not None else self.profiles.get(key)
        return f"{profile.site} / {profile.name}" if profile.site else profile.name

    def refresh_menu(self, *_args: object) -> None:
        self.watch_menu.setTitle(self.tr("Watch profile"))
        self.stop_menu.setTitle(self.tr("Stop watching"))
        self.watch_menu.clear()
        for key in self.watchable():
            act = self.watch_menu.addAction(self._title(key))
            act.setData(key)
            act.triggered.connect(lambda _=False, k=key: self.watch(k))
        if self.watch_menu.isEmpty():
            self.watch_menu.addAction(self.tr("(no other profile)")).setEnabled(False)
        self.stop_menu.clear()
        for key in self.members:
            act = self.stop_menu.addAction(self._title(key))
            act.setData(key)
            act.triggered.connect(lambda _=False, k=key: self.unwatch(k))
        if self.members:
            self.stop_menu.addSeparator()
            self.stop_menu.addAction(self.tr("All"), self.unwatch_all)
        else:
            self.stop_menu.addAction(self.tr("(none watched)")).setEnabled(False)


__all__ = ["FleetId", "FleetMember", "MapFleet", "ReadOnlyBridge", "SIM_FLEET_PREFIX"]
