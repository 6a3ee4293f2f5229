"""Send task / Start / Cancel of a task editor (kctool.ui.tasks.segment_editor): the upload of the
split task as a `BridgeUpload` over the controller's `SessionBridge` (so arming and STOP apply
as for every sender), its progress and outcome, and the start command (0xF0 / 0xE1 control 3).

A thin controller: it drives the editor's progress bar, buttons, status line and log (records,
so they are shown again in a new language) and emits the editor's `upload_finished`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject

from kctool.errors import KctoolError
from kctool.protocol import labels
from kctool.protocol.diagnostics import Severity
from kctool.tasks import UploadFinished, UploadState, split_task
from kctool.ui import i18n
from kctool.ui.live_text import Msg, Text, render, text_of
from kctool.ui.tasks.texts import CONTEXT
from kctool.ui.tasks.upload_bridge import BridgeUpload

if TYPE_CHECKING:
    from kctool.ui.tasks.segment_editor import TaskEditor


class TaskSender(QObject):
    def __init__(self, editor: TaskEditor) -> None:
        super().__init__(editor)
        self.editor = editor
        self.upload: BridgeUpload | None = None
        self.start_exchange: Any = None
        self.last_result: UploadFinished | None = None

    @property
    def busy(self) -> bool:
        """An upload is running."""
        return self.upload is not None and not self.upload.uploader.finished

    # -- the upload ----------------------------------------------------------------------------
    def send(self, faults: dict[int, dict[str, Any]] | None = None, timeout_ms: int | None = None) -> bool:
        """Split the task and upload it through the bridge; False (and a problem shown) if the task
        cannot go out. `faults` is the uploader's fault option ({packet index: {field: value}})."""
        ed = self.editor
        if ed.bridge is None or self.busy:
            return False
        bad = [f for f in ed.findings if f.severity >= Severity.ERROR]
        if bad:
            ed.show_problem(Msg(CONTEXT, "Send task"), Text.join("\n", [f.describe() for f in bad[:10]]))
            return False
        try:
            packets = split_task(None, ed.task)
            refused = ed.bridge.refusal(int(ed.kind), packets[0]) if packets else ""
            if refused:  # the bridge's gate (arming) would refuse the first packet: say so up front
                ed.show_problem(Msg(CONTEXT, "Send task"), refused)
                return False
            self.upload = BridgeUpload(ed.bridge, packets, kind=ed.kind, faults=faults,
                                       timeout_ms=timeout_ms, parent=self)
        except KctoolError as e:
            ed.show_problem(Msg(CONTEXT, "Send task"), text_of(e))
            return False
        up = self.upload
        up.packet_sent.connect(self.on_upload_packet_sent)
        up.packet_acked.connect(self.on_upload_packet_acked)
        up.finished.connect(self.on_upload_finished)
        ed.progress.setRange(0, len(packets))
        ed.progress.setValue(0)
        ed._set_status(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "{cmd}: {n} packet(s)…"),
                           cmd=ed.kind.hex, n=len(packets)))
        kind = ed.kind
        ed.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "{kind}: {segments} segment(s) in {packets} packet(s)"),
                        kind=lambda: kind.label(i18n.lang()), segments=len(ed.task.segments), packets=len(packets)))
        ed.cancel_button.setEnabled(True)
        ed.send_button.setEnabled(False)
        up.start()
        return True

    def cancel(self) -> None:
        if self.upload is not None:
            self.upload.cancel()

    def _packet_args(self, index: int) -> dict[str, Any]:
        st = self.upload.status[index]
        return dict(n=index + 1, total=len(self.upload.status), at=st.at, segments=st.segments)

    def on_upload_packet_sent(self, index: int) -> None:
        self.editor.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP(
            "TaskEditor", "packet {n}/{total}{at}, {segments} segment(s): sent"), **self._packet_args(index)))

    def on_upload_packet_acked(self, index: int, progress) -> None:
        rtt = self.upload.status[index].rtt
        self.editor.progress.setValue(progress.packets_done)
        self.editor.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP(
            "TaskEditor", "packet {n}/{total}{at}, {segments} segment(s): acknowledged ({ms} ms)"),
            ms=f"{(rtt or 0) * 1000:.0f}", **self._packet_args(index)))

    def on_upload_finished(self, result: UploadFinished) -> None:
        ed = self.editor
        ed.progress.setValue(result.progress.packets_done)
        ed.cancel_button.setEnabled(False)
        self.last_result = result
        text = Msg(None, "{t}", t=lambda: self.result_text(result))
        ed._set_status(text, error=result.state is not UploadState.DONE)
        ed.log_line(text)
        ed.recheck()
        ed.upload_finished.emit(result)

    @staticmethod
    def result_text(result: UploadFinished) -> str:
        """The upload's outcome in the user's language (again after a language change)."""
        text = render(result.text)  # the uploader's own sentence, in the current language
        if result.exec_code is not None:
            meaning = labels.text(result.meaning_zh, result.meaning_en, i18n.lang())
            text = f"0x{result.exec_code:02X} {meaning} — {text}"
        return text

    # -- start ---------------------------------------------------------------------------------
    def start(self):
        """Send the start command; the reply is shown in the status line. Returns the exchange."""
        ed = self.editor
        if ed.bridge is None or ed.start_request is None:
            return None
        code, body = ed.start_request
        try:
            ex = ed.bridge.request(code, body, tag=("task", "start"))
        except KctoolError as e:
            ed.show_problem(Msg(CONTEXT, "Start"), text_of(e))
            return None
        self.start_exchange = ex
        ed.bridge.reply_received.connect(self._on_start_reply)
        return ex

    def _on_start_reply(self, ex, packet, _rtt) -> None:
        if ex is not self.start_exchange:
            return
        self.editor.bridge.reply_received.disconnect(self._on_start_reply)
        text = Msg(None, "0x{cmd:02X}: exec 0x{code:02X} {meaning}", cmd=ex.command.code, code=packet.exec_code,
                   meaning=lambda: packet.exec_meaning(i18n.lang()))
        self.editor._set_status(text)
        self.editor.log_line(text)
