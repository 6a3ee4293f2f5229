"""Messages of the Qt-free core in the GUI's language (issue 13 §7): task checks, encoder errors,
upload outcomes, checklist and relay sentences are `kctool.protocol.text.Text` records; the
catalogue holds every marked one in Chinese, and the task editor's log shows them translated —
again in English after switching back."""

from __future__ import annotations

import ast
import json
import string
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol.text import Text, text_of
from kctool.resources import resource_path
from kctool.session.profile import ConnectionProfile
from kctool.sim import SimConfig, SimServer
from kctool.tasks import TaskKind, UploadState, check_task
from kctool.ui import i18n
from kctool.ui.live_text import Msg, render

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import update_translations  # noqa: E402  (tools/ is not a package)

TS = REPO / "kctool" / "resources" / "i18n" / "kctool_zh_CN.ts"


def _catalogue() -> dict[tuple[str, str], tuple[str, str | None]]:
    out = {}
    for ctx in ET.parse(TS).getroot().iter("context"):
        name = ctx.findtext("name") or ""
        for m in ctx.iter("message"):
            t = m.find("translation")
            out[(name, m.findtext("source"))] = (t.text or "", t.get("type"))
    return out


def _marked(path: Path) -> list[tuple[str, str, int]]:
    """(context, source, line) of every QT_TRANSLATE_NOOP("ctx", "source") call in `path`."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "QT_TRANSLATE_NOOP":
            ctx, src = node.args[:2]
            assert isinstance(ctx, ast.Constant) and isinstance(src, ast.Constant), \
                f"{path}:{node.lineno}: lupdate reads literal contexts and sources only"
            out.append((ctx.value, src.value, node.lineno))
    return out


def _fields(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name is not None}


def test_the_scan_covers_the_core_modules_that_mark_messages():
    found = {str(f.relative_to(REPO)) for f in update_translations.core_sources()}
    for module in ("kctool/tasks/checks.py", "kctool/tasks/upload.py", "kctool/protocol/plan/checks.py",
                   "kctool/checklists/engine.py", "kctool/relay/conformance.py"):
        assert module in found
    assert not any(f.startswith("kctool/ui/") for f in found)


def test_every_marked_core_message_has_its_chinese():
    cat = _catalogue()
    marked = [(f, *m) for f in update_translations.core_sources() for m in _marked(f)]
    assert len(marked) > 100
    missing, bad = [], []
    for path, ctx, src, line in marked:
        zh, kind = cat.get((ctx, src), ("", "missing"))
        if kind is not None or not zh.strip():
            missing.append(f"{path.relative_to(REPO)}:{line}: [{ctx}] {src!r} ({kind or 'empty'})")
            continue
        extra = _fields(zh) - _fields(src)
        try:  # the translation formats with the source's arguments (numbers fit every spec used)
            zh.format(**{name: 1 for name in _fields(src)})
        except (KeyError, IndexError, ValueError) as e:
            extra.add(f"format: {e}")
        if extra:
            bad.append(f"[{ctx}] {src!r} → {zh!r}: {sorted(extra)}")
    assert not missing, "\n".join(missing)
    assert not bad, "\n".join(bad)


def test_texts_are_built_under_the_context_they_are_marked_in():
    """Text(CTX, QT_TRANSLATE_NOOP("ctx", …)): the record's context is the one lupdate files it
    under, or the GUI would look it up in the wrong place and show English."""
    wrong = []
    for path in update_translations.core_sources():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        consts = {t.id: n.value.value for n in tree.body if isinstance(n, ast.Assign)
                  and isinstance(n.value, ast.Constant) for t in n.targets if isinstance(t, ast.Name)}
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("Text", "refused")):
                continue
            if getattr(node.func, "id", None) == "refused":
                ctx, marks = "kctool.protocol", node.args[1:2]
            else:
                first = node.args[0]
                ctx = first.value if isinstance(first, ast.Constant) else consts.get(getattr(first, "id", ""))
                marks = node.args[1:2]
            for m in (n for a in marks for n in ast.walk(a)):
                if isinstance(m, ast.Call) and getattr(m.func, "id", None) == "QT_TRANSLATE_NOOP":
                    if m.args[0].value != ctx:
                        wrong.append(f"{path.relative_to(REPO)}:{node.lineno}: Text({ctx!r}) of a text "
                                     f"marked in {m.args[0].value!r}")
    assert not wrong, "\n".join(wrong)


def test_one_rendering_rule_for_core_texts_and_gui_records(qapp):
    inner = Text("kctool.protocol", "{path}: {value!r} is out of range {range}{unit}",
                 path="segments[0].speed", value=70000, range="0..65535", unit=" cm/s")
    outer = Text("kctool.tasks", "segment {n}: {error}", n=1, error=inner)
    english = "segment 1: segments[0].speed: 70000 is out of range 0..65535 cm/s"
    assert str(outer) == english  # the CLI, logs and exceptions read English
    assert str(LocalProtocolError(outer)) == english and text_of(LocalProtocolError(outer)) is outer
    i18n.set_language("zh")
    assert render(outer) == "任务段 1：segments[0].speed：70000 超出范围 0..65535 cm/s"
    assert str(outer) == english  # a core Text stays English outside the GUI's renderer
    assert render(Msg(None, "{a} / {b}", a=outer, b=lambda lang: lang)).endswith(" / zh")
    # a translation whose placeholders do not match never loses the line: the English is shown
    assert outer.render(lambda ctx, src: "{oops}" if ctx == "kctool.tasks" else src) == english
    i18n.set_language("en")
    assert render(outer) == english


def test_positional_placeholders_render_as_named_ones(qapp):
    """Catalogue entries written with {0}, {1} (the order editor's) take positional arguments,
    each a value, a Text or a callable given the language; a bad translation shows the English."""
    what = Msg("OrderEditor", "Send order")
    line = Msg("OrderEditor", "{0}: exec 0x{1:02X} {2} · {3:.0f} ms", what, 0, lambda lang: f"ok-{lang}", 12.4)
    assert str(line) == "Send order: exec 0x00 ok-en · 12 ms"
    assert repr(line).startswith("Msg('OrderEditor', '{0}: exec 0x{1:02X} {2} · {3:.0f} ms', ")
    i18n.set_language("zh")
    try:
        assert render(line) == "下发订单：执行码 0x00 ok-zh · 12 ms"
        bad = (lambda ctx, src: "{5}" if src.startswith("{0}") else src)  # a translation naming a missing argument
        assert line.render(bad, "zh") == "Send order: exec 0x00 ok-zh · 12 ms"
    finally:
        i18n.set_language("en")


def test_findings_and_upload_outcomes_are_texts():
    seg = dict(end_tag_id=1001, dx=1200, heading=0, speed=80)
    f = check_task(TaskKind.LONG_QR, {"segments": [seg, dict(seg)]})[0]
    assert isinstance(f.text, Text) and f.text.context == "kctool.tasks"
    assert str(f) == f"error: segment 2: {f.message}" and "same end tag 1001" in f.message


# -- in the task editor, Chinese on -------------------------------------------------------------

QR_MAP = resource_path("maps", "demo-qr.xmap")


@pytest.fixture
def sim():
    with SimServer(SimConfig(ready=True, map_path=QR_MAP), ports=[0]) as server:
        yield server


@pytest.fixture
def bridge(sim):
    from kctool.ui.session_bridge import SessionBridge

    host, port = sim.addresses[0]
    b = SessionBridge(ConnectionProfile.single(host, port))
    b.sent = []
    b.datagram_sent.connect(lambda ev: b.sent.append(p.decode(ev.data)))
    yield b
    b.close()


@pytest.fixture
def qr(qtbot, bridge):
    from kctool.ui.tasks import QrTaskEditor

    ed = QrTaskEditor(bridge)
    qtbot.addWidget(ed)
    ed.resize(1200, 700)
    ed.show()
    qtbot.waitExposed(ed)
    return ed


def _close(ed):
    if ed.message_box is not None:
        ed.message_box.close()


def test_a_failed_task_check_reads_chinese_in_the_task_log(qtbot, qr, bridge):
    from PySide6.QtCore import Qt

    i18n.set_language("zh")
    seg = dict(end_tag_id=1001, dx=1200, dy=0, heading=0, speed=80)
    qr.segment_list.segments.replace_all([seg, dict(seg)])  # the second repeats the first: refused
    qtbot.mouseClick(qr.send_button, Qt.MouseButton.LeftButton)
    log = qr.log.toPlainText()
    assert "错误：任务段 2：与任务段 1 的终点标签 1001 和角度 0° 相同" in log, log
    assert "same end tag" not in log and "error:" not in log
    assert "与任务段 1 的终点标签" in qr.message_box.text()
    assert "与任务段 1 的终点标签" in qr.findings_view.item(0).text()
    assert bridge.sent == []  # nothing reached the simulator
    _close(qr)
    i18n.set_language("en")  # the same records, in English again
    assert "error: segment 2: same end tag 1001 and heading 0° as segment 1" in qr.log.toPlainText()
    assert qr.findings_view.item(0).text().startswith("error: segment 2: same end tag")


def test_an_encoder_error_reads_chinese_in_the_task_log(qtbot, qr, tmp_path):
    i18n.set_language("zh")
    path = tmp_path / "fast.json"
    path.write_text(json.dumps({"format": "kctool-task", "version": 1, "kind": "0xF5",
                                "segments": [{"end_tag_id": 1001, "dx": 1200, "heading": 0, "speed": 70000}]}),
                    encoding="utf-8")
    assert not qr.load_from(path)
    log = qr.log.toPlainText()
    assert "列 'segments[0].speed'：speed：70000 超出范围 0..65535 cm/s" in log, log
    assert "is out of range" not in log and "column" not in log
    _close(qr)
    i18n.set_language("en")
    assert "column 'segments[0].speed': speed: 70000 is out of range 0..65535 cm/s" in qr.log.toPlainText()


def test_a_refused_upload_reads_chinese_in_the_task_log(qtbot, qr, bridge):
    i18n.set_language("zh")
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=0, speed=80) for i in range(2)])
    # the packet planned at offset 0 goes out claiming offset 5: the controller refuses it (exec 0x84)
    with qtbot.waitSignal(qr.upload_finished, timeout=10000) as done:
        assert qr.send(faults={0: {"segment_offset": 5}})
    assert done.args[0].state is UploadState.FAILED
    log = qr.log.toPlainText()
    assert "数据包 1/1（偏移 0）被拒绝：执行码 0x84 路径拼接偏移不匹配；上传已停止" in log, log
    assert "refused" not in log and "upload stopped" not in log
    assert "被拒绝" in qr.status_label.text()
    i18n.set_language("en")
    assert "packet 1 of 1 (offset 0) refused: exec code 0x84" in qr.log.toPlainText()


def test_a_bad_task_file_reads_chinese_in_the_task_log(qtbot, qr, tmp_path):
    """File-level problems of a task's JSON and of a segments CSV are records too."""
    i18n.set_language("zh")
    path = tmp_path / "other.json"
    path.write_text(json.dumps({"format": "something-else"}), encoding="utf-8")
    assert not qr.load_from(path)
    log = qr.log.toPlainText()
    assert '不是 kctool 任务文件（应有 "format": "kctool-task"）' in log, log
    assert "not a kctool task file" not in log
    _close(qr)
    from kctool.tasks.csvfile import read_segments_csv
    from kctool.tasks.errors import TaskFileError

    csv_path = tmp_path / "segments.csv"
    csv_path.write_text("end_tag_id,no_such_column\n1001,5\n", encoding="utf-8")
    with pytest.raises(TaskFileError) as err:
        read_segments_csv("0xF5", csv_path)
    assert "未知列；已知列：end_tag_id" in render(err.value.report_text()), render(err.value.report_text())
    i18n.set_language("en")
    assert "unknown column; known: end_tag_id" in str(err.value)
    assert "not a kctool task file" in qr.log.toPlainText()
