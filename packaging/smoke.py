"""Smoke test of a built folder: ``python packaging/smoke.py [dist/kctool]``.

Runs what a site engineer does first, with the built executables only (no Python of ours):
``kctool-cli --version``; ``kctool-cli decode`` of a spec example (§6.3 0xF2 reply);
``kctool-cli sim`` answering ``kctool-cli send 0x17``; ``kctool-cli map info demo:warehouse``;
the GUI offscreen to its first paint with the demo map and Chinese (``kctool --demo
--self-test``); and portable mode (a ``portable`` file beside the executables keeps settings and
logs in ``kctool-data/`` beside them). Prints PASS/FAIL per check; exit 1 when any fails.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
F2_REPLY = ("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 f2 00 00 00 14 00 00 0a 00 08 07 "
            "0a 00 00 00 00 00 00 00 00 00 00 00 0a 00 00 00")
EXE = ".exe" if os.name == "nt" else ""


@contextmanager
def running_sim(exe: Path, *, cwd: Path, env: dict[str, str]) -> Iterator[tuple[subprocess.Popen, str]]:
    """``<exe> sim --port 0 --no-prompt`` started: (the process, its banner line naming the port);
    terminated on leaving (killed if it has not exited 10 s later). tests/packaging uses it too."""
    sim = subprocess.Popen([str(exe), "sim", "--port", "0", "--no-prompt"], cwd=cwd, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        yield sim, sim.stdout.readline()
    finally:
        sim.terminate()
        try:
            sim.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            sim.kill()


class Smoke:
    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.cli = folder / f"kctool-cli{EXE}"
        self.gui_exe = folder / f"kctool{EXE}"
        self.home = Path(tempfile.mkdtemp(prefix="kctool-smoke-"))
        env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "KCTOOL_", "VIRTUAL_ENV"))}
        env.update(HOME=str(self.home), USERPROFILE=str(self.home), APPDATA=str(self.home / "appdata"),
                   LOCALAPPDATA=str(self.home / "localappdata"), XDG_CONFIG_HOME=str(self.home / "config"),
                   XDG_DATA_HOME=str(self.home / "data"), XDG_STATE_HOME=str(self.home / "state"),
                   QT_QPA_PLATFORM=env.get("QT_QPA_PLATFORM", "offscreen"))
        self.env = env
        self.failed: list[str] = []

    def run(self, exe: Path, *args: str, timeout: float = 60) -> subprocess.CompletedProcess:
        return subprocess.run([str(exe), *args], cwd=self.home, env=self.env, capture_output=True, text=True,
                              timeout=timeout)

    def check(self, name: str, ok: bool, detail: str = "") -> None:
        print(f"{'PASS' if ok else 'FAIL'}  {name}" + (f"  ({detail})" if detail and not ok else ""), flush=True)
        if not ok:
            self.failed.append(name)

    def version(self) -> None:
        p = self.run(self.cli, "--version")
        self.check("kctool-cli --version", p.returncode == 0 and "PySide6" in p.stdout and "Python" in p.stdout
                   and "built" in p.stdout, p.stdout + p.stderr)
        print("      " + p.stdout.strip())

    def decode(self) -> None:
        p = self.run(self.cli, "decode", *F2_REPLY.split())
        self.check("kctool-cli decode (spec §6.3 0xF2 reply)",
                   p.returncode == 0 and p.stdout.startswith("0xF2 get QR status reply"), p.stdout + p.stderr)

    def map_info(self) -> None:
        p = self.run(self.cli, "map", "info", "demo:warehouse")
        self.check("kctool-cli map info demo:warehouse", p.returncode == 0 and "demo-warehouse" in p.stdout,
                   p.stdout + p.stderr)

    def sim_send(self) -> None:
        with running_sim(self.cli, cwd=self.home, env=self.env) as (_sim, banner):
            port = re.search(r"127\.0\.0\.1:(\d+)", banner)
            p = self.run(self.cli, "send", "0x17", "--port", port.group(1)) if port else None
            ok = p is not None and p.returncode == 0 and p.stdout.startswith("0x17 get run status reply")
            self.check("kctool-cli sim answers kctool-cli send 0x17", ok,
                       banner + (p.stdout + p.stderr if p is not None else ""))

    def gui(self, name: str = "kctool --demo offscreen: first paint, demo map, Chinese") -> dict | None:
        report = self.home / "self-test.txt"
        report.unlink(missing_ok=True)
        self.env["KCTOOL_SELF_TEST_REPORT"] = str(report)  # the windowed Windows GUI has no stdout
        p = self.run(self.gui_exe, "--demo", "--self-test", timeout=120)
        text = report.read_text(encoding="utf-8") if report.is_file() else p.stdout
        line = next((ln for ln in text.splitlines() if ln.startswith("self-test: ")), None)
        result = json.loads(line.removeprefix("self-test: ")) if line else None
        self.check(name, p.returncode == 0 and bool(result and result.get("ok")),
                   (line or "") + p.stderr[-2000:])
        return result

    def portable(self) -> None:
        marker = self.folder / "portable"
        data = self.folder / "kctool-data"
        if marker.exists() or data.exists():
            self.check("portable mode", False, f"{marker} or {data} exists already; remove them first")
            return
        marker.write_text("")
        try:
            self.gui("portable: the GUI starts with the marker beside it")
            p = self.run(self.cli, "support-bundle", str(self.home / "bundle.zip"))
            self.check("portable: settings and logs in kctool-data/ beside the executables",
                       p.returncode == 0 and (data / "kctool.ini").is_file() and (data / "logs").is_dir(),
                       f"{sorted(str(x.relative_to(self.folder)) for x in data.rglob('*'))}" if data.exists()
                       else "no kctool-data/")
        finally:
            marker.unlink()
            shutil.rmtree(data, ignore_errors=True)

    def all(self) -> int:
        for step in (self.version, self.decode, self.map_info, self.sim_send, self.gui, self.portable):
            try:
                step()
            except Exception as exc:  # noqa: BLE001 - one broken step must not hide the others
                self.check(step.__name__, False, f"{type(exc).__name__}: {exc}")
        shutil.rmtree(self.home, ignore_errors=True)
        print("smoke test:", "PASS" if not self.failed else f"FAIL ({', '.join(self.failed)})", flush=True)
        return 1 if self.failed else 0


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    folder = Path(argv[0]) if argv else ROOT / "dist" / "kctool"
    if not (folder / f"kctool-cli{EXE}").is_file():
        print(f"no build in {folder}: run python packaging/build.py first", file=sys.stderr)
        return 2
    return Smoke(folder).all()


if __name__ == "__main__":
    raise SystemExit(main())
