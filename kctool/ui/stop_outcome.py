"""What a STOP round did, in words an engineer trusts: a cancel answered "conflicts with the
navigation state" (exec 0x80) means there was nothing of that kind to stop — calm, not an alarm.

    outcome = StopOutcome.of(exchanges)
    outcome.kind      "ok" (stopped, or nothing to stop), "bad" (a cancel failed), "timeout"
    outcome.html()    the reply panel's banner;  outcome.plain()  the status bar line
"""

from __future__ import annotations

from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication

from kctool.protocol import ExecCode
from kctool.session.events import Exchange, ExchangeState
from kctool.ui import i18n

#: the exec code a controller answers to a cancel when no navigation of that kind runs
NOTHING_TO_CANCEL = int(ExecCode.CONFLICT)


def _tr(text: str) -> str:
    return QCoreApplication.translate("StopOutcome", text)


def _kind_of(ex: Exchange) -> str:
    from kctool.ui.controller import LASER, MAGNETIC, ORDER, QR, motion_effect

    eff = motion_effect(ex.command.code, ex.body)
    kind = eff[0] if eff is not None else None
    return {LASER: QCoreApplication.translate("StopOutcome", "laser navigation"), QR: QCoreApplication.translate("StopOutcome", "QR task"), MAGNETIC: QCoreApplication.translate("StopOutcome", "magnetic task"),
            ORDER: QCoreApplication.translate("StopOutcome", "dispatch order")}.get(kind, ex.command.name(i18n.lang()))


@dataclass
class StopOutcome:
    stopped: list[Exchange]
    nothing: list[Exchange]
    failed: list[Exchange]
    silent: list[Exchange]  # timed out or cancelled

    @classmethod
    def of(cls, exchanges: list[Exchange]) -> "StopOutcome":
        out = cls([], [], [], [])
        for ex in exchanges:
            if ex.reply is None:
                out.silent.append(ex)
            elif (ex.reply.exec_code or 0) == 0:
                out.stopped.append(ex)
            elif ex.reply.exec_code == NOTHING_TO_CANCEL:
                out.nothing.append(ex)
            else:
                out.failed.append(ex)
        return out

    @property
    def kind(self) -> str:
        if self.failed:
            return "bad"
        if self.silent:
            return "timeout"
        return "ok"

    def headline(self) -> str:
        if self.failed or self.silent:
            return QCoreApplication.translate("StopOutcome", "STOP: check the vehicle — not every cancel was confirmed")
        if self.stopped:
            return QCoreApplication.translate("StopOutcome", "STOP: stopped {what}").format(what=", ".join(_kind_of(ex) for ex in self.stopped))
        return QCoreApplication.translate("StopOutcome", "Nothing to stop: no navigation task was running")

    def details(self) -> list[str]:
        lang = i18n.lang()
        lines = []
        for ex in self.stopped:
            lines.append(QCoreApplication.translate("StopOutcome", "{cmd}: cancelled ({what})").format(cmd=ex.command.hex, what=_kind_of(ex)))
        for ex in self.nothing:
            lines.append(QCoreApplication.translate("StopOutcome", "{cmd}: nothing to stop (no {what})").format(cmd=ex.command.hex, what=_kind_of(ex)))
        for ex in self.failed:
            code = ex.reply.exec_code
            lines.append(QCoreApplication.translate("StopOutcome", "{cmd}: refused, exec 0x{code:02X} {meaning}").format(
                cmd=ex.command.hex, code=code, meaning=ex.reply.exec_meaning(lang)))
        for ex in self.silent:
            lines.append(QCoreApplication.translate("StopOutcome", "{cmd}: no reply").format(cmd=ex.command.hex) if ex.state is ExchangeState.TIMED_OUT
                         else QCoreApplication.translate("StopOutcome", "{cmd}: not sent (cancelled)").format(cmd=ex.command.hex))
        return lines

    def plain(self) -> str:
        return self.headline() + " · " + " · ".join(self.details())

    def html(self) -> str:
        esc = (lambda t: t.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;"))
        items = "<br>".join(esc(line) for line in self.details())
        return f"<b>{esc(self.headline())}</b><br><span style='font-size:small'>{items}</span>"
