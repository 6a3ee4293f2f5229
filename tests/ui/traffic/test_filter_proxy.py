"""The traffic log's filter over a long log: judged in chunks with the event loop running in
between, matches shown as they are found, rows arriving or dropped meanwhile kept right, and the
same rows as judging every row at once."""

from __future__ import annotations

from PySide6.QtCore import QTimer

from kctool import protocol as p
from kctool.ui.traffic.model import ROW_ROLE, Direction, TrafficFilterProxy, TrafficLogModel, TrafficRow

PEER = ("10.0.0.2", 17800)


def rows(n: int, start: int = 0) -> list[TrafficRow]:
    """n received 0x17 replies, x = 0.5 * i: their summaries need a decode (cold cache)."""
    out = []
    for i in range(start, start + n):
        data = p.encode_reply(0x17, {"x": 0.5 * i, "mode": i % 2}, sequence=i & 0xFFFF)
        out.append(TrafficRow(Direction.RECEIVED, 1000.0 + i, data, PEER, i & 0xFFFF, 0x17, 0))
    return out


def make(qtbot, n: int, cap: int = 100_000) -> tuple[TrafficLogModel, TrafficFilterProxy]:
    model = TrafficLogModel(cap=cap)
    for r in rows(n):
        model.append_row(r)
    model.flush()
    model._warm_timer.stop()  # noqa: SLF001 - keep every summary cold: the worst case for the filter
    proxy = TrafficFilterProxy()
    proxy.setSourceModel(model)
    return model, proxy


def expected(model: TrafficLogModel, proxy: TrafficFilterProxy) -> list[TrafficRow]:
    return [r for r in model.rows() if proxy.accepts(r)]


def test_a_text_filter_over_a_cold_log_yields_to_the_event_loop(qtbot):
    model, proxy = make(qtbot, 6000)
    progress = []
    proxy.scan_progress.connect(lambda done, total: progress.append(done))
    seen_while_scanning = []
    proxy.set_text("mode=1")
    assert proxy.scanning(), "6000 cold rows cannot all be judged in the first chunk"
    first_chunk = proxy.rowCount()
    QTimer.singleShot(0, lambda: seen_while_scanning.append(proxy.scanning()))
    qtbot.waitUntil(lambda: not proxy.scanning(), timeout=60_000)
    assert seen_while_scanning == [True]  # the GUI thread ran a timer between two chunks
    assert len(progress) > 2 and progress == sorted(progress) and progress[-1] == 6000
    assert 0 < first_chunk < proxy.rowCount() == 3000  # matches shown as they are found
    got = [proxy.index(i, 0).data(ROW_ROLE) for i in range(proxy.rowCount())]
    assert got == expected(model, proxy)


def test_rows_arriving_and_dropped_during_a_scan_are_kept_right(qtbot):
    model, proxy = make(qtbot, 3000, cap=3200)
    proxy.set_text("mode=0")
    assert proxy.scanning()
    for r in rows(500, start=3000):  # 500 more: the cap drops the 300 oldest
        model.append_row(r)
    model.flush()
    qtbot.waitUntil(lambda: not proxy.scanning(), timeout=60_000)
    assert model.rowCount() == 3200 and model.dropped == 300
    shown = proxy.source_rows()
    assert shown == expected(model, proxy) and len(shown) == 1600
    assert shown[0].sequence == 300 and shown[-1].sequence == 3498
    # after the scan, new rows are judged as they arrive
    for r in rows(4, start=3500):
        model.append_row(r)
    model.flush()
    assert [r.sequence for r in proxy.source_rows()[-2:]] == [3500, 3502]


def test_source_rows_finishes_the_scan_and_clearing_the_filter_shows_all(qtbot):
    model, proxy = make(qtbot, 2000)
    proxy.set_filters(direction=Direction.RECEIVED, text="x=10.5")
    assert [r.sequence for r in proxy.source_rows()] == [21]
    assert not proxy.scanning()
    proxy.set_filters()
    assert not proxy.is_filtering_by_user() and proxy.rowCount() == 2000
    model.clear()
    assert proxy.rowCount() == 0
