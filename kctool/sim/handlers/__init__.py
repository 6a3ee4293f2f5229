"""Command handlers, a module per service group, a small function per command.

A handler takes the `Request` and the decoded request body and returns
``(exec_code, reply_body)``; the core encodes the reply with the codec.
"""

from __future__ import annotations

from collections.abc import Callable

from kctool.sim.handlers import dispatch, laser, magnetic, qr, traffic, variables
from kctool.sim.handlers.context import Controller, Reply, Request

Handler = Callable[[Request, dict], Reply]

HANDLERS: dict[int, Handler] = {
    **variables.HANDLERS, **laser.HANDLERS, **qr.HANDLERS, **magnetic.HANDLERS, **dispatch.HANDLERS,
    **traffic.HANDLERS,
}

#: the status reports (kctool.sim.guard.REPORTS) a simulator may answer from the bytes made for
#: the current state (kctool/sim/replies.py): the reply fields a standing vehicle's clock still
#: moves, and the function their handler takes them from. 0xAF is made afresh every time: its
#: battery values sit behind tables of varying length.
LIVE: dict[int, tuple[tuple[str, ...], Callable | None]] = {
    0x15: ((), None), 0x17: (laser.RUN_STATUS_LIVE, laser.run_status_live), 0x1D: ((), None), 0x70: ((), None),
    0xB0: ((), None), 0xE2: ((), None), 0xF2: ((), None), 0xF8: ((), None),
}

__all__ = ["Controller", "HANDLERS", "Handler", "LIVE", "Reply", "Request"]
