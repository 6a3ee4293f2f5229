"""Waiting for the first of a few sockets to become readable, with as little Python as possible
between the kernel's wake-up and the caller's `recvfrom`.

`selectors.DefaultSelector.select()` builds a key object list in Python on every return; on a
simulator woken once per 50 ms request that wrapper is a measurable part of the reply time
(bench/roundtrip.py). `select.poll` (POSIX) returns file descriptors straight from C; where it
does not exist (Windows) `select.select` does the same job for sockets.
"""

from __future__ import annotations

import select
import socket
from collections.abc import Callable, Sequence


def readable_waiter(socks: Sequence[socket.socket]) -> Callable[[float], list[int]]:
    """A function `wait(timeout_s) -> [file descriptor, ...]` of the sockets readable within
    `timeout_s` seconds (an empty list when none became readable)."""
    poll_cls = getattr(select, "poll", None)
    if poll_cls is not None:
        poller = poll_cls()
        for s in socks:
            poller.register(s.fileno(), select.POLLIN)
        poll = poller.poll

        def wait(timeout: float) -> list[int]:
            return [fd for fd, _ in poll(timeout * 1000.0)]

        return wait

    fds = [s.fileno() for s in socks]
    sel = select.select

    def wait_select(timeout: float) -> list[int]:
        return sel(fds, [], [], timeout)[0]

    return wait_select
