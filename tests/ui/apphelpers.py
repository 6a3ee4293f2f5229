"""Helpers shared by the tests of the assembled application (controller, connection bar)."""

from __future__ import annotations

import socket

from PySide6.QtCore import QCoreApplication, QEvent

from kctool.ui.app import create_main
from kctool.ui.parts import AppParts, DockParts

_BUILT: dict[int, AppParts] = {}  # id(controller) -> the application's parts, while it runs


def parts_of(controller) -> AppParts:
    """The parts `create_main` built around `controller` (made by `app_window_factory`)."""
    return _BUILT[id(controller)]


def docks_of(controller) -> DockParts:
    """The docks (map, traffic log, task editors, …) of `controller`'s window."""
    return parts_of(controller).require_docks()


def unused_port() -> int:
    """A loopback UDP port nobody listens on (for timeout paths)."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def close_app(window, controller, *, flush: bool = True) -> None:
    _BUILT.pop(id(controller), None)
    controller.shutdown()
    window.close()
    window.deleteLater()
    if flush:
        QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


def app_window_factory(qtbot, settings, store, *, docks: bool):
    """(make, cleanup): make(demo=True, settings_=None) -> (window, controller), shown; its other
    parts through `parts_of(controller)` / `docks_of(controller)`."""
    made = []

    def make(demo=True, settings_=None):
        parts = create_main(settings_ or settings, demo=demo, store=store, docks=docks)
        window, controller = parts.window, parts.controller
        _BUILT[id(controller)] = parts
        qtbot.addWidget(window)
        window.show()
        qtbot.waitExposed(window)
        made.append((window, controller))
        return window, controller

    def cleanup():  # every app shut down first, then the deferred deletes in one go
        for w, c in made:
            close_app(w, c, flush=False)
        QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)

    return make, cleanup
