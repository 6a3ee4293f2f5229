"""A datagram the simulator wants sent."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Outgoing:
    """`data` to `addr`, sent from local endpoint `via` (the port the request came in on;
    None: the adapter's first socket)."""

    data: bytes
    addr: Any
    via: Any = None
