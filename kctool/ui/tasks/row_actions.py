"""The order editor's "Actions of the selected point or path" box: the row's actions, the
action type and execution mode, the parameter form generated from the type's layout
(`kctool.protocol.actions.ACTION_PARAMS`), Add / Remove action — a view only."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import (
    QComboBox, QFormLayout, QGroupBox, QHBoxLayout, QLabel, QListWidget, QListWidgetItem, QPushButton, QVBoxLayout,
    QWidget,
)

from kctool.protocol import actions as A
from kctool.protocol.schema import schema_of
from kctool.ui import i18n
from kctool.ui.forms.form import FormContext, StructForm

#: the action types offered, in menu order
ACTION_CHOICES = (A.FORK_LIFT, A.TRAY_LIFT, A.PAUSE, A.RESUME, A.CANCEL)



def choice_label(choices, code: int) -> str:
    lang = i18n.lang()
    for c in choices:
        if c.code == code:
            return c.label(lang)
    return f"0x{code:02X}"


class RowActionsBox(QGroupBox):
    def __init__(self, on_add: Callable[[], None], on_remove: Callable[[], None],
                 parent: QWidget | None = None) -> None:
        super().__init__(parent)
        al = QVBoxLayout(self)
        self.action_list = QListWidget(objectName="row_actions")
        al.addWidget(self.action_list)
        self.action_list.itemSelectionChanged.connect(self.update_buttons)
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
        self.add_action_button = QPushButton(clicked=on_add)
        self.remove_action_button = QPushButton(clicked=on_remove)
        ab.addWidget(self.add_action_button)
        ab.addWidget(self.remove_action_button)
        al.addLayout(ab)
        self.editable = False

    def retranslate(self) -> None:
        self.setTitle(QCoreApplication.translate("OrderEditor", "Actions of the selected point or path"))
        self.type_label.setText(QCoreApplication.translate("OrderEditor", "Action"))
        self.mode_label.setText(QCoreApplication.translate("OrderEditor", "Execution"))
        self.add_action_button.setText(QCoreApplication.translate("OrderEditor", "Add action"))
        self.remove_action_button.setText(QCoreApplication.translate("OrderEditor", "Remove action"))
        cur_type = self.type_combo.currentData()
        self.type_combo.blockSignals(True)
        self.type_combo.clear()
        for t in ACTION_CHOICES:
            self.type_combo.addItem(f"0x{t:02X} {choice_label(A.ACTION_TYPES, t)}", t)
        self.type_combo.setCurrentIndex(max(0, self.type_combo.findData(cur_type)))
        self.type_combo.blockSignals(False)
        cur_mode = self.mode_combo.currentData()
        self.mode_combo.clear()
        for c in A.EXEC_MODES:
            self.mode_combo.addItem(f"{c.code} {choice_label(A.EXEC_MODES, c.code)}", c.code)
        self.mode_combo.setCurrentIndex(max(0, self.mode_combo.findData(cur_mode)))
        self.build_params_form()

    def on_type_combo_currentIndexChanged(self, _index: int) -> None:
        self.build_params_form()

    def build_params_form(self) -> None:
        if self.params_form is not None:
            self.params_form.setParent(None)
            self.params_form.deleteLater()
        layout = A.ACTION_PARAMS[self.type_combo.currentData() or A.FORK_LIFT]
        self.params_form = StructForm(schema_of(layout), lambda: "params.", lambda: None, FormContext(), self)
        self.params_form.set_value({})
        self.params_holder.addWidget(self.params_form)

    def show_actions(self, texts: list[str], *, editable: bool) -> None:
        """The selected row's actions; `editable`: a draft row (a sent one is read-only)."""
        self.action_list.clear()
        for text in texts:
            QListWidgetItem(text, self.action_list)
        self.editable = editable
        self.add_action_button.setEnabled(editable)
        self.update_buttons()

    def update_buttons(self, *_args) -> None:
        # removes the selected action (clicked or keyed), else the last one
        self.remove_action_button.setEnabled(self.editable and self.action_list.count() > 0)

    def set_action_type(self, action_type: int) -> None:
        self.type_combo.setCurrentIndex(self.type_combo.findData(action_type))

    def chosen(self) -> tuple[int, dict, int]:
        """(action type, parameters typed, execution mode)."""
        params = self.params_form.get_value() if self.params_form is not None else {}
        return self.type_combo.currentData(), params, self.mode_combo.currentData() or 0
