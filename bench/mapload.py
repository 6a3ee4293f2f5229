"""Map loading benchmark: parse time and peak memory of `kctool.maps.load_map`.

    python3 bench/mapload.py [--quick]   # field sample (if ../shared exists), demo maps,
                                         # a 600-point field-like map, the 50k synthetic map

The floor is what any loader must pay: lxml's iterparse over the same bytes, with the same
hardened parser options, reading every attribute of every element (``el.items()``) and freeing
each top-level element once read. Floor and `load_map` alternate, round after round, in the same
process, timed in process CPU time; the table shows the minimum (and median) of each and the
ratio of the minima (and of the medians). Peak memory is measured in a fresh child process (RSS
high-water mark above the state after imports). `reader` says which of load_map's readers read
the map: "fast" (kctool/maps/fastparse.py, no tree) or "tree" (the fallback).

Goals (issue 18 §2): the 50k map ≤ 1.5x the floor (ratio of the minima), ≤ 1.5 s on a quiet
machine, ≤ 400 MB; the 600-point field-like map ≤ 0.15 s. Each goal line prints PASS or MISS; a
MISS line is followed by where the time goes: a measured breakdown (libxml2 alone, lxml's
per-element callbacks, the byte scan, the fast reader, the tree reader, against the floor) and
cProfile's top entries of one load.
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
from kctool.maps.safexml import _HARDENED  # noqa: E402  (the floor parses with the loader's options)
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


def _sax_alone(data: bytes) -> None:
    """libxml2's parse with the loader's options and nothing called back (no tree either)."""
    from kctool.maps.safexml import target_parser

    class Nothing:
        def close(self) -> None:
            return None

    etree_fromstring(data, target_parser(Nothing()))


def _sax_start(data: bytes) -> None:
    """+ what the fast reader cannot avoid: a Python ``start`` per element, lxml building each
    element's tag and attribute dict (a str per name and per value)."""
    from kctool.maps.safexml import target_parser

    class Starts:
        def start(self, tag, attrib) -> None:  # noqa: ANN001
            return None

        def close(self) -> None:
            return None

    etree_fromstring(data, target_parser(Starts()))


def _scan(data: bytes) -> None:
    """The byte scan (depth of each start tag, line of each top-level element)."""
    from kctool.maps.markup import structure

    structure(data)


def etree_fromstring(data: bytes, parser) -> None:  # noqa: ANN001
    from lxml import etree

    etree.fromstring(data, parser)


def _reader_of(data: bytes) -> str:
    """Which of load_map's readers reads this map: "fast", or "tree" (and why)."""
    from kctool.maps.fastparse import Fallback, fast_parse

    try:
        fast_parse(data)
    except Fallback as exc:
        return f"tree ({exc})"
    return "fast"


def _breakdown(data: bytes, path: Path, floor_s: float, load_s: float) -> list[str]:
    """Printed under a MISS line: where the load's time goes, measured and profiled."""
    import cProfile
    import pstats

    from kctool.maps.parser import parse_map_tree

    def best(fn) -> float:  # noqa: ANN001
        return min(_best(fn, 1) for _ in range(3))

    sax, start, scan = best(lambda: _sax_alone(data)), best(lambda: _sax_start(data)), best(lambda: _scan(data))
    tree = best(lambda: parse_map_tree(data, max_bytes=1 << 31))
    python = load_s - start - scan
    out = ["  where it goes (process CPU s, min of 3):",
           f"    lxml floor (iterparse, every element's attributes)            {floor_s:6.3f}",
           f"    libxml2 alone (same options, no tree, nothing called back)     {sax:6.3f}",
           f"    + a Python start() per element, lxml's attribute dicts         {start:6.3f}  ({start / floor_s:.2f}x floor)",
           f"    + the byte scan (depths, top-level lines; numpy)               {scan:6.3f}",
           f"    load_map (fast reader): + typed values, ~110k model objects    {load_s:6.3f}  "
           f"(+{python:.3f} s of Python)",
           f"    the tree reader, for comparison (parse_map_tree)               {tree:6.3f}",
           f"  read by: {_reader_of(data)}",
           "  cProfile, one load, own time:"]
    prof = cProfile.Profile()
    prof.enable()
    load_map(path, max_bytes=1 << 31)
    prof.disable()
    rows = sorted(pstats.Stats(prof).stats.items(), key=lambda kv: kv[1][2], reverse=True)  # type: ignore[attr-defined]
    total = sum(v[2] for _, v in rows) or 1e-12
    for (file, line, name), (_cc, nc, tt, _ct, _callers) in rows[:7]:
        where = name if file == "~" else f"{Path(file).name}:{line} {name}"
        out.append(f"    {tt / total:5.1%}  {nc:7d} calls  {where}")
    out.append(f"  why: lxml's part alone ({start:.3f} s) is {start / floor_s:.2f}x of the floor's whole; what "
               f"is left, {python:.3f} s, is one Python step per element (a start() call: its depth, its "
               "tag, the attributes the model needs) and one typed conversion and one frozen model object "
               "per point or curve, generated per attribute layout and built without the dataclass __init__")
    return out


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
            f"{'load s min (med)':>17} {'ratio min (med)':>15} {'peak MB':>8} {'reader':>6}  goal")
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
              f"{t / base:6.2f} ({statistics.median(load_t) / statistics.median(base_t):5.2f}) {peak:8.1f} "
              f"{_reader_of(data).split()[0]:>6}  {goal}")
        if goal.endswith("MISS"):
            print("\n".join(_breakdown(data, path, base, t)))
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
