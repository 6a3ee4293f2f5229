"""The condition language against decoded replies (encoded by the codec, as the simulator sends)."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.checklists.expect import check, field_value
from kctool.checklists.model import Condition

STATUS = p.decode(p.encode_reply(0x17, {"x": 5.02, "battery": 0.25, "task_status": 2, "map_name": "demo"}, sequence=3))
POSITION = p.decode(p.encode_reply(0x15, {"x": 1.0, "advanced_area_ids": [3, 0, 0, 0]}, sequence=5))
FAILED = p.decode(p.encode_reply(0x16, None, sequence=4, exec_code=0x80))

CASES = [
    (STATUS, Condition("exec", "eq", 0x00), True),
    (FAILED, Condition("exec", "eq", 0x00), False),
    (FAILED, Condition("exec", "in", [0x80, 0x01]), True),
    (STATUS, Condition("task_status", "in", [2, 4]), True),
    (STATUS, Condition("task_status", "not_in", [2, 4]), False),
    (STATUS, Condition("x", "approx", 5.0, tol=0.05), True),
    (STATUS, Condition("x", "approx", 5.0, tol=0.01), False),
    (STATUS, Condition("battery", "gt", 0.2), True),
    (STATUS, Condition("battery", "le", 0.2), False),
    (STATUS, Condition("battery", "ge", 0.25), True),
    (STATUS, Condition("map_name", "eq", "demo"), True),
    (STATUS, Condition("task_status", "eq", "2"), True),  # a variable's text against a number
    (STATUS, Condition("task_status", "ne", 2), False),
    (POSITION, Condition("advanced_area_ids[0]", "eq", 3), True),
    (POSITION, Condition("advanced_area_ids[9]", "eq", 0), False),
    (STATUS, Condition("nonexistent", "eq", 0), False),
    (STATUS, Condition("battery", "gt", "x"), False),
    (STATUS, Condition("task_status", "in", 2), False),  # a saved value that is not a list
    (STATUS, Condition("battery", "gt", "0.2"), True),  # a saved value kept as text
]


@pytest.mark.parametrize("packet,cond,ok", CASES, ids=[c.describe() for _, c, _ in CASES])
def test_conditions(packet, cond, ok):
    (res,) = check([cond], packet)
    assert res.ok is ok
    assert res.expected == cond.describe()


def test_got_text_says_what_came_back():
    (res,) = check([Condition("exec", "eq", 0)], FAILED)
    assert res.got_text == "0x80" and res.expected == "exec == 0x00"
    (res,) = check([Condition("nonexistent", "eq", 0)], STATUS)
    assert res.got_text == "(no such field in the reply)"
    (res,) = check([Condition("x", "eq", 1)], None)
    assert res.got_text == "(no reply)" and not res.ok


def test_split_values_of_0x02_are_reachable():
    req = {"value_id": 7, "variables": [{"name": "Counter", "members": [{"offset": 0, "length": 4}]}]}
    reply = p.decode(p.encode_reply(0x02, {"value_id": 7, "total_length": 12, "values": (42).to_bytes(4, "little")}),
                     request=req)
    assert field_value(reply, "members[0].value") == 42
