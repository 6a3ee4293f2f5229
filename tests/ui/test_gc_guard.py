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


def _in_generation(obj: object, generation: int) -> bool:
    return any(o is obj for o in gc.get_objects(generation=generation))


def test_a_bulk_build_is_not_walked_while_it_runs_and_ends_in_the_oldest_generation(qapp):
    """A parsed map is hundreds of thousands of objects: walking them on every young collection
    stalls the GUI; they go to the oldest generation in one move when the build ends."""
    collector = gc_guard.install(qapp)
    walked: list[int] = []

    def note(phase: str, info: dict) -> None:
        if phase == "start":
            walked.append(info["generation"])

    gc.callbacks.append(note)
    try:
        built: list[object] = []

        def build() -> None:
            with gc_guard.bulk_allocation():
                built.append([[i] for i in range(gc.get_threshold()[0] * 5)])
                # the GUI thread's timer fires meanwhile: past the threshold, yet nothing is walked
                ticked.append(collector.collect())

        ticked: list[int] = []
        worker = threading.Thread(target=build)
        worker.start()
        worker.join()
        assert ticked == [0] and walked == []
        assert _in_generation(built[0], 2) and not _in_generation(built[0], 0)
        assert not gc.isenabled()  # the collector's choice stays
    finally:
        gc.callbacks.remove(note)


def test_bulk_allocation_without_a_collector_restores_automatic_collection():
    before = gc.isenabled()
    gc.enable()
    try:
        with gc_guard.bulk_allocation():
            assert not gc.isenabled()
            obj = {"k": []}
        assert gc.isenabled() and _in_generation(obj, 2)
    finally:
        if not before:
            gc.disable()


def _past_generation_0s_threshold() -> list[list[int]]:
    keep: list[list[int]] = []
    while gc.get_count()[0] <= gc.get_threshold()[0]:
        keep.append([])
    return keep


def test_a_full_collection_waits_until_a_quarter_of_the_old_generation_was_promoted(qapp, monkeypatch):
    """CPython's own rule: `gc.collect(2)` on every tenth generation-1 pass would walk a loaded
    50k map (~0.3 s) every few seconds of normal work."""
    collector = gc_guard.install(qapp)
    walked: list[int] = []
    gc.callbacks.append(lambda phase, info: walked.append(info["generation"]) if phase == "start" else None)
    try:
        ledger = gc_guard._LEDGER
        monkeypatch.setattr(ledger, "long_lived", 10**9)
        monkeypatch.setattr(ledger, "pending", 0)
        for _ in range((gc.get_threshold()[1] + 1) * (gc.get_threshold()[2] + 2)):
            keep = _past_generation_0s_threshold()
            collector.collect()
            del keep
        assert walked and 2 not in walked and 1 in walked  # young ones ran, the full one did not
        assert ledger.pending > 0  # survivors of generation 1 counted
        monkeypatch.setattr(ledger, "pending", 10**9 // 4 + 1)
        walked.clear()
        for _ in range(gc.get_threshold()[1] + 1):
            keep = _past_generation_0s_threshold()
            collector.collect()
            del keep
        assert 2 in walked and ledger.pending == 0  # due: the full collection ran and reset the ledger
    finally:
        gc.callbacks.pop()
