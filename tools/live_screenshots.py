"""Screenshots of the live-values docks (plots, events, status strip) in the running demo, at
1280x720 and 1920x1080, in English and Chinese, into docs/screenshots/live-*.png.

    xvfb-run -a -s "-screen 0 1920x1080x24" python3 tools/live_screenshots.py

The built-in simulator drives to a point while battery, x and the task status are plotted; an
emergency-stop event is raised so the events dock and the strip show one. Throw-away settings.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from screenshot_kit import OUT, close, open_demo, pump, start

from kctool.ui import i18n
from kctool.ui.settings import Settings

SIZES = ((1280, 720), (1920, 1080))


def shoot(app, out: Path, lang: str, size: tuple[int, int], tmp: Path) -> None:
    i18n.set_language(lang)
    settings = Settings(path=tmp / f"kctool-{lang}-{size[0]}.ini")
    settings.set("simulator/time_scale", 2.0)
    parts = open_demo(tmp, size, settings)
    window, controller, live = parts.window, parts.controller, parts.require_docks().live
    window.workspaces.switch("drive")  # the map, the plots and the events
    pump(800)  # the window laid out, as a user sees it before plotting
    for code, path in ((0x17, "battery"), (0x17, "x"), (0x17, "task_status")):
        live.plots.plot_field(code, path)
    window.select_command(0x16, {"operation": 0, "point_id": "2"})
    window.workbench.send()
    pump(1500)
    window.select_command(0x17)
    window.workbench.interval_spin.setValue(200)
    window.workbench.repeat_check.setChecked(True)
    pump(6000)
    controller.simulator.raise_event(0x2004, 2)
    controller.simulator.raise_event(0x011F, 1)
    pump(800)
    w, h = size
    live.plots.set_window(30)
    window.docks["plots"].raise_()
    pump(300)
    window.grab().save(str(out / f"live-plots-{lang}-{w}x{h}.png"))
    window.docks["events"].raise_()
    pump(300)
    window.grab().save(str(out / f"live-events-{lang}-{w}x{h}.png"))
    window.workbench.repeat_check.setChecked(False)
    close(app, window, controller)


def main() -> int:
    app = start()
    out = OUT
    with tempfile.TemporaryDirectory() as tmp:
        for lang in ("en", "zh"):
            for size in SIZES:
                shoot(app, out, lang, size, Path(tmp))
                print(out / f"live-*-{lang}-{size[0]}x{size[1]}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
