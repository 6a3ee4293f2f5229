"""Tasks as presets (issue 7): saved from the task editors, opened from the Presets dock in a
NEW main window on the same store; old command presets still load; orders as files."""

from __future__ import annotations

import json

import pytest

from kctool.presets import resolve
from kctool.protocol import REGISTRY
from kctool.tasks import Task, TaskKind, split_task
from kctool.ui.presets.tasks import editor_for

from apphelpers import app_window_factory, docks_of


@pytest.fixture
def make_app(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make
    cleanup()


def a_qr_task() -> Task:
    return Task.new(TaskKind.QR, [dict(end_tag_id=1002, dx=1200, speed=80),
                                  dict(end_tag_id=1102, dy=1200, heading=900, speed=60)], angle_limit=15)


def test_qr_task_preset_survives_a_new_window(qtbot, make_app, store):
    window, controller = make_app()
    qr = docks_of(controller).tasks.qr
    qr.set_task(a_qr_task())
    before = split_task(None, qr.task)
    assert qr.preset_button.isVisibleTo(qr)
    saved = window.presets.save_task("qr 1", qr.task_dict(), "Site A", "two segments")
    data = json.loads(saved.path.read_text(encoding="utf-8"))
    assert data["task"]["kind"] == "0xF1" and data["command"]["code"] == 0xF1
    assert data["format_version"] == 2

    window2, controller2 = make_app()
    qr2 = docks_of(controller2).tasks.qr
    assert qr2.task.kind != TaskKind.QR or len(qr2.task.segments) == 0
    preset = store.get("Site A", "qr 1")
    window2.presets.select(preset)
    window2.presets.on_load_button_clicked()
    assert qr2.kind == TaskKind.QR and qr2.kind_combo.currentData() == 0xF1
    assert split_task(None, qr2.task) == before
    tabs = docks_of(controller2).tasks.tabs
    assert tabs.widget(tabs.currentIndex()).widget() is qr2


def test_order_preset_and_magnetic_preset_find_their_editor(qtbot, make_app, store):
    window, controller = make_app()
    orders, mag = docks_of(controller).orders, docks_of(controller).tasks.magnetic
    orders.set_targets([1])
    doc = orders.order_dict()
    window.presets.save_task("one point", doc)
    mag.set_task(Task.new(0xE0, [dict(segment_id=1, length=100)], [dict(segment_id=1, tag_id=5)]))
    window.presets.save_task("mag", mag.task_dict())
    editors = [docks_of(controller).tasks.qr, mag, orders]
    assert editor_for(doc, editors) is orders and editor_for(mag.task_dict(), editors) is mag
    orders.on_clear_clicked()
    window.presets.activate(store.get("", "one point"))
    assert orders.targets == [1] and orders.draft is not None
    tabs = docks_of(controller).tasks.tabs
    assert tabs.widget(tabs.currentIndex()).widget() is orders
    # the form's preset loader is not asked about task presets
    assert resolve(store.get("", "mag")).command is None


def test_old_command_preset_still_loads(qtbot, make_app, store):
    nav = REGISTRY.get(0x16)
    path = store.path_for("", "old nav")
    path.parent.mkdir(parents=True, exist_ok=True)
    old = {"body": {}, "command": {"code": nav.code, "hex": nav.hex, "key": nav.key}, "created": "",
           "format": "kctool-preset", "format_version": 1, "modified": "", "name": "old nav", "note": ""}
    path.write_text(json.dumps(old, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    window, _controller = make_app()
    preset = store.get("", "old nav")
    assert preset.task is None
    got = []
    window.presets.task_preset_activated.connect(got.append)
    window.presets.activate(preset)
    assert got == [] and window.current_command() is nav
    # written back unchanged in shape: still version 1, no "task" key
    again = store.save(preset, overwrite=True)
    data = json.loads(again.path.read_text(encoding="utf-8"))
    assert data["format_version"] == 1 and "task" not in data


def test_order_editor_save_and_load_restores_the_draft(qtbot, make_app, tmp_path):
    _window, controller = make_app()
    orders = docks_of(controller).orders
    site = orders.site_provider()
    ids = [p.id for p in site.points[:1]]
    orders.set_targets(ids)
    orders.select_row("point", 0)
    orders.set_action_type(0x12)
    orders.on_add_action_clicked()
    before = orders.draft_key().body()
    path = tmp_path / "order.json"
    assert orders.save_to(path)
    orders.on_clear_clicked()
    assert orders.draft is None
    assert orders.load_from(path)
    assert orders.draft_key().body() == before
    assert orders.order_id_edit.text() == str(before["order_id"]) and orders.task_key_edit.text() == "1"
    # a broken file: nothing changes, the line is shown
    bad = tmp_path / "bad.json"
    bad.write_text(path.read_text(encoding="utf-8").replace('"points"', "points"), encoding="utf-8")
    assert not orders.load_from(bad)
    assert "bad.json:" in orders.result_label.text()
    assert orders.draft_key().body() == before
