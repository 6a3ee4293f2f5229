"""Helpers for the simulator tests: a driven clock and a codec-based client of the core."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.sim import SimConfig, Simulator
from kctool.sim.sitemap import SiteView

ADDR = ("127.0.0.1", 40000)


class CoreClient:
    """Talks to a Simulator in memory; `now` is the driven clock (seconds)."""

    def __init__(self, sim: Simulator, now: float = 1000.0) -> None:
        self.sim = sim
        self.now = now
        self.seq = 0
        self.pushed: list[p.Packet] = []
        sim.handle_timer(now)

    def send_raw(self, data: bytes, addr=ADDR) -> list[bytes]:
        return [o.data for o in self.sim.receive_datagram(data, addr, self.now)]

    def ask(self, command, body=None, **kw) -> p.Packet:
        """One request, exactly one reply expected; returns the decoded reply."""
        self.seq = (self.seq + 1) & 0xFFFF
        data = p.encode_request(command, body, sequence=self.seq, **kw)
        out = self.send_raw(data)
        assert len(out) == 1, f"expected one reply, got {len(out)}"
        pk = p.decode(out[0])
        assert pk.header["sequence"] == self.seq
        assert pk.header["command"] == data[0x15]
        assert pk.is_reply
        return pk

    def ok(self, command, body=None, **kw) -> dict:
        pk = self.ask(command, body, **kw)
        assert pk.exec_code == 0, f"0x{pk.header['command']:02X} answered exec 0x{pk.exec_code:02X}"
        assert pk.ok, pk.diagnostics
        return pk.body

    def code(self, command, body=None, **kw) -> int:
        return self.ask(command, body, **kw).exec_code

    def advance(self, seconds: float, step: float = 0.1) -> None:
        """Let time pass, calling handle_timer as a real adapter would (every `step` s)."""
        end = self.now + seconds
        while self.now < end - 1e-9:
            self.now = min(end, self.now + step)
            for o in self.sim.handle_timer(self.now):
                self.pushed.append(p.decode(o.data))

    def run_until(self, predicate, timeout: float = 600.0, step: float = 0.5) -> None:
        end = self.now + timeout
        while not predicate():
            assert self.now < end, "condition not reached in simulated time"
            self.advance(step, step)


@pytest.fixture(autouse=True)
def _reused_replies_checked(monkeypatch):
    """Every reply a simulator reuses in these tests is also made afresh and compared
    (kctool/sim/replies.py VERIFY); a difference fails the test."""
    from kctool.sim import replies

    monkeypatch.setattr(replies, "VERIFY", True)
    monkeypatch.setattr(replies, "MISMATCHES", [])
    yield
    assert replies.MISMATCHES == [], replies.MISMATCHES


@pytest.fixture(scope="session")
def warehouse() -> SiteView:
    return SiteView.load()


@pytest.fixture(scope="session")
def qr_site() -> SiteView:
    from kctool.resources import resource_path

    return SiteView.load(resource_path("maps", "demo-qr.xmap"))


@pytest.fixture
def sim(warehouse) -> Simulator:
    return Simulator(SimConfig(ready=True, seed=1), site=warehouse)


@pytest.fixture
def cold_sim(warehouse) -> Simulator:
    """As after power-on: manual mode, position not confirmed."""
    return Simulator(SimConfig(seed=1), site=warehouse)


@pytest.fixture
def client(sim) -> CoreClient:
    return CoreClient(sim)


@pytest.fixture
def make_client():
    """CoreClient(sim) for tests that build their own simulator."""
    return CoreClient
