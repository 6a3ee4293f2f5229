"""The order editor's link to the vehicle: 0xAE orders and 0xB2 instant actions sent through
the session bridge (so arming and STOP apply as for every sender), their replies, and Follow —
the 0xB1 subscription to 0xAF (`FOLLOW_INTERVAL_MS` / `FOLLOW_DURATION_MS`; the session renews it).

All requests are tagged ``("order", n)`` so other panels can ignore them.

Signals:
    message(object): a line for the editor's result label, a `Msg` record (shown again in the
        new language after a switch).
    answered(str, int): what was answered ("order", "extend", "pause", "resume", "cancel") and
        its exec code.
    status_received(object): a 0xAF packet, the reply to Follow's first query or a push.
"""

from __future__ import annotations

import itertools
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal

from kctool.errors import KctoolError
from kctool.ui.live_text import Msg, render, text_of

AGV_STATUS, SUBSCRIBE = 0xAF, 0xB1
FOLLOW_INTERVAL_MS = 200
FOLLOW_DURATION_MS = 10_000
CTX = "OrderEditor"
# what a request was, named as its button
_WHAT = {"order": QT_TRANSLATE_NOOP("OrderEditor", "Send order"),
         "extend": QT_TRANSLATE_NOOP("OrderEditor", "Extend order"),
         "pause": QT_TRANSLATE_NOOP("OrderEditor", "Pause"),
         "resume": QT_TRANSLATE_NOOP("OrderEditor", "Resume"),
         "cancel": QT_TRANSLATE_NOOP("OrderEditor", "Cancel")}


class OrderLink(QObject):
    message = Signal(object)
    answered = Signal(str, int)
    status_received = Signal(object)

    def __init__(self, bridge: Any, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.bridge = bridge
        self.last_exec_code: int | None = None
        self._pending: dict[int, str] = {}  # exchange id → what it was ("order", "extend", "pause" …)
        self._tags = itertools.count(1)
        self._sub: Any = None
        bridge.reply_received.connect(self.on_bridge_reply_received)
        bridge.timed_out.connect(self.on_bridge_timed_out)
        bridge.pushed.connect(self.on_bridge_pushed)

    @staticmethod
    def what_msg(what: str) -> Msg:
        return Msg(CTX, _WHAT[what]) if what in _WHAT else Msg.plain(what)

    @staticmethod
    def what_text(what: str) -> str:
        return render(OrderLink.what_msg(what))

    def request(self, command: int, body: dict, what: str) -> bool:
        """Send `body`; False (the reason in `message`) when the bridge refused it."""
        try:
            ex = self.bridge.request(command, body, tag=("order", next(self._tags)))
        except KctoolError as e:
            self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("OrderEditor", "Not sent: {0}"), text_of(e)))
            return False
        self._pending[ex.id] = what
        self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("OrderEditor", "{0}: sent, waiting for the reply…"),
                              self.what_msg(what)))
        return True

    # -- replies -------------------------------------------------------------------------------
    def on_bridge_reply_received(self, ex: Any, packet: Any, rtt: float) -> None:
        what = self._pending.pop(ex.id, None)
        if what is not None:
            code = packet.exec_code
            self.last_exec_code = code
            self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("OrderEditor", "{0}: exec 0x{1:02X} {2} · {3:.0f} ms"),
                                  self.what_msg(what), code, packet.exec_meaning, rtt * 1000))
            self.answered.emit(what, code)
            return
        tag = ex.tag
        if isinstance(tag, tuple) and tag[:1] == ("order",) and ex.command.code == AGV_STATUS:
            self.status_received.emit(packet)

    def on_bridge_timed_out(self, ex: Any) -> None:
        what = self._pending.pop(ex.id, None)
        if what is not None:
            self.last_exec_code = None
            self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("OrderEditor", "{0}: no reply (timed out)"),
                                  self.what_msg(what)))

    def on_bridge_pushed(self, sub: Any, packet: Any) -> None:
        if sub is self._sub or (self._sub is not None and getattr(sub, "id", None) == self._sub.id):
            if packet.command is not None and packet.command.code == AGV_STATUS:
                self.status_received.emit(packet)

    # -- follow --------------------------------------------------------------------------------
    @property
    def following(self) -> bool:
        return self._sub is not None

    def follow(self, on: bool) -> bool:
        """Subscribe to 0xAF (and ask once at once) or end the subscription; False when the
        subscription was refused (the reason in `message`)."""
        if on and self._sub is None:
            try:
                self._sub = self.bridge.subscribe([(AGV_STATUS, FOLLOW_INTERVAL_MS, FOLLOW_DURATION_MS)],
                                                  tag=("order", "follow"))
            except KctoolError as e:
                self.message.emit(Msg(CTX, QT_TRANSLATE_NOOP("OrderEditor", "Cannot follow: {0}"), text_of(e)))
                return False
            self.bridge.request(AGV_STATUS, tag=("order", "status"))  # at once, before the first push
        elif not on and self._sub is not None:
            sub, self._sub = self._sub, None
            self.bridge.unsubscribe(sub)
        return True
