"""Property tests: whatever the bytes, reading a capture ends in records or one named error;
whatever the datagrams, what we write reads back the same."""

from __future__ import annotations

import struct
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool.capture import CaptureReader, load_capture, open_writer
from kctool.errors import InputFileError

ips = st.tuples(*[st.integers(0, 255)] * 4).map(lambda t: ".".join(map(str, t)))
ports = st.integers(1, 65535)
datagram = st.tuples(st.floats(0, 4e9, allow_nan=False), ips, ports, ips, ports, st.binary(max_size=600),
                     st.text(max_size=40))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(datagram, max_size=8), st.sampled_from(["x.pcapng", "x.pcap"]))
def test_written_datagrams_read_back_exactly(items, name):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / name
        with open_writer(path) as w:
            for t, sip, sp, dip, dp, data, comment in items:
                w.write(t, (sip, sp), (dip, dp), data, comment)
        got = list(CaptureReader(path))
    assert [(g.src, g.dst, g.payload) for g in got] == [((s, sp), (d, dp), data) for _, s, sp, d, dp, data, _ in items]
    # pcap keeps microseconds (half a µs of rounding), pcapng nanoseconds; then a float of seconds
    # since 1970, good to about 0.5 µs in this century
    assert all(abs(g.time - it[0]) <= 1.0e-6 for g, it in zip(got, items))
    if name.endswith("pcapng"):
        assert [g.comment for g in got] == [it[6] for it in items]


def _pcapng_prefix() -> bytes:
    shb = struct.pack("<IIIHHq", 0x0A0D0D0A, 28, 0x1A2B3C4D, 1, 0, -1) + struct.pack("<I", 28)
    idb = struct.pack("<IIHHI", 1, 20, 1, 0, 65535) + struct.pack("<I", 20)
    return shb + idb


@settings(max_examples=300, deadline=None)
@given(st.sampled_from([b"", b"\xd4\xc3\xb2\xa1" + struct.pack("<HHiIII", 2, 4, 0, 0, 65535, 1), None]),
       st.binary(max_size=300))
def test_any_bytes_give_records_or_one_named_error(prefix, tail):
    data = (_pcapng_prefix() if prefix is None else prefix) + tail
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "fuzz.cap"
        path.write_bytes(data)
        try:
            log = load_capture(path)
        except InputFileError as exc:
            assert str(exc).startswith(str(path) + ": ")
        else:
            assert log.packets >= len(log.records)


def _valid_capture(name: str) -> bytes:
    from kctool import protocol as p
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / name
        with open_writer(path) as w:
            for i in range(3):
                w.write(1.0 + i, ("10.0.0.1", 5000), ("10.0.0.2", 17800), p.encode_request(0x02, {
                    "variables": [{"name": "A", "members": [{"offset": 0, "length": 4}]}]}, sequence=i), "c")
                w.write(1.5 + i, ("10.0.0.2", 17800), ("10.0.0.1", 5000),
                        p.encode_reply(0x02, {"values": b"\1\0\0\0"}, sequence=i))
        return path.read_bytes()


VALID = {n: _valid_capture(n) for n in ("v.pcapng", "v.pcap")}


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(sorted(VALID)), st.lists(st.tuples(st.integers(0, 10_000), st.integers(0, 255)),
                                                min_size=1, max_size=6))
def test_damaged_captures_give_records_or_one_named_error(name, flips):
    data = bytearray(VALID[name])
    for pos, value in flips:
        data[pos % len(data)] = value
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / name
        path.write_bytes(bytes(data))
        try:
            log = load_capture(path)
        except InputFileError as exc:
            assert str(exc).startswith(str(path) + ": ")
        else:
            for r in log.records:  # decoded, whatever the damage
                assert r.packet.header is not None and r.summary()
