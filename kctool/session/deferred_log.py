"""Log lines about datagrams, written at once or after the I/O they describe.

The CLI and the GUI log every exchange (session: sent, reply, no reply; simulator: each request
and its exec code) to the rotating support log at DEBUG/INFO. Writing one line — a LogRecord,
the formatter's local time, the handler's rollover check and a write to the file — costs several
times the Python work of the exchange itself, and ~0.15-0.25 ms after 50 ms of idle time (cold
caches, bench/roundtrip.py). Between a request and its reply that is latency every caller pays.

A core logs through a `DeferredLog`. With `defer` off (the default: tests, any adapter that does
not know about it) a line is written at once. An adapter that turns `defer` on calls `flush()`
when the time-critical part is over (the simulator after sending its reply, a client before it
waits for the next datagram, on close); each line keeps the time it was made, so the file reads
as if it had been written at once. At most `LIMIT` lines wait: then they are written anyway.
A kept line's level is looked at when it is written (a line of a level that is off is dropped
then): keeping a line costs a tuple, and nothing else runs on the way. `lazy()` lines keep the
function that makes their text, called only when the line is written.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import Any

#: lines kept at most before `log()` writes them all (an adapter that never flushes loses none)
LIMIT = 100


class DeferredLog:
    __slots__ = ("logger", "defer", "kept")

    def __init__(self, logger: logging.Logger) -> None:
        self.logger = logger
        self.defer = False
        #: the lines waiting for `flush()`, oldest first (time made, level, message or the
        #: function that makes it, its arguments); read it, do not change it
        self.kept: list[tuple[float, int, Any, tuple[Any, ...]]] = []

    def enabled(self, level: int) -> bool:
        return self.logger.isEnabledFor(level)

    def log(self, level: int, msg: str, *args: Any) -> None:
        """`logger.log(level, msg, *args)`, now or at the next `flush()` (with `defer` on: then
        the level is looked at when the line is written, not on the way)."""
        if not self.defer:
            self.logger.log(level, msg, *args)
            return
        kept = self.kept
        kept.append((time.time(), level, msg, args))
        if len(kept) >= LIMIT:
            self.flush()

    def lazy(self, level: int, make: Callable[..., str], *args: Any) -> None:
        """A line whose whole text is `make(*args)`, called only if and when the line is written
        (with `defer` on: at `flush()`): nothing is made for it on the way."""
        if not self.defer:
            if self.logger.isEnabledFor(level):
                self.logger.log(level, "%s", make(*args))
            return
        kept = self.kept
        kept.append((time.time(), level, make, args))
        if len(kept) >= LIMIT:
            self.flush()

    @property
    def pending(self) -> int:
        return len(self.kept)

    def flush_if_older(self, seconds: float) -> None:
        """`flush()` if the oldest kept line is `seconds` old or more."""
        if self.kept and time.time() - self.kept[0][0] >= seconds:
            self.flush()

    def flush(self) -> None:
        """Write the kept lines in order, each with the time it was made."""
        if not self.kept:
            return
        lines, self.kept = self.kept, []
        logger = self.logger
        for created, level, msg, args in lines:
            if not logger.isEnabledFor(level):
                continue
            if callable(msg):  # a lazy() line
                msg, args = "%s", (msg(*args),)
            record = logger.makeRecord(logger.name, level, "(deferred)", 0, msg, args, None)
            record.relativeCreated -= (record.created - created) * 1000.0
            record.created = created
            record.msecs = int((created - int(created)) * 1000) + 0.0
            logger.handle(record)
