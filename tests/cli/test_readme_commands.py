"""Every command in the README runs as written (issue 11 §4): each ```sh block is extracted and
its `kctool …` lines run, in README order, against the README's own `kctool sim` (on its default
ports 17800/17804; skipped, saying so, when they are taken). A block right after the marker
``<!-- readme-commands: not run (REASON) -->`` is skipped (installs, the GUI, site examples).

"Runs" means: no traceback, no usage error; the exit code is 0, or 4 (the controller's answer
was a failure exec code) where the line's comment says "exec" — a tutorial step may be refused
on purpose. A command with a literal "…" or "..." fails: it cannot be typed as it stands. No
command may address anything but this machine."""

from __future__ import annotations

import ipaddress
import os
import re
import shlex
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
README = REPO / "README.md"
MARKER = re.compile(r"<!--\s*readme-commands:\s*not run\s*\((?P<reason>[^)]*)\)\s*-->")
KCTOOL = Path(sys.executable).with_name("kctool.exe" if os.name == "nt" else "kctool")
pytestmark = pytest.mark.slow


def blocks(text: str) -> list[tuple[int, str | None, list[tuple[int, str, str]]]]:
    """(line of the fence, skip reason or None, [(line number, command, comment)])."""
    out, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        if lines[i].strip().startswith("```sh"):
            start = i
            j = i - 1
            while j >= 0 and not lines[j].strip():
                j -= 1
            m = MARKER.search(lines[j]) if j >= 0 else None
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith("```"):
                raw = lines[i]
                command, _, comment = raw.partition("  #")
                if raw.lstrip().startswith("#"):
                    command, comment = "", raw
                if command.strip():
                    body.append((i + 1, command.strip(), comment.strip()))
                i += 1
            out.append((start + 1, m.group("reason") if m else None, body))
        i += 1
    return out


def test_the_extractor_finds_the_command_line_section():
    found = [cmd for _line, reason, body in blocks(README.read_text(encoding="utf-8")) if reason is None
             for _n, cmd, _c in body]
    assert any(c.startswith("kctool sim") for c in found) and any(c.startswith("kctool send") for c in found)


def test_no_command_is_a_placeholder():
    for _fence, _reason, body in blocks(README.read_text(encoding="utf-8")):
        for n, cmd, _comment in body:
            assert "…" not in cmd and "..." not in cmd, f"README.md:{n}: {cmd!r} cannot be typed as it stands"


IPV4 = re.compile(r"(?<![\d.])(\d{1,3}(?:\.\d{1,3}){3})(?::\d+)?(?![\d.])")


def _loopback_only(n: int, argv: list[str]) -> None:
    """Never run a command that names an address off this machine (relay/replay targets,
    --host, --bind, listen addresses): such a block must carry the not-run marker."""
    for arg in argv:
        for addr in IPV4.findall(arg):
            assert ipaddress.ip_address(addr).is_loopback, \
                f"README.md:{n}: {addr} is not this machine; mark the block as not run"
    for flag in ("--host", "--bind"):
        if flag in argv:
            host = argv[argv.index(flag) + 1]
            try:
                ok = ipaddress.ip_address(socket.gethostbyname(host)).is_loopback
            except (OSError, ValueError):
                ok = False
            assert ok, f"README.md:{n}: {flag} {host} is not this machine; mark the block as not run"


def _ports_free(*ports: int) -> bool:
    for port in ports:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                return False
    return True


@pytest.mark.skipif(sys.platform == "win32", reason="the README's commands are POSIX shell lines")
def test_every_readme_command_runs_as_written(tmp_path):
    if not _ports_free(17800, 17804):
        pytest.skip("UDP 17800/17804 on 127.0.0.1 are taken (another simulator runs here); "
                    "the README's commands use the default ports")
    assert KCTOOL.is_file(), f"no kctool script beside {sys.executable}"
    (tmp_path / "kctool").symlink_to(REPO / "kctool", target_is_directory=True)  # README paths are repo-relative
    env = dict(os.environ, KCTOOL_LOG_DIR=str(tmp_path / "logs"), XDG_CONFIG_HOME=str(tmp_path / "config"),
               XDG_DATA_HOME=str(tmp_path / "data"), QT_QPA_PLATFORM="offscreen")
    sim = None
    ran = 0
    try:
        for _fence, reason, body in blocks(README.read_text(encoding="utf-8")):
            if reason is not None:
                continue
            for n, cmd, comment in body:
                argv = shlex.split(cmd)
                assert argv[0] == "kctool", f"README.md:{n}: {cmd!r}: only kctool commands are run here"
                _loopback_only(n, argv)
                argv[0] = str(KCTOOL)
                if argv[1:2] == ["sim"]:
                    assert sim is None, f"README.md:{n}: a second simulator"
                    sim = subprocess.Popen(argv, cwd=tmp_path, env=env, stdin=subprocess.DEVNULL,
                                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                    banner = sim.stdout.readline()
                    assert "17800" in banner, (n, banner, sim.stderr.read() if sim.poll() is not None else "")
                    ran += 1
                    continue
                p = subprocess.run(argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=240,
                                   stdin=subprocess.DEVNULL)
                allowed = {0, 4} if "exec" in comment else {0}
                where = f"README.md:{n}: {cmd}\n--- stdout\n{p.stdout[-2000:]}\n--- stderr\n{p.stderr[-2000:]}"
                assert "Traceback" not in p.stderr, where
                assert p.returncode in allowed, f"exit {p.returncode}: " + where
                ran += 1
    finally:
        if sim is not None:
            sim.send_signal(signal.SIGINT)
            try:
                sim.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                sim.kill()
    assert ran >= 10 and sim is not None
