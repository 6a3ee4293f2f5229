"""Every Qt-free reader of a file kctool reads at start never raises anything but its own
file error on a hostile file, and a bad file among good ones is listed and skipped.

The hostile set: 27 preset variants (garbage, wrong types, huge numbers, nesting 100,000 deep,
byte-order marks, wrong encodings, empty …) fed to the preset store, and the same bytes fed to
the task / order / CSV readers, a checklist's task step, the simulator's variable table (JSON
and CSV) and `kctool encode --from-json`.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kctool.errors import KctoolError
from kctool.presets.store import PresetStore, read_preset
from kctool.presets.validate import resolve

GOOD = {"format": "kctool-preset", "format_version": 1, "name": "run status",
        "command": {"key": "run_status", "code": 0x17, "hex": "0x17"}, "body": {}}
NAV = {**GOOD, "name": "nav", "command": {"key": "navigate", "code": 0x16, "hex": "0x16"},
       "body": {"operation": 0, "point_id": "P1"}}


def _j(v) -> bytes:  # noqa: ANN001
    return json.dumps(v).encode()


DEEP = b"[" * 100_000 + b"]" * 100_000
DEEP_BODY = b'{"format": "kctool-preset", "format_version": 1, "command": {"code": 22}, "body": {"a": ' \
            + b"[" * 100_000 + b"]" * 100_000 + b"}}"

#: name -> file bytes; each must be refused (or read) with a KctoolError, never another exception
HOSTILE: dict[str, bytes] = {
    "empty": b"",
    "whitespace": b" \n\t ",
    "garbage": bytes(range(256)) * 4,
    "truncated": _j(NAV)[:-7],
    "not an object": b"[1, 2, 3]",
    "a string": b'"kctool-preset"',
    "null": b"null",
    "no format": _j({"name": "x"}),
    "other format": _j({**GOOD, "format": "kctool-task"}),
    "version as text": _j({**GOOD, "format_version": "1"}),
    "future version": _j({**GOOD, "format_version": 99}),
    "command as a key": _j({**GOOD, "command": "navigate"}),
    "command as a list": _j({**GOOD, "command": [0x16]}),
    "command code as text": _j({**GOOD, "command": {"code": "0x16"}}),
    "command code huge": b'{"format": "kctool-preset", "format_version": 1, "command": {"code": '
                         + b"9" * 5000 + b'}, "body": {}}',
    "body as a list": _j({**NAV, "body": [1, 2]}),
    "body wrong types": _j({**NAV, "body": {"operation": "start", "point_id": 12, "mode": [1]}}),
    "body huge numbers": _j({**NAV, "body": {"operation": 10**30, "target_x": 1e308 * 10}}),
    "body NaN": b'{"format": "kctool-preset", "format_version": 1, "command": {"key": "navigate", "code": 22},'
                b' "body": {"target_x": NaN, "target_y": Infinity}}',
    "nested 100000 deep": DEEP,
    "body nested 100000 deep": DEEP_BODY,
    "task not an object": _j({**GOOD, "format_version": 2, "task": [1]}),
    "task garbage inside": _j({**GOOD, "format_version": 2, "task": {"format": "kctool-task", "kind": [],
                                                                      "segments": "x"}}),
    "UTF-8 BOM": b"\xef\xbb\xbf" + _j(GOOD),
    "UTF-16 with BOM": "\ufeff".encode("utf-16-le") + json.dumps(GOOD).encode("utf-16-le"),
    "UTF-16 without BOM": json.dumps(GOOD).encode("utf-16-le"),
    "GB18030 name": json.dumps({**GOOD, "name": "运行状态"}, ensure_ascii=False).encode("gb18030"),
}


def test_the_hostile_set_is_the_one_the_issue_counts():
    assert len(HOSTILE) == 27


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_a_hostile_preset_is_refused_with_a_sentence(tmp_path, name):
    path = tmp_path / "bad.json"
    path.write_bytes(HOSTILE[name])
    try:
        preset = read_preset(path)
    except KctoolError as exc:
        text = str(exc)
        assert str(path) in text and "Traceback" not in text
        assert len(text) < 400  # a sentence, not a dump of the file
        return
    resolved = resolve(preset)  # what the GUI does with it next: values checked, dropped ones listed
    assert isinstance(resolved.dropped, list)


def test_scan_lists_bad_files_and_loads_the_rest(tmp_path):
    store = PresetStore(tmp_path)
    (tmp_path / "good.json").write_bytes(_j(GOOD))
    (tmp_path / "nav.json").write_bytes(_j(NAV))
    for i, data in enumerate(HOSTILE.values()):
        (tmp_path / f"hostile-{i:02d}.json").write_bytes(data)
    presets, problems = store.scan()
    names = {p.name for p in presets}
    assert {"run status", "nav"} <= names
    bad = {Path(e.path).name for e in problems}
    assert len(presets) + len(problems) == 2 + len(HOSTILE)
    assert "hostile-00.json" in bad  # the empty one
    assert all(isinstance(e, KctoolError) for e in problems)


def _as(suffix: str, read):  # noqa: ANN001, ANN202 - a reader that goes by the file's suffix
    def _read(path: Path):  # noqa: ANN202
        return read(path.replace(path.with_suffix(suffix)))
    return _read


def _readers():
    from kctool.checklists.tasks import load_task_packets
    from kctool.cli.protocol_cmds import build_body
    from kctool.protocol import REGISTRY, REQUEST
    from kctool.sim.variables import VariableTable
    from kctool.tasks.csvfile import read_segments_csv
    from kctool.tasks.jsonfile import load_order, load_task

    return {"task": load_task, "order": load_order, "csv": lambda p: read_segments_csv(0xF5, p),
            "checklist task": load_task_packets,
            "variables (json)": _as(".json", VariableTable.load), "variables (csv)": _as(".csv", VariableTable.load),
            "encode --from-json": lambda p: build_body(REGISTRY.get(0x16), REQUEST, [], str(p))}


@pytest.mark.parametrize("reader", sorted(_readers()))
def test_other_readers_never_raise_anything_else(tmp_path, reader):
    read = _readers()[reader]
    for name, data in HOSTILE.items():
        path = tmp_path / "f"
        path.write_bytes(data)
        try:
            read(path)
        except KctoolError:
            pass
        except Exception as exc:  # noqa: BLE001 - the point of the test
            pytest.fail(f"{reader} reader, {name!r}: {type(exc).__name__}: {exc}")


PROFILE_VARIANTS = {
    "garbage": "\x00\x01 not json",
    "nested 100000 deep": "[" * 100_000 + "]" * 100_000,
    "huge number": '{"format_version": ' + "9" * 5000 + "}",
    "not an object": "[1, 2]",
    "version as text": '{"format_version": "1", "profiles": []}',
    "profiles not a list": '{"format_version": 1, "profiles": "x"}',
    "a profile of wrong types": '{"format_version": 1, "profiles": [7, {"name": ["x"]}]}',
}


@pytest.mark.parametrize("name", sorted(PROFILE_VARIANTS))
def test_stored_connection_profiles_never_stop_the_start(tmp_path, qapp, name):
    """The connection profiles the workbench reads at start (kept in the settings file)."""
    from kctool.ui.connection.profiles import SIMULATOR_KEY, ProfileStore
    from kctool.ui.settings import Settings

    settings = Settings(path=tmp_path / "kctool.ini")
    settings.set("connection/profiles", PROFILE_VARIANTS[name])
    store = ProfileStore(settings)  # raises nothing
    assert store.load_problem and len(store.load_problem) < 400
    assert store.current_key == SIMULATOR_KEY and store.current() is not None


def test_one_bad_profile_is_skipped_and_the_rest_load(tmp_path, qapp):
    from kctool.session.profile import ConnectionProfile
    from kctool.ui.connection.profiles import ProfileStore
    from kctool.ui.settings import Settings

    good = ConnectionProfile.single("10.0.0.5", name="agv-1", site="hall").to_dict()
    settings = Settings(path=tmp_path / "kctool.ini")
    settings.set("connection/profiles", json.dumps({"format_version": 1, "profiles": [good, 42]}))
    store = ProfileStore(settings)
    assert [k for k in store.keys() if "agv-1" in k] and "#2" in store.load_problem
