"""Help ▸ About: version, build date, Python/PySide6/Qt versions and the bundled libraries with
their licences."""

from __future__ import annotations

import html

from PySide6 import __version__ as PYSIDE_VERSION
from PySide6.QtCore import QCoreApplication, Qt, qVersion
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QLabel, QVBoxLayout, QWidget

from kctool.support.logs import log_file
from kctool.support.versions import BUNDLED, PYTHON_LICENCE, version_info


def _e(text: object) -> str:
    return html.escape(str(text))


def about_rows() -> list[tuple[str, str]]:
    info = version_info()
    build = info["build_date"]
    if build == "development":
        build = QCoreApplication.translate("AboutDialog", "development checkout")
    return [
        (QCoreApplication.translate("AboutDialog", "Version"), info["kctool"]),
        (QCoreApplication.translate("AboutDialog", "Build date"), build),
        ("Python", f"{info['python']} ({info['python_implementation']})"),
        ("Qt", qVersion()),
        ("PySide6", PYSIDE_VERSION),
        (QCoreApplication.translate("AboutDialog", "System"), info["platform"]),
        (QCoreApplication.translate("AboutDialog", "Log file"), str(log_file() or "—")),
    ]


def about_html() -> str:
    info = version_info()
    intro = QCoreApplication.translate(
        "AboutDialog", "Test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0 protocol).")
    libs_title = QCoreApplication.translate("AboutDialog", "Bundled libraries")
    heads = (QCoreApplication.translate("AboutDialog", "Library"), QCoreApplication.translate("AboutDialog", "Version"),
             QCoreApplication.translate("AboutDialog", "Licence"))
    lgpl = QCoreApplication.translate(
        "AboutDialog", "Qt and PySide6 are used under the LGPL-3.0; their source code is available from qt.io.")
    table = "".join(f"<tr><td><b>{_e(k)}</b>&nbsp;&nbsp;</td><td>{_e(v)}</td></tr>" for k, v in about_rows())
    head = "".join(f"<th align='left'>{_e(h)}&nbsp;&nbsp;</th>" for h in heads)
    libs = "".join(f"<tr><td>{_e(label)}</td><td>{_e(info['libraries'].get(dist) or '—')}</td><td>{_e(lic)}</td></tr>"
                   for dist, label, lic in BUNDLED)
    libs += f"<tr><td>Python</td><td>{_e(info['python'])}</td><td>{_e(PYTHON_LICENCE)}</td></tr>"
    return (f"<h3>kctool</h3><p>{_e(intro)}</p><table>{table}</table>"
            f"<h4>{_e(libs_title)}</h4><table><tr>{head}</tr>{libs}</table><p>{_e(lgpl)}</p>")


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
        layout = QVBoxLayout(self)
        layout.addWidget(self.label)
        layout.addWidget(buttons)
