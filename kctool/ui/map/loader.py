"""Map files are read and parsed off the GUI thread: `MapLoader` runs one load at a time in a
`QThread`, reports progress, can be cancelled, and hands the map back to the GUI thread made
ready to draw (a `PreparedMap`: the canvas layers' arrays, tiles and paths built in the worker
too, so showing even a 50k-point map is a few assignments on the GUI thread).

    loader = MapLoader(parent)
    loader.loaded.connect(view.load_map)       # a PreparedMap: .site parsed, its drawing data built
    loader.failed.connect(show_reason)         # "…/site.xmap, line 12 (advanced_point id=4): …"
    loader.progress.connect(bar.setValue)      # 0..100
    loader.load(path); loader.cancel()

The parser stays Qt-free (`kctool.maps.parser.parse_map(progress=…)`): the worker's progress
callback emits the percentage and raises `Cancelled` once `cancel()` was asked for, so a
cancelled load stops within a few thousand elements and nothing reaches the view — the map
shown before stays. A new `load` cancels the one running; results of a superseded load are
dropped. Only one object crosses threads: the finished PreparedMap (its SiteMap immutable, its
arrays and Qt value types not touched by the worker once handed over).
"""

from __future__ import annotations

import os
import threading
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, QThread, Qt, Signal

from kctool.maps.errors import MapFileError
from kctool.maps.parser import Cancelled, estimate_elements, parse_map
from kctool.maps.safexml import DEFAULT_MAX_BYTES, read_limited
from kctool.ui.gc_guard import bulk_allocation
from kctool.ui.map.layers import CurveLayer
from kctool.ui.map.prepared import prepare_map


class _LoadJob(QThread):
    """One file: read, parse (with progress and cancel), compute the geometry and the drawing data."""

    progress_made = Signal(int)
    done = Signal(object)
    error = Signal(str)
    stopped = Signal()

    def __init__(self, path: str, max_bytes: int, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.path = path
        self.max_bytes = max_bytes
        self.cancel_event = threading.Event()
        self._last_percent = -1

    def _tick(self, n: int, total: int) -> None:
        if self.cancel_event.is_set():
            raise Cancelled
        percent = min(90, 5 + n * 85 // total)  # 5 %: read; 90 %: parsed; the rest: drawing data
        if percent != self._last_percent:
            self._last_percent = percent
            self.progress_made.emit(percent)

    def _check(self) -> None:
        if self.cancel_event.is_set():
            raise Cancelled

    def run(self) -> None:  # noqa: D102 - QThread's entry point, runs in the worker thread
        try:
            data = read_limited(self.path, self.max_bytes)
            self._check()
            self.progress_made.emit(5)
            total = estimate_elements(data)
            with bulk_allocation():  # the map is long-lived: no collection walks it while it is built
                site = parse_map(data, source=self.path, max_bytes=self.max_bytes,
                                 progress=lambda n: self._tick(n, total))
                del data
                self._check()
                self.progress_made.emit(90)
                prepared = prepare_map(site, levels=CurveLayer.PREBUILT, check=self._check)
            self._check()
            self.progress_made.emit(100)
            self.done.emit(prepared)
        except Cancelled:
            self.stopped.emit()
        except MapFileError as exc:
            self.error.emit(str(exc))
        except MemoryError:
            self.error.emit(QCoreApplication.translate(
                "MapLoader", "{0}: not enough memory to load this map").format(self.path))
        except Exception as exc:  # noqa: BLE001 - a worker must report, never die with a traceback
            self.error.emit(QCoreApplication.translate(
                "MapLoader", "{0}: cannot load the map: {1}").format(self.path, exc))


#: every worker thread still running, whichever loader started it: a thread object must outlive
#: its thread (Qt aborts on destroying a running QThread), even if its loader went first
_RUNNING: set[_LoadJob] = set()


class MapLoader(QObject):
    """Loads map files in a worker thread, one at a time.

    Signals (all in the GUI thread):
        started(str): a load of this path began.
        progress(int): percent done, 0..100.
        loaded(object): the map, parsed and made ready to draw: a `PreparedMap` (`.site`).
        failed(str): why it could not be loaded (names the file, and the line where known).
        cancelled(str): the load of this path was cancelled; nothing changed.
        finished(): the current load ended, whichever way.
    """

    started = Signal(str)
    progress = Signal(int)
    loaded = Signal(object)
    failed = Signal(str)
    cancelled = Signal(str)
    finished = Signal()

    def __init__(self, parent: QObject | None = None, *, max_bytes: int = DEFAULT_MAX_BYTES) -> None:
        super().__init__(parent)
        self.max_bytes = max_bytes
        self._job: _LoadJob | None = None
        self._jobs: set[_LoadJob] = set()  # this loader's threads still running
        app = QCoreApplication.instance()
        if app is not None:
            app.aboutToQuit.connect(self.shutdown)

    @property
    def busy(self) -> bool:
        return self._job is not None

    @property
    def path(self) -> str | None:
        """The file being loaded, or None."""
        return self._job.path if self._job is not None else None

    def load(self, path: str | os.PathLike[str]) -> None:
        """Start loading `path` (a load still running is cancelled; its result is dropped)."""
        self._abandon()
        job = _LoadJob(os.fspath(path), self.max_bytes)
        queued = Qt.ConnectionType.QueuedConnection
        job.progress_made.connect(lambda p, j=job: self._on_progress(j, p), queued)
        job.done.connect(lambda prepared, j=job: self._on_done(j, prepared), queued)
        job.error.connect(lambda reason, j=job: self._on_error(j, reason), queued)
        job.stopped.connect(lambda j=job: self._on_stopped(j), queued)
        job.finished.connect(lambda j=job: self._on_thread_finished(j))
        self._job = job
        self._jobs.add(job)
        _RUNNING.add(job)
        self.started.emit(job.path)
        self.progress.emit(0)
        job.start()

    def cancel(self) -> bool:
        """Stop the current load (the map shown stays); False if there was none."""
        job = self._job
        if job is None:
            return False
        job.cancel_event.set()
        self._job = None
        self.cancelled.emit(job.path)
        self.finished.emit()
        return True

    def wait(self, msecs: int = 30_000) -> bool:
        """Block until every worker thread ended (shutdown, tests); True if they did."""
        return all(job.wait(msecs) for job in list(self._jobs))

    def shutdown(self) -> None:
        """Cancel and wait: no worker outlives the application."""
        self._abandon()
        self.wait(10_000)

    # -- internals --------------------------------------------------------------------------------
    def _abandon(self) -> None:
        if self._job is not None:
            self._job.cancel_event.set()
            self._job = None

    def _current(self, job: _LoadJob) -> bool:
        if job is not self._job:
            return False
        try:
            self.objectName()  # raises RuntimeError once the loader itself was deleted
        except RuntimeError:
            job.cancel_event.set()
            return False
        return True

    def _on_progress(self, job: _LoadJob, percent: int) -> None:
        if self._current(job):
            self.progress.emit(percent)

    def _on_done(self, job: _LoadJob, prepared: object) -> None:
        if self._current(job):
            self._job = None
            self.loaded.emit(prepared)
            self.finished.emit()

    def _on_error(self, job: _LoadJob, reason: str) -> None:
        if self._current(job):
            self._job = None
            self.failed.emit(reason)
            self.finished.emit()

    def _on_stopped(self, job: _LoadJob) -> None:
        if self._current(job):  # cancelled from elsewhere than cancel() (not expected)
            self._job = None
            self.cancelled.emit(job.path)
            self.finished.emit()

    def _on_thread_finished(self, job: _LoadJob) -> None:
        _RUNNING.discard(job)
        self._jobs.discard(job)
        job.deleteLater()


def file_name(path: str) -> str:
    return Path(path).name or path


__all__ = ["MapLoader"]
