"""Several vehicles on the map (kctool.ui.map.fleet): other profiles watched read-only from the
map's Vehicles menu, and the simulator's fleet of N vehicles, each in its own colour."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QCoreApplication, QEvent, Qt

from kctool.errors import LocalProtocolError
from kctool.protocol.codec import decode_header
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.ui.app import create_main
from kctool.ui.map.fleet import FleetId
from kctool.ui.simcontrol import SimulatorDialog, demo_map_path

#: what a watched vehicle may be sent: status queries and the 0xB1 subscription
STATUS_ONLY = {0x15, 0x17, 0x1D, 0xAF, 0xB1}


@pytest.fixture
def app(qtbot, settings, store):
    parts = create_main(settings, demo=True, store=store)
    window, controller = parts.window, parts.controller
    qtbot.addWidget(window)
    window.resize(1600, 1000)
    window.show()
    qtbot.waitExposed(window)
    window.workspaces.switch("drive")  # the workspace with the map
    assert parts.require_docks().map.map_visible()
    yield parts
    controller.shutdown()  # closes the fleet too
    window.close()
    window.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


@pytest.fixture
def second_sim():
    """Another simulated vehicle on the demo map, away from the demo's start point."""
    with SimServer(SimConfig(map_path=demo_map_path(), ready=True, start_point=30), ports=[0]) as server:
        yield server


def pose_of(server: SimServer) -> tuple[float, float]:
    with server.locked() as sim:
        st = sim.status()
    return st["x"], st["y"]


def at(view, vehicle_id, xy) -> bool:  # noqa: ANN001
    item = view.vehicle_item(vehicle_id)
    return item is not None and abs(item.x - xy[0]) < 0.01 and abs(item.y - xy[1]) < 0.01


def record(bridge) -> list[int]:  # noqa: ANN001
    sent: list[int] = []
    bridge.datagram_sent.connect(lambda ev: sent.append(decode_header(ev.data)["command"]))
    return sent


def menu_action(menu, key):  # noqa: ANN001
    menu.aboutToShow.emit()  # as when the user opens it
    return next(a for a in menu.actions() if a.data() == key)


def test_watching_a_profile_adds_its_vehicle_in_another_colour_and_only_asks_its_status(
        app, second_sim, qtbot):  # noqa: ANN001
    window, controller, docks = app.window, app.controller, app.require_docks()
    fleet, view = docks.fleet, docks.map.view
    main_id = controller.profile.name
    host, port = second_sim.addresses[0]
    key = controller.profiles.add("test", "second", ConnectionProfile.single(host, port))

    fleet.menu.aboutToShow.emit()
    assert key in [a.data() for a in fleet.watch_menu.actions()]
    assert controller.profiles.current_key not in [a.data() for a in fleet.watch_menu.actions()]
    menu_action(fleet.watch_menu, key).trigger()
    member = fleet.members[key]
    sent = record(member.bridge)  # the first datagrams: see the next test
    vid = member.vehicle_id
    assert vid == FleetId(key, "second") and str(vid) == "second"

    qtbot.waitUntil(lambda: at(view, vid, pose_of(second_sim)), timeout=5000)
    qtbot.waitUntil(lambda: view.vehicle_item(main_id) is not None, timeout=5000)
    assert not at(view, main_id, pose_of(second_sim))
    ours, theirs = view.vehicle_item(main_id), view.vehicle_item(vid)
    assert ours.colour != theirs.colour
    # its label: the profile's name and, from 0x17 / 0x1D, the task status
    qtbot.waitUntil(lambda: len(theirs.text.splitlines()) == 2, timeout=5000)
    assert theirs.text.splitlines()[0] == "second"
    qtbot.waitUntil(lambda: 0x1D in sent, timeout=5000)  # the route poll, a second later
    assert set(sent) <= STATUS_ONLY and sent
    with pytest.raises(LocalProtocolError):
        member.bridge.request(0x16, {"operation": 1})

    # Stop watching ▸ second: the marker goes, the bridge is closed
    menu_action(fleet.stop_menu, key).trigger()
    assert key not in fleet.members and vid not in view.vehicle_ids()
    assert member.closed and member.bridge.local_port == 0
    assert main_id in view.vehicle_ids()
    assert set(sent) <= STATUS_ONLY


def test_the_first_datagrams_of_a_watched_vehicle_are_status_queries(app, second_sim, monkeypatch):  # noqa: ANN001
    controller, docks = app.controller, app.require_docks()
    from kctool.ui.map import fleet as fleet_module

    sent: list[int] = []
    made = fleet_module.ReadOnlyBridge.__init__

    def init(self, *args, **kw):  # noqa: ANN001, ANN202
        made(self, *args, **kw)
        self.datagram_sent.connect(lambda ev: sent.append(decode_header(ev.data)["command"]))

    monkeypatch.setattr(fleet_module.ReadOnlyBridge, "__init__", init)
    host, port = second_sim.addresses[0]
    docks.fleet.watch_profile("x/y", ConnectionProfile.single(host, port, name="y"))
    assert sent and set(sent) <= STATUS_ONLY  # the subscription and the first 0x17 / 0x1D


def test_a_watched_profile_that_becomes_the_active_one_is_no_longer_watched(app, second_sim):  # noqa: ANN001
    controller, docks = app.controller, app.require_docks()
    host, port = second_sim.addresses[0]
    key = controller.profiles.add("test", "second", ConnectionProfile.single(host, port))
    member = docks.fleet.watch(key)
    controller.profiles.select(key)
    assert key not in docks.fleet.members and member.closed
    assert FleetId(key, "second") not in docks.map.view.vehicle_ids()
    docks.fleet.menu.aboutToShow.emit()
    assert key not in [a.data() for a in docks.fleet.watch_menu.actions()]


def test_a_simulator_fleet_of_three_puts_three_vehicles_on_the_map(app, qtbot):  # noqa: ANN001
    window, controller, docks = app.window, app.controller, app.require_docks()
    fleet, view, control = docks.fleet, docks.map.view, controller.simulator
    dialog = SimulatorDialog(control, window)
    qtbot.addWidget(dialog)
    dialog.vehicles_spin.setValue(3)
    qtbot.mouseClick(dialog.start_button, Qt.MouseButton.LeftButton)  # Restart, with 3 vehicles
    assert control.vehicles == 3 and len(control.fleet) == 3 and control.server is control.fleet[0]
    assert sorted(fleet.members) == ["builtin:sim-2", "builtin:sim-3"]
    # vehicle 1 is still the simulator profile's, on the main bridge
    assert controller.profile.endpoints[next(iter(controller.profile.endpoints))].port in control.server.ports
    main_id = controller.profile.name
    ids = [main_id] + [m.vehicle_id for m in fleet.members.values()]
    for vid, server in zip(ids, control.fleet):
        qtbot.waitUntil(lambda vid=vid, server=server: at(view, vid, pose_of(server)), timeout=5000)
    assert len({pose_of(s) for s in control.fleet}) == 3  # each on its own start point
    assert len(view.vehicle_ids()) == 3
    assert len({view.vehicle_item(v).colour for v in ids}) == 3
    assert [view.vehicle_item(m.vehicle_id).text.splitlines()[0] for m in fleet.members.values()] \
        == ["sim-2", "sim-3"]

    members = list(fleet.members.values())
    control.stop()
    assert fleet.members == {} and all(m.closed for m in members)
    assert not [v for v in view.vehicle_ids() if isinstance(v, FleetId)]
    assert control.fleet == [] and control.server is None
