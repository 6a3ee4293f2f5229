"""BlockingClient against the simulator over loopback UDP: its session's log lines are written
only while no reply is awaited (never between a request and its reply), all of them, in order;
`events` holds the last request's events only."""

from __future__ import annotations

import logging

from kctool.session.events import DatagramReceived, DatagramSent, ReplyReceived
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.transport.blocking import BlockingClient


class _Recorder(logging.Handler):
    def __init__(self, client_ref: list) -> None:
        super().__init__(logging.DEBUG)
        self.client_ref = client_ref
        self.lines: list[tuple[str, bool]] = []

    def emit(self, record: logging.LogRecord) -> None:
        client = self.client_ref[0]
        self.lines.append((record.getMessage(), client.session.awaiting_reply if client else False))


def test_log_lines_are_written_when_no_reply_is_awaited_and_none_is_lost():
    session_log = logging.getLogger("kctool.session")
    ref: list = [None]
    rec = _Recorder(ref)
    old = session_log.level
    session_log.addHandler(rec)
    session_log.setLevel(logging.DEBUG)
    try:
        with SimServer(SimConfig(ready=True), ports=[0]) as server:
            with BlockingClient(ConnectionProfile.single(*server.addresses[0], pacing_ms=50)) as client:
                ref[0] = client
                first = client.request(0x17)
                for ex in client.poll(0x15, interval=0.06, count=3):  # waits between: lines go out there
                    assert ex.reply is not None and ex.reply.exec_code == 0
                last = client.request(0x17)
            # close() wrote what was left
    finally:
        session_log.removeHandler(rec)
        session_log.setLevel(old)
    texts = [t for t, _ in rec.lines]
    assert not any(awaiting for _, awaiting in rec.lines), "a line was written while a reply was awaited"
    sent = [t for t in texts if t.startswith("sent ")]
    replies = [t for t in texts if t.startswith("reply to ")]
    assert [t.split()[1:3] for t in sent] == [["0x17", "seq=1"], ["0x15", "seq=2"], ["0x15", "seq=3"],
                                              ["0x15", "seq=4"], ["0x17", "seq=5"]]
    assert [t.split()[2:4] for t in replies] == [["0x17", "seq=1"], ["0x15", "seq=2"], ["0x15", "seq=3"],
                                                 ["0x15", "seq=4"], ["0x17", "seq=5"]]
    for i in range(5):  # in order: each sent line before its reply line
        assert texts.index(sent[i]) < texts.index(replies[i])
    assert first.reply is not None and last.reply is not None


def test_events_hold_the_last_request_only():
    with SimServer(SimConfig(ready=True), ports=[0]) as server:
        with BlockingClient(ConnectionProfile.single(*server.addresses[0], pacing_ms=50)) as client:
            a = client.request(0x17)
            b = client.request(0x17)
            kinds = [type(e) for e in client.events]
            assert kinds == [DatagramSent, DatagramReceived, ReplyReceived]
            assert all(e.exchange is b for e in client.events if isinstance(e, (DatagramSent, ReplyReceived)))
            assert a.reply is not None
