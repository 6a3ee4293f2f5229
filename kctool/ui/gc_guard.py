"""Python's cyclic garbage collector runs on the GUI thread only, and never walks a big map twice.

Why on the GUI thread: the GUI process has other Python threads (the built-in simulator's server,
capture relays, the map loader). With automatic collection, a collection can start in whichever
thread happens to allocate, and then free unreachable Qt wrappers (a menu, a dialog from a closed
window) there. Destroying a QObject outside its thread takes Qt's locks from that thread while it
waits for the GIL, and the GUI thread, holding the GIL, waits for the same lock: the window
freezes for good. (Seen: the simulator thread collecting a `QMenu` while the main thread deleted
another one.) So, as pyqtgraph's `GarbageCollector` recipe does, automatic collection is switched
off and a timer on the GUI thread runs the generational collections when their thresholds are
passed. Reference counting still frees everything that is not in a cycle at once, in every thread.

Why a ledger: a collection walks every object of the generations it collects, holding the GIL,
so every Python thread waits (about 0.4 µs an object here: a 50k-point map is ~700k objects, a
walk of it ~0.27 s). CPython itself runs a full collection only once the objects promoted to the
oldest generation since the last one exceed a quarter of those it held then; a plain
`gc.collect(2)` does not ask, so the timer keeps that rule itself (`_Ledger`: survivors of each
generation-1 collection counted as pending, the oldest generation measured after each full one).
And `bulk_allocation()` wraps a worker building a large long-lived structure (a parsed map and
its drawing data): no collection walks its half-built objects while it runs, and what it built
goes straight to the oldest generation when it ends (`gc.freeze()` + `gc.unfreeze()` move lists,
they walk nothing), counted as long-lived, not as pending. Cyclic garbage that rode along is freed
by the next full collection.
"""

from __future__ import annotations

import gc
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from PySide6.QtCore import QObject, QTimer

#: how often the GUI thread looks at the collector's counts
INTERVAL_MS = 100

#: held while the timer collects and while a bulk load's objects are promoted: the two never overlap
_LOCK = threading.RLock()  # re-entrant: a finalizer run by a collection may start a bulk build


class _Ledger:
    """CPython's rule for full collections, kept for the timer (the interpreter's own counters are
    not readable from Python): `pending`, objects promoted to the oldest generation since the last
    full collection; `long_lived`, the oldest generation's size after it."""

    def __init__(self) -> None:
        self.pending = 0
        self.long_lived = 0
        self.bulk = 0  # bulk allocations running

    def full_collection_due(self) -> bool:
        return self.pending > self.long_lived // 4


_LEDGER = _Ledger()


def _young_objects() -> int:
    return len(gc.get_objects(generation=0)) + len(gc.get_objects(generation=1))


@contextmanager
def bulk_allocation() -> Iterator[None]:
    """Run a large build (in any thread) without collections walking it; its survivors end in the
    oldest generation, counted as long-lived. Nested and concurrent uses are counted."""
    with _LOCK:
        _LEDGER.bulk += 1
    was_enabled = gc.isenabled()
    gc.disable()  # where no collector is installed (CLI, tests), automatic collection pauses too
    try:
        yield
    finally:
        with _LOCK:
            _LEDGER.bulk -= 1
            _LEDGER.long_lived += _young_objects()
            gc.freeze()    # every generation to the permanent one ...
            gc.unfreeze()  # ... and that into the oldest: no object examined
        if was_enabled:
            gc.enable()


class MainThreadCollector(QObject):
    """Installed once per application (`install`); ``collect()`` is the timer's slot."""

    def __init__(self, parent: QObject, interval_ms: int = INTERVAL_MS) -> None:
        super().__init__(parent)
        gc.disable()
        with _LOCK:
            _LEDGER.long_lived = max(_LEDGER.long_lived, len(gc.get_objects(generation=2)))
        self.timer = QTimer(self)
        self.timer.setInterval(interval_ms)
        self.timer.timeout.connect(self.collect)
        self.timer.start()

    def collect(self) -> int:
        """Once generation 0 passed its threshold, collect the oldest generation that is due (the
        oldest only under CPython's quarter rule); nothing while a bulk allocation runs. Returns
        the number of unreachable objects found."""
        with _LOCK:
            if _LEDGER.bulk:
                return 0
            count, threshold = gc.get_count(), gc.get_threshold()
            if count[0] <= threshold[0]:  # CPython, too, looks only once generation 0 overflows
                return 0
            if count[2] > threshold[2] and _LEDGER.full_collection_due():
                found = gc.collect(2)
                _LEDGER.pending, _LEDGER.long_lived = 0, len(gc.get_objects(generation=2))
                return found
            if count[1] > threshold[1]:
                young = _young_objects()
                found = gc.collect(1)
                _LEDGER.pending += max(0, young - found)
                return found
            return gc.collect(0)


def install(app: QObject) -> MainThreadCollector:
    """The application's collector (one per application; a second call returns the first)."""
    existing = app.findChild(MainThreadCollector)
    return existing if existing is not None else MainThreadCollector(app)
