"""The workbench starts with a hostile preset set in its folder (issue 14 §4, GUI side): every
bad file is listed in the Presets dock with its reason and skipped; the good ones load."""

from __future__ import annotations

import json

from PySide6.QtCore import Qt

from kctool.presets import PresetStore
from kctool.ui.main_window import MainWindow
from kctool.ui.presets.dock import BAD_ROLE, PRESET_ROLE

GOOD = {"format": "kctool-preset", "format_version": 1, "name": "good",
        "command": {"key": "run_status", "code": 0x17, "hex": "0x17"}, "body": {}}


def hostile_set(root):
    root.mkdir(parents=True, exist_ok=True)
    (root / "good.json").write_text(json.dumps(GOOD), encoding="utf-8")
    variants = {
        "key-as-command.json": dict(GOOD, command="navigate"),
        "list-as-command.json": dict(GOOD, command=[1, 2]),
        "deep.json": None,
        "garbage.json": b"\x00\xff{{{ not json",
        "empty.json": b"",
        "bom.json": b"\xef\xbb\xbf" + json.dumps(dict(GOOD, name="bom")).encode(),
        "latin1.json": json.dumps(dict(GOOD, name="caf\u00e9")).encode("latin-1"),
        "huge-number.json": dict(GOOD, command={"key": "run_status", "code": 10 ** 400}),
        "wrong-types.json": dict(GOOD, body=[1, 2, 3], name=7),
    }
    for name, data in variants.items():
        path = root / name
        if data is None:
            path.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
        elif isinstance(data, bytes):
            path.write_bytes(data)
        else:
            path.write_text(json.dumps(data), encoding="utf-8")
    return len(variants)


def test_the_workbench_starts_and_lists_every_bad_file_with_its_reason(qtbot, settings, tmp_path):
    root = tmp_path / "presets"
    hostile_set(root)
    window = MainWindow(settings, PresetStore(root))  # must not raise
    qtbot.addWidget(window)
    window.show()
    model = window.presets.model
    top = [model.item(r) for r in range(model.rowCount())]
    bad_group = next(it for it in top if it.data(BAD_ROLE) == "unreadable")
    reasons = [bad_group.child(r).data(BAD_ROLE) for r in range(bad_group.rowCount())]
    assert reasons and all(reasons)
    for name in ("key-as-command.json", "list-as-command.json", "deep.json", "garbage.json", "empty.json"):
        assert any(name in r for r in reasons), (name, reasons)
    good = [it for it in top if isinstance(it.data(PRESET_ROLE), object) and it.data(PRESET_ROLE) is not None]
    assert any(it.data(PRESET_ROLE).name == "good" for it in good)
    assert window.presets.info.isVisible() and "could not be read" in window.presets.info.text()
    window.load_preset(next(it.data(PRESET_ROLE) for it in good if it.data(PRESET_ROLE).name == "good"))
    assert window.current_command().code == 0x17
    assert bad_group.flags() & Qt.ItemFlag.ItemIsSelectable == Qt.ItemFlag.NoItemFlags
