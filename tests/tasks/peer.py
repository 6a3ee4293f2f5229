"""A small fake QR controller for upload tests: it enforces the spec's splice rules and answers
with the exec codes of §3.3, so a test can tell a right upload from a wrong one.

0xF1: ≤30 segments (else 0x83). 0xF5/0xF6: offset 0 starts a task; each next packet must start
where the last ended (else 0x84) with the same total; ≤30 / ≤20 a packet and ≤2048 in all
(else 0x83). 0xF7: path sequence 0 starts task `task_sequence`; then the same task sequence
(else 0x86) and the next path sequence (else 0x85); ≤1392 in all (else 0x87).
Independent of kctool.tasks on purpose: it reads the wire, not our data structures.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from kctool import protocol as p

LIMITS = {0xF5: 30, 0xF6: 20}


@dataclass
class FakeQrController:
    reply_delay: float = 0.005
    #: packet numbers (0-based, counting every request) that get no answer
    silent: set[int] = field(default_factory=set)
    received: list[tuple[float, int, dict]] = field(default_factory=list)  # (time, command, body)
    task: list[dict] = field(default_factory=list)  # the assembled task
    total: int = 0
    task_sequence: int | None = None
    path_sequence: int = -1
    complete: bool = False

    def __call__(self, data: bytes, addr, now: float):
        pk = p.decode(data)
        if pk.header is None or pk.command is None or not pk.ok:
            return []
        n = len(self.received)
        self.received.append((now, pk.command.code, pk.body))
        if n in self.silent:
            return []
        code, reply = self.handle(pk.command.code, pk.body)
        return [(p.encode_reply(pk.command, reply, sequence=pk.header["sequence"], exec_code=code,
                                auth_code=pk.header["auth_code"]), self.reply_delay)]

    def handle(self, cmd: int, b: dict) -> tuple[int, dict | None]:
        segs = b.get("segments", [])
        if cmd == 0xF1:
            if len(segs) > 30:
                return 0x83, None
            self.task, self.complete = list(segs), True
            return 0, None
        if cmd in (0xF5, 0xF6):
            reply = {k: b[k] for k in ("total_segments", "angle_limit_enabled", "angle_limit")}
            total, off = b["total_segments"], b["segment_offset"]
            if len(segs) > LIMITS[cmd] or not 1 <= total <= 2048 or len(segs) != b["segment_count"]:
                return 0x83, reply
            if off == 0:
                self.task, self.total = list(segs), total
            elif off != len(self.task) or total != self.total or self.complete:
                return 0x84, reply
            else:
                self.task.extend(segs)
            if len(self.task) > self.total:
                return 0x83, reply
            self.complete = len(self.task) == self.total
            return 0, reply
        if cmd == 0xF7:
            reply = {k: b[k] for k in ("end_tag_id", "control", "task_sequence", "path_sequence")}
            reply["segments"] = []
            ts, ps = b["task_sequence"], b["path_sequence"]
            if ps == 0:
                if len(segs) > 1392:
                    return 0x87, reply
                self.task_sequence, self.path_sequence, self.task = ts, 0, list(segs)
                return 0, reply
            if ts != self.task_sequence:
                return 0x86, reply
            if ps != self.path_sequence + 1:
                return 0x85, reply
            if len(self.task) + len(segs) > 1392:
                return 0x87, reply
            self.path_sequence = ps
            self.task.extend(segs)
            return 0, reply
        return 0, None


def feed(uploaders, events, now, sink):
    for ev in events:
        for up in uploaders:
            sink.extend((now, e) for e in up.handle(ev, now))


def make_upload_link(session, peer, **kw):
    """A tests/session Link whose flush also hands every session event to the uploaders in
    `link.uploaders`, so the uploader reacts at the simulated instant an event happens."""
    from link import Link

    class UploadLink(Link):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            self.uploaders = []
            self.upload_events = []  # (time, UploadEvent)

        def flush(self):
            while True:
                out = self.session.datagrams_to_send(self.now)
                for data, _addr in out:
                    self._carry(data, "peer", self.now)
                evs = self.session.events()
                if not out and not evs:
                    return
                self.events.extend(evs)
                feed(self.uploaders, evs, self.now, self.upload_events)

    return UploadLink(session, peer, **kw)


class UdpPeer:
    """Serves a fake controller on 127.0.0.1 (port chosen by the OS) from a thread.

    ``with UdpPeer(FakeQrController()) as peer: ... peer.port``
    """

    def __init__(self, controller) -> None:
        import socket

        self.controller = controller
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.port = self.sock.getsockname()[1]
        self._stop = False
        self._thread = None

    def __enter__(self) -> "UdpPeer":
        import threading

        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop = True
        if self._thread is not None:
            self._thread.join(timeout=2)
        self.sock.close()

    def _serve(self) -> None:
        import time

        while not self._stop:
            try:
                data, addr = self.sock.recvfrom(65535)
            except TimeoutError:
                continue
            except OSError:
                return
            for reply, _delay in self.controller(data, addr, time.monotonic()):
                self.sock.sendto(reply, addr)
