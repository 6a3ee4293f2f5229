"""Map loading benchmark: parse time and peak memory of `kctool.maps.load_map`.

    python3 bench/mapload.py [--quick]   # field sample (if ../shared exists), demo maps,
                                         # a 600-point field-like map, the 50k synthetic map

The floor is what any loader must pay: lxml's iterparse over the same bytes, with the same
hardened parser options, reading every attribute of every element (``el.items()``) and freeing
each top-level element once read. Floor and `load_map` alternate, round after round, in the same
process, timed in process CPU time; the table shows the minimum (and median) of each and the
ratio of the minima. Peak
memory is measured in a fresh child process (RSS high-water mark above the state after imports).

Goals (issue 18 §2): the 50k map ≤ 1.5x the floor, ≤ 1.5 s on a quiet machine, ≤ 400 MB;
the 600-point field-like map ≤ 0.15 s. Each goal line prints PASS or MISS.
"""

from __future__ import annotations

import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from kctool.maps.demo_site import synthetic_site  # noqa: E402
from kctool.maps.parser import load_map  # noqa: E402
from kctool.maps.safexml import _HARDENED  # noqa: E402
from kctool.maps.writer import save_map  # noqa: E402
from kctool.resources import resource_path  # noqa: E402

QUICK = "--quick" in sys.argv
#: name → (seconds, MB, ratio to the floor); None: no goal
GOALS = {"synthetic-50k": (1.5, 400.0, 1.5), "field-like-600": (0.15, None, None)}


def floor(data: bytes) -> int:
    """iterparse with the loader's options, every attribute of every element read."""
    import io

    from lxml import etree

    n = 0
    root = None
    for _, el in etree.iterparse(io.BytesIO(data), events=("end",), **_HARDENED):
        n += len(el.items())
        parent = el.getparent()
        if parent is not None and parent.getparent() is None:
            root = parent
            el.clear()
            while el.getprevious() is not None:
                del root[0]
    return n


def _best(fn, repeat: int) -> float:  # noqa: ANN001
    """Best of `repeat` runs in process CPU time (a run is not charged for waiting for a CPU)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.process_time()
        fn()
        best = min(best, time.process_time() - start)
    return best


def _high_water_kb() -> int:
    # ru_maxrss survives exec on Linux (a child of a big parent starts "big"); VmHWM does not.
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def _child(path: str) -> None:
    before = _high_water_kb()
    site = load_map(path, max_bytes=1 << 31)
    after = _high_water_kb()
    print(json.dumps({"peak_mb": (after - before) / 1024, "points": len(site.points)}))


def _peak_mb(path: Path) -> float:
    out = subprocess.run([sys.executable, __file__, "--child", str(path)], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)["peak_mb"]


def _calibrate() -> float:
    def loop() -> None:
        total = 0
        for i in range(1_000_000):
            total += i

    return _best(loop, 3)


def main() -> int:
    if len(sys.argv) == 3 and sys.argv[1] == "--child":  # noqa: PLR2004
        _child(sys.argv[2])
        return 0

    tmp = Path(tempfile.mkdtemp(prefix="kctool-bench-"))
    files: list[tuple[str, Path]] = []
    field = REPO.parent / "shared" / "maps" / "field-sample-small.xmap"
    if field.is_file():
        files.append(("field-sample-small", field))
    files.append(("demo-warehouse", resource_path("maps", "demo-warehouse.xmap")))
    files.append(("demo-qr", resource_path("maps", "demo-qr.xmap")))
    print("generating maps …", file=sys.stderr)
    f600 = tmp / "field-like-600.xmap"
    save_map(synthetic_site(600, 1200), f600, style="full")
    files.append(("field-like-600", f600))
    big = tmp / "synthetic-50k.xmap"
    save_map(synthetic_site(50_000, 60_000), big, style="lean")
    files.append(("synthetic-50k", big))

    cal = _calibrate()
    print(f"python calibration: 1M-iteration loop {cal * 1000:.0f} ms (~35-50 ms on a current desktop); "
          f"load {os.getloadavg()[0]:.2f}, {'--quick' if QUICK else 'full'} run")
    head = (f"{'map':<20} {'MB':>6} {'points':>7} {'curves':>7} {'floor s min (med)':>18} "
            f"{'load s min (med)':>17} {'ratio':>6} {'peak MB':>8}  goal")
    print(head)
    print("-" * len(head))
    verdicts = []
    for name, path in files:
        data = path.read_bytes()
        rounds = (2 if QUICK else 4) if len(data) > 10_000_000 else (5 if QUICK else 15)
        site = load_map(path, max_bytes=1 << 31)
        base_t, load_t = [], []
        for _ in range(rounds):  # interleaved: a busy moment hits both alike
            base_t.append(_best(lambda: floor(data), 1))
            load_t.append(_best(lambda: load_map(path, max_bytes=1 << 31), 1))
        base, t = min(base_t), min(load_t)
        peak = _peak_mb(path)
        goal = ""
        if name in GOALS:
            g_t, g_m, g_r = GOALS[name]
            ok = t <= g_t and (g_m is None or peak <= g_m) and (g_r is None or t / base <= g_r)
            goal = (f"≤ {g_t} s" + (f", ≤ {g_m:.0f} MB" if g_m else "") + (f", ≤ {g_r}x floor" if g_r else "")
                    + f"  {'PASS' if ok else 'MISS'}")
            verdicts.append(ok)
        print(f"{name:<20} {len(data) / 1e6:6.2f} {len(site.points):7d} {len(site.curves):7d} "
              f"{base:8.3f} ({statistics.median(base_t):6.3f}) {t:8.3f} ({statistics.median(load_t):6.3f}) "
              f"{t / base:6.2f} {peak:8.1f}  {goal}")
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
