"""The hex view shows the conversion (issue 13 §1): an angle typed in degrees into a rad field
is named with its bytes as "90° = 1.5708 rad" — in the line under the bytes and the bytes'
tooltip — and the bytes hold the radians."""

from __future__ import annotations

import math
import struct

import pytest
from apphelpers import app_window_factory
from PySide6.QtCore import QPoint, Qt

from kctool import protocol as p

NAV = {"operation": 0, "mode": 0, "point_id": "2"}


@pytest.fixture
def window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=False)
    window, _controller = make()
    window.resize(1280, 720)
    yield window
    cleanup()


def byte_point(hexview, offset: int) -> QPoint:
    row, col = divmod(offset, hexview.per_row)
    y = (row - hexview.verticalScrollBar().value()) * hexview.row_h + hexview.row_h // 2
    return QPoint(hexview.x_of_hex(col) + hexview.char_w, y)


def retype(qtbot, edit, text: str) -> None:
    edit.selectAll()
    qtbot.keyClicks(edit, text)
    assert edit.text() == text


def test_degrees_typed_into_a_rad_field_are_shown_with_its_bytes(qtbot, window):
    window.select_command(0x16, NAV)
    wb = window.workbench
    theta = wb.form.editor("target_theta")
    qtbot.mouseClick(theta.unit_button, Qt.MouseButton.LeftButton)  # type in degrees
    retype(qtbot, theta.lineEdit(), "90")
    panel = wb.hex_panel
    span = panel.span("body.target_theta")
    assert span is not None
    assert panel.note("body.target_theta") == "90° = 1.5708 rad"
    data = wb.request_bytes()
    raw = data[span.offset:span.offset + span.size]
    fmt = {4: "<f", 8: "<d"}[span.size]
    assert struct.unpack(fmt, raw)[0] == pytest.approx(math.pi / 2, abs=1e-6)  # the bytes are radians
    hexview = panel.hex
    hexview.ensure_visible(span.offset)
    qtbot.mouseClick(hexview.viewport(), Qt.MouseButton.LeftButton, pos=byte_point(hexview, span.offset + 1))
    assert "target_theta" in panel.status.text() and "90° = 1.5708 rad" in panel.status.text()
    qtbot.mouseMove(hexview.viewport(), byte_point(hexview, span.offset))
    qtbot.waitUntil(lambda: "90° = 1.5708 rad" in hexview.viewport().toolTip(), timeout=2000)
    # typing on updates the note of the selected field at once
    retype(qtbot, theta.lineEdit(), "-45")
    assert "-45° = -0.785398 rad" in panel.status.text()
    # back in radians: no conversion to show
    qtbot.mouseClick(theta.unit_button, Qt.MouseButton.LeftButton)
    assert panel.note("body.target_theta") == ""
    assert "°" not in panel.status.text().split("target_theta", 1)[1]
    assert p.decode(wb.request_bytes()).body["target_theta"] == pytest.approx(-math.pi / 4, abs=1e-6)


def test_qr_heading_in_tenths_is_shown_in_degrees_with_its_bytes(qtbot, window):
    window.select_command(0xF5, {"segments": [{"heading": 900}]})
    assert window.workbench.hex_panel.note("body.segments[0].heading") == "900 × 0.1° = 90.0°"
