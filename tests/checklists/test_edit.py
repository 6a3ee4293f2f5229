"""Appending a preset step keeps the file as written and refuses edits that would not load."""

from __future__ import annotations

import pytest

from kctool.checklists import ChecklistError, load_checklist
from kctool.checklists.edit import append_preset_step


def test_a_preset_step_is_appended_as_text(write):
    path = write("a.yaml", "# site A\nchecklist: a\nsteps:\n  - send: run_status   # first\n")
    append_preset_step(path, "Site A", 'go to "12"')
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# site A\nchecklist: a\nsteps:\n  - send: run_status   # first\n")
    step = load_checklist(path).steps[-1]
    assert step.kind == "preset" and step.preset == 'Site A/go to "12"' and step.name == 'go to "12"'


def test_an_append_that_would_not_load_leaves_the_file_alone(write):
    text = "steps:\n  - send: run_status\nchecklist: a\n"
    path = write("b.yaml", text)
    with pytest.raises(ChecklistError, match="'steps:' must be the file's last key"):
        append_preset_step(path, "", "x")
    assert path.read_text(encoding="utf-8") == text
    bad = write("c.yaml", "checklist: c\nsteps:\n  - sned: run_status\n")
    with pytest.raises(ChecklistError, match="no step kind"):
        append_preset_step(bad, "", "x")
    assert "sned" in bad.read_text(encoding="utf-8") and "preset" not in bad.read_text(encoding="utf-8")
