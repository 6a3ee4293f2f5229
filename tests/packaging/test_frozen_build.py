"""The one-folder build (issue 11 §2): `python packaging/build.py` builds dist/kctool with
`kctool` and `kctool-cli`, within the 200 MB goal, and its smoke test passes (`--version`, a
spec example decoded, `sim` answering `send 0x17`, the GUI offscreen to its first paint with the
demo map and Chinese, portable mode). About 1.5 minutes on 2 CPUs; needs the build extra
(`pip install -e '.[build]'`, which .ci/run installs) and skips without it."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow


def test_build_folder_within_goal_and_smoke_test_passes(tmp_path):
    pytest.importorskip("PyInstaller", reason="the build extra is not installed: pip install -e '.[build]'")
    p = subprocess.run([sys.executable, str(REPO / "packaging" / "build.py"), "--dist", str(tmp_path / "dist"),
                        "--work", str(tmp_path / "work")], cwd=REPO, capture_output=True, text=True, timeout=1200)
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-6000:]
    folder = tmp_path / "dist" / "kctool"
    exe = ".exe" if sys.platform == "win32" else ""
    assert (folder / f"kctool{exe}").is_file() and (folder / f"kctool-cli{exe}").is_file()
    size = re.search(r"([\d.]+) MB unpacked \((within|OVER) the 200 MB goal\)", out)
    assert size and size.group(2) == "within", out[-3000:]
    assert "smoke test: PASS" in out and "FAIL" not in p.stdout, out[-6000:]
    translations = {q.name for q in folder.rglob("*.qm")}
    assert {"qtbase_zh_CN.qm", "kctool_zh_CN.qm"} <= translations
    assert not [q for q in translations if q.startswith("qt") and not q.endswith(("_zh_CN.qm", "_en.qm"))]
