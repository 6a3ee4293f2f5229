"""Wire the support features into the main window: the crash dialog and Help ▸ Create support
bundle… (Help ▸ About opens `about.AboutDialog` from the window itself)."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QObject
from PySide6.QtGui import QAction

from kctool.ui import i18n
from kctool.ui.parts import AppParts
from kctool.ui.support.bundle_action import create_support_bundle
from kctool.ui.support.crash import install_crash_reporter


class SupportMenu(QObject):
    """Help ▸ Create support bundle…, owned by the window (its connections end with it)."""

    def __init__(self, parts: AppParts) -> None:
        window = parts.window
        super().__init__(window)
        self.window, self.parts = window, parts
        self.action = QAction(window)
        self.action.setObjectName("supportBundleAction")
        self.action.triggered.connect(self.on_action_triggered)
        menu = window.help_menu
        first = menu.actions()[0] if menu.actions() else None
        menu.insertAction(first, self.action)
        menu.insertSeparator(first)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def on_action_triggered(self) -> None:
        create_support_bundle(self.window, self.parts)

    def retranslate(self, *_args) -> None:
        self.action.setText(QCoreApplication.translate("SupportBundle", "Create &support bundle…"))


def attach_support(parts: AppParts, *, crash_dialog: bool = True) -> SupportMenu:
    """`crash_dialog`: also route uncaught exceptions to the dialog (process-wide: the
    application does; tests of the menu leave pytest-qt's own exception capture in place)."""
    if crash_dialog:
        install_crash_reporter()
    window = parts.window
    window.support_menu = SupportMenu(parts)
    window.support_bundle_action = window.support_menu.action
    return window.support_menu
