"""Python's cyclic garbage collector runs on the GUI thread only.

Why: the GUI process has other Python threads (the built-in simulator's server, capture relays).
With automatic collection, a collection can start in whichever thread happens to allocate, and
then free unreachable Qt wrappers (a menu, a dialog from a closed window) there. Destroying a
QObject outside its thread takes Qt's locks from that thread while it waits for the GIL, and the
GUI thread, holding the GIL, waits for the same lock: the window freezes for good. (Seen: the
simulator thread collecting a `QMenu` while the main thread deleted another one.)

So, as pyqtgraph's `GarbageCollector` recipe does, automatic collection is switched off and a
timer on the GUI thread runs the same generational collections when their thresholds are passed.
Reference counting still frees everything that is not in a cycle at once, in every thread.
"""

from __future__ import annotations

import gc

from PySide6.QtCore import QObject, QTimer

#: how often the GUI thread looks at the collector's counts
INTERVAL_MS = 100


class MainThreadCollector(QObject):
    """Installed once per application (`install`); ``collect()`` is the timer's slot."""

    def __init__(self, parent: QObject, interval_ms: int = INTERVAL_MS) -> None:
        super().__init__(parent)
        gc.disable()
        self.timer = QTimer(self)
        self.timer.setInterval(interval_ms)
        self.timer.timeout.connect(self.collect)
        self.timer.start()

    def collect(self) -> int:
        """Collect the generations whose thresholds are passed, oldest first; returns what was freed."""
        count, threshold = gc.get_count(), gc.get_threshold()
        for generation in (2, 1, 0):
            if count[generation] > threshold[generation]:
                return gc.collect(generation)
        return 0


def install(app: QObject) -> MainThreadCollector:
    """The application's collector (one per application; a second call returns the first)."""
    existing = app.findChild(MainThreadCollector)
    return existing if existing is not None else MainThreadCollector(app)
