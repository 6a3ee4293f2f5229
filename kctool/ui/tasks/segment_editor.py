"""The QR (0xF1/0xF5/0xF6/0xF7) and magnetic (0xE0) task editors.

The vendor tool's workflow, with the arithmetic done for the user: fill one segment's fields
(a form generated from the segment layout), 存入任务段参数 / Store segment, repeat; edit the list;
set the few task parameters; read the findings of `check_task`; Send. Offsets, counts, path
sequence numbers and the split into packets come from `kctool.tasks`, never typed.

Widgets never touch sockets: Send task / Start / Cancel are `TaskSender` (task_sender.py), an
upload a `BridgeUpload` (upload_bridge.py) over the controller's `SessionBridge`.

Files and presets: Save…/Load… write and read a task JSON file (`kctool.tasks.jsonfile`);
Save as preset… hands `task_dict()` to the saver the app wires (`set_preset_saver`; the
Presets dock asks for name and note), and `load_task_dict` takes a task preset back.

Signals (both editors):
    changed(): the task changed (segments, parameters, kind, a file loaded).
    upload_finished(object): the `UploadFinished` of the last upload.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, Signal
from PySide6.QtGui import QIcon
from PySide6.QtWidgets import (
    QComboBox, QFileDialog, QHBoxLayout, QLabel, QListWidget, QListWidgetItem,
    QMessageBox, QPlainTextEdit, QProgressBar, QPushButton, QSplitter, QStyle, QTabWidget, QVBoxLayout, QWidget,
)

from kctool import protocol as p
from kctool.errors import KctoolError
from kctool.protocol.commands.magnetic import MagneticControl
from kctool.protocol.commands.qr import QrControl
from kctool.protocol.diagnostics import Severity
from kctool.tasks import (
    Finding, Task, TaskError, TaskFileError, TaskKind, check_task, load_task,
    packet_ranges, save_task, segments_from_map, split_task, task_from_dict, task_to_dict,
)
from kctool.ui import i18n
from kctool.ui.hexview.panel import HexPanel
from kctool.ui.live_text import Msg, Text, concat, render, text_of
from kctool.ui.tasks.segment_list import SegmentListEditor
from kctool.ui.tasks.task_params import TaskParamsRow
from kctool.ui.tasks.texts import CONTEXT, tr
from kctool.ui.tasks.task_sender import TaskSender
from kctool.ui.tasks.upload_bridge import BridgeUpload

QR_KINDS = (TaskKind.QR, TaskKind.LONG_QR, TaskKind.LONG_QR_ACTIONS, TaskKind.SPLICE_QR)

_ICONS = {Severity.ERROR: QStyle.StandardPixmap.SP_MessageBoxCritical,
          Severity.WARNING: QStyle.StandardPixmap.SP_MessageBoxWarning,
          Severity.INFO: QStyle.StandardPixmap.SP_MessageBoxInformation}


class TaskEditor(QWidget):
    """What both editors share: parameters, totals, findings, Send/Cancel/progress, files.
    Subclasses build their `lists` ({table name: SegmentListEditor}) in `_build_lists`."""

    changed = Signal()
    upload_finished = Signal(object)

    #: kinds this editor accepts from a file
    kinds: tuple[TaskKind, ...] = ()

    def __init__(self, task: Task, bridge=None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.task = task
        self.bridge = bridge
        self.task_sender = TaskSender(self)  # Send task, Start, Cancel
        self.findings: list[Finding] = []
        self.message_box: QMessageBox | None = None  # the last problem shown (tests read it)
        self.param_editors: dict[str, QWidget] = {}
        self._touched: set[str] = set()
        lay = QVBoxLayout(self)
        self.top = QHBoxLayout()
        lay.addLayout(self.top)
        self.params_box = TaskParamsRow()  # the task's few parameters, on one line
        self.top.addWidget(self.params_box)
        self.top.addStretch(1)
        self.lists: dict[str, SegmentListEditor] = {}
        self.lists_area = QSplitter(Qt.Orientation.Horizontal)
        lay.addWidget(self.lists_area, 1)
        self._build_lists()
        for ed in self.lists.values():
            ed.changed.connect(self.on_list_changed)
            ed.problem.connect(self.show_problem)
            ed.row_selected.connect(self.on_list_row_selected)
        # the packet that carries the selected segment, as it will go on the wire; where it sits
        # is the editor's choice (`_place_packet_view`): never beside the lists, which made the
        # editor wider than the Tasks dock at 1280×720 (scrolled sideways, the packet cut off)
        self.packet_view = HexPanel(self)
        self.packet_view.setObjectName("task_packet_view")
        self.packet_view.hex.min_rows = 3  # a few rows of bytes under the segment table at 1280×720
        self._place_packet_view()
        self._packet_row = 0
        self.totals_label = QLabel()
        self.totals_label.setObjectName("task_totals")
        lay.addWidget(self.totals_label)
        # the findings and the log are tabs beside the packet's bytes (one click), not a band
        # under the lists: at 1280×720 that band took the rows of the table and of the bytes
        self.findings_view = QListWidget()
        self.findings_view.setObjectName("task_findings")
        self.findings_view.itemDoubleClicked.connect(self.on_findings_itemDoubleClicked)
        self.packet_view.tabs.addTab(self.findings_view, "")
        send = self.send_row = QHBoxLayout()
        self.send_button = QPushButton()
        self.send_button.clicked.connect(self.on_send_clicked)
        self.cancel_button = QPushButton()
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.on_cancel_clicked)
        self.progress = QProgressBar()
        self.progress.setRange(0, 1)
        self.progress.setValue(0)
        self.progress.setFormat("packet %v/%m")
        self.status_label = QLabel()
        self.status_label.setWordWrap(True)
        self.save_button = QPushButton()
        self.save_button.clicked.connect(self.on_save_clicked)
        self.load_button = QPushButton()
        self.load_button.clicked.connect(self.on_load_clicked)
        #: (task dict, default name) → saves a task preset; set by the app (`set_preset_saver`)
        self.preset_saver = None
        self.preset_button = QPushButton()
        self.preset_button.setObjectName("save_task_preset")
        self.preset_button.clicked.connect(self.on_preset_clicked)
        self.preset_button.setVisible(False)
        self.start_button = QPushButton()  # the task runs once started (0xF0 / 0xE1 control 3)
        self.start_button.clicked.connect(self.on_start_clicked)
        for w in (self.send_button, self.start_button, self.cancel_button, self.progress):
            send.addWidget(w)
        send.addWidget(self.status_label, 1)
        send.addWidget(self.save_button)
        send.addWidget(self.load_button)
        send.addWidget(self.preset_button)
        lay.insertLayout(0, send)  # on top: Send task, Start and the progress never below the fold
        self.log = QPlainTextEdit()
        self.log.setReadOnly(True)
        self.log.setMaximumBlockCount(500)
        self._log_records: deque[Msg | str] = deque(maxlen=500)  # what the log shows, as records
        self.log.setObjectName("task_log")
        self.packet_view.tabs.addTab(self.log, "")
        self._build_params()
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self.recheck()

    # to override ------------------------------------------------------------------------------
    def _build_lists(self) -> None:
        raise NotImplementedError

    def _attach_lists(self) -> None:
        """Point the list editors at the current task's lists."""
        raise NotImplementedError

    def _place_packet_view(self) -> None:
        """Put `packet_view` in the layout (below the lists' tables by default)."""
        self.lists_area.addWidget(self.packet_view)

    # language ---------------------------------------------------------------------------------
    def retranslate(self, *_args) -> None:
        self._retranslate_status()
        self.params_box.retranslate()
        self.send_button.setText(tr("Send task"))
        self.start_button.setText(tr("Start"))
        self.cancel_button.setText(tr("Cancel"))
        self.save_button.setText(tr("Save…"))
        self.load_button.setText(tr("Load…"))
        self.preset_button.setText(tr("Save as preset…"))
        self.progress.setFormat(tr("packet %v/%m"))
        self.packet_view.tabs.setTabText(self.packet_view.tabs.indexOf(self.log), tr("Log"))
        for ed in self.lists.values():
            ed.retranslate()
        self._build_params()
        self.recheck()

    # the task ---------------------------------------------------------------------------------
    @property
    def kind(self) -> TaskKind:
        return self.task.kind

    def set_task(self, task: Task) -> None:
        """Edit `task` (a file loaded, the kind switched); the list editors follow."""
        self.task = task
        self._touched = set(k for k in task.params if task.params.get(k) is not None)
        self._attach_lists()
        self._build_params()
        self.recheck()
        self.changed.emit()

    def _build_params(self) -> None:
        self.param_editors = self.params_box.build(self.task, self.on_param_changed)

    def on_param_changed(self, name: str) -> None:
        ed = self.param_editors[name]
        self._touched.add(name)
        self.task.params[name] = ed.get_value()
        header = self.task.header()  # derived parameters (angle limit on/off) follow
        for n, other in self.param_editors.items():
            if n != name and n not in self._touched:
                other.blockSignals(True)
                other.set_value(header.get(n))
                other.blockSignals(False)
        self.recheck()
        self.changed.emit()

    def set_param(self, name: str, value: Any) -> None:
        """Set a task parameter as the user would (the editor shows it)."""
        self.param_editors[name].set_value(value)
        self.on_param_changed(name)

    def on_list_changed(self) -> None:
        self.recheck()
        self.show_packet_of(self._packet_row)
        self.changed.emit()

    def on_list_row_selected(self, row: int) -> None:
        if row >= 0:
            self.show_packet_of(row)

    def show_packet_of(self, row: int) -> int | None:
        """Show the packet carrying segment `row` (0-based) in the packet view; returns its
        index, or None when the task cannot be split yet (the findings say why)."""
        self._packet_row = row
        try:
            packets = split_task(None, self.task)
            ranges = packet_ranges(self.task)
        except KctoolError:
            self.packet_view.clear()
            self.packet_view.set_title("")
            return None
        if not packets:
            self.packet_view.clear()
            return None
        index = next((i for i, r in enumerate(ranges) if row in r), len(packets) - 1 if row >= 0 else 0)
        sequence = self.bridge.session.peek_sequence() if self.bridge is not None else 0
        data = p.encode_request(self.task.kind.command, packets[index], sequence=sequence)
        self.packet_view.set_packet(data, p.decode(data, explain=True))
        r = ranges[index]
        title = tr("packet {n}/{total} · segments {first}–{last}").format(
            n=index + 1, total=len(packets), first=r.start + 1, last=r.stop)
        self.packet_view.set_title(title)
        return index

    # totals and findings ----------------------------------------------------------------------
    def recheck(self) -> None:
        try:
            t = self.task.totals()
            sizes = ", ".join(str(b) for b in t.packet_bytes) or "—"
            text = tr("{segments} segment(s) · {packets} packet(s) · bytes per packet: {sizes}").format(
                segments=t.segments, packets=t.packets, sizes=sizes)
        except KctoolError as e:
            text = render(text_of(e))
        if self.task.tagmarks is not None:
            text = f"{len(self.task.tagmarks)} tagmark(s) · " + text
        self.totals_label.setText(text)
        self.findings = check_task(None, self.task)
        self.findings_view.clear()
        style = self.style()
        errors: dict[str, dict[int, str]] = {name: {} for name in self.lists}
        for f in self.findings:
            item = QListWidgetItem(style.standardIcon(_ICONS.get(f.severity, _ICONS[Severity.INFO])),
                                   render(f.describe()))
            item.setData(Qt.ItemDataRole.UserRole, (f.table, f.index))
            self.findings_view.addItem(item)
            if f.index is not None and f.severity >= Severity.ERROR:
                errors.setdefault(self._table_for(f.table), {}).setdefault(f.index, render(f.text))
        for name, ed in self.lists.items():
            ed.set_row_errors(errors.get(name, {}))
        self._title_findings()
        busy = self.task_sender.busy
        self.send_button.setEnabled(not busy and self.bridge is not None and len(self.task.segments) > 0)
        self.start_button.setEnabled(not busy and self.bridge is not None and self.start_request is not None)

    def _title_findings(self) -> None:
        """The Findings tab names how many there are, with the icon of the worst."""
        tabs, i = self.packet_view.tabs, self.packet_view.tabs.indexOf(self.findings_view)
        n = len(self.findings)
        tabs.setTabText(i, tr("Findings ({n})").format(n=n) if n else tr("Findings"))
        worst = max((f.severity for f in self.findings), default=None)
        tabs.setTabIcon(i, self.style().standardIcon(_ICONS[worst]) if worst is not None and worst >= Severity.WARNING
                        else QIcon())

    def _table_for(self, table: str) -> str:
        return table if table in self.lists else next(iter(self.lists))

    def on_findings_itemDoubleClicked(self, item: QListWidgetItem) -> None:
        table, index = item.data(Qt.ItemDataRole.UserRole)
        if index is not None:
            self.lists[self._table_for(table)].select_row(index)

    # problems ---------------------------------------------------------------------------------
    def show_problem(self, title: Msg | str, text: Msg | str) -> None:
        """A message box that does not block (the event loop, and tests, go on); its line in the
        log follows a language switch where `title` and `text` are `Msg` records."""
        self.log_line(concat(title, ": ", text))
        if self.message_box is not None:
            self.message_box.close()
        box = QMessageBox(QMessageBox.Icon.Warning, render(title), render(text), QMessageBox.StandardButton.Ok, self)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose, False)
        box.open()
        self.message_box = box

    def log_line(self, text: Msg | str) -> None:
        """One line of the task log, kept as its record: a language switch shows the log again
        in the new language."""
        self._log_records.append(text)
        self.log.appendPlainText(render(text))

    def _retranslate_log(self) -> None:
        if self._log_records:
            self.log.setPlainText("\n".join(render(t) for t in self._log_records))
            self.log.verticalScrollBar().setValue(self.log.verticalScrollBar().maximum())

    def _set_status(self, text: Msg | str, error: bool = False) -> None:
        """The status line beside Send task, kept as its record (shown again after a switch)."""
        self._status_record = text
        self.status_label.setStyleSheet("color: #c62828;" if error else "")
        self.status_label.setText(render(text))

    # sending ----------------------------------------------------------------------------------
    def set_bridge(self, bridge) -> None:
        self.bridge = bridge
        self.recheck()

    def send(self, faults: dict[int, dict[str, Any]] | None = None, timeout_ms: int | None = None) -> bool:
        """Split the task and upload it through the bridge; False (and a problem shown) if the task
        cannot go out. `faults` is the uploader's fault option ({packet index: {field: value}})."""
        return self.task_sender.send(faults, timeout_ms)

    @property
    def upload(self) -> BridgeUpload | None:
        """The last upload (running or finished)."""
        return self.task_sender.upload

    @property
    def _start_exchange(self) -> Any:
        return self.task_sender.start_exchange

    def cancel_upload(self) -> None:
        self.task_sender.cancel()

    def _retranslate_status(self) -> None:
        if getattr(self, "_status_record", None) is not None:
            self.status_label.setText(render(self._status_record))
        if hasattr(self, "_log_records"):
            self._retranslate_log()

    def on_send_clicked(self) -> None:
        self.send()

    #: (command, body) that starts an uploaded task; None where the packets carry it (0xF7)
    start_request: tuple[int, dict] | None = None

    def on_start_clicked(self) -> None:
        self.start()

    def start(self):
        """Send the start command; the reply is shown in the status line. Returns the exchange."""
        return self.task_sender.start()

    def on_cancel_clicked(self) -> None:
        self.cancel_upload()

    # files ------------------------------------------------------------------------------------
    def save_to(self, path: str | Path) -> bool:
        try:
            save_task(self.task, path)
        except (KctoolError, OSError) as e:
            self.show_problem(Msg(CONTEXT, "Save…"), Text(None, "{path}: {error}", path=str(path), error=text_of(e)))
            return False
        self.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "saved {path}"), path=str(path)))
        return True

    def load_from(self, path: str | Path) -> bool:
        """Load a JSON task file; a bad file changes nothing and is reported with its lines."""
        try:
            task = load_task(path)
        except TaskFileError as e:
            self.show_problem(Msg(CONTEXT, "Load…"), e.report_text())
            return False
        except (KctoolError, OSError) as e:
            self.show_problem(Msg(CONTEXT, "Load…"), Text(None, "{path}: {error}", path=str(path), error=text_of(e)))
            return False
        if task.kind not in self.kinds:
            kind = task.kind
            self.show_problem(Msg(CONTEXT, "Load…"), Msg(CONTEXT, QT_TRANSLATE_NOOP(
                "TaskEditor", "{path}: a {kind} task does not belong here"), path=str(path),
                kind=lambda: kind.label(i18n.lang())))
            return False
        self.set_task(task)
        self.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "loaded {path}"), path=str(path)))
        return True

    # presets ----------------------------------------------------------------------------------
    def set_preset_saver(self, fn) -> None:
        """`fn(task_dict, default_name)` saves a task preset (the app wires the Presets dock)."""
        self.preset_saver = fn
        self.preset_button.setVisible(fn is not None)

    def task_dict(self) -> dict:
        """The task as its JSON file holds it (with its kind)."""
        return task_to_dict(self.task)

    def preset_name(self) -> str:
        return f"{self.kind.hex} {self.kind.label(i18n.lang())}"

    def on_preset_clicked(self) -> None:
        if self.preset_saver is not None:
            self.preset_saver(self.task_dict(), self.preset_name())

    def load_task_dict(self, doc: dict, source: str = "preset") -> bool:
        """Load a task from its JSON dict (a task preset); a bad one changes nothing."""
        try:
            task = task_from_dict(doc, path=source)
        except TaskFileError as e:
            self.show_problem(Msg(CONTEXT, "Load…"), e.report_text())
            return False
        except KctoolError as e:
            self.show_problem(Msg(CONTEXT, "Load…"), Text(None, "{path}: {error}", path=source, error=text_of(e)))
            return False
        if task.kind not in self.kinds:
            kind = task.kind
            self.show_problem(Msg(CONTEXT, "Load…"), Msg(CONTEXT, QT_TRANSLATE_NOOP(
                "TaskEditor", "{path}: a {kind} task does not belong here"), path=str(source),
                kind=lambda: kind.label(i18n.lang())))
            return False
        self.set_task(task)
        self.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "loaded {path}"), path=str(source)))
        return True

    def on_save_clicked(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, tr("Save…"), "", "JSON (*.json)")
        if path:
            self.save_to(path)

    def on_load_clicked(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, tr("Load…"), "", "JSON (*.json);;* (*)")
        if path:
            self.load_from(path)


class QrTaskEditor(TaskEditor):
    """0xF1 / 0xF5 / 0xF6 / 0xF7, chosen in a selector; one segment list; Build from map."""

    kinds = QR_KINDS

    @property
    def start_request(self):  # 0xF7 packets carry their own control field
        return None if self.task.kind is TaskKind.SPLICE_QR else (0xF0, {"control": int(QrControl.START)})

    def __init__(self, bridge=None, map_view=None, parent: QWidget | None = None, *,
                 kind: TaskKind | int = TaskKind.LONG_QR) -> None:
        self.map_view = None
        self._picked: list[int] = []
        super().__init__(Task.new(kind), bridge, parent)
        self.kind_combo = QComboBox()
        self.kind_combo.setObjectName("task_kind")
        for k in QR_KINDS:
            self.kind_combo.addItem(k.label(i18n.lang()), int(k))
        self.kind_combo.setCurrentIndex(QR_KINDS.index(self.kind))
        self.kind_combo.currentIndexChanged.connect(self.on_kind_combo_currentIndexChanged)
        self.top.insertWidget(0, self.kind_combo, 0, Qt.AlignmentFlag.AlignTop)
        self.map_button = QPushButton()
        self.map_button.clicked.connect(self.on_map_button_clicked)
        # with the file buttons: the kind and the parameters keep the second line to themselves
        self.send_row.insertWidget(self.send_row.indexOf(self.save_button), self.map_button)
        if map_view is not None:
            self.attach_map(map_view)
        self.retranslate()

    @property
    def segment_list(self) -> SegmentListEditor:
        return self.lists["segments"]

    def _build_lists(self) -> None:
        self.lists["segments"] = SegmentListEditor(self.task.segments, "Segments")
        self.lists_area.addWidget(self.lists["segments"])

    def _place_packet_view(self) -> None:
        # under the segment table, beside the form: the packet of the selected row next to it,
        # and no height added below the fold
        self.segment_list.attach_below_table(self.packet_view)

    def _attach_lists(self) -> None:
        self.lists["segments"].set_segments(self.task.segments)
        if hasattr(self, "kind_combo") and self.kind_combo.currentData() != int(self.kind):
            self.kind_combo.blockSignals(True)
            self.kind_combo.setCurrentIndex(QR_KINDS.index(self.kind))
            self.kind_combo.blockSignals(False)

    def retranslate(self, *args) -> None:
        super().retranslate(*args)
        if hasattr(self, "kind_combo"):
            for i, k in enumerate(QR_KINDS):
                self.kind_combo.setItemText(i, k.label(i18n.lang()))
            self.map_button.setText(tr("Build from map"))

    def set_kind(self, kind: TaskKind | int) -> None:
        """Switch the command; segments carry over with the fields both layouts have (a
        segment the new layout refuses is dropped and the log says so)."""
        kind = TaskKind(int(kind))
        if kind == self.kind:
            return
        new = Task.new(kind, angle_limit=self.task.params.get("angle_limit", 0)) if kind != TaskKind.SPLICE_QR \
            else Task.new(kind)
        keep = set(new.segments.new())
        dropped = 0
        for seg in self.task.segments:
            try:
                new.segments.store({k: v for k, v in seg.items() if k in keep})
            except TaskError:
                dropped += 1
        if dropped:
            self.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "{n} segment(s) did not fit {cmd} and were left out"),
                              n=dropped, cmd=kind.hex))
        self.set_task(new)

    def on_kind_combo_currentIndexChanged(self, i: int) -> None:
        self.set_kind(QR_KINDS[i])

    # the map --------------------------------------------------------------------------------
    def attach_map(self, view) -> None:
        """Follow `view` (a MapView): its last picked path (or targets) feeds Build from map."""
        self.map_view = view
        view.path_picked.connect(self.on_map_path_picked)
        view.targets_changed.connect(self.on_map_targets_changed)

    def on_map_path_picked(self, point_ids: list) -> None:
        self._picked = [int(i) for i in point_ids]

    def on_map_targets_changed(self, point_ids: list) -> None:
        self._picked = [int(i) for i in point_ids]

    def build_from_map(self, point_ids: list[int] | None = None) -> bool:
        """Fill the list with `segments_from_map` for the current kind, from `point_ids` or the
        map's last picked path/targets. The segments stay editable."""
        ids = list(point_ids) if point_ids is not None else list(self._picked)
        site = getattr(self.map_view, "site", None)
        if site is None:
            self.show_problem(Msg(CONTEXT, "Build from map"),
                              Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "no map is loaded")))
            return False
        if len(ids) < 2:
            self.show_problem(Msg(CONTEXT, "Build from map"), Msg(CONTEXT, QT_TRANSLATE_NOOP(
                "TaskEditor", "pick a path (or at least two targets) on the map first")))
            return False
        try:
            segs = segments_from_map(site, ids, self.kind)
            self.task.segments.replace_all(segs)
        except KctoolError as e:
            self.show_problem(Msg(CONTEXT, "Build from map"), text_of(e))
            return False
        self.log_line(Msg(CONTEXT, QT_TRANSLATE_NOOP("TaskEditor", "built {n} segment(s) from map points {ids}"),
                          n=len(segs), ids=ids))
        return True

    def on_map_button_clicked(self) -> None:
        self.build_from_map()


class MagneticTaskEditor(TaskEditor):
    """0xE0: landmarks (segments) and tagmarks, one packet."""

    kinds = (TaskKind.MAGNETIC,)
    start_request = (0xE1, {"control": int(MagneticControl.START)})

    def __init__(self, bridge=None, parent: QWidget | None = None) -> None:
        super().__init__(Task.new(TaskKind.MAGNETIC), bridge, parent)

    def _build_lists(self) -> None:
        self.lists["landmarks"] = SegmentListEditor(self.task.segments, "Landmarks (segments)")
        self.lists["tagmarks"] = SegmentListEditor(self.task.tagmarks, "Tagmarks")
        # the two lists as tabs, the packet (with the findings and the log) under them: one
        # list at a time gets the height of the QR editor's, nothing scrolls at 1280×720
        self.lists_area.setOrientation(Qt.Orientation.Vertical)
        self.lists_area.setChildrenCollapsible(False)
        self.list_tabs = QTabWidget()
        self.list_tabs.setObjectName("magnetic_lists")
        self.list_tabs.setDocumentMode(True)
        for ed in self.lists.values():
            ed.show_title = False  # the tab names it: no frame, no title line
            ed.setProperty("untitled", True)
            ed.layout().setContentsMargins(0, 6, 0, 0)
            self.list_tabs.addTab(ed, "")
        self.lists_area.addWidget(self.list_tabs)

    def _place_packet_view(self) -> None:
        self.lists_area.addWidget(self.packet_view)
        self.lists_area.setStretchFactor(0, 3)
        self.lists_area.setStretchFactor(1, 2)

    def retranslate(self, *args) -> None:
        super().retranslate(*args)
        for i, (name, title) in enumerate((("landmarks", "Landmarks (segments)"), ("tagmarks", "Tagmarks"))):
            self.list_tabs.setTabText(i, tr(title))

    def _attach_lists(self) -> None:
        self.lists["landmarks"].set_segments(self.task.segments)
        self.lists["tagmarks"].set_segments(self.task.tagmarks)
