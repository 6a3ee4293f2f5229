"""Issue 17, "Done when", end to end over loopback with the real programs:

a session between the CLI and `kctool sim` taken through `kctool relay --pcap` opens in tshark
with the generated dissector and every field matches `kctool decode --pcap --json`; importing the
same capture into the GUI shows the same rows and the vehicle's trail; a replay at 5× drives the
map and plots; the relay reports a dispatcher that sends faster than 50 ms.
"""

from __future__ import annotations

import json
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections import defaultdict

import pytest
from apphelpers import app_window_factory, docks_of
from PySide6.QtCore import Qt

from kctool import protocol as p
from kctool.dissector import expected_for, same_value, tshark_fields
from kctool.ui.traffic import Direction

KCTOOL = [sys.executable, "-m", "kctool"]
TSHARK = shutil.which("tshark")


def free_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def started(proc: subprocess.Popen, stream, text: str, timeout: float = 20.0) -> str:
    seen = ""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        line = stream.readline()
        if not line:
            if proc.poll() is not None:
                break
            continue
        seen += line
        if text in line:
            return seen
    raise AssertionError(f"{proc.args} did not say {text!r}: {seen}")


def run(*args: str, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run([*KCTOOL, *args], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """The capture, the relay's output and `kctool decode --pcap --json` of it."""
    tmp = tmp_path_factory.mktemp("acceptance")
    cap = tmp / "relay.pcapng"
    vport, rport = free_port(), free_port()
    sim = subprocess.Popen([*KCTOOL, "sim", "--port", str(vport), "--no-prompt", "--ready", "--time-scale", "3"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    relay = None
    try:
        started(sim, sim.stdout, "UDP 2.0 simulator on")
        relay = subprocess.Popen([*KCTOOL, "relay", "--listen", f"127.0.0.1:{rport}", "--to", f"127.0.0.1:{vport}",
                                  "--pcap", str(cap)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        started(relay, relay.stderr, "relaying")
        port = ["--port", str(rport)]
        assert run("send", "0x16", "--set", "point_id=5", *port).returncode == 0  # drive: a trail to see
        assert run("send", "0x02", "--set", "variables[0].name=QR_ID", "--set", "variables[0].members[0].length=4",
                   *port).returncode in (0, 4)
        assert run("poll", "0x17", "--interval", "100", "--count", "12", *port).returncode == 0
        assert run("send", "0x1D", *port).returncode == 0
        assert run("send", "0xAF", *port).returncode == 0
        fast = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)  # a dispatcher 10 ms apart
        fast.bind(("127.0.0.1", 0))
        fast.settimeout(1)
        for seq in (1, 2, 3):
            fast.sendto(p.encode_request(0x15, sequence=seq), ("127.0.0.1", rport))
            time.sleep(0.01)
        for _ in range(3):
            fast.recvfrom(65535)
        fast.close()
        time.sleep(0.2)
        relay.send_signal(signal.SIGINT)
        out, err = relay.communicate(timeout=20)
        assert relay.returncode == 0, err
    finally:
        for proc in (relay, sim):
            if proc is not None and proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                try:
                    proc.wait(10)
                except subprocess.TimeoutExpired:
                    proc.kill()
    decoded = run("decode", "--pcap", str(cap), "--json")
    assert decoded.returncode == 0, decoded.stderr
    lines = [json.loads(x) for x in decoded.stdout.splitlines()]
    return {"cap": cap, "out": out, "err": err, "lines": lines, "tmp": tmp}


def test_the_relay_reports_a_dispatcher_faster_than_50_ms(session):
    finds = [x for x in session["out"].splitlines() if "FINDING" in x and "too-fast" in x]
    assert len(finds) == 2 and all("[dispatcher]" in x for x in finds)
    assert "conformance finding(s)" in session["err"] and "too-fast (dispatcher)" in session["err"]
    assert "written to" in session["err"]


@pytest.mark.skipif(TSHARK is None, reason="tshark is not installed (.ci/run installs it)")
def test_tshark_with_the_generated_dissector_matches_decode_pcap_json(session):
    lua = session["tmp"] / "kctool.lua"
    assert run("dissector", "--out", str(lua)).returncode == 0
    out = subprocess.run([TSHARK, "-X", f"lua_script:{lua}", "-r", str(session["cap"]), "-T", "json",
                          "--no-duplicate-keys"], capture_output=True, text=True, timeout=240)
    assert out.returncode == 0, out.stderr
    packets = json.loads(out.stdout)
    lines = session["lines"]
    assert len(packets) == len(lines) >= 36
    compared = 0
    for line in lines:
        layer = packets[line["frame"] - 1]["_source"]["layers"]["kctool"]
        shown = defaultdict(list)
        for k, v in tshark_fields(layer):
            shown[k].append(v)
        mtype = 1 if line["direction"] == "reply" else 0
        want = defaultdict(list)
        for k, v in expected_for(line["command"]["code"], mtype, line["fields"], None, line.get("derived")):
            want[k].append(v)
        for k in want:
            assert len(want[k]) == len(shown[k]), (line["frame"], k, want[k], shown[k])
            assert all(same_value(a, b) for a, b in zip(want[k], shown[k])), (line["frame"], k, want[k], shown[k])
            compared += len(want[k])
        assert shown["kctool.header.sequence"] == [str(line["sequence"])]
        assert int(shown["kctool.header.command"][0], 0) == line["command"]["code"]
        if mtype:
            assert int(shown["kctool.header.exec_code"][0], 0) == line["exec"]
        body_keys = {k for k in shown if not k.startswith("kctool.header.")}
        assert body_keys <= set(want), (line["frame"], body_keys - set(want))
    assert compared > 300


@pytest.fixture
def app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make(demo=False)
    cleanup()


def test_import_shows_the_same_rows_and_the_trail_and_a_5x_replay_drives_map_and_plots(qtbot, app, session):
    window, controller = app
    log, live = docks_of(controller).traffic_log, docks_of(controller).live.live
    feed = docks_of(controller).map.feed()  # the controller's vehicle on the map
    log.clear()
    log.capture.import_capture(session["cap"])
    rows = [r for r in log.model.rows() if r.direction is not Direction.ANOMALY and r.data[0x15] in
            {ln["command"]["code"] for ln in session["lines"]} and r.addr[1] != 0]
    rows = [r for r in rows if r.exchange_id is None or r.exchange_id < 0]  # imported, not live
    assert [(("reply" if r.direction is Direction.RECEIVED else "request"), r.sequence, r.code) for r in rows] == \
        [(ln["direction"], ln["sequence"], ln["command"]["code"]) for ln in session["lines"]]
    trail = feed.view.vehicle_trail(feed.vehicle_id)
    assert trail is not None
    pts = trail.trail.samples(time.monotonic() + 1)
    assert len(pts) >= 5 and pts[:, 1].max() - pts[:, 1].min() > 3.0  # it drove along x

    series = live.add_series(0x17, "x")
    n0 = len(series.ring)
    trail.clear()
    win = log.capture.open_replay(session["cap"])
    qtbot.addWidget(win)
    win.speed_combo.setCurrentIndex(win.speed_combo.findData(5.0))
    t0 = time.monotonic()
    qtbot.mouseClick(win.play_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: log.capture.replay.clock.finished, timeout=20000)
    took = time.monotonic() - t0
    duration = log.capture.replay.duration
    assert duration / 5 * 0.8 <= took <= duration / 5 + 1.0, (took, duration)  # 5×, not 1×
    replies = sum(1 for ln in session["lines"] if ln["command"]["code"] == 0x17 and ln["direction"] == "reply")
    # the plot got every replayed 0x17 x (a live reply of the app's own may add one)
    assert len(series.ring) - n0 >= replies
    assert live.status.get("x") is not None or live.status.last_time is not None  # the status strip
    pts = trail.trail.samples(time.monotonic() + 1)
    assert len(pts) >= 5 and pts[:, 1].max() - pts[:, 1].min() > 3.0
