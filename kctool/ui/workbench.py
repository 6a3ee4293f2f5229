"""The central workbench: command form | live request bytes / reply, with the send bar.

The form and the hex view are linked both ways: focusing a field (or selecting a table row)
highlights its bytes; hovering bytes names the field, clicking them selects it in the form.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QEvent, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QCheckBox, QFrame, QHBoxLayout, QLabel, QPushButton, QScrollArea, QSizePolicy, QSpinBox, QSplitter,
    QToolButton, QVBoxLayout, QWidget,
)

from kctool.protocol import SPEC_AUTH_CODE
from kctool.protocol.registry import Command, Effect
from kctool.ui import i18n
from kctool.ui.commands.drive_picker import DrivePicker
from kctool.ui.forms import CommandForm
from kctool.ui.forms.problem_list import ProblemList
from kctool.ui.hexview.panel import HexPanel
from kctool.ui.preview import Preview, build_preview
from kctool.ui.reply.panel import ReplyPanel
from kctool.ui.workbench_arrangement import WorkbenchArrangement


class NoticeBar(QFrame):
    """A dismissable line above the send bar (e.g. what a preset load had to drop)."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("noticeBar")
        self.label = QLabel()
        self.label.setWordWrap(True)
        self.label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        close = QToolButton()
        close.setText("✕")
        close.setAutoRaise(True)
        close.clicked.connect(self.hide)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(8, 4, 4, 4)
        lay.addWidget(self.label, 1)
        lay.addWidget(close, 0, Qt.AlignmentFlag.AlignTop)
        self.hide()

    def show_notice(self, text: str, kind: str = "info") -> None:
        self.setProperty("kind", kind)
        self.style().unpolish(self)
        self.style().polish(self)
        self.label.setText(text)
        self.show()


class Workbench(QWidget):
    """Signals:
        send_requested(object, dict): the user asked to send (command, request body).
        repeat_changed(bool, int): the Repeat toggle (enabled, interval in ms).
        validity_changed(bool, str): whether Send is possible, and why not.
        command_picked(object): stacked (Drive), the user chose a drive command in the picker.
    """

    send_requested = Signal(object, dict)
    repeat_changed = Signal(bool, int)
    validity_changed = Signal(bool, str)
    command_picked = Signal(object)  # stacked (Drive): a drive command chosen in the picker

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._command: Command | None = None
        self._preview: Preview | None = None
        self._connected: tuple[bool, str] = (True, "")
        self._armed: tuple[bool, str] = (True, "")
        self._armed_effects: frozenset[Effect] = frozenset({Effect.MOTION})
        self._sequence = 0
        self._auth = SPEC_AUTH_CODE
        self._block_reason = ""
        #: (code, body) -> True for requests arming never gates (cancels); set by the controller
        self.arming_exempt = None

        # left: the form ---------------------------------------------------------------------
        self.command_title = QLabel()
        self.command_title.setObjectName("commandTitle")
        self.command_meta = QLabel()
        self.command_meta.setObjectName("dimLabel")
        self.command_meta.setTextFormat(Qt.TextFormat.RichText)
        self.command_meta.setWordWrap(True)  # beside the drive picker in a narrow pane: a second line, not a wider pane
        self.command_help = QLabel()
        self.command_help.setObjectName("dimLabel")
        self.command_help.setWordWrap(True)

        self.form = CommandForm()
        self.form.changed.connect(self.on_form_changed)
        self.form.field_selected.connect(self.on_form_field_selected)
        self.form.relaid.connect(self.on_form_relaid)
        inner = QWidget()
        inner.setObjectName("formCanvas")
        il = QVBoxLayout(inner)
        il.setContentsMargins(10, 8, 14, 8)
        il.addWidget(self.form)
        il.addStretch(1)
        self.scroll = QScrollArea()
        self.scroll.setWidgetResizable(True)
        self.scroll.setFrameShape(QFrame.Shape.NoFrame)
        self.scroll.setWidget(inner)
        self.scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)

        self.notice = NoticeBar()
        self.problem_list = ProblemList(self._field_label)
        self.problem_list.field_activated.connect(self.on_problem_list_field_activated)
        self._problems: list[tuple[str, str]] = []

        self.error_label = QLabel()
        self.error_label.setObjectName("errorLabel")
        self.error_label.setWordWrap(True)
        self.error_label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.repeat_check = QCheckBox()
        self.repeat_check.toggled.connect(self.on_repeat_check_toggled)
        self.interval_spin = QSpinBox()
        self.interval_spin.setRange(50, 600000)
        self.interval_spin.setSingleStep(100)
        self.interval_spin.setValue(1000)
        self.interval_spin.setSuffix(" ms")
        self.interval_spin.setAccelerated(True)
        self.interval_spin.valueChanged.connect(self.on_interval_spin_valueChanged)
        self.send_button = QPushButton()
        self.send_button.setObjectName("sendButton")
        self.send_button.setDefault(True)
        self.send_button.setMinimumWidth(110)
        self.send_button.clicked.connect(self.on_send_button_clicked)
        # why Send is blocked on a line of its own over the buttons: beside them, in the middle
        # column at 1280×720, it had ~90 px and wrapped a short sentence into four lines
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.repeat_check)
        buttons.addWidget(self.interval_spin)
        buttons.addSpacing(8)
        buttons.addWidget(self.send_button)
        send_bar = QVBoxLayout()
        send_bar.setContentsMargins(10, 6, 10, 6)
        send_bar.setSpacing(4)
        send_bar.addWidget(self.error_label)
        send_bar.addLayout(buttons)
        send_frame = QFrame()
        send_frame.setObjectName("sendBar")
        send_frame.setLayout(send_bar)

        head = QVBoxLayout()
        head.setContentsMargins(12, 10, 12, 6)
        head.setSpacing(2)
        # stacked (Drive): the drive commands one choice away, the command list being elsewhere
        self.drive_picker = DrivePicker()
        self.drive_picker.command_picked.connect(self.command_picked)
        self.drive_picker.hide()
        head.addWidget(self.command_title)
        pick_row = QHBoxLayout()  # the picker and the command's effect on one line: height for the form
        pick_row.setSpacing(10)
        pick_row.addWidget(self.drive_picker)
        pick_row.addWidget(self.command_meta, 1)
        head.addLayout(pick_row)
        head.addWidget(self.command_help)
        left = QWidget()
        ll = QVBoxLayout(left)
        ll.setContentsMargins(0, 0, 0, 0)
        ll.setSpacing(0)
        ll.addLayout(head)
        line = QFrame()
        line.setFrameShape(QFrame.Shape.HLine)
        line.setObjectName("separator")
        ll.addWidget(line)
        ll.addWidget(self.scroll, 1)
        ll.addWidget(self.problem_list)
        ll.addWidget(self.notice)
        ll.addWidget(send_frame)

        # right: request bytes and reply -----------------------------------------------------------
        self.hex_panel = HexPanel()
        self.hex_panel.field_clicked.connect(self.on_hex_panel_field_clicked)
        self.reply_panel = ReplyPanel()
        rw = QWidget()
        rl = QVBoxLayout(rw)
        rl.setContentsMargins(8, 8, 8, 8)
        rl.addWidget(self.hex_panel)
        rw2 = QWidget()
        rl2 = QVBoxLayout(rw2)
        rl2.setContentsMargins(8, 8, 8, 8)
        rl2.addWidget(self.reply_panel)
        self.right_splitter = QSplitter(Qt.Orientation.Vertical)
        self.right_splitter.setObjectName("rightSplitter")
        self.right_splitter.addWidget(rw)
        self.right_splitter.addWidget(rw2)
        self.right_splitter.setStretchFactor(0, 2)
        self.right_splitter.setStretchFactor(1, 3)
        self.right_splitter.setChildrenCollapsible(False)

        self.main_splitter = QSplitter(Qt.Orientation.Horizontal)
        self.main_splitter.setObjectName("mainSplitter")
        self.main_splitter.addWidget(left)
        self.main_splitter.addWidget(self.right_splitter)
        self.main_splitter.setStretchFactor(0, 5)
        self.main_splitter.setStretchFactor(1, 6)
        self.main_splitter.setChildrenCollapsible(False)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.main_splitter)
        self.arrangement = WorkbenchArrangement(self, left, rw, rw2)

        self._tooltip_timer = QTimer(self)
        self._tooltip_timer.setSingleShot(True)
        self._tooltip_timer.setInterval(150)
        self._tooltip_timer.timeout.connect(self.on_tooltip_timer_timeout)

        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    # public -----------------------------------------------------------------------------------

    def retranslate(self, *_args) -> None:
        self.repeat_check.setText(self.tr("Repeat every"))
        self.repeat_check.setToolTip(self.tr("Send the current request again at this interval until "
                                             "unchecked or STOP"))
        self.send_button.setText(self.tr("Send"))  # (its tooltip: _update_send_state, below)
        self.hex_panel.set_title(self.tr("Request"))
        self.arrangement.retranslate()
        self.problem_list.retranslate()
        self._update_header()
        self._update_send_state()

    def command(self) -> Command | None:
        return self._command

    def is_compact(self) -> bool:
        return self.arrangement.stacked

    def set_compact(self, on: bool) -> None:
        """Stacked (the Drive workspace) or side by side (`WorkbenchArrangement`)."""
        self.arrangement.set_stacked(on)

    def default_sizes(self) -> None:
        self.arrangement.default_sizes()

    def splitter_states(self) -> tuple[bytes, bytes]:
        return self.arrangement.splitter_states()

    def show_reply_tab(self) -> None:
        self.arrangement.show_reply_fields()

    def body(self) -> dict:
        return self.form.body()

    def request_bytes(self) -> bytes | None:
        """The datagram the form currently describes (None while it is invalid)."""
        return None if self._preview is None else self._preview.data

    def set_command(self, command: Command | None, body: dict | None = None) -> None:
        if command is not self._command and self.repeat_check.isChecked():
            self.repeat_check.setChecked(False)
        self._command = command
        self.drive_picker.show_command(command)
        self.notice.hide()
        self._update_header()
        self.form.set_command(command, body)
        self.scroll.verticalScrollBar().setValue(0)
        QTimer.singleShot(0, self, self._show_first_problem)  # after the new form's change is handled

    def _show_first_problem(self) -> None:
        """A command whose form starts with a field to fill (0x16's target point id) shows that
        field: in Drive's short form it is below the fold (nothing is focused or selected)."""
        if not self._problems or not self._problems[0][0]:
            return
        w = self.form.locate(self._problems[0][0], select=False)
        inner = self.scroll.widget()
        if w is not None and w.isVisibleTo(inner):
            QCoreApplication.sendPostedEvents(None, QEvent.Type.LayoutRequest)  # the new form's geometry
            self.scroll.ensureWidgetVisible(w, 4, max(4, self.scroll.viewport().height() // 4))

    def set_body(self, body: dict) -> None:
        self.form.set_body(body)

    def set_preview_header(self, *, sequence: int | None = None, auth_code: bytes | None = None) -> None:
        """Header values the preview shows (the session's next sequence number, its auth code)."""
        if sequence is not None:
            self._sequence = sequence
        if auth_code is not None:
            self._auth = auth_code
        self.on_form_changed()

    def set_connected(self, connected: bool, reason: str = "") -> None:
        self._connected = (connected, reason)
        self._update_send_state()

    def set_armed(self, armed: bool, reason: str = "", effects=None) -> None:
        """`effects`: which command effects arming gates (default: Effect.MOTION only)."""
        self._armed = (armed, reason)
        if effects is not None:
            self._armed_effects = frozenset(effects)
        self._update_send_state()

    def send_block_reason(self) -> str:
        """Why Send is disabled now ("" when it is enabled)."""
        return self._block_reason

    def can_send(self) -> bool:
        return not self._block_reason

    def send(self) -> bool:
        """Emit `send_requested` for the current form, if it can be sent."""
        if self._command is None or not self.can_send():
            return False
        self.show_reply_tab()
        self.send_requested.emit(self._command, self.form.body())
        return True

    def stop_repeat(self) -> None:
        self.repeat_check.setChecked(False)

    # internals --------------------------------------------------------------------------------

    def _update_header(self) -> None:
        cmd = self._command
        lang = i18n.lang()
        if cmd is None:
            self.command_title.setText(self.tr("No command selected"))
            self.command_meta.setText("")
            self.command_help.setText("")
            self.command_help.hide()
            return
        self.command_title.setText(f"{cmd.hex}  {cmd.name(lang)}")
        effects = {Effect.READ: (self.tr("read"), "#2e7d32"), Effect.WRITE: (self.tr("write"), "#b26a00"),
                   Effect.MOTION: (self.tr("motion"), "#c62828")}
        text, colour = effects[cmd.effect]
        self.command_meta.setText(
            f"<span style='color:{colour}; font-weight:600'>● {text}</span> &nbsp;·&nbsp; "
            f"{cmd.group.label(lang)} &nbsp;·&nbsp; <code>{cmd.key}</code> &nbsp;·&nbsp; §{cmd.section}")
        help_text = cmd.help(lang)
        self.command_help.setText(help_text)
        self.command_help.setVisible(bool(help_text))

    def _update_send_state(self) -> None:
        reason, listed = "", False
        pv = self._preview
        if self._command is None:
            reason = self.tr("Select a command first")
        elif not self._connected[0]:
            reason = self._connected[1] or self.tr("Not connected")
        elif self._command.effect in self._armed_effects and not self._armed[0] and not (
                self.arming_exempt is not None and self.arming_exempt(self._command.code, self.form.body())):
            reason = self._armed[1] or self.tr("Motion commands are disarmed")
        elif self._problems:
            listed = self.problem_list.isVisibleTo(self)
            path, msg = self._problems[0]
            first = f"{path}: {msg}" if path else msg
            reason = first if len(self._problems) == 1 else self.tr("{first} (and {n} more invalid field(s))").format(
                first=first, n=len(self._problems) - 1)
        elif pv is not None and pv.data is None:
            reason = pv.error
        changed = reason != self._block_reason
        self._block_reason = reason
        self.send_button.setEnabled(not reason)
        # the fields' reasons are listed (and linked) just above the bar: said once, there
        # (the disabled Send says the first in its tooltip)
        self.error_label.setText(reason)
        self.error_label.setToolTip(reason)
        self.error_label.setVisible(bool(reason) and not listed)
        self.send_button.setToolTip(reason or self.tr("Send the request (Ctrl+Enter)"))
        if reason and self.repeat_check.isChecked():
            self.repeat_check.setChecked(False)
        if changed:
            self.validity_changed.emit(not reason, reason)

    def on_form_changed(self) -> None:
        cmd = self._command
        if cmd is None:
            self._preview = None
            self.hex_panel.clear()
            self._update_send_state()
            return
        problems = self.form.problems()  # every invalid or missing field: nothing is encoded from them
        if problems:
            path, msg = problems[0]
            self._preview = Preview(None, None, path, f"{path}: {msg}")
        else:
            self._preview = build_preview(cmd, self.form.body(), sequence=self._sequence, auth_code=self._auth)
            if self._preview.data is None:  # the codec's own check (declared ranges, sizes …)
                problems = [(self._preview.error_path or "", self._preview.error)]
        self._problems = problems
        self.problem_list.set_problems(problems)
        pv = self._preview
        if pv.data is not None:
            self.hex_panel.set_packet(pv.data, pv.packet, notes=self.form.conversions())
            self.hex_panel.mark_error_path(None)
            self.form.set_error(None)
            self._tooltip_timer.start()
        else:
            self.form.set_errors(problems)
            self.hex_panel.show_unbuilt(pv.error)
        self._update_send_state()

    def problems(self) -> list[tuple[str, str]]:
        """(path, reason) of every field that blocks Send now."""
        return list(self._problems)

    def _field_label(self, path: str) -> str:
        w = self.form.locate(path, select=False) if path else None
        f = getattr(w, "field", None)
        return f.meta.label(i18n.lang()) if f is not None else ""

    def on_problem_list_field_activated(self, path: str) -> None:
        self.form.select_path(path)

    def on_tooltip_timer_timeout(self) -> None:
        pv = self._preview
        if pv is not None and pv.packet is not None:
            self.form.update_tooltips({s.path: s for s in pv.packet.spans or []})

    def on_form_relaid(self) -> None:
        self._tooltip_timer.start()

    def on_form_field_selected(self, path: str) -> None:
        self.hex_panel.highlight_path("body." + path if path else None)

    def on_hex_panel_field_clicked(self, path: str) -> None:
        if path.startswith("body."):
            self.form.select_path(path[len("body."):])

    def on_send_button_clicked(self) -> None:
        self.send()

    def on_repeat_check_toggled(self, on: bool) -> None:
        if on and not self.can_send():
            self.repeat_check.setChecked(False)
            return
        self.repeat_changed.emit(on, self.interval_spin.value())

    def on_interval_spin_valueChanged(self, value: int) -> None:
        if self.repeat_check.isChecked():
            self.repeat_changed.emit(True, value)
