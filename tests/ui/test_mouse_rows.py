"""Segment lists edited with the mouse (issue 13 §2): clicking a row enables Update, Delete, Up,
Down and Duplicate in every list of the task editors, the order builder and the request forms."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from apphelpers import unused_port

from kctool.maps import load_map
from kctool.session.profile import ConnectionProfile
from kctool.ui.session_bridge import SessionBridge
from kctool.resources import resource_path
from kctool.ui.tasks import MagneticTaskEditor, QrTaskEditor
from kctool.ui.tasks.order_editor import OrderEditor


def click_row(qtbot, view, row: int) -> None:
    index = view.model().index(row, 0)
    view.scrollTo(index)
    qtbot.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=view.visualRect(index).center())


def row_buttons(lst):
    return [lst.update_button, lst.delete_button, lst.up_button, lst.down_button, lst.duplicate_button]


def test_a_clicked_qr_segment_enables_every_row_button_and_loads_the_form(qtbot):
    qr = QrTaskEditor(None)
    qtbot.addWidget(qr)
    qr.show()
    lst = qr.segment_list
    lst.segments.replace_all([dict(end_tag_id=1001 + i, heading=0, speed=80) for i in range(3)])
    assert not any(b.isEnabled() for b in row_buttons(lst)[:2])
    click_row(qtbot, lst.view, 1)
    assert lst.current_row() == 1
    assert all(b.isEnabled() for b in row_buttons(lst)), [b.text() for b in row_buttons(lst) if not b.isEnabled()]
    assert lst.form.editors["end_tag_id"].get_value() == 1002
    lst.form.editors["speed"].set_value(55)
    qtbot.mouseClick(lst.update_button, Qt.MouseButton.LeftButton)
    assert lst.segments[1]["speed"] == 55
    click_row(qtbot, lst.view, 0)
    assert not lst.up_button.isEnabled() and lst.down_button.isEnabled()
    qtbot.mouseClick(lst.down_button, Qt.MouseButton.LeftButton)
    assert [s["end_tag_id"] for s in lst.segments] == [1002, 1001, 1003]


@pytest.mark.parametrize("which", ["landmarks", "tagmarks"])
def test_a_clicked_magnetic_row_enables_the_row_buttons(qtbot, which):
    mag = MagneticTaskEditor(None)
    qtbot.addWidget(mag)
    mag.show()
    lst = mag.lists[which]
    rows = ([dict(segment_id=i + 1, length=100, speed=50) for i in range(3)] if which == "landmarks"
            else [dict(segment_id=1, tag_id=11 + i) for i in range(3)])
    lst.segments.replace_all(rows)
    click_row(qtbot, lst.view, 2)
    assert lst.current_row() == 2
    assert lst.update_button.isEnabled() and lst.delete_button.isEnabled() and lst.duplicate_button.isEnabled()
    assert lst.up_button.isEnabled() and not lst.down_button.isEnabled()
    qtbot.mouseClick(lst.delete_button, Qt.MouseButton.LeftButton)
    assert len(lst.segments) == 2


def test_a_clicked_form_table_row_enables_its_buttons(qtbot, window):
    window.select_command(0xF5, {"segments": [{"heading": 0}, {"heading": 900}, {"heading": 1800}]})
    table = window.workbench.form.table("segments")
    table.view.clearSelection()
    click_row(qtbot, table.view, 1)
    assert table.current_row() == 1
    assert all(b.isEnabled() for b in (table.duplicate_button, table.remove_button, table.up_button,
                                       table.down_button))
    assert window.workbench.form.editor("segments[1].heading").get_value() == 900


def test_the_order_builder_rows_and_actions_work_with_the_mouse(qtbot):
    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    bridge = SessionBridge(ConnectionProfile.single("127.0.0.1", unused_port()))
    ed = OrderEditor(bridge, lambda: site)
    qtbot.addWidget(ed)
    ed.show()
    ids = [pt.id for pt in site.points[:1]]
    from kctool.maps import RouteGraph

    g = RouteGraph(site)
    for pt in site.points[1:]:
        try:
            g.route(ids[0], pt.id)
        except Exception:  # noqa: BLE001 - not reachable
            continue
        ids.append(pt.id)
        break
    ed.point_edit.setText(", ".join(map(str, ids)))
    ed.add_button.click()
    assert ed.rows.topLevelItemCount() >= 2
    ed.rows.setCurrentItem(None)
    assert not ed.add_action_button.isEnabled()
    item = ed.rows.topLevelItem(ed.rows.topLevelItemCount() - 1)
    qtbot.mouseClick(ed.rows.viewport(), Qt.MouseButton.LeftButton, pos=ed.rows.visualItemRect(item).center())
    assert ed.rows.currentItem() is item and ed.add_action_button.isEnabled()
    qtbot.mouseClick(ed.add_action_button, Qt.MouseButton.LeftButton)
    assert ed.action_list.count() == 1 and ed.remove_action_button.isEnabled()
    it = ed.action_list.item(0)
    qtbot.mouseClick(ed.action_list.viewport(), Qt.MouseButton.LeftButton, pos=ed.action_list.visualItemRect(it).center())
    qtbot.mouseClick(ed.remove_action_button, Qt.MouseButton.LeftButton)
    assert ed.action_list.count() == 0
    ed.shutdown()
    bridge.close()
