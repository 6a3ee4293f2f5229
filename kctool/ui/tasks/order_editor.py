"""The dispatch order editor (0xAE) with its instant actions (0xB2) and 0xAF progress — the view.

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

**Follow** subscribes to 0xAF and shows the AGV state, the last point/path passed, what is still
to go, action states and abnormal events; rows behind the vehicle are greyed out.

**Save… / Load…** write and read the draft as an order file (`kctool.tasks.jsonfile`,
``kctool-order``): its points, paths (with their postures and limits) and actions. A loaded
draft keeps the file's rows as long as its points are not changed; its order id is shown when
it is not below the builder's count (ids never go back). **Save as preset…** hands the same dict
to the saver the app wires (`set_preset_saver`); `load_order_dict` takes it back.

The workflow lives apart from this widget: the draft in `kctool.tasks.order_draft.OrderDraft`
(Qt-free), sending, replies and Follow in `kctool.ui.tasks.order_link.OrderLink`, the progress
box in `kctool.ui.tasks.order_progress_box`.

Signals:
    order_sent(object): the 0xAE body sent (dict).
    progress_changed(object): a `Progress` read from a 0xAF reply or push.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox, QFileDialog, QHBoxLayout, QLabel, QLineEdit, QPushButton, QSplitter, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.maps import SiteMap
from kctool.protocol import actions as A
from kctool.tasks.errors import TaskFileError
from kctool.tasks.jsonfile import load_order, order_from_dict, order_to_dict, save_order
from kctool.tasks.order_draft import OrderDraft, parse_ids
from kctool.tasks.order_progress import Progress, read_progress
from kctool.tasks.orders import INSTANT_ACTION, ORDER, OrderKey
from kctool.ui import i18n
from kctool.ui.forms.form import StructForm
from kctool.ui.live_text import Msg, concat, text_of
from kctool.ui.tasks.order_link import AGV_STATUS, FOLLOW_DURATION_MS, FOLLOW_INTERVAL_MS, SUBSCRIBE, OrderLink
from kctool.ui.tasks.order_progress_box import OrderProgressBox
from kctool.ui.tasks.order_rows import ROLE_ROW, OrderRows
from kctool.ui.tasks.result_line import ResultLine
from kctool.ui.tasks.row_actions import ACTION_CHOICES, RowActionsBox, choice_label

__all__ = ["ACTION_CHOICES", "AGV_STATUS", "FOLLOW_DURATION_MS", "FOLLOW_INTERVAL_MS", "ROLE_ROW", "SUBSCRIBE",
           "OrderEditor", "describe_action", "parse_ids"]

#: parameters the tool fills for the active order (instant-action types used inside an order)
ORDER_FIELDS = ("order_id", "task_key")
_choice_label = choice_label  # the old name


def _msg(source: str, *args: Any) -> Msg:
    """A line of the result label, kept as its record (`ResultLine`)."""
    return Msg("OrderEditor", source, *args)


def describe_action(a: dict) -> str:
    """'#3 fork lift (height=0.8, move=1 …)' for lists and tooltips."""
    params = a.get("params") or {}
    args = ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                     for k, v in params.items()) if isinstance(params, dict) else params.hex()
    return f"#{a['action_id']} {_choice_label(A.ACTION_TYPES, a['action_type'])} ({args})"


class OrderEditor(QWidget):
    order_sent = Signal(object)
    progress_changed = Signal(object)

    def __init__(self, bridge: Any, site_provider: Callable[[], SiteMap | None],
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.bridge = bridge
        self.site_provider = site_provider
        self.order = OrderDraft(site_provider)
        self.progress: Progress | None = None
        self._view: Any = None
        #: (order dict, default name) → saves a task preset; set by the app (`set_preset_saver`)
        self.preset_saver: Callable[[dict, str], Any] | None = None
        self._build_ui()
        self.link = OrderLink(bridge, self)
        self.link.message.connect(self.result_label.setText)
        self.link.answered.connect(self.on_link_answered)
        self.link.status_received.connect(self._on_status)
        self.progress_box.bind_follow(self.link)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self._refresh()

    # the draft's and the link's state, as the editor's own (tests and the presets read it here)
    @property
    def draft(self) -> OrderKey | None:
        return self.order.key

    @property
    def draft_actions(self) -> dict[tuple[str, int], list[dict]]:
        return self.order.actions

    @property
    def targets(self) -> list[int]:
        return self.order.targets

    @property
    def last_exec_code(self) -> int | None:
        return self.link.last_exec_code

    @last_exec_code.setter
    def last_exec_code(self, code: int | None) -> None:
        self.link.last_exec_code = code

    @property
    def following(self) -> bool:
        return self.link.following

    @property
    def params_form(self) -> StructForm | None:
        return self.actions_box.params_form

    @property
    def active(self) -> bool:
        """An order was sent and not cancelled or replaced."""
        return self.order.active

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
        for w in (self.order_id_label, self.order_id_edit, self.task_key_label, self.task_key_edit):
            ids.addWidget(w)
        ids.addStretch(1)
        self.save_button = QPushButton(clicked=self.on_save_clicked, objectName="save_order")
        self.load_button = QPushButton(clicked=self.on_load_clicked, objectName="load_order")
        self.preset_button = QPushButton(clicked=self.on_preset_clicked, objectName="save_order_preset")
        self.preset_button.setVisible(False)
        for b in (self.save_button, self.load_button, self.preset_button, self.new_button):
            ids.addWidget(b)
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

        # the rows | the selected row's actions | the progress: three columns, so that at 1280×720
        # every button is on screen without scrolling (stacked, they were 780 px tall)
        split = self.columns = QSplitter(Qt.Orientation.Horizontal)
        split.setChildrenCollapsible(False)
        self.rows = OrderRows(describe_action)
        self.rows.currentItemChanged.connect(self._show_row_actions)
        self.rows.itemSelectionChanged.connect(self._show_row_actions)  # mouse and keys alike
        split.addWidget(self.rows)
        self.actions_box = box = RowActionsBox(self.on_add_action_clicked, self.on_remove_action_clicked)
        self.action_list, self.type_combo, self.mode_combo = box.action_list, box.type_combo, box.mode_combo
        self.add_action_button, self.remove_action_button = box.add_action_button, box.remove_action_button
        split.addWidget(self.actions_box)
        root.addWidget(split, 1)
        self.progress_box = pb = OrderProgressBox()
        self.follow_check, self.state_value, self.last_value = pb.follow_check, pb.state_value, pb.last_value
        self.togo_value, self.action_states, self.events_list = pb.togo_value, pb.action_states, pb.events_list
        split.addWidget(self.progress_box)
        for i, stretch in enumerate((3, 2, 2)):
            split.setStretchFactor(i, stretch)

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
        self.result_label = ResultLine()  # kept as its record: shown again in a new language
        root.addWidget(self.result_label)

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
        self.rows.retranslate()
        self.actions_box.retranslate()
        self.send_button.setText(self.tr("Send order"))
        self.extend_button.setText(self.tr("Extend order"))
        self.pause_button.setText(self.tr("Pause"))
        self.resume_button.setText(self.tr("Resume"))
        self.cancel_button.setText(self.tr("Cancel"))
        self.stop_now_check.setText(self.tr("stop now"))
        self.progress_box.retranslate()
        self._refresh()
        self._show_progress()

    # -- map -----------------------------------------------------------------------------------
    def connect_map(self, view: Any) -> None:
        """Follow the Target tool of `view` (a MapView): its picks become the draft's points."""
        if self._view is not None:
            self._view.targets_changed.disconnect(self.on_view_targets_changed)
        self._view = view
        if view is not None:
            view.targets_changed.connect(self.on_view_targets_changed)

    def on_view_targets_changed(self, ids: list) -> None:
        self.set_targets(self.order.map_picks(ids))

    # -- the draft -----------------------------------------------------------------------------
    def set_targets(self, ids: list[int]) -> None:
        self.order.targets = list(ids)
        self._refresh()

    def add_points(self, ids: list[int]) -> None:
        self.set_targets(self.targets + list(ids))

    def _refresh(self) -> None:
        if not hasattr(self, "rows"):
            return
        order = self.order
        order.compute()
        self.rows.show_rows(order.sent_rows, order.rows(), order.actions)
        order_id, task_key = order.shown_ids()
        self.order_id_edit.setText(str(order_id))
        self.task_key_edit.setText(task_key)
        has_draft = self.draft is not None
        self.send_button.setEnabled(has_draft)
        self.extend_button.setEnabled(has_draft and self.active)
        for b in (self.pause_button, self.resume_button, self.cancel_button):
            b.setEnabled(self.active)
        self.undo_button.setEnabled(bool(self.targets))
        if order.error:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Cannot build the order: {0}"), order.error))
        self._apply_passed()
        self._show_row_actions()

    def _apply_passed(self) -> None:
        prog = self.progress
        ours = prog is not None and prog.ours and self.active
        self.rows.mark_passed(lambda seq: bool(ours and prog.passed(seq)))

    def passed_sequences(self) -> list[int]:
        """Sequence numbers of the rows shown as passed (greyed out)."""
        return self.rows.passed_sequences()

    # -- actions of a row ----------------------------------------------------------------------
    def select_row(self, kind: str, sequence: int) -> None:
        """Select the draft row of that kind and sequence number (for tests and the map)."""
        self.rows.select_row(kind, sequence)

    def _show_row_actions(self, *_: Any) -> None:
        row = self.rows.current_row()
        acts = [] if row is None else self.order.row_actions(row[0], row[1], sent=row[2])
        self.actions_box.show_actions([describe_action(a) for a in acts], editable=row is not None and not row[2])

    def set_action_type(self, action_type: int) -> None:
        self.actions_box.set_action_type(action_type)

    def on_add_action_clicked(self) -> None:
        row = self.rows.current_row()
        if row is None or row[2]:
            return
        action_type, params, mode = self.actions_box.chosen()
        try:
            self.order.add_action(row[:2], action_type, params, exec_mode=mode)
        except KctoolError as e:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Action refused: {0}"), text_of(e)))
            return
        self._refresh()

    def on_remove_action_clicked(self) -> None:
        row = self.rows.current_row()
        if row is None or row[2]:
            return
        self.order.remove_action(row[:2], self.action_list.currentRow())
        self._refresh()

    # -- buttons -------------------------------------------------------------------------------
    def on_add_clicked(self) -> None:
        try:
            ids = parse_ids(self.point_edit.text())
        except ValueError:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Type point ids as numbers, e.g. 1, 5, 9")))
            return
        self.point_edit.clear()
        self.add_points(ids)

    def on_remove_last_clicked(self) -> None:
        self.set_targets(self.targets[:-1])

    def on_clear_clicked(self) -> None:
        self.order.clear()
        if self._view is not None:
            self._view.clear_picks()
        self.set_targets([])

    def on_new_clicked(self) -> None:
        """Forget the active order; the next Send opens the next order id with task key 1."""
        self.order.new_order()
        self.progress = None
        self.on_clear_clicked()
        self.result_label.clear()

    # -- files and presets ---------------------------------------------------------------------
    def draft_key(self) -> OrderKey | None:
        """The draft as the 0xAE key Send would build now, actions attached (None: no draft)."""
        return self.order.key_with_actions()

    def order_dict(self) -> dict | None:
        key = self.draft_key()
        return None if key is None else order_to_dict(key)

    def save_to(self, path: Any) -> bool:
        key = self.draft_key()
        if key is None:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Nothing to save: add points first")))
            return False
        try:
            save_order(key, path)
        except (KctoolError, OSError) as e:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Not saved: {0}"), text_of(e)))
            return False
        self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Saved {0}"), str(path)))
        return True

    def load_from(self, path: Any) -> bool:
        """Load an order file into the draft; a bad file changes nothing and names its lines."""
        return self._load(lambda: load_order(path), path, (KctoolError, OSError))

    def load_order_dict(self, doc: dict, source: str = "preset") -> bool:
        return self._load(lambda: order_from_dict(doc, path=source), source, (KctoolError,))

    def _load(self, read: Callable[[], OrderKey], source: Any, errors: tuple[type[Exception], ...]) -> bool:
        try:
            key = read()
        except TaskFileError as e:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Not loaded: {0}"), e.report_text()))
            return False
        except errors as e:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Not loaded: {0}"),
                                          concat(str(source), ": ", text_of(e))))
            return False
        self.set_draft(key)
        self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Loaded {0}"), str(source)))
        return True

    def load_task_dict(self, doc: dict, source: str = "preset") -> bool:  # same name as the task editors
        return self.load_order_dict(doc, source)

    def set_draft(self, key: OrderKey) -> None:
        """Make `key` (from a file) the draft: its points, paths and actions; its order id when
        not below the count. The map's picks are left alone."""
        self.order.load(key)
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
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Nothing to save: add points first")))
        elif self.preset_saver is not None:
            self.preset_saver(doc, self.preset_name())

    # -- sending (OrderLink) -------------------------------------------------------------------
    def on_send_clicked(self) -> None:
        self._send_key(extend=False)

    def on_extend_clicked(self) -> None:
        self._send_key(extend=True)

    def _send_key(self, *, extend: bool) -> None:
        try:
            built = self.order.build_send(extend=extend)
        except KctoolError as e:
            self.result_label.setText(_msg(QT_TRANSLATE_NOOP("OrderEditor", "Cannot build the order: {0}"), text_of(e)))
            return
        if built is None:
            return
        key, body = built
        if not self.link.request(ORDER, body, "extend" if extend else "order"):
            return  # refused (disarmed …): the reason is on the result line, the draft stays a draft
        self.order.mark_sent(key, extend=extend, map_linked=self._view is not None)
        self.order_sent.emit(body)
        self._refresh()

    def on_pause_clicked(self) -> None:
        self._instant("pause")

    def on_resume_clicked(self) -> None:
        self._instant("resume")

    def on_cancel_clicked(self) -> None:
        self._instant("cancel")

    def _instant(self, what: str) -> None:
        try:
            body = self.order.instant(what, stop_now=self.stop_now_check.isChecked())
        except KctoolError as e:
            self.result_label.setText(text_of(e))
            return
        self.link.request(INSTANT_ACTION, body, what)

    def on_link_answered(self, what: str, code: int) -> None:
        if what == "cancel" and code == 0:
            self.order.builder.finish()  # the order is gone: Send opens the next one
            self._refresh()

    # -- follow --------------------------------------------------------------------------------
    def set_follow(self, on: bool) -> None:
        self.follow_check.setChecked(on)

    def _on_status(self, packet: Any) -> None:
        prog = read_progress(packet.body, self.order.builder.order_id, i18n.lang())
        if self.order.observe_order_id(prog.order_id):
            self._refresh()
        self.progress = prog
        self._show_progress()
        self._apply_passed()
        self.progress_changed.emit(prog)

    def _show_progress(self) -> None:
        self.progress_box.show_progress(self.progress, active=self.active)

    def action_state_text(self, action_id: int) -> str:
        """The English/Chinese state label shown for an action id ('' if none reported)."""
        return OrderProgressBox.action_state_text(self.progress, action_id)

    def shutdown(self) -> None:
        """Stop following (the subscription ends) before the bridge goes."""
        self.set_follow(False)
