"""Picking with real mouse events on the viewport (QTest), plus the tools' own paths."""

from __future__ import annotations

import math

import pytest
from mapcanvas_helpers import viewport_pos
from PySide6.QtCore import QPoint, Qt
from PySide6.QtTest import QTest

from kctool.tasks import targets
from kctool.ui.map.view import Tool


def click(view, x: float, y: float, modifier=Qt.KeyboardModifier.NoModifier) -> None:  # noqa: ANN001
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, modifier, viewport_pos(view, x, y))


def test_clicking_a_point_with_the_target_tool_emits_its_id(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool(Tool.TARGET)
    p = v.site.point(42)
    with qtbot.waitSignal(v.point_picked, timeout=2000) as sig:
        click(v, p.x + 0.05, p.y - 0.05)  # a little off: within the pick tolerance
    assert sig.args == [42]
    q = v.site.point(44)
    with qtbot.waitSignals([v.point_picked, v.targets_changed], timeout=2000):
        click(v, q.x, q.y)
    assert v.picked_targets == [42, 44]
    assert [t[0] for t in v.picks.targets] == [42, 44]
    p_ = targets.order_from_points(v.site, v.picked_targets)
    assert p_["points"][0]["point_id"] == 42 and p_["points"][-1]["point_id"] == 44


def test_a_click_away_from_points_picks_nothing(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool(Tool.TARGET)
    with qtbot.assertNotEmitted(v.point_picked):
        click(v, 12.5, 31.0)  # between roads
    v.set_tool(Tool.SELECT)
    p = v.site.point(42)
    with qtbot.assertNotEmitted(v.point_picked):
        click(v, p.x, p.y)
    assert v.picks.highlight == (p.x, p.y)


def test_path_tool_routes_between_clicked_points(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool(Tool.PATH)
    a, b = v.site.point(1), v.site.point(4)
    click(v, a.x, a.y)
    with qtbot.waitSignal(v.path_picked, timeout=2000) as sig:
        click(v, b.x, b.y)
    assert sig.args[0] == targets.expand_path(v.site, [1, 4])
    assert v.path_waypoints == [1, 4]
    assert len(v.picks.path_xy) >= 2
    c = v.site.point(136)
    with qtbot.waitSignal(v.path_picked, timeout=2000) as sig:  # shift-click in Target extends
        v.set_tool(Tool.TARGET)
        click(v, c.x, c.y, Qt.KeyboardModifier.ShiftModifier)
    assert sig.args[0][-1] == 136 and sig.args[0][:4] == [1, 2, 3, 4]
    QTest.keyClick(v, Qt.Key.Key_Backspace)  # the clear key (Esc is STOP everywhere)
    assert v.path_waypoints == [] and len(v.picks.path_xy) == 0


def test_pose_tool_press_drag_gives_position_and_drag_heading(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool(Tool.POSE)
    x0, y0 = 20.0, 10.0
    start = viewport_pos(v, x0, y0)
    vp = v.viewport()
    with qtbot.waitSignal(v.pose_picked, timeout=2000) as sig:
        QTest.mousePress(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        for k in range(1, 9):  # up and to the right on screen: +45° in the map (y up)
            QTest.mouseMove(vp, start + QPoint(8 * k, -8 * k))
        end = start + QPoint(64, -64)
        QTest.mouseRelease(vp, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    x, y, theta = sig.args
    px = v.pixel_size()
    assert x == pytest.approx(x0, abs=2 * px) and y == pytest.approx(y0, abs=2 * px)
    assert theta == pytest.approx(math.pi / 4, abs=0.03)
    assert v.picks.pose == pytest.approx((x, y, theta))
    body = targets.relocate_body(*sig.args)
    assert body["angle"] == pytest.approx(theta)


def test_point_on_path_gives_the_nearest_spot_and_the_tangent(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool(Tool.POINT_ON_PATH)
    a, b = v.site.point(2), v.site.point(3)  # straight road along x
    with qtbot.waitSignal(v.point_on_path_picked, timeout=2000) as sig:
        click(v, (a.x + b.x) / 2, a.y + 0.2)
    start_id, end_id, x, y, theta = sig.args
    assert {start_id, end_id} == {2, 3}
    curve = v.site.curve_between(start_id, end_id)
    assert (curve.start_id, curve.end_id) == (start_id, end_id)
    assert y == pytest.approx(a.y, abs=1e-6) and x == pytest.approx((a.x + b.x) / 2, abs=0.1)
    ea, eb = v.site.point(start_id), v.site.point(end_id)
    assert theta == pytest.approx(math.atan2(eb.y - ea.y, eb.x - ea.x), abs=1e-6)
    assert v.picks.spot is not None


def test_pick_at_goes_through_the_same_path_as_a_click(warehouse_view, qtbot) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_tool("target")
    p = v.site.point(100)
    with qtbot.waitSignal(v.point_picked, timeout=1000) as sig:
        v.pick_at(p.x, p.y)
    assert sig.args == [100]
