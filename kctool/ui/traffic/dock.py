"""The traffic-log dock: filter bar, the log table and the detail pane of the selected row.

The main window puts it in its reserved dock (``window.set_dock_widget("traffic_log", dock)``);
``dock.attach(bridge)`` connects it to a `SessionBridge`'s ``datagram_sent``,
``datagram_received`` and ``anomaly`` signals. Nothing here reads sockets or decodes bytes:
rows, summaries and decoded packets come from `TrafficLogModel`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from PySide6.QtCore import QItemSelectionModel, QModelIndex, Qt, QTimer
from PySide6.QtGui import QAction, QGuiApplication
from PySide6.QtWidgets import (
    QAbstractItemView, QCheckBox, QComboBox, QFileDialog, QHBoxLayout, QHeaderView, QLabel, QLineEdit, QMenu,
    QMessageBox, QSplitter, QTableView, QToolButton, QVBoxLayout, QWidget,
)

from kctool.protocol import REGISTRY
from kctool.ui import i18n
from kctool.ui.traffic.detail import PacketDetail
from kctool.ui.traffic.export import write_csv
from kctool.ui.traffic.model import (
    DEFAULT_CAP, ROW_ROLE, Column, Direction, TrafficFilterProxy, TrafficLogModel, TrafficRow,
)

TEXT_DEBOUNCE_MS = 200


class TrafficLogDock(QWidget):
    """The traffic log (a QWidget; the main window's QDockWidget holds it).

    `cap`: rows kept before the oldest are dropped; `batch_ms`: how long appends are coalesced.
    """

    def __init__(self, parent: QWidget | None = None, *, cap: int = DEFAULT_CAP, batch_ms: int = 50) -> None:
        super().__init__(parent)
        self.setObjectName("TrafficLogDock")
        self._bridge = None
        self._follow = True  # keep the newest row in view until the user scrolls up
        self.model = TrafficLogModel(self, cap=cap, batch_ms=batch_ms)
        self.proxy = TrafficFilterProxy(self)
        self.proxy.setSourceModel(self.model)

        # filter bar
        self.direction_combo = QComboBox()
        for d in (None, Direction.SENT, Direction.RECEIVED, Direction.ANOMALY):
            self.direction_combo.addItem("", d)
        self.direction_combo.currentIndexChanged.connect(self.on_direction_combo_currentIndexChanged)
        self.command_combo = QComboBox()
        self.command_combo.setMaxVisibleItems(24)
        self.command_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.command_combo.setMinimumContentsLength(22)
        self.command_combo.addItem("", None)
        self._commands = sorted(REGISTRY, key=lambda c: c.code)
        for cmd in self._commands:
            self.command_combo.addItem("", cmd.code)
        self.command_combo.currentIndexChanged.connect(self.on_command_combo_currentIndexChanged)
        self.filter_edit = QLineEdit()
        self.filter_edit.setClearButtonEnabled(True)
        self.filter_edit.textChanged.connect(self.on_filter_edit_textChanged)
        self._text_timer = QTimer(self)
        self._text_timer.setSingleShot(True)
        self._text_timer.setInterval(TEXT_DEBOUNCE_MS)
        self._text_timer.timeout.connect(self.on_text_timer_timeout)

        self.pause_button = QToolButton()
        self.pause_button.setCheckable(True)
        self.pause_button.toggled.connect(self.on_pause_button_toggled)
        self.clear_button = QToolButton()
        self.clear_button.clicked.connect(self.on_clear_button_clicked)
        self.export_button = QToolButton()
        self.export_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.export_menu = QMenu(self.export_button)
        self.export_all_action = QAction(self)
        self.export_all_action.triggered.connect(self.on_export_all_action_triggered)
        self.export_filtered_action = QAction(self)
        self.export_filtered_action.triggered.connect(self.on_export_filtered_action_triggered)
        self.export_menu.addActions([self.export_all_action, self.export_filtered_action])
        self.export_button.setMenu(self.export_menu)
        self.status_label = QLabel()
        self.status_label.setObjectName("dimLabel")
        self.background_check = QCheckBox()  # off: the map's polls, pushes and renewals are hidden
        self.background_check.setObjectName("show_background")
        self.background_check.toggled.connect(self.on_background_check_toggled)
        self.clock_check = QCheckBox()  # wall-clock time with ms instead of seconds since the start
        self.clock_check.setObjectName("wall_clock")
        self.clock_check.toggled.connect(self.on_clock_check_toggled)

        bar = QHBoxLayout()
        bar.setContentsMargins(0, 0, 0, 0)
        bar.setSpacing(6)
        bar.addWidget(self.direction_combo)
        bar.addWidget(self.command_combo)
        bar.addWidget(self.filter_edit, 1)
        bar.addWidget(self.pause_button)
        bar.addWidget(self.clear_button)
        bar.addWidget(self.export_button)
        bar.addWidget(self.background_check)
        bar.addWidget(self.clock_check)
        bar.addWidget(self.status_label)
        from kctool.ui.capture import install as install_capture  # Export pcap(ng), Import, Replay, Relay

        self.capture = install_capture(self, bar)

        # the table
        self.view = QTableView()
        self.view.setModel(self.proxy)
        self._setup_view()
        self.view.selectionModel().currentRowChanged.connect(self.on_selection_currentRowChanged)
        sb = self.view.verticalScrollBar()
        sb.valueChanged.connect(self.on_scrollbar_valueChanged)
        sb.rangeChanged.connect(self.on_scrollbar_rangeChanged)
        self.proxy.rowsRemoved.connect(self.on_proxy_rowsRemoved)
        self.proxy.modelReset.connect(self.on_proxy_modelReset)
        self.model.counts_changed.connect(self.on_model_counts_changed)

        self.detail = PacketDetail()
        self.splitter = QSplitter(Qt.Orientation.Horizontal)
        self.splitter.addWidget(self.view)
        self.splitter.addWidget(self.detail)
        self.splitter.setStretchFactor(0, 3)
        self.splitter.setStretchFactor(1, 2)
        self.splitter.setChildrenCollapsible(True)
        self.detail.hide()  # collapsed while no row is selected

        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        lay.setSpacing(4)
        lay.addLayout(bar)
        lay.addWidget(self.splitter, 1)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def _setup_view(self) -> None:
        v = self.view
        v.setWordWrap(False)
        v.setTextElideMode(Qt.TextElideMode.ElideRight)
        v.setShowGrid(False)
        v.setAlternatingRowColors(True)
        v.setSortingEnabled(False)
        v.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        v.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        v.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        v.setVerticalScrollMode(QAbstractItemView.ScrollMode.ScrollPerItem)
        v.setCornerButtonEnabled(False)
        fm = v.fontMetrics()
        vh = v.verticalHeader()
        vh.hide()
        vh.setSectionResizeMode(QHeaderView.ResizeMode.Fixed)  # uniform rows: no per-row size hints
        vh.setDefaultSectionSize(fm.height() + 6)
        hh = v.horizontalHeader()
        hh.setSectionResizeMode(QHeaderView.ResizeMode.Interactive)  # never ResizeToContents: O(rows)
        hh.setStretchLastSection(True)
        hh.setHighlightSections(False)
        pad = 16
        widths = {Column.TIME: fm.horizontalAdvance("00000.000") + pad,
                  Column.DIRECTION: fm.horizontalAdvance("⚠") + pad + 4,
                  Column.ENDPOINT: fm.horizontalAdvance("192.168.100.100:17800") + pad,
                  Column.SEQUENCE: fm.horizontalAdvance("65535") + pad,
                  Column.COMMAND: fm.horizontalAdvance("0xB1 subscribe to pushed status") + pad,
                  Column.EXEC: fm.horizontalAdvance("0x00") + pad,
                  Column.RTT: fm.horizontalAdvance("RTT ms") + pad + 4}
        for col, w in widths.items():
            hh.resizeSection(col, w)

    # public API -------------------------------------------------------------------------------

    def attach(self, bridge) -> None:
        """Log `bridge`'s datagrams and anomalies (a SessionBridge; any earlier one is detached)."""
        if self._bridge is not None:
            self.detach()
        self._bridge = bridge
        bridge.datagram_sent.connect(self.on_bridge_datagram_sent)
        bridge.datagram_received.connect(self.on_bridge_datagram_received)
        bridge.anomaly.connect(self.on_bridge_anomaly)

    def detach(self) -> None:
        """Stop logging the attached bridge (rows already logged stay)."""
        bridge, self._bridge = self._bridge, None
        if bridge is None:
            return
        for signal, slot in ((bridge.datagram_sent, self.on_bridge_datagram_sent),
                             (bridge.datagram_received, self.on_bridge_datagram_received),
                             (bridge.anomaly, self.on_bridge_anomaly)):
            try:
                signal.disconnect(slot)
            except (RuntimeError, TypeError):  # the bridge is already gone
                pass

    @property
    def bridge(self):
        return self._bridge

    def set_paused(self, paused: bool) -> None:
        self.pause_button.setChecked(paused)

    def clear(self) -> None:
        self.model.clear()
        self.detail.clear()

    def set_filters(self, *, command: int | None = None, direction: Direction | None = None,
                    text: str = "") -> None:
        """Set the filter bar (and apply it at once, without the typing debounce)."""
        for combo, value in ((self.command_combo, command), (self.direction_combo, direction)):
            i = combo.findData(value)
            combo.blockSignals(True)
            combo.setCurrentIndex(max(i, 0))
            combo.blockSignals(False)
        self.filter_edit.blockSignals(True)
        self.filter_edit.setText(text)
        self.filter_edit.blockSignals(False)
        self._text_timer.stop()
        self.proxy.set_filters(command=command, direction=direction, text=text)
        self.on_model_counts_changed()

    def visible_rows(self) -> list[TrafficRow]:
        """The rows the filter lets through, oldest first."""
        return self.proxy.source_rows()

    def export_csv(self, path: Path | str, *, filtered: bool = False) -> int:
        """Write all rows (or only those the filter shows) as CSV (`export.FIELDS`); returns the
        number of rows. Pending rows are flushed first. Raises OSError."""
        self.model.flush()
        rows = self.visible_rows() if filtered else self.model.rows()
        return write_csv(path, self.model.records(rows))

    def select_row(self, proxy_row: int) -> None:
        """Select a row of the (filtered) table, which shows it in the detail pane."""
        idx = self.proxy.index(proxy_row, 0)
        self.view.selectionModel().setCurrentIndex(
            idx, QItemSelectionModel.SelectionFlag.ClearAndSelect | QItemSelectionModel.SelectionFlag.Rows)

    def following(self) -> bool:
        """True while the table keeps the newest row in view."""
        return self._follow

    # translation ------------------------------------------------------------------------------

    def retranslate(self, *_args: Any) -> None:
        lang = i18n.lang()
        for i, text in enumerate((self.tr("All directions"), self.tr("→ Sent"), self.tr("← Received"),
                                  self.tr("⚠ Anomalies"))):
            self.direction_combo.setItemText(i, text)
        self.command_combo.setItemText(0, self.tr("All commands"))
        for i, cmd in enumerate(self._commands, start=1):
            self.command_combo.setItemText(i, f"{cmd.hex} {cmd.name(lang)}")
        self.filter_edit.setPlaceholderText(self.tr("Filter: text, endpoint, command or hex bytes…"))
        self.filter_edit.setToolTip(self.tr("Matches the summary, the endpoint, the command's code and "
                                            "names, and the raw bytes as hex (\"17 00 1c\")"))
        self.pause_button.setText(self.tr("Pause"))
        self.pause_button.setToolTip(self.tr("Stop adding rows (datagrams are still counted)"))
        self.clear_button.setText(self.tr("Clear"))
        self.clear_button.setToolTip(self.tr("Remove every row"))
        self.export_button.setText(self.tr("Export CSV"))
        self.export_all_action.setText(self.tr("All rows…"))
        self.export_filtered_action.setText(self.tr("Filtered rows…"))
        self.background_check.setText(self.tr("Show background traffic"))
        self.background_check.setToolTip(self.tr("The map's status polling, pushed status (0xAF/0xB0) and "
                                                 "subscription renewals: hidden unless checked, counted "
                                                 "in the status line"))
        self.clock_check.setText(self.tr("Wall clock"))
        self.clock_check.setToolTip(self.tr("Show the time of day with milliseconds instead of seconds "
                                            "since the first row"))
        self.on_model_counts_changed()

    # slots ------------------------------------------------------------------------------------

    def on_bridge_datagram_sent(self, ev) -> None:
        self.model.append_event(ev)

    def on_bridge_datagram_received(self, ev) -> None:
        self.model.append_event(ev)

    def on_bridge_anomaly(self, ev) -> None:
        self.model.append_event(ev)

    def on_direction_combo_currentIndexChanged(self, _index: int) -> None:
        self.proxy.set_direction(self.direction_combo.currentData())
        self.on_model_counts_changed()

    def on_command_combo_currentIndexChanged(self, _index: int) -> None:
        self.proxy.set_command(self.command_combo.currentData())
        self.on_model_counts_changed()

    def on_filter_edit_textChanged(self, _text: str) -> None:
        self._text_timer.start()

    def on_text_timer_timeout(self) -> None:
        self.proxy.set_text(self.filter_edit.text())
        self.on_model_counts_changed()

    def on_pause_button_toggled(self, checked: bool) -> None:
        self.model.set_paused(checked)

    def on_clear_button_clicked(self) -> None:
        self.clear()

    def on_export_all_action_triggered(self) -> None:
        self._export_dialog(filtered=False)

    def on_export_filtered_action_triggered(self) -> None:
        self._export_dialog(filtered=True)

    def _export_dialog(self, *, filtered: bool) -> None:
        path, _ = QFileDialog.getSaveFileName(self, self.tr("Export traffic log"), "traffic.csv",
                                              self.tr("CSV files (*.csv)"))
        if not path:
            return
        QGuiApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            n = self.export_csv(path, filtered=filtered)
        except OSError as e:
            QGuiApplication.restoreOverrideCursor()
            QMessageBox.warning(self, self.tr("Export traffic log"),
                                self.tr("Cannot write {path}: {error}").format(path=path, error=e.strerror or e))
            return
        QGuiApplication.restoreOverrideCursor()
        self.status_label.setText(self.tr("{n} rows written to {name}").format(n=n, name=Path(path).name))

    def on_selection_currentRowChanged(self, current: QModelIndex, _previous: QModelIndex) -> None:
        row = current.data(ROW_ROLE) if current.isValid() else None
        if row is None:
            self.detail.clear()
            self.detail.hide()  # nothing selected: the table takes the whole width
            return
        if not self.detail.isVisible():
            self.detail.show()
            w = max(self.splitter.width(), 400)
            self.splitter.setSizes([int(w * 0.6), int(w * 0.4)])
        self.detail.show_row(row, self.model.packet(row), self.model)

    def on_background_check_toggled(self, on: bool) -> None:
        self.proxy.set_show_background(on)
        self.on_model_counts_changed()

    def on_clock_check_toggled(self, on: bool) -> None:
        self.model.set_wall_clock(on)

    def on_scrollbar_valueChanged(self, value: int) -> None:
        self._follow = value >= self.view.verticalScrollBar().maximum()

    def on_scrollbar_rangeChanged(self, _minimum: int, maximum: int) -> None:
        if self._follow:
            self.view.verticalScrollBar().setValue(maximum)

    def on_proxy_rowsRemoved(self, _parent: QModelIndex, first: int, last: int) -> None:
        # the cap dropped the oldest rows: keep the rows the user is reading where they are
        if first == 0 and not self._follow:
            sb = self.view.verticalScrollBar()
            sb.setValue(max(0, sb.value() - (last + 1)))

    def on_proxy_modelReset(self) -> None:
        self._follow = True

    def on_model_counts_changed(self) -> None:
        m = self.model
        rows = m.rowCount()
        if self.proxy.is_filtering_by_user():
            parts = [self.tr("{shown} of {rows} rows").format(shown=self.proxy.rowCount(), rows=rows)]
        else:
            parts = [self.tr("{rows} rows").format(rows=rows - (0 if self.proxy.shows_background else m.background))]
        if m.background:
            parts.append(self.tr("{n} background hidden").format(n=m.background) if not self.proxy.shows_background
                         else self.tr("{n} background").format(n=m.background))
        if m.dropped:
            parts.append(self.tr("{n} oldest dropped").format(n=m.dropped))
        if m.paused:
            parts.append(self.tr("paused: {n} not logged").format(n=m.missed))
        elif m.missed:
            parts.append(self.tr("{n} not logged while paused").format(n=m.missed))
        self.status_label.setText(" · ".join(parts))
        self.export_filtered_action.setEnabled(self.proxy.is_filtering_by_user())
