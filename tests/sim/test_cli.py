"""`kctool sim` from the command line: banner, serving, Ctrl+C → exit 0."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from kctool import protocol as p
from kctool.cli import build_parser
from kctool.cli.sim_cmd import parse_auth
from kctool.errors import LocalProtocolError

REPO = Path(__file__).resolve().parents[2]


def test_parse_auth():
    assert parse_auth(None) == p.SPEC_AUTH_CODE
    assert parse_auth("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f") == p.SPEC_AUTH_CODE
    with pytest.raises(LocalProtocolError):
        parse_auth("89dc")
    with pytest.raises(LocalProtocolError):
        parse_auth("zz" * 16)


def test_parser_defaults():
    args = build_parser().parse_args(["sim"])
    assert args.port is None and args.bind == "127.0.0.1" and args.robots == 1 and args.time_scale == 1.0


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT delivery to a child differs on Windows")
def test_sim_serves_and_exits_cleanly_on_ctrl_c():
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-m", "kctool", "sim", "--port", "0", "--port", "0", "--no-prompt",
                             "--ready", "--drop", "0"], cwd=REPO, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        banner = proc.stdout.readline()
        ports = [int(x) for x in re.findall(r"127\.0\.0\.1:(\d+)", banner)]
        assert len(ports) == 2, banner
        assert "demo-warehouse" in banner
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.settimeout(3)
            for port in ports:
                s.sendto(p.encode_request(0x17, sequence=3), ("127.0.0.1", port))
                pk = p.decode(s.recvfrom(65535)[0])
                assert pk.exec_code == 0 and pk.body["mode"] == 1
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err
    assert "Traceback" not in err and "simulator stopped" in out


def test_bad_map_is_a_user_error(tmp_path, capsys):
    from kctool.cli import main

    bad = tmp_path / "bad.xmap"
    bad.write_text("<MAP>")
    assert main(["sim", "--map", str(bad), "--port", "0", "--no-prompt"]) == 2
    assert "error" in capsys.readouterr().err


def _start_sim(*args: str):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-m", "kctool", "sim", "--port", "0", "--no-prompt", *args],
                            cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    banner = proc.stdout.readline()
    ports = [int(x) for x in re.findall(r"127\.0\.0\.1:(\d+)", banner)]
    assert ports, banner
    return proc, ports[0], banner


def _kctool(*args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-m", "kctool", *args], cwd=REPO, env=env, capture_output=True,
                          text=True, timeout=60)


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT delivery to a child differs on Windows")
def test_field_client_flow_any_auth_csv_variables_and_unknown_write_exit_code():
    from kctool.resources import resource_path

    csv_path = resource_path("sim", "field-variables.csv")
    proc, port, banner = _start_sim("--ready", "--accept-any-auth", "--variables", str(csv_path))
    try:
        assert "auth any" in banner and "relocated, confirmed, automatic" in banner
        code = "00112233445566778899aabbccddeeff"
        st = _kctool("send", "0x17", "--port", str(port), "--auth", code, "--json")
        assert st.returncode == 0, st.stdout + st.stderr
        ok = _kctool("send", "0x00", "--port", str(port), "--auth", code, "-y",
                     "--set", "name=Screen.ForkUp", "--set", "value=01")
        assert ok.returncode == 0, ok.stdout + ok.stderr
        zero = _kctool("send", "0x01", "--port", str(port), "--auth", code, "--set", "name=B2GW", "--json")
        assert zero.returncode == 0 and '"value": "00"' in zero.stdout, zero.stdout
        bad = _kctool("send", "0x00", "--port", str(port), "--auth", code, "-y",
                      "--set", "name=Screen.Nope", "--set", "value=01")
        assert bad.returncode == 4, bad.stdout + bad.stderr
        assert "0x01" in bad.stdout and "success" not in bad.stdout.lower()
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=10)
    assert code in err and "--accept-any-auth" in err  # the log reports the code it saw
    assert "Traceback" not in err
