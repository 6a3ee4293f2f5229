"""Map canvas benchmark: load-to-first-frame and frame time while panning and zooming the
synthetic 50k-point / 60k-curve map, offscreen.

    python3 bench/canvas.py [--quick]   # --quick: a 6k-point map, 1 round

Each frame is a programmatic range change followed by a full repaint of the widget into a
pixmap (``QWidget.grab``, which runs pyqtgraph's own paint path). The baseline is a bare
pyqtgraph PlotWidget with the map's points as one ScatterPlotItem (no curves, no labels), timed
the same way: both are built fresh each round, nothing is warmed up (the first zoom-in, where
levels of detail are built, is measured), and their frames alternate one by one. Median and
max are over all frames of all rounds.

Frames are timed in process CPU time (what a quiet machine's wall clock shows; on a shared one a
frame is not charged for waiting for a CPU), the wall times are printed beside them.

Goals (issue 6 and 18 §4): ≤ 1 s load-to-first-frame; every scenario ≤ 16 ms median and
≤ 50 ms max a frame. Each goal line prints PASS or MISS.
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

SIZE = (1280, 800)
GOAL_LOAD, GOAL_FRAME, GOAL_MAX = 1.0, 0.016, 0.050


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


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="6k points / 7k curves, one round")
    ap.add_argument("--rounds", type=int, default=None, help="fresh views per scenario (default 3)")
    args = ap.parse_args(argv)
    app = QApplication.instance() or QApplication([])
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
        rows.append((name, statistics.median(ours_all), max(ours_all), statistics.median(base_all),
                     max(base_all), statistics.median(wall_all), max(wall_all)))

    (load_wall, load_model), (base_wall, base_load) = loads[0], base_loads[0]
    print()
    print(f"{'load to first frame (first view)':40} {'CPU s':>7} {'wall s':>7} {'base CPU':>9}  goal")
    print(f"{'  model in hand → frame':40} {load_model:7.3f} {load_wall:7.3f} {base_load:9.3f}  "
          f"≤ {GOAL_LOAD:.1f} s  {'PASS' if load_model <= GOAL_LOAD else 'MISS'}")
    print(f"{'  .xmap file → frame (parse incl.), wall':40} {'':7} {load_file:7.3f} {base_wall:9.3f}  "
          f"info (parse alone {t_parse:.3f} s)")
    print()
    print(f"{'frame (range change + repaint), CPU ms':38} {'med':>5} {'max':>6} {'base med':>8} {'base max':>8}"
          f" {'ratio':>6} {'wall med/max':>13}  goal")
    for name, med, worst, basemed, basemax, wmed, wmax in rows:
        ok = med <= GOAL_FRAME and worst <= GOAL_MAX
        print(f"{'  ' + name:38} {med * 1000:5.1f} {worst * 1000:6.1f} {basemed * 1000:8.1f} {basemax * 1000:8.1f}"
              f" {med / basemed:6.2f} {wmed * 1000:6.1f}/{wmax * 1000:6.1f}  ≤ {GOAL_FRAME * 1000:.0f} ms median, "
              f"≤ {GOAL_MAX * 1000:.0f} ms max  {'PASS' if ok else 'MISS'}")
    print()
    for k, v in extra.items():
        print(f"{k}: {v}")
    print(f"frame size {SIZE[0]}×{SIZE[1]}, Qt {QApplication.platformName()} platform")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
