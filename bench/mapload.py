"""Map loading benchmark: parse time and peak memory of `kctool.maps.load_map`.

    python3 bench/mapload.py            # field sample (if ../shared exists), demo maps,
                                        # a 600-point field-like map, the 50k synthetic map

Times are the best of several runs; "ratio" is load_map against a plain hardened lxml parse
of the same bytes measured in the same run, which carries across machines better than
seconds do. Peak memory is measured in a fresh child process (RSS high-water mark above the
state after imports). Goals from issue 3: 50k map <= 1.5 s and <= 400 MB; 600-point field
map <= 0.15 s.
"""

from __future__ import annotations

import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from kctool.maps.demo_site import synthetic_site  # noqa: E402
from kctool.maps.parser import load_map  # noqa: E402
from kctool.maps.safexml import _parser  # noqa: E402
from kctool.maps.writer import save_map  # noqa: E402
from kctool.resources import resource_path  # noqa: E402

GOALS = {"synthetic-50k": (1.5, 400.0), "field-like-600": (0.15, None)}


def _best(fn, repeat: int) -> float:  # noqa: ANN001
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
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
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        _child(sys.argv[2])
        return 0
    from lxml import etree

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
    print(f"python calibration: 1M-iteration loop {cal * 1000:.0f} ms "
          "(~35-50 ms on a current desktop)")
    head = (f"{'map':<20} {'MB':>6} {'points':>7} {'curves':>7} {'lxml s':>8} "
            f"{'load s':>8} {'ratio':>6} {'peak MB':>8}  goal")
    print(head)
    print("-" * len(head))
    for name, path in files:
        data = path.read_bytes()
        repeat = 3 if len(data) > 10_000_000 else 10
        base = _best(lambda: etree.fromstring(data, _parser()), repeat)
        site = load_map(path, max_bytes=1 << 31)
        t = _best(lambda: load_map(path, max_bytes=1 << 31), repeat)
        peak = _peak_mb(path)
        goal = ""
        if name in GOALS:
            g_t, g_m = GOALS[name]
            ok = t <= g_t and (g_m is None or peak <= g_m)
            goal = f"<= {g_t} s" + (f", <= {g_m:.0f} MB" if g_m else "") + \
                (" ok" if ok else " MISSED")
        print(f"{name:<20} {len(data) / 1e6:6.2f} {len(site.points):7d} {len(site.curves):7d} "
              f"{base:8.3f} {t:8.3f} {t / base:6.1f} {peak:8.1f}  {goal}")
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
