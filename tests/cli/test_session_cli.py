"""`kctool send` / `kctool poll` against the real simulator and bad peers on loopback: what is
printed and the exit code never claim more than the reply says (issue 14 §5); motion and write
commands need --yes off this machine, poll refuses motion, nothing is repeated that moves or
writes (issue 14 §2); no reply says what was tried and what to check (issue 11 §4)."""

from __future__ import annotations

import argparse
import io
import socket
import sys

import pytest

from kctool import protocol as p
from kctool.cli import main
from kctool.cli.session_cmds import EXIT_REFUSED, EXIT_TIMEOUT, EXIT_UNDECODABLE, confirm_target
from kctool.protocol.registry import Effect
from kctool.session.core import Session
from kctool.session.events import DatagramSent, TimedOut
from kctool.session.profile import ConnectionProfile

MOVING_OR_WRITING = [c for c in p.REGISTRY if c.effect is not Effect.READ]


def free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_send_to_the_simulator_prints_the_reply_and_exits_0(sim_server, capsys):
    port = sim_server.addresses[0][1]
    assert main(["send", "0x17", "--port", str(port)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("0x17 get run status reply") and "x = 5 m" in out


def test_a_reply_that_does_not_decode_is_a_failure_never_success(bad_peer, capsys):
    rc = main(["send", "0x17", "--port", str(bad_peer.port), "--timeout", "500"])
    out = capsys.readouterr().out
    assert rc == EXIT_UNDECODABLE
    assert "success" not in out.lower() and "FAILED" in out and "data_length" in out


def test_poll_of_an_undecodable_reply_fails(bad_peer, capsys):
    rc = main(["poll", "0x17", "--port", str(bad_peer.port), "--count", "2", "--interval", "50",
               "--pacing", "50"])
    out = capsys.readouterr().out
    assert rc == EXIT_UNDECODABLE
    assert out.count("not decodable") == 2 and "success" not in out.lower()


def test_json_output_of_an_undecodable_reply_keeps_its_errors_and_fails(bad_peer, capsys):
    rc = main(["send", "0x17", "--port", str(bad_peer.port), "--json"])
    import json

    doc = json.loads(capsys.readouterr().out)
    assert rc == EXIT_UNDECODABLE
    assert any(d["severity"] == "error" for d in doc["reply"]["diagnostics"])


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="Linux reports ICMP errors with their address")
def test_no_listener_reports_the_port_unreachable(capsys):
    port = free_udp_port()
    rc = main(["send", "0x17", "--port", str(port), "--timeout", "200", "--retries", "0"])
    captured = capsys.readouterr()
    assert rc == EXIT_TIMEOUT
    assert f"no reply from 127.0.0.1:{port}" in captured.out
    assert f"nothing listens on 127.0.0.1:{port}" in captured.err


def test_silence_says_what_was_tried_and_what_to_check(sim_server, capsys):
    sim_server.sim.set_faults(drop=100)
    port = sim_server.addresses[0][1]
    rc = main(["send", "0x17", "--port", str(port), "--timeout", "150", "--retries", "1"])
    captured = capsys.readouterr()
    assert rc == EXIT_TIMEOUT
    assert f"no reply from 127.0.0.1:{port} after 2 attempt(s) of 150 ms" in captured.out
    for hint in ("17800", "17804", "authorisation code", "firewall", "--bind"):
        assert hint in captured.err


def test_a_dropped_motion_command_is_sent_once(sim_server, capsys):
    sim_server.sim.set_faults(drop=100)
    before = sim_server.sim.received
    assert main(["send", "navigate", "--set", "operation=start", "--set", "point_id=3",
                 "--port", str(sim_server.addresses[0][1]), "--timeout", "150"]) == EXIT_TIMEOUT
    assert sim_server.sim.received - before == 1
    assert "after 1 attempt(s)" in capsys.readouterr().out


@pytest.mark.parametrize("command", MOVING_OR_WRITING, ids=lambda c: c.hex)
def test_the_session_never_repeats_a_motion_or_write_command(command):
    """The session's default: retries only for Effect.READ — a lost reply never sends a second
    navigation, write or relocation."""
    s = Session(ConnectionProfile.single("127.0.0.1", 9, read_retries=3, timeout_ms=100))
    ex = s.request(command, {}, now=0.0)
    sent, now = 0, 0.0
    while not ex.done and now < 10:
        sent += len(s.datagrams_to_send(now))
        now += 0.05
        s.handle_timer(now)
    events = s.events()
    assert sent == 1 and ex.attempts == 1
    assert sum(isinstance(e, DatagramSent) for e in events) == 1 and any(isinstance(e, TimedOut) for e in events)


def test_the_cli_refuses_retries_of_a_motion_or_write_command(capsys):
    assert main(["send", "relocate", "--retries", "2", "--port", "9"]) == 2
    assert "never sent twice" in capsys.readouterr().err


def test_poll_refuses_a_motion_command(capsys, sim_server):
    before = sim_server.sim.received
    rc = main(["poll", "navigate", "--count", "1", "--port", str(sim_server.addresses[0][1])])
    assert rc == EXIT_REFUSED and sim_server.sim.received == before
    assert "poll repeats a request" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["navigate", "relocate", "switch_mode"])
def test_motion_or_write_to_another_host_needs_yes(command, capsys, monkeypatch):
    """Refused before any socket is opened: nothing leaves this machine."""
    monkeypatch.setattr(sys, "stdin", io.StringIO(""))  # not a terminal: no question

    def no_socket(*_a, **_k):
        raise AssertionError("a socket was opened for a refused command")

    monkeypatch.setattr("kctool.cli.session_cmds.BlockingClient", no_socket)
    rc = main(["send", command, "--host", "192.0.2.10"])
    assert rc == EXIT_REFUSED
    err = capsys.readouterr().err
    assert "needs --yes" in err and "192.0.2.10" in err


def test_reads_to_another_host_and_writes_to_loopback_need_no_confirmation():
    ns = argparse.Namespace(yes=False, host="192.0.2.10", port=17800)
    assert confirm_target(ns, p.REGISTRY.get(0x17))
    ns.host = "127.0.0.1"
    assert confirm_target(ns, p.REGISTRY.lookup("navigate"))
    ns.host = "localhost"
    assert confirm_target(ns, p.REGISTRY.lookup("relocate"))


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize("answer, sent", [("y", True), ("yes", True), ("", False), ("n", False)])
def test_at_a_terminal_the_engineer_confirms(answer, sent, monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdin", _Tty())
    asked = []
    ns = argparse.Namespace(yes=False, host="192.0.2.10", port=17800)
    ok = confirm_target(ns, p.REGISTRY.lookup("navigate"), ask=lambda q: asked.append(q) or answer)
    assert ok is sent
    assert "can make the vehicle move" in asked[0] and "192.0.2.10:17800" in asked[0]
    ns.yes = True
    assert confirm_target(ns, p.REGISTRY.lookup("navigate"), ask=lambda q: pytest.fail("asked despite --yes"))
