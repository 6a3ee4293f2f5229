"""Build the one-folder release: ``python packaging/build.py`` (Linux, Windows; macOS untested).

Needs the build extra: ``pip install '.[build]'`` (pinned PyInstaller and its hooks). Writes the
build information (version, UTC build date, git commit) that Help ▸ About and ``--version`` show,
runs PyInstaller on ``packaging/kctool.spec``, prints the folder's size against the 200 MB goal,
then runs the smoke test (``packaging/smoke.py``) on the result unless ``--no-smoke``.

    python packaging/build.py                 # -> dist/kctool/ (kctool, kctool-cli, _internal/)
    python packaging/build.py --dist OUT --no-smoke
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "packaging" / "kctool.spec"
GOAL_MB = 200


def folder_size(path: Path) -> int:
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file() and not p.is_symlink())


def strip_binaries(folder: Path) -> int:
    """Strip the ELF files (Linux): returns the bytes saved. Vendored libraries in ``*.libs/``
    folders (numpy's OpenBLAS) are left alone: stripped, they no longer load."""
    tool = shutil.which("strip")
    if tool is None or not sys.platform.startswith("linux"):
        return 0
    before = folder_size(folder)
    for path in folder.rglob("*"):
        if not path.is_file() or path.is_symlink() or any(part.endswith(".libs") for part in path.parts):
            continue
        with open(path, "rb") as f:
            if f.read(4) != b"\x7fELF":
                continue
        if path.parent == folder:  # the executables: PyInstaller appends its archive to them
            continue
        subprocess.run([tool, "--strip-unneeded", str(path)], capture_output=True)
    return before - folder_size(folder)


def git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                             timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


def write_build_info(work: Path) -> Path:
    sys.path.insert(0, str(ROOT))
    from kctool import __version__

    info = {"version": __version__, "build_date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": git_commit(), "platform": platform.platform(), "python": platform.python_version()}
    work.mkdir(parents=True, exist_ok=True)
    path = work / "build-info.json"
    path.write_text(json.dumps(info, indent=2) + "\n", encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dist", type=Path, default=ROOT / "dist", help="output folder (default dist/)")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "pyinstaller",
                    help="PyInstaller's work folder (default build/pyinstaller)")
    ap.add_argument("--no-smoke", action="store_true", help="do not run the smoke test afterwards")
    args = ap.parse_args(argv)
    try:
        import PyInstaller  # noqa: F401
    except ImportError:
        print("PyInstaller is not installed: pip install '.[build]'", file=sys.stderr)
        return 2
    env = dict(os.environ, KCTOOL_BUILD_INFO=str(write_build_info(args.work)))
    started = time.monotonic()
    cmd = [sys.executable, "-m", "PyInstaller", str(SPEC), "--noconfirm", "--clean", "--log-level", "WARN",
           "--distpath", str(args.dist), "--workpath", str(args.work)]
    print("building:", " ".join(cmd), flush=True)
    if subprocess.run(cmd, cwd=ROOT, env=env).returncode:
        print("PyInstaller failed", file=sys.stderr)
        return 1
    folder = args.dist / "kctool"
    saved = strip_binaries(folder)
    if saved:
        print(f"stripped: {saved / 1024 / 1024:.1f} MB saved", flush=True)
    size = folder_size(folder)
    verdict = "within" if size <= GOAL_MB * 1024 * 1024 else "OVER"
    print(f"built {folder} in {time.monotonic() - started:.0f} s: {size / 1024 / 1024:.1f} MB unpacked "
          f"({verdict} the {GOAL_MB} MB goal)", flush=True)
    if args.no_smoke:
        return 0
    return subprocess.run([sys.executable, str(ROOT / "packaging" / "smoke.py"), str(folder)]).returncode


if __name__ == "__main__":
    raise SystemExit(main())
