"""A datagram the simulator wants sent."""

from __future__ import annotations

from typing import Any, NamedTuple


class Outgoing(NamedTuple):
    """`data` to `addr`, sent from local endpoint `via` (the port the request came in on;
    None: the adapter's first socket). A named tuple: one is made per reply, and a tuple is
    the cheapest immutable record Python builds."""

    data: bytes
    addr: Any
    via: Any = None
