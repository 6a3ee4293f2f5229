"""The GUI's session bridge writes the session's log lines after the I/O (deferred, as the CLI
client does), and loses none: every exchange's 'sent' and 'reply' lines, in order, with the
time each was made; a 'sent' line once its datagram has left, a reply's line once its signal
has been handled."""

from __future__ import annotations

import logging
import time

import pytest

from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.ui.session_bridge import SessionBridge


@pytest.fixture
def server():
    with SimServer(SimConfig(ready=True), ports=[0]) as s:
        yield s


@pytest.fixture
def bridge(server):
    host, port = server.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port, pacing_ms=50, read_retries=0))
    yield b
    b.close()


def _session_lines(caplog) -> list[logging.LogRecord]:
    return [r for r in caplog.records if r.name == "kctool.session"]


def test_every_exchange_line_is_written_after_its_reply_was_handed_on(qtbot, bridge, caplog):
    caplog.set_level(logging.DEBUG, logger="kctool.session")
    seen_at_reply: list[tuple[int, int]] = []  # this exchange's (sent, reply) lines written when its reply arrives
    replies = []

    def on_reply(ex, packet, rtt):
        texts = [r.getMessage() for r in _session_lines(caplog)]
        seen_at_reply.append((sum(t.startswith(f"sent {ex.command.hex} seq={ex.sequence} ") for t in texts),
                              sum(t.startswith(f"reply to {ex.command.hex} seq={ex.sequence} ") for t in texts)))
        replies.append(ex)

    bridge.reply_received.connect(on_reply)
    before = time.time()
    exchanges = [bridge.request(code) for code in (0x17, 0x15, 0x1D, 0xAF, 0x17)]
    qtbot.waitUntil(lambda: len(replies) == len(exchanges), timeout=5000)
    after = time.time()
    # the 'sent' line was written once its datagram had left; the reply's waits for the signal
    assert seen_at_reply == [(1, 0)] * len(exchanges)
    qtbot.waitUntil(lambda: len(_session_lines(caplog)) >= 2 * len(exchanges), timeout=2000)
    texts = [r.getMessage() for r in _session_lines(caplog)]
    want = []
    for ex in exchanges:
        want += [f"sent {ex.command.hex} seq={ex.sequence} ", f"reply to {ex.command.hex} seq={ex.sequence} "]
    assert len(texts) == len(want)
    for expected in want:  # each line exactly once
        assert sum(t.startswith(expected) for t in texts) == 1, expected
    for ex in exchanges:  # and each exchange's 'sent' before its 'reply'
        i_sent = next(i for i, t in enumerate(texts) if t.startswith(f"sent {ex.command.hex} seq={ex.sequence} "))
        i_reply = next(i for i, t in enumerate(texts) if t.startswith(f"reply to {ex.command.hex} seq={ex.sequence} "))
        assert i_sent < i_reply
    assert all(before <= r.created <= after for r in _session_lines(caplog))  # made then, written later


def test_lines_still_waiting_are_written_on_close_and_on_a_profile_switch(qtbot, server, caplog):
    caplog.set_level(logging.DEBUG, logger="kctool.session")
    host, port = server.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port, pacing_ms=50))
    try:
        b.session.lines.log(logging.DEBUG, "kept line %d", 1)  # as a core line waiting for the flush
        b.set_profile(ConnectionProfile.single(host, port, pacing_ms=60))
        assert [r.getMessage() for r in _session_lines(caplog)] == ["kept line 1"]
        b.session.lines.log(logging.DEBUG, "kept line %d", 2)
        assert b.session.lines.pending == 1
    finally:
        b.close()
    assert [r.getMessage() for r in _session_lines(caplog)] == ["kept line 1", "kept line 2"]


def test_a_timeout_line_is_written_too(qtbot, caplog):
    import socket

    caplog.set_level(logging.DEBUG, logger="kctool.session")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as silent:  # bound, never answers
        silent.bind(("127.0.0.1", 0))
        b = SessionBridge(ConnectionProfile.single(*silent.getsockname(), timeout_ms=100, read_retries=0))
        try:
            timed_out = []
            b.timed_out.connect(timed_out.append)
            ex = b.request(0x17)
            qtbot.waitUntil(lambda: timed_out == [ex], timeout=3000)
            texts = [r.getMessage() for r in _session_lines(caplog)]
            assert [t.split(" seq=")[0] for t in texts] == ["sent 0x17", "no reply to 0x17"]
        finally:
            b.close()
