"""Round trips through session + simulator over loopback UDP, against a raw UDP echo.

    python3 bench/roundtrip.py                 # full run (about 75 s)
    python3 bench/roundtrip.py --duration 10   # shorter polling phase
    python3 bench/roundtrip.py --json

Cases (issue 4):

1. Median RTT of a 0x17 exchange through `BlockingClient` (session core) to `kctool sim`
   (simulator core: decode, handle, encode), minus the median RTT of a raw `socket` client
   against a raw echo, measured in the same run. Both peers run in their own processes, as a
   controller does: in one process the client and the simulator would take turns on the GIL.
   Goal: ≤ 0.2 ms added.
2. Polling 0x17 + 0x15 + 0xAF for --duration seconds (default 60) at 20 Hz. The controller
   handles one request every 50 ms at most (spec §2; the session enforces it), so the three
   commands take turns in the 50 ms slots; a deadline is missed when a reply has not arrived
   before its slot ends (50 ms after it was sent). Goal: 0 missed, at 20 requests/s.
3. A 2048-segment 0xF5 task uploaded at 50 ms pacing: see bench/upload.py (run here too).
"""

from __future__ import annotations

import argparse
import json
import contextlib
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kctool import protocol as p  # noqa: E402
from kctool.session.profile import ConnectionProfile  # noqa: E402
from kctool.transport.blocking import BlockingClient  # noqa: E402

sys.path.insert(0, str(ROOT / "bench"))
import upload  # noqa: E402

N_RTT = 200


ECHO = """
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", int(sys.argv[1])))
print("ready", flush=True)
while True:
    d, a = s.recvfrom(2048)
    s.sendto(d, a)
"""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def peer(kind: str):
    """A raw echo or `kctool sim --ready` in its own process; yields its (host, port)."""
    port = free_port()
    if kind == "echo":
        cmd = [sys.executable, "-c", ECHO, str(port)]
    else:
        cmd = [sys.executable, "-m", "kctool", "sim", "--port", str(port), "--ready", "--no-prompt"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = proc.stdout.readline()  # the peer says it is listening
        if not line:
            raise SystemExit(f"{kind} did not start")
        yield ("127.0.0.1", port)
    finally:
        proc.terminate()
        proc.wait(5)


def raw_rtts(n: int) -> list[float]:
    msg = p.encode_request(0x17, sequence=1)
    out = []
    with peer("echo") as addr, socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as c:
        c.settimeout(1.0)
        for _ in range(n):  # the same 51 ms rhythm as the session: idle peers wake up slower
            t_next = time.perf_counter() + 0.051
            t0 = time.perf_counter()
            c.sendto(msg, addr)
            c.recvfrom(2048)
            out.append(time.perf_counter() - t0)
            _wait_until(t_next)
    return out


def _wait_until(t: float) -> None:
    while time.perf_counter() < t:
        time.sleep(0.0005)


def session_rtts(n: int) -> list[float]:
    out = []
    with peer("sim") as (host, port):
        # pacing at the spec's minimum; the measurement is the exchange, not the pacing wait
        with BlockingClient(ConnectionProfile.single(host, port, pacing_ms=50)) as client:
            for _ in range(n):
                t_next = time.perf_counter() + 0.051
                t0 = time.perf_counter()
                ex = client.request(0x17)
                out.append(time.perf_counter() - t0)
                if ex.reply is None:
                    raise SystemExit("the simulator did not answer")
                _wait_until(t_next)
    return out


def polling(duration: float) -> dict:
    """Poll as fast as the controller allows (one request per 50 ms pacing slot, the three
    commands in turn) and count the replies that missed their slot (or never came)."""
    cmds = [0x17, 0x15, 0xAF]
    slot = 0.05
    missed = answered = sent = 0
    worst = 0.0
    with peer("sim") as (host, port):
        with BlockingClient(ConnectionProfile.single(host, port, pacing_ms=50, read_retries=0)) as client:
            t0 = time.monotonic()
            while time.monotonic() - t0 < duration:
                ex = client.request(cmds[sent % 3], timeout_ms=1000)
                sent += 1
                if ex.reply is not None and ex.rtt <= slot:
                    answered += 1
                    worst = max(worst, ex.rtt)
                else:
                    missed += 1
            elapsed = time.monotonic() - t0
    return {"duration_s": duration, "requests": sent, "answered_in_slot": answered, "missed": missed,
            "worst_rtt_ms": worst * 1000, "rate_hz": sent / elapsed}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0, help="polling phase, seconds (default 60)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    raw = raw_rtts(N_RTT)
    ours = session_rtts(N_RTT)
    med_raw, med_ours = statistics.median(raw), statistics.median(ours)
    added_ms = (med_ours - med_raw) * 1000
    poll = polling(args.duration)
    task = upload.Task.new(0xF5, [dict(end_tag_id=(i % 2000) + 1, dx=1200, heading=0, speed=80)
                                  for i in range(upload.SEGMENTS)])
    up = upload.one_run(task)
    target = up["packets"] * upload.PACING_MS / 1000
    result = {
        "rtt": {"raw_median_ms": med_raw * 1000, "session_sim_median_ms": med_ours * 1000,
                "added_ms": added_ms, "ratio": med_ours / med_raw, "goal_added_ms": 0.2},
        "polling": poll,
        "upload": {"wall_s": up["wall_s"], "target_s": target, "ratio": up["wall_s"] / target, "goal": 1.1},
    }
    if args.json:
        print(json.dumps(result, indent=2))
        return
    r = result["rtt"]
    print(f"{'case':<44} {'value':>12} {'baseline':>12} {'ratio':>7}  goal")
    print(f"{'0x17 RTT median, session + simulator':<44} {r['session_sim_median_ms']:10.3f}ms "
          f"{r['raw_median_ms']:10.3f}ms {r['ratio']:7.2f}  added {added_ms:.3f} ms "
          f"{'≤ 0.2 ms ok' if added_ms <= 0.2 else '> 0.2 ms MISSED'}")
    print(f"{'20 Hz polling 0x17/0x15/0xAF, missed slots':<44} {poll['missed']:>12} {poll['requests']:>10} req "
          f"{'':>7}  {'0 ok' if poll['missed'] == 0 else 'MISSED'} ({poll['rate_hz']:.1f} req/s, worst rtt "
          f"{poll['worst_rtt_ms']:.2f} ms, {poll['duration_s']:.0f} s)")
    u = result["upload"]
    print(f"{'2048-segment 0xF5 upload at 50 ms pacing':<44} {u['wall_s']:11.3f}s {u['target_s']:11.3f}s "
          f"{u['ratio']:7.3f}  {'≤ 1.1 ok' if u['ratio'] <= 1.1 else 'MISSED'}")


if __name__ == "__main__":
    main()
