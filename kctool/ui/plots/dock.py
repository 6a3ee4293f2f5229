"""The plot dock: live plots of any numeric field, by its registry path.

Series come from "Plot this field" (reply panel, traffic log detail, status strip) or "Add
field". Toolbar: sliding window (10 s … 10 min), pause/resume (recording goes on), clear,
autoscale, stacked plots or one plot with own y axes, XY trajectory, export of the visible
window (CSV, PNG), presets and the buffer bound, optional UDP JSON publishing.

The setup (`PlotSetup`) is stored in the settings on every change, so it comes back with the
window layout; named presets live beside it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QBuffer, QIODevice, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QComboBox, QHBoxLayout, QLabel, QListWidget, QListWidgetItem, QMenu, QSizePolicy, QSplitter, QStackedWidget, QStyle,
    QToolButton, QVBoxLayout, QWidget,
)

from kctool.errors import KctoolError
from kctool.live.export import window_csv, write_atomic
from kctool.live.setup import WINDOWS_S, XY_SOURCES, PlotSetup
from kctool.ui import i18n
from kctool.ui.live_text import Msg
from kctool.ui.plots.actions import PlotActions, PlotPresets
from kctool.ui.plots.canvas import PALETTE, PlotCanvas
from kctool.ui.plots.live import LiveValues
from kctool.ui.plots.publish import Publisher
from kctool.ui.plots.xy import XYPlot

#: redraw period (ms): 20 frames a second at most, only when something changed
FRAME_MS = 50
KEY_ROLE = Qt.ItemDataRole.UserRole + 1
#: the dock asks for this much height (px) when a series is plotted
MIN_HEIGHT = 260


class PlotDock(QWidget):
    """Signals:
        message(object): one line for the status bar (exported, preset saved, …), a Msg or plain text."""

    message = Signal(object)  # a live_text.Msg (shown again in a new language) or plain text

    def __init__(self, live: LiveValues, settings: Any = None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("plotDock")
        self.live = live
        self.settings = settings
        self.setup = PlotSetup()
        self.paused = False
        self._frozen_now: float | None = None
        self._dirty = True
        self.presets = PlotPresets(settings)
        self.actions_ = PlotActions(self)
        self._build()
        self.publisher = Publisher(live, lambda: [f"0x{c:02X}:{p}" for c, p in self.setup.series], self)
        live.sampled.connect(self.on_live_sampled)
        self.timer = QTimer(self)
        self.timer.setInterval(FRAME_MS)
        self.timer.timeout.connect(self.on_timer_timeout)
        self.timer.start()
        i18n.language().changed.connect(self.retranslate)
        self._restore()
        self.retranslate()

    # construction -----------------------------------------------------------------------------
    def _tool(self, checkable: bool = False) -> QToolButton:
        b = QToolButton()
        b.setCheckable(checkable)
        b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        b.setAutoRaise(True)
        self.bar.addWidget(b)
        return b

    def _build(self) -> None:
        self.bar = QHBoxLayout()
        self.bar.setContentsMargins(0, 0, 0, 0)
        self.bar.setSpacing(2)
        self.window_combo = QComboBox()
        for s in WINDOWS_S:
            self.window_combo.addItem("", s)
        self.window_combo.currentIndexChanged.connect(self.on_window_combo_changed)
        self.window_label = QLabel()
        self.bar.addWidget(self.window_label)
        self.bar.addWidget(self.window_combo)
        self.pause_button = self._tool(True)
        self.pause_button.setObjectName("plotPause")
        self.pause_button.toggled.connect(self.set_paused)
        self.clear_button = self._tool()
        self.clear_button.clicked.connect(self.clear)
        self.autoscale_button = self._tool(True)
        self.autoscale_button.setChecked(True)
        self.autoscale_button.toggled.connect(self.on_autoscale_toggled)
        self.layout_combo = QComboBox()
        self.layout_combo.addItem("", "stacked")
        self.layout_combo.addItem("", "axes")
        self.layout_combo.currentIndexChanged.connect(self.on_layout_combo_changed)
        self.bar.addWidget(self.layout_combo)
        self.xy_button = self._tool(True)
        self.xy_button.toggled.connect(self.on_xy_toggled)
        self.add_button = self._tool()
        self.add_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.add_menu = QMenu(self)
        self.add_menu.aboutToShow.connect(lambda: self.actions_.fill_add_menu(self.add_menu))
        self.add_button.setMenu(self.add_menu)
        self.export_button = self._tool()
        self.export_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        m = QMenu(self)
        self.csv_action = m.addAction("")
        self.csv_action.triggered.connect(lambda: self.actions_.export_csv_dialog())
        self.png_action = m.addAction("")
        self.png_action.triggered.connect(lambda: self.actions_.export_png_dialog())
        self.export_button.setMenu(m)
        self.more_button = self._tool()
        self.more_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.more_menu = QMenu(self)
        self.more_menu.aboutToShow.connect(lambda: self.actions_.fill_more_menu(self.more_menu))
        self.more_button.setMenu(self.more_menu)
        self.bar.addSpacing(8)

        self._build_body()

    def _build_body(self) -> None:
        """The plots (or the hint, or XY) beside the series list, under the toolbar row."""
        self.canvas = PlotCanvas()
        self.canvas.readout.connect(self.on_canvas_readout)
        self.xy = XYPlot()
        self.hint = QLabel()
        self.hint.setObjectName("dimLabel")
        self.hint.setWordWrap(True)
        self.hint.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.stack = QStackedWidget()
        for w in (self.hint, self.canvas, self.xy):
            self.stack.addWidget(w)
        self.series_list = QListWidget()
        self.series_list.setObjectName("plotSeriesList")
        self.series_list.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.series_list.customContextMenuRequested.connect(self.on_series_list_menu)
        self.series_list.setMinimumWidth(170)
        split = QSplitter(Qt.Orientation.Horizontal)
        split.addWidget(self.stack)
        split.addWidget(self.series_list)
        split.setStretchFactor(0, 5)
        split.setStretchFactor(1, 1)
        split.setChildrenCollapsible(False)
        self.splitter = split
        self.readout_label = QLabel()
        self.readout_label.setObjectName("plotReadout")
        self.readout_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.readout_label.setMinimumWidth(40)
        self.readout_label.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.bar.addWidget(self.readout_label, 1)  # the cursor readout, in the toolbar's row
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.setSpacing(2)
        lay.addLayout(self.bar)
        lay.addWidget(split, 1)

    # series -----------------------------------------------------------------------------------
    def plot_field(self, code: int, path: str) -> bool:
        """Add a series (from any "Plot this field"); False (and a message) if it is not a number."""
        try:
            s = self.live.add_series(code, path)
        except KctoolError as exc:
            self.message.emit(str(exc))
            return False
        pair = (s.ref.command.code, s.ref.path)
        if pair not in self.setup.series:
            self.setup.series.append(pair)
            self._rebuild()
        if self.xy_button.isChecked():
            self.xy_button.setChecked(False)
        self._raise_dock()
        return True

    def remove_series(self, key: str) -> None:
        self.setup.series = [(c, p) for c, p in self.setup.series if f"0x{c:02X}:{p}" != key]
        self._rebuild()

    def series(self):
        """The plotted Series, in the setup's order."""
        out = []
        for c, p in self.setup.series:
            s = self.live.store.series.get(f"0x{c:02X}:{p}")
            if s is not None:
                out.append(s)
        return out

    def _rebuild(self) -> None:
        series = self.series()
        self.canvas.set_series(series, self.setup.layout)
        self.series_list.clear()
        lang = i18n.lang()
        for i, s in enumerate(series):
            item = QListWidgetItem(_list_text(s, lang))
            item.setToolTip(s.key)
            item.setData(KEY_ROLE, s.key)
            item.setForeground(Qt.GlobalColor.black)
            item.setData(Qt.ItemDataRole.DecorationRole, _swatch(PALETTE[i % len(PALETTE)]))
            self.series_list.addItem(item)
        self._show_page()
        self._dirty = True
        self._save()

    def _show_page(self) -> None:
        if self.setup.xy:
            self.stack.setCurrentWidget(self.xy)
        elif self.setup.series:
            self.stack.setCurrentWidget(self.canvas)
        else:
            self.stack.setCurrentWidget(self.hint)

    def _raise_dock(self) -> None:
        dock = self.parentWidget()
        while dock is not None and not hasattr(dock, "toggleViewAction"):
            dock = dock.parentWidget()
        if dock is not None:
            dock.show()
            dock.raise_()
            window = dock.parentWidget()
            if hasattr(window, "resizeDocks") and dock.height() < MIN_HEIGHT:  # room for the plots
                window.resizeDocks([dock], [MIN_HEIGHT + 40], Qt.Orientation.Vertical)

    # state ------------------------------------------------------------------------------------
    def set_window(self, seconds: int) -> None:
        i = self.window_combo.findData(int(seconds))
        if i >= 0:
            self.window_combo.setCurrentIndex(i)

    def set_paused(self, paused: bool) -> None:
        """Pause: the plots stand still (and can be zoomed); recording goes on."""
        self.paused = bool(paused)
        self._frozen_now = self.live.now() if paused else None
        if self.pause_button.isChecked() != self.paused:
            self.pause_button.setChecked(self.paused)
        self._dirty = True
        self.retranslate()
        if not paused:
            self.redraw()

    def clear(self) -> None:
        self.live.store.clear()
        self._dirty = True
        self.redraw()

    def now(self) -> float:
        return self._frozen_now if self._frozen_now is not None else self.live.now()

    def redraw(self) -> None:
        self._dirty = False
        if self.setup.xy:
            self.xy.redraw()
            return
        self.canvas.redraw(self.now(), float(self.setup.window_s), follow=not self.paused)

    def visible_range(self) -> tuple[float, float]:
        return self.canvas.visible_range()

    # setup memory ------------------------------------------------------------------------------
    def apply_setup(self, setup: PlotSetup) -> None:
        for c, p in setup.series:
            self.live.add_series(c, p)
        self.setup = setup
        for w in (self.window_combo, self.layout_combo, self.autoscale_button, self.xy_button):
            w.blockSignals(True)
        self.set_window(setup.window_s)
        self.layout_combo.setCurrentIndex(max(0, self.layout_combo.findData(setup.layout)))
        self.autoscale_button.setChecked(setup.autoscale)
        self.canvas.autoscale = setup.autoscale
        self.xy_button.setChecked(setup.xy)
        for w in (self.window_combo, self.layout_combo, self.autoscale_button, self.xy_button):
            w.blockSignals(False)
        if setup.xy:
            self._xy_sources()
        self._rebuild()
        if setup.problems:
            self.message.emit("; ".join(setup.problems))

    def _restore(self) -> None:
        if self.settings is None:
            self.apply_setup(self.setup)
            return
        text = self.settings.get("plots/setup")
        self.publisher.set_port(self.settings.get("plots/publish_port"))
        if text:
            try:
                data = json.loads(text)
            except (ValueError, RecursionError):  # a damaged settings file: nested 100,000 deep
                data = None
            self.apply_setup(PlotSetup.from_json(data))
        else:
            self.apply_setup(self.setup)

    def _save(self) -> None:
        if self.settings is not None:
            self.settings.set("plots/setup", json.dumps(self.setup.to_json()))

    def save_preset(self, name: str) -> None:
        if self.presets.save(name, self.setup):
            self.message.emit(Msg("PlotDock", QT_TRANSLATE_NOOP("PlotDock", "Plot preset “{name}” saved"),
                name=name.strip()))

    def load_preset(self, name: str) -> bool:
        setup = self.presets.load(name)
        if setup is None:
            return False
        self.apply_setup(setup)
        return True

    def set_buffer_samples(self, n: int) -> None:
        n = max(100, int(n))
        self.live.store.set_capacity(n)
        if self.settings is not None:
            self.settings.set("plots/buffer_samples", n)
        self._dirty = True

    # export -----------------------------------------------------------------------------------
    def export_csv(self, path: Path | str) -> int:
        """The visible window of the plotted series as CSV; returns the number of data rows.
        Raises OSError."""
        t0, t1 = self.visible_range()
        text = window_csv(self.series(), t0, t1, self.live.store.wall_offset, i18n.lang())
        write_atomic(path, text.encode("utf-8"))
        return text.count("\r\n") - 1

    def export_png(self, path: Path | str) -> None:
        widget = self.stack.currentWidget()
        buf = QBuffer()
        buf.open(QIODevice.OpenModeFlag.WriteOnly)
        widget.grab().save(buf, "PNG")
        write_atomic(path, bytes(buf.data()))

    # XY ---------------------------------------------------------------------------------------
    def _xy_sources(self) -> None:
        code = self.setup.xy_source
        xs, ys, angs = (self.live.add_series(code, p) for p in XY_SOURCES[code])
        self.xy.set_sources(xs, ys, angs, self.setup.xy_samples)

    def set_xy(self, on: bool, source: int | None = None) -> None:
        if source is not None and source in XY_SOURCES:
            self.setup.xy_source = source
        self.setup.xy = bool(on)
        if on:
            self._xy_sources()
        if self.xy_button.isChecked() != self.setup.xy:
            self.xy_button.setChecked(self.setup.xy)
        self._show_page()
        self._save()
        self._dirty = True

    def set_xy_samples(self, n: int) -> None:
        """How many of the newest positions the XY trajectory draws (2 … 100 000)."""
        self.setup.xy_samples = max(2, min(100_000, int(n)))
        self.xy.samples = self.setup.xy_samples
        self._save()
        self._dirty = True

    # menus ------------------------------------------------------------------------------------
    # translation ------------------------------------------------------------------------------
    def retranslate(self, *_args) -> None:
        self.window_label.setText(self.tr("Window"))
        for i, s in enumerate(WINDOWS_S):
            self.window_combo.setItemText(i, self.tr("{n} s").format(n=s) if s < 60
                                          else self.tr("{n} min").format(n=s // 60))
        self.pause_button.setText(self.tr("Resume") if self.paused else self.tr("Pause"))
        self.pause_button.setIcon(self.style().standardIcon(
            QStyle.StandardPixmap.SP_MediaPlay if self.paused else QStyle.StandardPixmap.SP_MediaPause))
        self.pause_button.setToolTip(self.tr("Stop the plots moving; values keep recording"))
        self.clear_button.setText(self.tr("Clear"))
        self.clear_button.setToolTip(self.tr("Drop every recorded sample; the series stay"))
        self.autoscale_button.setText(self.tr("Autoscale"))
        self.autoscale_button.setToolTip(self.tr("Fit the y axes to the visible values"))
        self.layout_combo.setItemText(0, self.tr("Stacked"))
        self.layout_combo.setItemText(1, self.tr("One plot, own axes"))
        self.xy_button.setText(self.tr("XY"))
        self.xy_button.setToolTip(self.tr("Trajectory of the last samples of x and y, with heading arrows"))
        self.add_button.setText(self.tr("Add field"))
        self.export_button.setText(self.tr("Export"))
        self.csv_action.setText(self.tr("Visible window as CSV…"))
        self.png_action.setText(self.tr("Plot as PNG…"))
        self.more_button.setText(self.tr("More"))
        self.hint.setText(self.tr("Nothing plotted yet. Right-click a number in a reply, in the traffic "
                                  "log's detail or in the status strip and choose “Plot this field”, or "
                                  "use “Add field”."))
        if self.paused:
            self.readout_label.setText(self.tr("Paused: values keep recording"))
        self.canvas.retranslate()
        lang = i18n.lang()
        for i in range(self.series_list.count()):
            item = self.series_list.item(i)
            s = self.live.store.series.get(item.data(KEY_ROLE))
            if s is not None:
                item.setText(_list_text(s, lang))

    # slots ------------------------------------------------------------------------------------
    def on_live_sampled(self) -> None:
        self._dirty = True

    def on_timer_timeout(self) -> None:
        if self._dirty and self.isVisible() and not (self.paused and not self.setup.xy):
            self.redraw()

    def on_window_combo_changed(self, _index: int) -> None:
        self.setup.window_s = int(self.window_combo.currentData())
        self._save()
        self._dirty = True
        if self.paused:
            self.canvas.redraw(self.now(), float(self.setup.window_s), follow=True)

    def on_layout_combo_changed(self, _index: int) -> None:
        self.setup.layout = self.layout_combo.currentData()
        self._rebuild()

    def on_autoscale_toggled(self, on: bool) -> None:
        self.setup.autoscale = on
        self.canvas.set_autoscale(on)
        self._save()

    def on_xy_toggled(self, on: bool) -> None:
        self.set_xy(on)

    def on_canvas_readout(self, text: str) -> None:
        if text or not self.paused:
            self.readout_label.setText(text)

    def on_series_list_menu(self, pos) -> None:
        item = self.series_list.itemAt(pos)
        if item is None:
            return
        menu = QMenu(self)
        menu.addAction(self.tr("Remove from the plot"), lambda k=item.data(KEY_ROLE): self.remove_series(k))
        menu.exec(self.series_list.viewport().mapToGlobal(pos))



def _list_text(s, lang: str) -> str:
    unit = s.ref.unit()
    return s.ref.label(lang) + (f" [{unit}]" if unit else "")


def _swatch(colour: str):
    from PySide6.QtGui import QColor, QPixmap

    pm = QPixmap(10, 10)
    pm.fill(QColor(colour))
    return pm
