"""The main window's menu bar: File (save form as preset, import presets, quit), View (a toggle per
dock, Workspace ▸, Reset layout, Language ▸ one entry per catalogue file) and Help (About).

    menus = WindowMenus(window)      # once the docks and workspaces exist
    menus.add_dock_toggle(dock)      # a dock added later gets its View entry
    menus.retranslate()              # on every language change

The texts keep the window's translation context ("MainWindow"), where the catalogue holds them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QDockWidget

from kctool.ui import i18n

if TYPE_CHECKING:
    from kctool.ui.main_window import MainWindow


class WindowMenus:
    """The menus and actions of one `MainWindow` (`file_menu`, `view_menu`, `help_menu`, …)."""

    def __init__(self, window: MainWindow) -> None:
        self._window = window
        mb = window.menuBar()
        self._build_file_menu(mb.addMenu(""))
        self.view_menu = mb.addMenu("")
        for dock in window.docks.values():
            self.view_menu.addAction(dock.toggleViewAction())
        self._dock_separator = self.view_menu.addSeparator()
        self.workspace_menu = self.view_menu.addMenu("")
        self.workspace_menu.addActions(list(window.workspaces.actions.values()))
        mb.setCornerWidget(window.workspaces.tabs, Qt.Corner.TopRightCorner)
        self.reset_layout_action = QAction(window)
        self.reset_layout_action.triggered.connect(window.reset_layout)
        self.view_menu.addAction(self.reset_layout_action)
        self.view_menu.addSeparator()
        self._build_language_menu(self.view_menu.addMenu(""))
        self.help_menu = mb.addMenu("")
        self.about_action = QAction(window)
        self.about_action.triggered.connect(window.on_about_action_triggered)
        self.help_menu.addAction(self.about_action)

    def _build_file_menu(self, menu) -> None:  # noqa: ANN001 - a QMenu
        window = self._window
        self.file_menu = menu
        self.save_preset_action = QAction(window)
        self.save_preset_action.setShortcut(QKeySequence.StandardKey.Save)
        self.save_preset_action.triggered.connect(window.presets.on_save_button_clicked)
        self.import_action = QAction(window)
        self.import_action.triggered.connect(window.presets.on_import_button_clicked)
        self.quit_action = QAction(window)
        self.quit_action.setShortcut(QKeySequence.StandardKey.Quit)
        self.quit_action.setMenuRole(QAction.MenuRole.QuitRole)
        self.quit_action.triggered.connect(window.close)
        menu.addActions([self.save_preset_action, self.import_action])
        menu.addSeparator()
        menu.addAction(self.quit_action)

    def _build_language_menu(self, menu) -> None:  # noqa: ANN001 - a QMenu
        window = self._window
        self.language_menu = menu
        self.language_group = QActionGroup(window)
        self.language_actions: dict[str, QAction] = {}
        for code, label in i18n.available_languages().items():  # one per catalogue file
            a = QAction(label, window, checkable=True)
            a.setData(code)
            a.triggered.connect(lambda _checked=False, c=code: window.set_language(c))
            self.language_group.addAction(a)
            menu.addAction(a)
            self.language_actions[code] = a
        self.check_language()

    def add_dock_toggle(self, dock: QDockWidget) -> None:
        """View ▸ a toggle for `dock`, after the others."""
        self.view_menu.insertAction(self._dock_separator, dock.toggleViewAction())

    def check_language(self) -> None:
        code = i18n.lang()
        if code in self.language_actions:
            self.language_actions[code].setChecked(True)

    def retranslate(self) -> None:
        self.file_menu.setTitle(QCoreApplication.translate("MainWindow", "&File"))
        self.save_preset_action.setText(QCoreApplication.translate("MainWindow", "&Save form as preset…"))
        self.import_action.setText(QCoreApplication.translate("MainWindow", "&Import presets…"))
        self.quit_action.setText(QCoreApplication.translate("MainWindow", "&Quit"))
        self.view_menu.setTitle(QCoreApplication.translate("MainWindow", "&View"))
        self.reset_layout_action.setText(QCoreApplication.translate("MainWindow", "&Reset layout"))
        self.reset_layout_action.setToolTip(QCoreApplication.translate(
            "MainWindow", "Put this workspace back as on first start, every dock of it shown"))
        self.workspace_menu.setTitle(QCoreApplication.translate("MainWindow", "&Workspace"))
        self.language_menu.setTitle(QCoreApplication.translate("MainWindow", "&Language"))
        self.help_menu.setTitle(QCoreApplication.translate("MainWindow", "&Help"))
        self.about_action.setText(QCoreApplication.translate("MainWindow", "&About kctool"))
        self.check_language()


__all__ = ["WindowMenus"]
