"""The dispatch order editor (0xAE) with its instant actions (0xB2) and 0xAF progress.

``OrderEditor(bridge, site_provider)`` — `site_provider()` gives the current `SiteMap` (or
None, then only a single point can be added); ``connect_map(view)`` takes the Target tool's
picks (`MapView.targets_changed`).

Workflow: pick or type points → the route between successive points comes from
`OrderBuilder` (points even sequence numbers, paths odd, path id = curve id) → select a row and
add actions (the parameter form is generated from the action's layout) → **Send order** (a new
order id, task key 1). While the order is active, further points form the next task key:
**Extend order** sends it joined onto the last sequence number (`OrderBuilder.extend`).
**Pause / Resume / Cancel** send 0xB2 for the active order. Order ids and task keys are never
typed: the builder counts them.

**Follow** subscribes to 0xAF (0xB1, `FOLLOW_INTERVAL_MS` / `FOLLOW_DURATION_MS`; the session
renews it) and shows the AGV state, the last point/path passed, what is still to go, action
states and abnormal events; rows behind the vehicle are greyed out.

**Save… / Load…** write and read the draft as an order file (`kctool.tasks.jsonfile`,
``kctool-order``): its points, paths (with their postures and limits) and actions. A loaded
draft keeps the file's rows as long as its points are not changed; its order id is shown when
it is not below the builder's count (ids never go back). **Save as preset…** hands the same dict
to the saver the app wires (`set_preset_saver`); `load_order_dict` takes it back.

All requests are tagged ``("order", n)`` so other panels can ignore them.

Signals:
    order_sent(object): the 0xAE body sent (dict).
    progress_changed(object): a `Progress` read from a 0xAF reply or push.
"""

from __future__ import annotations

import copy
import itertools
import re
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView, QCheckBox, QComboBox, QFileDialog, QFormLayout, QGroupBox, QHBoxLayout, QLabel, QLineEdit,
    QListWidget, QListWidgetItem, QPushButton, QSplitter, QTreeWidget, QTreeWidgetItem, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.maps import SiteMap
from kctool.protocol import actions as A
from kctool.protocol.schema import schema_of
from kctool.tasks.errors import TaskFileError
from kctool.tasks.jsonfile import load_order, order_from_dict, order_to_dict, save_order
from kctool.tasks.orders import INSTANT_ACTION, ORDER, OrderBuilder, OrderKey
from kctool.ui import i18n
from kctool.ui.forms.form import FormContext, StructForm
from kctool.tasks.order_progress import ACTION_STATES, AGV_STATES, Progress, label, read_progress

AGV_STATUS, SUBSCRIBE = 0xAF, 0xB1
FOLLOW_INTERVAL_MS = 200
FOLLOW_DURATION_MS = 10_000
#: the action types offered, in menu order
ACTION_CHOICES = (A.FORK_LIFT, A.TRAY_LIFT, A.PAUSE, A.RESUME, A.CANCEL)
#: parameters the tool fills for the active order (instant-action types used inside an order)
ORDER_FIELDS = ("order_id", "task_key")
PASSED = QColor("#9e9e9e")
ROLE_ROW = Qt.ItemDataRole.UserRole + 1


def _choice_label(choices, code: int) -> str:
    lang = i18n.lang()
    for c in choices:
        if c.code == code:
            return c.label(lang)
    return f"0x{code:02X}"


def describe_action(a: dict) -> str:
    """'#3 fork lift (height=0.8, move=1 …)' for lists and tooltips."""
    params = a.get("params") or {}
    args = ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                     for k, v in params.items()) if isinstance(params, dict) else params.hex()
    return f"#{a['action_id']} {_choice_label(A.ACTION_TYPES, a['action_type'])} ({args})"


def parse_ids(text: str) -> list[int]:
    """Point ids typed as '1, 5 9' (commas, spaces or semicolons); raises ValueError."""
    return [int(t, 0) for t in re.split(r"[\s,;]+", text.strip()) if t]


class OrderEditor(QWidget):
    order_sent = Signal(object)
    progress_changed = Signal(object)

    def __init__(self, bridge: Any, site_provider: Callable[[], SiteMap | None],
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.bridge = bridge
        self.site_provider = site_provider
        self.builder = OrderBuilder(site_provider())
        self._next_order_id = 1
        #: picked points of the draft (click order); the route between them is derived
        self.targets: list[int] = []
        #: map picks already sent (the map keeps its flags; only picks after these are new)
        self._map_sent: list[int] = []
        #: draft actions: ("point" | "path", sequence) → action dicts
        self.draft_actions: dict[tuple[str, int], list[dict]] = {}
        #: rows of the keys sent for the active order: (kind, row dict, task key)
        self.sent_rows: list[tuple[str, dict, int]] = []
        self.draft: OrderKey | None = None
        self.draft_error = ""
        self.progress: Progress | None = None
        self.last_exec_code: int | None = None
        self._pending: dict[int, str] = {}  # exchange id → what it was ("order", "extend", "pause" …)
        self._tags = itertools.count(1)
        self._sub: Any = None
        self._view: Any = None
        #: a loaded draft: (point ids, points, paths) from the file, kept while the targets match
        self._fixed: tuple[list[int], list[dict], list[dict]] | None = None
        #: (order dict, default name) → saves a task preset; set by the app (`set_preset_saver`)
        self.preset_saver: Callable[[dict, str], Any] | None = None
        self._build_ui()
        bridge.reply_received.connect(self.on_bridge_reply_received)
        bridge.timed_out.connect(self.on_bridge_timed_out)
        bridge.pushed.connect(self.on_bridge_pushed)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self._refresh()

    # -- UI ---------------------------------------------------------------------------------------
    def _build_ui(self) -> None:
        root = QVBoxLayout(self)
        ids = QHBoxLayout()
        self.order_id_label = QLabel()
        self.order_id_edit = QLineEdit(readOnly=True, objectName="order_id")
        self.task_key_label = QLabel()
        self.task_key_edit = QLineEdit(readOnly=True, objectName="task_key")
        for w in (self.order_id_edit, self.task_key_edit):
            w.setMaximumWidth(80)
        self.new_button = QPushButton(clicked=self.on_new_clicked)
        ids.addWidget(self.order_id_label)
        ids.addWidget(self.order_id_edit)
        ids.addWidget(self.task_key_label)
        ids.addWidget(self.task_key_edit)
        ids.addStretch(1)
        self.save_button = QPushButton(clicked=self.on_save_clicked, objectName="save_order")
        self.load_button = QPushButton(clicked=self.on_load_clicked, objectName="load_order")
        self.preset_button = QPushButton(clicked=self.on_preset_clicked, objectName="save_order_preset")
        self.preset_button.setVisible(False)
        for b in (self.save_button, self.load_button, self.preset_button):
            ids.addWidget(b)
        ids.addWidget(self.new_button)
        root.addLayout(ids)

        add = QHBoxLayout()
        self.point_edit = QLineEdit(objectName="point_ids")
        self.point_edit.returnPressed.connect(self.on_add_clicked)
        self.add_button = QPushButton(clicked=self.on_add_clicked)
        self.undo_button = QPushButton(clicked=self.on_remove_last_clicked)
        self.clear_button = QPushButton(clicked=self.on_clear_clicked)
        add.addWidget(self.point_edit, 1)
        for b in (self.add_button, self.undo_button, self.clear_button):
            add.addWidget(b)
        root.addLayout(add)

        split = QSplitter(Qt.Orientation.Vertical)
        self.rows = QTreeWidget(objectName="order_rows")
        self.rows.setRootIsDecorated(False)
        self.rows.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.rows.currentItemChanged.connect(self.on_rows_currentItemChanged)
        self.rows.itemSelectionChanged.connect(self.on_rows_currentItemChanged)  # mouse and keys alike
        split.addWidget(self.rows)

        self.actions_box = QGroupBox()
        al = QVBoxLayout(self.actions_box)
        self.action_list = QListWidget(objectName="row_actions")
        al.addWidget(self.action_list)
        self.action_list.itemSelectionChanged.connect(self._update_action_buttons)
        pick = QFormLayout()
        self.type_combo = QComboBox(objectName="action_type")
        self.type_combo.currentIndexChanged.connect(self.on_type_combo_currentIndexChanged)
        self.mode_combo = QComboBox(objectName="exec_mode")
        self.type_label, self.mode_label = QLabel(), QLabel()
        pick.addRow(self.type_label, self.type_combo)
        pick.addRow(self.mode_label, self.mode_combo)
        al.addLayout(pick)
        self.params_holder = QVBoxLayout()
        al.addLayout(self.params_holder)
        self.params_form: StructForm | None = None
        ab = QHBoxLayout()
        self.add_action_button = QPushButton(clicked=self.on_add_action_clicked)
        self.remove_action_button = QPushButton(clicked=self.on_remove_action_clicked)
        ab.addWidget(self.add_action_button)
        ab.addWidget(self.remove_action_button)
        al.addLayout(ab)
        split.addWidget(self.actions_box)
        root.addWidget(split, 1)

        send = QHBoxLayout()
        self.send_button = QPushButton(clicked=self.on_send_clicked, objectName="send_order")
        self.extend_button = QPushButton(clicked=self.on_extend_clicked, objectName="extend_order")
        self.pause_button = QPushButton(clicked=self.on_pause_clicked)
        self.resume_button = QPushButton(clicked=self.on_resume_clicked)
        self.cancel_button = QPushButton(clicked=self.on_cancel_clicked)
        self.stop_now_check = QCheckBox()
        for w in (self.send_button, self.extend_button, self.pause_button, self.resume_button,
                  self.cancel_button, self.stop_now_check):
            send.addWidget(w)
        root.addLayout(send)
        self.result_label = QLabel(objectName="result")
        self.result_label.setWordWrap(True)
        self.result_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        root.addWidget(self.result_label)

        self.progress_box = QGroupBox()
        pl = QFormLayout(self.progress_box)
        self.follow_check = QCheckBox(objectName="follow")
        self.follow_check.toggled.connect(self.on_follow_check_toggled)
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
        root.addWidget(self.progress_box)

    def retranslate(self, *_: Any) -> None:
        self.order_id_label.setText(self.tr("Order id"))
        self.task_key_label.setText(self.tr("Task key"))
        self.new_button.setText(self.tr("New order"))
        self.save_button.setText(self.tr("Save…"))
        self.load_button.setText(self.tr("Load…"))
        self.preset_button.setText(self.tr("Save as preset…"))
        self.point_edit.setPlaceholderText(self.tr("point ids, e.g. 1, 5, 9 — or pick targets on the map"))
        self.add_button.setText(self.tr("Add"))
        self.undo_button.setText(self.tr("Remove last"))
        self.clear_button.setText(self.tr("Clear"))
        self.rows.setHeaderLabels([self.tr("Seq"), self.tr("Kind"), self.tr("Id"), self.tr("Actions")])
        self.actions_box.setTitle(self.tr("Actions of the selected point or path"))
        self.type_label.setText(self.tr("Action"))
        self.mode_label.setText(self.tr("Execution"))
        self.add_action_button.setText(self.tr("Add action"))
        self.remove_action_button.setText(self.tr("Remove action"))
        self.send_button.setText(self.tr("Send order"))
        self.extend_button.setText(self.tr("Extend order"))
        self.pause_button.setText(self.tr("Pause"))
        self.resume_button.setText(self.tr("Resume"))
        self.cancel_button.setText(self.tr("Cancel"))
        self.stop_now_check.setText(self.tr("stop now"))
        self.progress_box.setTitle(self.tr("Progress (0xAF)"))
        self.follow_check.setText(self.tr("Follow (subscribe to 0xAF)"))
        self.state_label.setText(self.tr("AGV state"))
        self.last_label.setText(self.tr("Last passed"))
        self.togo_label.setText(self.tr("To go"))
        self.action_states_label.setText(self.tr("Action states"))
        self.events_label.setText(self.tr("Abnormal events"))
        cur_type = self.type_combo.currentData()
        self.type_combo.blockSignals(True)
        self.type_combo.clear()
        for t in ACTION_CHOICES:
            self.type_combo.addItem(f"0x{t:02X} {_choice_label(A.ACTION_TYPES, t)}", t)
        self.type_combo.setCurrentIndex(max(0, self.type_combo.findData(cur_type)))
        self.type_combo.blockSignals(False)
        cur_mode = self.mode_combo.currentData()
        self.mode_combo.clear()
        for c in A.EXEC_MODES:
            self.mode_combo.addItem(f"{c.code} {_choice_label(A.EXEC_MODES, c.code)}", c.code)
        self.mode_combo.setCurrentIndex(max(0, self.mode_combo.findData(cur_mode)))
        self._build_params_form()
        self._refresh()
        self._show_progress()

    def _build_params_form(self) -> None:
        if self.params_form is not None:
            self.params_form.setParent(None)
            self.params_form.deleteLater()
        layout = A.ACTION_PARAMS[self.type_combo.currentData() or A.FORK_LIFT]
        self.params_form = StructForm(schema_of(layout), lambda: "params.", lambda: None, FormContext(), self)
        self.params_form.set_value({})
        self.params_holder.addWidget(self.params_form)

    # -- map -----------------------------------------------------------------------------------
    def connect_map(self, view: Any) -> None:
        """Follow the Target tool of `view` (a MapView): its picks become the draft's points."""
        if self._view is not None:
            self._view.targets_changed.disconnect(self.on_view_targets_changed)
        self._view = view
        if view is not None:
            view.targets_changed.connect(self.on_view_targets_changed)

    def on_view_targets_changed(self, ids: list) -> None:
        ids = [int(i) for i in ids]
        sent = self._map_sent
        if sent and ids[:len(sent)] == sent:
            ids = ids[len(sent):]  # picks after those already sent extend the order
        else:
            self._map_sent = []
        self.set_targets(ids)

    # -- the draft -----------------------------------------------------------------------------
    def _site(self) -> SiteMap | None:
        site = self.site_provider()
        if site is not self.builder.site:
            from kctool.maps import RouteGraph

            self.builder.site = site
            self.builder.graph = RouteGraph(site) if site is not None else None
        return site

    @property
    def active(self) -> bool:
        """An order was sent and not cancelled or replaced."""
        return bool(self.builder.keys)

    def set_targets(self, ids: list[int]) -> None:
        self.targets = list(ids)
        self._refresh()

    def add_points(self, ids: list[int]) -> None:
        self.set_targets(self.targets + list(ids))

    def _scratch(self) -> OrderBuilder:
        """A copy of the builder to preview keys on without counting ids up."""
        b = copy.copy(self.builder)
        b.keys = list(self.builder.keys)
        return b

    def _make_key(self, builder: OrderBuilder, extend: bool) -> OrderKey:
        fixed = self._fixed if self._fixed is not None and self._fixed[0] == self.targets else None
        path_ids = [pa["path_id"] for pa in fixed[2]] if fixed is not None else None
        if extend:
            key = builder.extend(self.targets, path_ids=path_ids)
        else:
            # OrderBuilder has no setter for its next id; the tool raises it when the vehicle reports
            # a later order (see _on_status), so the builder's counter is kept in step here
            builder._next_order = max(builder._next_order, self._next_order_id)
            key = builder.new_order(self.targets, path_ids=path_ids)
        if fixed is not None:  # the file's rows as they were (postures, angles, limits)
            for rows, saved in ((key.points, fixed[1]), (key.paths, fixed[2])):
                for row, old in zip(rows, saved):
                    row.update({k: copy.deepcopy(v) for k, v in old.items() if k not in ("sequence", "actions")})
        return key

    def _compute_draft(self) -> None:
        self._site()
        self.draft, self.draft_error = None, ""
        if not self.targets:
            return
        try:
            self.draft = self._make_key(self._scratch(), self.active)
        except KctoolError as e:
            self.draft_error = str(e)
        if self.draft is not None:  # drop actions whose row is gone
            keys = {("point", p["sequence"]) for p in self.draft.points} | {
                ("path", p["sequence"]) for p in self.draft.paths}
            self.draft_actions = {k: v for k, v in self.draft_actions.items() if k in keys}

    def _draft_rows(self) -> list[tuple[str, dict]]:
        if self.draft is None:
            return []
        rows: list[tuple[str, dict]] = []
        pts, pas = self.draft.points, self.draft.paths
        for i, pt in enumerate(pts):
            if not (i == 0 and self.draft.joins_previous):  # the join repeats a sent row
                rows.append(("point", pt))
            if i < len(pas):
                rows.append(("path", pas[i]))
        return rows

    def _refresh(self) -> None:
        if not hasattr(self, "rows"):
            return
        self._compute_draft()
        cur = self.rows.currentItem()
        cur_key = cur.data(0, ROLE_ROW) if cur is not None else None
        self.rows.clear()
        for kind, row, key in self.sent_rows:
            self._add_row(kind, row, sent=True, task_key=key)
        for kind, row in self._draft_rows():
            self._add_row(kind, row, sent=False)
        for i in range(self.rows.topLevelItemCount()):
            it = self.rows.topLevelItem(i)
            if it.data(0, ROLE_ROW) == cur_key:
                self.rows.setCurrentItem(it)
        if self.active:
            k = self.builder.keys[-1]
            self.order_id_edit.setText(str(k.order_id))
            self.task_key_edit.setText(f"{k.task_key} → {k.task_key + 1}" if self.targets else str(k.task_key))
        else:
            self.order_id_edit.setText(str(self.draft.order_id if self.draft else self._next_order_id))
            self.task_key_edit.setText("1")
        has_draft = self.draft is not None
        self.send_button.setEnabled(has_draft)
        self.extend_button.setEnabled(has_draft and self.active)
        for b in (self.pause_button, self.resume_button, self.cancel_button):
            b.setEnabled(self.active)
        self.undo_button.setEnabled(bool(self.targets))
        if self.draft_error:
            self.result_label.setText(self.tr("Cannot build the order: {0}").format(self.draft_error))
        self._apply_passed()
        self._show_row_actions()

    def _add_row(self, kind: str, row: dict, *, sent: bool, task_key: int = 0) -> None:
        seq = row["sequence"]
        rid = row["point_id"] if kind == "point" else row["path_id"]
        acts = row["actions"] if sent else self.draft_actions.get((kind, seq), [])
        kind_text = self.tr("point") if kind == "point" else self.tr("path")
        if sent:
            kind_text += f" · {self.tr('key')} {task_key}"
        it = QTreeWidgetItem([str(seq), kind_text, str(rid), "; ".join(describe_action(a) for a in acts)])
        it.setData(0, ROLE_ROW, (kind, seq, sent))
        if acts:
            it.setToolTip(3, "\n".join(describe_action(a) for a in acts))
        self.rows.addTopLevelItem(it)

    def _apply_passed(self) -> None:
        prog = self.progress
        for i in range(self.rows.topLevelItemCount()):
            it = self.rows.topLevelItem(i)
            _kind, seq, sent = it.data(0, ROLE_ROW)
            passed = bool(sent and prog is not None and prog.ours and self.active and prog.passed(seq))
            for c in range(it.columnCount()):
                it.setForeground(c, QBrush(PASSED) if passed else QBrush())
            it.setData(1, Qt.ItemDataRole.AccessibleDescriptionRole, "passed" if passed else "")

    def passed_sequences(self) -> list[int]:
        """Sequence numbers of the rows shown as passed (greyed out)."""
        out = []
        for i in range(self.rows.topLevelItemCount()):
            it = self.rows.topLevelItem(i)
            if it.data(1, Qt.ItemDataRole.AccessibleDescriptionRole) == "passed":
                out.append(it.data(0, ROLE_ROW)[1])
        return out

    # -- actions of a row ----------------------------------------------------------------------
    def _current_row(self) -> tuple[str, int, bool] | None:
        it = self.rows.currentItem()
        return None if it is None else it.data(0, ROLE_ROW)

    def select_row(self, kind: str, sequence: int) -> None:
        """Select the draft row of that kind and sequence number (for tests and the map)."""
        for i in range(self.rows.topLevelItemCount()):
            it = self.rows.topLevelItem(i)
            if it.data(0, ROLE_ROW)[:2] == (kind, sequence):
                self.rows.setCurrentItem(it)

    def on_rows_currentItemChanged(self, *_: Any) -> None:
        self._show_row_actions()

    def _show_row_actions(self) -> None:
        self.action_list.clear()
        row = self._current_row()
        editable = row is not None and not row[2]
        if row is not None:
            kind, seq, sent = row
            acts = self._sent_row_actions(kind, seq) if sent else self.draft_actions.get((kind, seq), [])
            for a in acts:
                QListWidgetItem(describe_action(a), self.action_list)
        self.add_action_button.setEnabled(editable)
        self._update_action_buttons()

    def _update_action_buttons(self, *_: Any) -> None:
        row = self._current_row()
        editable = row is not None and not row[2]
        # removes the selected action (clicked or keyed), else the last one
        self.remove_action_button.setEnabled(editable and self.action_list.count() > 0)

    def _sent_row_actions(self, kind: str, seq: int) -> list[dict]:
        return next((r["actions"] for k, r, _ in self.sent_rows if k == kind and r["sequence"] == seq), [])

    def on_type_combo_currentIndexChanged(self, _index: int) -> None:
        self._build_params_form()

    def set_action_type(self, action_type: int) -> None:
        self.type_combo.setCurrentIndex(self.type_combo.findData(action_type))

    def on_add_action_clicked(self) -> None:
        row = self._current_row()
        if row is None or row[2]:
            return
        kind, seq, _ = row
        params = self.params_form.get_value() if self.params_form is not None else {}
        t = self.type_combo.currentData()
        if t in (A.PAUSE, A.RESUME, A.CANCEL):  # they name the order they steer: this one
            params.setdefault("order_id", 0)
            if not params["order_id"]:
                params["order_id"] = int(self.order_id_edit.text() or 0) if self.order_id_edit.text().isdigit() \
                    else (self.builder.order_id or self._next_order_id)
        try:
            a = self.builder.action(t, params, exec_mode=self.mode_combo.currentData() or 0)
        except KctoolError as e:
            self.result_label.setText(self.tr("Action refused: {0}").format(e))
            return
        self.draft_actions.setdefault((kind, seq), []).append(a)
        self._refresh()

    def on_remove_action_clicked(self) -> None:
        row = self._current_row()
        i = self.action_list.currentRow()
        if row is None or row[2]:
            return
        acts = self.draft_actions.get(row[:2], [])
        if acts:
            del acts[i if 0 <= i < len(acts) else -1]
        self._refresh()

    # -- buttons -------------------------------------------------------------------------------
    def on_add_clicked(self) -> None:
        try:
            ids = parse_ids(self.point_edit.text())
        except ValueError:
            self.result_label.setText(self.tr("Type point ids as numbers, e.g. 1, 5, 9"))
            return
        self.point_edit.clear()
        self.add_points(ids)

    def on_remove_last_clicked(self) -> None:
        self.set_targets(self.targets[:-1])

    def on_clear_clicked(self) -> None:
        self.draft_actions.clear()
        self._map_sent = []
        if self._view is not None:
            self._view.clear_picks()
        self.set_targets([])

    # -- files and presets ---------------------------------------------------------------------
    def draft_key(self) -> OrderKey | None:
        """The draft as the 0xAE key Send would build now, actions attached (None: no draft)."""
        self._compute_draft()
        if self.draft is None:
            return None
        key = copy.deepcopy(self.draft)
        for kind, rows in (("point", key.points), ("path", key.paths)):
            for i, row in enumerate(rows):
                if kind == "point" and i == 0 and key.joins_previous:
                    continue
                row["actions"] = copy.deepcopy(self.draft_actions.get((kind, row["sequence"]), []))
        return key

    def order_dict(self) -> dict | None:
        key = self.draft_key()
        return None if key is None else order_to_dict(key)

    def save_to(self, path: Any) -> bool:
        key = self.draft_key()
        if key is None:
            self.result_label.setText(self.tr("Nothing to save: add points first"))
            return False
        try:
            save_order(key, path)
        except (KctoolError, OSError) as e:
            self.result_label.setText(self.tr("Not saved: {0}").format(e))
            return False
        self.result_label.setText(self.tr("Saved {0}").format(path))
        return True

    def load_from(self, path: Any) -> bool:
        """Load an order file into the draft; a bad file changes nothing and names its lines."""
        try:
            key = load_order(path)
        except TaskFileError as e:
            self.result_label.setText(self.tr("Not loaded: {0}").format(e.report()))
            return False
        except (KctoolError, OSError) as e:
            self.result_label.setText(self.tr("Not loaded: {0}").format(f"{path}: {e}"))
            return False
        self.set_draft(key)
        self.result_label.setText(self.tr("Loaded {0}").format(path))
        return True

    def load_order_dict(self, doc: dict, source: str = "preset") -> bool:
        try:
            key = order_from_dict(doc, path=source)
        except TaskFileError as e:
            self.result_label.setText(self.tr("Not loaded: {0}").format(e.report()))
            return False
        except KctoolError as e:
            self.result_label.setText(self.tr("Not loaded: {0}").format(f"{source}: {e}"))
            return False
        self.set_draft(key)
        self.result_label.setText(self.tr("Loaded {0}").format(source))
        return True

    def load_task_dict(self, doc: dict, source: str = "preset") -> bool:  # same name as the task editors
        return self.load_order_dict(doc, source)

    def set_draft(self, key: OrderKey) -> None:
        """Make `key` (from a file) the draft: its points, paths and actions; its order id when
        not below the count. The map's picks are left alone."""
        pts = [{k: v for k, v in r.items() if k != "actions"} for r in key.points]
        pas = [{k: v for k, v in r.items() if k != "actions"} for r in key.paths]
        ids = [r["point_id"] for r in key.points]
        self._fixed = (ids, pts, pas)
        if not self.active:
            self._next_order_id = max(self._next_order_id, key.order_id)
        used = [a.get("action_id", 0) for r in key.points + key.paths for a in r.get("actions", [])]
        if used:  # fresh action ids go on after the loaded ones
            self.builder._action_ids = itertools.count(max(used) + 1)
        self.targets = ids
        self.draft_actions = {}
        self._compute_draft()
        if self.draft is not None:
            for kind, rows, saved in (("point", self.draft.points, key.points), ("path", self.draft.paths, key.paths)):
                for row, old in zip(rows, saved):
                    if old.get("actions"):
                        self.draft_actions[(kind, row["sequence"])] = copy.deepcopy(old["actions"])
        self._refresh()

    def set_preset_saver(self, fn: Callable[[dict, str], Any] | None) -> None:
        self.preset_saver = fn
        self.preset_button.setVisible(fn is not None)

    def preset_name(self) -> str:
        return self.tr("order {0}").format(" ".join(str(i) for i in self.targets))

    def on_save_clicked(self) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Save…"), "", "JSON (*.json)")
        if path:
            self.save_to(path)

    def on_load_clicked(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Load…"), "", "JSON (*.json);;* (*)")
        if path:
            self.load_from(path)

    def on_preset_clicked(self) -> None:
        doc = self.order_dict()
        if doc is None:
            self.result_label.setText(self.tr("Nothing to save: add points first"))
        elif self.preset_saver is not None:
            self.preset_saver(doc, self.preset_name())

    def on_new_clicked(self) -> None:
        """Forget the active order; the next Send opens the next order id with task key 1."""
        self.builder.finish()
        self.sent_rows = []
        self.progress = None
        self.on_clear_clicked()
        self.result_label.clear()

    def on_send_clicked(self) -> None:
        self._send_key(extend=False)

    def on_extend_clicked(self) -> None:
        self._send_key(extend=True)

    def _send_key(self, *, extend: bool) -> None:
        self._compute_draft()
        if self.draft is None or (extend and not self.active):
            return
        try:
            key = self._make_key(self.builder, extend)
            for i, pt in enumerate(key.points):
                if i == 0 and key.joins_previous:
                    continue
                for a in self.draft_actions.get(("point", pt["sequence"]), []):
                    key.add_point_action(i, a)
            for i, pa in enumerate(key.paths):
                for a in self.draft_actions.get(("path", pa["sequence"]), []):
                    key.add_path_action(i, a)
            body = key.body()
        except KctoolError as e:
            if not extend:
                self.builder.finish()
            elif self.builder.keys and self.builder.keys[-1].task_key > 1:
                self.builder.keys.pop()
            self.result_label.setText(self.tr("Cannot build the order: {0}").format(e))
            return
        if not extend:
            self._next_order_id = key.order_id + 1
            self.sent_rows = []
        for i, pt in enumerate(key.points):
            if not (i == 0 and key.joins_previous):
                self.sent_rows.append(("point", pt, key.task_key))
            if i < len(key.paths):
                self.sent_rows.append(("path", key.paths[i], key.task_key))
        self._request(ORDER, body, "extend" if extend else "order")
        self._map_sent = self._map_sent + self.targets if self._view is not None else []
        self.targets, self.draft_actions = [], {}
        self.order_sent.emit(body)
        self._refresh()

    def on_pause_clicked(self) -> None:
        self._instant("pause", lambda: self.builder.pause(stop_now=self.stop_now_check.isChecked()))

    def on_resume_clicked(self) -> None:
        self._instant("resume", self.builder.resume)

    def on_cancel_clicked(self) -> None:
        self._instant("cancel", lambda: self.builder.cancel(stop_now=self.stop_now_check.isChecked()))

    def _instant(self, what: str, make: Callable[[], dict]) -> None:
        try:
            body = make()
        except KctoolError as e:
            self.result_label.setText(str(e))
            return
        self._request(INSTANT_ACTION, body, what)

    def _request(self, command: int, body: dict, what: str) -> None:
        try:
            ex = self.bridge.request(command, body, tag=("order", next(self._tags)))
        except KctoolError as e:
            self.result_label.setText(self.tr("Not sent: {0}").format(e))
            return
        self._pending[ex.id] = what
        self.result_label.setText(self.tr("{0}: sent, waiting for the reply…").format(self._what(what)))

    def _what(self, what: str) -> str:
        return {"order": self.tr("Send order"), "extend": self.tr("Extend order"), "pause": self.tr("Pause"),
                "resume": self.tr("Resume"), "cancel": self.tr("Cancel")}.get(what, what)

    # -- replies -------------------------------------------------------------------------------
    def on_bridge_reply_received(self, ex: Any, packet: Any, rtt: float) -> None:
        what = self._pending.pop(ex.id, None)
        if what is not None:
            code = packet.exec_code
            text = (f"{self._what(what)}: exec 0x{code:02X} {packet.exec_meaning(i18n.lang())}"
                    f" · {rtt * 1000:.0f} ms")
            self.last_exec_code = code
            self.result_label.setText(text)
            if what == "cancel" and code == 0:
                self.builder.finish()  # the order is gone: Send opens the next one
                self._refresh()
            return
        tag = ex.tag
        if isinstance(tag, tuple) and tag[:1] == ("order",) and ex.command.code == AGV_STATUS:
            self._on_status(packet)

    def on_bridge_timed_out(self, ex: Any) -> None:
        what = self._pending.pop(ex.id, None)
        if what is not None:
            self.last_exec_code = None
            self.result_label.setText(self.tr("{0}: no reply (timed out)").format(self._what(what)))

    def on_bridge_pushed(self, sub: Any, packet: Any) -> None:
        if sub is self._sub or (self._sub is not None and getattr(sub, "id", None) == self._sub.id):
            if packet.command is not None and packet.command.code == AGV_STATUS:
                self._on_status(packet)

    # -- follow --------------------------------------------------------------------------------
    @property
    def following(self) -> bool:
        return self._sub is not None

    def set_follow(self, on: bool) -> None:
        self.follow_check.setChecked(on)

    def on_follow_check_toggled(self, on: bool) -> None:
        if on and self._sub is None:
            try:
                self._sub = self.bridge.subscribe([(AGV_STATUS, FOLLOW_INTERVAL_MS, FOLLOW_DURATION_MS)],
                                                  tag=("order", "follow"))
            except KctoolError as e:
                self.result_label.setText(self.tr("Cannot follow: {0}").format(e))
                self.follow_check.setChecked(False)
                return
            self.bridge.request(AGV_STATUS, tag=("order", "status"))  # at once, before the first push
        elif not on and self._sub is not None:
            sub, self._sub = self._sub, None
            self.bridge.unsubscribe(sub)

    def _on_status(self, packet: Any) -> None:
        prog = read_progress(packet.body, self.builder.order_id, i18n.lang())
        # a vehicle that ran orders before this tool: go on from its order id, never below it
        if not self.active and prog.order_id >= self._next_order_id:
            self._next_order_id = prog.order_id + 1
            self._refresh()
        self.progress = prog
        self._show_progress()
        self._apply_passed()
        self.progress_changed.emit(prog)

    def _show_progress(self) -> None:
        prog = self.progress
        if prog is None:
            for w in (self.state_value, self.last_value, self.togo_value):
                w.setText("—")
            self.action_states.clear()
            self.events_list.clear()
            return
        lang = i18n.lang()
        state = label(AGV_STATES, prog.agv_state, lang)
        order = self.tr("order {0} key {1}").format(prog.order_id, prog.task_key) if prog.order_id else \
            self.tr("no order")
        if prog.done and self.active:
            order += " · " + self.tr("done")
        self.state_value.setText(f"{state} · {order}")
        self.last_value.setText(self.tr("point {0} (seq {1}) · path {2}").format(
            prog.last_point_id, prog.point_sequence, prog.last_path_id))
        pts = " ".join(str(i) for _, i in prog.points_to_go) or "—"
        pas = " ".join(str(i) for _, i in prog.paths_to_go) or "—"
        self.togo_value.setText(self.tr("points {0} · paths {1}").format(pts, pas))
        self.action_states.clear()
        for aid, st in sorted(prog.actions.items()):
            QListWidgetItem(f"#{aid}: {label(ACTION_STATES, st, lang)}", self.action_states)
        self.events_list.clear()
        for code, level, text in prog.events:
            QListWidgetItem(f"0x{code:04X} [{level}] {text}", self.events_list)

    def action_state_text(self, action_id: int) -> str:
        """The English/Chinese state label shown for an action id ('' if none reported)."""
        if self.progress is None or action_id not in self.progress.actions:
            return ""
        return label(ACTION_STATES, self.progress.actions[action_id], i18n.lang())

    def shutdown(self) -> None:
        """Stop following (the subscription ends) before the bridge goes."""
        self.set_follow(False)
