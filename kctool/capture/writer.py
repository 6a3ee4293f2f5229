"""pcap and pcapng writers: every datagram as IPv4/UDP inside a synthesised Ethernet frame.

The formats are small and fixed, so writing is ours (no dependency): classic pcap
(microsecond time stamps, LINKTYPE_ETHERNET) and pcapng (one Section Header, one Interface
Description with nanosecond resolution, one Enhanced Packet Block per datagram whose
``opt_comment`` carries kctool's one-line summary). MAC addresses are derived from the IPv4
addresses (``02:00:a.b.c.d``, locally administered) so Wireshark's conversations read right.

Files are written atomically (`kctool.fileio.atomic_open`): into a temporary file beside the
target, renamed over it on `close()`; a writer abandoned by an exception (`with` block) leaves
the old file untouched.
"""

from __future__ import annotations

import ipaddress
import struct
from pathlib import Path
from typing import BinaryIO

from kctool.errors import KctoolError
from kctool.fileio import atomic_open

LINKTYPE_ETHERNET = 1
_ETHERTYPE_IPV4 = 0x0800
_UDP = 17
_SNAPLEN = 0x40000


def _mac(ip: str) -> bytes:
    return b"\x02\x00" + _ip4(ip)


def _ip4(ip: str) -> bytes:
    try:
        return ipaddress.IPv4Address(ip).packed
    except ValueError:
        raise KctoolError(f"{ip!r}: captures are written as IPv4; this is not an IPv4 address") from None


def _checksum(data: bytes) -> int:
    if len(data) % 2:
        data += b"\0"
    s = sum(struct.unpack(f"!{len(data) // 2}H", data))
    while s >> 16:
        s = (s & 0xFFFF) + (s >> 16)
    return ~s & 0xFFFF


def frame(src: tuple[str, int], dst: tuple[str, int], payload: bytes, ident: int = 0) -> bytes:
    """An Ethernet/IPv4/UDP frame carrying `payload` from `src` to `dst` (checksums filled in)."""
    s_ip, d_ip = _ip4(src[0]), _ip4(dst[0])
    udp_len = 8 + len(payload)
    pseudo = s_ip + d_ip + struct.pack("!BBH", 0, _UDP, udp_len)
    udp = struct.pack("!HHHH", src[1], dst[1], udp_len, 0) + payload
    csum = _checksum(pseudo + udp) or 0xFFFF
    udp = udp[:6] + struct.pack("!H", csum) + udp[8:]
    ip = struct.pack("!BBHHHBBH4s4s", 0x45, 0, 20 + udp_len, ident & 0xFFFF, 0x4000, 64, _UDP, 0, s_ip, d_ip)
    ip = ip[:10] + struct.pack("!H", _checksum(ip)) + ip[12:]
    eth = _mac(dst[0]) + _mac(src[0]) + struct.pack("!H", _ETHERTYPE_IPV4)
    return eth + ip + udp


class _Aborted(Exception):
    """Thrown into the atomic file's block to drop the half-written capture."""


class _AtomicFile:
    """A capture streamed into `kctool.fileio.atomic_open` across the writer's calls."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        self._cm = atomic_open(self.path, "wb")
        self.f: BinaryIO = self._cm.__enter__()

    def commit(self) -> None:
        self._cm.__exit__(None, None, None)

    def abort(self) -> None:
        err = _Aborted()
        try:
            self._cm.__exit__(_Aborted, err, None)
        except _Aborted:
            pass


class CaptureWriter:
    """Base: ``write(t, src, dst, payload, comment)``; `t` is wall-clock seconds (``time.time()``)."""

    def __init__(self, path: Path | str) -> None:
        self._file = _AtomicFile(path)
        self.path = self._file.path
        self.count = 0
        self._closed = False
        self._start()

    def _start(self) -> None:  # pragma: no cover - overridden
        raise NotImplementedError

    def write(self, t: float, src: tuple[str, int], dst: tuple[str, int], payload: bytes,
              comment: str = "") -> None:
        self._packet(t, frame(src, dst, payload, self.count), comment)
        self.count += 1

    def _packet(self, t: float, data: bytes, comment: str) -> None:  # pragma: no cover
        raise NotImplementedError

    def flush(self) -> None:
        self._file.f.flush()

    def close(self) -> None:
        """Finish the file and put it in place."""
        if not self._closed:
            self._closed = True
            self._file.commit()

    def abort(self) -> None:
        if not self._closed:
            self._closed = True
            self._file.abort()

    def __enter__(self) -> "CaptureWriter":
        return self

    def __exit__(self, exc_type, *exc) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()


class PcapWriter(CaptureWriter):
    """Classic pcap, little-endian, microsecond time stamps (no comments: the format has none)."""

    def _start(self) -> None:
        self._file.f.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, _SNAPLEN, LINKTYPE_ETHERNET))

    def _packet(self, t: float, data: bytes, comment: str) -> None:
        us = round(t * 1_000_000)
        self._file.f.write(struct.pack("<IIII", us // 1_000_000, us % 1_000_000, len(data), len(data)) + data)


def _pad4(b: bytes) -> bytes:
    return b + bytes(-len(b) % 4)


def _option(code: int, value: bytes) -> bytes:
    return struct.pack("<HH", code, len(value)) + _pad4(value)


def _block(kind: int, body: bytes) -> bytes:
    n = 12 + len(body)
    return struct.pack("<II", kind, n) + body + struct.pack("<I", n)


class PcapngWriter(CaptureWriter):
    """pcapng: nanosecond time stamps, each packet commented with its summary."""

    def _start(self) -> None:
        shb_opts = _option(4, b"kctool") + _option(0, b"")  # shb_userappl
        self._file.f.write(_block(0x0A0D0D0A, struct.pack("<IHHq", 0x1A2B3C4D, 1, 0, -1) + shb_opts))
        idb_opts = _option(2, b"kctool") + _option(9, bytes([9])) + _option(0, b"")  # if_name, if_tsresol=ns
        self._file.f.write(_block(1, struct.pack("<HHI", LINKTYPE_ETHERNET, 0, _SNAPLEN) + idb_opts))

    def _packet(self, t: float, data: bytes, comment: str) -> None:
        ns = round(t * 1_000_000_000)
        body = struct.pack("<IIIII", 0, ns >> 32, ns & 0xFFFFFFFF, len(data), len(data)) + _pad4(data)
        if comment:
            body += _option(1, comment.encode("utf-8")) + _option(0, b"")
        self._file.f.write(_block(6, body))


def open_writer(path: Path | str, fmt: str | None = None) -> CaptureWriter:
    """A writer for `path`: pcapng unless `fmt` is "pcap" or the name ends in .pcap."""
    if fmt is None:
        fmt = "pcap" if str(path).lower().endswith(".pcap") else "pcapng"
    if fmt not in ("pcap", "pcapng"):
        raise KctoolError(f"capture format {fmt!r}: pcap or pcapng")
    try:
        return PcapWriter(path) if fmt == "pcap" else PcapngWriter(path)
    except OSError as exc:
        raise KctoolError(f"{path}: cannot write: {exc.strerror or exc}") from None
