"""The connection bar's status light, set from what the session bridge reports (the controller
passes every exchange on; kctool.ui.controller):

green = last exchange answered exec 0 at the first attempt (or a STOP cancel with nothing to
cancel); amber = answered with an exec-code failure or after retries (or retrying now); red =
timed out or socket error. Every text is a record (`Msg`), shown again in a new language.
"""

from __future__ import annotations

import time
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP

from kctool.protocol.codec import Packet
from kctool.protocol.registry import Command
from kctool.session.events import Exchange
from kctool.ui import i18n
from kctool.ui.connection import AMBER, GOOD, RED
from kctool.ui.live_text import Msg
from kctool.ui.stop_outcome import NOTHING_TO_CANCEL

CTX = "AppController"  # the catalogue context of these texts (they were the controller's)


def _msg(source: str) -> Msg:
    """A short text kept as a record (marked for lupdate in kctool.ui.controller)."""
    return Msg(CTX, source)


def command_name(command: Command):
    """'0x16 Navigate' in the language current when it is shown."""
    return lambda: f"{command.hex} {command.name(i18n.lang())}"


class StatusLight:
    def __init__(self, bar: Any, stop_tag: object) -> None:
        """`bar`: the ConnectionBar; `stop_tag`: the tag of STOP's cancels."""
        self.bar, self.stop_tag = bar, stop_tag

    def reply(self, ex: Exchange, packet: Packet, rtt: float) -> None:
        when = time.strftime("%H:%M:%S")
        name = command_name(ex.command)  # kept as a record: rendered again in a new language
        code = packet.exec_code
        if ex.tag is self.stop_tag and code == NOTHING_TO_CANCEL:  # a cancel with nothing to cancel: calm
            self.bar.set_status(GOOD, Msg(CTX, QT_TRANSLATE_NOOP("AppController", "{cmd}: nothing to stop at {when}"),
                                          cmd=name, when=when), _msg("nothing to stop"))
        elif code not in (0, None):
            self.bar.set_status(AMBER, Msg(CTX, QT_TRANSLATE_NOOP(
                "AppController", "{cmd}: answered exec 0x{code:02X} ({meaning}) at {when}"),
                cmd=name, code=code, meaning=lambda: packet.exec_meaning(i18n.lang()), when=when),
                f"exec 0x{code:02X}")
        elif ex.attempts > 1:
            self.bar.set_status(AMBER, Msg(CTX, QT_TRANSLATE_NOOP(
                "AppController", "{cmd}: answered after {n} attempts ({ms} ms) at {when}"),
                cmd=name, n=ex.attempts, ms=f"{rtt * 1000:.1f}", when=when),
                Msg(CTX, QT_TRANSLATE_NOOP("AppController", "{n} tries"), n=ex.attempts))
        else:
            self.bar.set_status(GOOD, Msg(CTX, QT_TRANSLATE_NOOP("AppController", "{cmd}: answered in {ms} ms at {when}"),
                                          cmd=name, ms=f"{rtt * 1000:.1f}", when=when), f"{rtt * 1000:.1f} ms")

    def timed_out(self, ex: Exchange) -> None:
        self.bar.set_status(RED, Msg(CTX, QT_TRANSLATE_NOOP(
            "AppController", "{cmd}: no reply from {ep} within {ms} ms ({n} attempt(s)) at {when}"),
            cmd=command_name(ex.command), ep=ex.endpoint, ms=int(ex.timeout * 1000),
            n=ex.attempts, when=time.strftime("%H:%M:%S")), _msg("no reply"))

    def retrying(self, ex: Exchange, attempt: int) -> None:
        self.bar.set_status(AMBER, Msg(CTX, QT_TRANSLATE_NOOP("AppController", "{cmd}: no reply yet, attempt {n}"),
                                       cmd=ex.command.hex, n=attempt), _msg("retrying"))

    def socket_error(self, text: Msg) -> None:
        self.bar.set_status(RED, text, _msg("socket error"))
