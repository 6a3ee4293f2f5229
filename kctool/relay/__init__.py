"""A decoding relay between a dispatcher and a vehicle: forwards every datagram unchanged,
decodes and matches what passes, and reports conformance findings. `RelayCore` is sans-I/O;
`UdpRelay` is the socket adapter."""

from kctool.relay.conformance import RULES, Conformance, Finding
from kctool.relay.core import Channel, Pair, Passed, RelayCore, RelaySummary
from kctool.relay.udp import UdpRelay

__all__ = ["RULES", "Channel", "Conformance", "Finding", "Pair", "Passed", "RelayCore", "RelaySummary",
           "UdpRelay"]
