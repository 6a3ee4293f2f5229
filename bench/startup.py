"""Startup and traffic-log benchmark (issue 5), offscreen.

    python3 bench/startup.py            # add --runs 5 for more cold starts, --quick to skip (c)
    python3 bench/startup.py --only-c   # only (c), the 100k-row traffic-log part

(a) Cold start to first paint. Each run is a fresh interpreter: the parent notes ``time.time()``
    just before launching it; the child imports, builds the QApplication and the window, shows
    it, and reports ``time.time()`` at the first Paint event any widget receives (and at the first
    ``QTimer.singleShot(0)`` after show). Measured for a bare QMainWindow with one QLabel (the
    baseline: interpreter + Qt start), for kctool's MainWindow, and for the MainWindow with the
    traffic-log dock in its slot. Goal: ≤ 1.5 s for the MainWindow.
(b) Traffic-log insert cost per row at 10k rows: 10 000 synthetic DatagramSent/DatagramReceived
    events (0x17 request/reply pairs) fed through the dock's slots (the batched path), then
    events processed until all rows are in the table and the viewport has painted. Baseline, in
    the same run: a QStandardItemModel in a QTableView, one ``appendRow`` of 8 items per row.
(c) At the 100k-row cap, before any summary is warm: typing a text filter must never stall the
    GUI thread for more than 100 ms (issue 18 §5). The longest gap between two turns of the event
    loop (a zero-delay heartbeat timer) from the filter change until the scan is done is the
    stall; the baseline, the same way: Qt's own QSortFilterProxyModel filtering a
    QStandardItemModel that already holds the same 100k summary strings. Then the memory per row
    (tracemalloc: rows as logged, and once summarised), the background summary cost per row,
    and each filter's stall with warm summaries. Goal lines print PASS or MISS.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

GOAL_START = 1.5

CHILD = r"""
import json, os, sys, time
started = time.time()
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
sys.path.insert(0, sys.argv[3])
mode, tmp = sys.argv[1], sys.argv[2]
marks = {"started": started}
if mode == "bare":
    from PySide6.QtCore import QEvent, QObject, QTimer
    from PySide6.QtWidgets import QApplication, QLabel, QMainWindow
    marks["imported"] = time.time()
    app = QApplication(["bench"])
    marks["app"] = time.time()
    window = QMainWindow()
    window.setCentralWidget(QLabel("kctool"))
    window.resize(1440, 900)
else:
    import kctool.ui.app as kapp
    from PySide6.QtCore import QEvent, QObject, QTimer
    from kctool.ui.main_window import MainWindow
    from kctool.presets import PresetStore
    from kctool.ui.settings import Settings
    if mode == "log":
        from kctool.ui.traffic import TrafficLogDock
    marks["imported"] = time.time()
    app = kapp.make_app(["kctool"])
    settings = Settings(path=os.path.join(tmp, "kctool.ini"))
    kapp.start_language(settings)
    marks["app"] = time.time()
    window = MainWindow(settings, PresetStore(os.path.join(tmp, "presets")))
    if mode == "log":
        window.set_dock_widget("traffic_log", TrafficLogDock())
marks["window"] = time.time()


def done():
    if "paint" in marks and "tick" in marks:
        print(json.dumps(marks), flush=True)
        os._exit(0)  # teardown is not startup


class FirstPaint(QObject):
    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.Paint and "paint" not in marks:
            marks["paint"] = time.time()
            QTimer.singleShot(0, done)
        return False


spy = FirstPaint()
app.installEventFilter(spy)
window.show()
marks["shown"] = time.time()


def tick():
    marks["tick"] = time.time()
    done()


QTimer.singleShot(0, tick)
QTimer.singleShot(15000, lambda: (print(json.dumps(marks), flush=True), os._exit(3)))
app.exec()
"""


def cold_start(mode: str, tmp: str) -> dict[str, float]:
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    t0 = time.time()
    r = subprocess.run([sys.executable, "-c", CHILD, mode, tmp, str(REPO)], capture_output=True, text=True,
                       env=env, timeout=60)
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("{")]
    if r.returncode != 0 or not lines:
        raise SystemExit(f"{mode} start failed (exit {r.returncode}):\n{r.stdout}\n{r.stderr}")
    marks = json.loads(lines[-1])
    return {k: v - t0 for k, v in marks.items()}


def part_a(runs: int) -> None:
    modes = (("bare", "bare QMainWindow + QLabel"), ("kctool", "kctool MainWindow"),
             ("log", "MainWindow + traffic-log dock"))
    results: dict[str, list[dict[str, float]]] = {m: [] for m, _ in modes}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(runs):  # interleaved, so a slow moment hits every variant alike
            for m, _ in modes:
                results[m].append(cold_start(m, os.path.join(tmp, f"{m}{i}")))
    print("(a) cold start → first paint (fresh interpreter each run, seconds from launch)")
    print(f"    {'':32} {'min':>7} {'median':>7} {'ratio':>6}  goal")
    base = statistics.median(r["paint"] for r in results["bare"])
    for m, label in modes:
        paints = [r["paint"] for r in results[m]]
        med = statistics.median(paints)
        goal = "" if m == "bare" else f"≤ {GOAL_START:.1f} s  {'PASS' if med <= GOAL_START else 'MISS'}"
        print(f"    {label:32} {min(paints):7.3f} {med:7.3f} {med / base:6.2f}  {goal}")
    print()
    print("    median breakdown (s from launch)  interpreter  imports      app   window    shown    paint  tick")
    for m, label in modes:
        med = {k: statistics.median(r[k] for r in results[m]) for k in results[m][0]}
        print(f"    {label:32} {med['started']:11.3f} {med['imported']:8.3f} {med['app']:8.3f} "
              f"{med['window']:8.3f} {med['shown']:8.3f} {med['paint']:8.3f} {med['tick']:5.3f}")
    print()


def synthetic_events(n_rows: int):
    from kctool import protocol as p
    from kctool.protocol import REGISTRY
    from kctool.session.events import DatagramReceived, DatagramSent, Exchange, ExchangeState
    from kctool.session.profile import Endpoint

    peer = ("10.0.0.2", 17800)
    cmd = REGISTRY.get(0x17)
    out = []
    for i in range(n_rows // 2):
        seq = i % 65536
        t = 1000.0 + i * 0.002
        req = p.encode_request(0x17, sequence=seq)
        ex = Exchange(i, cmd, {}, Endpoint(*peer), seq, req, t, 1.0, 0, state=ExchangeState.IN_FLIGHT,
                      attempts=1, first_sent=t, last_sent=t)
        out.append(DatagramSent(req, peer, t, ex, 1))
        rep = p.encode_reply(0x17, {"x": i * 0.01, "y": 2.0, "mode": 1, "battery": 0.8}, sequence=seq)
        pk = p.decode(rep)
        ex.state, ex.reply, ex.rtt = ExchangeState.ANSWERED, pk, 0.0021
        out.append(DatagramReceived(rep, peer, t + 0.0021, pk, ex))
    return out


def _pump_until(app, cond, limit_s: float = 30.0) -> None:
    deadline = time.perf_counter() + limit_s
    while not cond():
        app.processEvents()
        if time.perf_counter() > deadline:
            raise SystemExit("timed out waiting for the rows")


def ours(app, events) -> tuple[float, float, int]:
    from PySide6.QtCore import QEvent, QCoreApplication

    from kctool.ui.traffic import TrafficLogDock

    dock = TrafficLogDock()
    dock.resize(1200, 420)
    dock.show()
    app.processEvents()
    inserts = []
    dock.model.rowsInserted.connect(lambda _p, a, b: inserts.append(b - a + 1))
    sent, received = dock.on_bridge_datagram_sent, dock.on_bridge_datagram_received
    n = len(events)
    w0, c0 = time.perf_counter(), time.process_time()
    for ev in events:
        if hasattr(ev, "packet"):
            received(ev)
        else:
            sent(ev)
    _pump_until(app, lambda: dock.proxy.rowCount() == n and dock.model.pending_count() == 0)
    dock.view.viewport().repaint()  # paints the visible rows: their summaries are decoded here
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    dock.model._warm_timer.stop()  # noqa: SLF001 — not part of this measurement
    dock.close()
    dock.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    return wall / n, cpu / n, len(inserts)


def baseline(app, events) -> tuple[float, float]:
    from PySide6.QtCore import QEvent, QCoreApplication
    from PySide6.QtGui import QStandardItem, QStandardItemModel
    from PySide6.QtWidgets import QTableView

    model = QStandardItemModel(0, 8)
    view = QTableView()
    view.setModel(model)
    view.resize(1200, 420)
    view.show()
    app.processEvents()
    n = len(events)
    t0 = events[0].time
    w0, c0 = time.perf_counter(), time.process_time()
    for ev in events:
        ex = ev.exchange
        rx = hasattr(ev, "packet")
        model.appendRow([QStandardItem(f"{ev.time - t0:.3f}"), QStandardItem("←" if rx else "→"),
                         QStandardItem(f"{ev.addr[0]}:{ev.addr[1]}"), QStandardItem(str(ex.sequence)),
                         QStandardItem("0x17"), QStandardItem("0x00" if rx else ""),
                         QStandardItem(f"{ex.rtt * 1000:.1f}" if rx else ""), QStandardItem("")])
    app.processEvents()
    view.scrollToBottom()
    view.viewport().repaint()
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    view.close()
    view.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    return wall / n, cpu / n


def part_b(app) -> None:
    events = synthetic_events(10_000)
    ours(app, events[:1000])  # warm-up: imports, first-use caches
    baseline(app, events[:1000])
    o_wall, o_cpu, batches = ours(app, events)
    b_wall, b_cpu = baseline(app, events)
    print("(b) traffic log: append 10 000 rows until shown (µs per row)")
    print(f"    {'':44} {'wall':>7} {'cpu':>7} {'ratio':>6}")
    print(f"    {'TrafficLogDock (batched, lazy summaries)':44} {o_wall * 1e6:7.2f} {o_cpu * 1e6:7.2f} "
          f"{o_wall / b_wall:6.2f}")
    print(f"    {'baseline: QStandardItemModel.appendRow':44} {b_wall * 1e6:7.2f} {b_cpu * 1e6:7.2f} {1:6.2f}")
    print(f"    rowsInserted signals for 10 000 rows: {batches}")
    print()


GOAL_STALL = 0.100


def _stall(app, start, done) -> tuple[float, float]:  # noqa: ANN001
    """(longest event-loop gap, total) seconds from `start()` until `done()`, with a heartbeat."""
    from PySide6.QtCore import QTimer

    beats = []
    timer = QTimer()
    timer.setInterval(0)
    timer.timeout.connect(lambda: beats.append(time.perf_counter()))
    timer.start()
    t0 = time.perf_counter()
    beats.append(t0)
    start()
    beats.append(time.perf_counter())
    while not done():
        app.processEvents()
    app.processEvents()
    beats.append(time.perf_counter())
    timer.stop()
    return max(b - a for a, b in zip(beats, beats[1:])), beats[-1] - t0


def _baseline_filter(app, summaries: list[str], needle: str) -> tuple[float, float]:  # noqa: ANN001
    from PySide6.QtCore import QSortFilterProxyModel, Qt
    from PySide6.QtGui import QStandardItem, QStandardItemModel

    model = QStandardItemModel(0, 1)
    for text in summaries:
        model.appendRow(QStandardItem(text))
    proxy = QSortFilterProxyModel()
    proxy.setFilterCaseSensitivity(Qt.CaseSensitivity.CaseInsensitive)
    proxy.setSourceModel(model)
    proxy.rowCount()
    return _stall(app, lambda: proxy.setFilterFixedString(needle), lambda: True)


def part_c(app) -> None:
    import tracemalloc

    from kctool.ui.traffic import Direction, TrafficLogDock

    n = 100_000
    events = synthetic_events(n)
    dock = TrafficLogDock(cap=n)
    dock.resize(1200, 420)
    dock.show()
    app.processEvents()
    tracemalloc.start()
    m0 = tracemalloc.get_traced_memory()[0]
    for ev in events:
        dock.model.append_event(ev)
    dock.model.flush()
    dock.model._warm_timer.stop()  # noqa: SLF001 — cold: the worst case for a filter
    m1 = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()  # (tracing slows every allocation ~10x: not while timing)
    print(f"(c) at the cap ({n:,} rows), summaries cold")
    needle = "x=12.3"
    stall, total = _stall(app, lambda: dock.set_filters(text=needle), lambda: not dock.proxy.scanning())
    print(f"    typing a text filter '{needle}' before warm-up     longest stall {stall * 1000:7.1f} ms, "
          f"done in {total:5.2f} s ({dock.proxy.rowCount():,} rows)  ≤ {GOAL_STALL * 1000:.0f} ms  "
          f"{'PASS' if stall <= GOAL_STALL else 'MISS'}")
    summaries = [dock.model.summary(r) for r in dock.model.rows()]
    cached = sum(sys.getsizeof(text) for text in summaries) / n
    b_stall, _ = _baseline_filter(app, summaries, needle)
    print(f"    baseline: QSortFilterProxyModel over the same 100k strings  stall {b_stall * 1000:7.1f} ms")
    raw = sum(sys.getsizeof(r.data) for r in dock.model.rows()) / n
    print(f"    memory per row: {(m1 - m0) / n:6.0f} B as logged + {raw:.0f} B of datagram bytes (shared with "
          f"the session's event), {cached:4.0f} B more once its summary is cached  (info)")
    dock.set_filters()
    for row in dock.model.rows():
        row.summary = None
    t = time.perf_counter()
    dock.model.warm(1e9)
    warm = (time.perf_counter() - t) / n
    print(f"    summary (decode + body_line), background, per row   {warm * 1e6:8.1f} µs "
          f"(≤ 10 % of a core: keeps up with {0.1 / warm:,.0f} rows/s)")
    for label, kw in (("filter: command 0x17", {"command": 0x17}),
                      ("filter: direction received", {"direction": Direction.RECEIVED}),
                      ("filter: text 'x=12.3' (summary, warm)", {"text": "x=12.3"}),
                      ("filter: text '10.0.0.2' (endpoint)", {"text": "10.0.0.2"}),
                      ("filter: hex bytes '17 00 00'", {"text": "17 00 00"}),
                      ("filter: none", {})):
        stall, total = _stall(app, lambda kw=kw: dock.set_filters(**kw), lambda: not dock.proxy.scanning())
        print(f"    {label:44} stall {stall * 1000:7.1f} ms, done {total * 1000:7.1f} ms "
              f"({dock.proxy.rowCount():,} rows)  ≤ {GOAL_STALL * 1000:.0f} ms  "
              f"{'PASS' if stall <= GOAL_STALL else 'MISS'}")
    dock.close()
    print()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3, help="cold starts per variant (default 3)")
    ap.add_argument("--quick", action="store_true", help="skip (c), the 100k-row part")
    ap.add_argument("--only-c", action="store_true", help="only (c), the 100k-row part")
    args = ap.parse_args(argv)
    if not args.only_c:
        part_a(max(1, args.runs))

    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication(["bench"])
    if not args.only_c:
        part_b(app)
    if not args.quick:
        part_c(app)
    import PySide6
    print(f"Python {sys.version.split()[0]}, PySide6 {PySide6.__version__}, Qt {QApplication.platformName()} "
          f"platform, {os.cpu_count()} CPUs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
