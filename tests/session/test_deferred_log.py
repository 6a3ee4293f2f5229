"""The session's and the simulator's log lines: written at once by default, or kept until the
adapter flushes them (after the datagram went out), each with the time it was made."""

from __future__ import annotations

import logging
import time

from kctool.session import deferred_log
from kctool.session.core import Session
from kctool.session.deferred_log import DeferredLog
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, Simulator

LOGGER = "kctool.test.deferred"


def test_without_defer_a_line_is_written_at_once(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    with caplog.at_level(logging.DEBUG, logger=LOGGER):
        lines.log(logging.INFO, "seq=%d", 7)
        assert [r.getMessage() for r in caplog.records] == ["seq=7"]
    assert lines.pending == 0


def test_deferred_lines_wait_for_flush_and_keep_their_order_and_time(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    lines.defer = True
    with caplog.at_level(logging.DEBUG, logger=LOGGER):
        before = time.time()
        lines.log(logging.INFO, "first %s", "a")
        lines.log(logging.DEBUG, "second %s", "b")
        after = time.time()
        assert caplog.records == [] and lines.pending == 2
        time.sleep(0.05)
        lines.flush()
    assert [(r.getMessage(), r.levelno) for r in caplog.records] == [("first a", logging.INFO),
                                                                      ("second b", logging.DEBUG)]
    for r in caplog.records:  # the time the line was made, not the flush 50 ms later
        assert before <= r.created <= after
        assert r.msecs == int((r.created - int(r.created)) * 1000)
    assert lines.pending == 0


def test_a_level_that_is_off_when_the_lines_are_written_writes_nothing_of_it(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    lines.defer = True
    made = []
    with caplog.at_level(logging.WARNING, logger=LOGGER):
        lines.log(logging.DEBUG, "not wanted")
        lines.lazy(logging.DEBUG, lambda: made.append(1) or "not made")
        lines.log(logging.WARNING, "wanted %d", 1)
        lines.flush()
    assert [r.getMessage() for r in caplog.records] == ["wanted 1"]
    assert made == [] and lines.pending == 0  # a lazy line of a level that is off is never made


def test_lazy_lines_are_made_when_written_in_their_place_with_their_time(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    made = []

    def make(a: int, b: str) -> str:
        made.append(a)
        return f"made {a} {b} 100%"  # a '%' in the text is no format

    with caplog.at_level(logging.DEBUG, logger=LOGGER):
        lines.lazy(logging.INFO, make, 1, "now")  # defer off: at once
        assert made == [1] and [r.getMessage() for r in caplog.records] == ["made 1 now 100%"]
        lines.defer = True
        before = time.time()
        lines.log(logging.INFO, "plain %d", 2)
        lines.lazy(logging.DEBUG, make, 3, "later")
        after = time.time()
        assert made == [1] and lines.pending == 2
        time.sleep(0.02)
        lines.flush()
    assert made == [1, 3]
    assert [(r.getMessage(), r.levelno) for r in caplog.records[1:]] == [("plain 2", logging.INFO),
                                                                          ("made 3 later 100%", logging.DEBUG)]
    assert all(before <= r.created <= after for r in caplog.records[1:])


def test_an_adapter_that_never_flushes_loses_no_line(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    lines.defer = True
    with caplog.at_level(logging.DEBUG, logger=LOGGER):
        for i in range(deferred_log.LIMIT + 3):
            lines.log(logging.INFO, "line %d", i)
    assert [r.getMessage() for r in caplog.records] == [f"line {i}" for i in range(deferred_log.LIMIT)]
    assert lines.pending == 3


def test_session_exchange_lines_deferred_then_written_with_the_findings(caplog):
    """The reply line names its findings when written (here: none), after the reply was handed on."""
    sim = Simulator(SimConfig(ready=True))
    s = Session(ConnectionProfile.single("127.0.0.1", 17800))
    s.lines.defer = True
    with caplog.at_level(logging.DEBUG, logger="kctool.session"):
        ex = s.request(0x17, now=0.0)
        (data, _addr), = s.datagrams_to_send(0.0)
        reply = sim.receive_datagram(data, ("127.0.0.1", 40000), 0.0)[0].data
        s.receive_datagram(reply, ("127.0.0.1", 17800), 0.001)
        assert ex.reply is not None and caplog.records == []
        s.lines.flush()
    messages = [r.getMessage() for r in caplog.records]
    assert len(messages) == 2
    assert messages[0].startswith("sent 0x17 seq=1 to 127.0.0.1:17800 attempt 1: ") and data.hex(" ") in messages[0]
    assert "reply to 0x17 seq=1" in messages[1] and "exec 0x00, 0 diagnostic(s), rtt 1.00 ms" in messages[1]
    assert messages[1].endswith(reply.hex(" "))


def test_simulator_request_line_deferred_until_flushed(caplog):
    from kctool import protocol as p

    sim = Simulator(SimConfig(ready=True))
    sim.lines.defer = True
    with caplog.at_level(logging.INFO, logger="kctool.sim"):
        out = sim.receive_datagram(p.encode_request(0x17, sequence=5), ("127.0.0.1", 40000), 0.0)
        assert out and not [r for r in caplog.records if "seq=5" in r.getMessage()]
        sim.lines.flush()
    assert any("0x17 seq=5" in r.getMessage() and "accepted, reply exec 0x00" in r.getMessage()
               for r in caplog.records)


def test_flush_if_older_writes_only_when_the_oldest_line_is_old_enough(caplog):
    lines = DeferredLog(logging.getLogger(LOGGER))
    lines.defer = True
    with caplog.at_level(logging.DEBUG, logger=LOGGER):
        lines.log(logging.INFO, "old")
        lines.flush_if_older(10.0)
        assert caplog.records == [] and lines.pending == 1
        time.sleep(0.02)
        lines.log(logging.INFO, "new")
        lines.flush_if_older(0.015)
    assert [r.getMessage() for r in caplog.records] == ["old", "new"] and lines.pending == 0
