"""Nothing goes out that the engineer did not type (issue 13 §1): each case types the bad value
into the real form of the assembled workbench on the built-in simulator, tries every way to send
(Send button, Ctrl+Enter, Repeat) and proves no such request reached the simulator."""

from __future__ import annotations

import math

import pytest
from apphelpers import app_window_factory
from PySide6.QtCore import QLocale, Qt

from kctool import protocol as p
from kctool.presets import Preset
from kctool.ui.forms.editors import NumberEditor
from kctool.ui.forms.numbers import NOT_A_NUMBER, NOT_WHOLE, OUT_OF_RANGE, REQUIRED, read_number


@pytest.fixture
def demo(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=False)
    yield make()
    cleanup()


@pytest.fixture
def wire(demo):
    """Codes of every request datagram that leaves the session."""
    _window, controller = demo
    codes: list[int] = []
    controller.bridge.datagram_sent.connect(lambda ev: codes.append(p.decode(ev.data).command.code))
    return codes


def retype(qtbot, editor, text: str) -> None:
    edit = editor.lineEdit() if hasattr(editor, "lineEdit") else editor
    edit.selectAll()
    edit.del_() if text == "" else None
    if text:
        qtbot.keyClicks(edit, text)
    assert edit.text() == text


def try_every_send(qtbot, window, controller) -> None:
    wb = window.workbench
    qtbot.mouseClick(wb.send_button, Qt.MouseButton.LeftButton)
    qtbot.keyClick(wb.form, Qt.Key.Key_Return, Qt.KeyboardModifier.ControlModifier)
    wb.repeat_check.setChecked(True)  # refused while invalid
    assert not wb.repeat_check.isChecked()
    controller.on_repeat_timer_timeout()
    qtbot.wait(150)


NAV = {"operation": 0, "mode": 0, "point_id": "2"}


@pytest.mark.parametrize("typed, reason", [
    ("1000000000", "out of range: 0…65535"),  # once silently 10000
    ("1e9", "out of range: 0…65535"),  # once silently 19
    ("", "required"),  # once the previous value, unmarked
    ("abc", "not a number: “abc”"),  # once refused with no hint
    ("1.5", "not a whole number: 1.5"),
    ("-1", "out of range: 0…65535"),
])
def test_a_bad_u16_is_marked_with_its_reason_and_nothing_is_sent(qtbot, demo, wire, typed, reason):
    window, controller = demo
    window.select_command(0x16, NAV)
    form, wb = window.workbench.form, window.workbench
    editor = form.editor("path_start_id")
    assert isinstance(editor, NumberEditor)
    retype(qtbot, editor, typed)
    assert editor.local_error() == reason
    assert editor.invalid() == reason and reason in editor.toolTip()
    assert not wb.send_button.isEnabled() and reason in wb.send_block_reason()
    assert wb.problem_list.isVisible() and "path_start_id" in wb.problem_list.text.text()
    assert wb.request_bytes() is None
    try_every_send(qtbot, window, controller)
    assert 0x16 not in wire


def test_an_empty_target_point_for_to_a_point_is_required_by_the_registry(qtbot, demo, wire):
    window, controller = demo
    window.select_command(0x16, NAV)
    form, wb = window.workbench.form, window.workbench
    point = form.editor("point_id")
    point.clear()
    assert point.invalid() == "required" and "point_id: required" in wb.send_block_reason()
    try_every_send(qtbot, window, controller)
    assert 0x16 not in wire
    # the registry says "to a point" needs it; cancel (operation 1) does not
    form.editor("operation").setCurrentIndex(form.editor("operation").findData(1))
    assert wb.can_send() and not point.invalid()


def test_every_invalid_field_is_listed_and_a_click_focuses_it(qtbot, demo, wire):
    window, controller = demo
    window.select_command(0xF5, {"segments": [{"heading": 0}, {"heading": 0}]})
    form, wb = window.workbench.form, window.workbench
    table = form.table("segments")
    table.select_row(0)
    retype(qtbot, form.editor("segments[0].speed"), "abc")
    table.select_row(1)
    retype(qtbot, form.editor("segments[1].heading"), "4000")
    retype(qtbot, form.editor("total_segments"), "")
    paths = [path for path, _ in wb.problems()]
    assert paths == ["total_segments", "segments[0].speed", "segments[1].heading"], paths
    text = wb.problem_list.text.text()
    assert "3 field(s) to fix" in text and "0…3599 0.1°" in text and "not a number" in text
    assert wb.problem_list.width() >= wb.scroll.width() - 4  # full width, not a narrow column
    assert 0 in table.model._errors and 1 in table.model._errors  # both rows marked
    wb.problem_list.field_activated.emit("segments[0].speed")
    assert table.current_row() == 0
    assert window.focusWidget() is form.editor("segments[0].speed").lineEdit()
    try_every_send(qtbot, window, controller)
    assert 0xF5 not in wire


@pytest.mark.parametrize("typed, value", [("1e3", 1000), ("0x1F", 31), ("+5", 5), (" 42 ", 42), ("2.0e2", 200)])
def test_what_engineers_type_is_read_exactly(qtbot, demo, typed, value):
    window, _controller = demo
    window.select_command(0x16, NAV)
    editor = window.workbench.form.editor("path_start_id")
    retype(qtbot, editor, typed)
    assert editor.get_value() == value and window.workbench.can_send()
    assert p.decode(window.workbench.request_bytes()).body["path_start_id"] == value


def test_decimal_comma_where_the_locale_writes_one(qtbot, demo):
    window, _controller = demo
    window.select_command(0x16, NAV)
    editor = window.workbench.form.editor("target_x")
    old = QLocale()
    QLocale.setDefault(QLocale(QLocale.Language.German, QLocale.Country.Germany))
    try:
        retype(qtbot, editor, "1,5")
        assert editor.get_value() == 1.5
        retype(qtbot, editor, "1.5")
        assert editor.get_value() == 1.5
    finally:
        QLocale.setDefault(old)
    retype(qtbot, editor, "1,5")  # a point locale: a comma is no decimal separator
    assert editor.local_error().startswith("not a number")


def test_parser_problems():
    assert read_number("", integer=True, low=0, high=9) == (None, read_number("", integer=True, low=0, high=9)[1])
    assert read_number(" ", integer=True, low=0, high=9)[1].kind == REQUIRED
    assert read_number("1e999999999", integer=True, low=0, high=65535)[1].kind == OUT_OF_RANGE  # no huge int
    assert read_number("1e400", integer=False, low=None, high=None)[1].kind == OUT_OF_RANGE
    assert read_number("nan", integer=False, low=None, high=None)[1].kind == NOT_A_NUMBER
    assert read_number("inf", integer=False, low=None, high=None)[1].kind == NOT_A_NUMBER
    assert read_number("1_000", integer=True, low=0, high=9999)[1].kind == NOT_A_NUMBER
    assert read_number("0x1F", integer=False, low=None, high=None)[1].kind == NOT_A_NUMBER
    assert read_number("2.5", integer=True, low=0, high=9)[1].kind == NOT_WHOLE
    assert read_number("−3", integer=True, low=-5, high=5) == (-3, None)


def test_angles_typed_in_degrees_go_out_in_radians(qtbot, demo):
    window, _controller = demo
    window.select_command(0x16, NAV)
    theta = window.workbench.form.editor("target_theta")
    assert theta.unit_button.text() == "rad" and theta.unit_button.isEnabled()
    retype(qtbot, theta, "1.5707963")
    assert theta.hint.text() == "= 90°"
    qtbot.mouseClick(theta.unit_button, Qt.MouseButton.LeftButton)  # type in degrees
    assert theta.in_degrees() and theta.unit_button.text() == "°"
    assert theta.lineEdit().text() == "90" and theta.get_value() == pytest.approx(1.5707963)
    retype(qtbot, theta, "45")
    assert theta.get_value() == pytest.approx(math.pi / 4) and theta.hint.text().endswith(" rad")
    assert p.decode(window.workbench.request_bytes()).body["target_theta"] == pytest.approx(math.pi / 4, abs=1e-6)


def test_qr_heading_in_tenths_shows_degrees(qtbot, demo):
    window, _controller = demo
    window.select_command(0xF5, {"segments": [{"heading": 900}]})
    heading = window.workbench.form.editor("segments[0].heading")
    assert heading.unit_button.text() == "0.1°" and heading.hint.text() == "= 90.0°"
    retype(qtbot, heading, "2700")
    assert heading.hint.text() == "= 270.0°"


def test_a_preset_with_a_value_out_of_range_loads_marked_and_cannot_be_sent(qtbot, demo, wire):
    window, controller = demo
    preset = Preset(name="bad heading", folder="", command_key="long_qr_task", command_code=0xF5,
                    body={"segments": [{"heading": 4000, "end_tag_id": 1}]})
    window.load_preset(preset)
    wb = window.workbench
    assert not wb.can_send() and "segments[0].heading" in wb.send_block_reason()
    try_every_send(qtbot, window, controller)
    assert 0xF5 not in wire


def test_text_is_never_cut_and_bytes_never_dropped(qtbot, demo, wire):
    window, controller = demo
    window.select_command(0x16, NAV)
    point = window.workbench.form.editor("point_id")
    point.setText("123456789")  # 9 characters: 8 fit
    assert point.text() == "123456789" and "at most 8" in point.invalid()
    point.setText("点1")
    assert "not ASCII" in point.invalid()
    try_every_send(qtbot, window, controller)
    window.select_command(0x00, {"name": "speed"})
    value = window.workbench.form.editor("value")
    value.setText("01 0")
    assert "two digits" in value.invalid()
    try_every_send(qtbot, window, controller)
    assert not {0x16, 0x00} & set(wire)
