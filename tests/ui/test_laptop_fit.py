"""At 1280×720, in English and in Chinese (their text widths differ), the connection bar shows the
whole endpoint and the Tasks workspace's task editor fits its dock: no sideways scrolling, the
packet view and Store segment inside the visible viewport, for every QR task kind (issue 13 §4)."""

from __future__ import annotations

import pytest
from apphelpers import docks_of
from PySide6.QtCore import QPoint, QRect
from PySide6.QtWidgets import QStyle, QStyleOptionFrame

from kctool.tasks import TaskKind
from kctool.ui import i18n


def text_room(edit) -> int:
    """Pixels a QLineEdit has for its text: its contents rect, less text margins and Qt's own
    2 px either side."""
    opt = QStyleOptionFrame()
    edit.initStyleOption(opt)
    inner = edit.style().subElementRect(QStyle.SubElement.SE_LineEditContents, opt, edit)
    m = edit.textMargins()
    return inner.width() - m.left() - m.right() - 4


def inside_viewport(w, area) -> bool:
    """`w` lies wholly within the scroll area's visible viewport."""
    vp = area.viewport()
    r = QRect(w.mapTo(vp, QPoint(0, 0)), w.size())
    return vp.rect().contains(r)


@pytest.fixture(params=["en", "zh"])
def lang(request):
    i18n.set_language(request.param)
    return request.param


def test_the_endpoint_field_shows_its_whole_text(qtbot, lang, laptop_app):
    window, controller = laptop_app
    qtbot.wait(50)
    edit = controller.bar.target_edit
    text = edit.text()
    assert ":" in text  # the simulator's host:port(s)
    advance = edit.fontMetrics().horizontalAdvance(text)
    assert advance <= edit.width() and advance <= text_room(edit), (lang, text, advance, edit.width())
    stop = window.findChild(type(controller.bar.arm_button), "stopButton")
    assert stop is not None and stop.isVisible()  # the bar gave way; STOP did not go to the overflow


def test_a_long_endpoint_is_shown_whole_too(qtbot, lang, laptop_app):
    window, controller = laptop_app
    edit = controller.bar.target_edit
    edit.show_whole("192.168.100.200:17800")  # what a site's vehicle address looks like
    qtbot.wait(50)
    assert edit.fontMetrics().horizontalAdvance(edit.text()) <= text_room(edit)


@pytest.mark.parametrize("kind", [TaskKind.QR, TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS, TaskKind.SPLICE_QR])
def test_the_task_editor_fits_the_tasks_workspace(qtbot, lang, laptop_app, kind):
    window, controller = laptop_app
    window.workspaces.switch("tasks")
    window.reset_layout()
    docks = docks_of(controller)
    qr = docks.tasks.qr
    qr.set_kind(kind)
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, speed=80) for i in range(3)])
    qr.segment_list.select_row(1)
    qtbot.wait(50)
    area = docks.tasks.tabs.currentWidget()
    assert area.widget() is qr
    assert not area.horizontalScrollBar().isVisible(), (lang, kind, qr.minimumSizeHint(), area.viewport().size())
    assert qr.width() <= area.viewport().width()
    for w in (qr.packet_view, qr.segment_list.store_button, qr.send_button, qr.progress,
              qr.segment_list.update_button, qr.segment_list.duplicate_button):
        assert inside_viewport(w, area), (lang, kind, w.objectName() or w)
    assert qr.packet_view.hex.width() >= qr.packet_view.hex.minimumSizeHint().width()
    assert qr.packet_view.hex.per_row >= 8  # 16 columns, or wrapped to 8


def test_the_other_task_tabs_do_not_scroll_sideways(qtbot, lang, laptop_app):
    window, controller = laptop_app
    window.workspaces.switch("tasks")
    window.reset_layout()
    tabs = docks_of(controller).tasks.tabs
    for i in range(tabs.count()):
        tabs.setCurrentIndex(i)
        qtbot.wait(30)
        area = tabs.currentWidget()
        assert not area.horizontalScrollBar().isVisible(), (lang, tabs.tabText(i))
