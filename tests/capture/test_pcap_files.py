"""pcap/pcapng out and in: our writer, our reader, every link type tcpdump writes, and tshark's view."""

from __future__ import annotations

import shutil
import struct
import subprocess

import pytest

from kctool import protocol as p
from kctool.capture import CaptureReader, compile_filter, load_capture, open_writer, record_json
from kctool.capture.writer import frame
from kctool.errors import InputFileError, LocalProtocolError

CLIENT, VEHICLE = ("192.168.1.20", 50123), ("192.168.1.9", 17800)
T0 = 1_750_000_000.123456


def _exchange(seq: int = 7):
    req = p.encode_request(0x17, sequence=seq)
    rep = p.encode_reply(0x17, {"x": 1.5, "y": -2.25}, sequence=seq)
    return req, rep


@pytest.mark.parametrize("name", ["s.pcapng", "s.pcap"])
def test_written_capture_reads_back_with_times_endpoints_and_matching(tmp_path, name):
    req, rep = _exchange()
    path = tmp_path / name
    with open_writer(path) as w:
        w.write(T0, CLIENT, VEHICLE, req, "0x17 request")
        w.write(T0 + 0.0042, VEHICLE, CLIENT, rep, "0x17 reply")
    log = load_capture(path)
    assert [r.direction for r in log.records] == ["request", "reply"]
    a, b = log.records
    assert (a.src, a.dst, b.src, b.dst) == (CLIENT, VEHICLE, VEHICLE, CLIENT)
    assert a.data == req and b.data == rep
    assert a.time == pytest.approx(T0, abs=1e-6) and b.time == pytest.approx(T0 + 0.0042, abs=1e-6)
    assert b.request is a and a.reply is b and b.rtt == pytest.approx(0.0042, abs=2e-6)
    assert b.packet.body["x"] == 1.5
    if name.endswith("pcapng"):
        assert (a.comment, b.comment) == ("0x17 request", "0x17 reply")
    j = record_json(b)
    assert {k: j[k] for k in ("src", "dst", "direction", "sequence", "exec")} == {
        "src": "192.168.1.9:17800", "dst": "192.168.1.20:50123", "direction": "reply", "sequence": 7, "exec": 0}
    assert j["command"]["key"] == "run_status" and j["fields"]["y"] == -2.25 and j["rtt_ms"] == pytest.approx(4.2, abs=0.01)


def test_writer_is_atomic_an_error_leaves_the_old_file(tmp_path):
    path = tmp_path / "keep.pcapng"
    path.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with open_writer(path) as w:
            w.write(T0, CLIENT, VEHICLE, b"x" * 30)
            raise RuntimeError("boom")
    assert path.read_bytes() == b"old"
    assert list(tmp_path.iterdir()) == [path]


def _ip_udp(src, dst, payload) -> bytes:
    return frame(src, dst, payload)[14:]  # our Ethernet frame minus its header


def _pcap(linktype: int, packets: list[bytes], endian: str = "<", nano: bool = False) -> bytes:
    magic = 0xA1B23C4D if nano else 0xA1B2C3D4
    out = struct.pack(endian + "IHHiIII", magic, 2, 4, 0, 0, 65535, linktype)
    for i, pk in enumerate(packets):
        out += struct.pack(endian + "IIII", 1_750_000_000 + i, 500 if not nano else 500_000, len(pk), len(pk)) + pk
    return out


def _link_frames(payload: bytes):
    ip = _ip_udp(CLIENT, VEHICLE, payload)
    sll = struct.pack("!HHH8sH", 0, 1, 6, b"\x02" * 8, 0x0800) + ip
    sll2 = struct.pack("!HHIHBB8s", 0x0800, 0, 2, 1, 0, 6, b"\x02" * 8) + ip
    vlan = frame(CLIENT, VEHICLE, payload)
    vlan = vlan[:12] + struct.pack("!HH", 0x8100, 42) + vlan[12:]
    return {"ethernet": (1, frame(CLIENT, VEHICLE, payload)), "ethernet+vlan": (1, vlan), "sll": (113, sll),
            "sll2": (276, sll2), "null": (0, struct.pack("<I", 2) + ip), "loop": (108, struct.pack(">I", 2) + ip),
            "raw": (101, ip), "ipv4": (228, ip)}


@pytest.mark.parametrize("kind", ["ethernet", "ethernet+vlan", "sll", "sll2", "null", "loop", "raw", "ipv4"])
@pytest.mark.parametrize("endian,nano", [("<", False), (">", True)])
def test_every_link_type_tcpdump_writes(tmp_path, kind, endian, nano):
    req, _ = _exchange()
    linktype, data = _link_frames(req)[kind]
    path = tmp_path / "site.pcap"
    path.write_bytes(_pcap(linktype, [data], endian, nano))
    (dg,) = list(CaptureReader(path))
    assert (dg.src, dg.dst, dg.payload) == (CLIENT, VEHICLE, req)
    assert dg.time == pytest.approx(1_750_000_000.0005, abs=1e-7)


def test_ipv6_udp_is_read(tmp_path):
    req, _ = _exchange()
    udp = struct.pack("!HHHH", 50000, 17800, 8 + len(req), 0) + req
    ip6 = struct.pack("!IHBB16s16s", 6 << 28, len(udp), 17, 64, b"\0" * 15 + b"\1", b"\0" * 15 + b"\1") + udp
    path = tmp_path / "v6.pcap"
    path.write_bytes(_pcap(101, [ip6]))
    (dg,) = list(CaptureReader(path))
    assert dg.src == ("::1", 50000) and dg.payload == req


def test_non_kctool_packets_are_skipped_and_counted(tmp_path):
    req, rep = _exchange()
    dns = frame(CLIENT, ("8.8.8.8", 53), b"\x12\x34" + bytes(30))
    arp = bytes(12) + b"\x08\x06" + bytes(28)
    tcp = bytearray(frame(CLIENT, VEHICLE, b"hello"))
    tcp[14 + 9] = 6  # protocol TCP
    path = tmp_path / "mixed.pcap"
    path.write_bytes(_pcap(1, [dns, frame(CLIENT, VEHICLE, req), arp, bytes(tcp), frame(VEHICLE, CLIENT, rep)]))
    log = load_capture(path)
    assert len(log.records) == 2 and log.packets == 5
    assert log.skipped == {"not UDP 2.0": 1, "not IP": 1, "not UDP": 1}
    assert "3 skipped" in log.skipped_text()
    assert [r.index for r in log.records] == [2, 5]


def test_not_a_capture_and_cut_short_files_name_the_place(tmp_path):
    bad = tmp_path / "notes.txt"
    bad.write_text("hello")
    with pytest.raises(InputFileError, match=r"notes.txt: not a pcap or pcapng"):
        load_capture(bad)
    req, _ = _exchange()
    cut = tmp_path / "cut.pcap"
    cut.write_bytes(_pcap(1, [frame(CLIENT, VEHICLE, req)])[:-10])
    with pytest.raises(InputFileError, match=r"cut.pcap: byte 24: packet 1 says 70 bytes"):
        load_capture(cut)


def test_replies_match_by_sequence_and_both_endpoints(tmp_path):
    other = ("192.168.1.21", 50999)
    r1, p1 = _exchange(5)
    path = tmp_path / "two.pcapng"
    with open_writer(path) as w:
        w.write(T0, CLIENT, VEHICLE, r1)
        w.write(T0 + 0.001, other, VEHICLE, r1)  # another client, same sequence number
        w.write(T0 + 0.002, VEHICLE, other, p1)
        w.write(T0 + 0.003, VEHICLE, CLIENT, p1)
        w.write(T0 + 0.004, VEHICLE, CLIENT, p1)  # a duplicate: answers nothing
    recs = load_capture(path).records
    assert recs[2].request is recs[1] and recs[3].request is recs[0] and recs[4].request is None
    assert compile_filter("unmatched")(recs[4]) and not compile_filter("unmatched")(recs[3])


def test_filter_terms():
    import time as _t

    from kctool.capture import ExchangeMatcher
    m = ExchangeMatcher()
    req, rep = _exchange(9)
    a = m.feed(_t.time(), CLIENT, VEHICLE, req)
    b = m.feed(_t.time(), VEHICLE, CLIENT, p.encode_reply(0x17, {}, sequence=9, exec_code=1))
    assert compile_filter("command=run_status dir=reply exec!=0")(b)
    assert not compile_filter("command=0x17 and dir=reply")(a)
    assert compile_filter("seq>=9 port=17800 host=192.168.1.20")(a)
    assert compile_filter("not reply")(a) and not compile_filter("not reply")(b)
    with pytest.raises(LocalProtocolError, match="unknown name 'colour'"):
        compile_filter("colour=red")
    with pytest.raises(LocalProtocolError, match="is not a term"):
        compile_filter("command")


@pytest.mark.skipif(shutil.which("tshark") is None, reason="tshark is not installed (.ci/run installs it)")
def test_tshark_reads_our_files_with_times_endpoints_and_comments(tmp_path):
    req, rep = _exchange()
    for name in ("w.pcapng", "w.pcap"):
        path = tmp_path / name
        with open_writer(path) as w:
            w.write(T0, CLIENT, VEHICLE, req, "first · 第一")
            w.write(T0 + 0.5, VEHICLE, CLIENT, rep, "second")
        out = subprocess.run(["tshark", "-r", str(path), "-T", "fields", "-e", "frame.time_epoch", "-e", "ip.src",
                              "-e", "udp.srcport", "-e", "ip.dst", "-e", "udp.dstport", "-e", "udp.length",
                              "-e", "frame.comment", "-e", "udp.checksum.status", "-o", "udp.check_checksum:TRUE"],
                             capture_output=True, text=True, timeout=60).stdout.splitlines()
        rows = [line.split("\t") for line in out]
        assert [r[1:6] for r in rows] == [["192.168.1.20", "50123", "192.168.1.9", "17800", str(8 + len(req))],
                                         ["192.168.1.9", "17800", "192.168.1.20", "50123", str(8 + len(rep))]]
        assert float(rows[1][0]) - float(rows[0][0]) == pytest.approx(0.5, abs=1e-6)
        assert float(rows[0][0]) == pytest.approx(T0, abs=1e-6)
        if name.endswith("pcapng"):
            assert rows[0][6] == "first · 第一" and rows[1][6] == "second"
        assert [r[7] for r in rows] == ["1", "1"]  # checksums good
