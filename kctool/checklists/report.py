"""The hand-over report of a run: HTML (self-contained, printable), Markdown and JUnit XML.

Every step with its state and time, the values sent, each expectation with what came back,
saved values, the prompts' answers and comments, and the packets of every exchange in hex —
the document an engineer hands over at the end of commissioning. The HTML carries its own
style sheet (no external file, no script) and prints on A4 with one step per block.
Files are written atomically: a crash leaves the old file or the new one.
"""

from __future__ import annotations

import html
import json
import platform
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

from kctool import __version__
from kctool.fileio import atomic_write_text
from kctool.checklists.results import PacketRecord, RunReport, StepResult, StepState
from kctool.protocol.jsonify import plain
from kctool.protocol.text import QT_TRANSLATE_NOOP, Text, Translate


def _atomic(path: Path | str, text: str) -> None:
    atomic_write_text(path, text)


def _when(t: float | None) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S %z", time.localtime(t)) if t else "—"


def _value(v: Any) -> str:
    if isinstance(v, (bytes, bytearray)):
        return bytes(v).hex(" ")
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (dict, list)):
        return json.dumps(_plain(v), ensure_ascii=False)
    return str(v)


_plain = plain  # the one bytes-to-hex rule: kctool.protocol.jsonify.plain


def hexdump(data: bytes | None) -> str:
    """16 bytes a line, each line led by its offset (the datagram's, as the hex view shows it)."""
    if data is None:
        return "—"
    return "\n".join(f"{i:04X}  {data[i:i + 16].hex(' ')}" for i in range(0, len(data), 16)) or "(empty)"


def heading_rows(rep: RunReport) -> list[tuple[str, str]]:
    i, s = rep.info, rep.summary
    rows = [("Checklist", f"{rep.checklist.title} ({rep.checklist.path.name})"),
            ("Vehicle", i.vehicle or rep.checklist.vehicle or "—"), ("Site", i.site or rep.checklist.site or "—"),
            ("Profile", i.profile or "—"), ("Target", i.target or "—"),
            ("Started", _when(i.started)), ("Finished", _when(i.finished)),
            ("Result", ("PASSED" if s.ok else "FAILED") + f" — {s.passed} passed, {s.failed} failed, "
                                                         f"{s.skipped} skipped, {s.pending} not run")]
    if i.aborted:
        rows.append(("Stopped", i.aborted))
    if i.operator:
        rows.append(("Engineer", i.operator))
    if i.variables:
        rows.append(("Variables", ", ".join(f"{k}={_value(v)}" for k, v in i.variables.items())))
    rows.append(("Tool", f"kctool {__version__} on {platform.node() or 'this computer'}"))
    return rows


# -- HTML ---------------------------------------------------------------------------------------
CSS = """
body{font:14px/1.4 "Noto Sans","Noto Sans CJK SC",Arial,sans-serif;margin:2em;color:#111}
h1{font-size:1.5em;margin:0 0 .3em} h2{font-size:1.1em;margin:0}
table{border-collapse:collapse;margin:.4em 0} td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}
.head td:first-child{font-weight:bold;background:#f2f2f2}
.step{border:1px solid #999;border-radius:4px;margin:.8em 0;padding:.5em .8em;break-inside:avoid;page-break-inside:avoid}
.passed{border-left:6px solid #2e7d32} .failed{border-left:6px solid #c62828}
.skipped,.pending{border-left:6px solid #9e9e9e}
.state{font-weight:bold;text-transform:uppercase} .passed .state{color:#2e7d32} .failed .state{color:#c62828}
pre{font:12px/1.3 "DejaVu Sans Mono",Consolas,monospace;margin:.2em 0 0;white-space:pre-wrap}
.packet{margin:.4em 0;padding:.3em .5em;background:#f7f7f7;border:1px solid #ddd;break-inside:avoid}
.ok{color:#2e7d32} .bad{color:#c62828;font-weight:bold} .muted{color:#666}
@media print{body{margin:1cm} .step{border-color:#666}}
@page{size:A4;margin:1.2cm}
"""


def _e(text: Any) -> str:
    return html.escape(str(text))


_CTX = "kctool.checklists"
# a step's state as the details pane and the report word it
STATE_WORDS = {StepState.PENDING: QT_TRANSLATE_NOOP("kctool.checklists", "pending"),
               StepState.RUNNING: QT_TRANSLATE_NOOP("kctool.checklists", "running"),
               StepState.PASSED: QT_TRANSLATE_NOOP("kctool.checklists", "passed"),
               StepState.FAILED: QT_TRANSLATE_NOOP("kctool.checklists", "failed"),
               StepState.SKIPPED: QT_TRANSLATE_NOOP("kctool.checklists", "skipped")}


class _Words:
    """The fixed words of a step's block in one language: `translate` as `Text.render` takes it
    (None: English, as the hand-over report is written); `lang` for command names."""

    def __init__(self, translate: Translate | None, lang: str) -> None:
        self.translate, self.lang = translate, lang

    def __call__(self, source: str, **args: Any) -> str:
        return _e(Text(_CTX, source, **args).render(self.translate, self.lang))

    def text(self, text: Text) -> str:
        return _e(text.render(self.translate, self.lang))


def _packets_html(packets: list[PacketRecord], total: int, w: _Words) -> str:
    """Each exchange: a line saying what it was, then request and reply as hex dumps, one under
    the other (16 bytes a line fits an A4 page; side by side would wrap)."""
    if not packets:
        return ""
    out = []
    for p in packets:
        rtt = "" if p.rtt_ms is None else f" · {p.rtt_ms:.1f} ms"
        reply = (w(QT_TRANSLATE_NOOP("kctool.checklists", "reply ({n} B)"), n=len(p.reply)) + "\n"
                 + _e(hexdump(p.reply))) if p.reply is not None else w(QT_TRANSLATE_NOOP("kctool.checklists", "no reply"))
        out.append(f"<div class=packet><b>{_e(p.command)}</b> <span class=muted>"
                   + w(QT_TRANSLATE_NOOP("kctool.checklists", "seq {n}"), n=p.sequence)
                   + f" · {_e(p.outcome)}{rtt}</span><pre>"
                   + w(QT_TRANSLATE_NOOP("kctool.checklists", "request ({n} B)"), n=len(p.sent))
                   + f"\n{_e(hexdump(p.sent))}\n" + reply + "</pre></div>")
    more = ("<p class=muted>" + w(QT_TRANSLATE_NOOP(
        "kctool.checklists", "{total} exchange(s); the first and the last {n} are shown."),
        total=total, n=len(packets) - 1) + "</p>") if total > len(packets) else ""
    return "".join(out) + more


def _asked(r: StepResult) -> str:
    """A prompt's question as the engineer saw it (the step's text until it has been asked)."""
    return r.question if r.question is not None else r.step.text


def step_html(r: StepResult, translate: Translate | None = None, lang: str = "en") -> str:
    """One step as an HTML block: the report's (English), and the dock's details pane (in the
    GUI's language: `translate` and `lang` as `Text.render` takes them)."""
    w = _Words(translate, lang)
    s = r.step
    cmd = f" <span class=muted>{_e(s.command.hex)} {_e(s.command.name(lang))}</span>" if s.command else ""
    parts = [f"<div class='step {r.state.value}'><h2>{_e(s.number)}. {_e(s.title)}{cmd}</h2>",
             f"<p><span class=state>{w(STATE_WORDS[r.state])}</span> · {r.elapsed:.2f} s"
             + (f" · {w.text(r.text)}" if r.message else "") + "</p>"]
    if s.note:
        parts.append(f"<p class=muted>{_e(s.note)}</p>")
    if r.body:
        sent, value = w(QT_TRANSLATE_NOOP("kctool.checklists", "sent")), w(QT_TRANSLATE_NOOP("kctool.checklists", "value"))
        parts.append(f"<table><tr><th>{sent}</th><th>{value}</th></tr>" + "".join(
            f"<tr><td>{_e(k)}</td><td>{_e(_value(v))}</td></tr>" for k, v in r.body.items()) + "</table>")
    if r.checks:
        expected, got = (w(QT_TRANSLATE_NOOP("kctool.checklists", "expected")),
                         w(QT_TRANSLATE_NOOP("kctool.checklists", "got")))
        parts.append(f"<table><tr><th>{expected}</th><th>{got}</th><th></th></tr>" + "".join(
            f"<tr><td>{_e(c.expected)}</td><td>{_e(c.got_text)}</td>"
            f"<td class={'ok' if c.ok else 'bad'}>{'✓' if c.ok else '✗'}</td></tr>" for c in r.checks) + "</table>")
    if r.saved:
        parts.append("<p>" + w(QT_TRANSLATE_NOOP("kctool.checklists", "saved: {values}"), values="\0") .replace(
            "\0", ", ".join(f"<b>{_e(k)}</b> = {_e(_value(v))}" for k, v in r.saved.items())) + "</p>")
    if s.kind == "prompt":
        parts.append("<p>" + w(QT_TRANSLATE_NOOP("kctool.checklists", "question: {text}"), text=_asked(r)) + "</p>")
    if r.answer is not None:
        verdict = w(QT_TRANSLATE_NOOP("kctool.checklists", "pass") if r.answer.passed
                    else QT_TRANSLATE_NOOP("kctool.checklists", "fail"))
        parts.append("<p>" + w(QT_TRANSLATE_NOOP("kctool.checklists", "answer: {verdict}"), verdict="\0").replace(
            "\0", f"<b class={'ok' if r.answer.passed else 'bad'}>{verdict}</b>")
                     + (f" — “{_e(r.answer.comment)}”" if r.answer.comment else "") + "</p>")
    parts.append(_packets_html(r.packets, r.exchanges, w))
    parts.append("</div>")
    return "".join(parts)


def render_html(rep: RunReport) -> str:
    title = f"{rep.checklist.title} — commissioning report"
    head = "".join(f"<tr><td>{_e(k)}</td><td>{_e(v)}</td></tr>" for k, v in heading_rows(rep))
    summary = "".join(f"<tr><td>{_e(r.step.number)}</td><td>{_e(r.step.title)}</td>"
                      f"<td class={'ok' if r.state is StepState.PASSED else 'bad' if r.state is StepState.FAILED else 'muted'}>"
                      f"{r.state.value}</td><td>{r.elapsed:.2f} s</td></tr>" for r in rep.results)
    stop = ""
    if rep.info.stop_packets:
        stop = "<div class='step failed'><h2>STOP</h2>" + _packets_html(rep.info.stop_packets, 0, _Words(None, "en")) + "</div>"
    return (f"<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>{_e(title)}</title>"
            f"<style>{CSS}</style></head><body><h1>{_e(title)}</h1>"
            + (f"<p>{_e(rep.checklist.description)}</p>" if rep.checklist.description else "")
            + f"<table class=head>{head}</table>"
            f"<table><tr><th>#</th><th>step</th><th>result</th><th>time</th></tr>{summary}</table>"
            + "".join(step_html(r) for r in rep.results) + stop
            + "<p class=muted>Signature: ______________________ &nbsp; Date: ____________</p></body></html>\n")


# -- Markdown -----------------------------------------------------------------------------------
def _md(text: Any) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def render_markdown(rep: RunReport) -> str:
    out = [f"# {rep.checklist.title} — commissioning report", ""]
    if rep.checklist.description:
        out += [rep.checklist.description, ""]
    out += ["| | |", "|---|---|"] + [f"| **{k}** | {_md(v)} |" for k, v in heading_rows(rep)] + [""]
    out += ["| # | step | result | time |", "|---|---|---|---|"]
    out += [f"| {r.step.number} | {_md(r.step.title)} | {r.state.value} | {r.elapsed:.2f} s |" for r in rep.results]
    for r in rep.results:
        s = r.step
        out += ["", f"## {s.number}. {s.title}" + (f" ({s.command.hex} {s.command.en})" if s.command else ""), "",
                f"**{r.state.value.upper()}** · {r.elapsed:.2f} s" + (f" · {r.message}" if r.message else "")]
        if s.note:
            out += ["", f"_{s.note}_"]
        if r.body:
            out += ["", "Sent: " + ", ".join(f"`{k}` = {_value(v)}" for k, v in r.body.items())]
        if r.checks:
            out += ["", "| expected | got | |", "|---|---|---|"]
            out += [f"| {_md(c.expected)} | {_md(c.got_text)} | {'✓' if c.ok else '✗'} |" for c in r.checks]
        if r.saved:
            out += ["", "Saved: " + ", ".join(f"`{k}` = {_value(v)}" for k, v in r.saved.items())]
        if s.kind == "prompt":
            out += ["", f"Question: {_asked(r)}"]
        if r.answer is not None:
            out += ["", f"Answer: **{'pass' if r.answer.passed else 'fail'}**"
                    + (f" — “{r.answer.comment}”" if r.answer.comment else "")]
        out += _packets_md(r.packets, r.exchanges)
    if rep.info.stop_packets:
        out += ["", "## STOP"] + _packets_md(rep.info.stop_packets, 0)
    return "\n".join(out) + "\n"


def _packets_md(packets: list[PacketRecord], total: int) -> list[str]:
    out: list[str] = []
    for p in packets:
        rtt = "" if p.rtt_ms is None else f", {p.rtt_ms:.1f} ms"
        out += ["", f"{p.command}, seq {p.sequence}: {p.outcome}{rtt}", "", "```", f"request ({len(p.sent)} B)",
                hexdump(p.sent), f"reply ({len(p.reply)} B)" if p.reply is not None else "no reply"]
        out += ([hexdump(p.reply)] if p.reply is not None else []) + ["```"]
    if total > len(packets):
        out += ["", f"_{total} exchange(s); the first and the last {len(packets) - 1} are shown._"]
    return out


# -- JUnit --------------------------------------------------------------------------------------
def render_junit(rep: RunReport) -> str:
    s = rep.summary
    total = sum(r.elapsed for r in rep.results)
    suite = ET.Element("testsuite", name=rep.checklist.title, tests=str(len(rep.results)), failures=str(s.failed),
                       errors="0", skipped=str(s.skipped + s.pending), time=f"{total:.3f}",
                       timestamp=time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(rep.info.started or time.time())))
    props = ET.SubElement(suite, "properties")
    for k, v in heading_rows(rep):
        ET.SubElement(props, "property", name=k.lower(), value=str(v))
    for r in rep.results:
        case = ET.SubElement(suite, "testcase", classname=rep.checklist.path.stem,
                             name=f"{r.step.number}. {r.step.title}", time=f"{r.elapsed:.3f}")
        if r.state is StepState.FAILED:
            detail = "\n".join(f"expected {c.expected}, got {c.got_text}" for c in r.failed_checks)
            ET.SubElement(case, "failure", message=r.message or "failed").text = detail or r.message
        elif r.state in (StepState.SKIPPED, StepState.PENDING, StepState.RUNNING):
            ET.SubElement(case, "skipped", message=r.message or "not run")
        lines = [f"{p.command} seq {p.sequence}: {p.outcome}\n  request {p.sent.hex(' ')}\n  reply   "
                 + (p.reply.hex(" ") if p.reply is not None else "—") for p in r.packets]
        if r.answer is not None:
            lines.insert(0, f"answer: {'pass' if r.answer.passed else 'fail'} {r.answer.comment}")
        if lines:
            ET.SubElement(case, "system-out").text = "\n".join(lines)
    ET.indent(suite)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suite, encoding="unicode") + "\n"


def write_html(rep: RunReport, path: Path | str) -> None:
    _atomic(path, render_html(rep))


def write_markdown(rep: RunReport, path: Path | str) -> None:
    _atomic(path, render_markdown(rep))


def write_junit(rep: RunReport, path: Path | str) -> None:
    _atomic(path, render_junit(rep))


def write_report(rep: RunReport, path: Path | str) -> None:
    """HTML, or Markdown for a .md path."""
    if str(path).lower().endswith((".md", ".markdown")):
        write_markdown(rep, path)
    else:
        write_html(rep, path)
