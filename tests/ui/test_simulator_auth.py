"""The built-in simulator's authorisation code in its settings dialog (issue 12 §2): a wrong
code is marked and blocks Start, a field code is what the simulator then expects, and
"accept any" answers every code."""

from __future__ import annotations

import pytest
from apphelpers import app_window_factory

from kctool.protocol.header import ExecCode

FIELD_CODE = "0123456789ABCDEFFEDCBA9876543210"


@pytest.fixture
def make_app_window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=False)
    yield make
    cleanup()


def test_auth_code_field_marks_bad_input_and_configures_the_simulator(qtbot, make_app_window):
    from kctool.ui.simcontrol import SimulatorDialog

    window, controller = make_app_window(demo=True)
    dlg = SimulatorDialog(controller.simulator, window)
    qtbot.addWidget(dlg)
    dlg.show()
    dlg.auth_edit.setText("0123 zz")
    assert dlg.auth_error.isVisible() and "hex" in dlg.auth_error.text() and not dlg.start_button.isEnabled()
    dlg.auth_edit.setText("0123")
    assert "16" in dlg.auth_error.text() and not dlg.start_button.isEnabled()
    dlg.auth_edit.setText(FIELD_CODE)
    assert not dlg.auth_error.isVisible() and dlg.start_button.isEnabled()

    dlg.start_button.click()  # the simulator now expects the field code; the profile sends the spec's
    assert controller.server.config.auth_code == bytes.fromhex(FIELD_CODE)
    ex = controller.send(0x17)
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert ex.reply is not None and ex.reply.exec_code == ExecCode.AUTH
    assert any(d.code == "auth-mismatch" for d in ex.reply.diagnostics)

    dlg.any_auth_check.setChecked(True)
    dlg.start_button.click()
    assert controller.server.config.accept_any_auth
    assert controller.settings.get("simulator/auth_code") == FIELD_CODE
    ex = controller.send(0x17)
    qtbot.waitUntil(lambda: ex.done, timeout=3000)
    assert ex.reply.exec_code == 0 and not any(d.code == "auth-mismatch" for d in ex.reply.diagnostics)
    assert "auth=any" in controller.server.control("status")


def test_reply_panel_shows_a_zero_variable_as_00_and_an_auth_mismatch(qtbot, make_app_window):
    from kctool.ui.simcontrol import SimulatorDialog

    window, controller = make_app_window(demo=True)
    controller.simulator.server.control("var IsCarry 0")
    window.select_command(0x01, {"name": "IsCarry"})
    wb = window.workbench
    assert wb.can_send(), wb.send_block_reason()
    wb.send_button.click()
    panel = wb.reply_panel
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == 0x01, timeout=3000)
    item = panel.find_item("body.value")
    assert item is not None and item.text(1) == "00"  # zero, never "(empty)"

    dlg = SimulatorDialog(controller.simulator, window)
    qtbot.addWidget(dlg)
    dlg.auth_edit.setText(FIELD_CODE)
    dlg.start_button.click()
    window.select_command(0x17, {})
    wb.send_button.click()
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == 0x17, timeout=3000)
    assert any(d.code == "auth-mismatch" for d in panel.packet().diagnostics)
    texts = [panel.tree.topLevelItem(i).text(0) + " " + panel.tree.topLevelItem(i).text(1)
             for i in range(panel.tree.topLevelItemCount())]
    from PySide6.QtWidgets import QLabel

    shown = " ".join(texts + [w.text() for w in panel.findChildren(QLabel)])
    assert "auth-mismatch" in shown or "authorisation code" in shown, shown[:500]
