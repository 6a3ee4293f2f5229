"""Dispatch orders (0xAE) saved as JSON and read back (kctool.tasks.jsonfile)."""

from __future__ import annotations

import json

import pytest

from kctool import protocol as p
from kctool.tasks import TaskFileError
from kctool.tasks.jsonfile import dumps_order, load_order, loads_order, order_from_dict, order_to_dict, save_order
from kctool.tasks.orders import ORDER, OrderBuilder


def an_order():
    b = OrderBuilder()
    key = b.new_order([1, 5, 9], path_ids=[3, 4])
    key.add_point_action(1, b.action(0x12, {"height": 0.5}))
    key.add_path_action(0, b.action(0x16, {}))
    key.set_point_angle(2, 1.5)
    key.paths[1]["posture"] = 1
    return key


def test_saved_and_loaded_gives_the_same_body(tmp_path):
    key = an_order()
    path = tmp_path / "order.json"
    save_order(key, path)
    back = load_order(path)
    assert back.body() == key.body()
    assert p.encode_body(ORDER, p.REQUEST, back.body()) == p.encode_body(ORDER, p.REQUEST, key.body())
    assert order_from_dict(order_to_dict(key)).body() == key.body()


def test_file_is_readable_and_versioned():
    text = dumps_order(an_order())
    doc = json.loads(text)
    assert (doc["format"], doc["version"]) == ("kctool-order", 1)
    assert text == json.dumps(doc, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def test_broken_json_names_the_line(tmp_path):
    text = dumps_order(an_order()).replace('"paths"', "paths")
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if "paths:" in ln)
    path = tmp_path / "bad.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(TaskFileError) as e:
        load_order(path)
    assert e.value.first_line == line
    assert f"bad.json:{line}:" in e.value.report()


def test_bad_value_names_its_line():
    text = dumps_order(an_order()).replace('"height": 0.5', '"height": "high"')
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if '"high"' in ln)
    with pytest.raises(TaskFileError) as e:
        loads_order(text, path="o.json")
    assert e.value.first_line == line and "height" in e.value.report()


@pytest.mark.parametrize("change, words", [
    ({"format": "kctool-task"}, "not a kctool order"),
    ({"version": 9}, "newer"),
    ({"order_id": 0}, "order_id"),
    ({"points": []}, "at least one point"),
    ({"points": "1 2"}, "list"),
])
def test_refused_documents(change, words):
    doc = {**order_to_dict(an_order()), **change}
    with pytest.raises(TaskFileError) as e:
        loads_order(json.dumps(doc, indent=2), path="o.json")
    assert words in e.value.report()
