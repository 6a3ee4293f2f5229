"""Form ↔ hex view links, the command tree filter, STOP and send/reply with a fake responder."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QPoint, Qt

from kctool import protocol as p


def byte_pos(view, offset: int) -> QPoint:
    row = offset // view.per_row - view.verticalScrollBar().value()
    return QPoint(view.x_of_hex(offset % view.per_row) + 2, row * view.row_h + view.row_h // 2)


def test_field_focus_highlights_its_bytes(qtbot, window):
    window.select_command(0xF5, {"segments": [{"speed": 1}, {"speed": 2}, {"speed": 3}]})
    wb = window.workbench
    wb.form.select_path("segments[2].speed")
    span = wb.hex_panel.span("body.segments[2].speed")
    qtbot.waitUntil(lambda: wb.hex_panel.hex.selection() == (span.offset, span.size))
    assert span.size == 2 and span.offset == 28 + 16 + 2 * 16 + 12


def test_clicking_bytes_selects_the_field(qtbot, window):
    window.select_command(0xF5, {"segments": [{"speed": 1}, {"speed": 2}]})
    wb = window.workbench
    wb.form.table("segments").select_row(0)
    span = wb.hex_panel.span("body.segments[1].heading")
    view = wb.hex_panel.hex
    with qtbot.waitSignal(wb.hex_panel.field_clicked) as sig:
        qtbot.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=byte_pos(view, span.offset + 1))
    assert sig.args == ["body.segments[1].heading"]
    table = wb.form.table("segments")
    assert table.current_row() == 1
    editor = wb.form.editor("segments[1].heading")
    qtbot.waitUntil(editor.hasFocus)
    assert view.selection() == (span.offset, span.size)


def test_hover_names_the_field(qtbot, window):
    window.select_command(0x16, {"point_id": "7"})
    panel = window.workbench.hex_panel
    span = panel.span("body.point_id")
    with qtbot.waitSignal(panel.field_hovered) as sig:
        qtbot.mouseMove(panel.hex.viewport(), byte_pos(panel.hex, span.offset + 3))
    assert sig.args == ["body.point_id"]
    assert "point_id" in panel.status.text()
    assert panel.hex._hover == (span.offset, span.size)


def test_explain_tab_shows_the_core_text(qtbot, window):
    window.select_command(0x16, {"point_id": "A7"})
    panel = window.workbench.hex_panel
    panel.tabs.setCurrentWidget(panel.explain)
    text = panel.explain.toPlainText()
    assert "point_id" in text and "'A7'" in text and text.startswith("offset")


@pytest.mark.parametrize("typed, code", [("0x17", 0x17), ("17", 0x17), ("run_status", 0x17),
                                         ("navigation control", 0x16), ("导航控制", 0x16), ("ae", 0xAE)])
def test_command_filter(qtbot, window, typed, code):
    tree = window.command_tree
    if typed.isascii():
        qtbot.keyClicks(tree.filter_edit, typed)
    else:  # QTest cannot type characters outside Latin-1
        tree.filter_edit.setText(typed)
    codes = [c.code for c in tree.visible_commands()]
    assert code in codes
    if typed in ("0x17", "17"):
        assert 0x11 not in codes  # decimal 17 is not a code
    qtbot.keyClick(tree.filter_edit, Qt.Key.Key_Return)
    assert window.current_command().code == codes[0]


def test_selecting_in_the_tree_shows_the_form(qtbot, window):
    tree = window.command_tree
    with qtbot.waitSignal(window.command_changed):
        tree.select_command(0xF0)
    assert window.current_command().code == 0xF0
    assert window.workbench.form.editor("control") is not None


def test_stop_button_and_shortcuts(qtbot, window):
    with qtbot.waitSignal(window.stop_requested):
        qtbot.mouseClick(window.stop_button, Qt.MouseButton.LeftButton)
    window.workbench.repeat_check.setChecked(True)
    with qtbot.waitSignal(window.stop_requested):
        qtbot.keyClick(window.command_tree.filter_edit, Qt.Key.Key_F12)
    assert not window.workbench.repeat_check.isChecked()
    with qtbot.waitSignal(window.stop_requested):
        qtbot.keyClick(window.command_tree.filter_edit, Qt.Key.Key_Escape)


class FakeResponder:
    """Answers every request like a controller would, through the real codec."""

    def __init__(self, window, exec_code=0):
        self.window = window
        self.exec_code = exec_code
        self.seen = []

    def on_send_requested(self, command, body):
        self.seen.append((command, body))
        self.window.show_sending(command, 7)
        reply_body = {"total_segments": body.get("total_segments", 1), "angle_limit": 45} \
            if command.code == 0xF5 else None
        data = p.encode_reply(command, reply_body, sequence=7, exec_code=self.exec_code)
        self.window.show_reply(p.decode(data, explain=True), 2.5)


def test_send_with_fake_responder_shows_the_reply(qtbot, window):
    fake = FakeResponder(window)
    window.send_requested.connect(fake.on_send_requested)
    window.select_command(0xF5, {"total_segments": 4, "segments": [{"speed": 5}]})
    with qtbot.waitSignal(window.send_requested):
        qtbot.keyClick(window.workbench.form.editor("total_segments"), Qt.Key.Key_Return,
                       Qt.KeyboardModifier.ControlModifier)
    cmd, body = fake.seen[0]
    assert cmd.code == 0xF5 and body["total_segments"] == 4
    panel = window.workbench.reply_panel
    assert panel.state() == "reply"
    assert panel.find_item("body.total_segments").text(1) == "4"
    assert panel.find_item("body.angle_limit").text(1) == "45 °"
    assert panel.find_item("body.angle_limit_enabled").text(1) == "0 (disabled)"
    assert "success" in panel.banner.text() and "#1b5e20" in panel.banner.text()
    assert "2.5 ms" in panel.banner.text()
    assert panel.raw.data() == p.encode_reply(0xF5, {"total_segments": 4, "angle_limit": 45}, sequence=7)


def test_failed_exec_code_is_red(qtbot, window):
    fake = FakeResponder(window, exec_code=0x80)
    window.send_requested.connect(fake.on_send_requested)
    window.select_command(0x17)
    qtbot.mouseClick(window.workbench.send_button, Qt.MouseButton.LeftButton)
    banner = window.workbench.reply_panel.banner
    assert "#b71c1c" in banner.text() and "0x80" in banner.text()
    assert banner.property("state") == "bad"


def test_timeout_display(qtbot, window):
    cmd = p.REGISTRY.get(0x17)
    window.show_sending(cmd, 3)
    assert "waiting" in window.workbench.reply_panel.banner.text()
    window.show_timeout(cmd, 500, attempts=3)
    panel = window.workbench.reply_panel
    assert panel.state() == "timeout" and panel.banner.property("state") == "timeout"
    assert "timed out" in panel.banner.text() and "500 ms" in panel.banner.text() and "3 attempts" in panel.banner.text()
    assert panel.tree.topLevelItemCount() == 0


def test_gating_connected_and_armed(qtbot, window):
    window.select_command(0x16)
    window.set_armed(False, "disarmed: press ARM")
    assert not window.workbench.can_send() and "ARM" in window.workbench.send_block_reason()
    window.select_command(0x17)  # a read is not gated by arming
    assert window.workbench.can_send()
    window.set_connected(False, "not connected")
    assert window.workbench.send_block_reason() == "not connected"


def test_repeat_toggle_emits(qtbot, window):
    window.select_command(0x17)
    wb = window.workbench
    wb.interval_spin.setValue(250)
    with qtbot.waitSignal(window.repeat_changed) as sig:
        wb.repeat_check.setChecked(True)
    assert sig.args == [True, 250]
    with qtbot.waitSignal(window.repeat_changed) as sig:
        window.select_command(0x15)  # another command ends Repeat
    assert sig.args == [False, 250]


def test_the_hex_view_shows_16_columns_or_wraps_to_8(qtbot, window):
    from kctool.ui.hexview.view import BYTES_PER_ROW, NARROW_BYTES_PER_ROW

    window.select_command(0xF5, {"segments": [{"speed": 1}]})
    hexview = window.workbench.hex_panel.hex
    hexview.resize(900, 200)
    qtbot.wait(10)
    assert hexview.per_row == BYTES_PER_ROW and hexview.horizontalScrollBar().maximum() == 0
    hexview.resize(330, 200)  # too narrow for 16: 8 a row, nothing cut
    qtbot.wait(10)
    assert hexview.per_row == NARROW_BYTES_PER_ROW
    assert hexview.content_width() <= hexview.viewport().width() + hexview.char_w
    assert hexview.offset_at(byte_pos(hexview, 9)) == 9
