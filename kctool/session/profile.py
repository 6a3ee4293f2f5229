"""Where a vehicle's commands go: a host:port per service group, the auth code and timing.

Field vehicles split one vehicle into two units (supplement): the navigation unit at
x.x.x.178:17804 for laser navigation, the logic unit at x.x.x.200:17800 for QR, magnetic and
variables. So a profile maps every `ServiceGroup` to its own endpoint; by default all groups
go to one host on 17800, as the spec says.
"""

from __future__ import annotations

import ipaddress
from dataclasses import dataclass, field, replace
from typing import Any

from kctool.errors import LocalProtocolError
from kctool.protocol import SPEC_AUTH_CODE
from kctool.protocol.registry import Command, ServiceGroup

DEFAULT_PORT = 17800
NAVIGATION_PORT = 17804  # later edition: laser/QR navigation unit
MIN_PACING_MS, MAX_PACING_MS = 50, 500  # spec §2: the controller supports 50-500 ms


@dataclass(frozen=True)
class Endpoint:
    host: str
    port: int = DEFAULT_PORT

    def __post_init__(self) -> None:
        if not 0 < self.port < 65536:
            raise LocalProtocolError(f"port {self.port} is out of range 1..65535")
        if not self.host:
            raise LocalProtocolError("empty host name")
        #: (host, port), built once: the session keys its lanes, pacing slots and exchanges by it
        #: (a plain attribute, not a property: read on every exchange)
        object.__setattr__(self, "addr", (self.host, self.port))
        object.__setattr__(self, "_hash", hash(self.addr))

    def __hash__(self) -> int:
        return self._hash

    def __str__(self) -> str:
        return f"{self.host}:{self.port}"

    @classmethod
    def parse(cls, text: str, default_port: int = DEFAULT_PORT) -> "Endpoint":
        """``"192.168.100.178:17804"``, ``"host"`` (default port) or ``"[::1]:17800"``."""
        t = text.strip()
        host, port = t, default_port
        if t.startswith("["):
            host, _, rest = t[1:].partition("]")
            if rest.startswith(":"):
                port = _port(rest[1:], text)
        elif t.count(":") == 1:
            host, p = t.split(":")
            port = _port(p, text)
        return cls(host, port)


def _port(p: str, text: str) -> int:
    try:
        return int(p)
    except ValueError:
        raise LocalProtocolError(f"{text!r}: port {p!r} is not a number") from None


@dataclass(frozen=True)
class ConnectionProfile:
    """Everything needed to talk to one vehicle."""

    name: str = "vehicle"
    auth_code: bytes = SPEC_AUTH_CODE
    endpoints: dict[ServiceGroup, Endpoint] = field(default_factory=dict)
    pacing_ms: int = 100
    timeout_ms: int = 1000
    read_retries: int = 2  # automatic retries for read-only queries
    bind_address: str | None = None  # local adapter to send from; None = any
    site: str = ""

    def __post_init__(self) -> None:
        if len(self.auth_code) != 16:
            raise LocalProtocolError(f"auth code is {len(self.auth_code)} bytes; it must be exactly 16")
        if not MIN_PACING_MS <= self.pacing_ms <= MAX_PACING_MS:
            raise LocalProtocolError(f"pacing {self.pacing_ms} ms is outside the controller's "
                                     f"{MIN_PACING_MS}-{MAX_PACING_MS} ms (spec §2)")
        if self.timeout_ms <= 0:
            raise LocalProtocolError(f"timeout {self.timeout_ms} ms must be positive")
        missing = [g for g in ServiceGroup if g not in self.endpoints]
        if missing:
            raise LocalProtocolError("no endpoint for " + ", ".join(g.en for g in missing))
        if self.bind_address:
            try:
                ipaddress.ip_address(self.bind_address)
            except ValueError:
                raise LocalProtocolError(f"bind address {self.bind_address!r} is not an IP address") from None

    @classmethod
    def single(cls, host: str, port: int = DEFAULT_PORT, **kw: Any) -> "ConnectionProfile":
        """All command groups on one host and port (the spec's layout)."""
        ep = Endpoint(host, port)
        return cls(endpoints={g: ep for g in ServiceGroup}, **kw)

    @classmethod
    def split_units(cls, navigation_host: str, logic_host: str, **kw: Any) -> "ConnectionProfile":
        """The field layout: laser on the navigation unit :17804, the rest on the logic unit :17800."""
        nav, logic = Endpoint(navigation_host, NAVIGATION_PORT), Endpoint(logic_host, DEFAULT_PORT)
        eps = {g: logic for g in ServiceGroup}
        eps[ServiceGroup.LASER] = nav
        eps[ServiceGroup.DISPATCH] = nav
        return cls(endpoints=eps, **kw)

    def endpoint_for(self, command: Command) -> Endpoint:
        return self.endpoints[command.group]

    def with_endpoint(self, group: ServiceGroup, endpoint: Endpoint) -> "ConnectionProfile":
        return replace(self, endpoints={**self.endpoints, group: endpoint})

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name, "site": self.site, "auth_code": self.auth_code.hex(),
            "endpoints": {g.key: str(ep) for g, ep in self.endpoints.items()},
            "pacing_ms": self.pacing_ms, "timeout_ms": self.timeout_ms, "read_retries": self.read_retries,
            "bind_address": self.bind_address,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ConnectionProfile":
        groups = {g.key: g for g in ServiceGroup}
        try:
            auth = bytes.fromhex(d.get("auth_code", SPEC_AUTH_CODE.hex()))
        except ValueError:
            raise LocalProtocolError("auth_code is not hex") from None
        eps = {}
        for key, text in (d.get("endpoints") or {}).items():
            if key not in groups:
                raise LocalProtocolError(f"unknown command group {key!r} in profile")
            eps[groups[key]] = Endpoint.parse(text)
        if len(eps) < len(groups) and eps:
            first = next(iter(eps.values()))
            for g in ServiceGroup:
                eps.setdefault(g, first)
        return cls(name=d.get("name", "vehicle"), site=d.get("site", ""), auth_code=auth, endpoints=eps,
                   pacing_ms=int(d.get("pacing_ms", 100)), timeout_ms=int(d.get("timeout_ms", 1000)),
                   read_retries=int(d.get("read_retries", 2)), bind_address=d.get("bind_address"))
