"""The plot dock's menus and dialogs (add field, export, presets, buffer, publishing) and the
named plot presets, kept apart from the dock's view code."""

from __future__ import annotations

import json
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject
from PySide6.QtWidgets import QInputDialog, QMenu

from kctool.live.fields import plottable_paths
from kctool.live.publish import DEFAULT_PORT
from kctool.live.series import DEFAULT_RATE_HZ
from kctool.live.setup import XY_SOURCES, PlotSetup
from kctool.protocol import REGISTRY
from kctool.ui import i18n
from kctool.ui.live_text import Msg
from kctool.ui.save_dialog import save_with_dialog


class PlotPresets:
    """Named plot setups in the settings (``plots/presets``, JSON: name → setup)."""

    def __init__(self, settings: Any) -> None:
        self.settings = settings

    def all(self) -> dict[str, dict]:
        if self.settings is None:
            return {}
        try:
            data = json.loads(self.settings.get("plots/presets") or "{}")
        except (ValueError, RecursionError):  # a damaged settings file: nested 100,000 deep
            return {}
        return data if isinstance(data, dict) else {}

    def names(self) -> list[str]:
        return sorted(self.all())

    def save(self, name: str, setup: PlotSetup) -> bool:
        name = name.strip()
        if not name or self.settings is None:
            return False
        data = self.all()
        data[name] = setup.to_json()
        self.settings.set("plots/presets", json.dumps(data, ensure_ascii=False))
        return True

    def load(self, name: str) -> PlotSetup | None:
        data = self.all().get(name)
        return None if data is None else PlotSetup.from_json(data)

    def delete(self, name: str) -> None:
        data = self.all()
        if data.pop(name, None) is not None and self.settings is not None:
            self.settings.set("plots/presets", json.dumps(data, ensure_ascii=False))


class PlotActions(QObject):
    """What the dock's "Add field", "Export" and "More" buttons open."""

    def __init__(self, dock: Any) -> None:
        super().__init__(dock)
        self.dock = dock

    def fill_add_menu(self, menu: QMenu) -> None:
        menu.clear()
        lang = i18n.lang()
        for cmd in REGISTRY:
            refs = list(plottable_paths(cmd))
            if not refs:
                continue
            sub = menu.addMenu(f"{cmd.hex} {cmd.name(lang)}")
            for ref in refs:
                a = sub.addAction(f"{ref.meta.label(lang)}  ·  {ref.path}")
                a.triggered.connect(lambda _=False, c=cmd.code, p=ref.path: self.dock.plot_field(c, p))

    def fill_more_menu(self, m: QMenu) -> None:
        d = self.dock
        m.clear()
        m.addAction(self.tr("Save setup as preset…"), self.save_preset_dialog)
        names = d.presets.names()
        load = m.addMenu(self.tr("Load preset"))
        delete = m.addMenu(self.tr("Delete preset"))
        for name in names:
            load.addAction(name, lambda n=name: d.load_preset(n))
            delete.addAction(name, lambda n=name: d.presets.delete(n))
        load.setEnabled(bool(names))
        delete.setEnabled(bool(names))
        m.addSeparator()
        xy = m.addMenu(self.tr("XY source"))
        for code in XY_SOURCES:
            cmd = REGISTRY.get(code)
            a = xy.addAction(f"{cmd.hex} {cmd.name(i18n.lang())}", lambda c=code: d.set_xy(True, c))
            a.setCheckable(True)
            a.setChecked(code == d.setup.xy_source)
        m.addAction(self.tr("XY samples…"), self.xy_samples_dialog)
        m.addAction(self.tr("Buffer size…"), self.buffer_dialog)
        pub = m.addAction(self.tr("Publish to PlotJuggler (UDP JSON)…"), self.publish_dialog)
        pub.setCheckable(True)
        pub.setChecked(bool(d.publisher.port))

    def export_csv_dialog(self) -> None:
        d = self.dock
        done = save_with_dialog(d, self.tr("Export the visible window"), "plot.csv", self.tr("CSV (*.csv)"),
                                d.export_csv, failed_title=self.tr("Export failed"))
        if done:
            path, n = done
            d.message.emit(Msg("PlotActions", QT_TRANSLATE_NOOP("PlotActions", "{n} row(s) written to {path}"),
                n=n, path=path))

    def export_png_dialog(self) -> None:
        d = self.dock
        done = save_with_dialog(d, self.tr("Export the plot"), "plot.png", self.tr("PNG (*.png)"), d.export_png,
                                failed_title=self.tr("Export failed"))
        if done:
            d.message.emit(Msg("PlotActions", QT_TRANSLATE_NOOP("PlotActions", "Plot written to {path}"), path=done[0]))

    def save_preset_dialog(self) -> None:
        name, ok = QInputDialog.getText(self.dock, self.tr("Save plot preset"), self.tr("Name"))
        if ok and name.strip():
            self.dock.save_preset(name)

    def buffer_dialog(self) -> None:
        d = self.dock
        minutes = d.live.store.capacity // (60 * DEFAULT_RATE_HZ)
        n, ok = QInputDialog.getInt(d, self.tr("Buffer size"),
                                    self.tr("Minutes kept per series at 20 samples a second"),
                                    max(1, minutes), 1, 24 * 60)
        if ok:
            d.set_buffer_samples(n * 60 * DEFAULT_RATE_HZ)

    def xy_samples_dialog(self) -> None:
        d = self.dock
        n, ok = QInputDialog.getInt(d, self.tr("XY samples"), self.tr("Positions drawn in the XY trajectory"),
                                    d.setup.xy_samples, 2, 100_000)
        if ok:
            d.set_xy_samples(n)

    def publish_dialog(self) -> None:
        d = self.dock
        port, ok = QInputDialog.getInt(d, self.tr("Publish to PlotJuggler"), self.tr("UDP port on 127.0.0.1 (0: off)"),
                                       d.publisher.port or DEFAULT_PORT, 0, 65535)
        if ok:
            d.publisher.set_port(port)
            if d.settings is not None:
                d.settings.set("plots/publish_port", port)
