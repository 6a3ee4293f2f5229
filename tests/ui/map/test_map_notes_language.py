"""The map's notes follow a language switch (issue 13 §7): a pick note, a canvas note and the map's
status line, written in English, read Chinese after switching — in the map's status line and in
the window's status bar — and English again after switching back."""

from __future__ import annotations

from apphelpers import docks_of

from kctool.ui import i18n
from kctool.ui.map.view import Tool


def test_a_pick_note_is_shown_again_in_chinese(qtbot, laptop_app):
    window, controller = laptop_app
    window.workspaces.switch("drive")
    maps = docks_of(controller).map
    view, panel = maps.view, maps.dock.panel
    qtbot.waitUntil(lambda: view.site is not None, timeout=5000)
    point = view.site.points[0]
    view.set_tool(Tool.TARGET)
    view.pick_at(point.x, point.y)
    english = f"Navigate to point {point.id} filled in — press Send to send it"
    assert panel.info.text() == english
    assert window.statusBar().currentMessage() == english

    window.set_language("zh")
    chinese = f"已填入导航到点 {point.id} — 按“发送”发出"
    assert panel.info.text() == chinese and panel.info.toolTip() == chinese
    assert window.statusBar().currentMessage() == chinese
    window.set_language("en")
    assert panel.info.text() == english


def test_a_canvas_note_and_the_map_line_follow_the_language(qtbot, laptop_app):
    window, controller = laptop_app
    maps = docks_of(controller).map
    view, panel = maps.view, maps.dock.panel
    qtbot.waitUntil(lambda: view.site is not None, timeout=5000)
    site = view.site
    panel.on_map_loaded(site)  # the map's line, as when it was opened
    line = panel.info.text()
    assert line.endswith(f": {len(site.points)} points, {len(site.curves)} paths, {len(site.areas)} areas")
    i18n.set_language("zh")
    assert panel.info.text().endswith(f"：{len(site.points)} 个点，{len(site.curves)} 条路径，{len(site.areas)} 个区域")
    i18n.set_language("en")
    assert panel.info.text() == line

    b = view.map_bounds()
    far = b.right() + 100 * view.pixel_size() * 12  # a hundred pick radii off the map: no point there
    assert view.point_near(far, b.bottom()) is None
    view.set_tool(Tool.TARGET)
    view.pick_at(far, b.bottom())
    assert panel.info.text() == "No point here"
    i18n.set_language("zh")
    assert panel.info.text() == "此处没有点"
