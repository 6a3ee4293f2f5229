"""The GUI's adapter for a checklist run: the controller's bridge, its gate and its STOP.

`ChecklistDriver` carries out the engine's operations without blocking the GUI thread:

- `Send` goes through ``controller.gate_reason`` (connected? armed?) and then
  ``controller.bridge.request`` — the same gate every GUI sender passes, so arming applies
  exactly as for the window's Send, and the controller's MotionTracker sees every exchange (STOP
  knows what the checklist started);
- `Sleep` is a single-shot QTimer; `Ask` emits ``prompt_requested`` and waits for `answer()`;
- `Upload` is a `BridgeUpload` (the task editors' uploader).

`stop()` (the dock's Stop, and the window's STOP via ``window.stop_requested``) aborts the run
at once: the exchange the run waits for is cancelled, the engine marks the step failed and the
rest skipped; the cancels go out through ``controller.stop()`` — the one STOP.

Signals:
    step_changed(int index)          a step's state changed (engine listener)
    prompt_requested(int index, str) a prompt step waits for `answer(passed, comment)`
    finished()                       the run (or the single step) ended
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QObject, QTimer, Signal

from kctool.checklists import Answer, Ask, ChecklistRun, Refused, Send, Sleep, Upload, UploadOutcome
from kctool.errors import KctoolError
from kctool.tasks import UploadState


class _Tag:
    def __repr__(self) -> str:
        return "<checklist>"


class ChecklistDriver(QObject):
    step_changed = Signal(int)
    prompt_requested = Signal(int, str)
    finished = Signal()

    def __init__(self, controller, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.controller = controller
        self.run: ChecklistRun | None = None
        self._tag = _Tag()
        self._waiting: Any = None  # the Exchange, QTimer, BridgeUpload or "prompt" the run waits on
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self.on_timer_timeout)
        b = controller.bridge
        b.reply_received.connect(self.on_bridge_reply_received)
        b.timed_out.connect(self.on_bridge_timed_out)
        b.cancelled.connect(self.on_bridge_cancelled)

    @property
    def busy(self) -> bool:
        return self.run is not None and self.run.running

    # control ------------------------------------------------------------------------------------
    def start(self, run: ChecklistRun, index: int = 0, *, single: bool = False) -> None:
        """Run from `index` to the end, or (`single`) that step alone."""
        if self.busy:
            return
        self.run = run
        run.listener = self._on_step
        self._carry_out(run.step(index) if single else run.start(index))

    def stop(self, reason: str = "") -> None:
        """Abort the running checklist (the controller's STOP sends the cancels)."""
        if not self.busy:
            return
        waiting, self._waiting = self._waiting, None
        self._timer.stop()
        if hasattr(waiting, "state") and not waiting.done:  # an Exchange
            self.controller.bridge.cancel(waiting)
        elif hasattr(waiting, "uploader"):
            waiting.finished.disconnect(self.on_upload_finished)
            waiting.cancel()
        self.run.abort(reason or self.tr("STOP"))
        self.finished.emit()

    def answer(self, passed: bool, comment: str = "") -> None:
        if self._waiting == "prompt":
            self._resume(Answer(passed, comment))

    # operations ---------------------------------------------------------------------------------
    def _carry_out(self, op: Any) -> None:
        if op is None:
            self._waiting = None
            self.finished.emit()
            return
        if isinstance(op, Send):
            self._send(op)
        elif isinstance(op, Sleep):
            self._waiting = self._timer
            self._timer.start(max(0, int(op.seconds * 1000)))
        elif isinstance(op, Ask):
            self._waiting = "prompt"
            self.prompt_requested.emit(self.run.current if self.run.current is not None else -1, op.text)
        elif isinstance(op, Upload):
            self._upload(op)

    def _resume(self, result: Any) -> None:
        self._waiting = None
        if self.run is None or not self.run.running:
            return
        self._carry_out(self.run.resume(result))

    def _later(self, result: Any) -> None:
        """Resume from the event loop, never from inside a bridge call (no re-entry)."""
        self._waiting = None
        QTimer.singleShot(0, lambda: self._resume(result))

    def _send(self, op: Send) -> None:
        c = self.controller
        why = c.gate_reason(op.command, op.body)
        if why:
            self._later(Refused(why))
            return
        try:
            ex = c.bridge.request(op.command, op.body, tag=self._tag, timeout_ms=op.timeout_ms)
        except KctoolError as exc:  # the gate's SendRefused, or a value the protocol refuses
            self._later(Refused(str(exc)))
            return
        self._waiting = ex
        if ex.done:
            self._later(ex)

    def _upload(self, op: Upload) -> None:
        from kctool.ui.tasks.upload_bridge import BridgeUpload

        c = self.controller
        why = c.gate_reason(op.command, op.packets[0] if op.packets else {})
        if why:
            self._later(Refused(why))
            return
        up = BridgeUpload(c.bridge, op.packets, kind=op.command, timeout_ms=op.timeout_ms, parent=self)
        up.finished.connect(self.on_upload_finished)
        self._waiting = up
        up.start()

    # slots --------------------------------------------------------------------------------------
    def _on_step(self, index: int, _result) -> None:
        self.step_changed.emit(index)

    def _exchange_ended(self, ex) -> None:
        if ex is self._waiting:
            self._later(ex)

    def on_bridge_reply_received(self, ex, _packet, _rtt: float) -> None:
        self._exchange_ended(ex)

    def on_bridge_timed_out(self, ex) -> None:
        self._exchange_ended(ex)

    def on_bridge_cancelled(self, ex) -> None:
        self._exchange_ended(ex)

    def on_timer_timeout(self) -> None:
        if self._waiting is self._timer:
            self._resume(None)

    def on_upload_finished(self, result) -> None:
        up = self._waiting
        if up is None or not hasattr(up, "uploader"):
            return
        exchanges = [st.exchange for st in up.status if st.exchange is not None]
        up.deleteLater()
        self._later(UploadOutcome(result.state is UploadState.DONE, result.text, exchanges))
