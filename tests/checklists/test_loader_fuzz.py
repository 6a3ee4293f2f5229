"""Whatever a checklist file holds, loading it gives a checklist or a ChecklistError — never another
exception (and so never a traceback in `kctool run` or the dock)."""

from __future__ import annotations

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool.checklists import ChecklistError, loads_checklist
from kctool.protocol import REGISTRY

KEYS = ["send", "poll", "set", "expect", "until", "save", "every", "timeout", "wait", "prompt", "preset", "task",
        "include", "name", "note", "reply_timeout", "variables", "x", "mode", "exec", "in", "gt", "approx", "tol"]
COMMANDS = [c.key for c in REGISTRY] + [c.hex for c in REGISTRY] + ["nope", 0x17, 999]
scalars = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70), st.floats(allow_nan=True),
                    st.text(max_size=12), st.sampled_from(COMMANDS), st.just("${x}"), st.just("${"))
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.sampled_from(KEYS) | st.text(max_size=5), inner, max_size=5)),
    max_leaves=25)
steps = st.lists(st.dictionaries(st.sampled_from(KEYS), values, max_size=5), max_size=5)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(title=scalars, body=steps, extra=st.dictionaries(st.sampled_from(KEYS), values, max_size=2))
def test_any_document_loads_or_names_its_problems(tmp_path_factory, title, body, extra):
    doc = {"checklist": title, "steps": body, **extra}
    text = yaml.safe_dump(doc, allow_unicode=True)
    try:
        loads_checklist(text, path=tmp_path_factory.mktemp("c") / "c.yaml")
    except ChecklistError as exc:
        assert exc.problems and all(p.path for p in exc.problems)


@settings(max_examples=100, deadline=None)
@given(st.text(max_size=200))
def test_any_text_loads_or_names_its_problems(text):
    try:
        loads_checklist(text)
    except ChecklistError as exc:
        assert str(exc)


OPS = ["eq", "ne", "in", "not_in", "gt", "ge", "lt", "le", "approx", "tol", "gtt"]
FIELDS = ["x", "battery", "task_status", "map_name", "exec", "advanced_area_ids[0]", "nope"]


@settings(max_examples=150, deadline=None)
@given(kind=st.sampled_from(["send", "poll"]), key=st.sampled_from(["expect", "until", "save", "set"]),
       conds=st.dictionaries(st.sampled_from(FIELDS), st.one_of(values, st.dictionaries(st.sampled_from(OPS), values,
                                                                                       max_size=3)), max_size=3))
def test_any_condition_on_a_real_reply_loads_or_names_its_problems(kind, key, conds):
    step = {kind: "run_status", key: conds}
    if kind == "poll" and key != "until":
        step["until"] = {"x": 1}
    try:
        loads_checklist(yaml.safe_dump({"checklist": "c", "steps": [step]}, allow_unicode=True))
    except ChecklistError as exc:
        assert exc.problems
