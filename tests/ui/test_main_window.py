"""Main window: presets across a restart, language switch, layout memory, every command's form."""

from __future__ import annotations

import json

import pytest

from kctool import protocol as p
from kctool.presets import PresetStore
from kctool.ui import i18n
from kctool.ui.settings import Settings

BODY = {"total_segments": 2, "angle_limit_enabled": 1, "angle_limit": 20,
        "segments": [{"end_tag_id": 5, "speed": 70, "heading": 900}, {"end_tag_id": 6, "dx": -300}]}


def test_preset_survives_a_restart_with_identical_bytes(qtbot, make_window, ini_path, tmp_path):
    first = make_window()
    first.select_command(0xF5, BODY)
    before = first.workbench.request_bytes()
    preset = first.presets.save_current("dock 3", "Site A", "three-way test")
    first.close()

    second = make_window(Settings(path=ini_path), PresetStore(tmp_path / "presets"))
    loaded = second.store.get("Site A", "dock 3")
    assert loaded.note == "three-way test" and loaded.command_key == "long_qr_task"
    second.select_command(0x17)
    assert second.load_preset(loaded) == []
    assert second.current_command().code == 0xF5
    assert second.workbench.request_bytes() == before
    assert not second.workbench.notice.isVisible()
    assert preset.path.read_text(encoding="utf-8") == loaded.path.read_text(encoding="utf-8")


def test_preset_with_a_dropped_field_reports_it(qtbot, window, store):
    path = store.path_for("", "old")
    path.parent.mkdir(parents=True, exist_ok=True)
    data = {"format": "kctool-preset", "format_version": 1, "name": "old",
            "command": {"key": "navigate", "code": 0x16, "hex": "0x16"},
            "body": {"point_id": "P7", "turbo": 1, "mode": 9}}
    path.write_text(json.dumps(data), encoding="utf-8")
    window.presets.refresh()
    dropped = window.load_preset(store.get("", "old"))
    assert sorted(d.path for d in dropped) == ["mode", "turbo"]
    assert window.current_body()["point_id"] == "P7"
    assert window.workbench.notice.isVisible()
    assert "turbo" in window.workbench.notice.label.text()
    # the stored mode 9 no longer fits: it stays in its field, marked, and blocks Send (no default sent)
    assert window.workbench.request_bytes() is None and [pa for pa, _ in window.workbench.problems()] == ["mode"]
    mode = window.workbench.form.editor("mode")
    mode.setCurrentIndex(mode.findData(0))
    assert window.workbench.request_bytes() == p.encode_request(0x16, {"point_id": "P7"})


def test_language_switch_relabels_form_and_tree(qtbot, window, settings):
    window.select_command(0xF5, BODY)
    form = window.workbench.form
    assert form.root.labels["total_segments"].text() == "total segment count"
    before = window.workbench.request_bytes()
    window.language_actions["zh"].trigger()
    assert i18n.lang() == "zh" and settings.get("ui/language") == "zh"
    assert window.workbench.form.root.labels["total_segments"].text() == "总任务段数量"
    model = window.command_tree.model
    assert model.item(0).text() == "变量操作服务"
    assert window.workbench.send_button.text() == "发送"
    assert window.stop_button.text() == "停车"
    assert window.workbench.request_bytes() == before  # values survive the rebuild
    window.language_actions["en"].trigger()
    assert window.workbench.form.root.labels["total_segments"].text() == "total segment count"
    assert model.item(0).text() == "variables"


def test_layout_is_saved_and_restored(qtbot, make_window, ini_path, store):
    first = make_window()
    first.docks["presets"].hide()
    first.select_command(0xE0)
    first.workbench.interval_spin.setValue(750)
    first.close()
    s = Settings(path=ini_path)
    assert s.get("workspace/commands/state_v1") is not None and s.get("workbench/last_command") == "magnetic_task"
    second = make_window(s, store)
    assert second.docks["presets"].isHidden()
    assert second.current_command().code == 0xE0
    assert second.workbench.interval_spin.value() == 750
    second.reset_layout_action.trigger()
    assert not second.docks["presets"].isHidden()


def test_settings_are_declared_once(settings):
    with pytest.raises(KeyError):
        settings.set("window/undeclared", 1)
    assert settings.get("send/repeat_interval_ms") == 1000
    assert settings.qsettings.value("meta/schema_version") in (1, "1")


def test_lead_slots(qtbot, window):
    from PySide6.QtWidgets import QLabel

    window.set_connection_widget(QLabel("connection bar"))
    log = QLabel("log")
    dock = window.set_dock_widget("traffic_log", log)
    window.workspaces.switch("traffic")  # the log's workspace shows it
    assert dock.widget() is log and not dock.isHidden()
    extra = window.add_dock("extra", "Extra", QLabel("x"))
    assert extra.objectName() == "dock_extra"


@pytest.mark.parametrize("command", list(p.REGISTRY), ids=lambda c: c.hex)
def test_every_command_default_form_encodes(qtbot, window, command):
    window.select_command(command, required_targets(command))
    wb = window.workbench
    assert wb.can_send(), wb.send_block_reason()
    assert wb.request_bytes() == p.encode_request(command, window.current_body())
    assert wb.hex_panel.data() == wb.request_bytes()


def required_targets(command) -> dict:
    """The defaults lack the target fields the registry declares required (0x16's point id, a
    variable's name): give each a value, as the engineer must."""
    from kctool.protocol.defaults import default_body
    from kctool.protocol.schema import schema_of
    from kctool.ui.forms.required import missing_required

    if command.request is None:
        return {}
    body = default_body(command.request)
    missing = missing_required(schema_of(command.request), body)
    assert all("." not in m and "[" not in m for m in missing), missing
    return {name: "1" for name in missing}
