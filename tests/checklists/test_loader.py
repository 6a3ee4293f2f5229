"""Loading checklists: the examples load; every mistake is named with file, line and field."""

from __future__ import annotations

import pytest

from kctool.checklists import ChecklistError, load_checklist
from kctool.presets import PresetStore
from kctool.protocol import REGISTRY

EXAMPLES = ["first-drive.yaml", "variables-check.yaml", "qr-task.yaml"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_the_packaged_examples_load(examples, name):
    cl = load_checklist(examples / name)
    assert cl.title and cl.steps
    assert all(s.line > 0 for s in cl.steps)


def test_first_drive_is_the_commissioning_routine(examples):
    cl = load_checklist(examples / "first-drive.yaml")
    codes = [s.command.code for s in cl.steps if s.command is not None]
    # manual → relocate → poll localised → confirm → automatic → navigate → poll completed
    assert codes == [0x17, 0x11, 0x14, 0x17, 0x1F, 0x11, 0x16, 0x1D, 0x17]
    assert [s.kind for s in cl.steps][3] == "poll" and cl.steps[7].kind == "poll"
    assert cl.steps[1].set == {"mode": "manual"}


def problems(write, text, **kw):
    path = write("c.yaml", text)
    with pytest.raises(ChecklistError) as info:
        load_checklist(path, **kw)
    return info.value, path


HEAD = "checklist: t\nsteps:\n"


def test_a_typo_names_file_line_step_and_the_key_it_meant(write):
    err, path = problems(write, HEAD + "  - send: run_status\n  - send: run_status\n  - send: run_status\n"
                         "    expct: {exec: 0}\n")
    assert str(err) == f"{path}:6: step 3: unknown key 'expct'; did you mean 'expect'?"
    assert err.problems[0].line == 6


def test_every_problem_is_listed_at_once(write):
    err, _ = problems(write, HEAD + "  - send: run_statsu\n  - poll: nav_status\n    untill: {status: 4}\n"
                      "  - wait: -1\n")
    text = str(err)
    assert ":3: step 1: unknown command 'run_statsu'; did you mean 'run_status'?" in text
    assert ":5: step 2: unknown key 'untill'; did you mean 'until'?" in text
    assert ":4: step 2: missing 'until'" in text
    assert ":6: step 3: 'wait' must be 0 or more seconds, got -1" in text
    assert len(err.problems) == 4


def test_set_values_are_checked_by_the_registry_encoder(write):
    err, _ = problems(write, HEAD + "  - send: switch_mode\n    set:\n      mode: 7\n")
    p = err.problems[0]
    assert p.line == 5 and p.where == "step 1 set.mode"
    assert "mode" in p.message and "7" in p.message  # the codec's own sentence

    err, _ = problems(write, HEAD + "  - send: relocate\n    set: {x: 1.0, yy: 2.0}\n")
    assert err.problems[0].line == 4 and "no request field 'yy'" in err.problems[0].message


def test_text_too_long_for_its_field_is_refused_at_load(write):
    err, _ = problems(write, HEAD + "  - send: navigate\n    set:\n      operation: 0\n      point_id: '123456789'\n")
    assert err.problems[0].line == 6 and "point_id" in err.problems[0].message


def test_reply_fields_in_conditions_and_save_are_checked(write):
    err, _ = problems(write, HEAD + "  - send: run_status\n    expect:\n      batery: {gt: 0.2}\n"
                      "    save: {x0: xx}\n  - send: relocate\n    expect: {x: 1}\n")
    text = str(err)
    assert ":5: step 1 expect.batery: the 0x17 reply has no field 'batery'; did you mean 'battery'?" in text
    assert ":6: step 1 save.x0: the 0x17 reply has no field 'xx'" in text
    assert ":8: step 2 expect.x: 0x14 relocate (manual) has no reply data; only 'exec' can be checked" in text


def test_condition_operators_are_checked(write):
    err, _ = problems(write, HEAD + "  - send: run_status\n    expect:\n      battery: {gtt: 0.2}\n"
                      "      task_status: {in: 4}\n      x: {tol: 1}\n")
    text = str(err)
    assert "unknown condition 'gtt'; did you mean 'gt'?" in text
    assert "'in' takes a list, got 4" in text
    assert "'tol' goes with 'approx'" in text
    err, _ = problems(write, HEAD + "  - send: run_status\n    expect:\n      x: {approx: 1, tol: wide}\n")
    assert "'tol' takes a number of 0 or more, got 'wide'" in str(err)


def test_variables_must_be_defined_before_use(write):
    text = HEAD + ("  - send: relocate\n    set: {x: '${start_x}'}\n"
                   "  - send: position\n    save: {px: x}\n"
                   "  - send: relocate\n    set: {x: '${px}', y: '${py}'}\n")
    err, _ = problems(write, text)
    assert [(p.line, p.where) for p in err.problems] == [(4, "step 1 set.x"), (8, "step 3 set.y")]
    assert "unknown variable '${start_x}'" in str(err)
    assert "unknown variable '${py}'; did you mean 'px'?" in str(err)
    # given by the caller (--var, site profile): fine
    cl = load_checklist(write("ok.yaml", text.replace("'${py}'", "'${start_x}'")), variables={"start_x": 3.5})
    assert cl.steps[0].set == {"x": "${start_x}"}


def test_yaml_syntax_errors_have_their_line(write):
    err, path = problems(write, HEAD + "  - send: run_status\n    expect: {exec: 0\n  - wait: 1\n")
    assert err.problems[0].line is not None and err.problems[0].line >= 4
    assert str(err).startswith(f"{path}:")
    err, _ = problems(write, HEAD + "  - send: run_status\n    send: position\n")
    assert err.problems[0].line == 4 and "appears twice" in err.problems[0].message


def test_structure_errors(write):
    err, _ = problems(write, "title: x\nsteps: []\n")
    text = str(err)
    assert "unknown key 'title'" in text and "missing 'checklist'" in text and "no steps" in text
    err, _ = problems(write, HEAD + "  - sned: run_status\n  - send: run_status\n    poll: run_status\n")
    assert "no step kind: give one of send, poll" in str(err) and "did you mean 'send'" in str(err)
    assert "one kind per step" in str(err)


def test_includes_expand_and_cycles_are_refused(write):
    write("inner.yaml", "checklist: inner\nsteps:\n  - send: position\n    save: {px: x}\n  - wait: 0\n")
    outer = write("outer.yaml", HEAD + "  - include: inner.yaml\n  - send: relocate\n    set: {x: '${px}'}\n")
    cl = load_checklist(outer)
    assert [s.number for s in cl.steps] == ["1.1", "1.2", "2"]
    assert cl.steps[0].name.startswith("inner › ")
    write("a.yaml", HEAD + "  - include: b.yaml\n")
    b = write("b.yaml", HEAD + "  - include: a.yaml\n")
    with pytest.raises(ChecklistError, match="a cycle"):
        load_checklist(b)


def test_task_files_and_presets_are_checked(write, tmp_path):
    err, _ = problems(write, HEAD + "  - task: missing.json\n")
    assert err.problems[0].line == 3 and "missing.json" in str(err)
    store = PresetStore(tmp_path / "presets")
    store.create("Site A", "go to 2", REGISTRY.get(0x16), {"operation": 0, "point_id": "2"})
    err, _ = problems(write, HEAD + "  - preset: Site A/go to 3\n", presets=store)
    assert "no preset 'Site A/go to 3'; did you mean 'Site A/go to 2'?" in str(err)
    cl = load_checklist(write("p.yaml", HEAD + "  - preset: Site A/go to 2\n"), presets=store)
    assert cl.steps[0].command.code == 0x16


@pytest.mark.parametrize(("content", "reason"), [
    (b"[" * 100_000 + b"]" * 100_000, "nested deeper than"),
    (b'{"format": "kctool-task",', "not JSON: Expecting"),
    (b"\xff\xfe\x00\xd8", "not UTF-16"),
    (b"", "the file is empty"),
])
def test_a_hostile_task_file_is_a_problem_of_its_step_not_a_crash(write, content, reason):
    write("t.json", "").write_bytes(content)
    err, _ = problems(write, HEAD + "  - send: run_status\n  - task: t.json\n")
    assert err.problems[0].line == 4 and "task file t.json" in str(err) and reason in str(err)


def test_variables_in_conditions_are_checked_too(write):
    err, _ = problems(write, HEAD + "  - send: position\n    save: {px: x}\n  - send: run_status\n"
                      "    expect:\n      x: {approx: '${pxx}', tol: 0.1}\n")
    assert str(err).endswith("c.yaml:7: step 2 expect.x: unknown variable '${pxx}'; did you mean 'px'?")


def test_an_include_may_pass_on_a_value_saved_earlier(write):
    write("move.yaml", "checklist: move\nsteps:\n  - send: relocate\n    set: {x: '${to_x}'}\n")
    outer = write("o.yaml", HEAD + "  - send: position\n    save: {px: x}\n  - include: move.yaml\n"
                                   "    variables: {to_x: '${px}'}\n")
    cl = load_checklist(outer)
    assert cl.steps[1].scope == {"to_x": "${px}"} and cl.steps[1].number == "2.1"
    err, _ = problems(write, HEAD + "  - include: move.yaml\n    variables: {to_x: '${nope}'}\n")
    assert "step 1 variables.to_x: unknown variable '${nope}'" in str(err)


BOMB = "".join(f"{a}: &{a} [{', '.join(['*' + p] * 9)}]\n" for p, a in zip("abcdefgh", "bcdefghi"))


@pytest.mark.parametrize(("text", "line", "reason"), [
    ("checklist: t\na: &a [1, 2, 3, 4, 5, 6, 7, 8, 9]\n" + BOMB + "steps:\n  - send: run_status\n    set: *i\n",
     1, "holds more than 100,000 values"),
    (HEAD + "  - &s [*s]\n", 3, "an alias (*name) inside the collection it names"),
    ("[" * 50_000, None, "nested thousands of levels deep"),
])
def test_yaml_bombs_are_refused_at_once(write, text, line, reason):
    err, path = problems(write, text)
    assert reason in str(err) and err.problems[0].line == line


def test_anchors_and_aliases_of_a_normal_size_still_load(write):
    cl = load_checklist(write("a.yaml", HEAD + "  - &s {send: run_status}\n  - *s\n"))
    assert [s.command.code for s in cl.steps] == [0x17, 0x17]
    assert cl.steps[1].line == 3  # an alias is the node it names: errors point at the anchor
