"""Every map tool reachable without the "»" overflow menu (issue 13 §6), at the narrowest map dock:
the Tasks workspace at 1280×720, in Chinese (longer texts) as in English — the search box and the
Legend included; each shows a tooltip (icons-only rows name their tool there)."""

from __future__ import annotations

import pytest
from apphelpers import docks_of
from PySide6.QtWidgets import QToolBar, QToolButton

from kctool.ui import i18n


@pytest.fixture
def app(laptop_app):
    return laptop_app


def unreachable(panel) -> list[str]:
    out = []
    for tb in panel.findChildren(QToolBar):
        if not tb.isVisible():
            continue
        ext = tb.findChild(QToolButton, "qt_toolbar_ext_button")
        if ext is not None and ext.isVisible():
            out.append(f"{tb.objectName() or 'toolbar'}: » shown")
        for a in tb.actions():
            if a.isSeparator() or not a.isVisible():
                continue
            w = tb.widgetForAction(a)
            name = a.text() or (w.objectName() if w is not None else "") or type(w).__name__
            if w is None or not w.isVisible() or w.geometry().right() > tb.width() or w.geometry().left() < 0:
                if w is not None and not w.sizeHint().width() and not a.text():
                    continue  # a spacer
                out.append(f"{name}: hidden")
            elif (a.text() or w.objectName() == "mapSearch") and not (a.toolTip() or w.toolTip()):
                out.append(f"{name}: no tooltip")
    return out


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_every_map_tool_reachable_in_the_tasks_workspace(qtbot, app, lang):
    window, controller = app
    i18n.set_language(lang)
    window.workspaces.switch("tasks")
    window.reset_layout()  # the workspace as on first start (the screenshots' layout)
    qtbot.wait(100)
    panel = docks_of(controller).map.dock.panel
    assert panel.isVisible() and panel.width() < 700  # the narrow dock this is about
    assert panel.search.isVisible() and panel.search.width() >= 100
    bad = unreachable(panel)
    assert not bad, f"map width {panel.width()}: {bad}"
