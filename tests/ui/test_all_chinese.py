"""Every visible string in the chosen language (issue 13 §7): after switching to Chinese, a walk
over every widget of every workspace fails on visible English text — words that have an English
source in the catalogue, or any run of English words that no catalogue translated."""

from __future__ import annotations

import re

import pytest
from apphelpers import docks_of
from PySide6.QtWidgets import (
    QAbstractButton, QComboBox, QDockWidget, QGroupBox, QHeaderView, QLabel, QLineEdit, QTabBar, QTabWidget,
)

from kctool.protocol import REGISTRY
from kctool.ui import i18n
from kctool.ui.workspaces import WORKSPACES

#: two or more English words in a row (an untranslated phrase); single words may be units, keys, ids
ENGLISH = re.compile(r"\b[A-Za-z][a-z]{2,}(?:[ \-][a-z]{2,})+\b")
#: visible text that is legitimately English: protocol keys and file names, the product, units
ALLOWED = re.compile(r"kctool|demo-warehouse|demo-qr|\.xmap|run_status|[a-z]+_[a-z_]+|UDP|MRC")


def _texts(window):
    for w in window.findChildren(object):
        if not hasattr(w, "isVisible") or not w.isVisible():
            continue
        if isinstance(w, QDockWidget):
            yield w, w.windowTitle()
        elif isinstance(w, QLabel):
            yield w, re.sub(r"<[^>]+>", " ", w.text())
        elif isinstance(w, QAbstractButton):
            yield w, w.text()
        elif isinstance(w, QGroupBox):
            yield w, w.title()
        elif isinstance(w, QLineEdit) and not w.text():
            yield w, w.placeholderText()
        elif isinstance(w, QComboBox):
            yield w, w.currentText()
        elif isinstance(w, QTabBar):
            for i in range(w.count()):
                yield w, w.tabText(i)
        elif isinstance(w, QTabWidget):
            for i in range(w.count()):
                yield w, w.tabText(i)
        elif isinstance(w, QHeaderView) and w.model() is not None:
            for i in range(w.count()):
                yield w, str(w.model().headerData(i, w.orientation()) or "")
    for menu in window.menuBar().actions():
        yield window.menuBar(), menu.text()
    yield window.statusBar(), window.statusBar().currentMessage()


def english_left(window) -> list[str]:
    bad = []
    for w, text in _texts(window):
        for m in ENGLISH.finditer(text or ""):
            if not ALLOWED.search(m.group(0)):
                bad.append(f"{type(w).__name__} {w.objectName() or ''}: {m.group(0)!r} in {text[:80]!r}")
    return bad


@pytest.fixture
def app(laptop_app):
    return laptop_app


def test_no_english_left_after_switching_to_chinese(qtbot, app):
    window, controller = app
    window.select_command(0x16)
    controller.send(0x17)
    qr = docks_of(controller).tasks.qr  # an upload's status line, written in English first
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(2)])
    with qtbot.waitSignal(qr.upload_finished, timeout=10000):
        assert qr.send()
    assert "acknowledged" in qr.status_label.text()
    qtbot.wait(300)  # live status, the vehicle label, the first replies: written in English first
    assert len(english_left(window)) > 20  # the walk sees the English it must not see later
    window.set_language("zh")
    qtbot.wait(600)  # the map's next status updates re-label the vehicle
    bad = []
    for name in WORKSPACES:
        window.workspaces.switch(name)
        qtbot.wait(50)
        bad += [f"[{name}] {b}" for b in english_left(window)]
    assert not bad, "\n".join(sorted(set(bad)))


def test_the_vehicle_label_follows_the_language(qtbot, app):
    window, controller = app
    window.workspaces.switch("drive")
    view = docks_of(controller).map.view
    qtbot.waitUntil(lambda: view.vehicle_ids() != [], timeout=5000)
    vid = view.vehicle_ids()[0]
    qtbot.waitUntil(lambda: view.vehicle_item(vid).text.startswith("Built-in simulator"), timeout=3000)
    i18n.set_language("zh")
    qtbot.waitUntil(lambda: view.vehicle_item(vid).text.startswith("内置仿真器"), timeout=3000)


def test_text_written_before_the_switch_follows_it(qtbot, app, store, tmp_path):
    """Live text kept as records: the status bar, the task log, the task status line and the
    connection light's text, all written in English, read Chinese after the switch."""
    window, controller = app
    window.workspaces.switch("tasks")
    qr = docks_of(controller).tasks.qr
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(2)])
    with qtbot.waitSignal(qr.upload_finished, timeout=10000):
        assert qr.send()
    assert qr.save_to(tmp_path / "task.json")
    with qtbot.waitSignal(controller.bridge.reply_received, timeout=5000):
        controller.send(0x17)
    qtbot.waitUntil(lambda: "answered" in controller.bar.status()[1], timeout=3000)
    preset = store.create("", "p1", REGISTRY.get(0x17), {})
    window.load_preset(preset)
    log_en, status_en = qr.log.toPlainText(), qr.status_label.text()
    assert "acknowledged" in log_en and "saved" in log_en and "acknowledged" in status_en
    assert "Loaded preset" in window.statusBar().currentMessage()
    light_en = controller.bar.status_light.toolTip()
    assert "answered" in light_en

    window.set_language("zh")
    # the task log: the same lines, none left in English
    log_zh = qr.log.toPlainText()
    assert len(log_zh.splitlines()) == len(log_en.splitlines())
    assert not ENGLISH.findall(log_zh.replace(str(tmp_path), "")), log_zh
    assert "已确认" in log_zh and "已保存" in log_zh and str(tmp_path) in log_zh
    assert "已确认" in qr.status_label.text() and "acknowledged" not in qr.status_label.text()
    # the status bar line is still there, re-rendered
    assert window.statusBar().currentMessage() == "已加载预设“p1”"
    # the connection light's tooltip keeps its time and numbers, in Chinese
    light_zh = controller.bar.status_light.toolTip()
    assert "answered" not in light_zh and "应答" in light_zh
    assert light_en.split(": ")[-1].split()[-1] in light_zh  # the same time stamp
    window.set_language("en")  # and back
    assert qr.log.toPlainText() == log_en and controller.bar.status_light.toolTip() == light_en


def test_the_simulators_status_line_follows_the_language(qtbot, app):
    window, controller = app
    controller.simulator.start()  # Simulator ▸ Start simulator: its line in the status bar
    line = window.statusBar().currentMessage()
    assert line.startswith("Simulator running on 127.0.0.1:")
    window.set_language("zh")
    zh = window.statusBar().currentMessage()
    assert zh.startswith("仿真器运行于") and line.split(" ")[3] in zh  # the same addresses
    window.set_language("en")
    assert window.statusBar().currentMessage() == line


def test_a_task_problem_in_the_log_follows_the_language(qtbot, app):
    window, controller = app
    window.workspaces.switch("tasks")
    qr = docks_of(controller).tasks.qr
    assert not qr.build_from_map([1])  # one point is not a path: refused, with the reason
    assert "pick a path" in qr.log.toPlainText() and qr.message_box.text().startswith("pick a path")
    qr.message_box.close()
    window.set_language("zh")
    log = qr.log.toPlainText()
    assert "请先在地图上选取" in log and "pick a path" not in log, log
