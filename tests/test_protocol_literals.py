"""No exec code, choice code, limit or navigation rule is typed outside kctool/protocol.

The protocol's code tables, limits and navigation semantics are declared once, with the
commands (`kctool.protocol`: `ExecCode`, `NavOperation`, `QrControl`, `Limits`, `Navigation` …).
This test reads every other module's code (comments and strings stripped with `tokenize`) and
fails on the shapes re-typing takes:

- an exec code written as a number: ``CONFLICT = 0x80``, ``exec_code == 0``, ``errcode != 1``;
- a task / subscription limit as a number (30, 2048, 20, 1392 segments, 8 slots, 126 point slots,
  64-byte names) in the modules that apply those limits;
- a control / operation / status code table typed again: ``range(8)`` of operations, a set or
  tuple of small codes assigned to a constant, ``= 0x00, 0x01, …`` code lists;

`ALLOWED` lists, with the reason, the few places where such a literal is not a protocol fact.
"""

from __future__ import annotations

import io
import re
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "kctool"

#: (path relative to kctool/, text on the line) -> why it is not a protocol fact
ALLOWED: dict[tuple[str, str], str] = {
    ("sim/handlers/dispatch.py", "MAX_POINTS, MAX_PATHS, MAX_EVENTS, MAX_ACTIONS = 16, 16, 4, 8"):
        "the simulator's own caps so that its 0xAF reply fits 512 bytes (not a spec limit)",
    ("sim/faults.py", "b[i] ^= 1 << self._rng.randrange(8)"): "bit positions in a byte",
    ("maps/geometry.py", "LINE, BEZIER, ARC = 0, 1, 2"): "curve types of the map file format, not of UDP 2.0",
    ("presets/validate.py",
     "def check_with_codec(command: Command, body: dict, dropped: list[Dropped], limit: int = 64) -> dict:"):
        "how many codec problems a preset report lists",
}

EXEC_NAME = r"(?!EXIT_)\w*(CONFLICT|FAILED|WRONG_AUTH|TOO_MANY|MISMATCH|TOO_LONG|BAD_HEADER|BAD_LENGTH|WRONG_SERVICE|WRONG_COMMAND)\w*"
RULES = [
    ("exec code constant", re.compile(rf"^\s*{EXEC_NAME}\s*=\s*(0x[0-9A-Fa-f]+|\d+)\s*$")),
    ("exec code compared with a number", re.compile(r"\b(exec_code|errcode|exec)\b\s*(==|!=)\s*(0x[0-9A-Fa-f]+|\d+)\b")),
    ("exec code compared with a number", re.compile(r"\b(0x[0-9A-Fa-f]+|\d+)\s*(==|!=)\s*\w*exec_code\b")),
    # (column / row / page indices of a view are not protocol codes)
    ("code table as range()", re.compile(r"^\s*(?!(COL|ROW|TAB|PAGE)_)[A-Z_]+(\s*,\s*[A-Z_]+)*\s*=\s*range\(\d+\)\s*$")),
    # small codes (0..15) listed for names: a choices table typed again (command codes are names)
    ("code list typed again", re.compile(r"^\s*[A-Z_]+(\s*,\s*[A-Z_]+)+\s*=\s*(0x0?[0-9A-Fa-f]|1[0-5]|[0-9])"
                                         r"(\s*,\s*(0x0?[0-9A-Fa-f]|1[0-5]|[0-9]))+\s*$")),
    ("code set typed again", re.compile(r"^\s*[A-Z_]+(\s*,\s*[A-Z_]+)*\s*=\s*\{\s*\d+\s*(,\s*\d+\s*)+\}")),
]
#: modules that apply task / subscription / reply limits: no bare limit numbers there
LIMIT_MODULES = ("tasks/", "presets/", "sim/handlers/", "sim/tasks/", "session/", "sim/subscriptions.py")
LIMIT_NUMBERS = {"30", "2048", "20", "1392", "126", "64", "8"}


def _code_lines(path: Path) -> dict[int, str]:
    """Line number -> the line with comments and string literals blanked."""
    src = path.read_text(encoding="utf-8")
    lines = src.splitlines()
    out = {i + 1: line for i, line in enumerate(lines)}
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(src).readline))
    except (tokenize.TokenError, SyntaxError):  # pragma: no cover - the suite imports every module
        return out
    for tok in reversed(tokens):
        if tok.type in (tokenize.COMMENT, tokenize.STRING) or tok.type == getattr(tokenize, "FSTRING_MIDDLE", -1):
            (r0, c0), (r1, c1) = tok.start, tok.end
            if r0 == r1:
                line = out[r0]
                out[r0] = line[:c0] + " " * (c1 - c0) + line[c1:]
            else:
                out[r0] = out[r0][:c0]
                for r in range(r0 + 1, r1):
                    out[r] = ""
                out[r1] = " " * c1 + out[r1][c1:]
    return out


def _numbers(line: str) -> set[str]:
    found = set()
    for tok in re.finditer(r"(?<![\w.])(0x[0-9A-Fa-f]+|\d+(\.\d+)?)(?![\w.])", line):
        text = tok.group(1)
        if text.startswith("0x") or "." in text:
            continue
        found.add(text)
    return found


#: a control / operation / action code written as a number in a request body
BODY_CODE = re.compile(r"[\"'](control|operation|action_type|navigation_mode|mode)[\"']\s*:\s*(0x[0-9A-Fa-f]+|\d+)\b")


def violations() -> list[str]:
    out = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel.startswith("protocol/"):
            continue
        raw = path.read_text(encoding="utf-8").splitlines()
        for no, line in _code_lines(path).items():
            for m in BODY_CODE.finditer(raw[no - 1] if no <= len(raw) else ""):
                if line[m.start(2):m.end(2)] == m.group(2):  # the number is code, not inside a string
                    out.append(f"{rel}:{no}: body code as a number: {raw[no - 1].strip()}")
            key = (rel, line.strip())
            if key in ALLOWED or not line.strip():
                continue
            for what, rx in RULES:
                if rx.search(line):
                    out.append(f"{rel}:{no}: {what}: {line.strip()}")
            if rel.startswith(LIMIT_MODULES):
                hits = _numbers(line) & LIMIT_NUMBERS
                if hits and not re.search(r"\b(round|sleep|timeout|interval|hold|HOLD|_S\b)", line):
                    out.append(f"{rel}:{no}: limit {sorted(hits)} typed again: {line.strip()}")
    return out


def test_no_protocol_literals_outside_the_protocol():
    found = violations()
    assert not found, "declare these in kctool/protocol (or allow-list with a reason):\n" + "\n".join(found)


@pytest.mark.parametrize("line, bad", [
    ("CONFLICT = 0x80", True),
    ("FAILED_CODE = 1", True),
    ("if packet.exec_code == 0:", True),
    ("START, CANCEL, PAUSE = range(3)", True),
    ("QR_DONE, QR_RUNNING = 0x00, 0x01", True),
    ("NAV_STARTS, NAV_ENDS = {0, 3, 4, 6}, {1, 7}", True),
    ("CONFLICT = ExecCode.CONFLICT", False),
    ("if packet.exec_code == ExecCode.OK:", False),
])
def test_the_rules_catch_what_they_name(line, bad):
    assert any(rx.search(line) for _, rx in RULES) is bad


def test_body_codes_are_caught():
    assert BODY_CODE.search('return (0xF0, {"control": 3})')
    assert not BODY_CODE.search('return (0xF0, {"control": int(QrControl.START)})')
