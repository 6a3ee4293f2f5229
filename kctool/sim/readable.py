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
from collections.abc import Callable, Iterable, Sequence


def readable_waiter(socks: Sequence[socket.socket]) -> Callable[[float], Iterable[tuple[int, int]]]:
    """A function `wait(timeout_ms) -> [(file descriptor, events), ...]` of the sockets readable
    within `timeout_ms` milliseconds (empty when none became readable): on POSIX the poll
    object's own `poll`, so nothing in Python runs between the wake-up and the caller."""
    poll_cls = getattr(select, "poll", None)
    if poll_cls is not None:
        poller = poll_cls()
        for s in socks:
            poller.register(s.fileno(), select.POLLIN)
        return poller.poll

    fds = [s.fileno() for s in socks]
    sel = select.select

    def wait_select(timeout_ms: float) -> list[tuple[int, int]]:
        return [(fd, 1) for fd in sel(fds, [], [], timeout_ms / 1000.0)[0]]

    return wait_select
