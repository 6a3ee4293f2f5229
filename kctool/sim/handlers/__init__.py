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

__all__ = ["Controller", "HANDLERS", "Handler", "Reply", "Request"]
