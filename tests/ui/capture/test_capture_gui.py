"""The traffic log's Capture menu with real widgets: export pcap/pcapng, import a capture, replay it."""

from __future__ import annotations

import time

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFileDialog

from kctool import protocol as p
from kctool.capture import load_capture, open_writer
from kctool.ui.traffic import Direction, TrafficLogDock


CLIENT, VEHICLE = ("192.168.7.2", 50100), ("192.168.7.9", 17800)
T0 = 1_760_000_000.0


def write_session(path, n=6, step=0.2):
    """n exchanges of 0x17 with the vehicle moving along x, a DNS packet, and an unanswered 0x1D."""
    with open_writer(path) as w:
        for i in range(n):
            w.write(T0 + i * step, CLIENT, VEHICLE, p.encode_request(0x17, sequence=i + 1))
            w.write(T0 + i * step + 0.003, VEHICLE, CLIENT,
                    p.encode_reply(0x17, {"x": 1.0 + i, "y": 2.0, "angle": 0.5, "battery": 0.8}, sequence=i + 1))
        w.write(T0 + n * step, CLIENT, ("8.8.8.8", 53), b"\x12\x34" + bytes(20))
        w.write(T0 + n * step + 0.01, CLIENT, VEHICLE, p.encode_request(0x1D, sequence=n + 1))


def click_action(qtbot, dock, action):
    """Choose an entry of the traffic log's Capture menu (what a click on it does)."""
    assert dock.capture.button.menu() is dock.capture.menu and action in dock.capture.menu.actions()
    assert dock.capture.button.isVisibleTo(dock) and action.isEnabled()
    action.trigger()


def test_import_capture_rows_times_endpoints_and_skipped(qtbot, tmp_path, monkeypatch):
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    cap = tmp_path / "site.pcapng"
    write_session(cap)
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(cap), ""))
    click_action(qtbot, dock, dock.capture.import_action)
    rows = [r for r in dock.model.rows() if r.direction is not Direction.ANOMALY]
    assert len(rows) == 13
    assert [r.direction for r in rows[:2]] == [Direction.SENT, Direction.RECEIVED]
    assert rows[1].rtt == pytest.approx(0.003, abs=1e-5) and rows[1].sequence == 1
    assert rows[0].addr == VEHICLE and rows[1].addr == VEHICLE
    assert dock.model.wall_time_text(rows[0]) == time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(T0)) + ".000"
    assert "13 datagrams imported from site.pcapng · 1 other packets skipped" in dock.status_label.text()
    assert "x=3 m" in dock.model.summary(rows[5])


@pytest.mark.parametrize("fmt", ["pcapng", "pcap"])
def test_export_then_import_gives_the_same_datagrams(qtbot, tmp_path, monkeypatch, fmt):
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    cap = tmp_path / "in.pcapng"
    write_session(cap)
    dock.capture.import_capture(cap)
    out = tmp_path / f"out.{fmt}"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(out), ""))
    action = dock.capture.export_pcapng_action if fmt == "pcapng" else dock.capture.export_pcap_action
    assert action in dock.export_menu.actions()  # Export ▸ pcapng / pcap, as well as in the Capture menu
    click_action(qtbot, dock, action)
    assert "13 datagrams written" in dock.status_label.text()
    a, b = load_capture(cap).records, load_capture(out).records
    assert [(r.src, r.dst, r.data) for r in a] == [(r.src, r.dst, r.data) for r in b]
    assert [round(r.time, 5) for r in a] == [round(r.time, 5) for r in b]
    if fmt == "pcapng":
        assert b[1].comment.startswith("temperature=") or "x=1 m" in b[1].comment


def test_a_bad_file_is_named_not_a_traceback(qtbot, tmp_path, monkeypatch):
    from PySide6.QtWidgets import QMessageBox
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    bad = tmp_path / "notes.pcap"
    bad.write_bytes(b"\xd4\xc3\xb2\xa1" + bytes(10))
    shown = []
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(bad), ""))
    monkeypatch.setattr(QMessageBox, "warning", lambda parent, title, text: shown.append(text))
    click_action(qtbot, dock, dock.capture.import_action)
    assert shown and "notes.pcap: byte 14: the pcap file header is cut short" in shown[0]
    assert dock.model.rowCount() == 0


def test_replay_window_plays_at_5x_and_seeks(qtbot, tmp_path):
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    cap = tmp_path / "r.pcapng"
    write_session(cap, n=6, step=0.2)  # 1.2 s recorded
    win = dock.capture.open_replay(cap)
    qtbot.addWidget(win)
    win.speed_combo.setCurrentIndex(1)  # 5×
    assert dock.capture.replay.speed == 5.0
    t = time.monotonic()
    qtbot.mouseClick(win.play_button, Qt.MouseButton.LeftButton)
    assert win.play_button.text() == "Pause"
    qtbot.waitUntil(lambda: dock.capture.replay.clock.finished, timeout=5000)
    took = time.monotonic() - t
    assert 0.15 < took < 1.2  # 1.2 s at 5× is 0.24 s, not 1.2 s
    dock.model.flush()
    assert len([r for r in dock.model.rows() if r.direction is not Direction.ANOMALY]) == 13
    assert win.play_button.text() == "Play" and "13 of 13" in win.count_label.text()
    # jump back to the middle: only what lies after is delivered again
    win.slider.setSliderPosition(500)
    win.slider.triggerAction(win.slider.SliderAction.SliderNoAction)
    dock.capture.replay.seek(0.6)
    before = dock.model.total
    win.speed_combo.setCurrentIndex(2)  # max
    qtbot.mouseClick(win.play_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: dock.capture.replay.clock.finished, timeout=5000)
    dock.model.flush()
    assert 4 <= dock.model.total - before <= 8


def test_chinese_labels(qtbot, tmp_path):
    from kctool.ui import i18n
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    i18n.set_language("zh")
    assert dock.capture.button.text() == "抓包"
    assert dock.capture.import_action.text() == "导入抓包文件…"
    cap = tmp_path / "z.pcapng"
    write_session(cap, n=1)
    win = dock.capture.open_replay(cap)
    qtbot.addWidget(win)
    assert win.play_button.text() == "播放" and win.speed_combo.itemText(2) == "最快"
    assert win.windowTitle() == "回放：z.pcapng"


def test_relay_session_shows_what_passes_and_the_findings(qtbot):
    import socket

    from kctool.sim.server import SimServer
    srv = SimServer(ports=(0,)).start()
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    try:
        dlg = dock.capture.open_relay()
        qtbot.addWidget(dlg)
        dlg.listen_edit.setText("127.0.0.1:99999")
        assert not dlg.start_button.isEnabled() and "is not HOST:PORT" in dlg.status_label.text()
        dlg.listen_edit.setText("127.0.0.1:0")
        dlg.to_edit.setText(f"127.0.0.1:{srv.addresses[0][1]}")
        qtbot.mouseClick(dlg.start_button, Qt.MouseButton.LeftButton)
        assert dlg.session is not None and dlg.start_button.text() == "Stop relay"
        at = dlg.session.addresses[0]
        c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        c.bind(("127.0.0.1", 0))
        c.settimeout(2)
        for seq in (1, 2):  # 10 ms apart: too fast
            c.sendto(p.encode_request(0x17, sequence=seq), at)
            time.sleep(0.01)
        for _ in range(2):
            assert p.decode(c.recvfrom(65535)[0]).ok
        c.close()
        qtbot.waitUntil(lambda: dlg.findings.count() >= 1 and dock.model.total >= 4, timeout=3000)
        assert dlg.findings.item(0).text().startswith("[dispatcher] requests faster than 50 ms: 0x17")
        dock.model.flush()
        rows = [r for r in dock.model.rows() if r.direction is not Direction.ANOMALY]
        assert [r.direction for r in rows] == [Direction.SENT, Direction.RECEIVED] * 2 or \
            sorted(r.direction for r in rows) == [Direction.SENT] * 2 + [Direction.RECEIVED] * 2
        qtbot.mouseClick(dlg.start_button, Qt.MouseButton.LeftButton)
        assert dlg.session is None and "exchange(s) answered" in dlg.status_label.text()
    finally:
        dock.capture.shutdown()
        srv.stop()


def test_export_of_a_live_session_has_real_times_endpoints_and_summaries(qtbot, tmp_path):
    from kctool.session.profile import ConnectionProfile
    from kctool.sim.server import SimServer
    from kctool.ui.session_bridge import SessionBridge

    srv = SimServer(ports=(0,)).start()
    bridge = SessionBridge(ConnectionProfile.single("127.0.0.1", srv.addresses[0][1]))
    dock = TrafficLogDock(batch_ms=1)
    qtbot.addWidget(dock)
    dock.attach(bridge)
    try:
        t0 = time.time()
        exs = [bridge.request(0x17), bridge.request(0x1D)]
        qtbot.waitUntil(lambda: all(ex.done for ex in exs), timeout=5000)
        t1 = time.time()
        out = tmp_path / "live.pcapng"
        assert dock.capture.export(out) == 4
        me = ("127.0.0.1", bridge.local_port)
    finally:
        bridge.close()
        srv.stop()
    recs = load_capture(out).records
    assert [r.direction for r in recs] == ["request", "reply", "request", "reply"]
    assert all((r.src, r.dst) == (me, srv.addresses[0]) for r in recs[::2])
    assert all((r.src, r.dst) == (srv.addresses[0], me) for r in recs[1::2])
    assert all(t0 - 0.01 <= r.time <= t1 + 0.01 for r in recs)
    assert recs[1].request is recs[0] and recs[1].rtt == pytest.approx(exs[0].rtt, abs=0.002)
    assert "x=" in recs[1].comment and recs[1].comment == dock.model.summary(dock.model.rows()[1])
