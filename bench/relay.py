"""Forwarding latency `kctool relay` adds, over loopback only.

    python3 bench/relay.py            # 400 exchanges each way, in blocks of 20
    python3 bench/relay.py --n 100 --json

A raw UDP echo peer (its own process) answers every datagram. The client (this process) sends a
0x17 request and waits for the answer, alternately straight to the echo (baseline) and through
`kctool relay --quiet` (its own process, decoding and judging every datagram as it does in the
field), in small interleaved blocks so both see the same machine load. Added latency = median
RTT through the relay − median RTT direct, in the same run. Goal (issue 17): ≤ 1 ms.
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kctool import protocol as p  # noqa: E402

GOAL_MS = 1.0
BLOCK = 20

ECHO = """
import socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", int(sys.argv[1])))
print("ready", flush=True)
while True:
    d, a = s.recvfrom(65535)
    s.sendto(d, a)
"""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def exchange(sock: socket.socket, to: tuple[str, int], data: bytes) -> float:
    t = time.perf_counter()
    sock.sendto(data, to)
    while True:
        got, _ = sock.recvfrom(65535)
        if got[0x12:0x14] == data[0x12:0x14]:
            return time.perf_counter() - t


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=400, help="exchanges per path (default 400)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    eport, rport = free_port(), free_port()
    echo = subprocess.Popen([sys.executable, "-c", ECHO, str(eport)], stdout=subprocess.PIPE, text=True)
    relay = subprocess.Popen([sys.executable, "-m", "kctool", "relay", "--quiet", "--listen", f"127.0.0.1:{rport}",
                              "--to", f"127.0.0.1:{eport}"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True, cwd=ROOT)
    try:
        echo.stdout.readline()
        relay.stderr.readline()  # "relaying …"
        sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        sock.bind(("127.0.0.1", 0))
        sock.settimeout(2.0)
        direct, via = [], []
        seq = 0
        for _ in range(3):  # warm up both paths (the relay opens its channel on the first datagram)
            for to in (("127.0.0.1", eport), ("127.0.0.1", rport)):
                seq += 1
                exchange(sock, to, p.encode_request(0x17, sequence=seq))
        while len(direct) < args.n:
            for to, out in ((("127.0.0.1", eport), direct), (("127.0.0.1", rport), via)):
                for _ in range(BLOCK):
                    seq = seq % 0xFFFF + 1
                    out.append(exchange(sock, to, p.encode_request(0x17, sequence=seq)))
        sock.close()
    finally:
        for proc in (relay, echo):
            proc.terminate()
            proc.wait(5)
    d_ms, v_ms = [x * 1000 for x in direct], [x * 1000 for x in via]
    added = statistics.median(v_ms) - statistics.median(d_ms)
    ok = added <= GOAL_MS
    result = {"n": len(d_ms), "direct_min_ms": min(d_ms), "direct_median_ms": statistics.median(d_ms),
              "relay_min_ms": min(v_ms), "relay_median_ms": statistics.median(v_ms), "added_median_ms": added,
              "goal_ms": GOAL_MS, "pass": ok}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"direct  {len(d_ms)} exchanges: min {min(d_ms):.3f} ms  median {statistics.median(d_ms):.3f} ms")
        print(f"relay   {len(v_ms)} exchanges: min {min(v_ms):.3f} ms  median {statistics.median(v_ms):.3f} ms")
        print(f"{'PASS' if ok else 'MISS'}  added median forwarding latency {added:.3f} ms ≤ {GOAL_MS:.1f} ms")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
