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
