"""Map canvas benchmark: load-to-first-frame and frame time while panning and zooming the
synthetic 50k-point / 60k-curve map, offscreen.

    python3 bench/canvas.py            # add --quick for a 6k-point map

Each frame is a programmatic range change followed by a full repaint of the widget into a
pixmap (``QWidget.grab``, which runs pyqtgraph's own paint path). "ratio" divides by the same
measurement on a baseline made in the same run: a bare pyqtgraph PlotWidget with the map's
points as one ScatterPlotItem (no curves, no labels), which carries across machines better
than milliseconds do. Goals from issue 6: ≤ 1 s load-to-first-frame, ≤ 16 ms a frame.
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
GOAL_LOAD, GOAL_FRAME = 1.0, 0.016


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


def frames(widget, vb, ranges) -> list[float]:  # noqa: ANN001
    out = []
    for xr, yr in ranges:
        t = time.perf_counter()
        vb.setRange(xRange=xr, yRange=yr, padding=0)
        widget.grab()
        out.append(time.perf_counter() - t)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="6k points / 7k curves instead of 50k / 60k")
    args = ap.parse_args(argv)
    app = QApplication.instance() or QApplication([])
    n_points, n_curves = (6000, 7000) if args.quick else (50_000, 60_000)

    t = time.perf_counter()
    site = synthetic_site(n_points, n_curves)
    t_model = time.perf_counter() - t
    print(f"synthetic map: {len(site.points)} points, {len(site.curves)} curves "
          f"(built in {t_model:.2f} s, not counted)")

    from kctool.ui.map.view import MapView

    # -- baseline: one scatter of the same points -------------------------------------------
    xy = np.array([(p.x, p.y) for p in site.points])
    t = time.perf_counter()
    base = pg.PlotWidget()
    base.resize(*SIZE)
    base.setAspectLocked(True)
    base.addItem(pg.ScatterPlotItem(xy[:, 0], xy[:, 1], size=7, pen=None, brush="#7cc4f8"))
    base.show()
    base.grab()
    base_load = time.perf_counter() - t

    # -- the canvas, from a model in hand ---------------------------------------------------
    view = MapView()
    view.resize(*SIZE)
    view.show()
    app.processEvents()
    t = time.perf_counter()
    view.load_map(site)  # includes geometry_of (curve shapes, lengths) for the whole map
    view.grab()
    load_model = time.perf_counter() - t

    # -- and from a file (parse included) ---------------------------------------------------
    import tempfile

    from kctool.maps import load_map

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

    b = geometry_of(site).bounds()
    rows = []
    vb = view.view_box
    bvb = base.getPlotItem().getViewBox()
    for name, ranges in scenarios(b).items():
        frames(view, vb, ranges[:3])  # warm the level-of-detail caches once
        frames(base, bvb, ranges[:3])
        ours = frames(view, vb, ranges)
        theirs = frames(base, bvb, ranges)
        rows.append((name, statistics.median(ours), max(ours), statistics.median(theirs)))
    extra = {"labels drawn (20 m view)": view.labels.last_count,
             "arrows drawn (20 m view)": view.arrows.last_count}

    print()
    print(f"{'load to first frame':34} {'seconds':>9} {'baseline':>9} {'ratio':>7}  goal")
    print(f"{'  model in hand → frame':34} {load_model:9.3f} {base_load:9.3f} "
          f"{load_model / base_load:7.2f}  ≤ {GOAL_LOAD:.1f} s  {'ok' if load_model <= GOAL_LOAD else 'MISSED'}")
    print(f"{'  .xmap file → frame (parse incl.)':34} {load_file:9.3f} {base_load:9.3f} "
          f"{load_file / base_load:7.2f}  (parse alone {t_parse:.3f} s)")
    print()
    print(f"{'frame (range change + repaint)':34} {'median ms':>9} {'max ms':>7} {'base ms':>8} {'ratio':>6}  goal")
    for name, med, worst, basemed in rows:
        ok = "ok" if med <= GOAL_FRAME else "MISSED"
        print(f"{'  ' + name:34} {med * 1000:9.1f} {worst * 1000:7.1f} {basemed * 1000:8.1f} "
              f"{med / basemed:6.2f}  ≤ {GOAL_FRAME * 1000:.0f} ms  {ok}")
    print()
    for k, v in extra.items():
        print(f"{k}: {v}")
    print(f"frame size {SIZE[0]}×{SIZE[1]}, Qt {QApplication.platformName()} platform")
    view.close()
    base.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
