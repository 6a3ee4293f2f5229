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
"""

from __future__ import annotations

import logging
import time
from typing import Any

#: lines kept at most before `log()` writes them all (an adapter that never flushes loses none)
LIMIT = 100


class DeferredLog:
    __slots__ = ("logger", "defer", "_lines")

    def __init__(self, logger: logging.Logger) -> None:
        self.logger = logger
        self.defer = False
        self._lines: list[tuple[float, int, str, tuple[Any, ...]]] = []

    def enabled(self, level: int) -> bool:
        return self.logger.isEnabledFor(level)

    def log(self, level: int, msg: str, *args: Any) -> None:
        """`logger.log(level, msg, *args)`, now or at the next `flush()` (with `defer` on)."""
        logger = self.logger
        if not logger.isEnabledFor(level):
            return
        if not self.defer:
            logger.log(level, msg, *args)
            return
        self._lines.append((time.time(), level, msg, args))
        if len(self._lines) >= LIMIT:
            self.flush()

    @property
    def pending(self) -> int:
        return len(self._lines)

    def flush_if_older(self, seconds: float) -> None:
        """`flush()` if the oldest kept line is `seconds` old or more."""
        if self._lines and time.time() - self._lines[0][0] >= seconds:
            self.flush()

    def flush(self) -> None:
        """Write the kept lines in order, each with the time it was made."""
        if not self._lines:
            return
        lines, self._lines = self._lines, []
        logger = self.logger
        for created, level, msg, args in lines:
            record = logger.makeRecord(logger.name, level, "(deferred)", 0, msg, args, None)
            record.relativeCreated -= (record.created - created) * 1000.0
            record.created = created
            record.msecs = int((created - int(created)) * 1000) + 0.0
            logger.handle(record)
