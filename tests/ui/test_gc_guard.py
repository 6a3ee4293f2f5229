"""Cyclic garbage is freed on the GUI thread, never in a worker thread (kctool.ui.gc_guard)."""

from __future__ import annotations

import gc
import threading

from kctool.ui import gc_guard


class _Cycle:
    freed_in: list[str] = []

    def __init__(self) -> None:
        self.me = self  # only the cyclic collector can free this

    def __del__(self) -> None:
        _Cycle.freed_in.append(threading.current_thread().name)


def test_cycles_are_collected_by_the_gui_thread_timer_not_by_an_allocating_worker(qtbot, qapp):
    collector = gc_guard.install(qapp)
    assert gc_guard.install(qapp) is collector  # one per application
    assert not gc.isenabled()
    _Cycle.freed_in.clear()
    for _ in range(50):
        _Cycle()

    def churn() -> None:  # a simulator-like thread allocating plenty of containers
        junk = [[i] for i in range(200_000)]
        del junk

    worker = threading.Thread(target=churn, name="worker")
    worker.start()
    worker.join()
    assert "worker" not in _Cycle.freed_in
    keep = [[] for _ in range(gc.get_threshold()[0] * 2)]  # live allocations pass generation 0's threshold
    qtbot.waitUntil(lambda: len(_Cycle.freed_in) >= 50, timeout=3000)
    assert set(_Cycle.freed_in) == {threading.main_thread().name}
    del keep


def test_collect_runs_only_past_a_threshold(qapp):
    collector = gc_guard.install(qapp)
    gc.collect()
    _Cycle.freed_in.clear()
    _Cycle()
    assert collector.collect() == 0 and _Cycle.freed_in == []  # below every threshold: nothing
    keep = [[] for _ in range(gc.get_threshold()[0] + 10)]
    assert collector.collect() >= 1 and _Cycle.freed_in == [threading.main_thread().name]
    del keep
