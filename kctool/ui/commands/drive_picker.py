"""The Drive workspace's command picker: the laser-navigation commands (the service group the
registry declares for driving: mode, relocate, position, navigation control, run and navigation
status, confirm position) one choice away, without the command list of the Commands workspace.

A command picked elsewhere (the Commands workspace, a preset) that is not one of them is shown
as an extra entry at the end, so the picker never claims another command is on the form.

Signals:
    command_picked(object): the `Command` chosen by the user.
"""

from __future__ import annotations

from PySide6.QtCore import Signal
from PySide6.QtWidgets import QComboBox, QSizePolicy, QWidget

from kctool.protocol import REGISTRY
from kctool.protocol.registry import Command, ServiceGroup
from kctool.ui import i18n

# the service group whose commands drive the vehicle by hand
DRIVE_GROUP = ServiceGroup.LASER


def drive_commands() -> list[Command]:
    return [c for c in REGISTRY if c.group is DRIVE_GROUP]


class DrivePicker(QComboBox):
    command_picked = Signal(object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("drivePicker")
        self.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToContents)
        self.setSizePolicy(QSizePolicy.Policy.Maximum, QSizePolicy.Policy.Fixed)
        self._commands = drive_commands()
        self._current: Command | None = None
        self.activated.connect(self.on_activated)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def commands(self) -> list[Command]:
        """The commands offered (the drive group, then the form's command if it is another)."""
        cur = self._current
        extra = [] if cur is None or any(c.code == cur.code for c in self._commands) else [cur]
        return self._commands + extra

    def retranslate(self, *_args) -> None:
        lang = i18n.lang()
        self.setToolTip(self.tr("The drive commands ({group}); every other command is in the "
                                "Commands workspace (Ctrl+1)").format(group=DRIVE_GROUP.label(lang)))
        self.blockSignals(True)
        self.clear()
        for c in self.commands():
            self.addItem(f"{c.hex}  {c.name(lang)}", c.code)
        codes = [c.code for c in self.commands()]
        cur = self._current
        self.setCurrentIndex(codes.index(cur.code) if cur is not None else -1)
        self.blockSignals(False)

    def show_command(self, command: Command | None) -> None:
        """The form now shows `command`: the picker says so (no signal)."""
        self._current = command
        self.retranslate()

    def on_activated(self, index: int) -> None:
        cmds = self.commands()
        if 0 <= index < len(cmds) and (self._current is None or cmds[index].code != self._current.code):
            self.command_picked.emit(cmds[index])
