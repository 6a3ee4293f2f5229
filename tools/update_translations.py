"""Regenerate kctool/resources/i18n/kctool_zh_CN.ts from the GUI sources and compile the .qm.

    python3 tools/update_translations.py

The sources are the GUI (kctool/ui) and the Qt-free core modules whose messages the GUI shows
translated: every module outside kctool/ui that marks texts with `kctool.protocol.text`'s
``QT_TRANSLATE_NOOP`` (task checks, encoder errors, checklist and relay messages; `core_sources`).
`pyside6-lupdate` keeps existing translations and marks new strings "unfinished"; translate those
in Qt Linguist (``pyside6-linguist kctool/resources/i18n/kctool_zh_CN.ts``) or by hand, then run this again
so `pyside6-lrelease` writes the .qm the application loads. Commit both files. The protocol labels'
catalogue (`kctool_protocol_zh_CN.ts`) is regenerated from the declarations each time.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TS = REPO / "kctool" / "resources" / "i18n" / "kctool_zh_CN.ts"
QM = TS.with_suffix(".qm")
PROTOCOL_TS = TS.with_name("kctool_protocol_zh_CN.ts")


def tool(name: str) -> str:
    found = shutil.which(name)
    if found is None:
        sys.exit(f"{name} not found; it comes with PySide6 (pip install PySide6-Essentials)")
    return found


#: how a core module marks its messages for the catalogue
CORE_MARK = "from kctool.protocol.text import"


def core_sources() -> list[Path]:
    """The modules outside kctool/ui that hold marked messages (they import the core's marker)."""
    ui = REPO / "kctool" / "ui"
    return sorted(p for p in (REPO / "kctool").rglob("*.py")
                  if ui not in p.parents and CORE_MARK in (text := p.read_text(encoding="utf-8"))
                  and "QT_TRANSLATE_NOOP(" in text)


def main() -> int:
    gui = sorted((REPO / "kctool" / "ui").rglob("*.py"))
    sources = [str(p.relative_to(REPO)) for p in (*gui, *core_sources())]
    TS.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([tool("pyside6-lupdate"), "-no-obsolete", "-locations", "none", *sources,
                    "-ts", str(TS.relative_to(REPO))], cwd=REPO, check=True)
    subprocess.run([tool("pyside6-lrelease"), str(TS.relative_to(REPO)), "-qm", str(QM.relative_to(REPO))],
                   cwd=REPO, check=True)
    # the protocol labels (context "protocol"), generated from the declarations' Chinese
    sys.path.insert(0, str(REPO))
    from kctool.protocol.labels import catalogue_ts

    PROTOCOL_TS.write_text(catalogue_ts("zh_CN"), encoding="utf-8")
    subprocess.run([tool("pyside6-lrelease"), str(PROTOCOL_TS.relative_to(REPO)), "-qm",
                    str(PROTOCOL_TS.with_suffix(".qm").relative_to(REPO))], cwd=REPO, check=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
