"""Host names to addresses, once, so replies can be matched by the peer address they come from."""

from __future__ import annotations

import socket
from dataclasses import replace

from kctool.errors import KctoolError
from kctool.session.profile import ConnectionProfile, Endpoint


class ResolveError(KctoolError):
    pass


def resolve_host(host: str) -> str:
    try:
        infos = socket.getaddrinfo(host, None, socket.AF_INET, socket.SOCK_DGRAM)
    except socket.gaierror as exc:
        raise ResolveError(f"cannot resolve host {host!r}: {exc.strerror}") from None
    return infos[0][4][0]


def resolved(profile: ConnectionProfile) -> ConnectionProfile:
    """The same profile with every endpoint's host as an IPv4 address."""
    cache: dict[str, str] = {}
    eps = {}
    for group, ep in profile.endpoints.items():
        if ep.host not in cache:
            cache[ep.host] = resolve_host(ep.host)
        eps[group] = Endpoint(cache[ep.host], ep.port)
    return replace(profile, endpoints=eps)


def open_socket(profile: ConnectionProfile) -> socket.socket:
    """A UDP socket bound to the profile's local adapter (any, by default), port chosen by the OS."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind((profile.bind_address or "", 0))
    except OSError as exc:
        sock.close()
        raise ResolveError(f"cannot bind to local address {profile.bind_address!r}: {exc.strerror}") from None
    return sock
