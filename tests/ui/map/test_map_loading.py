"""Map files load in a worker thread: the GUI keeps running, progress advances, Cancel stops
the load and keeps the map shown, an error names the file and the line (issue 10 §3, 14 §4)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from mapcanvas_helpers import WAREHOUSE
from PySide6.QtCore import QMimeData, QPointF, Qt, QTimer, QUrl
from PySide6.QtGui import QDropEvent

from kctool.maps.parser import Cancelled, PROGRESS_EVERY, load_map


@pytest.fixture(scope="module")
def big_map(tmp_path_factory) -> Path:  # noqa: ANN001
    """The 50k-point synthetic map (bench/mapload.py's), written once for this module."""
    from kctool.maps.demo_site import synthetic_site
    from kctool.maps.writer import save_map

    path = tmp_path_factory.mktemp("bigmap") / "synthetic-50k.xmap"
    save_map(synthetic_site(50_000, 60_000), path, style="lean")
    return path


def _loaded(panel, qtbot, path) -> None:  # noqa: ANN001
    with qtbot.waitSignal(panel.load_finished, timeout=30_000) as done:
        panel.open_file(path)
    assert done.args == [True]


def test_the_parser_reports_progress_and_stops_when_the_callback_raises(big_map) -> None:
    seen: list[int] = []
    load_map(WAREHOUSE, progress=seen.append)  # a small map: fewer elements than one report
    assert seen == sorted(seen)

    def stop_at_second(n: int) -> None:
        seen.append(n)
        if len(seen) == 2:
            raise Cancelled

    seen.clear()
    with pytest.raises(Cancelled):
        load_map(big_map, progress=stop_at_second)
    assert seen == [PROGRESS_EVERY, 2 * PROGRESS_EVERY]  # stopped at once, not at the end


def test_a_large_map_loads_while_the_event_loop_keeps_running(panel, qtbot, big_map) -> None:  # noqa: ANN001
    ticks: list[float] = []
    timer = QTimer()
    timer.setInterval(20)
    timer.timeout.connect(lambda: ticks.append(time.monotonic()))
    progress: list[int] = []
    panel.loader.progress.connect(progress.append)
    timer.start()
    try:
        with qtbot.waitSignal(panel.loader.loaded, timeout=60_000):
            assert panel.open_file(big_map)
            assert panel.load_progress.isVisible() and panel.cancel_button.isVisible()
            assert panel.view.site is None  # open_file returned before the parse
        ticks_during_parse = len(ticks)
    finally:
        timer.stop()
    qtbot.waitUntil(lambda: panel.view.site is not None, timeout=30_000)
    assert len(panel.view.site.points) == 50_000
    assert ticks_during_parse >= 5, ticks  # the GUI thread ran its timers during the parse
    assert len(set(progress)) >= 5 and progress == sorted(progress) and progress[-1] == 100
    qtbot.waitUntil(lambda: not panel.load_progress.isVisible())
    assert not panel.cancel_button.isVisible()
    assert "50000 points" in panel.info.text()


def test_a_large_maps_layers_are_built_while_the_event_loop_runs(panel, qtbot, big_map, monkeypatch) -> None:  # noqa: ANN001
    """Showing the 50k map does not block the GUI: its drawing data (curve tiles and their paths,
    arrows, labels, areas) is built in the worker while the GUI thread keeps turning its event
    loop, and the first whole-map frame after it is shown tessellates no curve on the GUI thread."""
    import threading

    from kctool.ui.map import layers
    from kctool.ui.map import loader as loader_module

    gui = threading.get_ident()
    spans: list[tuple[int, float, float]] = []  # (thread, start, end) of each prepare_map
    real_prepare = loader_module.prepare_map

    def timed_prepare(site, **kw):  # noqa: ANN001, ANN202
        start = time.monotonic()
        try:
            return real_prepare(site, **kw)
        finally:
            spans.append((threading.get_ident(), start, time.monotonic()))

    monkeypatch.setattr(loader_module, "prepare_map", timed_prepare)
    tessellated_on_gui: list[int] = []
    real_tile = layers.CurveTiles.tile

    def counted_tile(self, step, k):  # noqa: ANN001, ANN202
        if threading.get_ident() == gui and k not in self.built.get(step, {}):
            tessellated_on_gui.append(k)
        return real_tile(self, step, k)

    monkeypatch.setattr(layers.CurveTiles, "tile", counted_tile)
    turns: list[float] = []
    beat = QTimer()
    beat.setInterval(0)  # a turn of the GUI thread's event loop
    beat.timeout.connect(lambda: turns.append(time.monotonic()))
    beat.start()
    try:
        with qtbot.waitSignal(panel.view.map_loaded, timeout=60_000):
            panel.open_file(big_map)
    finally:
        beat.stop()
    assert len(panel.view.site.points) == 50_000
    [(thread, start, end)] = spans
    assert thread != gui  # built in the worker
    during = [t for t in turns if start <= t <= end]
    assert len(during) >= 10, (len(during), end - start)  # the event loop ran while the layers were built
    panel.view.grab()  # the first frame of the whole map
    assert panel.view.curves.last_level in layers.CurveLayer.PREBUILT
    assert tessellated_on_gui == []


def test_cancel_stops_the_load_and_keeps_the_map_shown(panel, qtbot, big_map) -> None:  # noqa: ANN001
    _loaded(panel, qtbot, WAREHOUSE)
    before = panel.view.site
    progress: list[int] = []
    panel.loader.progress.connect(progress.append)
    with qtbot.waitSignal(panel.load_finished, timeout=30_000) as done:
        panel.open_file(big_map)
        qtbot.waitUntil(lambda: any(p > 10 for p in progress), timeout=30_000)
        qtbot.mouseClick(panel.cancel_button, Qt.MouseButton.LeftButton)
    assert done.args == [False]
    assert panel.loader.wait(5000)  # the worker stopped within a few thousand elements
    qtbot.wait(100)  # anything the worker might still deliver
    assert panel.view.site is before
    assert "cancelled" in panel.info.text() and "synthetic-50k.xmap" in panel.info.text()
    assert not panel.load_progress.isVisible() and not panel.cancel_button.isVisible()
    assert max(progress) < 100


def test_an_error_names_the_file_and_line_and_keeps_the_map(panel, qtbot, tmp_path) -> None:  # noqa: ANN001
    _loaded(panel, qtbot, WAREHOUSE)
    before = panel.view.site
    bad = tmp_path / "bad-number.xmap"
    bad.write_text('<MAP>\n<advanced_point id="1" class_name="LandMark">\n<pos x="1" y="1"/>\n'
                   '</advanced_point>\n<advanced_point id="two">\n<pos x="1" y="2"/>\n'
                   '</advanced_point>\n</MAP>\n', encoding="utf-8")
    with qtbot.waitSignal(panel.view.load_failed, timeout=10_000) as failed:
        panel.open_file(bad)
    reason = failed.args[0]
    assert "bad-number.xmap:5:" in reason and "two" in reason, reason  # file, line, value
    assert panel.view.site is before
    assert reason in panel.info.text()


def test_a_new_load_supersedes_the_running_one(panel, qtbot, big_map) -> None:  # noqa: ANN001
    panel.open_file(big_map)
    with qtbot.waitSignal(panel.load_finished, timeout=30_000) as done:
        panel.open_file(WAREHOUSE)
    assert done.args == [True]
    assert panel.loader.wait(10_000)
    qtbot.wait(100)
    assert panel.view.site.path == str(WAREHOUSE)  # the big map's result never replaced it


def test_a_dropped_file_loads_through_the_worker(panel, qtbot) -> None:  # noqa: ANN001
    md = QMimeData()
    md.setUrls([QUrl.fromLocalFile(str(WAREHOUSE))])
    started: list[str] = []
    panel.loader.started.connect(started.append)
    view = panel.view
    pos = QPointF(view.width() / 2, view.height() / 2)
    ev = QDropEvent(pos, Qt.DropAction.CopyAction, md, Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier)
    with qtbot.waitSignal(panel.load_finished, timeout=10_000):
        view.dropEvent(ev)
    assert started == [str(WAREHOUSE)]
    assert view.site is not None and view.site.path == str(WAREHOUSE)


def test_the_loading_controls_speak_chinese(panel, qtbot, big_map) -> None:  # noqa: ANN001
    from kctool.ui import i18n

    i18n.set_language("zh")
    try:
        assert panel.cancel_button.text() == "取消"
        panel.open_file(big_map)
        assert panel.info.text() == "正在加载 synthetic-50k.xmap…"
        with qtbot.waitSignal(panel.load_finished, timeout=30_000):
            panel.loader.cancel()
        assert panel.info.text() == "已取消加载 synthetic-50k.xmap；当前显示的地图未改变"
    finally:
        i18n.set_language("en")


def test_closing_the_panel_mid_load_leaves_no_thread_behind(qtbot, qsettings, big_map) -> None:  # noqa: ANN001
    from PySide6.QtCore import QCoreApplication, QEvent

    from kctool.ui.map import loader as loader_module
    from kctool.ui.map.dock import MapPanel

    panel = MapPanel(qsettings=qsettings)
    panel.open_file(big_map)
    qtbot.wait(50)
    panel.deleteLater()  # the dock goes while the worker parses
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    qtbot.waitUntil(lambda: not loader_module._RUNNING, timeout=30_000)  # it stopped at the next tick
