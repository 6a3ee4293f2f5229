"""`kctool decode`, `encode`, `commands` from the user's side."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from kctool import protocol as p
from kctool.cli import main

F2_REPLY = ("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 f2 00 00 00 14 00 00 0a 00 08 07 "
            "0a 00 00 00 00 00 00 00 00 00 00 00 0a 00 00 00")


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_commands_lists_all_31(capsys):
    code, out, _ = run(capsys, "commands", "--json")
    listed = json.loads(out)
    assert code == 0 and len(listed) == 31
    f5 = next(c for c in listed if c["code"] == 0xF5)
    seg = next(f for f in f5["request"]["fields"] if f["name"] == "segments")
    heading = next(f for f in seg["element"]["fields"] if f["name"] == "heading")
    assert heading["range"] == [0, 3599] and heading["unit"] == "0.1°" and heading["label_zh"]
    code, out, _ = run(capsys, "commands")
    assert "31 commands" in out and "0xAE" in out


def test_decode_json_has_header_body_diagnostics(capsys):
    code, out, _ = run(capsys, "decode", "--json", F2_REPLY)
    doc = json.loads(out)
    assert code == 0
    assert set(doc) >= {"header", "body", "diagnostics"}
    assert doc["body"]["run_status"] == {"code": 10, "label": "idle"}
    assert doc["body"]["heading"] == 1800
    assert [d["code"] for d in doc["diagnostics"]] == ["big-endian-length"]


def test_decode_strict_fails_on_warnings(capsys):
    code, _, _ = run(capsys, "decode", "--strict", F2_REPLY)
    assert code == 1


def test_decode_reads_stdin_and_explains(capsys, monkeypatch):
    import io
    monkeypatch.setattr(sys, "stdin", io.StringIO(F2_REPLY.replace(" ", "\n")))
    code, out, _ = run(capsys, "decode", "--explain", "-")
    assert code == 0
    assert "0x001E     2  08 07" in out and "heading" in out


def test_decode_bad_hex_is_one_clear_line(capsys):
    code, out, err = run(capsys, "decode", "12 3g")
    assert code == 2 and "'g' is not a hex digit" in err and "Traceback" not in err


def test_encode_from_defaults_every_command(capsys):
    for cmd in p.REGISTRY:
        code, out, _ = run(capsys, "encode", cmd.hex)
        assert code == 0
        data = bytes.fromhex(out)
        assert data == p.encode_request(cmd)


def test_encode_with_set_values(capsys):
    code, out, _ = run(capsys, "encode", "long_qr_task", "--set", "total_segments=2",
                       "--set", "segments[0].end_tag_id=12", "--set", "segments[1].speed=50",
                       "--set", "segments[1].rotation_limit=clockwise", "--seq", "9")
    assert code == 0
    pk = p.decode(bytes.fromhex(out))
    assert pk.header["sequence"] == 9
    assert pk.body["segment_count"] == 2
    assert pk.body["segments"][0]["end_tag_id"] == 12
    assert pk.body["segments"][1]["speed"] == 50 and pk.body["segments"][1]["rotation_limit"] == 1


def test_encode_refuses_out_of_range_naming_field_and_range(capsys):
    code, _, err = run(capsys, "encode", "0xF5", "--set", "segments[0].heading=4000")
    assert code == 2 and "segments[0].heading" in err and "4000" in err and "0..3599" in err


def test_encode_from_json_round_trips_decode_output(capsys, tmp_path):
    data = p.encode_request(0xAE, {"points": [{"point_id": 3, "actions": [
        {"action_type": 0x12, "params": {"height": 0.5, "move": 1}}]}], "paths": [{"path_id": 9}]}, sequence=4)
    code, out, _ = run(capsys, "decode", "--json", data.hex())
    path = tmp_path / "order.json"
    path.write_text(out)
    code, out, _ = run(capsys, "encode", "0xAE", "--from-json", str(path), "--seq", "4")
    assert bytes.fromhex(out) == data


def test_encode_from_bad_json_names_the_line(capsys, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{\n  "mode": 1,\n  oops\n}')
    code, _, err = run(capsys, "encode", "0x11", "--from-json", str(path))
    assert code == 2 and f"{path}:3" in err


def test_python_dash_m_kctool_works():
    r = subprocess.run([sys.executable, "-m", "kctool", "encode", "0x17"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0 and bytes.fromhex(r.stdout) == p.encode_request(0x17)


def test_cli_imports_no_qt():
    r = subprocess.run([sys.executable, "-c", "import sys, kctool.cli, kctool.cli.protocol_cmds, "
                        "kctool.cli.session_cmds; print(any(m.startswith('PySide6') for m in sys.modules))"],
                       capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "False", r.stderr


@pytest.mark.parametrize("argv", [["encode", "0x99"], ["encode", "bogus_command"]])
def test_unknown_command_is_explained(capsys, argv):
    code, _, err = run(capsys, *argv)
    assert code == 2 and "kctool commands" in err


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the display check is for X11/Wayland")
def test_bare_kctool_without_a_display_says_so_instead_of_aborting():
    import os

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    r = subprocess.run([sys.executable, "-m", "kctool"], capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode == 2 and "no display" in r.stderr and "Traceback" not in r.stderr
