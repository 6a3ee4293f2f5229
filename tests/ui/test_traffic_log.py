"""Traffic log: rows and columns, filters, CSV export, the detail pane, anomalies, batching, the cap,
pause, language, auto-scroll — and one run against the real bridge and simulator."""

from __future__ import annotations

import csv

import pytest
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.protocol import REGISTRY
from kctool.session.events import (
    BadDatagram, DatagramReceived, DatagramSent, DuplicateReply, Exchange, ExchangeState, LateReply,
    UnmatchedReply,
)
from kctool.session.profile import ConnectionProfile, Endpoint
from kctool.ui import i18n
from kctool.ui.traffic import Direction, TrafficLogDock
from kctool.ui.traffic.export import FIELDS
from kctool.ui.traffic.model import ROW_ROLE, Column

PEER = ("10.0.0.2", 17800)
T0 = 1000.0


def exchange(code: int, seq: int, body: dict | None = None, ex_id: int = 1) -> Exchange:
    cmd = REGISTRY.get(code)
    data = p.encode_request(code, body, sequence=seq)
    return Exchange(ex_id, cmd, body or {}, Endpoint(*PEER), seq, data, T0, 1.0, 0)


def sent(ex: Exchange, t: float, attempt: int = 1) -> DatagramSent:
    ex.state, ex.attempts, ex.last_sent = ExchangeState.IN_FLIGHT, attempt, t
    return DatagramSent(ex.datagram, PEER, t, ex, attempt)


def received(ex: Exchange | None, code: int, seq: int, t: float, body: dict | None = None,
             exec_code: int = 0) -> DatagramReceived:
    data = p.encode_reply(code, body, sequence=seq, exec_code=exec_code)
    packet = p.decode(data)
    if ex is not None:  # what the session core does before the event goes out
        ex.state, ex.reply, ex.rtt = ExchangeState.ANSWERED, packet, t - ex.last_sent
    return DatagramReceived(data, PEER, t, packet, ex)


def conversation(n: int):
    """n request/reply pairs: 0x17 run status (even) and 0x11 switch mode (odd), 2.5 ms RTT."""
    out = []
    for i in range(n):
        t = T0 + i * 0.1
        if i % 2 == 0:
            ex = exchange(0x17, i + 1, ex_id=i + 1)
            out += [sent(ex, t), received(ex, 0x17, i + 1, t + 0.0025, {"x": 1.5 + i, "mode": 1})]
        else:
            ex = exchange(0x11, i + 1, {"mode": 1}, ex_id=i + 1)
            out += [sent(ex, t), received(ex, 0x11, i + 1, t + 0.0025, exec_code=0x80 if i == 3 else 0)]
    return out


def feed(dock: TrafficLogDock, events) -> None:
    for ev in events:
        if isinstance(ev, DatagramSent):
            dock.on_bridge_datagram_sent(ev)
        elif isinstance(ev, DatagramReceived):
            dock.on_bridge_datagram_received(ev)
        else:
            dock.on_bridge_anomaly(ev)


@pytest.fixture
def dock(qtbot):
    d = TrafficLogDock()
    qtbot.addWidget(d)
    d.resize(1200, 420)
    d.show()
    qtbot.waitExposed(d)
    return d


def cells(dock: TrafficLogDock, proxy_row: int) -> list[str]:
    return [dock.proxy.index(proxy_row, c).data() for c in range(len(Column))]


def test_rows_appear_in_one_batch_with_the_right_columns(qtbot, dock):
    feed(dock, conversation(4))
    assert dock.model.rowCount() == 0 and dock.model.pending_count() == 8  # coalesced, not yet shown
    qtbot.waitUntil(lambda: dock.proxy.rowCount() == 8)

    t, arrow, endpoint, seq, command, exec_code, rtt, summary = cells(dock, 0)
    assert (t, arrow, endpoint, seq, command, exec_code, rtt) == (
        "0.000", "→", "10.0.0.2:17800", "1", "0x17 get run status", "", "")
    assert summary == ""  # 0x17 requests carry no data
    t, arrow, _, seq, command, exec_code, rtt, summary = cells(dock, 1)
    assert (t, arrow, seq, command, exec_code, rtt) == ("0.003", "←", "1", "0x17 get run status", "0x00", "2.5")
    assert "x=1.5 m" in summary and "mode=1 (automatic)" in summary
    assert cells(dock, 2)[0] == "0.100" and cells(dock, 2)[7] == "mode=1 (automatic)"  # the request body
    assert cells(dock, 7)[5] == "0x80"

    idx = dock.proxy.index(7, Column.EXEC)
    assert idx.data(Qt.ItemDataRole.ForegroundRole).name() == "#b71c1c"
    assert "conflicts with the vehicle" in idx.data(Qt.ItemDataRole.ToolTipRole)
    assert dock.proxy.index(1, Column.EXEC).data(Qt.ItemDataRole.ForegroundRole).name() == "#1b5e20"
    assert dock.proxy.index(0, Column.TIME).data(Qt.ItemDataRole.ToolTipRole).count(":") == 2  # wall clock
    assert dock.status_label.text() == "8 rows"


def test_filters_by_command_direction_and_text(qtbot, dock):
    feed(dock, conversation(6))
    dock.model.flush()
    assert dock.proxy.rowCount() == 12

    dock.set_filters(command=0x11)
    assert {r.code for r in dock.visible_rows()} == {0x11} and dock.proxy.rowCount() == 6
    dock.set_filters(command=0x11, direction=Direction.RECEIVED)
    assert [cells(dock, i)[1] for i in range(dock.proxy.rowCount())] == ["←"] * 3
    assert dock.status_label.text().startswith("3 of 12 rows")

    dock.set_filters(text="mode=1 (Automatic)")  # the summary (0x17 replies, 0x11 requests)
    assert dock.proxy.rowCount() == 6
    dock.set_filters(text="x=3.5")
    assert [r.sequence for r in dock.visible_rows()] == [3]
    dock.set_filters(text="switch manual")  # a command name
    assert {r.code for r in dock.visible_rows()} == {0x11}
    dock.set_filters(text="切换")  # … in either language
    assert {r.code for r in dock.visible_rows()} == {0x11}
    dock.set_filters(text="10.0.0.2:178")  # the endpoint
    assert dock.proxy.rowCount() == 12
    dock.set_filters(text="10 17 00 80")  # raw bytes: service 0x10, command 0x17, exec 0x80… none
    assert dock.proxy.rowCount() == 0
    dock.set_filters(text="01 04 00 10 11 80")  # reply, seq 4, service, 0x11, exec 0x80
    assert [r.sequence for r in dock.visible_rows()] == [4]
    dock.set_filters()
    assert dock.proxy.rowCount() == 12


def test_typed_text_is_applied_after_a_debounce(qtbot, dock):
    feed(dock, conversation(4))
    dock.model.flush()
    qtbot.keyClicks(dock.filter_edit, "switch")
    assert dock.proxy.rowCount() == 8  # not yet: the filter waits until typing pauses
    qtbot.waitUntil(lambda: dock.proxy.rowCount() == 4)
    dock.direction_combo.setCurrentIndex(dock.direction_combo.findData(Direction.SENT))
    assert dock.proxy.rowCount() == 2
    dock.command_combo.setCurrentIndex(dock.command_combo.findData(0x17))
    assert dock.proxy.rowCount() == 0
    assert dock.command_combo.currentText() == "0x17 get run status"


def test_csv_export_of_all_and_filtered_rows(qtbot, dock, tmp_path):
    feed(dock, conversation(4))  # pending rows are flushed by the export
    path = tmp_path / "all.csv"
    assert dock.export_csv(path) == 8
    with open(path, newline="", encoding="utf-8-sig") as f:
        got = list(csv.DictReader(f))
    assert tuple(got[0]) == FIELDS and len(got) == 8
    assert {k: got[1][k] for k in ("time", "direction", "endpoint", "sequence", "command", "command_name",
                                   "exec_code", "rtt_ms")} == {
        "time": "0.003", "direction": "received", "endpoint": "10.0.0.2:17800", "sequence": "1",
        "command": "0x17", "command_name": "get run status", "exec_code": "0x00", "rtt_ms": "2.500"}
    assert "x=1.5 m" in got[1]["summary"]
    assert bytes.fromhex(got[1]["hex"]) == dock.model.row(1).data
    assert got[0]["exec_code"] == "" and got[0]["rtt_ms"] == "" and got[0]["direction"] == "sent"

    dock.set_filters(command=0x11, direction=Direction.RECEIVED)
    path = tmp_path / "filtered.csv"
    assert dock.export_csv(path, filtered=True) == 2
    with open(path, newline="", encoding="utf-8-sig") as f:
        got = list(csv.DictReader(f))
    assert [(r["sequence"], r["exec_code"]) for r in got] == [("2", "0x00"), ("4", "0x80")]


def test_selecting_a_row_shows_the_decoded_packet(qtbot, dock):
    feed(dock, conversation(2))
    dock.model.flush()
    assert dock.detail.stack.currentIndex() == 0  # the hint
    dock.view.selectRow(1)
    qtbot.waitUntil(lambda: dock.detail.row() is not None)
    row = dock.detail.row()
    assert row.direction is Direction.RECEIVED and row.sequence == 1
    panel = dock.detail.panel
    assert dock.detail.stack.currentIndex() == 1
    assert panel.find_item("body.x").text(1) == "1.5 m"
    assert panel.raw.data() == row.data
    banner = dock.detail.banner.text()
    assert "received from 10.0.0.2:17800" in banner and "0x17 get run status" in banner
    assert "RTT 2.5 ms" in banner and "exec 0x00" in banner

    dock.select_row(2)  # a request, with its body decoded too
    assert dock.detail.row().direction is Direction.SENT
    assert panel.find_item("body.mode").text(1) == "1 (automatic)"
    assert "sent to 10.0.0.2:17800" in dock.detail.banner.text()


def test_anomaly_rows(qtbot, dock):
    ex = exchange(0x17, 9, ex_id=42)
    late = received(None, 0x17, 9, T0 + 2)
    ex.state = ExchangeState.TIMED_OUT
    stray = received(None, 0x15, 77, T0 + 3)
    garbage = b"\x01\x02\x03"
    feed(dock, [sent(ex, T0), late, LateReply(ex, late.packet),
                stray, UnmatchedReply(stray.packet, PEER, "no request with sequence 77"),
                DatagramReceived(garbage, PEER, T0 + 4, p.decode(garbage), None),
                BadDatagram(garbage, PEER, p.decode(garbage), "3 bytes: shorter than a header")])
    dock.model.flush()
    assert [cells(dock, i)[1] for i in range(7)] == ["→", "←", "⚠", "←", "⚠", "←", "⚠"]
    t, _, endpoint, seq, command, _, rtt, summary = cells(dock, 2)
    assert (t, endpoint, seq, command, rtt) == ("2.000", "10.0.0.2:17800", "9", "0x17 get run status", "")
    assert summary.startswith("late reply (request 42 had timed out) · ")
    assert cells(dock, 4)[7].startswith("unmatched reply: no request with sequence 77")
    assert cells(dock, 6)[3:5] == ["", ""] and "shorter than a header" in cells(dock, 6)[7]
    assert "anomaly" in dock.proxy.index(2, Column.DIRECTION).data(Qt.ItemDataRole.ToolTipRole)

    dock.set_filters(direction=Direction.ANOMALY)
    assert dock.proxy.rowCount() == 3
    dock.select_row(0)
    assert "late reply" in dock.detail.banner.text()

    dup = received(None, 0x17, 9, T0 + 5)
    feed(dock, [DuplicateReply(ex, dup.packet)])
    dock.model.flush()
    assert dock.proxy.rowCount() == 4 and "duplicate reply" in cells(dock, 3)[7]


def test_ten_thousand_rows_go_in_a_few_batches(qtbot, dock):
    inserts = []
    dock.model.rowsInserted.connect(lambda _p, first, last: inserts.append(last - first + 1))
    events = conversation(5000)
    feed(dock, events)
    qtbot.waitUntil(lambda: dock.proxy.rowCount() == 10_000)
    assert sum(inserts) == 10_000 and len(inserts) <= 10  # batched, not one signal per row
    assert dock.model.unsummarised() > 9_000  # decoded lazily: only what was displayed
    dock.view.viewport().repaint()
    assert dock.following()  # auto-scroll: the newest row is in view
    sb = dock.view.verticalScrollBar()
    qtbot.waitUntil(lambda: sb.maximum() > 0 and sb.value() == sb.maximum())
    assert dock.view.rowAt(dock.view.viewport().height() - 3) == 9_999  # the newest row is at the bottom
    dock.set_filters(command=0x11, direction=Direction.RECEIVED)  # still answers
    assert dock.proxy.rowCount() == 2_500


def test_the_cap_drops_the_oldest(qtbot):
    dock = TrafficLogDock(cap=100)
    qtbot.addWidget(dock)
    feed(dock, conversation(60))  # 120 rows
    dock.model.flush()
    assert dock.model.rowCount() == 100 and dock.model.dropped == 20
    assert dock.model.row(0).sequence == 11  # rows of pairs 1‥10 went first
    assert cells(dock, 0)[0] == "1.000"  # time stays relative to the first row ever logged
    feed(dock, conversation(10))
    dock.model.flush()
    assert dock.model.rowCount() == 100 and dock.model.row(99).sequence == 10
    assert "40 oldest dropped" in dock.status_label.text()
    dock.model.set_cap(30)
    assert dock.model.rowCount() == 30


def test_pause_keeps_counting_and_clear_empties(qtbot, dock):
    feed(dock, conversation(2))
    dock.model.flush()
    dock.pause_button.click()
    feed(dock, conversation(3))
    dock.model.flush()
    assert dock.model.rowCount() == 4 and dock.model.missed == 6
    assert "paused: 6 not logged" in dock.status_label.text()
    dock.pause_button.click()
    feed(dock, conversation(1))
    qtbot.waitUntil(lambda: dock.model.rowCount() == 6)
    assert "6 not logged while paused" in dock.status_label.text()
    dock.select_row(0)
    dock.clear_button.click()
    assert dock.model.rowCount() == 0 and dock.model.total == 0 and dock.detail.row() is None
    feed(dock, conversation(1)[1:])
    dock.model.flush()
    assert cells(dock, 0)[0] == "0.000"


def test_language_switch_relabels_rows(qtbot, dock):
    feed(dock, conversation(2))
    dock.model.flush()
    assert cells(dock, 1)[4] == "0x17 get run status"
    i18n.set_language("zh")
    assert cells(dock, 1)[4] == "0x17 " + REGISTRY.get(0x17).zh
    assert "(自动)" in cells(dock, 1)[7]
    assert dock.command_combo.itemText(dock.command_combo.findData(0x11)) == "0x11 " + REGISTRY.get(0x11).zh


def test_auto_scroll_stops_when_the_user_scrolls_up(qtbot, dock):
    feed(dock, conversation(100))
    dock.model.flush()
    sb = dock.view.verticalScrollBar()
    qtbot.waitUntil(lambda: sb.maximum() > 0 and sb.value() == sb.maximum())
    sb.setValue(10)  # the user scrolls up
    assert not dock.following()
    feed(dock, conversation(20))
    dock.model.flush()
    qtbot.waitUntil(lambda: sb.maximum() > 190)
    assert sb.value() == 10
    sb.setValue(sb.maximum())  # back to the bottom: following again
    feed(dock, conversation(20))
    dock.model.flush()
    qtbot.waitUntil(lambda: sb.maximum() > 230 and sb.value() == sb.maximum())
    assert dock.following()


def test_real_bridge_and_simulator(qtbot, dock):
    from kctool.sim import SimConfig, SimServer
    from kctool.ui.session_bridge import SessionBridge

    with SimServer(SimConfig(ready=True), ports=[0]) as server:
        host, port = server.addresses[0]
        bridge = SessionBridge(ConnectionProfile.single(host, port))
        try:
            dock.attach(bridge)
            with qtbot.waitSignal(bridge.reply_received, timeout=3000):
                bridge.request(0x17)
            qtbot.waitUntil(lambda: dock.model.rowCount() == 2)
            rows = dock.model.rows()
            assert [r.direction for r in rows] == [Direction.SENT, Direction.RECEIVED]
            assert all(r.code == 0x17 for r in rows) and rows[0].sequence == rows[1].sequence
            assert rows[1].rtt is not None and 0 <= rows[1].rtt < 1.0
            assert cells(dock, 1)[6] != "" and cells(dock, 1)[5] == "0x00"
            assert "mode=" in cells(dock, 1)[7]
            assert dock.proxy.index(1, 0).data(ROW_ROLE) is rows[1]
            dock.detach()
            with qtbot.waitSignal(bridge.reply_received, timeout=3000):
                bridge.request(0x17)
            dock.model.flush()
            assert dock.model.rowCount() == 2  # detached: nothing more logged
        finally:
            dock.detach()
            bridge.close()
