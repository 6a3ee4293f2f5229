"""Help ▸ About: version, build date, Python/PySide6/Qt versions and the bundled libraries with
their licences."""

from __future__ import annotations

import html

from PySide6 import __version__ as PYSIDE_VERSION
from PySide6.QtCore import QCoreApplication, Qt, qVersion
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QLabel, QVBoxLayout, QWidget

from kctool.support.logs import log_file
from kctool.support.versions import BUNDLED, version_info


def about_html() -> str:
    tr = lambda s: QCoreApplication.translate("AboutDialog", s)  # noqa: E731
    info = version_info()
    rows = [
        (tr("Version"), info["kctool"]),
        (tr("Build date"), info["build_date"] if info["build_date"] != "development" else tr("development checkout")),
        ("Python", f"{info['python']} ({info['python_implementation']})"),
        ("Qt", qVersion()),
        ("PySide6", PYSIDE_VERSION),
        (tr("System"), info["platform"]),
        (tr("Log file"), str(log_file() or "—")),
    ]
    libs = "".join(f"<tr><td>{html.escape(label)}</td><td>{html.escape(info['libraries'].get(dist) or '—')}</td>"
                   f"<td>{html.escape(lic)}</td></tr>" for dist, label, lic in BUNDLED)
    table = "".join(f"<tr><td><b>{html.escape(k)}</b></td><td>{html.escape(str(v))}</td></tr>" for k, v in rows)
    return (f"<h3>kctool</h3><p>{html.escape(tr('Test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0 protocol).'))}</p>"
            f"<table>{table}</table><h4>{html.escape(tr('Bundled libraries'))}</h4>"
            f"<table><tr><th align='left'>{html.escape(tr('Library'))}</th><th align='left'>{html.escape(tr('Version'))}</th>"
            f"<th align='left'>{html.escape(tr('Licence'))}</th></tr>{libs}</table>"
            f"<p>{html.escape(tr('Qt and PySide6 are used under the LGPL-3.0; their source is at qt.io.'))}</p>")


class AboutDialog(QDialog):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("aboutDialog")
        self.setWindowTitle(QCoreApplication.translate("AboutDialog", "About kctool"))
        self.label = QLabel(about_html())
        self.label.setObjectName("aboutText")
        self.label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.label.setWordWrap(True)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        buttons.accepted.connect(self.accept)
        layout = QVBoxLayout(self)
        layout.addWidget(self.label)
        layout.addWidget(buttons)
