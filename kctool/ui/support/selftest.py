"""``kctool --demo --self-test``: open the window, wait for its first paint, print what loaded
and exit — 0 when the map, both translations (ours and Qt's qtbase_zh_CN) and the built-in
simulator are there, 1 otherwise. The report line also goes to ``$KCTOOL_SELF_TEST_REPORT`` when
set (a windowed Windows build has no stdout). Used by the installed-wheel test and the frozen build's smoke
test, where "it opens" must be proven without a person looking."""

from __future__ import annotations

import json
import os

from PySide6.QtCore import QEvent, QLibraryInfo, QObject, QTimer, QTranslator
from PySide6.QtWidgets import QApplication

from kctool.resources import resource_path
from kctool.ui.parts import AppParts

TIMEOUT_MS = 60_000


def translations() -> dict[str, bool]:
    ours = QTranslator()
    qt = QTranslator()
    return {"kctool_zh_CN": ours.load(str(resource_path("i18n", "kctool_zh_CN.qm"))),
            "qtbase_zh_CN": qt.load("qtbase_zh_CN", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath))}


def report(parts: AppParts) -> dict:
    window = parts.window
    site = parts.docks.map.view.site if parts.docks is not None else None
    server = parts.controller.server
    attrs = getattr(getattr(site, "header", None), "attrs", {}) if site is not None else {}
    from kctool.ui import i18n

    before = i18n.lang()
    i18n.set_language("en")
    en_title = window.windowTitle()
    i18n.set_language("zh")
    zh_title = window.windowTitle()  # the window, retranslated: our catalogue is really in use
    i18n.set_language(before)
    out = {
        "painted": True,
        "map": attrs.get("name") if site is not None else None,
        "map_points": len(site.points) if site is not None else 0,
        "translations": translations(),
        "simulator": [list(a) for a in server.addresses] if server is not None else None,
        "window_title": {"en": en_title, "zh": zh_title},
    }
    out["chinese"] = zh_title != en_title and any("\u4e00" <= ch <= "\u9fff" for ch in zh_title)
    out["ok"] = bool(out["map"] and all(out["translations"].values()) and out["chinese"] and out["simulator"])
    return out


class _FirstPaint(QObject):
    def __init__(self, parts: AppParts) -> None:
        super().__init__(parts.window)
        self.parts, self.done = parts, False

    def eventFilter(self, obj, event) -> bool:  # noqa: N802 - Qt's name
        if event.type() == QEvent.Type.Paint and not self.done:
            self.done = True
            QTimer.singleShot(0, self.finish)
        return False

    def finish(self, timed_out: bool = False) -> None:
        result = {"painted": False, "ok": False} if timed_out else report(self.parts)
        line = "self-test: " + json.dumps(result, ensure_ascii=False)
        print(line, flush=True)
        report_to = os.environ.get("KCTOOL_SELF_TEST_REPORT")  # a windowed build has no stdout
        if report_to:
            with open(report_to, "w", encoding="utf-8") as f:
                f.write(line + "\n")
        QApplication.exit(0 if result["ok"] else 1)


def arm_self_test(parts: AppParts) -> None:
    watcher = _FirstPaint(parts)
    parts.window.installEventFilter(watcher)
    QTimer.singleShot(TIMEOUT_MS, lambda: watcher.done or watcher.finish(timed_out=True))
