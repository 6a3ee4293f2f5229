"""The task editor's parameter row: the task command's few header parameters (two at most:
angle limit on/off and value, control and sequence, stop distance) on one line after their
title — a group box with a title line of its own cost height the Tasks dock lacks at 1280×720.

`TaskParamsRow.build(task, on_changed)` (re)makes one editor per settable parameter of the task's
kind, in the registry's current language; `editors` maps parameter names to them.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QWidget

from kctool.tasks import Task
from kctool.ui import i18n
from kctool.ui.forms import editors as E
from kctool.ui.forms.form import field_tooltip
from kctool.ui.tasks.texts import tr

#: a choice may elide its text rather than push the row wider than the dock
EDITOR_MIN_WIDTH = 120


class TaskParamsRow(QFrame):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setFrameShape(QFrame.Shape.StyledPanel)
        self.row = QHBoxLayout(self)
        self.row.setContentsMargins(6, 2, 6, 2)
        self.title = QLabel()
        self.title.setObjectName("task_params_title")
        self.row.addWidget(self.title)
        self._widgets: list[QWidget] = []
        self.editors: dict[str, QWidget] = {}

    def retranslate(self) -> None:
        self.title.setText("<b>" + tr("Task parameters") + "</b>")

    def build(self, task: Task, on_changed: Callable[[str], None]) -> dict[str, QWidget]:
        """One editor per settable parameter of `task`'s kind, showing its value; a change calls
        `on_changed(name)`. Returns `editors`."""
        for w in self._widgets:
            self.row.removeWidget(w)
            w.setParent(None)
            w.deleteLater()
        self._widgets, self.editors = [], {}
        spec, lang, header = task.spec, i18n.lang(), task.header()
        for f in spec.header_schema.fields:
            if f.name not in spec.params or not f.settable:
                continue
            ed = E.make_editor(f, lambda n=f.name: n)
            ed.set_base_tooltip(field_tooltip(f, f.name))
            ed.set_value(header.get(f.name, spec.defaults.get(f.name)))
            ed.changed.connect(lambda n=f.name: on_changed(n))
            ed.setMinimumWidth(min(ed.minimumSizeHint().width(), EDITOR_MIN_WIDTH))
            label = QLabel(f.meta.label(lang) or f.name)
            label.setBuddy(ed)
            self.row.addWidget(label)
            self.row.addWidget(ed)
            self._widgets += [label, ed]
            self.editors[f.name] = ed
        return self.editors
