"""The status strip sits under the connection bar in every workspace, fed without polling."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from apphelpers import app_window_factory, docks_of  # noqa: E402

from kctool.ui.status.strip import StatusStrip  # noqa: E402
from kctool.ui.workspaces import WORKSPACES  # noqa: E402


@pytest.fixture
def demo(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make()
    cleanup()


def test_the_strip_is_under_the_connection_bar_in_every_workspace(qtbot, demo):
    window, controller = demo
    strip = window.findChild(StatusStrip, "statusStrip")
    bar = docks_of(controller).live.strip_bar
    assert window.toolBarArea(bar) == window.toolBarArea(window.top_toolbar)
    assert window.toolBarBreak(bar)  # its own row, below the connection bar
    for name in WORKSPACES:
        window.workspaces.switch(name)
        qtbot.wait(50)
        assert strip.isVisible(), name
        assert bar.geometry().top() >= window.top_toolbar.geometry().bottom(), name
    window.workspaces.switch("drive")  # the map's subscription feeds it
    qtbot.waitUntil(lambda: strip.labels["mode"].text() == "Mode: automatic", timeout=5000)
    assert strip.polls_sent == 0 and not strip.poll_check.isChecked()
