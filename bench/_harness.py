"""Shared measuring for the benches: subject and baseline interleaved in small blocks, min and
median of several rounds, a goal per line and PASS/MISS.

On a shared machine the load swings by 2x within seconds. Timing the baseline for a second and
then the subject for a second compares two different machines; alternating blocks of a few
milliseconds each, many times, gives both the same conditions, and the minimum over blocks is
the figure least disturbed by other processes (the median is printed beside it). Blocks are
timed in process CPU time (`clock`), so time spent waiting for a CPU is not counted.

    python3 bench/<name>.py --quick    # fewer rounds, for development
"""

from __future__ import annotations

import gc
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

QUICK = "--quick" in sys.argv or os.environ.get("KCTOOL_BENCH_QUICK") == "1"


@dataclass
class Pair:
    """Per-operation seconds of each block, subject and baseline."""

    subject: list[float]
    baseline: list[float]

    @property
    def ratio_min(self) -> float:
        return min(self.subject) / min(self.baseline)

    @property
    def ratio_median(self) -> float:
        return statistics.median(self.subject) / statistics.median(self.baseline)


#: CPU time of this process: a block the scheduler pre-empts (2 CPUs shared by many) is not
#: charged for the time it waited, only for the work it did; wall time would be.
clock = time.process_time


def _block(fn: Callable[[], object], n: int) -> float:
    t = clock()
    for _ in range(n):
        fn()
    return (clock() - t) / n


def _calibrate(fn: Callable[[], object], block_s: float) -> int:
    n = 1
    while True:
        t = _block(fn, n) * n
        if t >= block_s / 4 or n >= 1 << 20:
            return max(1, int(n * block_s / max(t, 1e-9)))
        n *= 4


def interleaved(subject: Callable[[], object], baseline: Callable[[], object], *, rounds: int | None = None,
                block_s: float = 0.005) -> Pair:
    """Alternate blocks (~`block_s` each) of `subject` and `baseline`, `rounds` times each,
    gc paused; the first round of each is a warm-up and not kept."""
    rounds = rounds or (12 if QUICK else 40)
    ns, nb = _calibrate(subject, block_s), _calibrate(baseline, block_s)
    s, b = [], []
    was = gc.isenabled()
    gc.disable()
    try:
        for i in range(rounds + 1):
            ts, tb = _block(subject, ns), _block(baseline, nb)
            if i:
                s.append(ts)
                b.append(tb)
    finally:
        if was:
            gc.enable()
    return Pair(s, b)


def verdict(ok: bool | None) -> str:
    return "info" if ok is None else ("PASS" if ok else "MISS")


def header(title: str) -> None:
    print(title)
    print(f"(min and median over interleaved blocks; {'--quick' if QUICK else 'full'} run, Python "
          f"{sys.version.split()[0]}, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f})")


def profile_top(fn: Callable[[], object], calls: int, top: int = 6, *, indent: str = "    ") -> list[str]:
    """Where `fn`'s time goes: cProfile's top entries by own time over `calls` calls, per call
    (profiling inflates each Python call alike; read the shares, not the absolute figures)."""
    import cProfile
    import pstats

    prof = cProfile.Profile()
    prof.enable()
    for _ in range(calls):
        fn()
    prof.disable()
    stats = pstats.Stats(prof).stats  # type: ignore[attr-defined]
    rows = sorted(stats.items(), key=lambda kv: kv[1][2], reverse=True)
    total = sum(v[2] for _, v in rows) or 1e-12
    out = []
    for (file, line, name), (_cc, nc, tt, _ct, _callers) in rows[:top]:
        where = name if file == "~" else f"{Path(file).name}:{line} {name}"
        out.append(f"{indent}{tt / total:5.1%} own time  {nc / calls:5.1f} call(s)/op  {where}")
    return out
