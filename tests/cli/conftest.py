"""Fixtures for CLI tests: the real simulator on loopback, a peer that answers badly, and the
support log kept in a temporary folder."""

from __future__ import annotations

import socket
import threading

import pytest

from kctool import protocol as p


@pytest.fixture(autouse=True)
def _logs_in_tmp(tmp_path, monkeypatch):
    monkeypatch.setenv("KCTOOL_LOG_DIR", str(tmp_path / "logs"))


@pytest.fixture
def sim_server():
    from kctool.sim import SimConfig, SimServer

    server = SimServer(SimConfig(ready=True), host="127.0.0.1", ports=[0]).start()
    yield server
    server.stop()


class BadPeer:
    """Answers every request on loopback with `reply(request_bytes)` (default: a 0x17 reply whose
    data_length says 188 while only 100 bytes arrive)."""

    def __init__(self, reply=None) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.reply = reply or self.short_reply
        self.received: list[bytes] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    @staticmethod
    def short_reply(request: bytes) -> bytes:
        h = p.decode(request).header
        full = p.encode_reply(h["command"], {}, sequence=h["sequence"])
        return full[:p.HEADER_SIZE + 100]

    def _serve(self) -> None:
        while not self._stop.is_set():
            try:
                data, addr = self.sock.recvfrom(65535)
            except (TimeoutError, OSError):
                continue
            self.received.append(data)
            self.sock.sendto(self.reply(data), addr)

    def close(self) -> None:
        self._stop.set()
        self._thread.join(2)
        self.sock.close()


@pytest.fixture
def bad_peer():
    peer = BadPeer()
    yield peer
    peer.close()
