"""Run tshark with the generated dissector and compare its fields with kctool's decode (test helper)."""

from __future__ import annotations

import json
import shutil
import subprocess
from collections import defaultdict
from pathlib import Path

from kctool.dissector import expected_fields, same_value, tshark_fields

TSHARK = shutil.which("tshark")


def tshark_json(lua: Path, capture: Path, port: int | None = None) -> list[dict]:
    cmd = [TSHARK, "-X", f"lua_script:{lua}", "-r", str(capture), "-T", "json", "--no-duplicate-keys"]
    if port is not None:  # captures on other ports: the heuristic finds them; decode-as makes it sure
        cmd += ["-d", f"udp.port=={port},kctool"]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    assert out.returncode == 0, out.stderr
    assert "Lua: Error" not in out.stderr and "lua_script" not in out.stderr, out.stderr
    return json.loads(out.stdout)


def compare(packets: list[dict], records) -> tuple[list[str], int]:
    """Mismatches (as readable lines) and the number of fields compared."""
    problems: list[str] = []
    compared = 0
    for rec in records:
        pk = packets[rec.index - 1]  # the frame kctool read this record from
        layer = pk["_source"]["layers"].get("kctool")
        if layer is None:
            problems.append(f"frame {rec.index}: tshark did not dissect it as kctool")
            continue
        want, got = defaultdict(list), defaultdict(list)
        for k, v in expected_fields(rec.packet):
            want[k].append(v)
        for k, v in tshark_fields(layer):
            got[k].append(v)
        for k in sorted(set(want) | set(got)):
            w, g = want[k], got[k]
            compared += len(w)
            if len(w) != len(g):
                problems.append(f"frame {rec.index} {k}: kctool {len(w)} value(s) {w[:3]}, tshark {len(g)} {g[:3]}")
            else:
                problems += [f"frame {rec.index} {k}: kctool {a!r}, tshark {b!r}"
                             for a, b in zip(w, g) if not same_value(a, b)]
    return problems, compared
