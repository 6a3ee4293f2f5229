"""The generated request forms: values typed into widgets give the codec's bytes."""

from __future__ import annotations

from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.ui.forms.editors import EnumEditor, NumberEditor, TextEditor


def set_number(qtbot, editor: NumberEditor, value) -> None:
    editor.lineEdit().selectAll()
    qtbot.keyClicks(editor.lineEdit(), str(value))


def choose(editor: EnumEditor, code: int) -> None:
    editor.setCurrentIndex(editor.findData(code))


SEGMENTS = [
    {"end_tag_id": 11, "segment_id": 1, "dx": 1500, "dy": 0, "heading": 0, "speed": 80},
    {"end_tag_id": 12, "segment_id": 2, "dx": 0, "dy": -1200, "heading": 900, "speed": 60},
    {"end_tag_id": 13, "segment_id": 3, "dx": -800, "dy": 0, "heading": 1800, "speed": 40},
]


def test_f5_three_segments_typed_give_the_codec_bytes(qtbot, window):
    window.select_command(0xF5)
    form = window.workbench.form
    set_number(qtbot, form.editor("total_segments"), 3)
    table = form.table("segments")
    for i, seg in enumerate(SEGMENTS):
        if i >= table.row_count():  # the defaults may already hold the first row (count ≥ 1)
            qtbot.mouseClick(table.add_button, Qt.MouseButton.LeftButton)
        else:
            table.select_row(i)
        assert table.current_row() == i
        for name, value in seg.items():
            set_number(qtbot, form.editor(f"segments[{i}].{name}"), value)
    choose(form.editor("segments[2].stop"), 1)
    expected = p.encode_request(0xF5, {"total_segments": 3, "segments": [dict(s) for s in SEGMENTS[:2]]
                                       + [dict(SEGMENTS[2], stop=1)]})
    assert window.workbench.hex_panel.data() == expected
    assert window.workbench.request_bytes() == expected
    assert table.count_label.text().startswith("3 of 1–30")


def test_navigate_point_id_typed(qtbot, window):
    window.select_command(0x16)
    form = window.workbench.form
    editor = form.editor("point_id")
    assert isinstance(editor, TextEditor) and editor.maxLength() == 8
    qtbot.keyClicks(editor, "P12")
    choose(form.editor("operation"), 0)
    expected = p.encode_request(0x16, {"point_id": "P12"})
    assert window.workbench.hex_panel.data() == expected


def test_out_of_range_heading_marks_the_field_and_blocks_send(qtbot, window):
    window.select_command(0xF5, {"segments": [{}]})
    form = window.workbench.form
    heading = form.editor("segments[0].heading")
    set_number(qtbot, heading, 4000)
    wb = window.workbench
    assert not wb.send_button.isEnabled()
    assert "segments[0].heading" in wb.send_block_reason() and "0…3599 0.1°" in wb.send_block_reason()
    assert wb.problem_list.isVisible() and "segments[0].heading" in wb.problem_list.text.text()
    # the reason is said once, in the list (the disabled Send says it in its tooltip)
    assert not wb.error_label.isVisible() and "out of range" in wb.send_button.toolTip()
    # and no bytes: the last ones that could be built are not what is typed
    assert wb.hex_panel.data() == b"" and not wb.hex_panel.copy_button.isEnabled()
    assert "No datagram yet" in wb.hex_panel.status.text() and "segments[0].heading" in wb.hex_panel.status.text()
    assert heading.invalid() and "0…3599" in heading.toolTip()
    assert "border" in heading.styleSheet()
    with qtbot.assertNotEmitted(window.send_requested):
        wb.send()
    set_number(qtbot, heading, 3599)
    assert wb.send_button.isEnabled() and not heading.invalid()
    assert wb.hex_panel.data() == p.encode_request(0xF5, wb.form.body(), sequence=wb.hex_panel.data()[0x12]
                                                   | wb.hex_panel.data()[0x13] << 8, auth_code=wb.hex_panel.data()[:16])
    assert wb.hex_panel.copy_button.isEnabled() and "No datagram" not in wb.hex_panel.status.text()


def test_an_unbuildable_form_never_shows_the_previous_commands_bytes(qtbot, window):
    window.select_command(0x17)
    assert window.workbench.hex_panel.data()[0x15] == 0x17
    window.select_command(0x16)  # its target point id is required and still empty
    wb = window.workbench
    assert not wb.send_button.isEnabled() and wb.problems()
    assert wb.hex_panel.data() == b"" and not wb.hex_panel.copy_button.isEnabled()


def test_error_in_an_unselected_row_marks_that_row(qtbot, window):
    window.select_command(0xF5, {"segments": [{"heading": 10}, {"heading": 5000}]})
    table = window.workbench.form.table("segments")
    table.select_row(0)
    assert 1 in table.model._errors
    table.select_row(1)
    assert window.workbench.form.editor("segments[1].heading").invalid()


def test_order_variant_switch_relays_points(qtbot, window):
    window.select_command(0xAE, {"points": []})
    form = window.workbench.form
    table = form.table("points")
    qtbot.mouseClick(table.add_button, Qt.MouseButton.LeftButton)
    assert form.editor("points[0].point_id") is not None
    assert form.editor("points[0].dynamic_kind") is None
    choose(form.editor("navigation_mode"), 1)
    assert table.case.title == "Point(free)"
    assert form.editor("points[0].point_id") is None
    choose(form.editor("points[0].dynamic_kind"), 1)  # free coordinate: x/y
    set_number(qtbot, form.editor("points[0].target.x"), "1.5")
    body = window.current_body()
    assert body["navigation_mode"] == 1 and body["points"][0]["target"] == {"x": 1.5, "y": 0.0}
    assert window.workbench.hex_panel.data() == p.encode_request(0xAE, body)


def test_nested_actions_and_action_params_variant(qtbot, window):
    window.select_command(0xAE, {"points": []})
    form = window.workbench.form
    qtbot.mouseClick(form.table("points").add_button, Qt.MouseButton.LeftButton)
    actions = form.table("points[0].actions")
    qtbot.mouseClick(actions.add_button, Qt.MouseButton.LeftButton)
    assert form.editor("points[0].actions[0].params.stop_now") is not None  # pause
    choose(form.editor("points[0].actions[0].action_type"), 0x12)  # fork lift
    set_number(qtbot, form.editor("points[0].actions[0].params.height"), "0.75")
    body = window.current_body()
    action = body["points"][0]["actions"][0]
    assert action["action_type"] == 0x12 and action["params"]["height"] == 0.75
    assert window.workbench.hex_panel.data() == p.encode_request(0xAE, body)
    # an open enum accepts a code outside its list: raw parameter bytes
    editor = form.editor("points[0].actions[0].action_type")
    editor.setEditText("0x30")
    assert window.current_body()["points"][0]["actions"][0]["action_type"] == 0x30


def test_table_row_operations(qtbot, window):
    window.select_command(0xF5, {"segments": [{"end_tag_id": 1}, {"end_tag_id": 2}]})
    table = window.workbench.form.table("segments")
    table.select_row(0)
    qtbot.mouseClick(table.down_button, Qt.MouseButton.LeftButton)
    tags = lambda: [s["end_tag_id"] for s in window.current_body()["segments"]]  # noqa: E731
    assert tags() == [2, 1] and table.current_row() == 1
    qtbot.mouseClick(table.duplicate_button, Qt.MouseButton.LeftButton)
    assert tags() == [2, 1, 1] and table.current_row() == 2
    qtbot.mouseClick(table.up_button, Qt.MouseButton.LeftButton)
    qtbot.mouseClick(table.remove_button, Qt.MouseButton.LeftButton)
    assert tags() == [2, 1]


def test_bad_hex_text_is_a_local_error(qtbot, window):
    window.select_command(0x00, {"name": "speed"})
    editor = window.workbench.form.editor("value")
    qtbot.keyClicks(editor, "01 0")
    assert not window.workbench.can_send()
    assert "value" in window.workbench.send_block_reason() and editor.invalid()
    qtbot.keyClicks(editor, "2")
    assert window.workbench.can_send()
    assert window.current_body()["value"] == b"\x01\x02"
