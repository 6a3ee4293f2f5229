"""An asyncio client around the session core, for scripts and dispatch prototypes.

    client = await AsyncClient.connect(ConnectionProfile.single("127.0.0.1"))
    ex = await client.request(0x17)
    client.close()
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

from kctool.session.core import Session
from kctool.session.events import Cancelled, Event, Exchange, ReplyReceived, TimedOut
from kctool.session.profile import ConnectionProfile
from kctool.transport.resolve import open_socket, resolved


class AsyncClient(asyncio.DatagramProtocol):
    def __init__(self, profile: ConnectionProfile, on_event: Callable[[Event], None] | None = None) -> None:
        self.profile = profile
        self.session = Session(profile)
        self.on_event = on_event
        self._loop = asyncio.get_running_loop()
        self._transport: asyncio.DatagramTransport | None = None
        self._waiters: dict[int, asyncio.Future] = {}
        self._timer: asyncio.TimerHandle | None = None
        # the session's log lines are written once this turn's replies are handed on
        # (kctool.session.deferred_log): a callback scheduled after the waiters' wake-ups
        self.session.lines.defer = True
        self._flush_due = False

    @classmethod
    async def connect(cls, profile: ConnectionProfile, on_event: Callable[[Event], None] | None = None) -> "AsyncClient":
        profile = resolved(profile)
        loop = asyncio.get_running_loop()
        client = cls(profile, on_event)
        await loop.create_datagram_endpoint(lambda: client, sock=open_socket(profile))
        return client

    def now(self) -> float:
        return self._loop.time()

    async def request(self, command, body=None, **kw: Any) -> Exchange:
        ex = self.session.request(command, body, now=self.now(), **kw)
        fut = self._loop.create_future()
        self._waiters[ex.id] = fut
        self._service()
        return await fut

    def close(self) -> None:
        self.session.lines.flush()
        if self._timer is not None:
            self._timer.cancel()
        if self._transport is not None:
            self._transport.close()
        for fut in self._waiters.values():
            fut.cancel()

    # asyncio.DatagramProtocol ----------------------------------------------------------------
    def connection_made(self, transport) -> None:
        self._transport = transport

    def datagram_received(self, data: bytes, addr) -> None:
        self.session.receive_datagram(data, addr, self.now())
        self._service()

    def error_received(self, exc: Exception) -> None:
        pass  # ICMP errors: the exchange will time out and say so

    # -----------------------------------------------------------------------------------------
    def _on_timer(self) -> None:
        self._timer = None
        self.session.handle_timer(self.now())
        self._service()

    def _service(self) -> None:
        s = self.session
        if self._transport is not None:
            for data, addr in s.datagrams_to_send(self.now()):
                self._transport.sendto(data, addr)
        for ev in s.events():
            if self.on_event is not None:
                self.on_event(ev)
            if isinstance(ev, (ReplyReceived, TimedOut, Cancelled)):
                fut = self._waiters.pop(ev.exchange.id, None)
                if fut is not None and not fut.done():
                    fut.set_result(ev.exchange)
        if s.lines.pending and not self._flush_due:
            self._flush_due = True
            self._loop.call_soon(self._flush_log)
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
        t = s.get_timer()
        if t is not None:
            self._timer = self._loop.call_at(t, self._on_timer)

    def _flush_log(self) -> None:
        self._flush_due = False
        self.session.lines.flush()
