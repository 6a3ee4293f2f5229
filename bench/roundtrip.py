"""Round trips through session + simulator over loopback UDP, against a raw UDP echo.

    python3 bench/roundtrip.py            # about 80 s
    python3 bench/roundtrip.py --quick    # about 30 s, for development
    python3 bench/roundtrip.py --json

The peers run in their own processes, as a controller does, and stay up for the whole run: a
raw echo (`recvfrom` / `sendto`, nothing else), a raw responder (the same loop, answering with a
0x17 reply prepared once, only the sequence number copied in: what the session needs to see a
reply, at the cost of an echo), and `kctool sim --ready` as a user starts it, support log file
included (in a temporary folder, KCTOOL_LOG_DIR). The client side is `BlockingClient` with the
CLI's logging set up the same way, or a raw socket. Every subject is interleaved with the
baseline in small blocks, so all see the same machine; each line prints min and median of the
per-exchange wall times and the time the subject adds over the baseline.

1. **Paced** at the controller's 50 ms (one exchange per 51 ms slot, the caller waiting between
   requests): what a client polling a real controller sees. Goal (issue 18): session +
   simulator add ≤ 0.3 ms (median) over the raw client ↔ raw echo round trip.
2. **Back-to-back** (the next exchange as soon as the previous reply is in; the session's
   pacing slot is opened at once by a clock that jumps 50 ms between requests — the RTT itself
   is timed with `perf_counter`): the same work without the idle time. Reported.
3. **Where the paced time goes** (printed under a MISS, and always with --json): the same
   interleaved run also times the raw client against the simulator (what the simulator
   process adds) and the session against the raw responder (what the client side adds), and
   the simulator in a thread of the client's process (the layout the GUI and the tests use),
   for comparison. Then, in process and sans-I/O, the Python work of each half back to back,
   after 51 ms asleep and after 51 ms of busy spinning, and the cold run's pieces.
4. **2048-segment 0xF5 upload** at 50 ms pacing (bench/upload.py's task: 69 packets) against a
   raw client's paced upload to the echo (68 × 50 ms + its round trips). Goal: ≤ 1.02 ×.
5. **20 Hz polling** 0x17/0x15/0xAF for --duration s: a reply that misses its 50 ms slot is a
   missed deadline. Goal: 0 missed.
6. **Python work per exchange**, in process (session core for the client, simulator core for
   the peer), hot. Goal: ≤ 25.5 µs, half the ~51 µs issue 18 measured (client ~24, sim ~27).

What was measured on this machine (2 vCPUs of a shared KVM host) while writing this bench:

- The idle wake-up is not where the time goes. The raw echo pays ~0.1 ms for pacing (its
  paced − back-to-back), and so does every other peer; it is in the baseline.
- The GIL is not either: the simulator runs in its own process, whose other thread sleeps.
  In a thread of the client's process the round trip is shorter, not longer.
- The log file was: `kctool sim` wrote its per-request line (a LogRecord, the local time, the
  handler's rollover check, a write) before sending the reply, ~0.25 ms paced; the CLI's
  client wrote 'sent' and 'reply' lines between request and reply, ~0.4 ms paced. Both are now
  written after the I/O (kctool/session/deferred_log.py).
- What is left is Python code running cold. The same in-process work takes 5-8 × longer after
  51 ms of *busy spinning* as after none, as much as after 51 ms asleep: nothing in our
  processes runs in between, the host's other tenants refill the caches and branch predictors
  of our vCPU (a minimal echo has little code to reload; the session and simulator halves run
  a codec, a handler and a few dozen functions each). Per exchange that is ~20-25 µs of hot
  Python per side, ~0.15-0.3 ms per side cold. It shrinks only with less code per exchange.
- On top of that, this vCPU runs all code about half as fast for seconds after it has slept
  (hot halves 21-25 µs instead of 12-14; back to full speed after ~3 s busy, on either CPU):
  paced at 50 ms it sleeps all the time, so both the raw echo and ours run at that speed.

Second pass (less and less varied Python per exchange; paced added 0.63-0.64 ms → 0.33-0.34 ms
median on the same loaded machine, back-to-back 0.26-0.45 → ~0.11 ms):

- Simulator: a clean status query (28 bytes, its header a byte comparison away from the one
  expected, its auth code counted before) goes straight to the report, and while the vehicle
  stands quiet the report is the bytes made for the current state version, packed again with
  the auth code, the sequence and the fields an idle clock moves (kctool/sim/replies.py; never
  stale: tests/sim/test_reply_reuse.py). The server reads and answers inline, waiting in
  poll's own C function. Cold, the simulator half went from ~300 to ~150-210 µs.
- Client: a command's constants made once, an exchange out at once when nothing waits, lanes
  keyed by address tuples, the exchange's events named tuples made in C, lazy log lines, one
  loop in BlockingClient waiting on a poll object. Its cold half is ~210-240 µs, of which the
  0x17 decode (kctool/protocol, not this work) is ~50 µs.
- What a cold Python call costs here: an empty function ~7 µs (mostly the timer), a frozen
  dataclass ~30, a slice and a dict lookup ~20. The rest of each half is a dozen calls.

Every line says its goal and PASS, MISS or (reported).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import select
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kctool import protocol as p  # noqa: E402
from kctool.session.profile import ConnectionProfile  # noqa: E402
from kctool.transport.blocking import BlockingClient  # noqa: E402

sys.path.insert(0, str(ROOT / "bench"))
import upload  # noqa: E402

QUICK = "--quick" in sys.argv
SLOT = 0.051  # s: one exchange per pacing slot (the controller's 50 ms, and a little)
PACED_ROUNDS, PACED_BLOCK = (6, 5) if QUICK else (14, 8)
B2B_ROUNDS, B2B_BLOCK = (10, 50) if QUICK else (30, 100)
GOAL_ADDED_MS = 0.3
GOAL_UPLOAD = 1.02
GOAL_WORK_US = 25.5

#: the raw peer: echoes the datagram, or (argv "reply") answers with the reply it was given once,
#: the request's sequence number copied in (bytes 0x12-0x13) — two slices, no decoding
PEER = """
import socket, sys
reply = bytes.fromhex(sys.argv[1]) if len(sys.argv) > 1 else None
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", 0))
print(s.getsockname()[1], flush=True)
if reply is None:
    while True:
        d, a = s.recvfrom(2048)
        s.sendto(d, a)
head, tail = reply[:0x12], reply[0x14:]
while True:
    d, a = s.recvfrom(2048)
    s.sendto(head + d[0x12:0x14] + tail, a)
"""


def _canned_reply() -> bytes:
    from kctool.sim import SimConfig, Simulator

    sim = Simulator(SimConfig(ready=True))
    return sim.receive_datagram(p.encode_request(0x17, sequence=1), ("127.0.0.1", 1), 0.0)[0].data


@contextlib.contextmanager
def peers(log_dir: str) -> Iterator[dict]:
    """The raw echo, the raw responder and `kctool sim --ready` in their own processes, and a
    SimServer in a thread of this one: {"echo": addr, "responder": addr, "sim": addr, "thread": addr}."""
    from kctool.sim import SimConfig, SimServer

    procs = []
    env = dict(os.environ, KCTOOL_LOG_DIR=log_dir)
    try:
        for args in ([], [_canned_reply().hex()]):
            procs.append(subprocess.Popen([sys.executable, "-c", PEER, *args], stdout=subprocess.PIPE, text=True))
        sim = subprocess.Popen([sys.executable, "-m", "kctool", "sim", "--port", "0", "--ready", "--no-prompt"],
                               cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        procs.append(sim)
        echo_port, responder_port = (int(proc.stdout.readline()) for proc in procs[:2])
        banner = sim.stdout.readline()
        sim_port = int(banner.split("127.0.0.1:")[1].split()[0].rstrip(",;"))
        with SimServer(SimConfig(ready=True), ports=[0]) as in_thread:
            yield {"echo": ("127.0.0.1", echo_port), "responder": ("127.0.0.1", responder_port),
                   "sim": ("127.0.0.1", sim_port), "thread": in_thread.addresses[0]}
    finally:
        for proc in procs:
            proc.terminate()
            proc.wait(5)


class JumpClock:
    """monotonic() plus an offset that `jump()` moves on by one pacing slot: the session's next
    slot is open at once, so requests go back to back (timeouts still run on real time)."""

    def __init__(self) -> None:
        self.offset = 0.0

    def __call__(self) -> float:
        return time.monotonic() + self.offset

    def jump(self) -> None:
        self.offset += 0.05


def _wait_until(t: float) -> None:
    while time.perf_counter() < t:
        time.sleep(0.0005)


class RawClient:
    """A socket, `sendto` and `recvfrom`: the baseline's client."""

    def __init__(self, addr) -> None:
        self.addr, self.msg = addr, p.encode_request(0x17, sequence=1)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(1.0)

    def exchange(self) -> None:
        self.sock.sendto(self.msg, self.addr)
        self.sock.recvfrom(2048)

    def close(self) -> None:
        self.sock.close()


class MinimalClient:
    """The least a Python client does to hand a reply on: the datagram made with its sequence
    number, `sendto`, a poll object's wait, `recvfrom`, `decode` and a sequence check — what
    the session core and BlockingClient add beyond it is theirs."""

    def __init__(self, addr) -> None:
        self.addr, self.seq = addr, 0
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setblocking(False)
        self.poller = select.poll()
        self.poller.register(self.sock.fileno(), select.POLLIN)
        msg = p.encode_request(0x17, sequence=0)
        self.head, self.tail = msg[:0x12], msg[0x14:]

    def exchange(self) -> None:
        self.seq = seq = (self.seq + 1) & 0xFFFF
        self.sock.sendto(self.head + seq.to_bytes(2, "little") + self.tail, self.addr)
        if not self.poller.poll(1000):
            raise SystemExit("the peer did not answer 0x17")
        packet = p.decode(self.sock.recvfrom(65535)[0])
        if packet.header["sequence"] != seq:
            raise SystemExit("the peer answered another sequence number")

    def close(self) -> None:
        self.sock.close()


class SessionClient:
    """`BlockingClient.request(0x17)`, checked; `clock` jumps a slot per request when given."""

    def __init__(self, addr, clock: JumpClock | None) -> None:
        profile = ConnectionProfile.single(*addr, pacing_ms=50, read_retries=0)
        self.clock = clock
        self.client = BlockingClient(profile, **({"clock": clock} if clock else {}))

    def exchange(self) -> None:
        if self.clock is not None:
            self.clock.jump()
        ex = self.client.request(0x17)
        if ex.reply is None or ex.reply.exec_code != 0:
            raise SystemExit("the peer did not answer 0x17 correctly")

    def close(self) -> None:
        self.client.close()


def _block(fn: Callable[[], None], n: int, paced: bool) -> list[float]:
    out = []
    for _ in range(n):
        t_next = time.perf_counter() + SLOT
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
        if paced:
            _wait_until(t_next)
    return out


#: (name, client kind, peer): the baseline first, the subject second
CASES = (("baseline", "raw", "echo"), ("subject", "session", "sim"), ("raw_to_sim", "raw", "sim"),
         ("session_to_responder", "session", "responder"), ("sim_in_thread", "session", "thread"),
         ("minimal_to_responder", "minimal", "responder"), ("minimal_to_sim", "minimal", "sim"))
#: poll objects: the minimal client's wait (not on Windows, where the bench leaves it out)
HAS_POLL = hasattr(select, "poll")


def interleaved(addrs: dict, paced: bool) -> dict[str, list[float]]:
    """Every case in blocks, rotating who goes first; per-exchange wall times of each."""
    rounds, block = (PACED_ROUNDS, PACED_BLOCK) if paced else (B2B_ROUNDS, B2B_BLOCK)
    def make(kind: str, addr):  # noqa: ANN001, ANN202
        if kind == "raw":
            return RawClient(addr)
        if kind == "minimal":
            return MinimalClient(addr)
        return SessionClient(addr, None if paced else JumpClock())

    clients = {name: make(kind, addrs[peer]) for name, kind, peer in CASES if kind != "minimal" or HAS_POLL}
    times: dict[str, list[float]] = {name: [] for name in clients}
    try:
        for c in clients.values():
            _block(c.exchange, 5, paced)  # warm every path
        names = list(clients)
        for r in range(rounds):
            for name in names[r % len(names):] + names[:r % len(names)]:
                times[name] += _block(clients[name].exchange, block, paced)
    finally:
        for c in clients.values():
            c.close()
    return times


# -- in process: the Python work of each half, hot, after idle, after spinning -------------------

class Halves:
    """Client (session core) and simulator (core) halves of one 0x17 exchange, sans-I/O. Log
    lines are deferred as the adapters do and written outside the timed part (`flush`)."""

    def __init__(self) -> None:
        from kctool.session.core import Session
        from kctool.sim import SimConfig, Simulator, SiteView

        self.sim = Simulator(SimConfig(ready=True), site=SiteView.load())
        self.session = Session(ConnectionProfile.single("127.0.0.1", 17800, pacing_ms=50))
        self.sim.lines.defer = self.session.lines.defer = True
        self.sim.reuse_replies = True  # as SimServer (kctool sim) runs it
        self.peer, self.me = ("127.0.0.1", 17800), ("127.0.0.1", 40000)
        self.now = 1000.0
        self.replies: dict[bytes, bytes] = {}
        self.request = p.encode_request(0x17, sequence=1)
        for _ in range(66000):  # every sequence number once: the client's replies come from a cache
            self.client()
        self.flush()

    def client(self) -> None:
        s, now = self.session, self.now
        s.request(0x17, now=now)
        data = s.datagrams_to_send(now)[0][0]
        reply = self.replies.get(data[0x12:0x14])
        if reply is None:
            reply = self.replies[data[0x12:0x14]] = self.sim.receive_datagram(data, self.me, now)[0].data
        s.receive_datagram(reply, self.peer, now)
        s.events()
        self.now += SLOT
        s.handle_timer(self.now)

    def simulator(self) -> None:
        self.now += SLOT
        self.sim.receive_datagram(self.request, self.me, self.now)
        self.sim.handle_timer(self.now)

    def flush(self) -> None:
        self.sim.lines.flush()
        self.session.lines.flush()


def _spin(seconds: float) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


@contextlib.contextmanager
def cores_not_logging() -> Iterator[None]:
    """The session's and the simulator's loggers above their per-exchange levels: the cores'
    work alone (the adapters write those lines after the I/O; `log_lines` times them)."""
    loggers = [logging.getLogger(name) for name in ("kctool.session", "kctool.sim")]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.WARNING)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels):
            lg.setLevel(level)


def log_lines(halves: Halves, n: int = 200) -> dict:
    """What writing the deferred lines of one exchange costs, hot, through the CLI's log file
    (process CPU time): the client's 'sent' and 'reply' lines, the simulator's request line."""
    out = {}
    for name, lines in (("client", halves.session.lines), ("simulator", halves.sim.lines)):
        fn = getattr(halves, name)
        spent = 0.0
        for _ in range(5):
            for _ in range(n // 5):
                fn()
            count = lines.pending
            t = time.process_time()
            halves.flush()
            spent += time.process_time() - t
        out[name] = {"us_per_exchange": spent / n * 1e6, "lines_per_exchange": count / (n // 5)}
    return out


def python_work(halves: Halves) -> dict:
    """Hot: after 3 s of busy spinning, rounds of one block of 200 client halves then one of 200
    simulator halves (process CPU time), so both sides of a round met the same machine; min and
    median per side and of the round's sum (the min is the quiet machine). Then single calls back to back, after 51 ms asleep
    and after 51 ms of busy spinning (wall time, interleaved). Without writing log lines
    (cores_not_logging)."""
    n = 12 if QUICK else 40
    hot: dict[str, list[float]] = {"client": [], "simulator": []}
    # this vCPU runs code about half as fast for seconds after it slept (the paced rounds before
    # this sleep ~1400 times; the same blocks take 21-25 µs then, 12-14 µs after 3 s busy, on
    # either CPU, pinned or not): "hot" is the busy machine's speed, so busy first
    _spin(1.0 if QUICK else 3.0)
    for _ in range(8 if QUICK else 30):
        for name, times in hot.items():
            fn = getattr(halves, name)
            t = time.process_time()
            for _ in range(200):
                fn()
            times.append((time.process_time() - t) / 200)
            halves.flush()
    both = [c + s for c, s in zip(hot["client"], hot["simulator"])]
    res: dict = {"both": {"hot_min_us": min(both) * 1e6, "hot_median_us": statistics.median(both) * 1e6}}
    for name in ("client", "simulator"):
        fn = getattr(halves, name)
        single: dict[str, list[float]] = {"back_to_back": [], "after_sleep": [], "after_spin": []}
        for _ in range(n):
            for mode in single:
                if mode == "after_sleep":
                    time.sleep(SLOT)
                elif mode == "after_spin":
                    _spin(SLOT)
                else:
                    fn()
                t = time.perf_counter()
                fn()
                single[mode].append(time.perf_counter() - t)
                halves.flush()
        res[name] = {"hot_min_us": min(hot[name]) * 1e6, "hot_median_us": statistics.median(hot[name]) * 1e6,
                     **{f"{mode}_median_us": statistics.median(xs) * 1e6 for mode, xs in single.items()}}
    return res


@contextlib.contextmanager
def _timed_pieces(targets: list[tuple[object, str, str]], into: dict[str, list[float]]) -> Iterator[None]:
    """Wrap each (owner, attribute) with a perf_counter timer appending to into[label]."""
    saved = []
    for owner, attr, label in targets:
        get = owner.__getitem__ if isinstance(owner, dict) else lambda a, o=owner: getattr(o, a)
        fn = get(attr)

        def timed(*a, _fn=fn, _label=label, **kw):
            t = time.perf_counter()
            try:
                return _fn(*a, **kw)
            finally:
                into.setdefault(_label, []).append(time.perf_counter() - t)

        saved.append((owner, attr, fn))
        if isinstance(owner, dict):
            owner[attr] = timed
        else:
            setattr(owner, attr, timed)
    try:
        yield
    finally:
        for owner, attr, fn in reversed(saved):
            if isinstance(owner, dict):
                owner[attr] = fn
            else:
                setattr(owner, attr, fn)


def cold_pieces(halves: Halves) -> dict[str, dict[str, float]]:
    """Each half after 51 ms asleep with its main pieces timed (a timer per call adds ~0.2 µs):
    median µs per piece, and the whole half."""
    import kctool.protocol as proto
    import kctool.sim.core as simcore
    from kctool.session.core import Session
    from kctool.sim.core import Simulator

    from kctool.session.deferred_log import DeferredLog
    from kctool.sim.faults import FaultInjector
    from kctool.sim.replies import ReusedReply

    pieces = {
        "client": [(Session, "request", "Session.request (bytes, exchange, send slot, event)"),
                   (Session, "receive_datagram", "Session.receive_datagram (match, decode, events)"),
                   (proto, "decode", "  of which decode (the 0x17 reply)"),
                   (DeferredLog, "lazy", "  the deferred 'sent' / 'reply' lines, kept"),
                   (Session, "events", "Session.events"), (Session, "handle_timer", "Session.handle_timer")],
        "simulator": [(Simulator, "_advance", "vehicle brought up to date (idle step)"),
                      (Simulator, "_report", "the report (reused bytes, packed again)"),
                      (ReusedReply, "render", "  of which the pack: auth, sequence, live fields"),
                      (simcore.HANDLERS, 0x17, "  0x17 handler (only when the state changed)"),
                      (DeferredLog, "log", "the deferred request line, kept"),
                      (FaultInjector, "process", "the fault stage (none configured)"),
                      (Simulator, "handle_timer", "handle_timer")],
    }
    out = {}
    for name, targets in pieces.items():
        fn = getattr(halves, name)
        into: dict[str, list[float]] = {}
        whole = []
        with _timed_pieces(targets, into):
            for _ in range(12 if QUICK else 40):
                time.sleep(SLOT)
                t = time.perf_counter()
                fn()
                whole.append(time.perf_counter() - t)
                halves.flush()
        out[name] = {"whole": statistics.median(whole) * 1e6,
                     **{label: statistics.median(xs) * 1e6 for label, xs in into.items()}}
    return out


# -- the upload, the polling ----------------------------------------------------------------------

def raw_upload(addr, packets: int, pacing_s: float) -> float:
    """The baseline upload: `packets` datagrams to the raw echo, one per pacing slot (the same
    select-based waits a client does), each waiting for its echo; wall time to the last one."""
    msg = bytes(28 + 16 + 30 * 16)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.settimeout(1.0)
        t0 = time.monotonic()
        for i in range(packets):
            wait = t0 + i * pacing_s - time.monotonic()
            if wait > 0:
                select.select([], [], [], wait)
            sock.sendto(msg, addr)
            sock.recvfrom(2048)
        return time.monotonic() - t0


def polling(addr, duration: float) -> dict:
    """One request per 50 ms slot, 0x17/0x15/0xAF in turn; a reply after its slot is missed."""
    cmds = [0x17, 0x15, 0xAF]
    missed = answered = sent = 0
    worst = 0.0
    with BlockingClient(ConnectionProfile.single(*addr, pacing_ms=50, read_retries=0)) as client:
        t0 = time.monotonic()
        while time.monotonic() - t0 < duration:
            ex = client.request(cmds[sent % 3], timeout_ms=1000)
            sent += 1
            if ex.reply is not None and ex.rtt <= 0.05:
                answered += 1
                worst = max(worst, ex.rtt)
            else:
                missed += 1
        elapsed = time.monotonic() - t0
    return {"duration_s": duration, "requests": sent, "missed": missed, "worst_rtt_ms": worst * 1000,
            "rate_hz": sent / elapsed}


# -- report ---------------------------------------------------------------------------------------

def _ms(xs: list[float]) -> tuple[float, float]:
    return min(xs) * 1000, statistics.median(xs) * 1000


def rtt_rows(times: dict[str, list[float]]) -> dict:
    base_min, base_med = _ms(times["baseline"])
    rows = {}
    for name, xs in times.items():
        lo, med = _ms(xs)
        rows[name] = {"min_ms": lo, "median_ms": med, "added_min_ms": lo - base_min,
                      "added_median_ms": med - base_med, "n": len(xs)}
    return rows


def verdict(ok: bool) -> str:
    return "PASS" if ok else "MISS"


def print_rtt(label: str, rows: dict, goal: float | None) -> None:
    s, b = rows["subject"], rows["baseline"]
    added = f"{s['added_min_ms']:7.3f}/{s['added_median_ms']:.3f}ms"
    tail = (f"added median ≤ {goal} ms  {verdict(s['added_median_ms'] <= goal)}" if goal is not None
            else "(reported)")
    print(f"{label:<42} {s['min_ms']:7.3f}/{s['median_ms']:.3f}ms {b['min_ms']:7.3f}/{b['median_ms']:.3f}ms "
          f"{added:>17}  {tail}")


def print_breakdown(res: dict) -> None:
    """Where the paced time goes, measured (printed under a MISS)."""
    paced, b2b = res["rtt"]["paced"], res["rtt"]["back_to_back"]
    print("  where the paced round trip goes (medians, ms; the same interleaved run):")
    rows = (("baseline", "raw client ↔ raw echo (the baseline)"),
            ("raw_to_sim", "raw client ↔ kctool sim: the simulator process adds"),
            ("session_to_responder", "BlockingClient ↔ raw responder: the client side adds"),
            ("subject", "BlockingClient ↔ kctool sim: together they add"),
            ("sim_in_thread", "BlockingClient ↔ SimServer thread in the client's process"),
            ("minimal_to_responder", "minimal Python client (send, poll, receive, decode) ↔ responder"),
            ("minimal_to_sim", "minimal Python client ↔ kctool sim: the Python floor adds"))
    rows = tuple(row for row in rows if row[0] in paced)
    for key, text in rows:
        r, q = paced[key], b2b[key]
        extra = "" if key == "baseline" else f"  +{r['added_median_ms']:.3f} (back-to-back +{q['added_median_ms']:.3f})"
        print(f"    {text:<58} {r['median_ms']:.3f}{extra}")
    parts = paced["raw_to_sim"]["added_median_ms"] + paced["session_to_responder"]["added_median_ms"]
    print(f"    {'the two sides added separately, summed':<58} +{parts:.3f}")
    if "minimal_to_responder" in paced:
        core = paced["session_to_responder"]["median_ms"] - paced["minimal_to_responder"]["median_ms"]
        print(f"    {'the session core + BlockingClient beyond the minimal client':<58} {core:+.3f}")
    print(f"    {'idle pacing costs the raw echo itself (paced − back-to-back)':<58} "
          f"{paced['baseline']['median_ms'] - b2b['baseline']['median_ms']:+.3f}  (in the baseline)")
    print("  the same Python in process, sans-I/O (µs, median per call):")
    for side in ("client", "simulator"):
        w = res["python_work"][side]
        print(f"    {side:<10} back to back {w['back_to_back_median_us']:6.1f}   after 51 ms asleep "
              f"{w['after_sleep_median_us']:6.1f}   after 51 ms busy spinning {w['after_spin_median_us']:6.1f}")
    print("  after 51 ms asleep, piece by piece (µs, median; a timer per piece):")
    for side, pieces in res["cold_pieces"].items():
        print(f"    {side}: whole half {pieces['whole']:.1f}")
        for label, us in pieces.items():
            if label != "whole":
                print(f"      {label:<52} {us:6.1f}")
    work = [res["python_work"][side] for side in ("client", "simulator")]
    spin = sum(w["after_spin_median_us"] for w in work)
    sleep = sum(w["after_sleep_median_us"] for w in work)
    hot = sum(w["back_to_back_median_us"] for w in work)
    if spin >= 0.7 * sleep:
        print(f"  why the rest stays: after 51 ms of busy spinning the halves take {spin / hot:.1f}× their\n"
              f"  back-to-back time, after 51 ms asleep {sleep / hot:.1f}×: it is not the idle state (no wake-up\n"
              "  setting removes it) but the code each half runs, reloaded into caches and branch\n"
              "  predictors that other work on the host used meanwhile; the raw echo runs three lines.\n"
              "  Off the path already: log writes, the selector wrapper, the simulator's handler and\n"
              "  codec while nothing changed (a reused report), the session's per-request constants.\n"
              "  Left: a dozen Python calls per half (cold ~7-15 µs each: vehicle clock, report pack,\n"
              "  exchange record, reply decode ~50 µs in kctool/protocol, events); each call removed\n"
              "  is worth ~10 µs paced. The minimal client's lines above are the floor of a Python\n"
              "  client: what the session core and BlockingClient add beyond it (the exchange record,\n"
              "  pacing, matching, events, retries, the deferred log lines, and one exchange in ~6 here\n"
              "  writing the lines older than a second before it leaves) is the price of the sans-I/O\n"
              "  core every adapter shares; writing those lines at other moments measured worse (A/B).")
    else:
        print(f"  after 51 ms of busy spinning the halves take {spin / hot:.1f}× their back-to-back time,\n"
              f"  after 51 ms asleep {sleep / hot:.1f}×: here part of the paced cost is the idle state itself.")


def measure(args: argparse.Namespace, log_dir: str) -> dict:
    task = upload.Task.new(0xF5, [dict(end_tag_id=(i % 2000) + 1, dx=1200, heading=0, speed=80)
                                  for i in range(upload.SEGMENTS)])
    with peers(log_dir) as addrs:
        paced = interleaved(addrs, paced=True)
        b2b = interleaved(addrs, paced=False)
        poll = polling(addrs["sim"], args.duration)
        uploads, raw_uploads = [], []
        for _ in range(1 if QUICK else 2):  # ours and the raw baseline, alternating
            up = upload.one_run(task)
            uploads.append(up["wall_s"])
            raw_uploads.append(raw_upload(addrs["echo"], up["packets"], upload.PACING_MS / 1000))
    with cores_not_logging():  # the warm-up's 66000 exchanges need not go to the log file
        halves = Halves()
    lines = log_lines(halves)
    with cores_not_logging():
        work, pieces = python_work(halves), cold_pieces(halves)
    res = {"rtt": {"paced": rtt_rows(paced), "back_to_back": rtt_rows(b2b)}, "polling": poll,
           "python_work": work, "cold_pieces": pieces, "log_lines": lines}
    rtt_s = res["rtt"]["paced"]["subject"]["median_ms"] / 1000
    floor = (up["packets"] - 1) * upload.PACING_MS / 1000 + rtt_s
    wall = min(uploads)
    res["upload"] = {"packets": up["packets"], "wall_s": wall, "floor_s": floor, "ratio": wall / floor,
                     "raw_wall_s": min(raw_uploads), "ratio_to_raw": wall / min(raw_uploads), "goal": GOAL_UPLOAD}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=5.0 if QUICK else 15.0, help="polling phase, seconds")
    ap.add_argument("--quick", action="store_true", help="fewer rounds")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="kctool-bench-log-") as log_dir:
        os.environ["KCTOOL_LOG_DIR"] = log_dir  # the client logs as the CLI does, into a throw-away folder
        from kctool.support.logs import reset_for_tests, setup_logging

        setup_logging(console_level=logging.WARNING)
        try:
            res = measure(args, log_dir)
        finally:
            reset_for_tests()  # closes the log file before the folder goes
    if args.json:
        print(json.dumps(res, indent=2))
        return
    report(res)


def report(res: dict) -> None:
    print(f"(Python {sys.version.split()[0]}, {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.2f}, "
          f"{'--quick' if QUICK else 'full'} run; ms are wall time per exchange, min/median)")
    print(f"{'case':<42} {'ours min/med':>17} {'raw min/med':>17} {'added min/med':>17}  goal")
    print_rtt("0x17 RTT, paced at 50 ms", res["rtt"]["paced"], GOAL_ADDED_MS)
    if res["rtt"]["paced"]["subject"]["added_median_ms"] > GOAL_ADDED_MS:
        print_breakdown(res)
    print_rtt("0x17 RTT, back-to-back", res["rtt"]["back_to_back"], None)
    u = res["upload"]
    print(f"{'2048-segment 0xF5 upload, 50 ms pacing':<42} {u['wall_s']:16.3f}s {u['floor_s']:16.3f}s "
          f"{u['ratio']:16.3f}×  vs the floor {u['packets'] - 1} × 50 ms + one RTT (reported)")
    print(f"{'  the same, vs raw paced sends to the echo':<42} {u['wall_s']:16.3f}s {u['raw_wall_s']:16.3f}s "
          f"{u['ratio_to_raw']:16.3f}×  ≤ {GOAL_UPLOAD}× the raw client's upload  "
          f"{verdict(u['ratio_to_raw'] <= GOAL_UPLOAD)}")
    work = res["python_work"]
    both = work["both"]
    for side in ("client", "simulator"):
        w = work[side]
        print(f"{'Python per exchange, ' + side:<42} {w['hot_min_us']:8.1f}/{w['hot_median_us']:.1f}µs "
              f"{'':>17} {w['after_sleep_median_us']:14.1f}µs  hot min/median; after 51 ms asleep (right)")
    print(f"{'Python per exchange, both sides (hot)':<42} {both['hot_min_us']:8.1f}/{both['hot_median_us']:.1f}µs "
          f"{'':>17} {'':>17}  ≤ {GOAL_WORK_US} µs (half the 51 µs of issue 18), min of rounds  "
          f"{verdict(both['hot_min_us'] <= GOAL_WORK_US)}")
    for side, lg in res["log_lines"].items():
        print(f"{'  + its log lines, ' + side:<42} {lg['us_per_exchange']:15.1f}µs {'':>17} {'':>17}  "
              f"{lg['lines_per_exchange']:.0f} line(s) to the log file, written after the I/O (reported)")
    poll = res["polling"]
    print(f"{'20 Hz polling 0x17/0x15/0xAF, missed':<42} {poll['missed']:>17} {poll['requests']:>13} req "
          f"{poll['worst_rtt_ms']:14.2f}ms  0 missed  {verdict(poll['missed'] == 0)} "
          f"({poll['rate_hz']:.1f} req/s, worst RTT, {poll['duration_s']:.0f} s)")


if __name__ == "__main__":
    main()
