"""Plot dock benchmark: 6 series at 20 Hz with the map and the traffic log running, 60 s of
values replayed at full speed (one frame per 50 ms of data), offscreen.

    python3 bench/plots.py            # --seconds 20 for a shorter run

A frame is one 20 Hz tick handled the way the GUI handles it: a 0x17 reply and a 0xAF push go
through the session bridge's signals (plots, status strip, events, the map's vehicle and the
traffic log all take them), the plot dock redraws its 60 s window, and the event loop runs
what is pending, painting every widget that changed. The baseline, in the same run and interleaved in
blocks of 50 frames, is a bare pyqtgraph PlotWidget given the same six windows of data each
frame, the event loop painting it the same way; "ratio" is subject / baseline. Goals (issue 15): a frame ≤ 16 ms
median and ≤ 50 ms max; memory bounded by the ring buffers (a 30 s buffer is overrun twice).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

import pyqtgraph as pg  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from kctool import protocol as p  # noqa: E402
from kctool.session.events import DatagramReceived  # noqa: E402

RATE_HZ = 20
BLOCK = 50
GOAL_MEDIAN, GOAL_MAX = 0.016, 0.050
SERIES = [(0x17, "battery"), (0x17, "x"), (0x17, "y"), (0x17, "speed"), (0x17, "task_status"),
          (0xAF, "running.speed")]
BUFFER_SAMPLES = 30 * RATE_HZ


def rss_bytes() -> int:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return 0


def packets(i: int) -> tuple[bytes, bytes]:
    """Recorded-like values for tick `i`: a lap on a 4 m circle, battery draining, task steps."""
    t = i / RATE_HZ
    x, y = 10 + 4 * math.cos(t / 6), 8 + 4 * math.sin(t / 6)
    run = {"x": x, "y": y, "angle": t / 6 + math.pi / 2, "battery": 0.9 - t * 0.0005, "speed": 0.66 + 0.1 * math.sin(t),
           "task_status": 2 if int(t) % 10 < 8 else 4, "mode": 1, "localisation_state": 1, "confidence": 0.97}
    agv = {"location": {"x": x, "y": y, "theta": t / 6}, "running": {"speed": 0.66 + 0.1 * math.sin(t), "work_mode": 3},
           "battery": {"level": 0.9 - t * 0.0005}}
    return (p.encode_reply(0x17, run, sequence=i & 0xFFFF), p.encode_reply(0xAF, agv, sequence=i & 0xFFFF))


class Clock:
    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=60.0)
    args = ap.parse_args()
    app = QApplication.instance() or QApplication(sys.argv)
    from kctool.ui.app import create_main
    from kctool.ui.settings import Settings

    # the plot canvas' own paint time per frame (where the frame goes); patched before any view
    # exists, as PySide looks its virtual overrides up once per class
    paints: list[float] = []
    map_paints: list[float] = []
    from pyqtgraph.widgets.GraphicsView import GraphicsView

    view_paint = GraphicsView.paintEvent

    def timed_paint(widget, event):  # noqa: ANN001
        t = time.perf_counter()
        view_paint(widget, event)
        if widget.objectName() == "plotCanvas":
            paints.append(time.perf_counter() - t)
        elif type(widget).__name__ == "MapView":
            map_paints.append(time.perf_counter() - t)

    GraphicsView.paintEvent = timed_paint
    tmp = tempfile.TemporaryDirectory()
    settings = Settings(path=Path(tmp.name) / "kctool.ini")
    settings.set("plots/buffer_samples", BUFFER_SAMPLES)
    built = create_main(settings, demo=True)
    window, controller = built.window, built.controller
    window.resize(1280, 800)
    window.show()
    window.workspaces.switch("drive")  # map, plots and events shown; the traffic log records behind
    parts = built.require_docks().live
    clock = Clock()
    parts.live.now = clock  # the replay's clock: 50 ms a frame
    dock = parts.plots
    for code, path in SERIES:
        dock.plot_field(code, path)
    window.docks["plots"].raise_()
    assert window.docks["map"].isVisible() and dock.canvas.isVisible()
    bridge = controller.bridge
    sub = object()
    from kctool.protocol import REGISTRY
    from kctool.session.events import Exchange, ExchangeState
    from kctool.session.profile import Endpoint

    exchange = Exchange(-1, REGISTRY.get(0x17), {}, Endpoint("127.0.0.1", 17804), 1, p.encode_request(0x17), 0.0,
                        1.0, 0, tag=("bench",))
    exchange.state, exchange.attempts = ExchangeState.ANSWERED, 1
    for _ in range(10):
        app.processEvents()

    base = pg.PlotWidget(background="w")
    base.resize(dock.canvas.size())
    base.show()
    curves = [base.plot(pen=pg.mkPen(c)) for c in ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf")]

    frames = int(args.seconds * RATE_HZ)
    subject, baseline, parts_t = [], [], []
    ring_bytes0 = parts.live.store.nbytes
    rss_mid = 0
    i = 0
    while i < frames:
        for _ in range(BLOCK):  # subject
            if i >= frames:
                break
            clock.t += 1.0 / RATE_HZ
            d17, daf = packets(i)
            t0 = time.perf_counter()
            pk17, pkaf = p.decode(d17), p.decode(daf)
            bridge.datagram_received.emit(DatagramReceived(d17, ("127.0.0.1", 17804), clock.t, pk17, None))
            bridge.reply_received.emit(exchange, pk17, 0.002)
            bridge.datagram_received.emit(DatagramReceived(daf, ("127.0.0.1", 17804), clock.t, pkaf, None))
            bridge.pushed.emit(sub, pkaf)
            t1 = time.perf_counter()
            dock.redraw()
            t2 = time.perf_counter()
            app.processEvents()  # paints what changed: plots, map, log, strip
            subject.append(time.perf_counter() - t0)
            parts_t.append((t1 - t0, t2 - t1, time.perf_counter() - t2))
            i += 1
            if i == frames // 2:
                rss_mid = rss_bytes()
        for _ in range(BLOCK):  # baseline: the same windows of data, a bare PlotWidget
            t0 = time.perf_counter()
            for curve, s in zip(curves, dock.series()):
                tt, vv = s.ring.window(clock.t - dock.setup.window_s, clock.t)
                curve.setData(tt - clock.t, vv)
            app.processEvents()
            baseline.append(time.perf_counter() - t0)
    rss_end = rss_bytes()
    ring_bytes1 = parts.live.store.nbytes
    kept = [len(s.ring) for s in dock.series()]
    controller.shutdown()
    window.close()

    def line(name, xs):
        return f"{name:<28} min {min(xs) * 1000:6.2f} ms  median {statistics.median(xs) * 1000:6.2f} ms  " \
               f"max {max(xs) * 1000:6.2f} ms"

    warm = subject[5:] or subject
    print(f"{frames} frames ({args.seconds:g} s of 6 series at {RATE_HZ} Hz), blocks of {BLOCK}, interleaved")
    print(line("subject (dock+map+log)", warm))
    print(line("baseline (bare PlotWidget)", baseline[5:] or baseline))
    for name, k in (("signals (views take values)", 0), ("plot redraw", 1), ("event loop (paint)", 2)):
        xs = [pt[k] for pt in parts_t[5:]] or [0.0]
        print(f"  {name:<28} median {statistics.median(xs) * 1000:6.2f} ms  max {max(xs) * 1000:6.2f} ms")
    for name, xs in (("of which the plots paint", paints), ("of which the map paints", map_paints)):
        if xs:
            print(f"  {name:<28} median {statistics.median(xs) * 1000:6.2f} ms  max {max(xs) * 1000:6.2f} ms"
                  f"  ({len(xs)} paints)")
    med, mx = statistics.median(warm), max(warm)
    ratio_min = min(warm) / min(baseline)
    ratio_med = med / statistics.median(baseline)
    print(f"ratio subject/baseline       min {ratio_min:5.2f}×  median {ratio_med:5.2f}×")
    print(f"{'PASS' if med <= GOAL_MEDIAN else 'MISS'}  frame median {med * 1000:.2f} ms ≤ {GOAL_MEDIAN * 1000:.0f} ms")
    print(f"{'PASS' if mx <= GOAL_MAX else 'MISS'}  frame max {mx * 1000:.2f} ms ≤ {GOAL_MAX * 1000:.0f} ms")
    bounded = ring_bytes1 == ring_bytes0 and all(k <= BUFFER_SAMPLES for k in kept)
    growth = (rss_end - rss_mid) / 2**20 if rss_mid else float("nan")
    print(f"{'PASS' if bounded and growth < 16 else 'MISS'}  memory bounded: ring buffers {ring_bytes1 / 2**20:.2f} MB "
          f"before and after ({max(kept)} ≤ {BUFFER_SAMPLES} samples kept per series), RSS growth over the "
          f"second half {growth:.1f} MB (< 16 MB)")
    tmp.cleanup()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
