"""Record a session's datagrams as they pass (``kctool send/poll --pcap OUT``).

`SessionRecorder.on_event` takes the session core's events; every `DatagramSent` and
`DatagramReceived` is written with the wall-clock time it was seen and the real endpoints
(the local address is the one the OS routes to the peer when the socket is bound to any).
"""

from __future__ import annotations

import socket
import time
from collections.abc import Callable
from pathlib import Path

from kctool.capture.exchanges import ExchangeMatcher
from kctool.capture.writer import CaptureWriter, open_writer
from kctool.session.events import DatagramReceived, DatagramSent


def route_address(local: tuple[str, int], peer: tuple[str, int]) -> tuple[str, int]:
    """`local` with 0.0.0.0 replaced by the address the OS would send to `peer` from."""
    if local[0] not in ("0.0.0.0", ""):
        return local[:2]
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.connect(peer)  # no datagram is sent: this only asks the routing table
            return s.getsockname()[0], local[1]
    except OSError:
        return "127.0.0.1", local[1]


class SessionRecorder:
    def __init__(self, path: Path | str, local: Callable[[], tuple[str, int]], *, fmt: str | None = None,
                 clock: Callable[[], float] = time.time, lang: str = "en") -> None:
        self.writer: CaptureWriter = open_writer(path, fmt)
        self._local = local
        self.clock = clock
        self.lang = lang
        self._matcher = ExchangeMatcher()  # only for the comments (0x02 replies need their request)
        self._routes: dict[tuple, tuple[str, int]] = {}

    def _me(self, peer: tuple[str, int]) -> tuple[str, int]:
        local = self._local()
        key = (local, peer)
        got = self._routes.get(key)
        if got is None:
            got = self._routes[key] = route_address(local, peer)
        return got

    def on_event(self, ev) -> None:
        if isinstance(ev, DatagramSent):
            src, dst = self._me(ev.addr), ev.addr
        elif isinstance(ev, DatagramReceived):
            src, dst = ev.addr, self._me(ev.addr)
        else:
            return
        t = self.clock()
        rec = self._matcher.feed(t, src, dst, ev.data)
        self.writer.write(t, src, dst, ev.data, rec.summary(self.lang) if rec is not None else "")

    def close(self) -> None:
        self.writer.close()

    def abort(self) -> None:
        self.writer.abort()
