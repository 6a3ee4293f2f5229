"""The QR and magnetic task editors (kctool.ui.tasks) against the real simulator over UDP."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.resources import resource_path
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.tasks import TaskKind, UploadState, write_segments_csv
from kctool.ui import i18n
from kctool.ui.map.view import MapView, Tool
from kctool.ui.session_bridge import SessionBridge
from kctool.ui.tasks import MagneticTaskEditor, QrTaskEditor, TaskDock

QR_MAP = resource_path("maps", "demo-qr.xmap")


@pytest.fixture
def sim():
    with SimServer(SimConfig(ready=True, map_path=QR_MAP), ports=[0]) as server:
        yield server


@pytest.fixture
def bridge(sim):
    host, port = sim.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port))
    b.sent = []  # every request datagram that left, decoded
    b.datagram_sent.connect(lambda ev: b.sent.append(p.decode(ev.data)))
    yield b
    b.close()


@pytest.fixture
def qr(qtbot, bridge):
    ed = QrTaskEditor(bridge)
    qtbot.addWidget(ed)
    return ed


def type_segment(form, **values):
    for name, v in values.items():
        form.editors[name].setValue(v)


def close_box(editor):
    if editor.message_box is not None:
        editor.message_box.close()


def test_store_edit_and_reorder_through_the_form(qtbot, qr):
    lst = qr.segment_list
    # the form keeps what was typed last (as the vendor tool does): type every field that differs
    typed = [dict(end_tag_id=1002, dx=1200, dy=0, heading=0, speed=80),
             dict(end_tag_id=1102, dx=0, dy=1200, heading=900, speed=60),
             dict(end_tag_id=1202, dx=1200, dy=0, heading=900, speed=50)]
    for seg in typed:
        type_segment(lst.form, **seg)
        qtbot.mouseClick(lst.store_button, Qt.MouseButton.LeftButton)
    assert len(lst.segments) == 3 and lst.model.rowCount() == 3
    # select row 2: the form shows it; change the speed, Update
    lst.select_row(1)
    assert lst.form.editors["end_tag_id"].get_value() == 1102
    type_segment(lst.form, speed=75)
    qtbot.mouseClick(lst.update_button, Qt.MouseButton.LeftButton)
    typed[1]["speed"] = 75
    # select row 3, Up: it becomes row 2 and stays selected
    lst.select_row(2)
    qtbot.mouseClick(lst.up_button, Qt.MouseButton.LeftButton)
    assert lst.current_row() == 1
    typed[1], typed[2] = typed[2], typed[1]
    for got, want in zip(lst.segments, typed, strict=True):
        assert {k: got[k] for k in want} == want
    assert "3 segment(s)" in qr.totals_label.text() and "1 packet(s)" in qr.totals_label.text()
    # the table shows the fields as columns
    assert lst.model.index(1, 0).data() == "1202"
    assert lst.model.headerData(0, Qt.Orientation.Vertical) == "1"  # counted as the findings count


def test_store_label_follows_the_language(qtbot, qr):
    assert qr.segment_list.store_button.text() == "Store segment (存入任务段参数)"
    i18n.set_language("zh")
    assert qr.segment_list.store_button.text() == "存入任务段参数"


def test_findings_show_a_task_that_will_not_run_and_select_the_row(qtbot, qr):
    lst = qr.segment_list
    lst.segments.store(end_tag_id=1002, heading=0, speed=80)
    lst.segments.store(end_tag_id=1002, heading=0, speed=80)  # same tag and heading: will not run
    errors = [qr.findings_view.item(i) for i in range(qr.findings_view.count())]
    assert any("segment 2" in it.text() for it in errors)
    item = next(it for it in errors if "segment 2" in it.text())
    qr.on_findings_itemDoubleClicked(item)
    assert lst.current_row() == 1


def test_100_segments_go_out_as_4_packets(qtbot, qr, bridge, sim):
    qr.set_kind(TaskKind.LONG_QR)
    qr.segment_list.segments.replace_all(
        [dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(100)])
    assert "4 packet(s)" in qr.totals_label.text()
    with qtbot.waitSignal(qr.upload_finished, timeout=15000) as blocker:
        assert qr.send()
    result = blocker.args[0]
    assert result.state is UploadState.DONE, result.message
    sent = [pk for pk in bridge.sent if pk.command is not None and pk.command.code == 0xF5]
    assert [pk.body["segment_offset"] for pk in sent] == [0, 30, 60, 90]
    assert [len(pk.body["segments"]) for pk in sent] == [30, 30, 30, 10]
    assert {pk.body["total_segments"] for pk in sent} == {100}
    assert (qr.progress.value(), qr.progress.maximum()) == (4, 4)
    assert qr.progress.text() == "packet 4/4"
    with sim.locked() as s:
        task = s.vehicle.task
        assert task is not None and task.source == 0xF5 and not task.started
    assert "acknowledged" in qr.log.toPlainText()


def test_a_bad_offset_is_refused_with_its_meaning(qtbot, qr, bridge):
    qr.segment_list.segments.replace_all(
        [dict(end_tag_id=1001 + i, heading=0, speed=80) for i in range(45)])
    with qtbot.waitSignal(qr.upload_finished, timeout=15000) as blocker:
        assert qr.send(faults={1: {"segment_offset": 31}})
    result = blocker.args[0]
    assert result.state is UploadState.FAILED and result.exec_code == 0x84
    assert "0x84" in qr.status_label.text()
    assert p.exec_meaning(0x84) in qr.status_label.text()
    assert qr.progress.text() == "packet 1/2"
    assert not qr.cancel_button.isEnabled() and qr.send_button.isEnabled()


def test_a_packet_the_bridge_refuses_mid_upload_stops_it_and_says_why(qtbot, qr, bridge):
    """Disarmed after the first packet (the bridge's gate refuses the second): the upload ends
    FAILED naming the packet and the reason; nothing is shown as acknowledged beyond packet 1."""
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, heading=0, speed=80) for i in range(45)])

    def gate(cmd, body):  # what the controller's arming rule would answer after a disarm
        return "Disarmed: test" if cmd.code == int(qr.kind) and body["segment_offset"] > 0 else ""

    bridge.set_gate(gate)
    with qtbot.waitSignal(qr.upload_finished, timeout=15000) as blocker:
        assert qr.send()
    result = blocker.args[0]
    assert result.state is UploadState.FAILED and result.exec_code is None
    assert "packet 2 of 2 not sent: Disarmed: test" in result.message
    assert "not sent" in qr.status_label.text() and "Disarmed: test" in qr.log.toPlainText()
    assert [pk.body["segment_offset"] for pk in bridge.sent if pk.command and pk.command.code == int(qr.kind)] == [0]
    assert qr.progress.value() == 1 and qr.send_button.isEnabled() and not qr.cancel_button.isEnabled()
    i18n.set_language("zh")
    try:
        assert "Disarmed: test" in qr.status_label.text()  # the reason as the bridge gave it
    finally:
        i18n.set_language("en")


def test_cancel_stops_the_upload(qtbot, qr, bridge):
    qr.segment_list.segments.replace_all(
        [dict(end_tag_id=1001 + i, heading=0, speed=80) for i in range(200)])
    with qtbot.waitSignal(qr.upload_finished, timeout=15000) as blocker:
        assert qr.send()
        qtbot.mouseClick(qr.cancel_button, Qt.MouseButton.LeftButton)
    assert blocker.args[0].state is UploadState.CANCELLED
    assert qr.progress.value() < 7


def test_build_from_the_maps_picked_path(qtbot, bridge):
    view = MapView()
    qtbot.addWidget(view)
    view.load_map(QR_MAP)
    ed = QrTaskEditor(bridge, view, kind=TaskKind.LONG_QR)
    qtbot.addWidget(ed)
    view.set_tool(Tool.PATH)
    for pid in (1, 2, 14, 26):  # click the points as the user would
        pt = view.site.point(pid)
        view.pick_at(pt.x, pt.y)
    qtbot.mouseClick(ed.map_button, Qt.MouseButton.LeftButton)
    segs = ed.segment_list.segments.to_list()
    assert len(segs) == 3
    assert [s["end_tag_id"] for s in segs] == [1002, 1102, 1202]
    assert [(s["dx"], s["dy"], s["heading"]) for s in segs][:2] == [(1200, 0, 0), (0, 1200, 900)]
    # editable afterwards
    ed.segment_list.select_row(2)
    ed.segment_list.form.editors["speed"].setValue(33)
    assert ed.segment_list.update_selected()
    assert ed.segment_list.segments[2]["speed"] == 33


def test_build_from_map_without_a_pick_says_so(qtbot):
    view = MapView()
    qtbot.addWidget(view)
    view.load_map(QR_MAP)
    ed = QrTaskEditor(None, view)
    qtbot.addWidget(ed)
    assert not ed.build_from_map()
    assert "pick a path" in ed.message_box.text()
    close_box(ed)


def test_magnetic_task_round_trips_through_json(qtbot, tmp_path, bridge):
    ed = MagneticTaskEditor(bridge)
    qtbot.addWidget(ed)
    lm, tg = ed.lists["landmarks"], ed.lists["tagmarks"]
    for sid, length in ((1, 250), (2, 150)):  # cm, cm/s
        type_segment(lm.form, segment_id=sid, length=length, speed=50)
        assert lm.store() is not None
    for sid, tag in ((1, 11), (1, 12), (2, 13)):
        type_segment(tg.form, segment_id=sid, tag_id=tag)
        assert tg.store() is not None
    # junction rule: tag 12 (last of segment 1) is not sent for segment 2
    assert any("tag" in f.message and f.severity.label == "error" for f in ed.findings)
    type_segment(tg.form, segment_id=2, tag_id=12)
    tg.store()
    tg.select_row(3)
    tg.move_up()  # segment 2's tags: 12, 13
    assert not [f for f in ed.findings if f.severity.label == "error"], [str(f) for f in ed.findings]
    ed.set_param("stop_distance", 0.25)
    path = tmp_path / "mag.json"
    assert ed.save_to(path)

    other = MagneticTaskEditor(None)
    qtbot.addWidget(other)
    assert other.load_from(path)
    assert other.task.segments.to_list() == ed.task.segments.to_list()
    assert other.task.tagmarks.to_list() == ed.task.tagmarks.to_list()
    assert other.param_editors["stop_distance"].get_value() == pytest.approx(0.25)
    assert other.lists["tagmarks"].model.rowCount() == 4

    with qtbot.waitSignal(ed.upload_finished, timeout=10000) as blocker:
        assert ed.send()
    result = blocker.args[0]
    assert result.state is UploadState.DONE, result.message
    assert result.progress.packets_total == 1
    assert any(pk.command is not None and pk.command.code == 0xE0 for pk in bridge.sent)


def test_csv_import_with_a_bad_cell_names_the_line(qtbot, tmp_path, qr):
    path = tmp_path / "segs.csv"
    write_segments_csv(0xF5, [dict(end_tag_id=1001 + i, heading=0, speed=50) for i in range(3)], path)
    lines = path.read_text(encoding="utf-8-sig").splitlines()
    lines[2] = lines[2].replace(",50,", ",fast,")  # line 3: the second segment's speed
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    qr.segment_list.segments.store(end_tag_id=1001)
    assert not qr.segment_list.import_csv(path)
    text = qr.message_box.text()
    assert ":3:" in text or "line 3" in text, text
    assert "speed" in text
    assert len(qr.segment_list.segments) == 1  # unchanged
    close_box(qr)
    # the good file imports
    lines[2] = lines[2].replace(",fast,", ",50,")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    assert qr.segment_list.import_csv(path)
    assert len(qr.segment_list.segments) == 3


def test_json_load_of_a_broken_file_is_a_message_not_a_traceback(qtbot, tmp_path, qr):
    path = tmp_path / "bad.json"
    path.write_text('{"kind": "0xF5", "segments": [{"end_tag_id": "x"}]}', encoding="utf-8")
    assert not qr.load_from(path)
    assert qr.message_box is not None and "Traceback" not in qr.message_box.text()
    close_box(qr)


def test_dock_holds_both_editors(qtbot, bridge):
    dock = TaskDock(bridge)
    qtbot.addWidget(dock)
    assert dock.tabs.count() == 2
    assert dock.tabs.tabText(0) == "QR task"
    i18n.set_language("zh")
    assert (dock.tabs.tabText(0), dock.tabs.tabText(1)) == ("二维码任务", "磁导航任务")
    i18n.set_language("en")
    assert dock.tabs.tabText(1) == "Magnetic task"


def test_the_packet_view_shows_the_packet_under_the_cursor(qtbot, qr):
    from kctool import protocol as p

    qr.set_kind(TaskKind.LONG_QR)
    qr.segment_list.segments.replace_all(
        [dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(100)])
    qr.segment_list.select_row(64)  # segment 65: the third packet, offset 60
    shown = p.decode(qr.packet_view.hex.data())
    assert shown.command.code == 0xF5 and shown.ok
    assert shown.body["segment_offset"] == 60 and shown.body["segment_count"] == 30
    assert shown.body["segments"][4]["end_tag_id"] == 1065
    assert "3/4" in qr.packet_view.title.text() and "61–90" in qr.packet_view.title.text()
