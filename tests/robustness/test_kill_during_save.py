"""A save killed at any point leaves the old file or the new one, never a part; the temp files
such kills leave are cleaned at the next start.

A subprocess saves a preset, a task file, an order file, a CSV export and a map in a loop
(each save a little different from the last); it is SIGKILLed at a random moment, again and
again. After every kill each file that exists loads with its reader. At the end, opening the
preset store (what the workbench does at start) removes the leftovers of its folder, and the
next save of a file removes that file's own.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from kctool.fileio import TEMP_SUFFIX, is_leftover
from kctool.maps import load_map
from kctool.presets.store import PresetStore, read_preset
from kctool.tasks.csvfile import read_segments_csv
from kctool.tasks.jsonfile import load_order, load_task

pytestmark = pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs SIGKILL (POSIX)")

KILLS = 25

SAVER = r'''
import sys
from pathlib import Path
from kctool import protocol as p
from kctool.maps.demo_site import demo_warehouse
from kctool.maps import save_map
from kctool.presets.store import PresetStore
from kctool.tasks import Task, save_task, write_segments_csv
from kctool.tasks.jsonfile import save_order
from kctool.tasks.orders import OrderKey

root = Path(sys.argv[1])
store = PresetStore(root / "presets")
site = demo_warehouse()
print("go", flush=True)
i = 0
while True:
    i += 1
    segs = [{"end_tag_id": k + 1, "dx": 100 * (k % 7), "speed": 50} for k in range(1 + i % 40)]
    task = Task.new(0xF5, segs)
    store.create("", "nav", p.REGISTRY.get(0x16), {"operation": 0, "point_id": f"P{i % 1000}"}, overwrite=True)
    save_task(task, root / "task.json")
    write_segments_csv(0xF5, segs, root / "task.csv")
    save_order(OrderKey(order_id=1 + i % 9, task_key=1, points=[{"sequence": 0, "point_id": 1}], paths=[]),
               root / "order.json")
    save_map(site, root / "site.xmap")
'''


def _loads_everything(root: Path) -> None:
    checks = {
        root / "presets" / "nav.json": read_preset,
        root / "task.json": load_task,
        root / "task.csv": lambda p: read_segments_csv(0xF5, p),
        root / "order.json": load_order,
        root / "site.xmap": load_map,
    }
    for path, read in checks.items():
        if path.exists():
            assert path.stat().st_size > 0, f"{path.name} is empty after a kill"
            read(path)  # raises on a partial file


def test_kills_during_saves_leave_whole_files(tmp_path):
    rng = random.Random(20261217)
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    for _ in range(KILLS):
        proc = subprocess.Popen([sys.executable, "-c", SAVER, str(tmp_path)], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, env=env)
        try:
            assert proc.stdout is not None
            line = proc.stdout.readline()
            assert line.strip() == b"go", (line, proc.stderr.read() if proc.poll() is not None else b"")
            time.sleep(rng.uniform(0.0, 0.25))
            proc.send_signal(signal.SIGKILL)
            proc.wait(timeout=30)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=30)
            for stream in (proc.stdout, proc.stderr):
                if stream is not None:
                    stream.close()
        assert proc.returncode == -signal.SIGKILL, proc.returncode  # it was still saving when killed
        _loads_everything(tmp_path)

    # the next start, a while later: every leftover is old enough to be an interrupted save
    leftovers = [p for p in tmp_path.rglob("*" + TEMP_SUFFIX) if is_leftover(p)]
    past = time.time() - 3600
    for p in leftovers:
        os.utime(p, (past, past))
    store = PresetStore(tmp_path / "presets")
    assert not list((tmp_path / "presets").rglob("*" + TEMP_SUFFIX))
    assert set(store.leftovers_removed) == {p for p in leftovers if p.parent == tmp_path / "presets"}
    # a file's own leftovers go at its next save
    from kctool.tasks import Task, save_task

    save_task(Task.new(0xF5, [{"end_tag_id": 1}]), tmp_path / "task.json")
    assert not list(tmp_path.glob(".task.json.*" + TEMP_SUFFIX))
    _loads_everything(tmp_path)
