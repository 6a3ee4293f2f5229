"""The preset store: readable files, atomic writes, and presets that outlive protocol changes."""

from __future__ import annotations

import json
import os

import pytest

from kctool import protocol as p
from kctool.errors import InputFileError
from kctool.presets import Preset, PresetStore, resolve
from kctool.presets.store import PresetExists, safe_name

NAV = p.REGISTRY.get(0x16)
VAR = p.REGISTRY.get(0x00)


@pytest.fixture
def store(tmp_path):
    return PresetStore(tmp_path / "presets")


def test_file_is_sorted_indented_with_hex_bytes(store):
    preset = store.create("Site B", "write x", VAR, {"name": "speed", "value": b"\x01\xff"}, "note")
    text = preset.path.read_text(encoding="utf-8")
    data = json.loads(text)
    assert text == json.dumps(data, sort_keys=True, indent=2, ensure_ascii=False) + "\n"
    assert data["body"] == {"name": "speed", "value": "01 ff"}
    assert data["command"] == {"code": 0, "hex": "0x00", "key": "write_variable"}
    assert data["format_version"] == 1 and data["created"] and data["modified"]
    assert preset.path.parent.name == "Site B"
    res = resolve(store.get("Site B", "write x"))
    assert res.dropped == [] and res.body == {"name": "speed", "value": b"\x01\xff"}


def test_crash_mid_save_keeps_the_old_file(store, monkeypatch):
    preset = store.create("", "nav", NAV, {"point_id": "A"})
    old = preset.path.read_text(encoding="utf-8")

    def boom(*_a, **_k):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        store.create("", "nav", NAV, {"point_id": "B"}, overwrite=True)
    monkeypatch.undo()
    assert preset.path.read_text(encoding="utf-8") == old
    assert [f.name for f in preset.path.parent.iterdir()] == ["nav.json"]  # no temp file left


def test_rename_duplicate_move_delete(store):
    a = store.create("", "a", NAV, {"point_id": "1"})
    with pytest.raises(PresetExists):
        store.create("", "a", NAV, {})
    b = store.rename(a, "b")
    assert not a.path.exists() and b.path.exists() and b.created == a.created
    c = store.duplicate(b)
    assert c.name == "b (2)" and c.body == b.body
    store.create_folder("Site")
    d = store.move(c, "Site")
    assert d.folder == "Site" and not c.path.exists()
    assert [(x.folder, x.name) for x in store.list()] == [("", "b"), ("Site", "b (2)")]
    store.delete(d)
    assert [x.name for x in store.list()] == ["b"]


def test_export_import(store, tmp_path):
    a = store.create("", "go", NAV, {"point_id": "9"})
    out = store.export(a, tmp_path / "go.json")
    imported = store.import_file(out, "")
    assert imported.name == "go (2)" and imported.body == a.body


def test_broken_files_are_reported_not_fatal(store):
    store.create("", "ok", NAV, {})
    (store.root / "bad.json").write_text("{nope", encoding="utf-8")
    (store.root / "other.json").write_text('{"x": 1}', encoding="utf-8")
    presets, problems = store.scan()
    assert [x.name for x in presets] == ["ok"]
    assert len(problems) == 2 and all(isinstance(e, InputFileError) for e in problems)
    assert "bad.json:1" in str(problems[0])


def make(key, code, body):
    return Preset("x", "", key, code, body)


def test_resolve_drops_what_no_longer_fits():
    res = resolve(make("long_qr_task", 0xF5, {
        "total_segments": 2, "colour": "red", "segment_count": 9,
        "segments": [{"speed": 70000, "heading": 100}, {"heading": 4000, "end_tag_id": 3}]}))
    reasons = {d.path: d.reason for d in res.dropped}
    assert set(reasons) == {"colour", "segment_count", "segments[0].speed", "segments[1].heading"}
    assert "0..65535" in reasons["segments[0].speed"] and "0..3599" in reasons["segments[1].heading"]
    assert res.body["segments"] == [{"heading": 100}, {"end_tag_id": 3}]
    p.encode_request(0xF5, res.body)  # what is left encodes


def test_resolve_unknown_command_and_renamed_key():
    gone = resolve(make("teleport", 0x99, {}))
    assert gone.command is None and gone.dropped[0].path == "command"
    by_code = resolve(make("old_name", 0x16, {"point_id": "7"}))
    assert by_code.command.code == 0x16 and by_code.body == {"point_id": "7"}
    assert by_code.dropped[0].path == "command"


def test_resolve_variants_and_nested_tables():
    body = {"navigation_mode": 0, "points": [{"point_id": 4, "actions": [
        {"action_type": 0x12, "params": {"height": 1.25, "lift": 3}}]}]}
    res = resolve(make("order", 0xAE, body))
    assert [d.path for d in res.dropped] == ["points[0].actions[0].params.lift"]
    assert res.body["points"][0]["actions"][0]["params"] == {"height": 1.25}


def test_safe_names():
    assert safe_name('a/b:c*?"<>|') == "a_b_c______"
    assert safe_name("CON") == "_CON"
    assert safe_name("现场 A") == "现场 A"
