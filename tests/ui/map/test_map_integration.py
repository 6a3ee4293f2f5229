"""The map dock in the main window, wired to a real session and simulator (kctool.ui.map.integration).

Real clicks and drags on the map viewport fill the request forms (and their hex) without
sending anything; the vehicle marker follows the simulator through the live status source;
the source falls back to polling and stops when the map is hidden.
"""

from __future__ import annotations

import math

import pytest
from mapcanvas_helpers import WAREHOUSE, viewport_pos
from PySide6.QtCore import QObject, QPoint, Qt, Signal
from PySide6.QtTest import QTest

from kctool import protocol as p
from kctool.maps import RouteError, load_map
from kctool.session.events import Subscription, SubscriptionChanged
from kctool.session.profile import ConnectionProfile, Endpoint
from kctool.sim import SimConfig, SimServer
from kctool.tasks import targets
from kctool.ui.map import formfill, integration
from kctool.ui.map.integration import LIVE_OFF, LIVE_POLLING, LIVE_SUBSCRIPTION, attach_map
from kctool.ui.map.view import Tool
from kctool.ui.session_bridge import SessionBridge

HEADER = p.HEADER_SIZE


# -- fixtures -------------------------------------------------------------------------------------

@pytest.fixture
def sim():
    with SimServer(SimConfig(map_path=WAREHOUSE, ready=True, time_scale=20), ports=[0]) as server:
        yield server


@pytest.fixture
def bridge(sim):
    host, port = sim.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port))
    b.sent = []  # (command code, tag) of every datagram that left
    b.datagram_sent.connect(lambda ev: b.sent.append(
        (ev.exchange.command.code, getattr(ev.exchange.tag, "caller_tag", ev.exchange.tag))))
    yield b
    b.close()


@pytest.fixture
def attached(window, bridge, sim, qtbot):
    """The main window with the map attached to the session and showing the simulator's map."""
    m = attach_map(window, bridge, site=sim, vehicle_id="sim-1")
    roomy(window)
    qtbot.waitUntil(lambda: m.view.width() > 400 and m.view.height() > 300, timeout=3000)
    m.view.fit_to_map()
    yield m
    m.detach()


def roomy(window) -> None:  # noqa: ANN001
    """Room for the map: the Drive workspace, where the map is large."""
    window.workspaces.switch("drive")
    window.resize(1600, 1000)
    window.resizeDocks([window.docks["map"]], [900], Qt.Orientation.Horizontal)


def click(view, x: float, y: float, modifier=Qt.KeyboardModifier.NoModifier) -> None:  # noqa: ANN001
    pos = viewport_pos(view, x, y)
    assert view.viewport().rect().contains(pos), "the point is outside the map viewport"
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, modifier, pos)


def hex_data(window) -> bytes:  # noqa: ANN001
    data = window.workbench.request_bytes()
    assert data is not None, window.workbench.send_block_reason()
    return data[HEADER:]


def sent_motion(bridge) -> list:  # noqa: ANN001
    return [code for code, _ in bridge.sent if code in (0x14, 0x16, 0xAE)]


# -- picking → forms ------------------------------------------------------------------------------

def test_a_target_click_fills_the_0x16_form_and_its_hex_and_sends_nothing(attached, window, bridge, qtbot):  # noqa: ANN001
    m = attached
    window.select_command(0x16, {"traffic_control": 1, "operation": 2, "point_id": "9",
                                 "path_points": [1, 2], "specify_path": 1})
    m.view.set_tool(Tool.TARGET)
    pt = m.view.site.point(42)
    with qtbot.waitSignal(m.form_filled, timeout=2000):
        click(m.view, pt.x + 0.05, pt.y - 0.05)
    body = window.current_body()
    assert window.current_command().code == 0x16
    assert body["point_id"] == "42" and body["mode"] == 0 and body["specify_path"] == 0
    assert body["path_points"] == []
    assert body["traffic_control"] == 1  # the user's choice survives
    assert body["operation"] == 0  # "pause" is no way to go somewhere: start
    expected = {**targets.navigate_to_point_body(42), "traffic_control": 1}
    assert hex_data(window) == p.encode_request(0x16, expected)[HEADER:]
    assert hex_data(window) == p.encode_request(0x16, body)[HEADER:]
    # a second click replaces the goal: one flag, one point
    q = m.view.site.point(44)
    click(m.view, q.x, q.y)
    assert window.current_body()["point_id"] == "44"
    assert m.view.picked_targets == [44]
    assert sent_motion(bridge) == []


def test_a_pose_drag_fills_the_0x14_form(attached, window, bridge, qtbot):  # noqa: ANN001
    m = attached
    m.view.set_tool(Tool.POSE)
    x0, y0 = 20.0, 10.0
    start = viewport_pos(m.view, x0, y0)
    vp = m.view.viewport()
    with qtbot.waitSignal(m.form_filled, timeout=2000):
        QTest.mousePress(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        for k in range(1, 9):  # up and to the left on screen: +135° in the map (y up)
            QTest.mouseMove(vp, start + QPoint(-6 * k, -6 * k))
        QTest.mouseRelease(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                           start + QPoint(-48, -48))
    assert window.current_command().code == 0x14
    body = window.current_body()
    px = m.view.pixel_size()
    assert body["x"] == pytest.approx(x0, abs=2 * px) and body["y"] == pytest.approx(y0, abs=2 * px)
    assert body["angle"] == pytest.approx(3 * math.pi / 4, abs=0.03)
    assert hex_data(window) == p.encode_request(0x14, body)[HEADER:]
    assert sent_motion(bridge) == []


def test_with_0xae_selected_three_clicks_build_a_routed_order(attached, window, bridge, qtbot):  # noqa: ANN001
    m = attached
    window.select_command(0xAE, {"order_id": 7, "task_key": 3})
    m.view.set_tool(Tool.TARGET)
    for pid in (2, 4, 7):
        pt = m.view.site.point(pid)
        with qtbot.waitSignal(m.form_filled, timeout=2000):
            click(m.view, pt.x, pt.y)
    assert window.current_command().code == 0xAE
    body = window.current_body()
    want = targets.order_from_points(m.view.site, [2, 4, 7])
    assert [q["point_id"] for q in body["points"]] == [2, 3, 4, 5, 6, 7]
    assert [q["sequence"] for q in body["points"]] == [0, 2, 4, 6, 8, 10]
    assert [c["sequence"] for c in body["paths"]] == [1, 3, 5, 7, 9]
    assert [c["path_id"] for c in body["paths"]] == [c["path_id"] for c in want["paths"]]
    curves = [m.view.site.curve_between(a, b).id for a, b in zip([2, 3, 4, 5, 6], [3, 4, 5, 6, 7])]
    assert [c["path_id"] for c in body["paths"]] == curves
    assert (body["order_id"], body["task_key"]) == (7, 3)  # the form's own ids stay
    assert m.view.picked_targets == [2, 4, 7]
    assert hex_data(window) == p.encode_request(0xAE, body)[HEADER:]
    assert sent_motion(bridge) == []


def test_path_and_point_on_path_tools_fill_0x16(attached, window, qtbot):  # noqa: ANN001
    m = attached
    m.view.set_tool(Tool.PATH)
    a, b = m.view.site.point(1), m.view.site.point(4)
    click(m.view, a.x, a.y)
    with qtbot.waitSignal(m.form_filled, timeout=2000):
        click(m.view, b.x, b.y)
    body = window.current_body()
    assert (body["specify_path"], body["point_id"], body["path_points"]) == (1, "4", [1, 2, 3, 4])
    assert hex_data(window) == p.encode_request(0x16, targets.specified_path_body([1, 2, 3, 4]))[HEADER:]

    m.view.set_tool(Tool.POINT_ON_PATH)
    a, b = m.view.site.point(2), m.view.site.point(3)
    with qtbot.waitSignal(m.form_filled, timeout=2000):
        click(m.view, (a.x + b.x) / 2, a.y + 0.2)
    body = window.current_body()
    assert body["mode"] == 1 and {body["path_start_id"], body["path_end_id"]} == {2, 3}
    assert body["target_y"] == pytest.approx(a.y, abs=1e-5)
    assert body["path_points"] == [] and body["point_id"] == ""
    assert hex_data(window) == p.encode_request(0x16, body)[HEADER:]


def test_target_flags_follow_the_meaning_of_the_form(attached, window):  # noqa: ANN001
    m = attached
    m.view.set_tool(Tool.TARGET)
    m.view.pick_at(*_xy(m, 42))
    assert m.view.picked_targets == [42]
    window.select_command(0xAE)
    assert m.view.picked_targets == []
    m.view.pick_at(*_xy(m, 2))
    m.view.pick_at(*_xy(m, 2))  # the order's end again: nothing changes
    assert [q["point_id"] for q in window.current_body()["points"]] == [2]
    assert m.view.picked_targets == [2]
    m.view.set_tool(Tool.PATH)  # a path pick leaves the order: its flags go
    m.view.pick_at(*_xy(m, 3))
    m.view.pick_at(*_xy(m, 4))
    assert window.current_command().code == 0x16 and m.view.picked_targets == []


def _xy(m, pid: int) -> tuple[float, float]:  # noqa: ANN001
    pt = m.view.site.point(pid)
    return pt.x, pt.y


# -- live vehicle ---------------------------------------------------------------------------------

def test_the_marker_follows_the_simulator_while_it_navigates(attached, window, bridge, sim, qtbot):  # noqa: ANN001
    m = attached
    feed = m.feed()
    assert feed.live_mode == LIVE_SUBSCRIPTION
    qtbot.waitUntil(lambda: m.view.vehicle_item("sim-1") is not None, timeout=3000)
    item = m.view.vehicle_item("sim-1")
    start = (item.x, item.y)
    assert start == pytest.approx((5.0, 0.0), abs=0.05)  # the map's first landmark

    m.view.set_tool(Tool.TARGET)
    goal = m.view.site.point(4)
    click(m.view, goal.x, goal.y)
    assert sent_motion(bridge) == []
    bridge.request(0x16, window.current_body())  # what Send does
    qtbot.waitUntil(lambda: math.dist((item.x, item.y), start) > 0.5, timeout=5000)
    route = m.view.vehicle_route("sim-1")
    qtbot.waitUntil(lambda: 4 in route.remaining_ids or math.dist((item.x, item.y), (goal.x, goal.y)) < 0.2,
                    timeout=5000)
    qtbot.waitUntil(lambda: math.dist((item.x, item.y), (goal.x, goal.y)) < 0.1, timeout=10000)
    with sim.locked() as s:
        assert math.dist(s.vehicle.pose[:2], (goal.x, goal.y)) < 0.1
    sub = feed.subscription
    assert sub is not None and sub.confirmed and sub.pushes > 0
    assert feed.live_mode == LIVE_SUBSCRIPTION
    # everything the map sent itself is tagged for it (the 0xB1 by the session for the map)
    own = [tag for code, tag in bridge.sent if code != 0x16]
    assert own and all(isinstance(t, tuple) and t[0] == "map" for t in own)
    assert {code for code, _ in bridge.sent} <= {0x16, 0x17, 0x1D, 0xB1}


def test_replies_to_the_users_own_requests_move_the_marker_too(window, bridge, sim, qtbot):  # noqa: ANN001
    m = attach_map(window, bridge, site=sim, vehicle_id="v", live=False)
    try:
        assert m.feed().live_mode == LIVE_OFF
        with sim.locked() as s:
            s.place(42)
        bridge.request(0x17, tag="user")
        qtbot.waitUntil(lambda: m.view.vehicle_item("v") is not None, timeout=3000)
        assert (m.view.vehicle_item("v").x, m.view.vehicle_item("v").y) == pytest.approx((10.0, 20.0), abs=0.05)
        assert {code for code, _ in bridge.sent} == {0x17}
    finally:
        m.detach()


def test_the_live_source_stops_when_the_map_is_hidden_and_on_detach(attached, window, bridge, qtbot):  # noqa: ANN001
    m = attached
    feed = m.feed()
    qtbot.waitUntil(lambda: feed.subscription is not None and feed.subscription.confirmed, timeout=3000)
    sub = feed.subscription
    window.docks["map"].hide()
    assert feed.live_mode == LIVE_OFF and not sub.active
    window.docks["map"].show()
    qtbot.waitUntil(lambda: feed.live_mode == LIVE_SUBSCRIPTION, timeout=2000)
    sub2 = feed.subscription
    assert sub2 is not sub and sub2.active
    m.set_connected(False)
    assert feed.live_mode == LIVE_OFF and not sub2.active
    m.set_connected(True)
    assert feed.live_mode == LIVE_SUBSCRIPTION
    m.detach()
    assert feed.live_mode == LIVE_OFF and not bridge.session.subscriptions


class FakeBridge(QObject):
    """The SessionBridge surface the feed uses, with a hand-driven clock."""

    reply_received = Signal(object, object, float)
    pushed = Signal(object, object)
    subscription_changed = Signal(object)

    def __init__(self) -> None:
        super().__init__()
        self.t = 100.0
        self.requests: list = []
        self.subs: list[Subscription] = []

    def now(self) -> float:
        return self.t

    def subscribe(self, items, **kw):  # noqa: ANN001, ANN201
        sub = Subscription(len(self.subs) + 1, "u", Endpoint("127.0.0.1"), tuple(items), tag=kw.get("tag"))
        self.subs.append(sub)
        return sub

    def unsubscribe(self, sub) -> None:  # noqa: ANN001
        sub.active = False

    def request(self, command, body=None, **kw):  # noqa: ANN001, ANN201
        ex = type("Ex", (), {"done": True})()
        self.requests.append((command, kw.get("tag"), kw.get("retries")))
        return ex

    def cancel(self, ex) -> None:  # noqa: ANN001
        pass


def test_a_refused_or_silent_subscription_falls_back_to_polling(window, qtbot):  # noqa: ANN001
    fake = FakeBridge()
    window.workspaces.switch("drive")  # the map shown: its live status runs
    m = attach_map(window, fake, site=WAREHOUSE)
    qtbot.waitUntil(lambda: m.view.site is not None, timeout=10_000)  # loaded in the worker
    try:
        feed = m.feed()
        assert feed.live_mode == LIVE_SUBSCRIPTION
        assert fake.subs[0].items == ((0xAF, integration.PUSH_INTERVAL_MS, integration.PUSH_DURATION_MS),)
        assert fake.subs[0].tag[0] == "map"
        # refused: poll 0x17 + 0x1D, tagged, no retries
        fake.requests.clear()
        fake.subscription_changed.emit(SubscriptionChanged(fake.subs[0], "refused", "errcode 1"))
        assert feed.live_mode == LIVE_POLLING and feed.subscription is None
        qtbot.waitUntil(lambda: len(fake.requests) >= 4, timeout=3000)  # a round at once, then on the timer
        assert {c for c, _, _ in fake.requests} == {0x17, 0x1D}
        assert all(tag[0] == "map" and retries == 0 for _, tag, retries in fake.requests)
        # hidden and shown again: a new subscription; silent for NO_PUSH_S: polling
        window.docks["map"].hide()
        window.docks["map"].show()
        qtbot.waitUntil(lambda: feed.live_mode == LIVE_SUBSCRIPTION, timeout=2000)
        fake.t += integration.NO_PUSH_S + 0.1
        qtbot.waitUntil(lambda: feed.live_mode == LIVE_POLLING, timeout=2000)
        assert feed.subscription is fake.subs[-1] and feed.subscription.active  # kept, renewed
        # pushes arrive after all: back to them
        packet = p.decode(p.encode_reply(0xAF, _agv_status(12.0, 3.0)))
        fake.pushed.emit(feed.subscription, packet)
        assert feed.live_mode == LIVE_SUBSCRIPTION
        item = m.view.vehicle_item("vehicle")
        assert (item.x, item.y) == pytest.approx((12.0, 3.0))
    finally:
        m.detach()


def _agv_status(x: float, y: float) -> dict:
    return {"location": {"x": x, "y": y, "theta": 0.5, "last_point_id": 2, "confidence": 97},
            "task": {"points": [], "paths": []}}


def test_an_idle_0xaf_keeps_the_0x1d_route_but_an_order_route_replaces_it(window, qtbot):  # noqa: ANN001
    fake = FakeBridge()
    m = attach_map(window, fake, site=WAREHOUSE, live=False)
    qtbot.waitUntil(lambda: m.view.site is not None, timeout=10_000)  # loaded in the worker
    try:
        nav = p.decode(p.encode_reply(0x1D, {"status": 2, "target_id": 4, "passed_points": [1],
                                             "remaining_points": [2, 3, 4]}))
        fake.reply_received.emit(None, nav, 0.01)
        route = m.view.vehicle_route("vehicle")
        assert route.remaining_ids == (2, 3, 4)
        fake.pushed.emit(None, p.decode(p.encode_reply(0xAF, _agv_status(6.0, 0.0))))
        assert route.remaining_ids == (2, 3, 4)  # 0xAF knows nothing of a 0x16 route
        assert m.view.vehicle_item("vehicle").x == pytest.approx(6.0)
        order = _agv_status(6.0, 0.0)
        order["task"] = {"order_id": 1, "task_key": 1, "points": [{"sequence": 0, "id": 2}, {"sequence": 2, "id": 42}],
                         "paths": []}
        fake.pushed.emit(None, p.decode(p.encode_reply(0xAF, order)))
        assert route.remaining_ids == (2, 42)
        fake.pushed.emit(None, p.decode(p.encode_reply(0xAF, _agv_status(6.0, 0.0))))
        assert route.remaining_ids == ()  # the order is over
    finally:
        m.detach()


def test_the_simulators_map_is_loaded_when_it_changes(window, qtbot):  # noqa: ANN001
    m = attach_map(window, None)
    try:
        assert m.view.site is None and not m.feeds
        with SimServer(SimConfig(map_path=WAREHOUSE), ports=[0]) as server:
            m.on_simulator_changed(server)
            assert m.view.site is server.sim.site.site
        m.on_simulator_changed(None)
        assert m.view.site is not None  # the map stays
    finally:
        m.detach()


def test_the_field_sample_renders_in_the_window(window, qtbot, field_map_path):  # noqa: ANN001
    window.workspaces.switch("drive")
    m = attach_map(window, None, site=field_map_path)
    qtbot.waitUntil(lambda: m.view.site is not None, timeout=10_000)  # loaded in the worker
    roomy(window)
    try:
        assert m.view.site is not None and m.view.site.path
        counts = m.view.counts()
        assert sum(counts["points"].values()) == len(m.view.site.points) > 0
        assert counts["curves"] + counts["forbidden"] > 0
        qtbot.waitUntil(lambda: m.view.width() > 300, timeout=3000)
        img = m.view.grab().toImage()
        colours = {img.pixel(x, y) for x in range(0, img.width(), 7) for y in range(0, img.height(), 7)}
        assert len(colours) > 8  # something is drawn beyond background and grid
    finally:
        m.detach()


# -- the Qt-free helpers --------------------------------------------------------------------------

def test_appending_to_an_order_routes_like_order_from_points():
    site = load_map(WAREHOUSE)
    body = None
    for pid in (2, 4, 42):
        body = formfill.append_to_order(site, body, pid)
    want = targets.order_from_points(site, [2, 4, 42])
    assert body["points"] == want["points"] and body["paths"] == want["paths"]
    assert formfill.append_to_order(site, body, 42) == body  # the same last point: no change
    with pytest.raises(RouteError):
        formfill.append_to_order(site, body, 99999)


def test_navigate_body_keeps_how_but_not_where():
    current = {"operation": 4, "mode": 1, "traffic_control": 1, "speed_factor": 0.5,
               "forbidden_paths": [{"start_id": 1, "end_id": 2}], "target_x": 3.0, "path_points": [1, 2]}
    body = formfill.navigate_body(targets.navigate_to_point_body(9), current)
    assert body == {"operation": 4, "mode": 0, "specify_path": 0, "point_id": "9", "traffic_control": 1,
                    "speed_factor": 0.5, "forbidden_paths": [{"start_id": 1, "end_id": 2}]}
    assert formfill.navigate_body(targets.navigate_to_point_body(9), {"operation": 1})["operation"] == 0
