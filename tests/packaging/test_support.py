"""kctool.support without Qt: masking in the support bundle, portable mode, the log file with
the session's exchanges at debug level and faulthandler on, and a windowed build's None streams."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from kctool.support import bundle, paths
from kctool.support.bundle import BundleInput, build_bundle, mask_secrets

REPO = Path(__file__).resolve().parents[2]
AUTH = "89dc0db105736d429c3261ddf54f066f"


def test_auth_codes_are_masked_by_key_and_by_shape():
    ini = ('[connection]\nprofiles="[{\\"name\\": \\"site A\\", \\"auth_code\\": \\"' + AUTH + '\\", '
           '\\"port\\": 17800}]"\nother=89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f\n'
           'sequence=1234\nwindow=@ByteArray(\\x1\\x2)\n')
    masked = mask_secrets(ini)
    assert AUTH not in masked and "89 dc 0d b1" not in masked
    assert masked.count(bundle.MASK) == 2
    assert "site A" in masked and "17800" in masked and "sequence=1234" in masked


def test_the_bundle_says_what_it_holds_and_what_it_left_out(tmp_path):
    settings = tmp_path / "kctool.ini"
    settings.write_text(f'[c]\np="{{\\"auth_code\\": \\"{AUTH}\\"}}"\n', encoding="utf-8")
    log = tmp_path / "kctool.log"
    log.write_text(f"sent 0x17 seq=1 auth {AUTH}\n", encoding="utf-8")
    out = build_bundle(tmp_path / "out" / "b.zip",
                       BundleInput(settings_file=settings, log_files=[log], traffic_csv="time,command\n1,0x17\n"))
    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
        manifest = json.loads(z.read("manifest.json"))
        assert AUTH not in z.read("settings.ini").decode() and AUTH not in z.read("logs/kctool.log").decode()
        assert z.read("traffic.csv").decode().endswith("1,0x17\n")
    assert names == {"versions.json", "settings.ini", "logs/kctool.log", "traffic.csv", "manifest.json"}
    assert "map.json" in manifest["left_out"]
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["b.zip"], "a temporary file was left behind"


def test_bundle_without_any_files_still_writes_versions(tmp_path):
    out = build_bundle(tmp_path / "b.zip", BundleInput(settings_file=tmp_path / "none.ini", log_files=[]))
    with zipfile.ZipFile(out) as z:
        left_out = json.loads(z.read("manifest.json"))["left_out"]
        assert json.loads(z.read("versions.json"))["python"]
    assert {"settings.ini", "logs/", "traffic.csv", "map.json"} <= set(left_out)


def test_cli_support_bundle_names_the_map_by_resource(tmp_path, monkeypatch, capsys):
    from kctool.cli import main

    monkeypatch.setenv("KCTOOL_LOG_DIR", str(tmp_path / "logs"))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    assert main(["support-bundle", str(tmp_path / "b.zip"), "--map", "demo:warehouse"]) == 0
    assert "support bundle written" in capsys.readouterr().out
    with zipfile.ZipFile(tmp_path / "b.zip") as z:
        info = json.loads(z.read("map.json"))
    assert info["name"] == "demo-warehouse" and len(info["sha256"]) == 64
    assert main(["support-bundle", str(tmp_path / "c.zip"), "--map", "demo:nope"]) == 2
    assert "demo:warehouse" in capsys.readouterr().err


def test_portable_mode_keeps_everything_beside_the_executable(tmp_path, monkeypatch):
    monkeypatch.delenv("KCTOOL_PORTABLE_DIR", raising=False)
    monkeypatch.delenv("KCTOOL_LOG_DIR", raising=False)
    assert paths.portable_root(tmp_path) is None
    (tmp_path / paths.PORTABLE_MARKER).write_text("")
    assert paths.portable_root(tmp_path) == tmp_path / "kctool-data"
    monkeypatch.setenv("KCTOOL_PORTABLE_DIR", str(tmp_path))
    data = tmp_path / "kctool-data"
    assert paths.settings_file() == data / "kctool.ini" == paths.portable_settings_file()
    assert paths.presets_dir() == data / "presets" and paths.log_dir() == data / "logs"
    from kctool.presets.store import default_root

    assert default_root() == data / "presets"


def test_portable_mode_gui_settings_live_beside_the_executable(tmp_path, monkeypatch):
    pytest.importorskip("PySide6")
    monkeypatch.setenv("KCTOOL_PORTABLE_DIR", str(tmp_path))
    (tmp_path / "portable").write_text("")
    from kctool.ui.settings import Settings

    s = Settings()
    s.set("ui/language", "zh")
    s.sync()
    assert Path(s.qsettings.fileName()) == tmp_path / "kctool-data" / "kctool.ini"
    assert "language=zh" in (tmp_path / "kctool-data" / "kctool.ini").read_text(encoding="utf-8")


def test_not_portable_without_the_marker(monkeypatch, tmp_path):
    monkeypatch.setenv("KCTOOL_PORTABLE_DIR", str(tmp_path))  # a folder, but no marker in it
    assert paths.portable_settings_file() is None
    assert paths.presets_dir() != tmp_path / "kctool-data" / "presets"


def _run(code: str, tmp_path: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(REPO), KCTOOL_LOG_DIR=str(tmp_path / "logs"))
    return subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=60)


def test_the_log_file_records_every_exchange_and_faulthandler_is_on(tmp_path):
    code = """
import faulthandler, logging
from kctool.support.logs import setup_logging, log_file
from kctool.sim import SimConfig, SimServer
from kctool.session.profile import ConnectionProfile
from kctool.transport.blocking import BlockingClient
path = setup_logging()
server = SimServer(SimConfig(ready=True), host="127.0.0.1", ports=[0]).start()
try:
    with BlockingClient(ConnectionProfile.single("127.0.0.1", server.addresses[0][1])) as c:
        assert c.request(0x17).reply.exec_code == 0
finally:
    server.stop()
logging.getLogger("kctool.test").warning("a warning for the file")
print(path, faulthandler.is_enabled())
"""
    p = _run(code, tmp_path)
    assert p.returncode == 0, p.stderr
    path, enabled = p.stdout.split()
    assert Path(path) == tmp_path / "logs" / "kctool.log" and enabled == "True"
    text = Path(path).read_text(encoding="utf-8")
    assert "kctool.session DEBUG sent 0x17 seq=1" in text
    assert "kctool.session DEBUG reply to 0x17 seq=1" in text and "exec 0x00" in text
    assert "WARNING a warning for the file" in text
    assert (tmp_path / "logs" / "faults.log").exists()


def test_the_rotated_log_keeps_half_an_hour_of_20_hz_polling(tmp_path):
    """What the engineer reproducing a fault can still read: the log's capacity over what a
    0x17 poll really writes per exchange (the session's sent and reply lines, the simulator's)."""
    code = """
from kctool.support.logs import setup_logging, log_file
from kctool.sim import SimConfig, SimServer
from kctool.session.profile import ConnectionProfile
from kctool.transport.blocking import BlockingClient
path = setup_logging()
server = SimServer(SimConfig(ready=True), host="127.0.0.1", ports=[0]).start()
try:
    with BlockingClient(ConnectionProfile.single("127.0.0.1", server.addresses[0][1])) as c:
        for ex in c.poll(0x17, interval=0.05, count=40):
            assert ex.reply.exec_code == 0
finally:
    server.stop()
print(path)
"""
    from kctool.support import logs

    p = _run(code, tmp_path)
    assert p.returncode == 0, p.stderr
    text = Path(p.stdout.strip()).read_text(encoding="utf-8")
    assert text.count("reply to 0x17") == 40
    per_exchange = len(text.encode("utf-8")) / 40
    minutes = logs.MAX_BYTES * (logs.BACKUPS + 1) / (per_exchange * 20) / 60
    assert minutes >= 30, f"{per_exchange:.0f} B per exchange: the log keeps {minutes:.1f} min at 20 Hz"


def test_rotation_is_configured(tmp_path, monkeypatch):
    import logging.handlers

    from kctool.support import logs

    monkeypatch.setenv("KCTOOL_LOG_DIR", str(tmp_path))
    logs.reset_for_tests()
    try:
        logs.setup_logging()
        handler = logs._state["file"]
        assert isinstance(handler, logging.handlers.RotatingFileHandler)
        assert handler.maxBytes == logs.MAX_BYTES and handler.backupCount == logs.BACKUPS
    finally:
        logs.reset_for_tests()


def test_an_unwritable_log_folder_never_stops_the_tool(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code = "from kctool.support.logs import setup_logging; print(setup_logging())"
    env_dir = blocker / "logs"  # inside a file: cannot be created
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, PYTHONPATH=str(REPO), KCTOOL_LOG_DIR=str(env_dir)))
    assert p.returncode == 0 and p.stdout.strip() == "None", p.stderr


def test_a_windowed_build_without_stdout_and_stderr_does_not_crash(tmp_path):
    """PyInstaller's windowed builds start with sys.stdout = sys.stderr = None."""
    code = """
import sys
sys.stdout = None
sys.stderr = None
from kctool.cli import main
rc2 = main(["map", "info", "demo:warehouse"])
rc3 = main(["decode", "89", "dc"])  # an error finding, printed
import logging
logging.getLogger("kctool").error("an error with no console")
print("survived")
with open("rc.txt", "w") as f:
    f.write(f"{rc2} {rc3}")
"""
    p = _run(code, tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "rc.txt").read_text() == "0 1"
