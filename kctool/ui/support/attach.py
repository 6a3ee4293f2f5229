"""Wire the support features into the main window: the crash dialog, Help ▸ Create support
bundle… (Help ▸ About opens `about.AboutDialog` from the window itself)."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QAction

from kctool.ui import i18n
from kctool.ui.support.bundle_action import create_support_bundle
from kctool.ui.support.crash import install_crash_reporter


def attach_support(window, controller) -> None:
    install_crash_reporter()
    menu = window.help_menu
    window.support_bundle_action = bundle = QAction(window)
    bundle.setObjectName("supportBundleAction")
    bundle.triggered.connect(lambda: create_support_bundle(window, controller))
    first = menu.actions()[0] if menu.actions() else None
    menu.insertAction(first, bundle)
    menu.insertSeparator(first)
    def retranslate(*_args) -> None:
        bundle.setText(QCoreApplication.translate("SupportBundle", "Create &support bundle…"))

    i18n.language().changed.connect(retranslate)
    retranslate()
