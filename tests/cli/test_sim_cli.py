"""`kctool sim` edges (issue 11 §4): stops on SIGINT even when started with SIGINT ignored,
runs without a prompt (and says so) when stdin is closed or a background job's terminal, and
-v logs every accepted request with its reply's exec code."""

from __future__ import annotations

import os
import re
import select
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from kctool import protocol as p

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals and terminals")


def sim_cmd(*extra: str) -> list[str]:
    return [sys.executable, "-m", "kctool", "sim", "--port", "0", "--ready", *extra]


def env(tmp_path) -> dict:
    return dict(os.environ, PYTHONPATH=str(REPO), KCTOOL_LOG_DIR=str(tmp_path / "logs"))


def ask(port: int, command: int, body: dict | None = None) -> p.Packet:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.settimeout(3)
        s.sendto(p.encode_request(command, body or {}, sequence=5), ("127.0.0.1", port))
        return p.decode(s.recvfrom(65535)[0])


def banner_port(line: str) -> int:
    ports = re.findall(r"127\.0\.0\.1:(\d+)", line)
    assert ports, line
    return int(ports[0])


def stop(proc: subprocess.Popen, sig=signal.SIGINT) -> tuple[str, str]:
    proc.send_signal(sig)
    try:
        return proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()


def test_ctrl_c_stops_a_sim_started_with_sigint_ignored(tmp_path):
    """nohup, CI runners and `cmd &` in scripts start children with SIGINT ignored."""
    proc = subprocess.Popen(sim_cmd(), cwd=tmp_path, env=env(tmp_path), stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    try:
        port = banner_port(proc.stdout.readline())
        assert ask(port, 0x17).exec_code == 0
    finally:
        out, err = stop(proc)
    assert proc.returncode == 0, err
    assert "simulator stopped" in out and "Traceback" not in err


def test_closed_stdin_runs_without_prompt_and_says_so(tmp_path):
    proc = subprocess.Popen(sim_cmd(), cwd=tmp_path, env=env(tmp_path), stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        proc.stdout.readline()
        note = proc.stdout.readline()
    finally:
        out, _err = stop(proc, signal.SIGTERM)
    assert note.startswith("no control prompt:") and f"kill -INT {proc.pid}" in note
    assert "sim>" not in out and "simulator stopped" in out


def test_piped_stdin_is_read_as_control_commands(tmp_path):
    proc = subprocess.Popen(sim_cmd(), cwd=tmp_path, env=env(tmp_path), stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        proc.stdout.readline()
        assert "not a terminal: no prompt" in proc.stdout.readline()
        proc.stdin.write("help\n")
        proc.stdin.flush()
        assert proc.stdout.readline().strip()  # the control help answers
    finally:
        out, _err = stop(proc)
    assert "sim>" not in out


def test_a_background_job_on_a_terminal_is_not_stopped_by_the_prompt(tmp_path):
    """`kctool sim &` in an interactive shell: the terminal belongs to the shell's foreground
    group; reading it would stop the job ("Stopped (tty input)"). A pseudo-terminal plays the
    shell: its session leader is the foreground group, the sim runs in a group of its own."""
    import pty

    script = (f"import subprocess, sys; p = subprocess.Popen({sim_cmd()!r}, process_group=0); "
              "sys.exit(p.wait())")
    pid, fd = pty.fork()
    if pid == 0:  # the "shell": session leader with the pty as its controlling terminal
        os.environ.update(env(tmp_path))
        os.execv(sys.executable, [sys.executable, "-c", script])
    text = ""
    try:
        deadline = time.monotonic() + 20
        while "no control prompt" not in text or "\n" not in text.split("no control prompt", 1)[1]:
            assert time.monotonic() < deadline, text
            if select.select([fd], [], [], 0.5)[0]:
                text += os.read(fd, 4096).decode(errors="replace")
        assert "terminal of another process group" in text and "sim>" not in text
        port = banner_port(text)
        assert ask(port, 0x17).exec_code == 0  # serving, not stopped
        sim_pid = int(re.search(r"kill -INT (\d+)", text).group(1))
        os.kill(sim_pid, signal.SIGINT)
        _, status = os.waitpid(pid, 0)
        while select.select([fd], [], [], 0.2)[0]:
            try:
                text += os.read(fd, 4096).decode(errors="replace")
            except OSError:
                break
    finally:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.close(fd)
    assert os.waitstatus_to_exitcode(status) == 0, text
    assert "simulator stopped" in text


def test_verbose_logs_every_accepted_request_and_its_exec_code(tmp_path):
    proc = subprocess.Popen(sim_cmd("-v", "--no-prompt"), cwd=tmp_path, env=env(tmp_path),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        port = banner_port(proc.stdout.readline())
        assert ask(port, 0x17).exec_code == 0
        refused = ask(port, 0x14, {"x": 1.0})  # relocation in automatic mode: a handler-level 0x80
        assert refused.exec_code == 0x80
    finally:
        _out, err = stop(proc)
    assert re.search(r"0x17 seq=5 from .*accepted, reply exec 0x00", err), err
    assert re.search(r"0x14 seq=5 from .*accepted, reply exec 0x80", err), err


def test_without_verbose_the_console_stays_quiet_but_the_log_file_records(tmp_path):
    proc = subprocess.Popen(sim_cmd("--no-prompt"), cwd=tmp_path, env=env(tmp_path),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        port = banner_port(proc.stdout.readline())
        assert ask(port, 0x17).exec_code == 0
    finally:
        _out, err = stop(proc)
    assert "reply exec" not in err, err
    log = (tmp_path / "logs" / "kctool.log").read_text(encoding="utf-8")
    assert "0x17 seq=5" in log and "accepted, reply exec 0x00" in log


def test_sim_serves_a_bundled_map_by_name(tmp_path):
    proc = subprocess.Popen(sim_cmd("--map", "demo:qr", "--no-prompt"), cwd=tmp_path, env=env(tmp_path),
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        banner = proc.stdout.readline()
    finally:
        stop(proc)
    assert "map 'demo-qr'" in banner, banner
    from kctool.cli import main

    assert main(["sim", "--map", "demo:nowhere", "--port", "0", "--no-prompt"]) == 2
