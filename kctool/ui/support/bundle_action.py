"""Help ▸ Create support bundle…: one zip with versions, settings (auth codes masked), the last
logs, this run's traffic log as CSV and the opened map's name and checksum."""

from __future__ import annotations

import hashlib
import logging
import tempfile
from datetime import datetime
from pathlib import Path

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QFileDialog, QMessageBox, QWidget

from kctool.support.bundle import BundleInput, build_bundle
from kctool.support.paths import settings_file
from kctool.ui.parts import AppParts

log = logging.getLogger("kctool.ui")


def bundle_input(parts: AppParts) -> BundleInput:
    """What the running application has: its settings file, logs, traffic and map."""
    given = BundleInput.defaults()
    docks = parts.docks
    settings = getattr(parts.controller, "settings", None)
    qs = getattr(settings, "qsettings", None)
    if qs is not None:
        qs.sync()
        given.settings_file = Path(qs.fileName())
    else:
        given.settings_file = settings_file()
    traffic = docks.traffic_log if docks is not None else None
    if traffic is not None:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "traffic.csv"
            traffic.export_csv(path)
            given.traffic_csv = path.read_text(encoding="utf-8")
    site = docks.map.view.site if docks is not None else None
    if site is not None:
        name = getattr(getattr(site, "header", None), "attrs", {}).get("name") or getattr(site, "name", None)
        src = getattr(site, "path", None)
        given.map_name = name
        if src:
            given.map_path = Path(src)
        elif getattr(site, "source", None):
            given.extra["map"] = {"name": name, "sha256": hashlib.sha256(site.source).hexdigest(),
                                  "note": "built in memory (no file)"}
    return given


def default_name() -> str:
    return f"kctool-support-{datetime.now():%Y%m%d-%H%M%S}.zip"


def create_support_bundle(parent: QWidget, parts: AppParts, path: str | Path | None = None) -> Path | None:
    """Ask where (unless `path` is given), write the bundle, say where it is. Returns its path."""
    title = QCoreApplication.translate("SupportBundle", "Create support bundle")
    if path is None:
        chosen, _ = QFileDialog.getSaveFileName(parent, title, str(Path.home() / default_name()),
                                                QCoreApplication.translate("SupportBundle", "Zip files (*.zip)"))
        if not chosen:
            return None
        path = chosen
    try:
        out = build_bundle(path, bundle_input(parts))
    except OSError as exc:
        log.warning("support bundle %s not written: %s", path, exc)
        QMessageBox.warning(parent, title, QCoreApplication.translate(
            "SupportBundle", "The support bundle could not be written: {error}").format(error=exc))
        return None
    log.info("support bundle written: %s", out)
    status = getattr(parent, "statusBar", None)
    if callable(status):
        status().showMessage(QCoreApplication.translate("SupportBundle", "Support bundle written: {path}")
                             .format(path=out), 15000)
    return out
