"""The events dock lists 0xAF events as they appear and clear, with zh/en meanings and counts."""

from __future__ import annotations

from kctool import protocol as p
from kctool.live.export import read_csv
from kctool.ui import i18n
from kctool.ui.events.dock import EventsDock
from kctool.ui.plots.live import LiveValues


def agv(*events):
    return p.decode(p.encode_reply(0xAF, {"abnormal_events": [{"event_code": c, "level": lv} for c, lv in events]}))


def test_rows_appear_clear_count_and_export(qtbot, tmp_path):
    live = LiveValues(100)
    dock = EventsDock(live)
    qtbot.addWidget(dock)
    live.feed(agv((0x2004, 2), (0x011F, 1)))
    rows = dock.rows()
    assert len(rows) == 2 and {r[2] for r in rows} == {"0x2004", "0x011F"}
    estop = next(r for r in rows if r[2] == "0x2004")
    assert estop[1] == "active" and estop[3] == "error" and estop[4] == "user emergency stop" and estop[5] == "1"
    assert dock.summary.text() == "2 active · 2 listed"
    live.feed(agv((0x011F, 1)))
    assert next(r for r in dock.rows() if r[2] == "0x2004")[1] != "active"
    live.feed(agv((0x011F, 1), (0x2004, 2)))
    assert dock.rows()[0][2] == "0x2004" and dock.rows()[0][5] == "2"  # newest first, second time
    assert dock.export_csv(tmp_path / "e.csv") == 3
    assert read_csv(tmp_path / "e.csv")[0] == ["appeared", "cleared", "code", "level", "meaning_zh",
                                               "meaning_en", "count"]
    dock.on_clear_button_clicked()
    assert len(dock.rows()) == 2  # the cleared one is gone, the active ones stay
    i18n.set_language("zh")
    assert dock.rows()[0][4] == "用户急停" and dock.rows()[0][3] == "错误"
    assert dock.table.horizontalHeaderItem(4).text() == "含义"


def test_another_vehicle_starts_with_an_empty_status_and_ends_the_old_events(qtbot):
    live = LiveValues(100)
    dock = EventsDock(live)
    qtbot.addWidget(dock)
    live.feed(agv((0x2004, 2)))
    live.feed(p.decode(p.encode_reply(0x17, {"mode": 1})))
    assert live.status.get("mode") is not None and live.events.active
    live.forget_vehicle()
    assert live.status.get("mode") is None and not live.events.active
    assert dock.rows()[0][1] != "active"
