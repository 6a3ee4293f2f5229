"""Variable service against the JSON variable table."""

from __future__ import annotations

import struct

import pytest

from kctool.errors import InputFileError
from kctool.sim.variables import VariableTable


def test_spec_examples_prepopulated(client):
    assert client.ok(0x01, {"name": "QR_ID"})["value"].ljust(4, b"\0")[:4] == b"\x01\0\0\0"
    assert client.ok(0x01, {"name": "IsCarry"})["value"][:1] in (b"", b"\0")


def test_write_then_read_by_name(client):
    client.ok(0x00, {"name": "QR_ID", "value": struct.pack("<I", 4242)})
    assert client.ok(0x01, {"name": "QR_ID"})["value"].ljust(4, b"\0")[:4] == struct.pack("<I", 4242)


def test_unknown_variable_is_exec_01(client):
    assert client.code(0x00, {"name": "Nope", "value": b"\1"}) == 0x01
    assert client.code(0x01, {"name": "Nope"}) == 0x01
    assert client.code(0x03, {"variables": [{"name": "Nope", "members": [{"offset": 0, "length": 1, "value": 1}]}]}) == 0x01
    pk = client.ask(0x02, {"value_id": 3, "variables": [{"name": "Nope", "members": [{"offset": 0, "length": 4}]}]})
    assert pk.exec_code == 0x01 and pk.body["total_length"] == 0


def test_read_several_as_in_the_spec(client):
    """§4.3.2: IsCarry (offset 0, length 1) and QR_ID (0, 4) → 8 value bytes, total 16."""
    body = client.ok(0x02, {"value_id": 1, "variables": [
        {"name": "IsCarry", "members": [{"offset": 0, "length": 1}]},
        {"name": "QR_ID", "members": [{"offset": 0, "length": 4}]}]})
    assert body["value_id"] == 1 and body["total_length"] == 16
    assert body["values"] == b"\0\0\0\0\x01\0\0\0"


def test_write_several_then_read_members(client):
    client.ok(0x03, {"variables": [
        {"name": "IsCarry", "members": [{"offset": 0, "length": 1, "value": 1}]},
        {"name": "Speeds", "members": [{"offset": 4, "length": 4, "value": struct.unpack("<I", struct.pack("<f", 2.5))[0]}]}]})
    body = client.ok(0x02, {"value_id": 9, "variables": [
        {"name": "IsCarry", "members": [{"offset": 0, "length": 1}]},
        {"name": "Speeds", "members": [{"offset": 4, "length": 4}, {"offset": 0, "length": 2}]}]})
    v = body["values"]
    assert body["total_length"] == 8 + 12
    assert v[0] == 1 and struct.unpack("<f", v[4:8])[0] == 2.5 and len(v) == 12


def test_member_outside_the_variable_is_refused(client):
    assert client.code(0x03, {"variables": [{"name": "IsCarry", "members": [{"offset": 2, "length": 1, "value": 1}]}]}) == 0x01


def test_replacement_file(tmp_path, warehouse, make_client):
    from kctool.sim import SimConfig, Simulator

    f = tmp_path / "vars.json"
    f.write_text('{"variables": [{"name": "Door", "type": "U16", "value": 513}]}')
    c = make_client(Simulator(SimConfig(variables_path=f), site=warehouse))
    assert c.ok(0x01, {"name": "Door"})["value"].ljust(2, b"\0")[:2] == b"\x01\x02"
    assert c.code(0x01, {"name": "QR_ID"}) == 0x01


@pytest.mark.parametrize("text", ["{", '{"variables": 3}', '{"variables": [{"name": "x"}]}',
                                  '{"variables": [{"name": "x", "type": "U9"}]}',
                                  '{"variables": [{"name": "' + "n" * 17 + '", "type": "U8"}]}'])
def test_bad_variable_files(text):
    with pytest.raises(InputFileError):
        VariableTable.from_json(text, path="v.json")


def test_default_table_loads():
    t = VariableTable.load()
    assert t.get("QR_ID").value() == 1 and t.get("IsCarry").value() == 0
    assert t.get("TargetPose").size == 24
