"""This machine's IPv4 addresses (QNetworkInterface), as plain data the doctor can reason about."""

from __future__ import annotations

import ipaddress
from dataclasses import dataclass

from PySide6.QtNetwork import QAbstractSocket, QNetworkInterface


@dataclass(frozen=True)
class LocalAddress:
    ip: str
    prefix: int  # netmask length
    interface: str  # human-readable adapter name
    loopback: bool = False

    @property
    def network(self) -> ipaddress.IPv4Network:
        return ipaddress.ip_network(f"{self.ip}/{self.prefix}", strict=False)  # type: ignore[return-value]

    def __str__(self) -> str:
        return f"{self.ip}/{self.prefix} ({self.interface})"


def local_ipv4() -> list[LocalAddress]:
    """Every IPv4 address of an adapter that is up, loopback last."""
    out: list[LocalAddress] = []
    for iface in QNetworkInterface.allInterfaces():
        flags = iface.flags()
        if not flags & QNetworkInterface.InterfaceFlag.IsUp:
            continue
        loop = bool(flags & QNetworkInterface.InterfaceFlag.IsLoopBack)
        name = iface.humanReadableName() or iface.name()
        for entry in iface.addressEntries():
            ip = entry.ip()
            if ip.protocol() != QAbstractSocket.NetworkLayerProtocol.IPv4Protocol:
                continue
            prefix = entry.prefixLength()
            out.append(LocalAddress(ip.toString(), prefix if 0 <= prefix <= 32 else 32, name, loop))
    out.sort(key=lambda a: a.loopback)
    return out
