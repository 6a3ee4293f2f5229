"""A language is a catalogue file: a pseudo-language from ONE .ts file shows up in the GUI —
in the language menu, in a UI string and in protocol labels (field, command, choice names),
which reach it through the one accessor `kctool.protocol.labels`."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from kctool import protocol as p
from kctool.protocol import labels
from kctool.protocol.commands.laser import NavOperation
from kctool.resources import resource_path
from kctool.ui import i18n

PSEUDO = "xx"

CATALOGUE = """<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="xx">
<context>
    <name>MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>[[&amp;Fïlé]]</translation>
    </message>
</context>
<context>
    <name>protocol</name>
    <message>
        <source>operation</source>
        <translation>[[öpérätïön]]</translation>
    </message>
    <message>
        <source>navigation control</source>
        <translation>[[nävïgätïön cöntröl]]</translation>
    </message>
    <message>
        <source>cancel at once</source>
        <translation>[[cäncél ät öncé]]</translation>
    </message>
</context>
</TS>
"""


def _lrelease() -> str:
    exe = shutil.which("pyside6-lrelease") or str(Path(sys.executable).parent / "pyside6-lrelease")
    if not Path(exe).exists():
        pytest.skip("pyside6-lrelease (from PySide6) is not installed")
    return exe


@pytest.fixture
def pseudo_language(tmp_path):
    ts = tmp_path / f"kctool_{PSEUDO}.ts"
    ts.write_text(CATALOGUE, encoding="utf-8")
    subprocess.run([_lrelease(), str(ts), "-qm", str(ts.with_suffix(".qm"))], check=True, capture_output=True,
                   timeout=60)
    i18n.add_catalogue_folder(tmp_path)
    yield PSEUDO
    i18n._extra_folders.remove(tmp_path)
    i18n.set_language("en")


def test_a_pseudo_language_from_one_catalogue_file_appears_in_the_gui(qtbot, make_window, pseudo_language):
    assert pseudo_language in i18n.available_languages()
    window = make_window()
    assert pseudo_language in window.language_actions  # the menu lists it: nothing else was changed
    window.select_command(0x16, {"operation": int(NavOperation.CANCEL_NOW)})
    window.language_actions[pseudo_language].trigger()
    assert i18n.lang() == pseudo_language
    assert window.file_menu.title() == "[[&Fïlé]]"  # a UI string
    form = window.workbench.form
    assert form.root.labels["operation"].text() == "[[öpérätïön]]"  # a protocol field label
    assert "[[cäncél ät öncé]]" in form.editor("operation").currentText()  # a protocol choice
    assert p.REGISTRY.get(0x16).name(i18n.lang()) == "[[nävïgätïön cöntröl]]"
    # what the catalogue does not have stays English, never empty
    assert form.root.labels["mode"].text() == "navigation mode"
    window.language_actions["en"].trigger()
    assert form.root.labels["operation"].text() == "operation" and window.file_menu.title() == "&File"


def test_chinese_protocol_labels_come_from_the_generated_catalogue(qapp):
    """kctool_protocol_zh_CN.ts is the declarations' Chinese, complete and current."""
    ts = resource_path("i18n", "kctool_protocol_zh_CN.ts")
    assert Path(str(ts)).read_text(encoding="utf-8") == labels.catalogue_ts("zh_CN"), (
        "the protocol catalogue is stale: run `python tools/update_translations.py` (or "
        "`python -m kctool.protocol.labels`) and commit kctool/resources/i18n/kctool_protocol_zh_CN.*")
    i18n.set_language("zh")
    try:
        seen = {p.REGISTRY.get(0x16).name("zh"), p.REGISTRY.get(0x17).name("zh")}
        assert seen == {"导航控制", "查询机器人运行状态"}
        assert labels._translator is not None  # the Qt catalogue answered, not the fallback
        assert labels._translator("navigation control", "导航控制") == "导航控制"
    finally:
        i18n.set_language("en")
    assert labels._translator is None and p.REGISTRY.get(0x16).name("en") == "navigation control"
