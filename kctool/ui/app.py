"""The GUI entry point: ``python -m kctool.ui.app`` or `run(sys.argv)`."""

from __future__ import annotations

import sys

from PySide6.QtWidgets import QApplication

from kctool.ui import i18n
from kctool.ui.settings import APPLICATION, ORGANISATION, Settings
from kctool.ui.style import apply_style


def make_app(argv: list[str] | None = None) -> QApplication:
    app = QApplication.instance() or QApplication(list(argv or sys.argv))
    app.setOrganizationName(ORGANISATION)
    app.setApplicationName(APPLICATION)
    app.setApplicationDisplayName("kctool")
    apply_style(app)
    return app


def start_language(settings: Settings) -> str:
    """The stored language, else the system's (Chinese locales get Chinese)."""
    code = settings.get("ui/language") or i18n.system_language()
    i18n.set_language(code)
    return code


def run(argv: list[str] | None = None) -> int:
    """Start the GUI; returns the process exit code."""
    from kctool.ui.main_window import MainWindow

    app = make_app(argv)
    settings = Settings()
    start_language(settings)
    window = MainWindow(settings)
    window.show()
    return app.exec()


def main() -> None:  # console-script entry point
    sys.exit(run(sys.argv))


if __name__ == "__main__":
    main()
