"""An in-memory network between the session core and a peer, with a fault manipulator
(drop, duplicate, delay, reorder, corrupt), driven by a fake clock.

The faults are the simulator's own (`kctool.sim.faults.FaultInjector`, one per direction):
one fault injector in the project, whichever side of the link it sits on.
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Callable
from dataclasses import dataclass

from kctool import protocol as p
from kctool.sim.faults import FaultConfig, FaultInjector
from kctool.sim.outgoing import Outgoing


@dataclass
class Faults:
    """Probabilities 0..1 and seconds, as the session tests think of them."""

    drop: float = 0.0
    duplicate: float = 0.0
    corrupt: float = 0.0
    delay: float = 0.0  # seconds added to every datagram
    jitter: float = 0.0  # random extra delay up to this (reorders datagrams)

    def config(self) -> FaultConfig:
        return FaultConfig(drop=self.drop * 100, duplicate=self.duplicate * 100, corrupt=self.corrupt * 100,
                           delay_ms=self.delay * 1000, jitter_ms=self.jitter * 1000)


class Link:
    """Carries datagrams both ways with faults; `peer(data, addr, now) -> list[(data, delay)]`."""

    def __init__(self, session, peer: Callable, peer_addr=("10.0.0.2", 17800), client_addr=("10.0.0.1", 40000),
                 faults: Faults | None = None, seed: int = 0) -> None:
        self.session, self.peer = session, peer
        self.peer_addr, self.client_addr = peer_addr, client_addr
        self.faults = faults or Faults()
        self.injectors = {to: FaultInjector(self.faults.config(), seed=seed * 2 + k)
                          for k, to in enumerate(("peer", "client"))}
        self.now = 0.0
        self._q: list = []
        self._n = itertools.count()
        self.events: list = []

    def _carry(self, data: bytes, to: str, at: float) -> None:
        """Hand `data` to the fault injector at `at` (a peer's reply delay included)."""
        for out in self.injectors[to].process([Outgoing(data, to)], at):
            heapq.heappush(self._q, (at, next(self._n), to, out.data))

    def _release(self) -> None:
        """Datagrams the injectors held back (delay, jitter, reorder) that are due now."""
        for to, inj in self.injectors.items():
            for out in inj.due(self.now):
                heapq.heappush(self._q, (self.now, next(self._n), to, out.data))

    def flush(self) -> None:
        for data, addr in self.session.datagrams_to_send(self.now):
            self._carry(data, "peer", self.now)
        self.events.extend(self.session.events())

    def run(self, until: float) -> None:
        """Advance the fake clock to `until`, delivering datagrams and firing both sides' timers.
        A peer with `next_timer()`/`handle_timer(now)` (the simulator core) has its timers run too."""
        self.flush()
        peer_timer = getattr(self.peer, "next_timer", None)
        while True:
            timer = self.session.get_timer()
            nxt = self._q[0][0] if self._q else None
            ptimer = peer_timer() if peer_timer else None
            held = [t for t in (inj.next_due() for inj in self.injectors.values()) if t is not None]
            cands = [t for t in (timer, nxt, ptimer, *held) if t is not None]
            if not cands or min(cands) > until:
                self.now = until
                self.flush()
                return
            self.now = max(self.now, min(cands))
            self._release()
            nxt = self._q[0][0] if self._q else None
            if nxt is not None and nxt <= self.now:
                _, _, to, data = heapq.heappop(self._q)
                if to == "peer":
                    for reply, delay in self.peer(data, self.client_addr, self.now):
                        self._carry(reply, "client", self.now + delay)
                else:
                    self.session.receive_datagram(data, self.peer_addr, self.now)
            if ptimer is not None and ptimer <= self.now:
                for reply, delay in self.peer.handle_timer(self.now):
                    self._carry(reply, "client", self.now + delay)
            if timer is not None and timer <= self.now:
                self.session.handle_timer(self.now)
            self.flush()


class SimPeer:
    """The simulator core as a Link peer (its replies leave at once; the link adds the faults)."""

    def __init__(self, sim) -> None:
        self.sim = sim

    def __call__(self, data, addr, now):
        return [(o.data, 0.0) for o in self.sim.receive_datagram(data, addr, now)]

    def next_timer(self):
        return self.sim.next_timer()

    def handle_timer(self, now):
        return [(o.data, 0.0) for o in self.sim.handle_timer(now)]


def echo_peer(delay: float = 0.005, bodies: dict | None = None):
    """A minimal controller: answers every request with its command's default reply."""
    bodies = bodies or {}

    def peer(data: bytes, addr, now):
        pk = p.decode(data)
        if pk.header is None or not pk.ok or pk.command is None:
            return []
        body = bodies.get(pk.command.code, {})
        if callable(body):
            body = body(pk)
        if pk.command.code == 0xB1:
            body = {"uuid": pk.body.get("uuid", ""), "errcode": 0}
        return [(p.encode_reply(pk.command, body, sequence=pk.header["sequence"],
                                auth_code=pk.header["auth_code"]), delay)]
    return peer
