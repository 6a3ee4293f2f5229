"""`kctool decode --pcap`, `kctool replay`, `kctool dissector` and `send/poll --pcap` as a user runs them."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from kctool import protocol as p
from kctool.capture import load_capture, open_writer
from kctool.sim.server import SimServer

KCTOOL = [sys.executable, "-m", "kctool"]
CLIENT, VEHICLE = ("10.1.1.2", 50000), ("10.1.1.9", 17800)


def run(*args, timeout=60):
    return subprocess.run([*KCTOOL, *args], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def sim():
    srv = SimServer(ports=(0,)).start()
    yield srv
    srv.stop()


def _capture(path, codes=(0x17, 0x1D), extra=()):
    with open_writer(path) as w:
        t = 1_750_000_000.0
        for i, code in enumerate(codes):
            w.write(t + i * 0.1, CLIENT, VEHICLE, p.encode_request(code, sequence=i + 1))
            w.write(t + i * 0.1 + 0.002, VEHICLE, CLIENT, p.encode_reply(code, None, sequence=i + 1))
        for data in extra:
            w.write(t + 1, CLIENT, ("10.1.1.1", 53), data)


def test_decode_pcap_json_lines_and_filter(tmp_path):
    cap = tmp_path / "c.pcapng"
    _capture(cap, extra=[b"dns?" * 8])
    out = run("decode", "--pcap", str(cap), "--json")
    assert out.returncode == 0, out.stderr
    lines = [json.loads(x) for x in out.stdout.splitlines()]
    assert [(x["command"]["code"], x["direction"], x["sequence"]) for x in lines] == [
        (0x17, "request", 1), (0x17, "reply", 1), (0x1D, "request", 2), (0x1D, "reply", 2)]
    assert set(lines[1]) >= {"time", "src", "dst", "command", "direction", "sequence", "exec", "fields", "diagnostics"}
    assert lines[1]["src"] == "10.1.1.9:17800" and lines[1]["exec"] == 0 and lines[1]["rtt_ms"] == pytest.approx(2, abs=0.01)
    assert "1 skipped (1 not UDP 2.0)" in out.stderr
    only = run("decode", "--pcap", str(cap), "--json", "--filter", "command=0x1D dir=reply")
    assert [json.loads(x)["sequence"] for x in only.stdout.splitlines()] == [2]
    text = run("decode", "--pcap", str(cap))
    assert "0x17 get run status reply seq=1 exec=0x00" in text.stdout and "rtt 2.00 ms" in text.stdout
    bad = run("decode", "--pcap", str(cap), "--filter", "colour=red")
    assert bad.returncode == 2 and "unknown name 'colour'" in bad.stderr and "Traceback" not in bad.stderr


def test_decode_pcap_names_a_bad_file(tmp_path):
    bad = tmp_path / "x.pcapng"
    bad.write_bytes(b"hello world")
    out = run("decode", "--pcap", str(bad))
    assert out.returncode == 2 and "x.pcapng: not a pcap or pcapng capture" in out.stderr


def test_send_and_poll_record_a_capture_with_endpoints(tmp_path, sim):
    cap = tmp_path / "poll.pcap"
    port = str(sim.addresses[0][1])
    out = run("poll", "0x17", "--port", port, "--count", "3", "--interval", "60", "--pcap", str(cap))
    assert out.returncode == 0, out.stderr
    assert "6 datagram(s) written to" in out.stderr
    recs = load_capture(cap).records
    assert [r.direction for r in recs] == ["request", "reply"] * 3
    assert all(r.dst == sim.addresses[0] for r in recs[::2]) and all(r.rtt is not None for r in recs[1::2])
    assert recs[0].src[0] == "127.0.0.1" and recs[0].src[1] > 0
    cap2 = tmp_path / "send.pcapng"
    assert run("send", "0x1D", "--port", port, "--pcap", str(cap2)).returncode == 0
    (a, b) = load_capture(cap2).records
    assert b.request is a and "0x1D get navigation status reply" in b.comment


def test_replay_resends_the_requests_to_the_simulator(tmp_path, sim):
    cap = tmp_path / "field.pcapng"
    _capture(cap, codes=(0x17, 0x1D, 0xAF))
    out = run("replay", str(cap), "--to", f"127.0.0.1:{sim.addresses[0][1]}", "--speed", "0")
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count("⇒ exec=0x00") == 3
    assert "3 request(s) re-sent" in out.stderr and "3 answered" in out.stderr


def test_replay_of_motion_commands_to_another_host_needs_yes(tmp_path):
    cap = tmp_path / "motion.pcapng"
    _capture(cap, codes=(0x17, 0x16))
    out = run("replay", str(cap), "--to", "192.0.2.1:17800")
    assert out.returncode == 2 and "0x16" in out.stderr and "--yes" in out.stderr


def test_dissector_written_atomically(tmp_path):
    out = run("dissector", "--out", str(tmp_path / "kctool.lua"))
    assert out.returncode == 0
    text = (tmp_path / "kctool.lua").read_text(encoding="utf-8")
    assert text.startswith("-- kctool.lua") and 'Proto("kctool"' in text
    assert [x.name for x in tmp_path.iterdir()] == ["kctool.lua"]
