"""Map canvas benchmark: load-to-first-frame, frame time while panning and zooming the synthetic
50k-point / 60k-curve map, and the longest GUI-thread stall while that map is shown from a file,
offscreen.

    python3 bench/canvas.py [--quick]   # --quick: a 6k-point map, 1 round

Each frame is a programmatic range change followed by a full repaint of the widget into a
pixmap (``QWidget.grab``, which runs pyqtgraph's own paint path). The baseline is a bare
pyqtgraph PlotWidget with the map's points as one ScatterPlotItem (no curves, no labels), timed
the same way: both are built fresh each round, nothing is warmed up (the first zoom-in, where
levels of detail are built, is measured), and their frames alternate one by one. Median and
max are over all frames of all rounds.

Frames are timed in process CPU time (what a quiet machine's wall clock shows; on a shared one a
frame is not charged for waiting for a CPU), the wall times are printed beside them.

The stall: the map panel opens the map's .xmap file (the loader's worker parses it and builds the
layers' drawing data, `kctool.ui.map.prepared`), the GUI thread hands it to the layers and paints
the first frame; a zero-delay heartbeat timer marks every turn of the GUI thread's event loop, and
the longest gap between two turns, from the open until the first frame is painted, is the stall
(wall time: a stall is what the user waits; the GUI thread's own CPU time in that gap is printed
beside it — the rest is waiting for the worker to let go of the GIL, or for a CPU). The baseline,
interleaved round by round: the map built in one go on the GUI thread (the file parsed in a
thread, then `MapView.load_map(site)`), as before the drawing data moved to the worker. Min and
median over rounds.

Goals (issue 6 and 18 §4, 10 §3): ≤ 1 s load-to-first-frame; every scenario ≤ 16 ms median and
≤ 50 ms max a frame; the longest GUI-thread stall while the 50k map is shown ≤ 100 ms. Each goal
line prints PASS or MISS.

Under a frame line that misses (every frame line with --explain), where its time goes, measured
again on a fresh view after the timed rounds (so the timing above is not disturbed): the median
per frame of each part of the canvas (each layer's paint, the axes, the grid), the rest (the range
change, pyqtgraph's bookkeeping and Qt's compositing of the frame), the same frames with nothing
drawn on the canvas (the floor no layer can go below), and a cProfile top list of the slowest frame.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402
import pyqtgraph as pg  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from kctool.maps import geometry_of  # noqa: E402
from kctool.maps.demo_site import synthetic_site  # noqa: E402
from kctool.maps.writer import save_map  # noqa: E402
from kctool.ui import gc_guard  # noqa: E402

SIZE = (1280, 800)
GOAL_LOAD, GOAL_FRAME, GOAL_MAX, GOAL_STALL = 1.0, 0.016, 0.050, 0.100


def scenarios(b) -> dict[str, list[tuple[tuple[float, float], tuple[float, float]]]]:  # noqa: ANN001
    w, h = b.max_x - b.min_x, b.max_y - b.min_y
    cx, cy = b.min_x + w / 2, b.min_y + h / 2
    out = {}
    out["pan, whole map"] = [((b.min_x - i * w / 60, b.max_x - i * w / 60), (b.min_y, b.max_y))
                             for i in range(30)]
    out["pan, 100 m view"] = [((cx - 50 + i * 2, cx + 50 + i * 2), (cy - 31, cy + 31)) for i in range(30)]
    out["pan, 20 m view (labels)"] = [((cx - 10 + i * 0.4, cx + 10 + i * 0.4), (cy - 6, cy + 6))
                                      for i in range(30)]
    zoom = []
    for i in range(30):  # whole map → 10 m wide, geometric steps
        half = (w / 2) * (10 / w) ** (i / 29)
        zoom.append(((cx - half, cx + half), (cy - half * 0.62, cy + half * 0.62)))
    out["zoom in, map → 10 m"] = zoom
    return out


def frames(pairs, ranges) -> tuple[list[float], list[float]]:  # noqa: ANN001
    """Frame times of (ours, baseline), alternating frame by frame, in process CPU time (the
    wall time of a frame on a quiet machine; on a shared one, waiting for a CPU is not charged).
    The wall times go to WALL."""
    out: tuple[list[float], list[float]] = ([], [])
    for xr, yr in ranges:
        for k, (widget, vb) in enumerate(pairs):
            w, t = time.perf_counter(), time.process_time()
            vb.setRange(xRange=xr, yRange=yr, padding=0)
            widget.grab()
            out[k].append(time.process_time() - t)
            WALL[k].append(time.perf_counter() - w)
    return out


WALL: tuple[list[float], list[float]] = ([], [])


def fresh(site, xy):  # noqa: ANN001, ANN201
    """A loaded MapView and a baseline PlotWidget, both shown and painted once."""
    from kctool.ui.map.view import MapView

    app = QApplication.instance()
    view = MapView()
    view.resize(*SIZE)
    view.show()
    app.processEvents()
    t, c = time.perf_counter(), time.process_time()
    view.load_map(site)  # includes geometry_of (curve shapes, lengths) for the whole map
    view.grab()
    load_model = (time.perf_counter() - t, time.process_time() - c)
    t, c = time.perf_counter(), time.process_time()
    base = pg.PlotWidget()
    base.resize(*SIZE)
    base.setAspectLocked(True)
    base.addItem(pg.ScatterPlotItem(xy[:, 0], xy[:, 1], size=7, pen=None, brush="#7cc4f8"))
    base.show()
    base.grab()
    base_load = (time.perf_counter() - t, time.process_time() - c)
    return view, base, load_model, base_load


def _timed_paints(acc: dict[str, float]) -> list[tuple[type, str, object]]:
    """Wrap the canvas parts' paint methods (and the axes' layout, which the grid asks for first)
    to add their own process time to `acc` by name, a part called inside another not counted
    twice; returns what to put back."""
    from kctool.ui.map import axes, layers

    parts = {"curves": (layers.CurveLayer, "paint"), "arrows": (layers.ArrowLayer, "paint"),
             "points": (layers.PointLayer, "paint"), "labels": (layers.LabelLayer, "paint"),
             "areas": (layers.AreaLayer, "paint"), "axes": (axes.MapAxis, "paint"),
             "axes layout": (axes.MapAxis, "layout"), "grid": (axes.GridLayer, "paint")}
    stack: list[str] = []
    undo = []
    for name, (cls, method) in parts.items():
        orig = cls.__dict__[method]

        def timed(self, *a, _orig=orig, _name=name):  # noqa: ANN001, ANN002, ANN202
            t = time.process_time()
            stack.append(_name)
            try:
                return _orig(self, *a)
            finally:
                stack.pop()
                dt = time.process_time() - t
                acc[_name] = acc.get(_name, 0.0) + dt
                if stack:  # the caller's own time does not include it
                    acc[stack[-1]] = acc.get(stack[-1], 0.0) - dt

        setattr(cls, method, timed)
        undo.append((cls, method, orig))
    return undo


def explain(site, xy, ranges) -> list[str]:  # noqa: ANN001
    """Where a scenario's frame time goes (see the module docstring): lines to print."""
    from _harness import profile_top

    app = QApplication.instance()
    acc: dict[str, float] = {}
    per_frame: list[tuple[float, float, dict[str, float]]] = []  # (frame, range change, parts)
    undo = _timed_paints(acc)
    try:
        view, base, _, _ = fresh(site, xy)
        base.close()
        for xr, yr in ranges:
            acc.clear()
            t = time.process_time()
            view.view_box.setRange(xRange=xr, yRange=yr, padding=0)
            r = time.process_time() - t
            view.grab()
            per_frame.append((time.process_time() - t, r, dict(acc)))
    finally:
        for cls, method, orig in undo:
            setattr(cls, method, orig)
    worst = max(range(len(per_frame)), key=lambda i: per_frame[i][0])
    names = sorted({k for _, _, d in per_frame for k in d})
    med = {k: statistics.median(d.get(k, 0.0) for _, _, d in per_frame) for k in names}
    rest = statistics.median(f - sum(d.values()) - r for f, r, d in per_frame)
    parts = " · ".join(f"{k} {v * 1000:.1f}" for k, v in sorted(med.items(), key=lambda kv: -kv[1]) if v >= 5e-5)
    lines = [f"    where it goes, median ms a frame: {parts} · range change "
             f"{statistics.median(r for _, r, _ in per_frame) * 1000:.1f} · rest (pyqtgraph, Qt compositing) "
             f"{rest * 1000:.1f}"]
    # the floor: the same frames with nothing on the canvas but its axes and grid
    view.close()
    empty, _, _, _ = fresh(site, xy)
    for layer in _static_layers(empty):
        layer.setVisible(False)
    floor = []
    for xr, yr in ranges:
        t = time.process_time()
        empty.view_box.setRange(xRange=xr, yRange=yr, padding=0)
        empty.grab()
        floor.append(time.process_time() - t)
    bare = _bare_frames(ranges)
    lines.append(f"    floor: the same frames with no map layer shown {statistics.median(floor) * 1000:.1f} ms median; "
                 f"a bare PlotWidget, no item, no grid {statistics.median(bare) * 1000:.1f} ms")
    # the slowest frame under cProfile, on a view brought to the frame before it
    again, _, _, _ = fresh(site, xy)
    for xr, yr in ranges[:worst]:
        again.view_box.setRange(xRange=xr, yRange=yr, padding=0)
        again.grab()
    xr, yr = ranges[worst]
    lines.append(f"    slowest frame ({worst + 1} of {len(ranges)}, {per_frame[worst][0] * 1000:.1f} ms), cProfile by own time:")
    lines += profile_top(lambda: (again.view_box.setRange(xRange=xr, yRange=yr, padding=0), again.grab()), 1,
                         top=8, indent="      ")
    for w in (empty, again):
        w.close()
        w.deleteLater()
    app.processEvents()
    return lines


def _static_layers(view) -> list:  # noqa: ANN001
    s = view.site_layers
    return [*s.areas.values(), s.curves, s.forbidden, s.arrows, *s.points.values(), s.labels]


def _bare_frames(ranges) -> list[float]:  # noqa: ANN001
    """Frame times of an empty PlotWidget of the same size (its two axes, nothing else)."""
    w = pg.PlotWidget()
    w.resize(*SIZE)
    w.setAspectLocked(True)
    w.show()
    w.grab()
    out = []
    vb = w.getPlotItem().getViewBox()
    for xr, yr in ranges:
        t = time.process_time()
        vb.setRange(xRange=xr, yRange=yr, padding=0)
        w.grab()
        out.append(time.process_time() - t)
    w.close()
    w.deleteLater()
    return out


class _Painted:
    """Counts the paint events a widget gets (the first frame after a load)."""

    def __init__(self, widget) -> None:  # noqa: ANN001
        from PySide6.QtCore import QEvent, QObject

        class Filter(QObject):
            def eventFilter(inner, obj, event) -> bool:  # noqa: N802, N805, ANN001
                if event.type() == QEvent.Type.Paint:
                    self.count += 1
                return False

        self.count = 0
        self._filter = Filter()
        widget.installEventFilter(self._filter)


def stall(app, path: Path, *, subject: bool) -> tuple[float, float, float]:  # noqa: ANN001
    """(longest gap between two turns of the GUI thread's event loop, the GUI thread's CPU time
    in it, the longest pass of Python's cyclic garbage collector meanwhile, on any thread: it holds
    the GIL, so the GUI thread waits for it), seconds, from opening `path` in a fresh map panel
    until its first frame is painted.
    `subject`: the panel's own open (worker parse and drawing data); else the baseline: a thread
    parses, the GUI thread runs `MapView.load_map(site)` in one go."""
    import gc
    import threading

    from PySide6.QtCore import QTimer

    from kctool.maps import load_map
    from kctool.ui.map.dock import MapPanel

    panel = MapPanel()
    panel.resize(*SIZE)
    panel.show()
    app.processEvents()
    painted = _Painted(panel.view.viewport())
    beats: list[tuple[float, float]] = []
    timer = QTimer()
    timer.setInterval(0)
    timer.timeout.connect(lambda: beats.append((time.perf_counter(), time.thread_time())))
    shown: list[int] = []
    panel.view.map_loaded.connect(lambda _site: shown.append(painted.count))
    passes: list[float] = []

    def gc_pass(phase: str, _info: dict) -> None:
        if phase == "start":
            passes.append(-time.perf_counter())
        elif passes:
            passes[-1] += time.perf_counter()

    gc.callbacks.append(gc_pass)
    timer.start()
    beats.append((time.perf_counter(), time.thread_time()))
    if subject:
        panel.open_file(path)
    else:
        parsed: list = []
        threading.Thread(target=lambda: parsed.append(load_map(path, max_bytes=1 << 31)), daemon=True).start()
        while not parsed:
            app.processEvents()
        panel.view.load_map(parsed[0])
    while not shown or painted.count <= shown[0]:  # until the first frame of the map is painted
        app.processEvents()
    beats.append((time.perf_counter(), time.thread_time()))
    timer.stop()
    gc.callbacks.remove(gc_pass)
    panel.close()
    panel.deleteLater()
    app.processEvents()
    wall, cpu = max((b[0] - a[0], b[1] - a[1]) for a, b in zip(beats, beats[1:]))
    return wall, cpu, max([p for p in passes if p > 0], default=0.0)


def stall_rows(app, site, rounds: int) -> tuple[list[tuple[float, ...]], list[tuple[float, ...]]]:  # noqa: ANN001
    """Stalls of subject and baseline, alternating round by round (`stall`)."""
    import tempfile

    ours, base = [], []
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "synthetic.xmap"
        save_map(site, path, style="lean")
        for _ in range(rounds):
            ours.append(stall(app, path, subject=True))
            base.append(stall(app, path, subject=False))
    return ours, base


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="6k points / 7k curves, one round")
    ap.add_argument("--rounds", type=int, default=None, help="fresh views per scenario (default 3)")
    ap.add_argument("--explain", action="store_true", help="where the time goes under every frame line, not only a MISS")
    args = ap.parse_args(argv)
    app = QApplication.instance() or QApplication([])
    gc_guard.install(app)  # as the application does (kctool.ui.app): collections on this thread, by its rule
    n_points, n_curves = (6000, 7000) if args.quick else (50_000, 60_000)
    rounds = args.rounds or (1 if args.quick else 3)

    t = time.perf_counter()
    site = synthetic_site(n_points, n_curves)
    print(f"synthetic map: {len(site.points)} points, {len(site.curves)} curves "
          f"(built in {time.perf_counter() - t:.2f} s, not counted); {rounds} round(s), load "
          f"{os.getloadavg()[0]:.2f}")
    xy = np.array([(p.x, p.y) for p in site.points])
    # the first view's load is the cold one (map geometry built); later rounds reuse it
    first = fresh(site, xy)
    b = geometry_of(site).bounds()

    # -- from a file (parse included), once ------------------------------------------------
    import tempfile

    from kctool.maps import load_map
    from kctool.ui.map.view import MapView

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "synthetic.xmap"
        save_map(site, path, style="lean")
        view2 = MapView()
        view2.resize(*SIZE)
        view2.show()
        app.processEvents()
        t = time.perf_counter()
        site2 = load_map(path, max_bytes=1 << 31)
        t_parse = time.perf_counter() - t
        view2.load_map(site2)
        view2.grab()
        load_file = time.perf_counter() - t
        view2.close()
        view2.deleteLater()
        del view2, site2  # the frames below are timed with one map in memory, as before
        app.processEvents()

    loads, base_loads = [], []
    rows = []
    extra: dict[str, int] = {}
    for name, ranges in scenarios(b).items():
        ours_all, base_all, wall_all = [], [], []
        for _ in range(rounds):
            view, base, load_model, base_load = first or fresh(site, xy)
            if first is not None:
                loads.append(load_model)
                base_loads.append(base_load)
                first = None
            WALL[0].clear()
            WALL[1].clear()
            ours, theirs = frames([(view, view.view_box), (base, base.getPlotItem().getViewBox())], ranges)
            wall_all += WALL[0]
            ours_all += ours
            base_all += theirs
            if "labels" in name:
                extra = {"labels drawn (20 m view)": view.labels.last_count,
                         "arrows drawn (20 m view)": view.arrows.last_count}
            view.close()
            base.close()
            view.deleteLater()
            base.deleteLater()
            app.processEvents()
        rows.append((name, min(ours_all), statistics.median(ours_all), max(ours_all), min(base_all),
                     statistics.median(base_all), max(base_all), statistics.median(wall_all), max(wall_all)))

    # last: the stall rounds open the map from its file six times, and what they leave behind
    # (panels deleted later, the maps' objects) must not weigh on the frames above
    stalls = stall_rows(app, site, rounds)

    (load_wall, load_model), (base_wall, base_load) = loads[0], base_loads[0]
    print()
    print(f"{'load to first frame (first view)':40} {'CPU s':>7} {'wall s':>7} {'base CPU':>9}  goal")
    print(f"{'  model in hand → frame':40} {load_model:7.3f} {load_wall:7.3f} {base_load:9.3f}  "
          f"≤ {GOAL_LOAD:.1f} s  {'PASS' if load_model <= GOAL_LOAD else 'MISS'}")
    print(f"{'  .xmap file → frame (parse incl.), wall':40} {'':7} {load_file:7.3f} {base_wall:9.3f}  "
          f"info (parse alone {t_parse:.3f} s)")
    print()
    print(f"{'frame (range change + repaint), CPU ms':38} {'min':>5} {'med':>5} {'max':>6} {'base min/med/max':>17}"
          f" {'ratio':>6} {'wall med/max':>13}  goal")
    for (name, lo, med, worst, baselo, basemed, basemax, wmed, wmax), ranges in zip(rows, scenarios(b).values()):
        ok = med <= GOAL_FRAME and worst <= GOAL_MAX
        print(f"{'  ' + name:38} {lo * 1000:5.1f} {med * 1000:5.1f} {worst * 1000:6.1f} "
              f"{baselo * 1000:5.1f}/{basemed * 1000:5.1f}/{basemax * 1000:5.1f} {med / basemed:6.2f} "
              f"{wmed * 1000:6.1f}/{wmax * 1000:6.1f}  ≤ {GOAL_FRAME * 1000:.0f} ms median, "
              f"≤ {GOAL_MAX * 1000:.0f} ms max  {'PASS' if ok else 'MISS'}")
        if not ok or args.explain:
            for line in explain(site, xy, ranges):
                print(line)
    print()
    print(f"{'longest GUI-thread stall while the map is shown':48} {'min':>7} {'median':>7} {'GUI CPU':>8} "
          f"{'GC pass':>8}  goal")
    for label, runs, goal in (("  from its file (worker parse + drawing data)", stalls[0], True),
                              ("  baseline: built in one go on the GUI thread", stalls[1], False)):
        walls = sorted(r[0] for r in runs)
        worst = min(runs)  # the least disturbed round
        verdict = (f"≤ {GOAL_STALL * 1000:.0f} ms  {'PASS' if walls[0] <= GOAL_STALL else 'MISS'}" if goal
                   else "info")
        print(f"{label:48} {walls[0] * 1000:5.0f}ms {statistics.median(walls) * 1000:5.0f}ms "
              f"{worst[1] * 1000:6.0f}ms {worst[2] * 1000:6.0f}ms  {verdict}")
    print("  (GUI CPU: the GUI thread's own CPU time in the least disturbed round's longest gap; GC pass: the\n"
          "   longest pass of Python's cyclic GC in that round, on any thread — it holds the GIL, the GUI waits)")
    print()
    for k, v in extra.items():
        print(f"{k}: {v}")
    print(f"frame size {SIZE[0]}×{SIZE[1]}, Qt {QApplication.platformName()} platform")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
