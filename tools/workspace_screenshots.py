"""Every workspace at 1280×720 and 1920×1080, in English and Chinese, into docs/screenshots/.

    xvfb-run -a python3 tools/workspace_screenshots.py [--only commands] [--sizes 1280x720]

The assembled application on the built-in simulator (throw-away settings and presets), after a
0x17 exchange, with a QR task of three stored segments: workspace-<name>-<lang>-<w>x<h>.png.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from PySide6.QtCore import QEventLoop, QTimer  # noqa: E402

from kctool.presets import PresetStore  # noqa: E402
from kctool.ui import i18n  # noqa: E402
from kctool.ui.app import create_main, make_app  # noqa: E402
from kctool.ui.settings import Settings  # noqa: E402
from kctool.ui.workspaces import WORKSPACES  # noqa: E402


def pump(ms: int) -> None:
    end = time.monotonic() + ms / 1000
    while time.monotonic() < end:
        loop = QEventLoop()
        QTimer.singleShot(20, loop.quit)
        loop.exec()


def stage(window, controller) -> None:
    window.select_command(0x17)
    ex = controller.send(0x17)
    deadline = time.monotonic() + 5
    while ex is not None and not ex.done and time.monotonic() < deadline:
        pump(30)
    qr = controller.tasks.qr
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=900 * (i % 2), speed=80)
                                          for i in range(3)])
    qr.segment_list.select_row(1)
    log = controller.traffic_log
    log.model.flush()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=list(WORKSPACES))
    ap.add_argument("--sizes", nargs="*", default=["1280x720", "1920x1080"])
    ap.add_argument("--langs", nargs="*", default=["en", "zh"])
    args = ap.parse_args()
    os.environ.setdefault("QT_SCALE_FACTOR", "1")
    app = make_app(sys.argv[:1])
    out = REPO / "docs" / "screenshots"
    out.mkdir(parents=True, exist_ok=True)
    for lang in args.langs:
        i18n.set_language(lang)
        for size in args.sizes:
            w, h = (int(x) for x in size.split("x"))
            with tempfile.TemporaryDirectory() as tmp:
                window, controller = create_main(Settings(path=Path(tmp) / "kctool.ini"), demo=True,
                                                 store=PresetStore(Path(tmp) / "presets"))
                window.resize(w, h)
                window.show()
                pump(300)
                stage(window, controller)
                for ws in args.only:
                    window.workspaces.switch(ws)
                    window.reset_layout()
                    pump(400)
                    path = out / f"workspace-{ws}-{lang}-{w}x{h}.png"
                    window.grab().save(str(path))
                    print(path)
                controller.shutdown()
                window.close()
                window.deleteLater()
                app.processEvents()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
