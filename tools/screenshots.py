"""Grab the main window in a realistic state, in English and Chinese, into docs/screenshots/.

    xvfb-run -a python3 tools/screenshots.py          # or QT_QPA_PLATFORM=offscreen
    python3 tools/screenshots.py --demo               # `kctool --demo` after sending 0x17 → demo-*.png

Uses a throw-away settings file and preset folder, so the user's own stay untouched.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from screenshot_kit import OUT, close, open_demo, pump_until, start

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication

from kctool import protocol as p
from kctool.presets import PresetStore
from kctool.ui import i18n
from kctool.ui.main_window import MainWindow
from kctool.ui.settings import Settings

SEGMENTS = [
    {"end_tag_id": 101, "segment_id": 1, "dx": 1500, "dy": 0, "heading": 0, "stop": 0, "laser_mask": 0,
     "speed": 80, "rotation_limit": 0},
    {"end_tag_id": 102, "segment_id": 2, "dx": 0, "dy": 1200, "heading": 900, "stop": 0, "laser_mask": 1,
     "speed": 60, "rotation_limit": 1},
    {"end_tag_id": 103, "segment_id": 3, "dx": -800, "dy": 0, "heading": 1800, "stop": 1, "laser_mask": 0,
     "speed": 40, "rotation_limit": 2},
]
BODY = {"total_segments": 3, "angle_limit_enabled": 1, "angle_limit": 30, "segment_offset": 0, "segments": SEGMENTS}


def stage(window: MainWindow, store: PresetStore) -> None:
    window.select_command(0xF5, BODY)
    table = window.workbench.form.table("segments")
    table.select_row(1)
    window.workbench.form.select_path("segments[1].speed")
    window.set_preview_header(sequence=42)
    reply = p.encode_reply(0xF5, {"total_segments": 3, "angle_limit_enabled": 1, "angle_limit": 30}, sequence=42)
    window.show_reply(p.decode(reply, explain=True), 3.8)


def _shows_reply(panel, code: int) -> bool:  # noqa: ANN001
    pk = panel.packet() if panel.state() == "reply" else None
    return pk is not None and pk.command is not None and pk.command.code == code


def demo(app: QApplication, out: Path) -> None:
    """The window as `kctool --demo` opens it, after Send on 0x17 got its reply from the simulator."""
    from kctool.ui.map.dock import MapPanel

    with tempfile.TemporaryDirectory() as tmp:
        for lang, name in (("en", "demo-en.png"), ("zh", "demo-zh.png")):
            i18n.set_language(lang)
            parts = open_demo(Path(tmp), (1600, 980))
            window, controller = parts.window, parts.controller
            window.select_command(0x17)
            window.workbench.send()
            # Other replies (the map dock's own 0xB1 subscription, pushes) arrive too: wait until
            # the reply panel shows the 0x17 answer, not merely the first reply of the session.
            panel = window.workbench.reply_panel
            if not pump_until(lambda: _shows_reply(panel, 0x17), 5.0):
                controller.shutdown()
                sys.exit(f"{name}: the reply panel never showed the 0x17 reply (state {panel.state()!r})")
            # The legend follows the dock's width (hidden below 760 px); show it, as a user would.
            map_panel = window.findChild(MapPanel)
            if map_panel is not None and not map_panel.act_legend.isChecked():
                map_panel.act_legend.trigger()
            for _ in range(5):
                app.processEvents()
            path = out / name
            window.grab().save(str(path))
            print(path)
            close(app, window, controller)


def main() -> int:
    app = start()
    out = OUT
    if "--demo" in sys.argv[1:]:
        demo(app, out)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        store = PresetStore(Path(tmp) / "presets")
        site = store.create_folder("Warehouse A")
        store.create(site, "dock 3 → charger", p.REGISTRY.get(0xF5), BODY, "tested 2024-05, MRC-3000")
        store.create(site, "go to point 12", p.REGISTRY.get(0x16), {"point_id": "12"})
        store.create("", "run status", p.REGISTRY.get(0x17), {})
        settings = Settings(path=Path(tmp) / "kctool.ini")
        for lang, name in (("en", "main-en.png"), ("zh", "main-zh.png")):
            i18n.set_language(lang)
            window = MainWindow(settings, store)
            window.resize(1600, 980)
            window.show()
            stage(window, store)
            for _ in range(5):
                app.processEvents()
            QTimer.singleShot(0, lambda: None)
            app.processEvents()
            path = out / name
            window.grab().save(str(path))
            print(path)
            close(app, window)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
