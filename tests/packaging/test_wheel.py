"""The package carries its own data (issue 11 §1): the wheel, installed into a fresh venv
outside the checkout, serves `kctool sim` + `kctool send 0x17`, reads a bundled map by its
resource name (`demo:warehouse`), and opens the demo window offscreen with the map loaded and
Chinese available (`kctool --demo --self-test`).

The venv installs the wheel's dependencies the ordinary way (pip's cache and the machine's
configured wheel folders keep it to seconds); nothing of the checkout is on its sys.path.
Runs in CI (about 30 s; marked slow)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
import venv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "packaging"))
from smoke import running_sim  # noqa: E402  (the smoke test of a built folder starts its simulator so too)

pytestmark = [pytest.mark.slow]
SKIP_DIRS = {".git", ".venv", "build", "dist", "__pycache__", ".pytest_cache", ".hypothesis", "bench"}
F2_REPLY = ("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f 01 01 00 00 10 f2 00 00 00 14 00 00 0a 00 08 07 "
            "0a 00 00 00 00 00 00 00 00 00 00 00 0a 00 00 00")


def _copy_source(dst: Path) -> None:
    """The checkout's files without build leftovers (a stale build/lib would leak into the wheel)."""
    def ignore(folder, names):
        return [n for n in names if n in SKIP_DIRS or n.endswith(".egg-info") or n.endswith(".pyc")]
    shutil.copytree(REPO, dst, ignore=ignore)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    base = tmp_path_factory.mktemp("wheel")
    src = base / "src"
    _copy_source(src)
    dist = base / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-q", "-w", str(dist)],
                   check=True, cwd=base, timeout=300)
    (wheel,) = dist.glob("kctool-*.whl")
    env_dir = base / "venv"
    venv.EnvBuilder(with_pip=True, clear=True).create(env_dir)
    bindir = env_dir / ("Scripts" if os.name == "nt" else "bin")
    py = bindir / ("python.exe" if os.name == "nt" else "python")
    subprocess.run([str(py), "-m", "pip", "install", "-q", str(wheel)], check=True, cwd=base, timeout=600)
    shutil.rmtree(src)  # nothing of the sources is left to fall back on
    home = base / "home"
    home.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "KCTOOL_", "VIRTUAL_ENV"))}
    env.update(HOME=str(home), XDG_CONFIG_HOME=str(home / "config"), XDG_DATA_HOME=str(home / "data"),
               XDG_STATE_HOME=str(home / "state"), KCTOOL_LOG_DIR=str(home / "logs"), QT_QPA_PLATFORM="offscreen",
               PATH=str(bindir) + os.pathsep + env.get("PATH", ""))
    return {"bin": bindir, "python": py, "env": env, "cwd": home, "wheel": wheel}


def kctool(installed, *args: str, timeout: float = 60, check: bool = True) -> subprocess.CompletedProcess:
    exe = installed["bin"] / ("kctool.exe" if os.name == "nt" else "kctool")
    proc = subprocess.run([str(exe), *args], cwd=installed["cwd"], env=installed["env"], capture_output=True,
                          text=True, timeout=timeout)
    if check:
        assert proc.returncode == 0, (args, proc.stdout, proc.stderr)
    return proc


def test_the_installed_package_is_not_the_checkout(installed):
    out = subprocess.run([str(installed["python"]), "-c", "import kctool, kctool.resources as r; "
                          "print(kctool.__file__); print(r.resource_path('maps'))"],
                         cwd=installed["cwd"], env=installed["env"], capture_output=True, text=True, check=True)
    module, maps = out.stdout.splitlines()
    assert "site-packages" in module and not module.startswith(str(REPO)), module
    assert Path(maps).is_dir() and "site-packages" in maps


def test_the_wheel_carries_maps_translations_and_variables(installed):
    import zipfile

    names = set(zipfile.ZipFile(installed["wheel"]).namelist())
    for needed in ("kctool/resources/maps/demo-warehouse.xmap", "kctool/resources/maps/demo-qr.xmap",
                   "kctool/resources/i18n/kctool_zh_CN.qm", "kctool/resources/sim/variables.json"):
        assert needed in names


def test_version_names_kctool_qt_and_python(installed):
    out = kctool(installed, "--version").stdout
    assert re.search(r"kctool \d+\.\d+\.\d+", out) and "PySide6 6." in out and "(Qt 6." in out
    assert f"Python {sys.version_info.major}.{sys.version_info.minor}" in out


def test_map_info_on_a_bundled_map_by_name(installed):
    proc = kctool(installed, "map", "info", "demo:warehouse", "--json")
    info = json.loads(proc.stdout)
    assert info["header"]["name"] == "demo-warehouse"
    bad = kctool(installed, "map", "info", "demo:nowhere", check=False)
    assert bad.returncode != 0 and "demo:warehouse" in bad.stderr and "Traceback" not in bad.stderr


def test_decode_of_a_spec_example(installed):
    out = kctool(installed, "decode", *F2_REPLY.split()).stdout
    assert out.startswith("0xF2 get QR status reply") and '"last_tag_id": 10' in out


def test_sim_answers_send_0x17(installed):
    exe = installed["bin"] / ("kctool.exe" if os.name == "nt" else "kctool")
    with running_sim(exe, cwd=installed["cwd"], env=installed["env"]) as (sim, banner):
        assert "demo-warehouse" in banner, (banner, sim.stderr.read() if sim.poll() is not None else "")
        port = re.search(r"127\.0\.0\.1:(\d+)", banner).group(1)
        out = kctool(installed, "send", "0x17", "--port", port).stdout
        assert out.startswith("0x17 get run status reply") and "x = 5 m" in out
    assert sim.returncode == 0


def test_demo_window_opens_with_its_map_and_chinese(installed):
    started = time.monotonic()
    proc = kctool(installed, "--demo", "--self-test", timeout=120, check=False)
    line = next((ln for ln in proc.stdout.splitlines() if ln.startswith("self-test: ")), None)
    assert line is not None, (proc.returncode, proc.stdout, proc.stderr[-3000:])
    result = json.loads(line.removeprefix("self-test: "))
    assert proc.returncode == 0, result
    assert result["map"] == "demo-warehouse" and result["map_points"] > 0
    assert result["translations"] == {"kctool_zh_CN": True, "qtbase_zh_CN": True} and result["chinese"]
    assert result["simulator"], "the built-in simulator did not start"
    assert time.monotonic() - started < 120


def test_support_bundle_from_the_installed_cli(installed, tmp_path):
    out = tmp_path / "bundle.zip"
    kctool(installed, "support-bundle", str(out), "--map", "demo:qr")
    import zipfile

    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
        versions = json.loads(z.read("versions.json"))
        mapinfo = json.loads(z.read("map.json"))
    assert {"versions.json", "manifest.json", "map.json"} <= names
    assert versions["kctool"] and versions["pyside6"] and mapinfo["name"] == "demo-qr" and len(mapinfo["sha256"]) == 64
