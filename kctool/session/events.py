"""What the session core reports. Adapters turn these into return values, futures or Qt signals."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from kctool.protocol import Packet
from kctool.protocol.registry import Command
from kctool.session.profile import Endpoint


class ExchangeState(enum.Enum):
    QUEUED = "queued"  # waiting for its pacing slot
    IN_FLIGHT = "in flight"
    ANSWERED = "answered"
    TIMED_OUT = "timed out"
    CANCELLED = "cancelled"


@dataclass(eq=False, slots=True)
class Exchange:
    """One request and what became of it. Ends in exactly one `ReplyReceived`, `TimedOut` or
    `Cancelled` event."""

    id: int
    command: Command
    body: dict[str, Any]
    endpoint: Endpoint
    sequence: int
    datagram: bytes
    created: float
    timeout: float  # seconds per attempt
    retries: int  # attempts left after the first
    tag: Any = None  # the caller's own data
    state: ExchangeState = ExchangeState.QUEUED
    attempts: int = 0
    first_sent: float | None = None
    last_sent: float | None = None
    reply: Packet | None = None
    rtt: float | None = None  # seconds, from the last attempt's send to its reply
    #: how a reply is matched: (peer address tuple, sequence, command code), built once
    key: tuple = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.key = (self.endpoint.addr, self.sequence, self.command.code)

    @property
    def done(self) -> bool:
        return self.state in (ExchangeState.ANSWERED, ExchangeState.TIMED_OUT, ExchangeState.CANCELLED)


# The three events of every exchange are named tuples: immutable like the frozen dataclasses
# below, and made in one C call instead of a field-by-field __init__ (bench/roundtrip.py: the
# session's Python per exchange runs cold after the 50 ms pacing gap).

class DatagramSent(NamedTuple):
    """A datagram left (traffic log)."""

    data: bytes
    addr: tuple[str, int]
    time: float
    exchange: Exchange | None
    attempt: int = 1


class DatagramReceived(NamedTuple):
    """A datagram arrived, whatever it was (traffic log); `packet` is its decoding."""

    data: bytes
    addr: tuple[str, int]
    time: float
    packet: Packet
    exchange: Exchange | None


class ReplyReceived(NamedTuple):
    exchange: Exchange
    packet: Packet
    rtt: float


@dataclass(frozen=True)
class TimedOut:
    exchange: Exchange


@dataclass(frozen=True)
class Retrying:
    exchange: Exchange
    attempt: int  # the attempt about to go out (2, 3 …)


@dataclass(frozen=True)
class Cancelled:
    exchange: Exchange


@dataclass(frozen=True)
class LateReply:
    """A reply to an exchange that had already timed out: reported, never matched."""

    exchange: Exchange
    packet: Packet


@dataclass(frozen=True)
class DuplicateReply:
    """A second reply to an exchange already answered."""

    exchange: Exchange
    packet: Packet


@dataclass(frozen=True)
class UnmatchedReply:
    """A well-formed reply that fits no request we made (wrong sequence, command or peer)."""

    packet: Packet
    addr: tuple[str, int]
    reason: str


@dataclass(frozen=True)
class Pushed:
    """A reply pushed by a subscription (0xB1)."""

    subscription: "Subscription"
    packet: Packet


@dataclass(frozen=True)
class BadDatagram:
    """Bytes that are not a reply we can use (garbage, a request, errors in the header)."""

    data: bytes
    addr: tuple[str, int]
    packet: Packet
    reason: str


@dataclass(frozen=True)
class SubscriptionChanged:
    subscription: "Subscription"
    what: str  # "requested", "confirmed", "renewing", "refused", "expired", "cancelled"
    detail: str = ""


@dataclass(eq=False)
class Subscription:
    """An active 0xB1 subscription, renewed before its duration runs out until cancelled."""

    id: int
    uuid: str
    endpoint: Endpoint
    items: tuple[tuple[int, int, int], ...]  # (command code, interval ms, duration ms)
    renew_at: float = 0.0
    expires_at: float = 0.0
    active: bool = True
    confirmed: bool = False
    pushes: int = 0
    last_push: float | None = None
    tag: Any = None

    @property
    def commands(self) -> frozenset[int]:
        return frozenset(c for c, _, _ in self.items)

    @property
    def duration(self) -> float:
        return min(d for _, _, d in self.items) / 1000.0


Event = (DatagramSent | DatagramReceived | ReplyReceived | TimedOut | Retrying | Cancelled | LateReply
         | DuplicateReply | UnmatchedReply | Pushed | BadDatagram | SubscriptionChanged)
