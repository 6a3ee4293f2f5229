"""The connection bar, profiles, the endpoints popup, the status light and the connection doctor."""

from __future__ import annotations

import pytest
from apphelpers import app_window_factory, unused_port
from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QLineEdit

from kctool.errors import LocalProtocolError
from kctool.protocol.registry import ServiceGroup
from kctool.session.profile import ConnectionProfile, Endpoint
from kctool.ui.connection import IDLE, SIMULATOR_KEY, ProfileStore, parse_auth
from kctool.ui.connection.bar import endpoints_summary
from kctool.ui.connection.doctor import FAIL, OK, WARN, adapter_check, host_checks, port_checks
from kctool.ui.connection.endpoints import EndpointsDialog
from kctool.ui.connection.network import LocalAddress
from kctool.ui.settings import Settings


@pytest.fixture
def make_app_window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make
    cleanup()


def edit(line: QLineEdit, text: str) -> None:
    line.setText(text)
    line.textEdited.emit(text)
    line.editingFinished.emit()


# -- profiles --------------------------------------------------------------------------------------

def test_profiles_persist_across_a_new_window(qtbot, make_app_window, ini_path):
    window, controller = make_app_window(demo=False)
    bar = controller.bar
    assert controller.profiles.current_key == SIMULATOR_KEY  # first start: the simulator
    assert bar.new_profile("Warehouse A / AGV 3") == "Warehouse A/AGV 3"
    edit(bar.target_edit, "10.1.2.3:17804")
    edit(bar.auth_edit, "00112233445566778899aabbccddeeff")
    bar.pacing_spin.setValue(250)
    qtbot.waitUntil(lambda: controller.profile.pacing_ms == 250, timeout=2000)
    assert controller.profile.endpoints[ServiceGroup.QR] == Endpoint("10.1.2.3", 17804)
    assert controller.bridge.profile.auth_code == bytes.fromhex("00112233445566778899aabbccddeeff")
    window.close()

    window2, controller2 = make_app_window(demo=False, settings_=Settings(path=ini_path))
    assert controller2.profiles.current_key == "Warehouse A/AGV 3"
    p = controller2.profile
    assert (p.site, p.name, p.pacing_ms) == ("Warehouse A", "AGV 3", 250)
    assert p.endpoints[ServiceGroup.LASER] == Endpoint("10.1.2.3", 17804)
    assert controller2.bar.profile_combo.currentText() == "Warehouse A / AGV 3"
    assert controller2.server is None  # not the simulator profile: no simulator started
    assert not controller2.armed


def test_demo_selects_the_simulator_without_storing_it(qtbot, make_app_window, settings, ini_path):
    ProfileStore(settings).add("S", "V")
    settings.set("connection/current", "S/V")
    _window, controller = make_app_window(demo=True)
    assert controller.profiles.current_key == SIMULATOR_KEY and controller.server is not None
    assert Settings(path=ini_path).get("connection/current") == "S/V"


def test_add_rename_duplicate_delete(qtbot, settings):
    store = ProfileStore(settings)
    key = store.add("Site", "AGV 1")
    with pytest.raises(LocalProtocolError):
        store.add("Site", "AGV 1")
    with pytest.raises(LocalProtocolError):
        store.rename(SIMULATOR_KEY, "x", "y")
    store.select(key)
    new = store.rename(key, "Site", "AGV 1b")
    assert store.current_key == new == "Site/AGV 1b"
    dup = store.duplicate(new, "Site", "AGV 2")
    assert store.get(dup).endpoints == store.get(new).endpoints
    store.delete(new)
    assert store.current_key == SIMULATOR_KEY and store.keys() == [SIMULATOR_KEY, dup]
    assert ProfileStore(Settings(qsettings=settings.qsettings)).keys() == [SIMULATOR_KEY, dup]


def test_unreadable_stored_profiles_are_reported_not_raised(qtbot, settings):
    settings.set("connection/profiles", "{not json")
    store = ProfileStore(settings)
    assert store.keys() == [SIMULATOR_KEY] and "could not be read" in store.load_problem


def test_simulator_profile_follows_the_simulators_ports(qtbot, make_app_window):
    _window, controller = make_app_window(demo=True)
    (h0, p0), (h1, p1) = controller.server.addresses
    prof = controller.profile
    assert prof.endpoints[ServiceGroup.LASER] == Endpoint(h1, p1)
    assert prof.endpoints[ServiceGroup.VARIABLES] == Endpoint(h0, p0)
    controller.simulator.start()  # restart: new free ports
    assert controller.profile.endpoints[ServiceGroup.VARIABLES] == Endpoint(*controller.server.addresses[0])
    assert controller.bar.target_edit.isReadOnly()


# -- bar fields ------------------------------------------------------------------------------------

def test_auth_code_is_masked_revealable_and_validated(qtbot, make_app_window):
    _window, controller = make_app_window(demo=True)
    bar = controller.bar
    assert bar.auth_edit.echoMode() == QLineEdit.EchoMode.Password
    bar.eye_button.setChecked(True)
    assert bar.auth_edit.echoMode() == QLineEdit.EchoMode.Normal
    before = controller.profile.auth_code
    edit(bar.auth_edit, "1234")
    assert bar.auth_edit.property("invalid") is True and "32 hex digits" in bar.auth_edit.toolTip()
    assert controller.profile.auth_code == before
    assert parse_auth("00 11 22 33 44 55 66 77 88 99 AA BB CC DD EE FF") == bytes.fromhex("00112233445566778899aabbccddeeff")
    with pytest.raises(LocalProtocolError):
        parse_auth("zz" * 16)


def test_adapter_combo_lists_any_and_this_machine(qtbot, make_app_window):
    _window, controller = make_app_window(demo=False)
    controller.bar.new_profile("X / Y")
    combo = controller.bar.adapter_combo
    items = [combo.itemData(i) for i in range(combo.count())]
    assert items[0] == "" and "127.0.0.1" in items
    combo.setCurrentIndex(items.index("127.0.0.1"))
    combo.activated.emit(items.index("127.0.0.1"))
    assert controller.profile.bind_address == "127.0.0.1"


def test_split_units_preset(qtbot):
    dlg = EndpointsDialog(ConnectionProfile.single("192.168.7.178"))
    qtbot.addWidget(dlg)
    dlg.split_button.click()
    p = dlg.profile()
    assert p.endpoints[ServiceGroup.LASER] == Endpoint("192.168.7.178", 17804)
    assert p.endpoints[ServiceGroup.DISPATCH] == Endpoint("192.168.7.178", 17804)
    assert p.endpoints[ServiceGroup.QR] == Endpoint("192.168.7.200", 17800)
    assert endpoints_summary(p) == ("192.168.7.178:17804 | .200:17800", False)
    dlg.one_host_button.click()
    assert set(dlg.profile().endpoints.values()) == {Endpoint("192.168.7.178", 17800)}


def test_status_light_goes_grey_on_a_profile_change(qtbot, make_app_window):
    _window, controller = make_app_window(demo=True)
    ex = controller.send(0x17)
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert controller.bar.status_light.property("state") == "ok"
    controller.bar.new_profile("A / B")
    assert controller.bar.status()[0] == IDLE
    assert controller.bar.status_light.property("state") == "idle"


def test_stopped_simulator_is_not_connected(qtbot, make_app_window):
    window, controller = make_app_window(demo=True)
    controller.sim_menu.stop_action.trigger()
    assert not window.workbench.can_send() and "simulator is stopped" in window.workbench.send_block_reason()
    controller.sim_menu.start_action.trigger()
    assert window.workbench.can_send()


def test_simulator_faults_from_the_dialog(qtbot, make_app_window):
    from kctool.ui.simcontrol import SimulatorDialog

    window, controller = make_app_window(demo=True)
    controller.profiles.update(SIMULATOR_KEY, ConnectionProfile.single("127.0.0.1", timeout_ms=150, read_retries=0))
    dlg = SimulatorDialog(controller.simulator, window)
    qtbot.addWidget(dlg)
    dlg.drop_spin.setValue(100)
    with controller.server.locked() as sim:
        assert sim.faults.config.drop == 100
    with qtbot.waitSignal(controller.bridge.timed_out, timeout=3000):
        controller.send(0x17)
    dlg.drop_spin.setValue(0)
    dlg.scale_spin.setValue(5.0)
    dlg.ready_check.setChecked(False)
    dlg.start_button.click()  # restart with the new settings
    assert controller.server.config.time_scale == 5.0 and not controller.server.config.ready
    ex = controller.send(0x17)
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert ex.reply is not None and ex.reply.body["mode"] == 0  # manual: not ready


# -- the doctor ------------------------------------------------------------------------------------

def test_doctor_says_wrong_auth_code(qtbot, make_app_window):
    _window, controller = make_app_window(demo=True)
    sim = controller.profiles.current()
    controller.profiles.update(SIMULATOR_KEY, ConnectionProfile(endpoints=sim.endpoints, auth_code=bytes(16)))
    doctor = controller.run_doctor()
    with qtbot.waitSignal(doctor.finished, timeout=3000) as sig:
        pass
    checks = sig.args[0]
    bad = [c for c in checks if c.status == FAIL]
    assert bad and all("wrong authorisation code" in c.title for c in bad)
    assert "auth code" in bad[0].advice
    assert "✗" in controller.doctor_dialog.text() and "wrong authorisation code" in controller.doctor_dialog.label.text()


def test_doctor_all_good_on_the_simulator(qtbot, make_app_window):
    _window, controller = make_app_window(demo=True)
    doctor = controller.run_doctor(show=False)
    qtbot.waitUntil(lambda: doctor.done, timeout=3000)
    assert all(c.status == OK for c in doctor.checks), doctor.summary()
    assert sum("answered 0x" in c.title and "ms" in c.title for c in doctor.checks) == 2  # both ports probed


def test_doctor_no_reply_gives_the_field_advice(qtbot, make_app_window):
    _window, controller = make_app_window(demo=False)
    key = controller.profiles.add("lab", "nowhere", ConnectionProfile.single("127.0.0.1", unused_port(),
                                                                              timeout_ms=150, read_retries=0))
    controller.profiles.select(key)
    doctor = controller.run_doctor(show=False)
    qtbot.waitUntil(lambda: doctor.done, timeout=3000)
    fail = [c for c in doctor.checks if c.status == FAIL]
    assert len(fail) == 1 and "No reply" in fail[0].title
    assert "firewall" in fail[0].advice and "17804" in fail[0].advice
    assert any(c.status == WARN and "Unusual port" in c.title for c in doctor.checks)


def test_doctor_static_checks():
    local = [LocalAddress("192.168.100.5", 24, "eth0"), LocalAddress("127.0.0.1", 8, "lo", True)]
    on = ConnectionProfile.split_units("192.168.100.178", "192.168.100.200")
    assert all(c.status == OK for c in host_checks(on, local))
    assert all(c.status == OK for c in port_checks(on))
    off = ConnectionProfile.single("10.0.0.178")
    [c] = host_checks(off, local)
    assert c.status == FAIL and "10.0.0.x" in c.advice and "eth0" in c.title
    assert adapter_check(ConnectionProfile.single("10.0.0.178", bind_address="10.9.9.9"), local).status == FAIL
    assert adapter_check(ConnectionProfile.single("10.0.0.178", bind_address="192.168.100.5"), local).status == OK
    [c] = host_checks(off, [LocalAddress("127.0.0.1", 8, "lo", True)])
    assert c.status == FAIL and "no IPv4 network address" in c.title


def test_stop_stays_on_the_toolbar_with_a_long_target(qtbot, make_app_window):
    window, controller = make_app_window(demo=True)
    split = ConnectionProfile.split_units("192.168.100.178", "192.168.100.200")
    controller.profiles.select(controller.profiles.add("Warehouse A", "AGV 3", split))
    controller.set_armed(True)
    for width in (1600, 1280):
        window.resize(width, 800)
        qtbot.waitUntil(lambda w=width: window.width() == w)
        QCoreApplication.processEvents()
        stop = window.stop_button
        assert stop.isVisible() and stop.geometry().right() <= window.top_toolbar.width()
