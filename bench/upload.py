"""Upload speed of a long QR task over real loopback UDP, against the pacing floor.

    python3 bench/upload.py            # table
    python3 bench/upload.py --json     # the same results as JSON

Case (issue 7 target: wall time ≤ 1.1 × packets × pacing):

  0xF5, 2048 segments → 69 packets, pacing 50 ms, sent with `kctool.tasks.upload_blocking`
  through `BlockingClient` to a controller on 127.0.0.1 in a thread of this process.

The controller is the built-in simulator (`kctool.sim.SimServer`) on a free loopback port; it
checks offsets and totals like a real one (0x83/0x84) and must report the whole task loaded.

The first packet leaves at t = 0 and each next one a pacing slot later, so the floor is
68 × 50 ms + one round trip; the table compares the wall time with the issue's 69 × 50 ms.
Repeats: 3; the table shows each and the ratio of the slowest.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kctool.session.profile import ConnectionProfile  # noqa: E402
from kctool.sim import SimConfig, SimServer  # noqa: E402
from kctool.tasks import Task, UploadState, split_task, upload_blocking  # noqa: E402
from kctool.transport.blocking import BlockingClient  # noqa: E402

SEGMENTS = 2048
PACING_MS = 50
REPEATS = 3


def one_run(task: Task) -> dict:
    with SimServer(SimConfig(ready=True), ports=[0]) as server:
        host, port = server.addresses[0]
        with BlockingClient(ConnectionProfile.single(host, port, pacing_ms=PACING_MS)) as client:
            t0 = time.perf_counter()
            result = upload_blocking(client, 0xF5, task)
            wall = time.perf_counter() - t0
            status = client.request(0xF2).reply
    if result.state is not UploadState.DONE:
        raise SystemExit(f"upload failed: {result.message}")
    return {"controller": "kctool.sim.SimServer", "wall_s": wall, "packets": result.progress.packets_total,
            "answered": status is not None}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    task = Task.new(0xF5, [dict(end_tag_id=(i % 2000) + 1, dx=1200, heading=0, speed=80) for i in range(SEGMENTS)])
    packets = len(split_task(None, task))
    runs = [one_run(task) for _ in range(REPEATS)]
    target = packets * PACING_MS / 1000
    floor = (packets - 1) * PACING_MS / 1000
    walls = [r["wall_s"] for r in runs]
    out = {"segments": SEGMENTS, "packets": packets, "pacing_ms": PACING_MS, "controller": runs[0]["controller"],
           "wall_s": walls, "median_s": statistics.median(walls), "target_s": target, "floor_s": floor,
           "ratio_worst": max(walls) / target, "goal": 1.1}
    if args.json:
        print(json.dumps(out, indent=2))
        return
    print(f"0xF5 upload, {SEGMENTS} segments in {packets} packets, pacing {PACING_MS} ms, loopback UDP")
    print(f"controller: {out['controller']}; python {sys.version.split()[0]}")
    print()
    print(f"{'run':>5} {'wall s':>9} {'69×50 ms':>9} {'ratio':>7}")
    for i, w in enumerate(walls, 1):
        print(f"{i:>5} {w:9.3f} {target:9.3f} {w / target:7.3f}")
    print(f"{'floor':>5} {floor:9.3f} {target:9.3f} {floor / target:7.3f}   (68 pacing gaps, zero round trip)")
    print()
    verdict = "PASS" if out["ratio_worst"] <= 1.1 else "MISS"
    print(f"worst ratio {out['ratio_worst']:.3f} of 69 × 50 ms (goal ≤ 1.10): {verdict}")


if __name__ == "__main__":
    main()
