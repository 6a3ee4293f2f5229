"""The UDP adapter: sockets and a thread around a `Simulator`. Nothing protocol-specific.

One thread per server waits on all its sockets (`readable_waiter`: poll, or select on
Windows), feeds datagrams and timer ticks into the core under a lock, sends what comes back
from the socket the request arrived on, and only then lets the core write its log lines.
`locked()` gives other threads (GUI, tests, the `kctool sim` prompt) the core.
"""

from __future__ import annotations

import contextlib
import logging
import socket
import threading
import time
from collections.abc import Iterator, Sequence

from kctool.errors import KctoolError
from kctool.sim.config import SimConfig
from kctool.sim.core import Simulator
from kctool.sim.outgoing import Outgoing
from kctool.sim.readable import readable_waiter
from kctool.sim.sitemap import SiteView

log = logging.getLogger("kctool.sim")

DEFAULT_PORTS = (17800, 17804)
MAX_WAIT = 0.5  # s: the loop wakes at least this often
RECV_SIZE = 65535
#: robot i of a fleet listens on each port + i × FLEET_PORT_STEP
FLEET_PORT_STEP = 10


class SimServer:
    """Serves one simulated vehicle on `host` and each of `ports` (0: any free port)."""

    def __init__(self, config: SimConfig | None = None, *, host: str = "127.0.0.1",
                 ports: Sequence[int] = DEFAULT_PORTS, simulator: Simulator | None = None,
                 site: SiteView | None = None) -> None:
        self.config = config or (simulator.config if simulator else SimConfig())
        self.sim = simulator or Simulator(self.config, site=site)
        self.host = host
        self.requested_ports = list(ports) or [0]
        self._lock = threading.RLock()
        self._socks: list[socket.socket] = []
        self._thread: threading.Thread | None = None
        self._running = threading.Event()
        self._wake_r: socket.socket | None = None
        self._wake_w: socket.socket | None = None
        self.addresses: list[tuple[str, int]] = []

    # -- life ---------------------------------------------------------------------------------
    def start(self) -> SimServer:
        """Bind every port and start serving. Raises KctoolError if a port is taken."""
        if self._thread is not None:
            return self
        try:
            for port in self.requested_ports:
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                self._socks.append(s)
                s.bind((self.host, port))
                s.setblocking(False)
        except OSError as exc:
            self._close_sockets()
            raise KctoolError(f"cannot listen on {self.host}:{port}: {exc.strerror or exc}") from None
        self.addresses = [s.getsockname()[:2] for s in self._socks]
        self._wake_r, self._wake_w = socket.socketpair()
        self._wake_r.setblocking(False)
        self._running.set()
        self._thread = threading.Thread(target=self._loop, name=f"kctool-sim-{self.config.name}", daemon=True)
        self._thread.start()
        return self

    def stop(self, timeout: float = 2.0) -> None:
        """Stop serving and close the sockets (idempotent)."""
        if self._thread is None:
            return
        self._running.clear()
        self._wake()
        self._thread.join(timeout)
        self._thread = None
        self._close_sockets()

    def _close_sockets(self) -> None:
        for s in self._socks + [x for x in (self._wake_r, self._wake_w) if x is not None]:
            with contextlib.suppress(OSError):
                s.close()
        self._socks = []
        self._wake_r = self._wake_w = None

    def __enter__(self) -> SimServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def ports(self) -> list[int]:
        return [port for _, port in self.addresses]

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    # -- control from other threads -----------------------------------------------------------
    @contextlib.contextmanager
    def locked(self) -> Iterator[Simulator]:
        """The core, with the serving thread held off; changes take effect at once (status
        replies made before are not reused after it: `Simulator.changed`)."""
        with self._lock:
            try:
                yield self.sim
            finally:
                self.sim.changed()
        self._wake()

    def set_faults(self, **changes: object) -> None:
        with self.locked() as sim:
            sim.set_faults(**changes)

    def control(self, line: str) -> str:
        """Run one runtime-control command (see kctool.sim.control); returns its answer."""
        from kctool.sim.control import execute

        with self.locked() as sim:
            return execute(sim, line)

    def _wake(self) -> None:
        if self._wake_w is not None:
            with contextlib.suppress(OSError):
                self._wake_w.send(b"x")

    # -- the loop -----------------------------------------------------------------------------
    def _loop(self) -> None:
        """Wait, answer, run the timer. A datagram is read and answered right here, one per
        wake-up (the poll reports the next one at once, so there is no extra recvfrom failing
        with BlockingIOError after every datagram); the reply leaves before the core's log
        lines about it are written. (Inline: every call on this path runs cold after the
        client's 50 ms pacing gap.)"""
        assert self._wake_r is not None
        wake_fd = self._wake_r.fileno()
        by_fd = {s.fileno(): (s, i) for i, s in enumerate(self._socks)}
        wait_for = readable_waiter([*self._socks, self._wake_r])
        sim, lock, running, monotonic = self.sim, self._lock, self._running, time.monotonic
        receive, lines, send = sim.receive_datagram, sim.lines, self._send
        with lock:
            lines.defer = True  # log lines are written after the reply has gone
            sim.reuse_replies = True  # every change from outside comes through locked()
        try:
            while running.is_set():
                with lock:
                    due = sim.next_timer()
                wait = MAX_WAIT if due is None else min(MAX_WAIT, max(0.0, due - monotonic()))
                try:
                    ready = wait_for(wait * 1000.0)
                except OSError:
                    ready = []
                woken = False
                for fd, _ in ready:
                    if fd == wake_fd:
                        woken = True
                        with contextlib.suppress(OSError):
                            self._wake_r.recv(4096)
                        continue
                    sock, index = by_fd[fd]
                    try:
                        data, addr = sock.recvfrom(RECV_SIZE)
                    except OSError:  # nothing after all, or e.g. ICMP port unreachable on Windows
                        continue
                    with lock:
                        out = receive(data, addr, monotonic(), index)
                    if len(out) == 1 and out[0].via == index:
                        try:
                            sock.sendto(out[0].data, out[0].addr)
                        except OSError as exc:
                            log.debug("send to %s failed: %s", out[0].addr, exc)
                    else:
                        send(out)
                    with lock:
                        lines.flush()
                now = monotonic()
                if woken or not ready or (due is not None and due <= now):  # a datagram alone needs no timer run
                    with lock:
                        out = sim.handle_timer(now)
                    send(out)
                    with lock:
                        lines.flush()
        except Exception:  # noqa: BLE001 - log, never die silently
            log.exception("simulator loop stopped by an unexpected error")
        finally:
            with lock:
                lines.defer = sim.reuse_replies = False
                lines.flush()

    def _send(self, out: list[Outgoing]) -> None:
        socks = self._socks
        for o in out:
            via = o.via
            sock = socks[via] if type(via) is int and 0 <= via < len(socks) else socks[0]
            try:
                sock.sendto(o.data, o.addr)
            except OSError as exc:
                log.debug("send to %s failed: %s", o.addr, exc)


def start_fleet(n: int, config: SimConfig | None = None, *, host: str = "127.0.0.1",
                ports: Sequence[int] = DEFAULT_PORTS, step: int = FLEET_PORT_STEP) -> list[SimServer]:
    """Start `n` independent vehicles on one map, each on its own start point; vehicle i
    listens on every port + i × `step` (port 0 stays 0: any free port). On failure the ones
    started are stopped again."""
    import dataclasses

    base = config or SimConfig()
    site = SiteView.load(base.map_path)
    starts = site.start_points(n) if base.start_point is None else []
    servers: list[SimServer] = []
    try:
        for i in range(n):
            start = base.start_point if base.start_point is not None and i == 0 else (
                starts[i].id if i < len(starts) else None)
            cfg = dataclasses.replace(base, name=f"sim-{i + 1}", start_point=start,
                                      seed=None if base.seed is None else base.seed + i)
            robot_ports = [p + i * step if p else 0 for p in ports]
            servers.append(SimServer(cfg, host=host, ports=robot_ports, site=site).start())
    except BaseException:
        for s in servers:
            s.stop()
        raise
    return servers
