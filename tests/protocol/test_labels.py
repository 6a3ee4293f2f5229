"""kctool/protocol/labels.py: the one accessor for protocol labels, and its catalogue."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from kctool import protocol as p
from kctool.protocol import labels
from kctool.protocol import types as T
from kctool.protocol.commands.laser import NavOperation


@pytest.fixture
def translator():
    seen = []

    def fake(en, zh):
        seen.append((en, zh))
        return {"navigation control": "[nav]"}.get(en)

    old = labels.set_translator(fake)
    yield seen
    labels.set_translator(old)


def test_english_and_the_declared_chinese_need_no_catalogue():
    cmd = p.REGISTRY.get(0x16)
    assert cmd.name("en") == "navigation control" and cmd.name("zh") == "导航控制"
    assert NavOperation.CANCEL.label("zh") == "取消导航" and NavOperation.CANCEL.label() == "cancel"
    assert p.exec_meaning(0x80, "zh").startswith("与车辆") and p.exec_meaning(0x42, "zh") == "未定义的执行码"
    assert cmd.name("de") == "navigation control"  # a language without a catalogue: English


def test_other_languages_ask_the_catalogue_and_fall_back(translator):
    cmd = p.REGISTRY.get(0x16)
    assert cmd.name("de") == "[nav]"
    assert ("navigation control", "导航控制") in translator  # the Chinese goes along as disambiguation
    assert p.REGISTRY.get(0x17).name("de") == "get run status"  # not in the catalogue: English
    assert p.REGISTRY.get(0x17).name("zh") == "查询机器人运行状态"  # …or the declared Chinese
    n = len(translator)
    assert cmd.name("en") == "navigation control" and len(translator) == n  # English never asks


def test_every_label_of_every_layout_is_in_the_catalogue():
    pairs = set(labels.strings())
    for cmd in p.REGISTRY:
        assert (cmd.en, cmd.zh) in pairs
        for layout in (cmd.request, cmd.reply):
            for f in T.fields_of(layout) if layout is not None else ():
                assert (f.meta.en, f.meta.zh) in pairs, (cmd.hex, f.name)
                for c in f.meta.choices:
                    assert (c.en, c.zh) in pairs, (cmd.hex, f.name, c.code)


def test_the_catalogue_is_a_qt_ts_file():
    root = ET.fromstring(labels.catalogue_ts("zh_CN").encode("utf-8"))
    assert root.tag == "TS" and root.get("language") == "zh_CN"
    (ctx,) = root.findall("context")
    assert ctx.findtext("name") == labels.CONTEXT
    messages = ctx.findall("message")
    assert len(messages) == len(labels.strings())
    nav = next(m for m in messages if m.findtext("source") == "navigation control")
    assert nav.findtext("comment") == "导航控制" and nav.findtext("translation") == "导航控制"
    other = ET.fromstring(labels.catalogue_ts("de").encode("utf-8"))
    assert all(m.find("translation").get("type") == "unfinished" for m in other.iter("message"))
