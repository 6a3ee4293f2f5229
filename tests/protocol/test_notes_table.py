"""docs/protocol-notes.md stays true: its summary table is checked against the golden table.

The golden table is `spec_examples.SPEC_EXAMPLES` (every example as printed, with its
deviation ids) together with `test_spec_examples.ROWS` (the diagnostics the decoder must emit
for each, decoded by hand). The notes' summary table restates both for readers; this test
fails as soon as one of them changes and the notes do not:

* every (example, deviation) of the golden table has a row in the notes, and no row names an
  example or deviation that does not exist;
* the section column is the example's section and command code;
* the diagnostics written in the notes for an example (``severity code @0xNN``) are exactly the
  set the golden test asserts — rows starting "repaired:" belong to the "/repaired" decode;
* a row saying "none" is a deviation the golden table maps to no diagnostic, and a row naming a
  diagnostic names the one the golden table maps that deviation to;
* the padding table (finding 7a) names exactly the commands the registry pads.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest

from kctool import protocol as p

HERE = Path(__file__).resolve().parent
NOTES = HERE.parent.parent / "docs" / "protocol-notes.md"


def _load(name: str, file: str):
    spec = importlib.util.spec_from_file_location(name, HERE / file)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


GOLDEN = _load("kctool_golden_rows", "test_spec_examples.py")
EXAMPLES = {e["id"]: e for e in GOLDEN.SPEC_EXAMPLES}
ROWS = {r.id: r for r in GOLDEN.ROWS}
DIAG = re.compile(r"`(info|warning|error) ([a-z-]+) @0x([0-9A-Fa-f]+)`")
VALID = "— (valid)"


def _section(title: str) -> list[str]:
    text = NOTES.read_text(encoding="utf-8")
    start = text.index(title)
    lines = text[start:].splitlines()[1:]
    out, seen_table = [], False
    for line in lines:
        if line.startswith("|"):
            seen_table = True
            out.append(line)
        elif seen_table:
            break
    return out


def _rows(title: str) -> list[list[str]]:
    lines = _section(title)
    return [[c.strip() for c in line.strip().strip("|").split("|")] for line in lines[2:]]


SUMMARY = _rows("## Summary table")


def _diags(cell: str) -> set[tuple[str, str, int]]:
    return {(sev, code, int(off, 16)) for sev, code, off in DIAG.findall(cell)}


def _golden_diags(row_id: str) -> set[tuple[str, str, int]]:
    return {(sev.label, code, off) for sev, code, off in ROWS[row_id].diagnostics}


def test_summary_table_is_not_empty_and_well_formed() -> None:
    assert len(SUMMARY) >= len(EXAMPLES)
    assert all(len(r) == 4 for r in SUMMARY), [r for r in SUMMARY if len(r) != 4]


def test_every_deviation_of_every_example_has_a_row_and_nothing_else_does() -> None:
    in_notes: set[tuple[str, str]] = set()
    for example, _section_cell, deviation, _diag in SUMMARY:
        base = example.removesuffix("/repaired")
        assert base in EXAMPLES, f"notes name an example the golden table does not have: {example}"
        if example.endswith("/repaired") or deviation == VALID:
            continue
        in_notes.add((base, deviation))
    golden = {(e["id"], d) for e in EXAMPLES.values() for d, _ in e["deviations"]}
    assert in_notes == golden, f"missing from the notes: {sorted(golden - in_notes)}; " \
                               f"not in the golden table: {sorted(in_notes - golden)}"
    valid_in_notes = {r[0] for r in SUMMARY if r[2] == VALID}
    assert valid_in_notes == {e for e, ex in EXAMPLES.items() if not ex["deviations"]}


def test_section_column_names_the_examples_section_and_command() -> None:
    for example, section, _dev, _diag in SUMMARY:
        e = EXAMPLES[example.removesuffix("/repaired")]
        assert section == f"§{e['section']} 0x{e['command']:02X}", example


@pytest.mark.parametrize("example", sorted(EXAMPLES))
def test_notes_diagnostics_are_exactly_the_golden_ones(example: str) -> None:
    as_printed: set = set()
    repaired: set = set()
    for ex, _s, _d, cell in SUMMARY:
        if ex.removesuffix("/repaired") != example:
            continue
        target = repaired if (ex.endswith("/repaired") or cell.startswith("repaired:")) else as_printed
        target |= _diags(cell)
    assert as_printed == _golden_diags(example), example
    if f"{example}/repaired" in ROWS:
        assert repaired == _golden_diags(f"{example}/repaired"), f"{example}/repaired"
    else:
        assert not repaired


@pytest.mark.parametrize("row", [r for r in SUMMARY if r[2] != VALID and not r[0].endswith("/repaired")],
                         ids=lambda r: f"{r[0]}:{r[2]}")
def test_each_deviation_row_names_what_the_golden_table_maps_it_to(row: list[str]) -> None:
    example, _s, deviation, cell = row
    golden_row = ROWS[f"{example}/repaired"] if cell.startswith("repaired:") else ROWS[example]
    code = golden_row.deviations[deviation]
    named = {c for _sev, c, _off in _diags(cell)}
    if code is None:
        assert cell.startswith("none") or cell.startswith("n/a"), \
            f"{example} {deviation}: the golden table gives no diagnostic, the notes say {cell!r}"
    else:
        assert code in named, f"{example} {deviation}: the golden table gives {code}, the notes say {cell!r}"


def test_padding_table_matches_the_registry() -> None:
    padded_in_notes = {}
    for cells in _rows("### 7a."):
        m = re.search(r"reply_padding=(\d+)", cells[-1])
        if m:
            padded_in_notes[int(cells[0].split()[1], 16)] = int(m.group(1))
    padded = {c.code: c.reply_padding for c in p.REGISTRY if c.reply_padding}
    assert padded_in_notes == padded == {0x17: 4}
