"""Read pcap and pcapng files into UDP datagrams, whatever link layer the capture used.

Our own reader, not dpkt: the two formats are a few block types, we need only UDP over IPv4/IPv6,
and dpkt does not know Linux cooked v2 (SLL2, what ``tcpdump -i any`` writes on current
distributions) nor pcapng's per-interface time resolution in every version. Link types read:

    0    NULL       BSD loopback (host-order family word; macOS/Windows Npcap loopback)
    1    ETHERNET   with 802.1Q / QinQ tags
    12, 14, 101, 228, 229   raw IP (IPv4 or IPv6 by the version nibble)
    108  LOOP       OpenBSD loopback (network-order family word)
    113  LINUX_SLL  Linux cooked v1 (``tcpdump -i any`` on older systems)
    276  LINUX_SLL2 Linux cooked v2

A file that is not a capture, or ends inside a block, raises `InputFileError` naming the byte
offset; packets that are not UDP (ARP, TCP, fragments, other link types) are counted by reason
in `CaptureReader.skipped` and never stop the rest.
"""

from __future__ import annotations

import ipaddress
import struct
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from kctool.errors import InputFileError


@dataclass(frozen=True, slots=True)
class UdpDatagram:
    """One UDP payload with its wall-clock time (seconds since the epoch) and endpoints."""

    time: float
    src: tuple[str, int]
    dst: tuple[str, int]
    payload: bytes
    index: int  # packet number in the file, from 1 (as Wireshark counts)
    comment: str = ""


_ETH_IPV4, _ETH_IPV6, _ETH_VLAN, _ETH_QINQ = 0x0800, 0x86DD, 0x8100, 0x88A8


def _ip_packet(data: bytes) -> tuple[tuple[str, int], tuple[str, int], bytes] | str:
    """(src, dst, payload) of a UDP packet inside IP, or the reason it is not one."""
    if not data:
        return "empty"
    version = data[0] >> 4
    if version == 4:
        if len(data) < 20:
            return "truncated IPv4"
        ihl = (data[0] & 0x0F) * 4
        total = struct.unpack_from("!H", data, 2)[0]
        frag = struct.unpack_from("!H", data, 6)[0]
        proto = data[9]
        if proto != 17:
            return "not UDP"
        if frag & 0x3FFF:
            return "IP fragment"
        src, dst = ipaddress.IPv4Address(data[12:16]), ipaddress.IPv4Address(data[16:20])
        seg = data[ihl:total] if total >= ihl else data[ihl:]
    elif version == 6:
        if len(data) < 40:
            return "truncated IPv6"
        nxt = data[6]
        plen = struct.unpack_from("!H", data, 4)[0]
        src, dst = ipaddress.IPv6Address(data[8:24]), ipaddress.IPv6Address(data[24:40])
        pos, end = 40, 40 + plen
        while nxt in (0, 43, 60):  # hop-by-hop, routing, destination options
            if pos + 2 > len(data):
                return "truncated IPv6"
            nxt, pos = data[pos], pos + 8 + data[pos + 1] * 8
        if nxt == 44:
            return "IP fragment"
        if nxt != 17:
            return "not UDP"
        seg = data[pos:end]
    else:
        return "not IP"
    if len(seg) < 8:
        return "truncated UDP"
    sport, dport, ulen = struct.unpack_from("!HHH", seg, 0)
    payload = seg[8:ulen] if 8 <= ulen <= len(seg) else seg[8:]
    return (str(src), sport), (str(dst), dport), payload


def _ethernet(data: bytes) -> bytes | str:
    if len(data) < 14:
        return "truncated Ethernet"
    etype, pos = struct.unpack_from("!H", data, 12)[0], 14
    while etype in (_ETH_VLAN, _ETH_QINQ) and pos + 4 <= len(data):
        etype, pos = struct.unpack_from("!H", data, pos + 2)[0], pos + 4
    return data[pos:] if etype in (_ETH_IPV4, _ETH_IPV6) else "not IP"


def _family(word: int, data: bytes) -> bytes | str:
    # AF_INET is 2 everywhere; AF_INET6 is 10, 24, 28 or 30 depending on the OS
    return data[4:] if word in (2, 10, 24, 28, 30) else "not IP"


def _link_payload(linktype: int, data: bytes) -> bytes | str:
    if linktype == 1:
        return _ethernet(data)
    if linktype in (12, 14, 101, 228, 229):
        return data
    if linktype == 0:
        if len(data) < 4:
            return "truncated loopback header"
        word = struct.unpack_from("<I", data)[0]
        if word > 0xFFFF:  # written on a big-endian host
            word = struct.unpack_from(">I", data)[0]
        return _family(word, data)
    if linktype == 108:
        return "truncated loopback header" if len(data) < 4 else _family(struct.unpack_from(">I", data)[0], data)
    if linktype == 113:
        if len(data) < 16:
            return "truncated SLL header"
        proto = struct.unpack_from("!H", data, 14)[0]
        return data[16:] if proto in (_ETH_IPV4, _ETH_IPV6) else "not IP"
    if linktype == 276:
        if len(data) < 20:
            return "truncated SLL2 header"
        proto = struct.unpack_from("!H", data, 0)[0]
        return data[20:] if proto in (_ETH_IPV4, _ETH_IPV6) else "not IP"
    return f"link type {linktype} not supported"


class CaptureReader:
    """Iterate a capture's UDP datagrams: ``for dg in CaptureReader(path): …``.

    After iterating, `packets` is the number of packets in the file and `skipped` counts the
    ones that were not UDP, by reason."""

    def __init__(self, path: Path | str) -> None:
        self.path = str(path)
        try:
            self._data = Path(path).read_bytes()
        except OSError as exc:
            raise InputFileError(f"cannot read: {exc.strerror or exc}", path=self.path) from None
        self.packets = 0
        self.skipped: Counter[str] = Counter()
        magic = self._data[:4]
        if magic == b"\x0a\x0d\x0d\x0a":
            self.format = "pcapng"
        elif magic in (b"\xd4\xc3\xb2\xa1", b"\xa1\xb2\xc3\xd4", b"\x4d\x3c\xb2\xa1", b"\xa1\xb2\x3c\x4d"):
            self.format = "pcap"
        else:
            raise InputFileError("not a pcap or pcapng capture (unknown magic number "
                                 f"{magic.hex(' ') or 'in an empty file'} at byte 0)", path=self.path)

    def _err(self, offset: int, what: str) -> InputFileError:
        return InputFileError(f"byte {offset}: {what}", path=self.path)

    def __iter__(self) -> Iterator[UdpDatagram]:
        self.packets = 0
        self.skipped.clear()
        raw = self._pcap() if self.format == "pcap" else self._pcapng()
        for t, linktype, frame, comment in raw:
            self.packets += 1
            inner = _link_payload(linktype, frame)
            if isinstance(inner, str):
                self.skipped[inner] += 1
                continue
            got = _ip_packet(inner)
            if isinstance(got, str):
                self.skipped[got] += 1
                continue
            src, dst, payload = got
            yield UdpDatagram(t, src, dst, payload, self.packets, comment)

    def _pcap(self) -> Iterator[tuple[float, int, bytes, str]]:
        d = self._data
        if len(d) < 24:
            raise self._err(len(d), "the pcap file header is cut short")
        e = "<" if d[:4] in (b"\xd4\xc3\xb2\xa1", b"\x4d\x3c\xb2\xa1") else ">"
        nano = d[:4] in (b"\x4d\x3c\xb2\xa1", b"\xa1\xb2\x3c\x4d")
        linktype = struct.unpack_from(e + "I", d, 20)[0] & 0x0FFFFFFF
        div = 1e9 if nano else 1e6
        pos = 24
        while pos < len(d):
            if pos + 16 > len(d):
                raise self._err(pos, f"the file ends inside a packet header (packet {self.packets + 1})")
            sec, frac, incl, _orig = struct.unpack_from(e + "IIII", d, pos)
            if pos + 16 + incl > len(d):
                raise self._err(pos, f"packet {self.packets + 1} says {incl} bytes, the file ends first")
            yield sec + frac / div, linktype, d[pos + 16: pos + 16 + incl], ""
            pos += 16 + incl

    def _pcapng(self) -> Iterator[tuple[float, int, bytes, str]]:
        d = self._data
        pos, e = 0, "<"
        ifaces: list[tuple[int, float]] = []  # (linktype, seconds per tick)
        while pos < len(d):
            if pos + 12 > len(d):
                raise self._err(pos, "the file ends inside a block header")
            if d[pos:pos + 4] == b"\x0a\x0d\x0d\x0a":
                bom = d[pos + 8:pos + 12]
                e = "<" if bom == b"\x4d\x3c\x2b\x1a" else ">"
                ifaces = []
            kind, length = struct.unpack_from(e + "II", d, pos)
            if length < 12 or length % 4 or pos + length > len(d):
                raise self._err(pos, f"block of type 0x{kind:X} says {length} bytes, which does not fit the file")
            body = d[pos + 8: pos + length - 4]
            try:
                yield from self._block(kind, body, e, ifaces, pos)
            except struct.error:
                raise self._err(pos, f"block of type 0x{kind:X} is too short for its fields") from None
            pos += length

    def _block(self, kind: int, body: bytes, e: str, ifaces: list, pos: int) -> Iterator[tuple[float, int, bytes, str]]:
        """One pcapng block: an interface is remembered, a packet yielded, anything else skipped."""
        if kind == 1:  # interface description
            linktype = struct.unpack_from(e + "H", body, 0)[0]
            res = 1e-6
            for code, val in _options(body[8:], e):
                if code == 9 and val:
                    r = val[0]
                    res = 2.0 ** -(r & 0x7F) if r & 0x80 else 10.0 ** -r
            ifaces.append((linktype, res))
            return
        if kind not in (6, 3):
            return
        if kind == 6:  # enhanced packet block
            iface, hi, lo, incl = struct.unpack_from(e + "IIII", body, 0)
            frame, opts = body[20:20 + incl], body[20 + ((incl + 3) & ~3):]
        else:  # simple packet block: no time stamp, interface 0
            iface, hi, lo = 0, 0, 0
            orig = struct.unpack_from(e + "I", body, 0)[0]
            frame, opts = body[4:4 + orig], b""
        if iface >= len(ifaces):
            raise self._err(pos, f"packet refers to interface {iface}, which no block described")
        linktype, res = ifaces[iface]
        comment = next((v.decode("utf-8", "replace") for c, v in _options(opts, e) if c == 1), "")
        yield ((hi << 32) | lo) * res, linktype, frame, comment


def _options(data: bytes, e: str) -> Iterator[tuple[int, bytes]]:
    pos = 0
    while pos + 4 <= len(data):
        code, n = struct.unpack_from(e + "HH", data, pos)
        if code == 0:
            return
        yield code, data[pos + 4: pos + 4 + n]
        pos += 4 + ((n + 3) & ~3)
