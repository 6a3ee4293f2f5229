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
the 600-point field-like map ≤ 0.15 s. Each goal line prints PASS or MISS; a MISS line is
followed by where the time goes: a measured breakdown (our XML stream alone, then reading the
attributes the model needs, against the floor) and cProfile's top entries of one load.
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


def _stream(data: bytes) -> None:
    """Our hardened XML stream alone (lxml parse, each top-level element freed once read)."""
    from kctool.maps.safexml import iter_top_level

    for _ in iter_top_level(data, max_bytes=1 << 31):
        pass


def _walk(data: bytes) -> None:
    """The stream plus reading every attribute the model needs (names, values, children's
    coordinates and ids): what lxml charges before any model object exists."""
    from kctool.maps.safexml import iter_top_level

    for _, _, el in iter_top_level(data, max_bytes=1 << 31):
        el.keys()
        el.values()
        for child in el:
            child.get("x"), child.get("y"), child.get("id")
            for grandchild in child:
                grandchild.get("x"), grandchild.get("y")


def _breakdown(data: bytes, path: Path, floor_s: float, load_s: float) -> list[str]:
    """Printed under a MISS line: where the load's time goes, measured and profiled."""
    import cProfile
    import pstats

    from kctool.maps import parser
    from kctool.maps.model import CurveEnd

    stream = min(_best(lambda: _stream(data), 1) for _ in range(2))
    walk = min(_best(lambda: _walk(data), 1) for _ in range(2))

    def end_without_copy(reader, el):  # noqa: ANN001, ANN202 - what skipping the copies would save
        text = el.get("id")
        point_id = reader.point_ids.get(text)
        point_id = reader.curve_end_id(el, text) if point_id is None else point_id
        return parser._new_tuple(CurveEnd, (point_id, None, None))  # noqa: SLF001

    real = parser._Reader.curve_end  # noqa: SLF001
    parser._Reader.curve_end = end_without_copy  # noqa: SLF001
    try:
        no_copy = min(_best(lambda: load_map(path, max_bytes=1 << 31), 1) for _ in range(2))
    finally:
        parser._Reader.curve_end = real  # noqa: SLF001
    out = ["  where it goes (process CPU s, min of 2):",
           f"    lxml floor (iterparse, every element's attributes)       {floor_s:6.3f}",
           f"    our XML stream alone (parse + free each element)         {stream:6.3f}",
           f"    + reading the attributes the model needs                 {walk:6.3f}  ({walk / floor_s:.2f}x floor)",
           f"    load_map: + typed values, ~110k model objects, lists     {load_s:6.3f}  "
           f"(+{load_s - walk:.3f} s Python over the reading)",
           f"    load_map not reading curve ends' embedded copies (no stale check possible) {no_copy:6.3f}",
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
    out.append(f"  why: reading what the model needs through lxml is already {walk / floor_s:.2f}x the floor "
               "(each attribute read makes a str, each child a proxy); the embedded copies' coordinate "
               "texts are parsed once per distinct text (a dict hit), so resolving ends by id saves only "
               f"their reading, {load_s - no_copy:+.3f} s, and loses the stale-copy check; the rest is "
               "one typed conversion and one frozen model object per element (110k), each a Python "
               "step, generated per attribute layout and built without the dataclass __init__")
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
        if goal.endswith("MISS"):
            print("\n".join(_breakdown(data, path, base, t)))
    for p in tmp.iterdir():
        p.unlink()
    tmp.rmdir()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
