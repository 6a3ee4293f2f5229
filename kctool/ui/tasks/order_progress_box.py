"""The order editor's Progress (0xAF) box: the Follow check box, the AGV state, the last point
and path passed, what is still to go, the actions' states and abnormal events (a view only: the
editor hands it a `Progress`)."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QCheckBox, QFormLayout, QGroupBox, QLabel, QListWidget, QListWidgetItem, QWidget

from kctool.tasks.order_progress import ACTION_STATES, AGV_STATES, Progress, label
from kctool.ui import i18n



class OrderProgressBox(QGroupBox):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        pl = QFormLayout(self)
        self.follow_check = QCheckBox(objectName="follow")
        pl.addRow(self.follow_check)
        self.state_value, self.last_value, self.togo_value = QLabel(), QLabel(), QLabel()
        for w in (self.state_value, self.last_value, self.togo_value):
            w.setWordWrap(True)
        self.state_label, self.last_label, self.togo_label = QLabel(), QLabel(), QLabel()
        self.action_states = QListWidget(objectName="action_states")
        self.events_list = QListWidget(objectName="events")
        for w in (self.action_states, self.events_list):
            w.setMaximumHeight(90)
        self.action_states_label, self.events_label = QLabel(), QLabel()
        pl.addRow(self.state_label, self.state_value)
        pl.addRow(self.last_label, self.last_value)
        pl.addRow(self.togo_label, self.togo_value)
        pl.addRow(self.action_states_label, self.action_states)
        pl.addRow(self.events_label, self.events_list)

    def bind_follow(self, link: Any) -> None:
        """The Follow check box (un)subscribes through `link` (an OrderLink); unticked if refused."""
        def on_follow_check_toggled(on: bool) -> None:
            if not link.follow(on):
                self.follow_check.setChecked(False)

        self.follow_check.toggled.connect(on_follow_check_toggled)

    @staticmethod
    def action_state_text(prog: Progress | None, action_id: int) -> str:
        """The English/Chinese state label of an action id in `prog` ('' if none reported)."""
        if prog is None or action_id not in prog.actions:
            return ""
        return label(ACTION_STATES, prog.actions[action_id], i18n.lang())

    def retranslate(self) -> None:
        self.setTitle(QCoreApplication.translate("OrderEditor", "Progress (0xAF)"))
        self.follow_check.setText(QCoreApplication.translate("OrderEditor", "Follow (subscribe to 0xAF)"))
        self.state_label.setText(QCoreApplication.translate("OrderEditor", "AGV state"))
        self.last_label.setText(QCoreApplication.translate("OrderEditor", "Last passed"))
        self.togo_label.setText(QCoreApplication.translate("OrderEditor", "To go"))
        self.action_states_label.setText(QCoreApplication.translate("OrderEditor", "Action states"))
        self.events_label.setText(QCoreApplication.translate("OrderEditor", "Abnormal events"))

    def show_progress(self, prog: Progress | None, *, active: bool) -> None:
        """`active`: an order of ours is running (a finished one is marked done)."""
        if prog is None:
            for w in (self.state_value, self.last_value, self.togo_value):
                w.setText("—")
            self.action_states.clear()
            self.events_list.clear()
            return
        lang = i18n.lang()
        state = label(AGV_STATES, prog.agv_state, lang)
        order = QCoreApplication.translate("OrderEditor", "order {0} key {1}").format(prog.order_id, prog.task_key) if prog.order_id else \
            QCoreApplication.translate("OrderEditor", "no order")
        if prog.done and active:
            order += " · " + QCoreApplication.translate("OrderEditor", "done")
        self.state_value.setText(f"{state} · {order}")
        self.last_value.setText(QCoreApplication.translate("OrderEditor", "point {0} (seq {1}) · path {2}").format(
            prog.last_point_id, prog.point_sequence, prog.last_path_id))
        pts = " ".join(str(i) for _, i in prog.points_to_go) or "—"
        pas = " ".join(str(i) for _, i in prog.paths_to_go) or "—"
        self.togo_value.setText(QCoreApplication.translate("OrderEditor", "points {0} · paths {1}").format(pts, pas))
        self.action_states.clear()
        for aid, st in sorted(prog.actions.items()):
            QListWidgetItem(f"#{aid}: {label(ACTION_STATES, st, lang)}", self.action_states)
        self.events_list.clear()
        for code, level, text in prog.events:
            QListWidgetItem(f"0x{code:04X} [{level}] {text}", self.events_list)
