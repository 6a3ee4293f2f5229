"""The simulator's UDP adapter: what it waits on, and that a request's log line is written only
after its reply has left (formatting and writing a line costs more than answering)."""

from __future__ import annotations

import logging
import select
import socket
import threading

import pytest

from kctool import protocol as p
from kctool.sim import SimConfig, SimServer
from kctool.sim import readable as readable_mod
from kctool.sim.readable import readable_waiter


@pytest.fixture(params=["poll", "select"])
def waiter_kind(request, monkeypatch):
    if request.param == "select":
        monkeypatch.delattr(readable_mod.select, "poll", raising=False)  # as on Windows
    elif not hasattr(select, "poll"):
        pytest.skip("no select.poll here")
    return request.param


def test_readable_waiter_reports_the_sockets_with_data_and_nothing_on_timeout(waiter_kind):
    a, b = socket.socket(socket.AF_INET, socket.SOCK_DGRAM), socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        for s in (a, b):
            s.bind(("127.0.0.1", 0))
        waiter = readable_waiter([a, b])

        def wait(timeout_ms: float) -> list[int]:  # the descriptors of (fd, events) pairs
            return [fd for fd, _ in waiter(timeout_ms)]

        assert wait(10) == []
        sender.sendto(b"x", b.getsockname())
        assert wait(1000) == [b.fileno()]
        sender.sendto(b"y", a.getsockname())
        assert sorted(wait(1000)) == sorted([a.fileno(), b.fileno()])
        b.recvfrom(16)
        assert wait(1000) == [a.fileno()]
    finally:
        for s in (a, b, sender):
            s.close()


def test_server_answers_on_both_ports_with_either_waiter(waiter_kind):
    with SimServer(SimConfig(ready=True), ports=[0, 0]) as server:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as c:
            c.settimeout(2.0)
            for i, addr in enumerate(server.addresses, 1):
                c.sendto(p.encode_request(0x17, sequence=i), addr)
                data, src = c.recvfrom(2048)
                assert src == addr and p.decode(data).header["sequence"] == i


class _SeesReply(logging.Handler):
    """On the simulator's 'accepted' line, looks whether the reply is already waiting at the
    client (which reads only after this handler has looked)."""

    def __init__(self, client: socket.socket) -> None:
        super().__init__(logging.INFO)
        self.client = client
        self.seen: list[bool] = []
        self.looked = threading.Event()

    def emit(self, record: logging.LogRecord) -> None:
        if "accepted, reply exec" in record.getMessage():
            r, _, _ = select.select([self.client], [], [], 0)
            self.seen.append(bool(r))
            self.looked.set()


def test_the_log_line_of_a_request_is_written_after_its_reply_has_gone():
    sim_log = logging.getLogger("kctool.sim")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as client:
        client.bind(("127.0.0.1", 0))
        client.settimeout(2.0)
        handler = _SeesReply(client)
        old_level = sim_log.level
        sim_log.addHandler(handler)
        sim_log.setLevel(logging.INFO)
        try:
            with SimServer(SimConfig(ready=True), ports=[0]) as server:
                for seq in range(1, 6):
                    handler.looked.clear()
                    client.sendto(p.encode_request(0x17, sequence=seq), server.addresses[0])
                    assert handler.looked.wait(2.0), "the request was logged"
                    data, _ = client.recvfrom(2048)
                    assert p.decode(data).header["sequence"] == seq
        finally:
            sim_log.removeHandler(handler)
            sim_log.setLevel(old_level)
    assert handler.seen == [True] * 5  # every line written, each after its reply was there
