"""Issue 7, end to end: a new user builds, edits, stores and sends a task with the real GUI
(`create_main(demo=True)`), starts it, and watches the simulated vehicle follow it on the map.

- QR (0xF5 + 0xF0) on the QR demo map: Path tool clicks → Build from map → edit a segment's
  speed → Update → Send (progress bar to the end) → 0xF0 start → the marker drives to the end.
- Magnetic (0xE0 + 0xE1) on the QR demo map: landmarks + tagmarks typed into the forms.
- Dispatch (0xAE) on the demo warehouse with a fork-lift action: Send, Follow, action finished.

The built-in simulator is switched through its control (settings + start), time scale 20.
"""

from __future__ import annotations

import math

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import QPoint, QPointF, Qt

from kctool.maps import RouteError, RouteGraph
from kctool.protocol import actions as A
from kctool.resources import resource_path
from kctool.tasks import TaskKind, UploadState
from kctool.ui.map.view import Tool

QR_MAP = resource_path("maps", "demo-qr.xmap")
WAREHOUSE = resource_path("maps", "demo-warehouse.xmap")
TIME_SCALE = 20.0
NEAR = 0.15  # m: "the marker is at that point"


# -- helpers ------------------------------------------------------------------------------------
@pytest.fixture
def app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    window.workspaces.switch("tasks")  # the task editors with the map beside them
    yield window, controller
    cleanup()


def switch_simulator(qtbot, controller, map_path) -> None:
    """What Simulator ▸ Settings… ▸ map, ready, time scale ▸ Restart does."""
    sim = controller.simulator
    sim.settings.set("simulator/map_path", str(map_path))
    sim.settings.set("simulator/ready", True)
    sim.set_time_scale(TIME_SCALE)
    with qtbot.waitSignal(controller.simulator_changed, timeout=5000):
        assert sim.start() is not None
    server = controller.server
    assert server is not None and server.running if hasattr(server, "running") else server is not None
    assert server.config.time_scale == TIME_SCALE
    view = docks_of(controller).map.view
    qtbot.waitUntil(lambda: view.site is not None and view.site.header.name == server.sim.site.site.header.name,
                    timeout=3000)
    assert controller.connected()[0]


def start_point(controller):
    with controller.server.locked() as s:
        pid = s.vehicle.point_id
        pose = s.vehicle.pose
    assert pid, "the simulated vehicle does not stand on a map point"
    return pid, (pose.x, pose.y)


def marker(controller):
    return docks_of(controller).map.view.vehicle_item(controller.profile.name)


def marker_xy(controller):
    item = marker(controller)
    return None if item is None else (item.x, item.y)


def sim_value(controller, read):
    with controller.server.locked() as s:
        return read(s.vehicle)


def wait_marker_at(qtbot, controller, xy, timeout=5000, near=NEAR) -> None:
    def there():
        m = marker_xy(controller)
        return m is not None and math.dist(m, xy) < near
    qtbot.waitUntil(there, timeout=timeout)


class Track:
    """Every marker position seen while waiting (the user watching the map)."""

    def __init__(self, controller) -> None:
        self.controller = controller
        self.seen: list[tuple[float, float]] = []

    def sample(self):
        m = marker_xy(self.controller)
        if m is not None and (not self.seen or self.seen[-1] != m):
            self.seen.append(m)
        return m

    def wait_until_at(self, qtbot, xy, timeout=10000) -> None:
        def there():
            m = self.sample()
            return m is not None and math.dist(m, xy) < NEAR
        qtbot.waitUntil(there, timeout=timeout)


def click_map_point(qtbot, view, point_id: int) -> None:
    """A real left click on the point, through the viewport."""
    pt = view.site.point(point_id)
    scene = view.view_box.mapViewToScene(QPointF(pt.x, pt.y))
    pos = view.mapFromScene(scene)
    qtbot.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     QPoint(int(round(pos.x())), int(round(pos.y()))))


def show_tab(controller, widget) -> None:
    window = controller.window
    window.docks["tasks"].show()
    window.docks["tasks"].raise_()
    tabs = docks_of(controller).tasks.tabs
    for i in range(tabs.count()):
        if tabs.widget(i).widget() is widget:
            tabs.setCurrentIndex(i)
            return
    raise AssertionError("editor not in the Tasks dock")


def send_and_wait(qtbot, controller, code, body):
    ex = controller.send(code, body)
    assert ex is not None
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert ex.reply is not None and ex.reply.exec_code == 0, (code, ex.state, ex.reply)
    return ex


def start_and_wait(qtbot, editor):
    assert editor.start_button.isEnabled()
    editor.start_button.click()
    ex = editor._start_exchange
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert ex.reply is not None and ex.reply.exec_code == 0, (ex.state, ex.reply)
    assert "exec 0x00" in editor.status_label.text()
    return ex


def neighbour_chain(site, start: int, n: int) -> list[int]:
    """`n` points from `start`, each joined to the previous by a curve, going straight on."""
    g = RouteGraph(site)
    chain = [start]
    while len(chain) < n:
        here = chain[-1]
        nxt = [b for b, _, _ in g.adjacency.get(here, ()) if b not in chain]
        assert nxt, f"no unvisited neighbour of point {here}"
        if len(chain) >= 2:  # prefer continuing in the same direction (one straight row)
            a, b = site.point(chain[-2]), site.point(here)
            d = (b.x - a.x, b.y - a.y)
            nxt.sort(key=lambda c: -((site.point(c).x - b.x) * d[0] + (site.point(c).y - b.y) * d[1]))
        chain.append(nxt[0])
    return chain


# -- QR -----------------------------------------------------------------------------------------
def test_qr_task_built_on_the_map_is_followed(qtbot, app):
    window, controller = app
    switch_simulator(qtbot, controller, QR_MAP)
    view = docks_of(controller).map.view
    start, start_xy = start_point(controller)
    wait_marker_at(qtbot, controller, start_xy)

    chain = neighbour_chain(view.site, start, 4)
    qr = docks_of(controller).tasks.qr
    show_tab(controller, qr)
    assert qr.kind is TaskKind.LONG_QR and qr.map_view is view
    view.fit_to_map()
    view.set_tool(Tool.PATH)
    picked = []
    view.path_picked.connect(picked.append)
    for pid in chain:
        click_map_point(qtbot, view, pid)
    assert view.path_waypoints == chain, (view.path_waypoints, chain)
    assert picked and picked[-1] == chain

    qtbot.mouseClick(qr.map_button, Qt.MouseButton.LeftButton)
    segs = qr.segment_list.segments.to_list()
    tags = [view.site.point(pid).qr_id for pid in chain[1:]]
    assert [s["end_tag_id"] for s in segs] == tags, qr.log.toPlainText()

    # adjust segment 2: a slower speed, typed into the form, then Update (stores it in the list)
    lst = qr.segment_list
    lst.select_row(1)
    assert lst.current_row() == 1 and lst.update_button.isEnabled()
    new_speed = max(10, segs[1]["speed"] // 2) if segs[1]["speed"] else 25
    lst.form.editors["speed"].setValue(new_speed)
    qtbot.mouseClick(lst.update_button, Qt.MouseButton.LeftButton)
    assert lst.segments[1]["speed"] == new_speed
    assert lst.model.rowCount() == len(segs)
    assert not [f for f in qr.findings if f.severity.label == "error"], [str(f) for f in qr.findings]

    # send 0xF5: the progress bar runs to all packets acknowledged
    assert qr.send_button.isEnabled()
    with qtbot.waitSignal(qr.upload_finished, timeout=10000) as blocker:
        qtbot.mouseClick(qr.send_button, Qt.MouseButton.LeftButton)
    result = blocker.args[0]
    assert result.state is UploadState.DONE, result.message
    qtbot.waitUntil(lambda: qr.progress.maximum() >= 1 and qr.progress.value() == qr.progress.maximum(),
                    timeout=3000)
    assert qr.progress.text() == f"packet {qr.progress.maximum()}/{qr.progress.maximum()}"
    with controller.server.locked() as s:
        task = s.vehicle.task
        assert task is not None and task.source == 0xF5 and not task.started
        assert [leg.tag["segment"]["speed"] for leg in task.drive.legs][1] == new_speed

    # the editor's Start (0xF0 control 3): the marker leaves the start point and ends on the last pick
    track = Track(controller)
    track.sample()
    start_and_wait(qtbot, qr)
    end = view.site.point(chain[-1])
    track.wait_until_at(qtbot, (end.x, end.y), timeout=10000)
    assert math.dist(track.seen[-1], start_xy) > 1.0
    qtbot.waitUntil(lambda: sim_value(controller, lambda v: v.task.run_status) == 0x00, timeout=5000)
    wait_marker_at(qtbot, controller, (end.x, end.y), near=0.01)
    with controller.server.locked() as s:
        assert s.vehicle.last_tag_id == end.qr_id
        assert math.dist((s.vehicle.pose.x, s.vehicle.pose.y), (end.x, end.y)) < 0.01
        assert s.vehicle.task.run_status == 0x00  # done
    # the vehicle's point id after a QR drive: see test_qr_drive_leaves_the_vehicle_on_a_map_point


# -- magnetic -----------------------------------------------------------------------------------
def type_fields(form, **values):
    for name, v in values.items():
        form.editors[name].setValue(v)


def test_magnetic_task_is_followed(qtbot, app):
    window, controller = app
    switch_simulator(qtbot, controller, QR_MAP)
    view = docks_of(controller).map.view
    start, start_xy = start_point(controller)
    wait_marker_at(qtbot, controller, start_xy)
    chain = neighbour_chain(view.site, start, 3)  # magnetic tags = the map's point ids

    mag = docks_of(controller).tasks.magnetic
    show_tab(controller, mag)
    lm, tg = mag.lists["landmarks"], mag.lists["tagmarks"]
    for sid in (1, 2):
        a, b = view.site.point(chain[sid - 1]), view.site.point(chain[sid])
        type_fields(lm.form, segment_id=sid, length=int(round(math.dist((a.x, a.y), (b.x, b.y)) * 100)), speed=50)
        qtbot.mouseClick(lm.store_button, Qt.MouseButton.LeftButton)
    for sid, tag in ((1, chain[0]), (1, chain[1]), (2, chain[1]), (2, chain[2])):
        type_fields(tg.form, segment_id=sid, tag_id=tag)
        qtbot.mouseClick(tg.store_button, Qt.MouseButton.LeftButton)
    assert lm.model.rowCount() == 2 and tg.model.rowCount() == 4
    # adjust landmark 2's speed and Update
    lm.select_row(1)
    type_fields(lm.form, speed=40)
    qtbot.mouseClick(lm.update_button, Qt.MouseButton.LeftButton)
    assert mag.task.segments[1]["speed"] == 40
    assert not [f for f in mag.findings if f.severity.label == "error"], [str(f) for f in mag.findings]

    with qtbot.waitSignal(mag.upload_finished, timeout=10000) as blocker:
        qtbot.mouseClick(mag.send_button, Qt.MouseButton.LeftButton)
    result = blocker.args[0]
    assert result.state is UploadState.DONE, result.message
    assert (mag.progress.value(), mag.progress.maximum()) == (1, 1)
    with controller.server.locked() as s:
        task = s.vehicle.task
        assert task is not None and task.kind == "magnetic" and not task.started

    track = Track(controller)
    track.sample()
    start_and_wait(qtbot, mag)  # the editor's Start: 0xE1 control 3
    end = view.site.point(chain[-1])
    track.wait_until_at(qtbot, (end.x, end.y), timeout=10000)
    assert math.dist(track.seen[-1], start_xy) > 1.0
    qtbot.waitUntil(lambda: sim_value(controller, lambda v: v.task.nav_status) == 4, timeout=5000)  # done
    wait_marker_at(qtbot, controller, (end.x, end.y), near=0.05)


# -- dispatch order -----------------------------------------------------------------------------
def test_dispatch_order_with_a_fork_lift_is_followed(qtbot, app):
    window, controller = app
    switch_simulator(qtbot, controller, QR_MAP)  # as a user who did the QR task first
    switch_simulator(qtbot, controller, WAREHOUSE)
    view = docks_of(controller).map.view
    assert view.site.header.name == "demo-warehouse"
    start, start_xy = start_point(controller)
    wait_marker_at(qtbot, controller, start_xy)

    g = RouteGraph(view.site)

    def reach(b):
        try:
            return len(g.route(start, b).steps) >= 2
        except RouteError:
            return False

    far = next(pt.id for pt in view.site.points if pt.id != start and reach(pt.id))
    ids = [start, g.route(start, far).steps[0].end, far]

    orders = docks_of(controller).orders
    show_tab(controller, orders)
    orders.point_edit.setText(", ".join(map(str, ids)))
    qtbot.mouseClick(orders.add_button, Qt.MouseButton.LeftButton)
    assert orders.targets == ids
    last = orders.draft.points[-1]["sequence"]
    orders.select_row("point", last)
    orders.set_action_type(A.FORK_LIFT)
    orders.params_form.editors["height"].set_value(0.3)
    orders.params_form.editors["move"].set_value(1)
    qtbot.mouseClick(orders.add_action_button, Qt.MouseButton.LeftButton)
    fork = orders.draft_actions[("point", last)][-1]

    track = Track(controller)
    track.sample()
    assert orders.send_button.isEnabled()
    qtbot.mouseClick(orders.send_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: orders.last_exec_code is not None, timeout=3000)
    assert orders.last_exec_code == 0x00, orders.result_label.text()

    orders.set_follow(True)
    assert orders.following
    qtbot.waitUntil(lambda: orders.progress is not None and orders.progress.ours, timeout=3000)
    end = view.site.point(ids[-1])
    track.wait_until_at(qtbot, (end.x, end.y), timeout=15000)
    assert math.dist(track.seen[-1], start_xy) > 0.5
    def vehicle_done():
        with controller.server.locked() as s:
            return s.vehicle.actions.states.get(fork["action_id"]) is not None and not s.vehicle.busy \
                and not s.vehicle.actions.running
    qtbot.waitUntil(vehicle_done, timeout=10000)
    with controller.server.locked() as s:
        assert s.vehicle.point_id == ids[-1]
        assert s.vehicle.fork_height == pytest.approx(0.3, abs=0.01)
    # Follow's own pushes (shared with the map's live feed) show the action finished
    qtbot.waitUntil(lambda: orders.action_state_text(fork["action_id"]) == "finished", timeout=5000)
    qtbot.waitUntil(lambda: orders.progress.done, timeout=5000)
    assert "done" in orders.state_value.text()
    orders.set_follow(False)


def send_order_and_follow(qtbot, controller):
    switch_simulator(qtbot, controller, WAREHOUSE)
    view = docks_of(controller).map.view
    start, start_xy = start_point(controller)
    wait_marker_at(qtbot, controller, start_xy)
    g = RouteGraph(view.site)
    far = next(pt.id for pt in view.site.points if pt.id != start and _reach(g, start, pt.id))
    ids = [start, g.route(start, far).steps[0].end, far]
    orders = docks_of(controller).orders
    show_tab(controller, orders)
    orders.add_points(ids)
    last = orders.draft.points[-1]["sequence"]
    orders.select_row("point", last)
    orders.set_action_type(A.FORK_LIFT)
    orders.params_form.editors["height"].set_value(0.3)
    orders.params_form.editors["move"].set_value(1)
    orders.add_action_button.click()
    fork = orders.draft_actions[("point", last)][-1]
    orders.send_button.click()
    qtbot.waitUntil(lambda: orders.last_exec_code is not None, timeout=3000)
    assert orders.last_exec_code == 0x00, orders.result_label.text()
    orders.set_follow(True)
    return orders, fork


def _reach(g, a, b) -> bool:
    try:
        return len(g.route(a, b).steps) >= 2
    except RouteError:
        return False


# -- regressions: pushes shared by two subscribers; QR legs between map points ------------------------
def test_follow_pushes_reach_the_order_editor_while_the_map_is_live(qtbot, app):
    window, controller = app
    orders, fork = send_order_and_follow(qtbot, controller)
    qtbot.waitUntil(lambda: orders.action_state_text(fork["action_id"]) == "finished", timeout=10000)


def test_a_second_qr_task_starts_where_the_first_ended(qtbot, app):
    window, controller = app
    switch_simulator(qtbot, controller, QR_MAP)
    view = docks_of(controller).map.view
    start, start_xy = start_point(controller)
    qr = docks_of(controller).tasks.qr
    first = neighbour_chain(view.site, start, 3)
    for chain in (first, neighbour_chain(view.site, first[-1], 3)):
        assert qr.build_from_map(chain)
        with qtbot.waitSignal(qr.upload_finished, timeout=10000) as blocker:
            assert qr.send()
        assert blocker.args[0].state is UploadState.DONE, blocker.args[0].message
        send_and_wait(qtbot, controller, 0xF0, {"control": 3})
        end = view.site.point(chain[-1])
        wait_marker_at(qtbot, controller, (end.x, end.y), timeout=10000)
        with controller.server.locked() as s:
            assert s.vehicle.point_id == chain[-1]
