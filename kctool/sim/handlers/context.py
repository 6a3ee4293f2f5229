"""What a command handler may touch: the vehicle, the controller's upload buffers, the
subscription table, and who sent the request."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from kctool.sim.subscriptions import Subscriptions
from kctool.sim.tasks.qr_upload import MAX_F5_PACKET, MAX_F6_PACKET, LongTaskAssembler, SpliceBook
from kctool.sim.vehicle import Vehicle

#: handler(ctx, request body) -> (exec code, reply body or None)
Reply = tuple[int, "dict[str, Any] | None"]


@dataclass
class Controller:
    """Controller-side state that is not the vehicle itself."""

    vehicle: Vehicle
    subscriptions: Subscriptions = field(default_factory=Subscriptions)
    f5: LongTaskAssembler = field(default_factory=lambda: LongTaskAssembler(MAX_F5_PACKET))
    f6: LongTaskAssembler = field(default_factory=lambda: LongTaskAssembler(MAX_F6_PACKET))
    splice: SpliceBook = field(default_factory=SpliceBook)
    #: the last 0xF0 traffic-management flag
    qr_traffic: bool = False
    #: the last dispatch order (0xAE), kept after it ends so order ids keep counting
    order: Any = None
    #: a QR run status shown instead of the task's (0x04 "stand on a tag" after a refused start)
    qr_status_override: int | None = None


class Request:
    """One request being handled (a plain slotted class: one is made per request)."""

    __slots__ = ("controller", "addr", "via", "now", "sequence", "vehicle")

    def __init__(self, controller: Controller, addr: Any, via: Any, now: float, sequence: int) -> None:
        self.controller, self.addr, self.via, self.now, self.sequence = controller, addr, via, now, sequence
        self.vehicle: Vehicle = controller.vehicle
