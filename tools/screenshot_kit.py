"""What the screenshot scripts share: the repository on the import path, the Qt application,
the output folder, waiting with the event loop running, the demo window and closing it.

    from screenshot_kit import OUT, REPO, close, open_demo, pump, pump_until, start

Imported first by `tools/*screenshots.py` (run as `python3 tools/<script>.py`, so `tools/` is on
the path), before anything from `kctool`.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from PySide6.QtCore import QEventLoop, QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from kctool.presets import PresetStore  # noqa: E402
from kctool.ui.app import create_main, make_app  # noqa: E402
from kctool.ui.parts import AppParts  # noqa: E402
from kctool.ui.settings import Settings  # noqa: E402

OUT = REPO / "docs" / "screenshots"


def start() -> QApplication:
    """The application at scale 1 (pixel sizes as asked), and the output folder made."""
    os.environ.setdefault("QT_SCALE_FACTOR", "1")
    app = make_app(sys.argv[:1])
    OUT.mkdir(parents=True, exist_ok=True)
    return app


def pump(ms: int) -> None:
    """Let the event loop run (timers, sockets, paints) for `ms` milliseconds."""
    end = time.monotonic() + ms / 1000
    while time.monotonic() < end:
        loop = QEventLoop()
        QTimer.singleShot(20, loop.quit)
        loop.exec()


def pump_until(done: Callable[[], bool], timeout: float = 5.0) -> bool:
    """Run the event loop until `done()` holds or `timeout` seconds pass; whether it holds."""
    deadline = time.monotonic() + timeout
    while not done() and time.monotonic() < deadline:
        pump(20)
    return done()


def open_demo(tmp: Path, size: tuple[int, int], settings: Settings | None = None) -> AppParts:
    """`kctool --demo` with throw-away settings and presets under `tmp`, shown at `size`: the
    application's parts (window, controller, docks)."""
    settings = settings or Settings(path=tmp / "kctool.ini")
    parts = create_main(settings, demo=True, store=PresetStore(tmp / "presets"))
    parts.window.resize(*size)
    parts.window.show()
    return parts


def close(app: QApplication, window, controller=None) -> None:  # noqa: ANN001
    """Shut the controller down (simulator, sockets) and dispose of the window."""
    if controller is not None:
        controller.shutdown()
    window.close()
    window.deleteLater()
    app.processEvents()
