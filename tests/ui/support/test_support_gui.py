"""The GUI's support features (issue 11 §3): an uncaught exception shows a dialog with the
traceback and the log path and lands in the log; Help ▸ Create support bundle… writes the zip
with this run's traffic, the map's checksum and masked settings; Help ▸ About names versions,
the Qt in use and the bundled libraries' licences."""

from __future__ import annotations

import hashlib
import json
import sys
import zipfile

import pytest
from PySide6.QtCore import Qt, QTimer, qVersion
from PySide6.QtWidgets import QApplication, QMessageBox, QPushButton

from kctool.support import logs
from kctool.ui.support.attach import attach_support
from kctool.ui.support.crash import CrashReporter

from apphelpers import app_window_factory, docks_of, parts_of

AUTH = "0123456789abcdef0123456789abcdef"


@pytest.fixture
def log_dir(tmp_path, monkeypatch):
    folder = tmp_path / "logs"
    monkeypatch.setenv("KCTOOL_LOG_DIR", str(folder))
    logs.reset_for_tests()
    logs.setup_logging()
    yield folder
    logs.reset_for_tests()


@pytest.fixture
def app_window(qtbot, settings, store):
    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make
    cleanup()


@pytest.mark.qt_no_exception_capture
def test_an_uncaught_exception_shows_the_traceback_and_the_log_path(qtbot, log_dir):
    reporter = CrashReporter().install()
    seen = {}

    def read_and_close():
        box = QApplication.activeModalWidget()
        seen.update(title=box.windowTitle(), text=box.text(), info=box.informativeText(),
                    details=box.detailedText(), name=box.objectName())
        box.done(0)

    def boom():
        QTimer.singleShot(50, read_and_close)
        raise ZeroDivisionError("the test's own division by zero")

    button = QPushButton("crash")
    qtbot.addWidget(button)
    button.clicked.connect(boom)
    try:
        button.show()
        qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
        qtbot.waitUntil(lambda: "details" in seen, timeout=5000)
    finally:
        reporter.uninstall()
    assert seen["name"] == "crashDialog"
    assert "ZeroDivisionError: the test's own division by zero" in seen["text"]
    assert str(log_dir / "kctool.log") in seen["info"]
    assert "Traceback (most recent call last)" in seen["details"] and "in boom" in seen["details"]
    for handler in __import__("logging").getLogger().handlers:
        handler.flush()
    logged = (log_dir / "kctool.log").read_text(encoding="utf-8")
    assert "uncaught exception in the GUI" in logged and "ZeroDivisionError" in logged and "in boom" in logged


def test_a_second_exception_while_the_dialog_is_open_is_logged_only(qtbot, log_dir):
    reporter = CrashReporter()
    reporter.showing = True  # a dialog is open
    try:
        raise ValueError("second")
    except ValueError:
        reporter.handle(*sys.exc_info())
    assert reporter.shown == 0
    assert "ValueError: second" in (log_dir / "kctool.log").read_text(encoding="utf-8")


def test_help_create_support_bundle_writes_traffic_map_and_masked_settings(qtbot, app_window, log_dir, tmp_path):
    window, controller = app_window(demo=True)
    attach_support(parts_of(controller), crash_dialog=False)
    controller.settings.qsettings.setValue("connection/profiles", json.dumps([{"name": "site", "auth_code": AUTH}]))
    window.select_command(0x17)
    with qtbot.waitSignal(controller.bridge.reply_received, timeout=5000):
        window.workbench.send_button.click()
    out = tmp_path / "bundle.zip"
    from kctool.ui.support import bundle_action

    actions = [a for a in window.help_menu.actions() if a.objectName() == "supportBundleAction"]
    assert actions and actions[0].text().replace("&", "") == "Create support bundle…"
    original = bundle_action.QFileDialog.getSaveFileName
    bundle_action.QFileDialog.getSaveFileName = staticmethod(lambda *a, **k: (str(out), ""))
    try:
        actions[0].trigger()
    finally:
        bundle_action.QFileDialog.getSaveFileName = original
    assert out.is_file(), "the menu item wrote no bundle"
    with zipfile.ZipFile(out) as z:
        names = set(z.namelist())
        traffic = z.read("traffic.csv").decode("utf-8")
        settings_text = z.read("settings.ini").decode("utf-8")
        mapinfo = json.loads(z.read("map.json"))
        versions = json.loads(z.read("versions.json"))
    assert {"versions.json", "settings.ini", "traffic.csv", "map.json", "manifest.json"} <= names
    assert any(n.startswith("logs/") for n in names)
    assert "get run status" in traffic or "0x17" in traffic
    assert AUTH not in settings_text and "********" in settings_text
    site = docks_of(controller).map.view.site
    expected = hashlib.sha256(open(site.path, "rb").read()).hexdigest() if site.path else None
    assert mapinfo["name"] == "demo-warehouse" and (expected is None or mapinfo["sha256"] == expected)
    assert versions["pyside6"]


def test_help_about_names_versions_qt_and_licences(qtbot, make_window):
    window = make_window()
    window.about_action.trigger()
    dialog = window.about_dialog
    qtbot.waitExposed(dialog)
    text = dialog.label.text()
    assert qVersion() in text and "Python" in text and "Build date" in text
    for lib, licence in (("PySide6", "LGPL"), ("construct", "MIT"), ("lxml", "BSD"), ("pyqtgraph", "MIT")):
        assert lib in text and licence in text
    dialog.close()


def test_about_and_crash_dialog_in_chinese(qtbot, make_window):
    from kctool.ui import i18n

    window = make_window()
    i18n.set_language("zh")
    window.about_action.trigger()
    text = window.about_dialog.label.text()
    window.about_dialog.close()
    assert "版本" in text and "许可" in text
    box = CrashReporter()._dialog(RuntimeError, RuntimeError("x"), "tb")
    assert "日志" in box.informativeText()
    assert isinstance(box, QMessageBox)
