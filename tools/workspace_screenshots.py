"""Every workspace at 1280×720 and 1920×1080, in English and Chinese, into docs/screenshots/.

    xvfb-run -a python3 tools/workspace_screenshots.py [--only commands] [--sizes 1280x720]

The assembled application on the built-in simulator (throw-away settings and presets), after a
0x17 exchange, with a QR task of three stored segments: workspace-<name>-<lang>-<w>x<h>.png.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from screenshot_kit import OUT, close, open_demo, pump, pump_until, start

from kctool.ui import i18n
from kctool.ui.workspaces import WORKSPACES


def stage(parts) -> None:  # noqa: ANN001
    window, controller, docks = parts.window, parts.controller, parts.require_docks()
    window.select_command(0x17)
    ex = controller.send(0x17)
    pump_until(lambda: ex is None or ex.done, 5.0)
    qr = docks.tasks.qr
    qr.segment_list.segments.replace_all([dict(end_tag_id=1001 + i, dx=1200, heading=900 * (i % 2), speed=80)
                                          for i in range(3)])
    qr.segment_list.select_row(1)
    if docks.checklists is not None:  # the packaged first-drive routine, its first two steps run
        from kctool.resources import resource_path

        docks.checklists.open_file(resource_path("checklists", "first-drive.yaml"))
        for _ in range(2):
            docks.checklists.step_selected()
            pump(1500)
    log = docks.traffic_log
    log.model.flush()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=list(WORKSPACES))
    ap.add_argument("--sizes", nargs="*", default=["1280x720", "1920x1080"])
    ap.add_argument("--langs", nargs="*", default=["en", "zh"])
    args = ap.parse_args()
    app = start()
    out = OUT
    for lang in args.langs:
        i18n.set_language(lang)
        for size in args.sizes:
            w, h = (int(x) for x in size.split("x"))
            with tempfile.TemporaryDirectory() as tmp:
                parts = open_demo(Path(tmp), (w, h))
                window = parts.window
                pump(300)
                stage(parts)
                for ws in args.only:
                    window.workspaces.switch(ws)
                    window.reset_layout()
                    pump(400)
                    path = out / f"workspace-{ws}-{lang}-{w}x{h}.png"
                    window.grab().save(str(path))
                    print(path)
                close(app, window, parts.controller)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
