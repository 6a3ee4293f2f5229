"""The relay's UDP adapter: sockets and one thread around a `RelayCore`.

Each listen address gets a socket; each client of it gets an upstream socket of its own (bound
to an ephemeral port on `bind_host`) from which its datagrams go to the vehicle, so replies come
back on the client's own channel. A datagram is forwarded at once, unchanged; only then is it
handed to the core (decoding, matching, findings) and `on_event` called with what that says.
"""

from __future__ import annotations

import selectors
import socket
import threading
import time
from collections.abc import Callable

from kctool.errors import KctoolError
from kctool.relay.core import Channel, Pair, RelayCore, RelaySummary

RECV_SIZE = 65535
TICK = 0.25  # s: the loop wakes at least this often (subscription expiry)


def _resolved(pair) -> Pair:
    """Host names looked up once (replies are matched to the vehicle's address, not its name)."""
    listen, up = (pair.listen, pair.upstream) if isinstance(pair, Pair) else pair
    try:
        host = socket.gethostbyname(up[0])
    except OSError as exc:
        raise KctoolError(f"relay: cannot resolve {up[0]!r}: {exc.strerror or exc}") from None
    return Pair((listen[0] or "0.0.0.0", listen[1]), (host, up[1]))


class UdpRelay:
    def __init__(self, pairs: list[Pair] | list[tuple], *, on_event: Callable[[object], None] | None = None,
                 bind_host: str | None = None, core: RelayCore | None = None,
                 clock: Callable[[], float] = time.time) -> None:
        self.core = core or RelayCore([_resolved(p) for p in pairs])
        self.on_event = on_event
        self.clock = clock
        self.bind_host = bind_host
        self._sel = selectors.DefaultSelector()
        self._listen: list[socket.socket] = []
        self._up: dict[int, socket.socket] = {}
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._wake_r, self._wake_w = socket.socketpair()
        self._wake_r.setblocking(False)
        self._sel.register(self._wake_r, selectors.EVENT_READ, ("wake", None))
        try:
            for i, pair in enumerate(self.core.pairs):
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                self._listen.append(s)
                s.bind(pair.listen)
                s.setblocking(False)
                self._sel.register(s, selectors.EVENT_READ, ("listen", i))
        except OSError as exc:
            self.close()
            raise KctoolError(f"relay: cannot listen on {pair.listen[0]}:{pair.listen[1]}: "
                              f"{exc.strerror or exc}") from None
        self.addresses = [s.getsockname()[:2] for s in self._listen]

    # life ---------------------------------------------------------------------------------------
    def start(self) -> "UdpRelay":
        self._thread = threading.Thread(target=self.serve, name="kctool-relay", daemon=True)
        self._thread.start()
        return self

    def stop(self, timeout: float = 2.0) -> RelaySummary:
        self._stop.set()
        try:
            self._wake_w.send(b"x")
        except OSError:
            pass
        if self._thread is not None:
            self._thread.join(timeout)
            self._thread = None
        return self.core.finish(self.clock())

    def close(self) -> None:
        for s in [*self._listen, *self._up.values(), self._wake_r, self._wake_w]:
            try:
                s.close()
            except OSError:
                pass
        self._sel.close()

    # the loop -----------------------------------------------------------------------------------
    def serve(self, until: Callable[[], bool] | None = None) -> None:
        """Relay until `stop()` (or `until()` is true)."""
        next_tick = self.clock() + TICK
        while not self._stop.is_set() and not (until is not None and until()):
            for key, _ in self._sel.select(TICK):
                kind, ref = key.data
                if kind == "wake":
                    try:
                        self._wake_r.recv(64)
                    except OSError:
                        pass
                    continue
                self._drain(key.fileobj, kind, ref)
            now = self.clock()
            if now >= next_tick:
                next_tick = now + TICK
                self._emit(self.core.tick(now))

    def _drain(self, sock: socket.socket, kind: str, ref) -> None:
        while True:
            try:
                data, addr = sock.recvfrom(RECV_SIZE)
            except (BlockingIOError, InterruptedError):
                return
            except (ConnectionResetError, ConnectionRefusedError):
                continue  # ICMP for an earlier datagram
            except OSError:
                return
            if kind == "listen":
                ch, new = self.core.channel_for(ref, addr[:2])
                up = self._up.get(ch.id) if not new else self._open_channel(ch)
                if up is None:
                    continue
                try:
                    up.sendto(data, self.core.upstream(ch))
                except OSError:
                    pass
                self._emit(self.core.observe_client(ch, data, self.clock()))
            else:
                ch: Channel = ref
                if addr[:2] != self.core.upstream(ch):
                    continue  # only the vehicle may answer on a channel
                try:
                    self._listen[ch.pair].sendto(data, ch.client)
                except OSError:
                    pass
                self._emit(self.core.observe_vehicle(ch, data, self.clock()))

    def _open_channel(self, ch: Channel) -> socket.socket | None:
        up = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        host = self.bind_host if self.bind_host is not None else (
            "127.0.0.1" if self.core.upstream(ch)[0].startswith("127.") else "0.0.0.0")
        try:
            up.bind((host, 0))
        except OSError:
            up.close()
            return None
        up.setblocking(False)
        ch.local = up.getsockname()[:2]
        self._up[ch.id] = up
        self._sel.register(up, selectors.EVENT_READ, ("up", ch))
        return up

    def _emit(self, events: list) -> None:
        if self.on_event is not None:
            for ev in events:
                self.on_event(ev)
