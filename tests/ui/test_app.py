"""Starting the GUI: `kctool --demo` is a connected workbench; the bare `kctool` opens the GUI."""

from __future__ import annotations

import subprocess
import sys

import pytest
from apphelpers import app_window_factory
from PySide6.QtCore import Qt

from kctool.ui.app import create_main, parse_args
from kctool.ui.connection import GOOD, SIMULATOR_KEY


@pytest.fixture
def demo(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make()
    cleanup()


def field(panel, label):
    tree = panel.tree
    for i in range(tree.topLevelItemCount()):
        item = tree.topLevelItem(i)
        if item.text(0) == label:
            return item.text(1)
    raise AssertionError(f"no field {label!r} in the reply tree")


def test_demo_is_connected_and_0x17_shows_its_fields(qtbot, demo):
    window, controller = demo
    assert controller.server is not None and controller.server.running
    assert controller.profiles.current_key == SIMULATOR_KEY
    assert controller.profile.endpoints and all(ep.host == "127.0.0.1" for ep in controller.profile.endpoints.values())
    assert window.top_toolbar.widgetForAction(window.top_toolbar.actions()[0]) is controller.bar
    assert "&Simulator" in [a.text() for a in window.menuBar().actions()]
    window.select_command(0x17)
    wb = window.workbench
    assert wb.can_send(), wb.send_block_reason()
    qtbot.mouseClick(wb.send_button, Qt.MouseButton.LeftButton)
    panel = wb.reply_panel
    # the map dock's live status shares the bridge: wait for this reply, not the first one
    qtbot.waitUntil(lambda: panel.state() == "reply", timeout=3000)
    assert panel.packet().exec_code == 0 and panel.packet().command.code == 0x17
    assert "exec 0x00" in panel.banner.text() and "RTT" in panel.banner.text()
    assert field(panel, "mode") == "1 (automatic)"
    assert field(panel, "current map name") == "'demo-warehouse'"
    # a ready simulator reports what a relocated and confirmed vehicle does (issue 12 §5)
    assert field(panel, "localisation state") == "3 (done)"
    assert controller.bar.status()[0] == GOOD


def test_first_start_without_profiles_opens_on_the_simulator(qtbot, settings, store):
    parts = create_main(settings, demo=False, store=store)
    window, controller = parts.window, parts.controller
    qtbot.addWidget(window)
    try:
        assert controller.profiles.current_key == SIMULATOR_KEY and controller.server is not None
        assert controller.connected() == (True, "")
    finally:
        controller.shutdown()
        window.close()


def test_gui_options():
    assert parse_args(["--demo"]).demo and not parse_args([]).demo
    assert parse_args(["--demo", "-style", "fusion"]).demo


def test_bare_kctool_and_demo_hand_over_to_the_gui(monkeypatch):
    import kctool.ui.app as app_module
    from kctool import cli

    seen = []
    monkeypatch.setattr(app_module, "run", lambda argv: seen.append(argv) or 0)
    assert cli.main([]) == 0
    assert cli.main(["--demo"]) == 0
    assert seen == [["kctool"], ["kctool", "--demo"]]


def test_the_cli_imports_no_qt_until_the_gui_starts():
    code = ("import sys, kctool.cli as c; c.build_parser(); "
            "print(any(m.startswith('PySide6') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.stdout.strip() == "False", out.stderr
