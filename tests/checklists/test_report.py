"""The hand-over report: self-contained HTML, Markdown and JUnit from a real run."""

from __future__ import annotations

import importlib.util
import re
import xml.etree.ElementTree as ET

import pytest

from kctool.checklists import Answer, ChecklistRun, RunInfo, loads_checklist
from kctool.checklists.blocking import BlockingRunner
from kctool.checklists.report import render_html, render_junit, render_markdown
from kctool.cli import main
from kctool.session.profile import ConnectionProfile
from kctool.transport.blocking import BlockingClient

TEXT = """checklist: Hand-over
description: fork and position
site: Hall 3
steps:
  - name: Position
    send: position
    save: {px: x}
  - name: Fork moves up
    prompt: Did the fork move up?
  - name: Impossible battery
    send: run_status
    expect: {battery: {gt: 2}}
"""


@pytest.fixture
def report(sim_server):
    cl = loads_checklist(TEXT)
    with BlockingClient(ConnectionProfile.single(*sim_server.addresses[0])) as client:
        run = ChecklistRun(cl, info=RunInfo(vehicle="AGV-07", profile="sim", target="127.0.0.1", operator="Li Wei"))
        return BlockingRunner(client, run, ask=lambda op: Answer(True, "the fork moved up <fast>")).execute()


def test_html_is_self_contained_and_has_everything(report):
    page = render_html(report)
    assert not re.search(r"""(src|href)=["']?https?:""", page) and "<script" not in page
    for text in ("AGV-07", "Hall 3", "Li Wei", "Did the fork move up?", "the fork moved up &lt;fast&gt;",
                 "battery &gt; 2", "px</b> = 5", "@media print", "FAILED — 2 passed, 1 failed"):
        assert text in page, text
    sent = report.results[0].packets[0].sent.hex(" ")
    assert sent[:47] in page  # the request's hex, 16 bytes a line


def test_markdown_has_the_same_facts(report):
    md = render_markdown(report)
    assert md.startswith("# Hand-over — commissioning report")
    assert "| 3 | Impossible battery | failed |" in md
    assert "Answer: **pass** — “the fork moved up <fast>”" in md
    assert "| battery > 2 | 0.9 | ✗ |" in md
    assert "request (28 B)\n0000  89 dc 0d b1" in md


def test_junit_has_a_case_per_step(report):
    suite = ET.fromstring(render_junit(report).split("\n", 1)[1])
    cases = suite.findall("testcase")
    assert [c.get("name") for c in cases] == ["1. Position", "2. Fork moves up", "3. Impossible battery"]
    assert suite.get("failures") == "1" and cases[2].find("failure").get("message").startswith("expected battery > 2")
    assert "answer: pass" in cases[1].find("system-out").text


@pytest.mark.skipif(importlib.util.find_spec("kctool.capture") is None, reason="kctool.capture (H4) not present")
def test_pcap_holds_every_datagram_of_the_run(sim_server, write, tmp_path, capsys):
    from kctool.capture import load_capture

    path = write("c.yaml", "checklist: c\nsteps:\n  - send: run_status\n  - send: position\n")
    pcap = tmp_path / "run.pcapng"
    host, port = sim_server.addresses[0]
    assert main(["run", str(path), "--host", host, "--port", str(port), "--pcap", str(pcap)]) == 0
    log = load_capture(pcap)
    codes = sorted(r.code for r in log.records)
    assert codes == [0x15, 0x15, 0x17, 0x17]  # two requests, two replies
    ports = {r.src[1] for r in log.records if r.is_request}
    assert len(ports) == 1 and 0 not in ports  # our socket's real port


def test_a_report_that_cannot_be_written_is_one_sentence(sim_server, write, tmp_path, capsys):
    path = write("c.yaml", "checklist: c\nsteps:\n  - send: run_status\n")
    host, port = sim_server.addresses[0]
    out = path / "r.html"  # under a file, not a folder
    assert main(["run", str(path), "--host", host, "--port", str(port), "--report", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"kctool: error: {out}: cannot write it:" in err.strip().splitlines()[-1]
