"""copy_values: a copy of a field-value tree that shares nothing mutable with the original."""

from __future__ import annotations

import copy
import enum

from hypothesis import given
from hypothesis import strategies as st

from kctool.protocol.values import copy_values

scalars = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=False), st.text(), st.binary())
trees = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                      st.dictionaries(st.text(max_size=3), inner, max_size=4)),
                     max_leaves=30)


def _containers(value, out: list) -> list:
    if isinstance(value, (dict, list)):
        out.append(value)
        for v in (value.values() if isinstance(value, dict) else value):
            _containers(v, out)
    return out


@given(trees)
def test_copy_equals_and_shares_no_container(tree):
    got = copy_values(tree)
    assert got == tree == copy.deepcopy(tree)
    originals = {id(c) for c in _containers(tree, [])}
    assert not originals & {id(c) for c in _containers(got, [])}


def test_changing_the_copy_leaves_the_original():
    seg = {"end_tag_id": 7, "flags": {"a": 1}, "actions": [{"action": {"id": 3}}]}
    dup = copy_values(seg)
    dup["flags"]["a"] = 0
    dup["actions"][0]["action"]["id"] = 9
    dup["actions"].append({})
    assert seg == {"end_tag_id": 7, "flags": {"a": 1}, "actions": [{"action": {"id": 3}}]}


class Colour(enum.IntEnum):
    RED = 1


class Box:
    def __init__(self, items: list) -> None:
        self.items = items


def test_other_kinds_go_to_deepcopy():
    box, inner = Box([1, 2]), [2]
    got = copy_values({"box": box, "colour": Colour.RED, "pair": (1, inner)})
    assert got["colour"] is Colour.RED
    assert got["box"] is not box and got["box"].items == [1, 2] and got["box"].items is not box.items
    assert got["pair"] == (1, [2]) and got["pair"][1] is not inner
    got["box"].items.append(3)
    assert box.items == [1, 2]
