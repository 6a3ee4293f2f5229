"""100k fuzzed datagrams over UDP at `kctool sim`, then a valid 0x17 still gets a correct reply
and the simulator's memory did not grow (issue 14 §1).

The datagrams cover every command code (and unknown ones), valid headers with mutated bodies
(non-finite floats, codes outside their tables, random bytes), wrong auth codes, versions,
lengths, and plain garbage. They go out in bursts, each followed by reading the replies, so
the socket buffers never drop what the simulator should see. RSS is read from /proc (Linux).
KCTOOL_FUZZ_SCALE scales the count (nightly: KCTOOL_FUZZ_SCALE=10 → 1M datagrams).
"""

from __future__ import annotations

import math
import os
import random
import re
import signal
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

from kctool import protocol as p

REPO = Path(__file__).resolve().parents[2]
SCALE = float(os.environ.get("KCTOOL_FUZZ_SCALE", "1"))
COUNT = int(100_000 * SCALE)
BURST = 50
RSS_LIMIT_KB = 10 * 1024

pytestmark = pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="RSS is read from /proc (Linux)")

_F32 = [struct.pack("<f", v) for v in (math.inf, -math.inf, math.nan, 3.4e38)]
_F64 = [struct.pack("<d", v) for v in (math.inf, -math.inf, math.nan, 1e300, -1e308)]


def _seeds() -> list[bytes]:
    out = [p.encode_request(cmd, {}, sequence=1) for cmd in p.REGISTRY]
    out += [
        p.encode_request(0x16, {"operation": 0, "point_id": "5"}),
        p.encode_request(0x11, {"mode": 0}),
        p.encode_request(0x14, {"x": 5.0, "y": 0.0, "angle": 0.0}),
        p.encode_request(0xF5, {"total_segments": 2, "segments": [{"end_tag_id": 1}, {"end_tag_id": 2}]}),
        p.encode_request(0xB1, {"uuid": "b", "subscriptions": [{"command": 0xAF, "interval": 20, "duration": 200}]}),
        p.encode_request(0x03, {"variables": [{"name": "QR_ID", "members": [{"offset": 0, "length": 4, "value": 3}]}]}),
        p.encode_request(0x00, {"name": "QR_ID", "value": b"\x05"}),
    ]
    return out


def _fuzzed(rng: random.Random, seeds: list[bytes], seq: int) -> bytes:
    r = rng.random()
    base = bytearray(rng.choice(seeds))
    base[0x12:0x14] = seq.to_bytes(2, "little")
    if r < 0.04:
        return rng.randbytes(rng.randrange(0, 80))  # garbage, shorter than a header or not
    if r < 0.08:  # a header fault: auth, version, type, service, unknown command, length
        at, val = rng.choice([(0, 0x00), (0x10, 2), (0x11, 7), (0x14, 0x11), (0x15, rng.randrange(256)),
                              (0x18, rng.randrange(256)), (0x17, 1), (0x1A, 9)])
        base[at] = val
        return bytes(base)
    area = base[28:]
    if area:
        for _ in range(rng.randrange(1, 6)):
            k = rng.random()
            patch = (rng.choice(_F32) if k < 0.3 else rng.choice(_F64) if k < 0.5 else
                     bytes([rng.choice((2, 3, 7, 8, 0x7F, 0x80, 0xFF))]) if k < 0.8 else rng.randbytes(rng.randrange(1, 9)))
            at = rng.randrange(len(area))
            area[at:at + len(patch)] = patch[:len(area) - at]
    return p.build_datagram(base[0x15], p.REQUEST, bytes(area), sequence=seq)


def _rss_kb(pid: int) -> int:
    text = Path(f"/proc/{pid}/status").read_text()
    return int(re.search(r"VmRSS:\s+(\d+) kB", text).group(1))


def _drain(sock: socket.socket, quiet: float, limit: float = 0.5, want: int | None = None) -> int:
    """Read replies until `want` arrived, `quiet` s pass without one, or `limit` s in all
    (fuzzed 0xB1 subscriptions keep pushes coming)."""
    n = 0
    end = time.monotonic() + limit
    sock.settimeout(quiet)
    while time.monotonic() < end and (want is None or n < want):
        try:
            sock.recvfrom(65535)
            n += 1
        except (TimeoutError, socket.timeout):
            break
    return n


@pytest.mark.slow
def test_100k_fuzzed_datagrams_then_a_correct_0x17_and_no_memory_growth(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    log = open(tmp_path / "sim.log", "w+")  # a file, not a pipe: a full pipe would stall the simulator
    proc = subprocess.Popen([sys.executable, "-m", "kctool", "sim", "--port", "0", "--no-prompt", "--ready"],
                            cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=log, text=True)
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        banner = proc.stdout.readline()
        addr = ("127.0.0.1", int(re.findall(r"127\.0\.0\.1:(\d+)", banner)[0]))
        rng = random.Random(1414)
        seeds = _seeds()
        sent = replies = 0

        def blast(n: int) -> None:
            nonlocal sent, replies
            for i in range(n):
                sock.sendto(_fuzzed(rng, seeds, (sent + i) & 0xFFFF), addr)
                if (i + 1) % BURST == 0:  # wait for (most of) the burst's replies: no kernel drops
                    replies += _drain(sock, 0.2, limit=5.0, want=int(0.9 * BURST))
            sent += n
            replies += _drain(sock, 0.05)

        blast(min(5000, COUNT))  # warm up: caches, the vehicle's first task, subscriptions
        rss_before = _rss_kb(proc.pid)
        t0 = time.monotonic()
        blast(max(0, COUNT - 5000))
        elapsed = time.monotonic() - t0
        time.sleep(0.3)
        _drain(sock, 0.1)
        rss_after = _rss_kb(proc.pid)

        # a valid 0x17 gets a correct reply
        sock.settimeout(3.0)
        sock.sendto(p.encode_request(0x17, sequence=4242), addr)
        while True:
            pk = p.decode(sock.recvfrom(65535)[0])
            if pk.header["sequence"] == 4242 and pk.header["command"] == 0x17:
                break
        assert pk.exec_code == 0 and pk.ok, pk.diagnostics
        assert len(pk.raw) == 28 + 192 and pk.body["mode"] in (0, 1) and 0.0 <= pk.body["battery"] <= 1.0
        assert proc.poll() is None, "the simulator process died"
        assert replies > 0.5 * sent, f"only {replies} replies to {sent} datagrams in {elapsed:.1f} s"
        assert rss_after - rss_before < RSS_LIMIT_KB, f"RSS grew {rss_after - rss_before} kB"
    finally:
        sock.close()
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        try:
            proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
        log.seek(0)
        err = log.read()
        log.close()
    assert "Traceback" not in err and " ERROR " not in err, err[-3000:]
    print(f"\n{sent} datagrams, {replies} replies in {elapsed:.1f} s; RSS {rss_before} → {rss_after} kB")
