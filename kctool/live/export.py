"""The visible window of a plot as CSV: UTF-8 with BOM (spreadsheets read the Chinese right),
one row per sample time, wall-clock and relative time, one column per series.

A row holds the series sampled at that moment; the others are left empty there (nothing is
interpolated or repeated, so what is in the file is what arrived). Files are written atomically.
"""

from __future__ import annotations

import csv
import io
import time
from pathlib import Path

import numpy as np

from kctool.fileio import atomic_write_bytes
from kctool.live.series import Series

BOM = "\ufeff"


def wall_text(wall: float) -> str:
    """Local wall-clock time with milliseconds: ``2026-12-17 21:41:20.123``."""
    return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(wall)) + f".{int(wall * 1000) % 1000:03d}"


def column_title(s: Series, lang: str = "en") -> str:
    unit = s.ref.unit()
    return s.ref.label(lang) + (f" [{unit}]" if unit else "") + f" ({s.ref.key})"


def window_csv(series: list[Series], t0: float, t1: float, wall_offset: float, lang: str = "en") -> str:
    """The samples of `series` with t0 <= t <= t1 (monotonic seconds) as CSV text with BOM."""
    windows = [s.ring.window(t0, t1) for s in series]
    times = np.unique(np.concatenate([t for t, _v in windows])) if windows else np.zeros(0)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    w.writerow(["wall_clock", "relative_s", *(column_title(s, lang) for s in series)])
    cols: list[dict[float, float]] = [dict(zip(t.tolist(), v.tolist())) for t, v in windows]
    for t in times.tolist():
        row = [wall_text(t + wall_offset), f"{t - t0:.3f}"]
        for c in cols:
            v = c.get(t)
            row.append("" if v is None else _num(v))
        w.writerow(row)
    return BOM + buf.getvalue()


def _num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() and abs(v) < 2**53 else repr(float(v))


def write_atomic(path: Path | str, data: bytes) -> None:
    """Readers see the old file or the new one, never a part (`kctool.fileio`)."""
    atomic_write_bytes(path, data)


def read_csv(path: Path | str) -> list[list[str]]:
    """Rows of a CSV written by `window_csv` (the BOM taken off)."""
    with open(path, encoding="utf-8-sig", newline="") as f:
        return list(csv.reader(f))
