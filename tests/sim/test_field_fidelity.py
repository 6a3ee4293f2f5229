"""Issue 12 in the core: what field clients need from the simulator (192-byte 0x17, any auth
code, field-style variables from a file, --ready as a relocated and confirmed vehicle)."""

from __future__ import annotations

import json
import logging
import struct

import pytest

from kctool import protocol as p
from kctool.errors import InputFileError
from kctool.protocol.header import ExecCode
from kctool.resources import resource_path
from kctool.sim import SimConfig, Simulator
from kctool.sim.control import execute
from kctool.sim.variables import VariableTable

FIELD_CODE = bytes.fromhex("0123456789abcdeffedcba9876543210")


# -- 0x17 at 192 ------------------------------------------------------------------------------

def test_run_status_reply_is_192_data_bytes_with_zero_padding(client):
    raw = client.send_raw(p.encode_request(0x17, sequence=9))[0]
    assert len(raw) == 28 + 192 and int.from_bytes(raw[0x18:0x1A], "little") == 192
    assert raw[28 + 188:] == bytes(4)
    pk = p.decode(raw)
    assert pk.ok and pk.diagnostics == [] and "trailing" not in pk.body


def test_reserved_bytes_of_every_reply_are_zero(client):
    """Field clients that read the exec code at 0x1A must see zero there."""
    for cmd in p.REGISTRY:
        if cmd.request is not None:
            continue
        raw = client.send_raw(p.encode_request(cmd.code, sequence=1))[0]
        assert raw[0x17] == 0 and raw[0x1A:0x1C] == b"\0\0", cmd.hex
        pk = p.decode(raw)
        assert not [d for d in pk.diagnostics if d.code == "reserved-nonzero"], (cmd.hex, pk.diagnostics)


# -- auth codes -------------------------------------------------------------------------------

def test_a_wrong_auth_code_is_0xff_and_logged_once(warehouse, make_client, caplog):
    c = make_client(Simulator(SimConfig(ready=True), site=warehouse))
    with caplog.at_level(logging.WARNING, logger="kctool.sim"):
        assert c.code(0x17, auth_code=FIELD_CODE) == ExecCode.AUTH
        assert c.code(0x17, auth_code=FIELD_CODE) == ExecCode.AUTH
    hits = [r for r in caplog.records if FIELD_CODE.hex() in r.getMessage()]
    assert len(hits) == 1 and "refused" in hits[0].getMessage()


def test_auth_option_sets_the_code_the_simulator_accepts(warehouse, make_client):
    c = make_client(Simulator(SimConfig(ready=True, auth_code=FIELD_CODE), site=warehouse))
    pk = c.ask(0x17, auth_code=FIELD_CODE)
    assert pk.exec_code == 0 and pk.header["auth_code"] == FIELD_CODE
    assert c.code(0x17) == ExecCode.AUTH  # the spec's example code is now the wrong one


def test_accept_any_auth_answers_every_code_with_it_and_reports_them(warehouse, make_client, caplog):
    sim = Simulator(SimConfig(ready=True, accept_any_auth=True), site=warehouse)
    c = make_client(sim)
    other = bytes(range(16))
    with caplog.at_level(logging.WARNING, logger="kctool.sim"):
        for code in (FIELD_CODE, other, FIELD_CODE):
            pk = c.ask(0x17, auth_code=code)
            assert pk.exec_code == 0 and pk.ok and pk.header["auth_code"] == code
        # error replies repeat the request's code too
        pk = c.ask(0x01, {"name": "NoSuchVariable"}, auth_code=other)
        assert pk.exec_code == ExecCode.FAILED and pk.header["auth_code"] == other
    status = execute(sim, "status")
    assert "auth=any" in status and f"{FIELD_CODE.hex()}x2" in status and f"{other.hex()}x2" in status
    logged = " ".join(r.getMessage() for r in caplog.records)
    assert FIELD_CODE.hex() in logged and other.hex() in logged and "--accept-any-auth" in logged


# -- variables --------------------------------------------------------------------------------

@pytest.fixture
def field_sim(warehouse):
    table = VariableTable.load(resource_path("sim", "field-variables.csv"))
    return Simulator(SimConfig(ready=True), site=warehouse, variables=table)


def test_sample_files_in_both_formats_declare_the_same_table():
    csv_t = VariableTable.load(resource_path("sim", "field-variables.csv"))
    json_t = VariableTable.load(resource_path("sim", "field-variables.json"))
    assert [(v.name, v.type, bytes(v.data)) for v in csv_t] == [(v.name, v.type, bytes(v.data)) for v in json_t]
    names = [v.name for v in csv_t]
    assert "Screen.ForkUp" in names and "Button.TopLimit" in names and "B2GW" in names


def test_field_names_read_padded_and_write_short(field_sim, make_client):
    c = make_client(field_sim)
    # a one-byte flag declared in 4 bytes: read back as its 4 bytes, zero shown as the zero byte
    assert c.ok(0x01, {"name": "Screen.ForkUp"})["value"] == b"\0"
    # written short: 17 data bytes (name + one value byte), as field clients send
    req = p.build_datagram(0x00, p.REQUEST, b"Screen.ForkUp".ljust(16, b"\0") + b"\x01", sequence=5)
    out = p.decode(c.send_raw(req)[0])
    assert out.exec_code == 0
    assert field_sim.vehicle.variables.read("Screen.ForkUp") == b"\x01\0\0\0"
    # written padded to the declared size
    c.ok(0x00, {"name": "B2GW", "value": struct.pack("<I", 77)})
    assert c.ok(0x02, {"value_id": 1, "variables": [
        {"name": "B2GW", "members": [{"offset": 0, "length": 4}]},
        {"name": "Screen.ForkUp", "members": [{"offset": 0, "length": 1}]}]})["values"] == \
        struct.pack("<I", 77) + b"\x01\0\0\0"
    c.ok(0x03, {"variables": [{"name": "Button.TopLimit", "members": [{"offset": 0, "length": 1, "value": 1}]}]})
    assert field_sim.vehicle.variables.get("Button.TopLimit").value() is True


def test_unknown_variable_write_is_exec_01_and_changes_nothing(field_sim, make_client):
    c = make_client(field_sim)
    before = [(v.name, bytes(v.data)) for v in field_sim.vehicle.variables]
    assert c.code(0x00, {"name": "Screen.Nope", "value": b"\1"}) == ExecCode.FAILED
    assert c.code(0x03, {"variables": [
        {"name": "B2GW", "members": [{"offset": 0, "length": 1, "value": 9}]},
        {"name": "Screen.Nope", "members": [{"offset": 0, "length": 1, "value": 1}]}]}) == ExecCode.FAILED
    assert [(v.name, bytes(v.data)) for v in field_sim.vehicle.variables] == before


def test_zero_valued_variable_decodes_as_the_zero_byte_not_empty(field_sim, make_client):
    from kctool.protocol import jsonify
    from kctool.protocol.explain import rows
    from kctool.protocol.schema import schema_of

    c = make_client(field_sim)
    raw = c.send_raw(p.encode_request(0x01, {"name": "B2GW"}, sequence=3))[0]
    pk = p.decode(raw)
    assert pk.body["value"] == b"\0"
    row = next(r for r in rows(pk) if r.path == "body.value")
    assert row.value == "00" and "(empty)" not in row.value
    assert jsonify.struct_to_json(schema_of(pk.command.reply), pk.body)["value"] == "00"


def _write(tmp_path, name: str, text: str):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_a_csv_error_names_the_line_its_row_starts_on(tmp_path):
    """A quoted cell may span lines: the row after it is found on its file line, not its row count."""
    text = 'name,type,size,value\n# a comment\nA,STRING[16],,"two\nlines"\nB,U99,,0\n'
    with pytest.raises(InputFileError) as e:
        VariableTable.load(_write(tmp_path, "m.csv", text))
    assert ":5:" in str(e.value) and "U99" in str(e.value)
    huge = _write(tmp_path, "h.csv", "name,type,size,value\nA,U8,,1\nB,U8,,\"" + "x" * 200_000 + '"\n')
    with pytest.raises(InputFileError) as e:
        VariableTable.load(huge)
    assert f"{huge}:3: not a CSV table: field larger than field limit" in str(e.value)


def test_csv_and_json_errors_name_file_and_line(tmp_path):
    bad = _write(tmp_path, "v.csv", "name,type,size,value\nA,U8,,1\nB,U99,,0\n")
    with pytest.raises(InputFileError) as e:
        VariableTable.load(bad)
    assert f"{bad}:3:" in str(e.value) and "U99" in str(e.value)
    small = _write(tmp_path, "s.csv", "name,type,size,value\nA,U32,2,1\n")
    with pytest.raises(InputFileError, match="size 2"):
        VariableTable.load(small)
    long = _write(tmp_path, "l.csv", "name,type\nButton.BottomLimit,U8\n")
    with pytest.raises(InputFileError, match="16 bytes"):
        VariableTable.load(long)
    twice = _write(tmp_path, "t.json", json.dumps({"variables": [{"name": "A", "type": "U8"},
                                                                 {"name": "A", "type": "U8"}]}))
    with pytest.raises(InputFileError, match="twice"):
        VariableTable.load(twice)
    with pytest.raises(InputFileError, match="header"):
        VariableTable.load(_write(tmp_path, "h.csv", "a,b\n1,2\n"))


def test_csv_values_and_sizes(tmp_path):
    path = _write(tmp_path, "v.csv", "\ufeffname,type,size,value\n# comment\nF,FLOAT,,0.5\nS,STRING,6,hi\n"
                                     "Arr,U16[3],,\"[1, 2]\"\nFlag,BOOL,4,true\nZ,S32,,\n")
    t = VariableTable.load(path)
    assert t.get("F").value() == 0.5 and t.get("S").size == 6 and t.get("S").value() == "hi"
    assert t.get("Arr").value() == [1, 2, 0] and t.get("Flag").size == 4 and t.get("Flag").value() is True
    assert t.get("Z").value() == 0 and t.read("Z") == b"\0\0\0\0"


# -- --ready ----------------------------------------------------------------------------------

REPORTED_0x17 = ("mode", "localisation_state", "localisation_method", "confidence", "task_status", "blocked")


def _reported(c) -> tuple[dict, dict, dict]:
    st = c.ok(0x17)
    agv = c.ok(0xAF)
    return ({k: st[k] for k in REPORTED_0x17},
            {k: agv["running"][k] for k in ("work_mode", "agv_state")},
            {"confidence": agv["location"]["confidence"]})


def test_ready_is_the_state_after_relocating_and_confirming(warehouse, make_client):
    """--ready reports through 0x17 and 0xAF exactly what a vehicle reports after 0x11 manual →
    0x14 relocate → (locating, then done) → 0x1F confirm → 0x11 automatic."""
    ready = make_client(Simulator(SimConfig(ready=True), site=warehouse))
    cold = make_client(Simulator(SimConfig(), site=warehouse))
    assert cold.ok(0x17)["mode"] == 0
    cold.ok(0x11, {"mode": 0})
    x, y, a = cold.sim.vehicle.pose
    cold.ok(0x14, {"x": x, "y": y, "angle": a})
    assert cold.ok(0x17)["localisation_state"] == 2  # locating
    cold.advance(2.0)
    cold.ok(0x1F)
    cold.ok(0x11, {"mode": 1})
    assert _reported(ready) == _reported(cold)
    st, running, loc = _reported(ready)
    assert st["mode"] == 1 and st["localisation_state"] == 3 and running == {"work_mode": 3, "agv_state": 0}
    assert loc["confidence"] == 98
    # and it navigates at once
    assert ready.code(0x16, {"operation": 0, "point_id": "2"}) == 0


def test_ready_control_command_gives_the_same_state(warehouse, make_client):
    a = make_client(Simulator(SimConfig(ready=True), site=warehouse))
    b = make_client(Simulator(SimConfig(), site=warehouse))
    assert "relocated, confirmed, automatic" in execute(b.sim, "ready")
    assert _reported(a) == _reported(b)
