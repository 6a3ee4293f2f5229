"""Changing a checklist file from the tools (the presets dock's "Append to checklist").

Edits are text appends, so the engineer's comments, order and spelling stay as written; the
result is read back before it replaces the file, so an edit never leaves a file that no longer
loads.
"""

from __future__ import annotations

import json
from pathlib import Path

from kctool.checklists.errors import ChecklistError, Problem
from kctool.checklists.loader import loads_checklist
from kctool.fileio import atomic_write_text


def preset_step_text(folder: str, name: str) -> str:
    """The YAML of a ``preset:`` step (JSON strings are YAML strings: any name is quoted right)."""
    ref = f"{folder}/{name}" if folder else name
    return f"  - name: {json.dumps(name, ensure_ascii=False)}\n    preset: {json.dumps(ref, ensure_ascii=False)}\n"


def append_preset_step(path: str | Path, folder: str, name: str, *, presets=None) -> None:
    """Append a step sending preset `folder/name` to the checklist at `path` (atomically).

    Raises `ChecklistError` — and leaves the file as it was — when the result would not load:
    the file is already invalid, or ``steps:`` is not its last key."""
    p = Path(path)
    old = p.read_text(encoding="utf-8-sig")
    text = old + ("" if old.endswith("\n") or not old else "\n") + preset_step_text(folder, name)
    before = loads_checklist(old, path=p, presets=presets)  # an invalid file: its own problems
    try:
        after = loads_checklist(text, path=p, presets=presets)
        appended = len(after.steps) == len(before.steps) + 1 and after.steps[-1].kind == "preset"
    except ChecklistError as exc:
        if any(pr.where.startswith("step ") for pr in exc.problems):
            raise  # the new step itself (a preset the store does not have)
        appended = False
    if not appended:
        raise ChecklistError([Problem(str(p), None, "", "the step cannot be appended: 'steps:' must be the "
                                                         "file's last key")])
    atomic_write_text(p, text)
