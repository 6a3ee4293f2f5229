"""The dispatch order editor (kctool.ui.tasks.order_editor) against the real simulator over UDP."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.maps import RouteError, load_map
from kctool.protocol import actions as A
from kctool.resources import resource_path
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.ui.session_bridge import SessionBridge
from kctool.ui.tasks.order_editor import ROLE_ROW, OrderEditor, parse_ids
from kctool.tasks.order_progress import read_progress

WAREHOUSE = resource_path("maps", "demo-warehouse.xmap")


@pytest.fixture
def sim():
    with SimServer(SimConfig(map_path=WAREHOUSE, ready=True, time_scale=20), ports=[0]) as server:
        yield server


@pytest.fixture
def site():
    return load_map(WAREHOUSE)


@pytest.fixture
def bridge(sim):
    host, port = sim.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port))
    b.sent = []  # decoded (command, body) of every request datagram that left
    b.datagram_sent.connect(lambda ev: b.sent.append(p.decode(ev.data)))
    yield b
    b.close()


@pytest.fixture
def editor(qtbot, bridge, site):
    e = OrderEditor(bridge, lambda: site)
    qtbot.addWidget(e)
    e.show()
    yield e
    e.shutdown()


def sent(bridge, code: int) -> list[dict]:
    return [pk.body for pk in bridge.sent if pk.command is not None and pk.command.code == code]


def three_points(sim, site) -> list[int]:
    """The point the vehicle stands on and two further targets reachable from it."""
    from kctool.maps import RouteGraph

    with sim.locked() as s:
        start = s.vehicle.point_id
    g = RouteGraph(site)
    ends = [pt.id for pt in site.points if pt.id != start]
    far = next(b for b in ends if _reach(g, start, b) and len(g.route(start, b).steps) >= 2)
    mid = g.route(start, far).steps[0].end
    return [start, mid, far]


def _reach(g, a, b) -> bool:
    try:
        g.route(a, b)
        return True
    except RouteError:  # no route, or a point not on the map
        return False


def add_fork_lift(editor: OrderEditor, height: float = 0.3) -> dict:
    last = editor.draft.points[-1]["sequence"]
    editor.select_row("point", last)
    editor.set_action_type(A.FORK_LIFT)
    editor.params_form.editors["height"].set_value(height)
    editor.params_form.editors["move"].set_value(1)
    editor.add_action_button.click()
    return editor.draft_actions[("point", last)][-1]


def test_parse_ids():
    assert parse_ids(" 1, 5;9  0x0A") == [1, 5, 9, 10]
    with pytest.raises(ValueError):
        parse_ids("1, x")


def test_send_follow_until_done(qtbot, editor, bridge, sim, site):
    ids = three_points(sim, site)
    editor.point_edit.setText(", ".join(map(str, ids)))
    editor.add_button.click()
    assert editor.targets == ids and editor.order_id_edit.text() == "1" and editor.task_key_edit.text() == "1"
    fork = add_fork_lift(editor)
    assert editor.send_button.isEnabled() and not editor.extend_button.isEnabled()

    editor.send_button.click()
    qtbot.waitUntil(lambda: editor.last_exec_code is not None, timeout=3000)
    assert editor.last_exec_code == 0x00, editor.result_label.text()
    assert "exec 0x00" in editor.result_label.text()

    (body,) = sent(bridge, 0xAE)
    assert body["order_id"] == 1 and body["task_key"] == 1
    pts, pas = body["points"], body["paths"]
    assert [pt["sequence"] for pt in pts] == list(range(0, 2 * len(pts), 2))
    assert [pa["sequence"] for pa in pas] == list(range(1, 2 * len(pas), 2))
    assert pts[0]["point_id"] == ids[0] and pts[-1]["point_id"] == ids[-1]
    assert ids[1] in [pt["point_id"] for pt in pts]
    (act,) = pts[-1]["actions"]
    assert act["action_type"] == A.FORK_LIFT and act["action_id"] == fork["action_id"]
    assert act["params"]["height"] == pytest.approx(0.3) and act["params"]["move"] == 1
    assert all(not pt["actions"] for pt in pts[:-1])

    editor.set_follow(True)
    assert editor.following
    qtbot.waitUntil(lambda: editor.progress is not None and editor.progress.ours, timeout=3000)
    assert sent(bridge, 0xB1)[0]["subscriptions"][0]["command"] == 0xAF
    qtbot.waitUntil(lambda: editor.action_state_text(fork["action_id"]) == "finished", timeout=10000)
    qtbot.waitUntil(lambda: editor.progress.done, timeout=5000)
    assert "done" in editor.state_value.text()
    last_rows = {pt["sequence"] for pt in pts} | {pa["sequence"] for pa in pas}
    qtbot.waitUntil(lambda: set(editor.passed_sequences()) == last_rows, timeout=3000)
    with sim.locked() as s:
        assert s.vehicle.point_id == ids[-1] and s.vehicle.fork_height == pytest.approx(0.3, abs=0.01)

    editor.set_follow(False)
    assert not editor.following


def test_extend_joins_and_cancel(qtbot, editor, bridge, sim, site):
    ids = three_points(sim, site)
    editor.add_points(ids[:2])
    editor.send_button.click()
    qtbot.waitUntil(lambda: editor.last_exec_code is not None, timeout=3000)
    first = sent(bridge, 0xAE)[0]
    assert editor.active and editor.extend_button.isEnabled() is False  # no new points yet

    editor.add_points([ids[2]])
    assert editor.task_key_edit.text() == "1 → 2" and editor.extend_button.isEnabled()
    editor.last_exec_code = None
    editor.extend_button.click()
    qtbot.waitUntil(lambda: editor.last_exec_code is not None, timeout=3000)
    second = sent(bridge, 0xAE)[1]
    assert second["order_id"] == first["order_id"] == 1 and second["task_key"] == 2
    assert second["points"][0]["sequence"] == first["points"][-1]["sequence"]
    assert second["points"][0]["point_id"] == first["points"][-1]["point_id"]
    assert second["paths"][0]["sequence"] == second["points"][0]["sequence"] + 1
    assert editor.last_exec_code == 0x00, editor.result_label.text()

    for button in (editor.pause_button, editor.resume_button, editor.cancel_button):
        editor.last_exec_code = None
        button.click()
        qtbot.waitUntil(lambda: editor.last_exec_code is not None, timeout=3000)
    pause, resume, cancel = sent(bridge, 0xB2)
    assert pause["action_type"] == A.PAUSE and pause["params"]["order_id"] == 1
    assert resume["action_type"] == A.RESUME and resume["params"] == {"order_id": 1, "task_key": 2}
    assert cancel["action_type"] == A.CANCEL and cancel["params"]["order_id"] == 1
    assert not editor.active and not editor.cancel_button.isEnabled()

    editor.on_new_clicked()
    assert editor.order_id_edit.text() == "2" and editor.task_key_edit.text() == "1"


def test_chinese_labels(qtbot, editor):
    from kctool.ui import i18n

    editor.add_points([1, 3])
    i18n.set_language("zh")
    assert "叉车升降" in editor.type_combo.itemText(0)
    assert editor.rows.topLevelItemCount() == 5  # 1, 2, 3 and the two paths between


def test_map_targets_feed_the_draft(qtbot, editor, site):
    from PySide6.QtCore import QObject, Signal

    class FakeView(QObject):  # the MapView signal the editor listens to
        targets_changed = Signal(list)

        def clear_picks(self):
            pass

    view = FakeView()
    editor.connect_map(view)
    view.targets_changed.emit([1, 3])
    assert editor.targets == [1, 3]
    kinds = [editor.rows.topLevelItem(i).text(1) for i in range(editor.rows.topLevelItemCount())]
    assert kinds[0] == "point" and kinds[1] == "path" and kinds[-1] == "point"


def test_read_progress_labels_events():
    body = {"location": {"last_point_id": 2, "last_path_id": 1, "point_sequence": 2},
            "running": {"agv_state": 1},
            "task": {"order_id": 4, "task_key": 1, "points": [{"sequence": 4, "id": 3}],
                     "paths": [{"sequence": 3, "id": 2}]},
            "actions": [{"action_id": 7, "state": 2}],
            "abnormal_events": [{"event_code": 0x3004, "level": 2}]}
    prog = read_progress(body, 4)
    assert prog.ours and not prog.done and prog.passed(2) and not prog.passed(3)
    assert prog.actions == {7: 2} and prog.events[0][0] == 0x3004 and "junction" in prog.events[0][2]
    assert not read_progress(body, 5).ours


def test_the_result_line_follows_a_language_switch(qtbot, editor, sim, site):
    """Sent / exec / refused lines are records (issue 13 §7): written in English, shown again in
    Chinese after a switch, and in English once more after switching back."""
    from kctool.ui import i18n

    ids = three_points(sim, site)
    editor.point_edit.setText(", ".join(map(str, ids)))
    editor.add_button.click()
    editor.send_button.click()
    qtbot.waitUntil(lambda: editor.last_exec_code is not None, timeout=3000)
    en = editor.result_label.text()
    assert en.startswith("Send order: exec 0x00 ") and en.endswith(" ms"), en
    try:
        i18n.set_language("zh")
        zh = editor.result_label.text()
        assert zh.startswith("下发订单：执行码 0x00 "), zh
        assert "success" not in zh and zh.split(" · ")[-1] == en.split(" · ")[-1]  # the same round trip
        i18n.set_language("en")
        assert editor.result_label.text() == en
        editor.point_edit.setText("1, x")  # a refusal written while English …
        editor.add_button.click()
        assert editor.result_label.text() == "Type point ids as numbers, e.g. 1, 5, 9"
        i18n.set_language("zh")  # … reads Chinese after the switch
        assert editor.result_label.text() == "请以数字输入路径点编号，如 1, 5, 9"
    finally:
        i18n.set_language("en")


def test_a_timed_out_order_reads_chinese_after_the_switch(qtbot, site):
    from apphelpers import unused_port

    from kctool.ui import i18n

    b = SessionBridge(ConnectionProfile.single("127.0.0.1", unused_port()))
    ed = OrderEditor(b, lambda: site)
    qtbot.addWidget(ed)
    try:
        ed.set_targets([site.points[0].id])
        assert ed.send_button.isEnabled()
        ed.send_button.click()  # nobody answers on that port
        assert ed.result_label.text() == "Send order: sent, waiting for the reply…"
        qtbot.waitUntil(lambda: ed.result_label.text() != "Send order: sent, waiting for the reply…", timeout=15000)
        assert ed.result_label.text() == "Send order: no reply (timed out)"
        i18n.set_language("zh")
        assert ed.result_label.text() == "下发订单：无应答（超时）"
    finally:
        i18n.set_language("en")
        ed.shutdown()
        b.close()


def test_an_order_the_map_cannot_route_says_why_in_chinese(qtbot, editor, site):
    """The draft's reason comes from the Qt-free order builder as a record: a point that is not
    on the map reads Chinese after a switch, and nothing can be sent."""
    from kctool.ui import i18n

    missing = max(pt.id for pt in site.points) + 1000
    editor.point_edit.setText(f"{site.points[0].id}, {missing}")
    editor.add_button.click()
    en = editor.result_label.text()
    assert en == f"Cannot build the order: no route from point {site.points[0].id} to point {missing}: " \
                 f"point {missing} is not on the map", en
    assert not editor.send_button.isEnabled()
    try:
        i18n.set_language("zh")
        assert editor.result_label.text() == (
            f"无法生成订单：从点 {site.points[0].id} 到点 {missing} 没有路线：点 {missing} 不在地图上")
    finally:
        i18n.set_language("en")


# -- a refused Send (the controller's arming gate in the session bridge) ---------------------------

@pytest.fixture
def disarmed(qtbot, settings, store, sim):
    """The assembled application talking to the simulator as an external vehicle, disarmed."""
    from apphelpers import app_window_factory, docks_of

    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    _window, controller = make()
    host, port = sim.addresses[0]
    controller.profiles.select(controller.profiles.add("site", "disarmed", ConnectionProfile.single(host, port)))
    assert not controller.armed and not controller.profiles.is_simulator()
    controller.bridge.sent = []
    controller.bridge.datagram_sent.connect(lambda ev: controller.bridge.sent.append(p.decode(ev.data)))
    yield controller, docks_of(controller).orders
    cleanup()


def row_states(editor: OrderEditor) -> list[tuple[str, int, bool]]:
    """(kind, sequence, sent) of every row the editor shows, as the rows widget holds them."""
    rows = editor.rows
    return [rows.topLevelItem(i).data(0, ROLE_ROW) for i in range(rows.topLevelItemCount())]


def click(qtbot, button) -> None:
    from PySide6.QtCore import Qt

    assert button.isEnabled()
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)


def test_a_refused_send_marks_no_row_sent_and_says_why(qtbot, disarmed, sim):
    controller, ed = disarmed
    bodies: list[dict] = []
    ed.order_sent.connect(bodies.append)
    ids = three_points(sim, ed.site_provider())
    ed.point_edit.setText(", ".join(map(str, ids[:2])))
    click(qtbot, ed.add_button)
    draft_rows = row_states(ed)
    assert draft_rows and not any(sent for _k, _s, sent in draft_rows)

    click(qtbot, ed.send_button)  # disarmed: the bridge's gate refuses it
    assert "Not sent" in ed.result_label.text() and "Disarmed" in ed.result_label.text()
    assert row_states(ed) == draft_rows  # still the draft: nothing is shown as sent
    assert ed.targets == ids[:2] and not ed.active and bodies == []
    assert (ed.order_id_edit.text(), ed.task_key_edit.text()) == ("1", "1")  # no order id used up
    assert not ed.extend_button.isEnabled() and not ed.pause_button.isEnabled()
    assert sent(controller.bridge, 0xAE) == []

    controller.set_armed(True)  # the same draft, now let through: its rows are sent, as order 1
    click(qtbot, ed.send_button)
    qtbot.waitUntil(lambda: ed.last_exec_code is not None, timeout=3000)
    assert [b["order_id"] for b in sent(controller.bridge, 0xAE)] == [1] and len(bodies) == 1
    assert [(k, s) for k, s, _ in row_states(ed)] == [(k, s) for k, s, _ in draft_rows]
    assert all(sent_ for _k, _s, sent_ in row_states(ed)) and ed.active


def test_a_refused_extend_keeps_its_rows_a_draft_and_the_task_key(qtbot, disarmed, sim):
    controller, ed = disarmed
    ids = three_points(sim, ed.site_provider())
    controller.set_armed(True)
    ed.add_points(ids[:2])
    click(qtbot, ed.send_button)
    qtbot.waitUntil(lambda: ed.last_exec_code is not None, timeout=3000)
    first = row_states(ed)
    ed.add_points([ids[2]])
    assert ed.task_key_edit.text() == "1 → 2"

    controller.set_armed(False)
    click(qtbot, ed.extend_button)
    assert "Not sent" in ed.result_label.text() and "Disarmed" in ed.result_label.text()
    after = row_states(ed)
    assert after[:len(first)] == first and after[len(first):]  # the new rows are there…
    assert not any(s for _k, _s, s in after[len(first):])  # …and not sent
    assert ed.task_key_edit.text() == "1 → 2" and ed.targets == [ids[2]]
    assert len(sent(controller.bridge, 0xAE)) == 1

    controller.set_armed(True)
    ed.last_exec_code = None
    click(qtbot, ed.extend_button)
    qtbot.waitUntil(lambda: ed.last_exec_code is not None, timeout=3000)
    second = sent(controller.bridge, 0xAE)[1]
    assert (second["order_id"], second["task_key"]) == (1, 2)  # the refused try counted no key
    assert all(s for _k, _s, s in row_states(ed))
