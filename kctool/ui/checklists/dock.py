"""The Checklists dock: a checklist's steps with live state, Run / Run from here / Step / Stop,
expected vs got for a failed step, prompts answered in place, and the hand-over report.

Double-click a send/poll/preset step: its command opens in the form with its values ("send
this by hand"). The presets dock's "Append to checklist" adds a preset step to the open file.
The run itself is `ChecklistDriver`'s (driver.py); this widget shows it and asks it.

Signals:
    message(object) a line for the status bar (a Msg record, or plain text)
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QBoxLayout, QFileDialog, QFrame, QHBoxLayout, QHeaderView, QLabel, QLineEdit, QPushButton, QSplitter, QTextBrowser,
    QToolButton, QTreeWidget, QTreeWidgetItem, QVBoxLayout, QWidget,
)

from kctool.checklists import ChecklistError, ChecklistRun, RunInfo, StepState, load_checklist
from kctool.checklists.edit import append_preset_step
from kctool.checklists.report import CSS, step_html, write_report
from kctool.checklists.variables import names_in, request_body, substitute
from kctool.errors import KctoolError
from kctool.ui import i18n
from kctool.ui.checklists.driver import ChecklistDriver
from kctool.ui.checklists.shape import DockShape
from kctool.ui.live_text import Msg, qt_translate, render

COL_NUMBER, COL_STEP, COL_STATE, COL_TIME, COL_RESULT = range(5)
STATE_COLOURS = {StepState.PASSED: "#2e7d32", StepState.FAILED: "#c62828", StepState.RUNNING: "#1565c0",
                 StepState.SKIPPED: "#757575", StepState.PENDING: "#757575"}


class ChecklistDock(QWidget):
    message = Signal(object)  # a live_text.Msg (shown again in a new language) or plain text
    RESULT_ROOM = 90  # px the Result column keeps at least (its text whole in the tooltip and details)

    def __init__(self, window, controller, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.window, self.controller = window, controller
        self.checklist = None
        self.run: ChecklistRun | None = None
        self.path: Path | None = None
        self.driver = ChecklistDriver(controller, self)
        self.driver.step_changed.connect(self.on_driver_step_changed)
        self.driver.prompt_requested.connect(self.on_driver_prompt_requested)
        self.driver.finished.connect(self.on_driver_finished)

        top = self._build_buttons()
        split = self._build_list()
        self._build_prompt()

        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(4)
        lay.addLayout(top)
        lay.addWidget(self.prompt)
        lay.addWidget(split, 1)
        self.shape = DockShape(self, top, split)
        window.stop_requested.connect(self.on_window_stop_requested)
        controller.profile_changed.connect(self.on_controller_profile_changed)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def _build_buttons(self) -> QBoxLayout:
        self.title = QLabel()
        self.title.setWordWrap(True)
        self.open_button, self.reload_button = QToolButton(), QToolButton()
        self.run_button, self.from_here_button, self.step_button = QPushButton(), QPushButton(), QPushButton()
        self.stop_button, self.report_button = QPushButton(), QPushButton()
        self.stop_button.setObjectName("checklistStopButton")
        for b, slot in ((self.open_button, self.on_open_button_clicked), (self.reload_button, self.reload),
                        (self.run_button, self.on_run_button_clicked),
                        (self.from_here_button, self.on_from_here_button_clicked),
                        (self.step_button, self.on_step_button_clicked), (self.stop_button, self.on_stop_button_clicked),
                        (self.report_button, self.on_report_button_clicked)):
            b.clicked.connect(slot)
        # the run buttons, then the title and the file buttons: one row in a bottom dock (width to
        # spare, not height), two rows at a side (DockShape)
        run_row, file_row = QHBoxLayout(), QHBoxLayout()
        for b in (self.run_button, self.from_here_button, self.step_button, self.stop_button):
            run_row.addWidget(b)
        run_row.addStretch(0)
        file_row.addWidget(self.title, 1)
        for b in (self.report_button, self.open_button, self.reload_button):
            file_row.addWidget(b)
        top = QBoxLayout(QBoxLayout.Direction.LeftToRight)
        top.addLayout(run_row)
        top.addSpacing(8)
        top.addLayout(file_row, 1)
        return top

    def _build_list(self) -> QSplitter:
        self.tree = QTreeWidget()
        self.tree.setRootIsDecorated(False)
        self.tree.setUniformRowHeights(True)
        self.tree.setAlternatingRowColors(True)
        hdr = self.tree.header()
        hdr.setStretchLastSection(True)
        hdr.setSectionResizeMode(COL_STEP, QHeaderView.ResizeMode.Interactive)
        self.tree.itemDoubleClicked.connect(self.on_tree_itemDoubleClicked)
        self.tree.currentItemChanged.connect(self.on_tree_currentItemChanged)
        self.details = QTextBrowser()
        self.details.setOpenLinks(False)
        split = QSplitter(Qt.Orientation.Horizontal)  # list | details, or stacked at a side (DockShape)
        split.addWidget(self.tree)
        split.addWidget(self.details)
        split.setStretchFactor(0, 3)
        split.setStretchFactor(1, 2)
        split.setChildrenCollapsible(False)
        self.splitter = split
        return split

    def _build_prompt(self) -> None:
        self.prompt = QFrame()
        self.prompt.setObjectName("checklistPrompt")
        self.prompt.setFrameShape(QFrame.Shape.StyledPanel)
        self.prompt_label = QLabel()
        self.prompt_label.setWordWrap(True)
        self.comment_edit = QLineEdit()
        self.pass_button, self.fail_button = QPushButton(), QPushButton()
        self.pass_button.clicked.connect(lambda: self._answer(True))
        self.fail_button.clicked.connect(lambda: self._answer(False))
        pl = QHBoxLayout(self.prompt)  # question, comment, Pass, Fail on one line
        pl.setContentsMargins(6, 3, 6, 3)
        pl.addWidget(self.prompt_label, 3)
        pl.addWidget(self.comment_edit, 2)
        pl.addWidget(self.pass_button)
        pl.addWidget(self.fail_button)
        self.prompt.hide()

    # texts ------------------------------------------------------------------------------------
    def retranslate(self, *_args) -> None:
        self.open_button.setText(self.tr("Open…"))
        self.open_button.setToolTip(self.tr("Open a checklist file (.yaml)"))
        self.reload_button.setText(self.tr("Reload"))
        self.run_button.setText(self.tr("Run"))
        self.run_button.setToolTip(self.tr("Run every step from the first"))
        self.from_here_button.setText(self.tr("Run from here"))
        self.from_here_button.setToolTip(self.tr("Run from the selected step to the end"))
        self.step_button.setText(self.tr("Step"))
        self.step_button.setToolTip(self.tr("Run the selected step alone, then select the next"))
        self.stop_button.setText(self.tr("Stop"))
        self.stop_button.setToolTip(self.tr("STOP: abort the run and send the cancels (as the STOP button)"))
        self.report_button.setText(self.tr("Save report…"))
        self.report_button.setToolTip(self.tr("Save the hand-over report (HTML, or Markdown for .md)"))
        self.comment_edit.setPlaceholderText(self.tr("Comment (what you saw)"))
        self.pass_button.setText(self.tr("Pass"))
        self.fail_button.setText(self.tr("Fail"))
        self.tree.setHeaderLabels([self.tr("#"), self.tr("Step"), self.tr("State"), self.tr("Time"),
                                   self.tr("Result")])
        self._show_title()
        for i in range(self.tree.topLevelItemCount()):
            self._update_row(i)
        if self.tree.topLevelItemCount():
            self._size_columns()
        current = self.tree.currentItem()
        if current is not None:  # the details pane in the new language
            self._show_details(self.tree.indexOfTopLevelItem(current))
        self._update_buttons()

    def state_text(self, state: StepState) -> str:
        return {StepState.PENDING: self.tr("pending"), StepState.RUNNING: self.tr("running"),
                StepState.PASSED: self.tr("passed"), StepState.FAILED: self.tr("failed"),
                StepState.SKIPPED: self.tr("skipped")}[state]

    def _show_title(self) -> None:
        if self.checklist is None:
            self.title.setText(self.tr("No checklist open: Open… a .yaml file"))
            return
        self.title.setText(f"<b>{_esc(self.checklist.title)}</b> <span style='color:#777'>"
                           f"{_esc(self.path.name if self.path else '')}</span>")

    # loading ----------------------------------------------------------------------------------
    def open_file(self, path: str | Path) -> bool:
        """Load `path`; a bad file keeps the list empty and shows every problem with its line."""
        if self.driver.busy:
            return False
        self.path = Path(path)
        try:
            cl = load_checklist(self.path, presets=self.window.store)
        except ChecklistError as exc:
            self._set_checklist(None)
            self.details.setPlainText(self.tr("This checklist cannot run:") + "\n\n" + str(exc))
            self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Checklist {name}: {n} problem(s)"),
                name=self.path.name,
                                                                                 n=len(exc.problems)))
            return False
        self._set_checklist(cl)
        return True

    def reload(self) -> bool:
        return self.open_file(self.path) if self.path is not None else False

    def _set_checklist(self, cl) -> None:
        self.checklist = cl
        self.tree.clear()
        self.details.clear()
        self.run = None
        if cl is not None:
            self.run = ChecklistRun(cl, info=self._info())
            for r in self.run.results:
                it = QTreeWidgetItem([r.step.number, r.step.title, "", "", ""])
                it.setToolTip(COL_STEP, f"{r.step.source.name}:{r.step.line}")
                self.tree.addTopLevelItem(it)
            for i in range(len(self.run.results)):
                self._update_row(i)
            self._size_columns()
            self.tree.setCurrentItem(self.tree.topLevelItem(0))
        self._show_title()
        self._update_buttons()

    def _size_columns(self) -> None:
        """#, State and Time as wide as their text; Step as its titles (180-320 px), but never so
        wide that Result keeps less than `RESULT_ROOM` (no sideways scrolling in a side dock)."""
        fm, tree = self.tree.fontMetrics(), self.tree
        tree.resizeColumnToContents(COL_NUMBER)
        words = [self.state_text(s) for s in StepState] + [tree.headerItem().text(COL_STATE)]
        tree.setColumnWidth(COL_STATE, max(fm.horizontalAdvance(w) for w in words) + 16)
        tree.setColumnWidth(COL_TIME, fm.horizontalAdvance("00.00 s") + 14)
        room = tree.viewport().width() - sum(tree.columnWidth(c) for c in (COL_NUMBER, COL_STATE, COL_TIME))
        tree.setColumnWidth(COL_STEP, max(120, min(max(180, tree.sizeHintForColumn(COL_STEP)), 320,
                                                   room - self.RESULT_ROOM)))

    def resizeEvent(self, event) -> None:  # noqa: N802 - Qt's name
        super().resizeEvent(event)
        if self.tree.topLevelItemCount():
            self._size_columns()  # the Step column for the new width

    def _info(self) -> RunInfo:
        p = self.controller.profile
        return RunInfo(vehicle=p.name, site=p.site, profile=p.name,
                       target=", ".join(sorted({str(ep) for ep in p.endpoints.values()})))

    # running ----------------------------------------------------------------------------------
    def selected_index(self) -> int:
        it = self.tree.currentItem()
        return self.tree.indexOfTopLevelItem(it) if it is not None else 0

    def run_all(self) -> None:
        self._start(0)

    def run_from_here(self) -> None:
        self._start(self.selected_index())

    def step_selected(self) -> None:
        self._start(self.selected_index(), single=True)

    def _start(self, index: int, single: bool = False) -> None:
        if self.run is None or self.driver.busy:
            return
        self.run.info = self._info()
        self.run.info.variables = dict(self.checklist.variables)
        self._single = single
        self.driver.start(self.run, index, single=single)
        self._update_buttons()

    def _answer(self, passed: bool) -> None:
        comment = self.comment_edit.text().strip()
        self.prompt.hide()
        self.comment_edit.clear()
        self.driver.answer(passed, comment)

    def save_report(self, path: str | Path) -> None:
        if self.run is None:
            return
        write_report(self.run.report(), path)
        self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Report saved: {path}"),
            path=str(path)))

    # presets ----------------------------------------------------------------------------------
    def append_preset(self, preset) -> bool:
        """Append a ``preset:`` step for `preset` to the open checklist file and reload it."""
        if self.path is None or self.driver.busy:
            self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Open a checklist first (Checklists ▸ Open…)")))
            return False
        try:
            append_preset_step(self.path, preset.folder, preset.name, presets=self.window.store)
        except (ChecklistError, OSError) as exc:
            self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Could not append “{name}”: {why}"),
                name=preset.name, why="; ".join(p.message for p in exc.problems) if isinstance(exc, ChecklistError)
                else exc.strerror or exc))
            return False
        self.reload()
        self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Appended preset “{name}” to {file}"),
            name=preset.name, file=self.path.name))
        self.tree.setCurrentItem(self.tree.topLevelItem(self.tree.topLevelItemCount() - 1))
        return True

    # view -------------------------------------------------------------------------------------
    def _update_row(self, i: int) -> None:
        if self.run is None or i >= self.tree.topLevelItemCount():
            return
        r = self.run.results[i]
        it = self.tree.topLevelItem(i)
        try:  # a name using a value saved earlier in the run reads right once it is saved
            it.setText(COL_STEP, substitute(r.step.title, {**self.run.variables, **r.step.scope}))
        except KeyError:
            it.setText(COL_STEP, r.step.title)
        it.setText(COL_STATE, self.state_text(r.state))
        it.setForeground(COL_STATE, QBrush(QColor(STATE_COLOURS[r.state])))
        it.setText(COL_TIME, f"{r.elapsed:.2f} s" if r.state in (StepState.PASSED, StepState.FAILED) else "")
        if r.state is StepState.FAILED and r.failed_checks:
            text = "; ".join(self.tr("expected {want}, got {got}").format(want=c.expected, got=c.got_text)
                             for c in r.failed_checks)
        else:
            text = render(r.text)  # the run's sentence in the current language
        it.setText(COL_RESULT, text)
        it.setToolTip(COL_RESULT, text)

    def _show_details(self, i: int) -> None:
        if self.run is None or not 0 <= i < len(self.run.results):
            self.details.clear()
            return
        # in the GUI's language (the saved hand-over report stays English)
        self.details.setHtml(f"<style>{CSS}</style>" + step_html(self.run.results[i], qt_translate, i18n.lang()))

    def _update_buttons(self) -> None:
        busy = self.driver.busy
        has = self.run is not None and bool(self.run.results)
        for b in (self.run_button, self.from_here_button, self.step_button):
            b.setEnabled(has and not busy)
        self.stop_button.setEnabled(busy)
        self.report_button.setEnabled(has and not busy)
        self.open_button.setEnabled(not busy)
        self.reload_button.setEnabled(not busy and self.path is not None)

    def open_in_form(self, i: int) -> bool:
        """Put step `i`'s command and values into the form (values saved at run time only once known)."""
        if self.run is None:
            return False
        s = self.run.results[i].step
        if s.kind == "preset":
            folder, _, name = s.preset.rpartition("/")
            try:
                self.window.load_preset(self.window.store.get(folder, name))
            except KctoolError as exc:
                self.message.emit(str(exc))
                return False
            return True
        if s.command is None or s.kind not in ("send", "poll"):
            return False
        known = {**self.run.variables, **s.scope}
        values = {k: v for k, v in s.set.items() if all(n in known for n in names_in(v))}
        try:
            body = request_body(s.command, substitute(values, known))
        except KctoolError as exc:
            self.message.emit(str(exc))
            body = {}
        self.window.select_command(s.command, body)
        left = sorted(set(s.set) - set(values))
        if left:
            self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Not filled in (saved by an earlier step at run time): {fields}"),
                fields=", ".join(left)))
        return True

    # slots ------------------------------------------------------------------------------------
    def on_open_button_clicked(self) -> None:
        from kctool.resources import resource_path

        start = str(self.path.parent if self.path else resource_path("checklists"))
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open checklist"), start,
                                              self.tr("Checklists (*.yaml *.yml);;All files (*)"))
        if path:
            self.open_file(path)

    def on_run_button_clicked(self) -> None:
        self.run_all()

    def on_from_here_button_clicked(self) -> None:
        self.run_from_here()

    def on_step_button_clicked(self) -> None:
        self.step_selected()

    def on_stop_button_clicked(self) -> None:
        self.window.stop_button.click()  # the one STOP: cancels go out, and our run stops (below)

    def on_window_stop_requested(self) -> None:
        self.prompt.hide()
        self.driver.stop(self.tr("STOP"))

    def on_controller_profile_changed(self, _profile) -> None:
        """Another vehicle: a run never goes on against a target it did not start with."""
        if self.driver.busy:
            self.prompt.hide()
            self.driver.stop(self.tr("the vehicle profile changed"))

    def on_report_button_clicked(self) -> None:
        default = str((self.path.with_suffix(".html")) if self.path else "report.html")
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Save report"), default,
                                              self.tr("HTML (*.html);;Markdown (*.md)"))
        if path:
            try:
                self.save_report(path)
            except OSError as exc:
                self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Could not save the report: {why}"),
                    why=exc.strerror or exc))

    def on_tree_itemDoubleClicked(self, item: QTreeWidgetItem, _column: int) -> None:
        self.open_in_form(self.tree.indexOfTopLevelItem(item))

    def on_tree_currentItemChanged(self, current, _previous) -> None:
        self._show_details(self.tree.indexOfTopLevelItem(current) if current is not None else -1)

    def on_driver_step_changed(self, i: int) -> None:
        self._update_row(i)
        r = self.run.results[i] if self.run else None
        if r is not None and r.state is StepState.RUNNING:
            self.tree.setCurrentItem(self.tree.topLevelItem(i))
            self.tree.scrollToItem(self.tree.topLevelItem(i))
        if i == self.selected_index():
            self._show_details(i)

    def on_driver_prompt_requested(self, i: int, text: str) -> None:
        self.prompt_label.setText(self.tr("Step {n}: {question}").format(
            n=self.run.results[i].step.number if self.run and i >= 0 else "?", question=text))
        self.prompt.show()
        self.comment_edit.setFocus()

    def on_driver_finished(self) -> None:
        self.prompt.hide()
        self._update_buttons()
        if self.run is None:
            return
        s = self.run.report().summary
        if getattr(self, "_single", False):
            nxt = self.selected_index() + 1
            if nxt < self.tree.topLevelItemCount():
                self.tree.setCurrentItem(self.tree.topLevelItem(nxt))
        self.message.emit(Msg("ChecklistDock", QT_TRANSLATE_NOOP("ChecklistDock", "Checklist: {p} passed, {f} failed, {s} skipped"),
            p=s.passed, f=s.failed, s=s.skipped))


def _esc(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;")
