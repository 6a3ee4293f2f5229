"""The settings file and the recent-maps list read at start: hostile values never stop the
start, each bad one is named with its reason and its default used (or the entry dropped), the
rest load; the real workbench starts with all of them present and shows them. And crash
leftovers are removed at the next start from every folder kctool saves into (issue 14 §4)."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest
from PySide6.QtCore import QByteArray, QSettings

from kctool import fileio
from kctool.ui.map.recent import KEY as RECENT_KEY
from kctool.ui.map.recent import RecentMaps
from kctool.ui.settings import SETTINGS, Settings
from kctool.ui.startup_files import check_at_start, remember_save_folders, start_files

from test_hostile_files import HOSTILE

#: Qt itself warns about a stored @Variant it cannot load (the hostile input); that is expected
pytestmark = pytest.mark.qt_log_ignore(r"QVariant::load", r"invalid type, type id")

#: values as an engineer's editor or a damaged disk leaves them in the INI file
HOSTILE_VALUES: dict[str, str] = {
    "garbage": "\x01\x02ÿþ\x7f",
    "huge number": "9" * 5000,
    "exponent overflow": "1e999",
    "nan": "nan",
    "infinity": "-inf",
    "negative": "-1",
    "wrong type: list": "a, b, c",
    "wrong type: bytes": "@ByteArray(\\x1\\x2)",
    "broken variant": "@Variant(\\0\\0\\0\\x7f\\0garbage)",
    "deep nesting": "[" * 5000 + "]" * 5000,
    "BOM": "\ufeff1000",
    "empty": "",
    "json garbage": '{"profiles": [1, {"name": ',
}


def _ini(path: Path, values: dict[str, str]) -> None:
    """Write `values` (key → raw text) as QSettings' INI would hold them, grouped by section."""
    groups: dict[str, list[str]] = {}
    for key, text in values.items():
        group, _, name = key.rpartition("/")
        groups.setdefault(group.replace("/", "%2F") or "General", []).append(f"{name}={text}")
    path.write_text("".join(f"[{g}]\n" + "\n".join(lines) + "\n" for g, lines in groups.items()),
                    encoding="utf-8")


def _check_types(settings: Settings) -> None:
    for key, s in SETTINGS.items():
        value = settings.get(key)
        if value is None:
            assert s.default is None, key
        elif s.type is float:
            assert isinstance(value, float) and value == value and abs(value) != float("inf"), key
        else:
            assert isinstance(value, s.type), (key, value)
        if s.limits is not None:
            assert s.limits[0] <= value <= s.limits[1], (key, value)


@pytest.mark.parametrize("name", sorted(HOSTILE_VALUES))
def test_a_hostile_value_in_every_setting_is_named_and_the_default_used(qapp, tmp_path, name):
    ini = tmp_path / "kctool.ini"
    text = HOSTILE_VALUES[name]
    _ini(ini, {key: text for key in SETTINGS})
    settings = Settings(path=ini)
    problems = settings.check()  # never raises
    _check_types(settings)
    for line in problems:
        key = line.split(":", 1)[0]
        assert key in SETTINGS and "the default" in line, line
    if name in ("huge number", "exponent overflow", "nan", "infinity", "negative", "garbage"):
        assert any(p.startswith("send/repeat_interval_ms:") for p in problems), problems


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_a_hostile_settings_file_never_stops_reading(qapp, tmp_path, name):
    ini = tmp_path / "kctool.ini"
    ini.write_bytes(HOSTILE[name] + b"\n[send]\nrepeat_interval_ms=" + HOSTILE[name][:200])
    settings = Settings(path=ini)
    settings.check()
    _check_types(settings)
    RecentMaps(settings.qsettings).entries()  # the same file holds the recent maps


def test_limits_and_types(qapp, tmp_path):
    settings = Settings(path=tmp_path / "kctool.ini")
    settings.qsettings.setValue("send/repeat_interval_ms", "250")
    settings.qsettings.setValue("simulator/time_scale", "1e9")
    settings.qsettings.setValue("simulator/ready", "perhaps")
    settings.qsettings.setValue("window/geometry", "not bytes")
    assert settings.get("send/repeat_interval_ms") == 250
    assert settings.get("simulator/time_scale") == 1.0
    assert settings.get("simulator/ready") is True
    assert settings.get("window/geometry") is None
    problems = "\n".join(settings.check())
    assert "simulator/time_scale: '1e9' is outside 0.1..100; the default (1.0) is used" in problems
    assert "simulator/ready: 'perhaps' is neither true nor false" in problems
    assert "window/geometry: is not saved window data" in problems
    assert "repeat_interval_ms" not in problems
    settings.set("simulator/time_scale", 2.0)
    assert settings.get("simulator/time_scale") == 2.0 and "simulator/time_scale" not in settings.problems
    settings.set("window/geometry", QByteArray(b"\x01\x02"))
    assert settings.get("window/geometry") == QByteArray(b"\x01\x02")


def test_recent_maps_drop_garbage_with_its_reason_and_keep_the_rest(qapp, tmp_path):
    good = tmp_path / "good.xmap"
    good.write_text("<MAP/>", encoding="utf-8")
    gone = str(tmp_path / "gone.xmap")
    qs = QSettings(str(tmp_path / "kctool.ini"), QSettings.Format.IniFormat)
    qs.setValue(RECENT_KEY, [str(good), "", "a\x00b", "x" * 5000, gone, 42, str(good)])
    recent = RecentMaps(qs)
    paths, problems = recent.entries()
    assert paths == [str(good), gone]  # the missing one stays listed, marked
    assert not recent.missing(str(good)) and recent.missing(gone)
    assert len(problems) == 4 and all("; dropped" in p for p in problems)
    assert any("is empty" in p for p in problems) and any("NUL" in p for p in problems)
    assert any("longer than" in p for p in problems) and any("42 is not a file path" in p for p in problems)
    for value in ("", "@Variant(\\0garbage)", "[" * 3000):
        _ini(tmp_path / "other.ini", {RECENT_KEY: value})
        RecentMaps(QSettings(str(tmp_path / "other.ini"), QSettings.Format.IniFormat)).entries()


def test_the_recent_menu_lists_bad_entries_with_their_reason(qapp, qtbot, tmp_path):
    from kctool.ui.map.dock import MapPanel

    good = tmp_path / "good.xmap"
    good.write_text("<MAP/>", encoding="utf-8")
    qs = QSettings(str(tmp_path / "kctool.ini"), QSettings.Format.IniFormat)
    qs.setValue(RECENT_KEY, [str(good), str(tmp_path / "gone.xmap"), ""])
    panel = MapPanel(qsettings=qs)
    qtbot.addWidget(panel)
    acts = [a for a in panel.recent_menu.actions() if not a.isSeparator()]
    texts = [a.text() for a in acts]
    assert texts[0] == "good.xmap" and acts[0].isEnabled()
    assert texts[1] == "gone.xmap (not found)" and not acts[1].isEnabled()
    assert texts[2] == "1 entries could not be read" and "is empty" in acts[2].toolTip()


def _leftover(folder: Path, name: str = "x.json", age: float = 3600.0) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / f".{name}.dead{fileio.TEMP_SUFFIX}"
    p.write_bytes(b"half a file")
    old = time.time() - age
    os.utime(p, (old, old))
    return p


def test_crash_leftovers_are_removed_at_start_from_every_folder_saved_into(qapp, tmp_path, monkeypatch):
    from kctool.presets.store import PresetStore
    from kctool.support import paths

    monkeypatch.setattr(paths, "data_dir", lambda: tmp_path / "data")
    monkeypatch.setattr(fileio, "save_listeners", [])
    settings = Settings(path=tmp_path / "config" / "kctool.ini")
    remember_save_folders(settings)
    tasks, orders, exports = tmp_path / "tasks", tmp_path / "orders", tmp_path / "exports"
    fileio.atomic_write_text(tasks / "qr.json", "{}")  # the engineer saves a task, an order, a CSV …
    fileio.atomic_write_text(orders / "order.json", "{}")
    with fileio.atomic_open(exports / "traffic.csv", "w") as f:
        f.write("a,b\n")
    maps = tmp_path / "maps"
    (maps).mkdir()
    (maps / "site.xmap").write_text("<MAP/>", encoding="utf-8")
    RecentMaps(settings.qsettings).add(maps / "site.xmap")
    settings.sync()
    # … and is killed during later saves: a temp file in each folder, and in the app's own
    dead = [_leftover(tasks, "qr.json"), _leftover(orders, "order.json"), _leftover(exports, "traffic.csv"),
            _leftover(maps, "site.xmap"), _leftover(tmp_path / "data", "x"), _leftover(tmp_path / "config", "y"),
            _leftover(tmp_path / "data" / "presets" / "drive", "p.json")]
    fresh = _leftover(tasks, "other.json", age=1.0)  # another kctool may be saving it right now
    kept = tasks / "notes.kctool-tmp"  # not ours: no leading dot
    kept.write_text("mine", encoding="utf-8")
    os.utime(kept, (time.time() - 3600,) * 2)

    again = Settings(path=tmp_path / "config" / "kctool.ini")  # the next start
    store = PresetStore(tmp_path / "data" / "presets")
    report = check_at_start(again, store=store, recent=RecentMaps(again.qsettings))
    assert sorted(map(str, report.leftovers)) == sorted(map(str, dead))
    assert not any(p.exists() for p in dead)
    assert fresh.exists() and kept.exists()
    assert (tasks / "qr.json").read_text() == "{}"


@pytest.mark.parametrize("json_value", ["json garbage", "deep nesting", "huge number", "BOM"])
def test_the_workbench_starts_with_every_hostile_file_present(qapp, qtbot, tmp_path, monkeypatch, json_value):
    from kctool.presets.store import PresetStore
    from kctool.support import paths
    from kctool.ui.app import create_main

    monkeypatch.setattr(paths, "data_dir", lambda: tmp_path / "data")
    monkeypatch.setattr(fileio, "save_listeners", [])
    presets = tmp_path / "presets"
    (presets / "bad").mkdir(parents=True)
    for i, data in enumerate(HOSTILE.values()):
        (presets / "bad" / f"hostile-{i:02d}.json").write_bytes(data)
    leftover = _leftover(presets / "bad", "hostile-00.json")
    ini = tmp_path / "kctool.ini"
    values = {key: HOSTILE_VALUES["huge number"] for key in SETTINGS}
    values["ui/language"] = HOSTILE_VALUES["garbage"]
    for key in ("connection/profiles", "plots/setup", "plots/presets"):  # the JSON-valued settings
        values[key] = HOSTILE_VALUES[json_value]
    values["files/save_folders"] = HOSTILE_VALUES["broken variant"]
    values[RECENT_KEY] = f"{tmp_path / 'gone.xmap'}, , {'x' * 5000}"
    _ini(ini, values)
    settings = Settings(path=ini)
    parts = create_main(settings, demo=True, store=PresetStore(presets))
    window, controller = parts.window, parts.controller
    qtbot.addWidget(window)
    try:
        window.show()
        qtbot.waitExposed(window)
        assert not leftover.exists()
        message = window.statusBar().currentMessage()
        assert "could not be read" in message, message
        tip = window.statusBar().toolTip()
        assert "send/repeat_interval_ms" in tip and "recent_files" in tip
        panel = window.presets
        assert panel.store.scan()[1]  # the hostile presets are listed there, with their reasons
        menu = [a.text() for a in parts.docks.map.dock.panel.recent_menu.actions()]
        assert "gone.xmap (not found)" in menu and "2 entries could not be read" in menu
        assert settings.get("send/repeat_interval_ms") == 1000
    finally:
        controller.shutdown()
        window.close()


def test_start_files_shows_nothing_when_all_is_well(qapp, qtbot, tmp_path, monkeypatch):
    from kctool.support import paths
    from kctool.ui.main_window import MainWindow
    from kctool.presets.store import PresetStore

    monkeypatch.setattr(paths, "data_dir", lambda: tmp_path / "data")
    monkeypatch.setattr(fileio, "save_listeners", [])
    settings = Settings(path=tmp_path / "kctool.ini")
    window = MainWindow(settings, PresetStore(tmp_path / "presets"))
    qtbot.addWidget(window)
    report = start_files(window, settings)
    assert report.problems == [] and report.leftovers == []
    assert "could not be read" not in window.statusBar().currentMessage()
    fileio.atomic_write_text(tmp_path / "saved" / "a.json", "{}")
    assert json.loads(settings.get("files/save_folders")) == [str(tmp_path / "saved")]
