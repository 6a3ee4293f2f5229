"""The plot dock on its own: series by registry path, layouts, enum lanes, cursor, pause, window,
clear, XY, exports, setup memory, presets, buffer bound and UDP JSON publishing."""

from __future__ import annotations

import json
import socket

import numpy as np
import pytest

from kctool import protocol as p
from kctool.live.export import read_csv
from kctool.ui import i18n
from kctool.ui.live_text import render
from kctool.ui.plots.dock import PlotDock
from kctool.ui.plots.live import LiveValues


def run_status(i):
    return p.decode(p.encode_reply(0x17, {"x": i * 0.1, "y": i * 0.05, "angle": 0.3, "battery": 0.9 - i * 0.001,
                                          "task_status": 2 if i < 30 else 4}))


@pytest.fixture
def live():
    return LiveValues(1000)


@pytest.fixture
def dock(qtbot, live, settings):
    d = PlotDock(live, settings)
    qtbot.addWidget(d)
    d.resize(900, 500)
    d.show()
    qtbot.waitExposed(d)
    return d


def feed(live, n=40, t0=None):
    t0 = live.now() - n * 0.05 if t0 is None else t0
    for i in range(n):
        live.feed(run_status(i), t0 + i * 0.05)


def test_series_layouts_and_enum_lanes(qtbot, dock, live):
    assert dock.stack.currentWidget() is dock.hint
    assert dock.plot_field(0x17, "battery") and dock.plot_field(0x17, "task_status")
    assert not dock.plot_field(0x17, "map_name")  # text: refused with a message
    feed(live)
    dock.redraw()
    assert dock.stack.currentWidget() is dock.canvas and len(dock.canvas.plots) == 2  # stacked
    lane = dock.canvas.tracks[1]
    assert lane.enum and set(lane.curve.getData()[1].tolist()) == {2.0, 4.0}
    dock.layout_combo.setCurrentIndex(dock.layout_combo.findData("axes"))
    assert len(dock.canvas.plots) == 1 and len(dock.canvas.tracks) == 2  # one plot, own axes
    assert dock.canvas.tracks[1].axis is not dock.canvas.tracks[0].axis
    dock.canvas.show_cursor(-0.5)
    text = dock.readout_label.text()
    assert "battery level:" in text and "task status: 4 (completed)" in text
    dock.remove_series("0x17:task_status")
    assert [s.key for s in dock.series()] == ["0x17:battery"]


def test_pause_keeps_recording_and_window_and_clear(qtbot, dock, live):
    dock.plot_field(0x17, "x")
    feed(live, 20)
    dock.redraw()
    dock.set_paused(True)
    n = len(live.store.series["0x17:x"].ring)
    feed(live, 10)
    assert len(live.store.series["0x17:x"].ring) == n + 10
    dock.on_timer_timeout()
    assert dock.pause_button.text() == "Resume"
    dock.set_paused(False)
    dock.set_window(10)
    dock.redraw()
    t0, t1 = dock.visible_range()
    assert t1 - t0 == pytest.approx(10.0, abs=0.01)
    dock.clear()
    assert len(live.store.series["0x17:x"].ring) == 0 and dock.series()


def test_xy_mode_draws_the_trajectory_with_arrows(qtbot, dock, live):
    dock.set_xy(True)
    assert dock.stack.currentWidget() is dock.xy
    feed(live, 40)
    assert dock.xy.redraw() == 40
    ax, ay = dock.xy.arrows.getData()
    assert ax is not None and len(ax) % 6 == 0 and len(ax) >= 6
    assert np.allclose(dock.xy.head.getData()[0], [3.9])
    dock.set_xy_samples(10)
    assert dock.xy.redraw() == 10 and dock.settings.get("plots/setup").count('"xy_samples": 10') == 1


def test_exports_csv_and_png(qtbot, dock, live, tmp_path):
    dock.plot_field(0x17, "battery")
    dock.plot_field(0x17, "x")
    feed(live, 30)
    dock.redraw()
    n = dock.export_csv(tmp_path / "w.csv")
    rows = read_csv(tmp_path / "w.csv")
    assert n == 30 == len(rows) - 1 and len(rows[0]) == 4
    dock.export_png(tmp_path / "p.png")
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_setup_comes_back_and_presets(qtbot, live, settings):
    d = PlotDock(live, settings)
    qtbot.addWidget(d)
    d.plot_field(0x17, "battery")
    d.plot_field(0xAF, "running.speed")
    d.set_window(120)
    d.layout_combo.setCurrentIndex(d.layout_combo.findData("axes"))
    d.save_preset("drive")
    d.remove_series("0x17:battery")
    again = PlotDock(LiveValues(1000), settings)  # as after a restart
    qtbot.addWidget(again)
    assert again.setup.series == [(0xAF, "running.speed")] and again.setup.window_s == 120
    assert again.setup.layout == "axes" and again.layout_combo.currentData() == "axes"
    assert again.presets.names() == ["drive"]
    assert again.load_preset("drive") and again.setup.series == [(0x17, "battery"), (0xAF, "running.speed")]
    settings.set("plots/setup", json.dumps({"series": [{"command": "0x17", "path": "nope"}], "window_s": 60}))
    messages = []
    third = PlotDock(LiveValues(1000), None)
    third.message.connect(lambda m: messages.append(render(m)))
    qtbot.addWidget(third)
    third.settings = settings
    third._restore()
    assert third.setup.series == [] and "not a number" in messages[0]


def test_buffer_bound(qtbot, dock, live):
    dock.plot_field(0x17, "x")
    dock.set_buffer_samples(200)
    feed(live, 500)
    assert len(live.store.series["0x17:x"].ring) == 200 and live.store.capacity == 200
    assert dock.settings.get("plots/buffer_samples") == 200


def test_publishes_udp_json_to_loopback(qtbot, dock, live):
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(2.0)
    try:
        dock.plot_field(0x17, "battery")
        dock.publisher.set_port(rx.getsockname()[1])
        live.feed(run_status(1))
        msg = json.loads(rx.recv(2048))
        assert msg["0x17"] == {"battery": pytest.approx(0.899)} and msg["timestamp"] > 1e9
    finally:
        rx.close()


def test_chinese_labels(qtbot, dock, live):
    dock.plot_field(0x17, "task_status")
    i18n.set_language("zh")
    assert dock.pause_button.text() == "暂停"
    assert dock.series_list.item(0).text() == "0x17 当前任务状态"
    ticks = [t for _c, t in dock.canvas.tracks[0].axis._tickLevels[0]]
    assert "完成" in ticks
