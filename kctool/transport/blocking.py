"""A blocking client around the session core, for the CLI and scripts.

    with BlockingClient(ConnectionProfile.single("127.0.0.1")) as client:
        ex = client.request(0x17)
        print(ex.reply.body["x"], ex.rtt)
"""

from __future__ import annotations

import select
import socket
import sys
import time
from collections.abc import Callable, Iterator
from typing import Any

from kctool.session.core import Session
from kctool.session.events import Event, Exchange, ExchangeState
from kctool.session.profile import ConnectionProfile
from kctool.transport.resolve import open_socket, resolved


#: session log lines wait at most about this long for an idle moment (s)
LOG_AGE_S = 1.0
#: the states an exchange ends in
ENDED = (ExchangeState.ANSWERED, ExchangeState.TIMED_OUT, ExchangeState.CANCELLED)  # a tuple: no Enum.__hash__


def _readable(sock: socket.socket) -> Callable[[float], list]:
    """`wait(timeout_ms)`: non-empty once `sock` has a datagram or an error to read. A poll
    object's own `poll` where there is one (no per-call list of sockets to turn into descriptor
    sets, as `select.select` does: bench/roundtrip.py), else select. poll's timeout is whole
    milliseconds, rounded up: for waiting on a reply, not for timing a pacing slot."""
    poll_cls = getattr(select, "poll", None)
    if poll_cls is not None:
        poller = poll_cls()
        poller.register(sock.fileno(), select.POLLIN)
        return poller.poll
    sel = select.select
    return lambda timeout_ms: sel([sock], [], [], timeout_ms / 1000.0)[0]


class BlockingClient:
    def __init__(self, profile: ConnectionProfile, *, on_event: Callable[[Event], None] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.profile = resolved(profile)
        self.session = Session(self.profile)
        self.sock = open_socket(self.profile)
        self.sock.setblocking(False)
        #: endpoints the OS reported an ICMP port-unreachable for ("nothing listens there");
        #: None stands for an unnamed one (Windows reports the error without the address)
        self.refused: set[tuple[str, int] | None] = set()
        if sys.platform.startswith("linux"):  # unconnected UDP sockets hear ICMP errors only with IP_RECVERR
            try:
                self.sock.setsockopt(socket.IPPROTO_IP, getattr(socket, "IP_RECVERR", 11), 1)
            except OSError:
                pass
        self.clock = clock
        self.on_event = on_event
        self._wait = _readable(self.sock)
        #: everything since the last request (cleared by each `request`, so a long poll does not
        #: keep every packet it ever saw), for callers that look
        self.events: list[Event] = []
        # the session's log lines are written while the client has nothing to do: before it
        # blocks with no reply awaited (a pacing slot, a poll interval), and on close
        # (kctool.session.deferred_log) — never between a request and its reply
        self.session.lines.defer = True

    @property
    def local_address(self) -> tuple[str, int]:
        return self.sock.getsockname()

    def close(self) -> None:
        self.session.lines.flush()
        self.sock.close()

    def __enter__(self) -> "BlockingClient":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def request(self, command, body=None, **kw: Any) -> Exchange:
        """Send one request and wait until it is answered or has timed out (after its retries)."""
        self.events = []
        # a caller that waits between requests itself gives the client no idle moment: lines
        # older than a second are written now, before the request leaves
        if self.session.lines.kept:
            self.session.lines.flush_if_older(LOG_AGE_S)
        ex = self.session.request(command, body, now=self.clock(), **kw)
        self._run(ex, None, None)
        return ex

    def poll(self, command, body=None, *, interval: float, count: int | None = None,
             **kw: Any) -> Iterator[Exchange]:
        """Repeat an exchange every `interval` seconds (at least the pacing), yielding each result."""
        n = 0
        next_at = self.clock()
        while count is None or n < count:
            self.run_until(lambda: False, limit=max(0.0, next_at - self.clock()))
            next_at = max(next_at + interval, self.clock())
            yield self.request(command, body, **kw)
            n += 1

    def run_until(self, done: Callable[[], bool], limit: float | None = None) -> None:
        """Drive sockets and timers until `done()` (or `limit` seconds pass)."""
        self._run(None, done, None if limit is None else self.clock() + limit)

    def _run(self, ex: Exchange | None, done: Callable[[], bool] | None, end: float | None) -> None:
        """The loop of `run_until`, until `ex` has ended (request) or `done()`: one clock reading
        per wake-up, the timer read once per wait, datagrams and events taken from the session
        right here (every call on this path runs cold after a 50 ms pacing gap)."""
        clock, s, sock, lines, wait_for = self.clock, self.session, self.sock, self.session.lines, self._wait
        now = clock()
        while True:
            out = s.datagrams_to_send(now)
            if out:
                self._send(out)
            self._hand_on(now)
            if (ex.state in ENDED if ex is not None else done()) or (end is not None and now >= end):
                return
            timer = s.get_timer()
            wait = 0.5 if timer is None else max(0.0, timer - now)
            if end is not None:
                wait = min(wait, max(0.0, end - now))
            if s.awaiting_reply:  # poll: the reply wakes it (its timeout is whole ms, rounded up)
                readable = wait_for(wait * 1000.0)
            else:  # a pacing slot or another timer: select keeps the microseconds
                if lines.kept:
                    lines.flush()  # idle until the next slot or timer: the log lines cost nothing here
                    wait = max(0.0, wait - (clock() - now))
                readable = select.select([sock], [], [], wait)[0]
            now = clock()
            if readable:  # one datagram per wake-up: select says when the next is there, so no
                try:          # extra recvfrom that fails with BlockingIOError every time
                    data, addr = sock.recvfrom(65535)
                except BlockingIOError:
                    pass  # a spurious wake-up
                except (ConnectionResetError, ConnectionRefusedError):
                    self._note_refused()  # an ICMP error for an earlier datagram
                else:
                    s.receive_datagram(data, addr, now)
                    if ex is not None and ex.state in ENDED and not s.pending_sends:
                        self._hand_on(now)  # its reply, nothing left to send: return at once
                        return
                    if timer is None or timer > now:
                        continue  # a reply completes, it starts no timer: nothing is due yet
            timer = s.get_timer()
            if timer is not None and timer <= now:
                s.handle_timer(now)

    def _hand_on(self, now: float) -> None:
        """The session's events to `events` and `on_event`; a request a callback queued goes
        out at once if its slot is open."""
        s = self.session
        evs = s.events()
        if evs:
            self.events += evs
            if self.on_event is not None:
                self._dispatch(evs)
                out = s.datagrams_to_send(now)
                if out:
                    self._send(out)

    def _note_refused(self) -> None:
        """Read the ICMP errors queued on the socket (Linux: with the address they were for)."""
        errqueue = getattr(socket, "MSG_ERRQUEUE", None)
        if errqueue is None:
            self.refused.add(None)
            return
        while True:
            try:
                _data, _anc, _flags, addr = self.sock.recvmsg(512, 512, errqueue)
            except OSError:
                return
            self.refused.add(tuple(addr[:2]) if addr else None)

    def _send(self, out: list[tuple[bytes, tuple[str, int]]]) -> None:
        for data, addr in out:
            try:
                self.sock.sendto(data, addr)
            except OSError:
                pass  # unreachable network: the exchange times out and says so

    def _dispatch(self, evs: list[Event]) -> None:
        on_event = self.on_event
        for ev in evs:
            on_event(ev)
