"""At 1280×720, in English and in Chinese (their text widths differ), the connection bar shows the
whole endpoint; the Tasks workspace's task editors fit their dock (no scrolling either way, the
segment table ≥ 5 rows, the packet's bytes several rows, every button inside the viewport); the
Drive workspace keeps the map large and the drive form, Send, the reply banner and a readable
fields tree beside it, the request bytes a tab showing whole columns (issue 13 §4)."""

from __future__ import annotations

import pytest
from apphelpers import docks_of
from PySide6.QtCore import QPoint, QRect, Qt
from PySide6.QtWidgets import QAbstractButton, QStyle, QStyleOptionFrame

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


def in_window(window, w) -> bool:
    """`w` is shown and lies wholly within the window."""
    r = QRect(w.mapTo(window, QPoint(0, 0)), w.size())
    return w.isVisible() and window.rect().contains(r)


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


def qr_editor_in_tasks(qtbot, laptop_app, kind, segments: int, row: int):  # noqa: ANN001, ANN201
    """The Tasks workspace as reset, its QR editor of `kind` holding `segments` segments with
    `row` selected: (editor, the scroll area it sits in, controller)."""
    window, controller = laptop_app
    window.workspaces.switch("tasks")
    window.reset_layout()
    docks = docks_of(controller)
    qr = docks.tasks.qr
    qr.set_kind(kind)
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, speed=80) for i in range(segments)])
    qr.segment_list.select_row(row)
    qtbot.wait(50)
    return qr, docks.tasks.tabs.currentWidget(), controller


@pytest.mark.parametrize("kind", [TaskKind.QR, TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS, TaskKind.SPLICE_QR])
def test_the_task_editor_fits_the_tasks_workspace(qtbot, lang, laptop_app, kind):
    qr, area, _controller = qr_editor_in_tasks(qtbot, laptop_app, kind, 3, 1)
    assert area.widget() is qr
    assert not area.horizontalScrollBar().isVisible(), (lang, kind, qr.minimumSizeHint(), area.viewport().size())
    assert qr.width() <= area.viewport().width()
    for w in (qr.packet_view, qr.segment_list.store_button, qr.send_button, qr.progress,
              qr.segment_list.update_button, qr.segment_list.duplicate_button):
        assert inside_viewport(w, area), (lang, kind, w.objectName() or w)
    assert qr.packet_view.hex.width() >= qr.packet_view.hex.minimumSizeHint().width()
    assert qr.packet_view.hex.per_row >= 8  # 16 columns, or wrapped to 8


def hex_rows_shown(hexview) -> int:
    return hexview.viewport().height() // hexview.row_h


@pytest.mark.parametrize("kind", [TaskKind.QR, TaskKind.LONG_QR, TaskKind.SPLICE_QR])
def test_the_qr_editor_shows_five_rows_and_the_packet_bytes(qtbot, lang, laptop_app, kind):
    qr, area, _controller = qr_editor_in_tasks(qtbot, laptop_app, kind, 8, 2)
    lst = qr.segment_list
    assert lst.visible_rows() >= 5, (lang, kind, lst.view.viewport().height())
    for row in range(5):  # five whole rows of the table inside its viewport
        rect = lst.view.visualRect(lst.model.index(row, 0))
        assert lst.view.viewport().rect().contains(rect), (lang, kind, row, rect)
    hexview = qr.packet_view.hex
    assert qr.packet_view.tabs.currentWidget() is hexview  # the bytes in front, findings and log one click away
    assert hex_rows_shown(hexview) >= 3 and hexview.rows() >= 3, (lang, kind, hexview.viewport().height())
    assert hexview.content_width() <= hexview.viewport().width()  # whole columns, the ASCII too
    assert inside_viewport(hexview, area)
    tabs = qr.packet_view.tabs
    assert {tabs.indexOf(qr.findings_view), tabs.indexOf(qr.log)} == {2, 3}
    assert not area.verticalScrollBar().isVisible() and not area.horizontalScrollBar().isVisible()


def visible_buttons(widget) -> list:
    return [b for b in widget.findChildren(QAbstractButton) if b.isVisibleTo(widget) and b.objectName() != "qt_tabwidget_scrollbutton"]


def test_every_button_of_each_task_tab_is_on_screen_without_scrolling(qtbot, lang, laptop_app):
    """QR, magnetic and dispatch order: no scroll bar shown, every button inside the viewport."""
    window, controller = laptop_app
    window.workspaces.switch("tasks")
    window.reset_layout()
    tabs = docks_of(controller).tasks.tabs
    assert tabs.count() == 3
    for i in range(tabs.count()):
        tabs.setCurrentIndex(i)
        qtbot.wait(50)
        area = tabs.currentWidget()
        name = tabs.tabText(i)
        assert not area.verticalScrollBar().isVisible(), (lang, name, area.widget().minimumSizeHint())
        assert not area.horizontalScrollBar().isVisible(), (lang, name)
        buttons = [b for b in visible_buttons(area.widget()) if b.isVisible()]
        assert len(buttons) >= 8, (lang, name)
        off = [b.text() or b.objectName() for b in buttons if not inside_viewport(b, area)]
        assert not off, (lang, name, off)
    mag = docks_of(controller).tasks.magnetic
    tabs.setCurrentWidget(tabs.widget(1))
    for j in range(mag.list_tabs.count()):  # both of its lists
        mag.list_tabs.setCurrentIndex(j)
        qtbot.wait(30)
        lst = mag.list_tabs.currentWidget()
        for b in (lst.store_button, lst.update_button, lst.down_button, lst.export_button, mag.send_button):
            assert inside_viewport(b, tabs.currentWidget()), (lang, j, b.text())
        assert lst.visible_rows() >= 5, (lang, j)


@pytest.fixture
def drive(qtbot, lang, laptop_app):
    """The Drive workspace as reset, after a 0x17 exchange with the simulator."""
    window, controller = laptop_app
    window.workspaces.switch("drive")
    window.reset_layout()
    window.select_command(0x17)
    panel = window.workbench.reply_panel
    controller.send(0x17)
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == 0x17, timeout=5000)
    qtbot.wait(50)
    return window, controller


def test_drive_keeps_the_map_large_and_the_other_docks_under_it(qtbot, drive):
    window, _controller = drive
    map_dock, events, plots = (window.docks[k] for k in ("map", "events", "plots"))
    assert map_dock.isVisible() and map_dock.width() >= 0.5 * window.width(), map_dock.width()
    assert map_dock.height() >= 0.5 * window.height(), map_dock.height()
    canvas = map_dock.widget().view
    assert canvas.width() >= 600 and canvas.height() >= 300, canvas.size()
    # the events and plots: one tab group in the map's column, under it, the map still shown
    assert plots in window.tabifiedDockWidgets(events) and map_dock not in window.tabifiedDockWidgets(events)
    for dock in (events, plots):
        assert window.dockWidgetArea(dock) == Qt.DockWidgetArea.RightDockWidgetArea
    top = events.mapTo(window, QPoint(0, 0))  # the front tab, under the map
    assert top.y() >= map_dock.mapTo(window, QPoint(0, 0)).y() + map_dock.height() and top.x() == map_dock.x()
    assert events.isVisible() and not events.visibleRegion().isEmpty()
    wb = window.workbench
    assert wb.is_compact() and wb.height() >= 0.75 * window.height()  # nothing under the workbench
    assert wb.width() + map_dock.width() <= window.width()


def test_drive_form_send_and_reply_banner_are_on_screen(qtbot, lang, drive):
    window, _controller = drive
    wb = window.workbench
    for w in (wb.drive_picker, wb.send_button, wb.repeat_check, wb.reply_panel.banner, wb.reply_panel.tree):
        assert in_window(window, w), (lang, w)
    assert wb.reply_panel.tabs.currentWidget() is wb.reply_panel.tree  # the reply's fields in front
    banner = wb.reply_panel.banner
    assert "0x17" in banner.text() and banner.height() >= banner.heightForWidth(banner.width())  # not cut
    codes = [c.code for c in wb.drive_picker.commands()]
    assert 0x16 in codes and 0x17 in codes and 0x11 in codes
    wb.drive_picker.setCurrentIndex(codes.index(0x16))
    wb.drive_picker.activated.emit(codes.index(0x16))  # as a click on the entry does
    assert window.current_command().code == 0x16 and "0x16" in wb.drive_picker.currentText()
    qtbot.wait(50)
    assert in_window(window, wb.send_button) and wb.scroll.viewport().height() >= 4 * 28, wb.scroll.viewport().height()
    # its field to fill (the target point id, below the fold of the short form) is scrolled into view
    point_id = wb.form.locate("point_id", select=False)
    assert wb.problems() and wb.problems()[0][0] == "point_id"
    top = point_id.mapTo(wb.scroll.viewport(), QPoint(0, 0)).y()
    assert 0 <= top and top + point_id.height() <= wb.scroll.viewport().height(), (lang, top)


def test_drive_reply_tree_shows_whole_values(qtbot, lang, drive):
    window, _controller = drive
    tree = window.workbench.reply_panel.tree
    row_h = tree.fontMetrics().height() + 2
    assert tree.viewport().height() >= 15 * row_h, (lang, tree.viewport().height())
    assert tree.columnWidth(1) >= 200, (lang, [tree.columnWidth(i) for i in range(3)])
    assert tree.columnWidth(0) + tree.columnWidth(1) + tree.columnWidth(2) <= tree.viewport().width()  # Bytes shown too
    panel = window.workbench.reply_panel
    fm = tree.fontMetrics()
    margin = 2 * (tree.style().pixelMetric(QStyle.PixelMetric.PM_FocusFrameHMargin, None, tree) + 1)
    typical = [panel.find_item(path) for path in ("body.localisation_method", "body.battery_voltage", "body.x",
                                                  "body.task_status")]
    typical = [it for it in typical if it is not None]
    assert len(typical) >= 3
    for item in typical:  # a typical value is painted whole, not elided
        text = item.text(1)
        assert fm.horizontalAdvance(text) + margin <= tree.columnWidth(1), (lang, text, tree.columnWidth(1))
        assert item.toolTip(1) == text
    name_item = panel.find_item("body.localisation_method")
    if name_item is not None:
        assert fm.horizontalAdvance(name_item.text(0)) <= tree.columnWidth(0) + 40  # names mostly whole too


def test_drive_request_bytes_tab_shows_whole_columns(qtbot, lang, drive):
    window, _controller = drive
    wb = window.workbench
    tabs = wb.reply_panel.tabs  # Fields, Raw, Diagnostics, Request bytes
    assert tabs.count() == 4 and tabs.isVisible() and tabs.widget(3).isAncestorOf(wb.hex_panel)
    tabs.setCurrentIndex(3)  # one click
    qtbot.wait(50)
    hexview = wb.hex_panel.hex
    assert hexview.isVisible() and in_window(window, hexview)
    assert hexview.per_row in (8, 16)
    assert hexview.content_width() <= hexview.viewport().width(), (lang, hexview.per_row, hexview.viewport().width())
    assert hexview.horizontalScrollBar().maximum() == 0
    assert hex_rows_shown(hexview) * hexview.per_row >= len(hexview.data())  # all 28 bytes in view
    wb.send()  # a request going out brings the reply to the front
    assert tabs.currentIndex() == 0


def test_drive_reset_layout_shows_its_docks_and_other_workspaces_side_by_side(qtbot, lang, drive):
    window, _controller = drive
    for d in window.docks.values():
        d.hide()
    window.reset_layout()
    assert all(window.docks[k].isVisible() for k in ("map", "events", "plots"))
    assert window.workbench.is_compact()
    window.workspaces.switch("commands")  # the Commands workspace keeps form | bytes over reply
    assert not window.workbench.is_compact() and window.workbench.right_splitter.isVisible()
    assert window.workbench.main_splitter.orientation() == Qt.Orientation.Horizontal
    assert window.workbench.reply_panel.title.isVisible() and not window.workbench.drive_picker.isVisible()
    assert window.workbench.reply_panel.tabs.count() == 3 and window.workbench.hex_panel.isVisible()
    window.workspaces.switch("drive")
    wb = window.workbench
    assert wb.is_compact() and wb.reply_panel.tabs.count() == 4 and not wb.right_splitter.isVisible()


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


def whole_rows_shown(tree) -> int:
    """Rows of a uniform-row tree its viewport shows whole: the viewport's height over the row's."""
    return tree.viewport().height() // tree.visualItemRect(tree.topLevelItem(0)).height()


def test_the_checklists_workspace_shows_eight_steps_and_the_run_buttons(qtbot, lang, laptop_app):
    """A run on a 13-inch laptop: ≥ 8 steps of the list, Run / Run from here / Step / Stop and
    Save report… on screen without scrolling; the details, the form's Send and the map beside."""
    from kctool.resources import resource_path

    window, controller = laptop_app
    window.workspaces.switch("checklists")
    window.reset_layout()
    dock = docks_of(controller).checklists
    assert dock.open_file(resource_path("checklists", "first-drive.yaml"))
    qtbot.wait(50)
    tree = dock.tree
    assert tree.topLevelItemCount() >= 8
    assert whole_rows_shown(tree) >= 8, (lang, tree.viewport().height(), tree.visualItemRect(tree.topLevelItem(0)))
    for i in range(8):  # the first eight rows whole inside the viewport, nothing scrolled
        assert tree.viewport().rect().contains(tree.visualItemRect(tree.topLevelItem(i))), (lang, i)
    assert tree.verticalScrollBar().value() == 0 and not tree.horizontalScrollBar().isVisible(), lang
    for b in (dock.run_button, dock.from_here_button, dock.step_button, dock.stop_button, dock.report_button,
              dock.open_button, dock.reload_button):
        assert in_window(window, b) and b.width() >= b.minimumSizeHint().width(), (lang, b.text(), b.width())
    row_h = tree.visualItemRect(tree.topLevelItem(0)).height()
    assert dock.details.isVisible() and dock.details.viewport().height() >= 5 * row_h, lang
    wb = window.workbench
    assert in_window(window, wb.send_button) and in_window(window, wb.reply_panel.banner), lang
    map_dock = window.docks["map"]
    assert map_dock.isVisible() and map_dock.widget().view.width() >= 300, (lang, map_dock.width())
