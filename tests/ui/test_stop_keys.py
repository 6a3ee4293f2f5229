"""STOP from every window and dialog (issue 14 §3): F12 and Esc are STOP in the main window, in
docks, in non-modal and modal dialogs and message boxes; one press is one STOP; Esc still closes
the box; the STOP's cancels leave first, 50 ms apart, ahead of anything queued."""

from __future__ import annotations

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QDialog, QLineEdit, QMessageBox, QVBoxLayout

from kctool import protocol as p
from kctool.session.profile import ConnectionProfile


@pytest.fixture
def app_window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make()
    cleanup()


def count_stops(window) -> list:
    got = []
    window.stop_requested.connect(lambda: got.append(1))
    return got


@pytest.mark.parametrize("key", [Qt.Key.Key_F12, Qt.Key.Key_Escape])
def test_stop_key_in_the_main_window_and_a_dock_is_one_stop(qtbot, window, key):
    got = count_stops(window)
    qtbot.keyClick(window.command_tree.filter_edit, key)
    assert len(got) == 1
    qtbot.keyClick(window.presets, key)
    assert len(got) == 2


@pytest.mark.parametrize("key", [Qt.Key.Key_F12, Qt.Key.Key_Escape])
def test_stop_key_in_a_modal_message_box(qtbot, window, key):
    got = count_stops(window)
    box = QMessageBox(QMessageBox.Icon.Warning, "t", "a task editor's message", QMessageBox.StandardButton.Ok, window)
    box.setWindowModality(Qt.WindowModality.ApplicationModal)
    box.show()
    qtbot.waitExposed(box)
    assert QApplication.activeModalWidget() is box
    qtbot.keyClick(box, key)
    assert len(got) == 1
    # Esc keeps its second meaning there: the box closes (after STOP went out); F12 leaves it open
    assert box.isVisible() == (key == Qt.Key.Key_F12)
    box.close()


def test_stop_key_in_a_non_modal_dialog_with_a_text_field(qtbot, window):
    got = count_stops(window)
    dlg = QDialog(window)
    edit = QLineEdit(dlg)
    QVBoxLayout(dlg).addWidget(edit)
    dlg.show()
    qtbot.waitExposed(dlg)
    qtbot.keyClick(edit, Qt.Key.Key_F12)
    qtbot.keyClick(edit, Qt.Key.Key_F12, Qt.KeyboardModifier.NoModifier)
    assert len(got) == 2 and dlg.isVisible()
    qtbot.keyClick(edit, Qt.Key.Key_Escape)
    assert len(got) == 3 and not dlg.isVisible()


def test_stop_from_a_task_editor_message_box_sends_the_cancels_first(qtbot, app_window):
    window, controller = app_window
    qr = docks_of(controller).tasks.qr
    qr.show_problem("Send task", "something the engineer must read")
    box = qr.message_box
    box.setWindowModality(Qt.WindowModality.ApplicationModal)
    box.show()
    qtbot.waitExposed(box)
    host, port = controller.server.addresses[0]
    # one endpoint (a real controller's single port), 500 ms pacing, disarmed: STOP needs no arming
    controller.profiles.select(controller.profiles.add("bench", "slow", ConnectionProfile.single(
        host, port, pacing_ms=500)))
    for _ in range(3):
        controller.bridge.request(0x17)  # queued behind the 500 ms pacing
    sent = []
    controller.bridge.datagram_sent.connect(lambda ev: sent.append((ev.time, p.decode(ev.data).command.code)))
    qtbot.keyClick(box, Qt.Key.Key_F12)
    qtbot.waitUntil(lambda: len(sent) >= 4, timeout=3000)
    codes = [c for _, c in sent[:4]]
    assert codes[:3] == [0x16, 0xF0, 0xE1] and codes[3] == 0xAF  # the cancels, then the status query
    gaps = [b - a for (a, _), (b, _) in zip(sent[:4], sent[1:4])]
    assert all(0.045 <= g < 0.2 for g in gaps), gaps  # back to back at the controller's 50 ms, not 500
    box.close()
