"""The traffic log's capture menu: Export ▸ pcapng / pcap, Import capture, Replay, Relay session.

`install(dock)` adds a "Capture" button to the dock's bar (the dock calls it); `set_views(map_,
live)` adds the map and the live values (plots, status strip) as further targets of imported,
replayed and relayed traffic once the application has them.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from PySide6.QtCore import QObject, Qt
from PySide6.QtGui import QAction, QGuiApplication
from PySide6.QtWidgets import QFileDialog, QMenu, QMessageBox, QToolButton

from kctool.capture import load_capture, open_writer
from kctool.capture.recorder import route_address
from kctool.errors import KctoolError
from kctool.ui import i18n
from kctool.ui.capture.replay import ReplayController
from kctool.ui.capture.source import CaptureSource
from kctool.ui.traffic.model import Direction



class CaptureActions(QObject):
    def __init__(self, dock: Any) -> None:
        super().__init__(dock)
        self.dock = dock
        self.map = self.live = None
        #: endpoints of imported rows, by their data object: id -> (data, src, dst)
        self._endpoints: dict[int, tuple[bytes, tuple, tuple]] = {}
        self.source = CaptureSource(self)  # imports
        self.source.connect_views(log=dock)
        self.replay: ReplayController | None = None
        self.replay_window = None
        self.relay_dialog = None
        self.button = QToolButton()
        self.button.setObjectName("captureButton")
        self.button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self.menu = QMenu(self.button)
        self.export_pcapng_action = QAction(self)
        self.export_pcapng_action.triggered.connect(lambda: self._export_dialog("pcapng"))
        self.export_pcap_action = QAction(self)
        self.export_pcap_action.triggered.connect(lambda: self._export_dialog("pcap"))
        self.import_action = QAction(self)
        self.import_action.triggered.connect(self.on_import_action_triggered)
        self.replay_action = QAction(self)
        self.replay_action.triggered.connect(self.on_replay_action_triggered)
        self.relay_action = QAction(self)
        self.relay_action.triggered.connect(self.on_relay_action_triggered)
        self.menu.addActions([self.export_pcapng_action, self.export_pcap_action])
        self.menu.addSeparator()
        self.menu.addActions([self.import_action, self.replay_action, self.relay_action])
        self.button.setMenu(self.menu)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()

    def retranslate(self, *_a: Any) -> None:
        self.button.setText(self.tr("Capture"))
        self.button.setToolTip(self.tr("pcap/pcapng: export the log, import a capture, replay one, or relay "
                                       "a dispatcher's traffic"))
        self.export_pcapng_action.setText(self.tr("Export pcapng (with summaries)…"))
        self.export_pcap_action.setText(self.tr("Export pcap…"))
        self.import_action.setText(self.tr("Import capture…"))
        self.replay_action.setText(self.tr("Replay capture…"))
        self.relay_action.setText(self.tr("Relay session…"))

    def _filter(self) -> str:
        return self.tr("Captures (*.pcapng *.pcap *.cap);;All files (*)")

    def set_views(self, map_: Any = None, live: Any = None) -> None:
        self.map, self.live = map_, live
        self.source.connect_views(map_=map_, live=live)

    def _wall_offset(self) -> float:
        """wall clock − session clock, as the log shows times (its rows keep session-clock times)."""
        return getattr(self.dock.model, "_wall_offset", time.time() - time.monotonic())

    # export -------------------------------------------------------------------------------------
    def export(self, path: Path | str, fmt: str | None = None) -> int:
        """Every logged datagram (anomaly rows repeat a received one and are left out) with its
        time, endpoints and, in pcapng, the log's one-line summary. Returns the count; raises
        KctoolError."""
        model = self.dock.model
        model.flush()
        offset = self._wall_offset()
        bridge = self.dock.bridge
        port = bridge.local_port if bridge is not None else 0
        routes: dict = {}
        with open_writer(path, fmt) as w:
            for row in model.rows():
                if row.direction is Direction.ANOMALY:
                    continue
                known = self._endpoints.get(id(row.data))
                if known is not None and known[0] is row.data:
                    src, dst = known[1], known[2]
                else:
                    me = routes.get(row.addr) or routes.setdefault(row.addr, route_address(("0.0.0.0", port),
                                                                                           row.addr))
                    src, dst = (me, row.addr) if row.direction is Direction.SENT else (row.addr, me)
                w.write(row.time + offset, src, dst, row.data, model.summary(row))
            return w.count

    def _export_dialog(self, fmt: str) -> None:
        name = "traffic.pcapng" if fmt == "pcapng" else "traffic.pcap"
        filt = self.tr("pcapng captures (*.pcapng)") if fmt == "pcapng" else self.tr("pcap captures (*.pcap)")
        path, _ = QFileDialog.getSaveFileName(self.dock, self.tr("Export traffic log as a capture"), name, filt)
        if not path:
            return
        try:
            n = self.export(path, fmt)
        except (KctoolError, OSError) as exc:
            QMessageBox.warning(self.dock, self.tr("Export traffic log as a capture"), str(exc))
            return
        self.dock.status_label.setText(self.tr("{n} datagrams written to {name}").format(n=n, name=Path(path).name))

    # import -------------------------------------------------------------------------------------
    def import_capture(self, path: Path | str):
        """Decode a capture into the log (and the map and live values): its rows carry the
        capture's own times and endpoints. Returns the `CaptureLog`; raises InputFileError."""
        log = load_capture(path)
        offset = self._wall_offset()
        QGuiApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            self.source.reset()
            for rec in log.records:
                self._endpoints[id(rec.data)] = (rec.data, rec.src, rec.dst)
                self.source.deliver(rec, rec.time - offset)
            self.dock.model.flush()
        finally:
            QGuiApplication.restoreOverrideCursor()
        text = self.tr("{n} datagrams imported from {name}").format(n=len(log.records), name=Path(path).name)
        if log.skipped:
            text += " · " + self.tr("{n} other packets skipped").format(n=log.skipped_total)
        self.dock.status_label.setText(text)
        return log

    def on_import_action_triggered(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self.dock, self.tr("Import capture"), "", self._filter())
        if path:
            try:
                self.import_capture(path)
            except KctoolError as exc:
                QMessageBox.warning(self.dock, self.tr("Import capture"), str(exc))

    # replay -------------------------------------------------------------------------------------
    def open_replay(self, path: Path | str):
        """A replay window over the capture, feeding the log, map and live values as if live."""
        from kctool.ui.capture.window import ReplayWindow

        log = load_capture(path)
        self.close_replay()
        source = CaptureSource(self)
        source.connect_views(log=self.dock, map_=self.map, live=self.live)
        self.replay = ReplayController(log.records, source, self)
        self.replay_window = ReplayWindow(self.replay, Path(path).name, self.dock.window())
        self.replay_window.show()
        return self.replay_window

    def close_replay(self) -> None:
        if self.replay_window is not None:
            self.replay_window.close()
            self.replay_window.deleteLater()
        if self.replay is not None:
            self.replay.pause()
            self.replay.source.disconnect_views()
        self.replay = self.replay_window = None

    def on_replay_action_triggered(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self.dock, self.tr("Replay capture"), "", self._filter())
        if path:
            try:
                self.open_replay(path)
            except KctoolError as exc:
                QMessageBox.warning(self.dock, self.tr("Replay capture"), str(exc))

    # relay --------------------------------------------------------------------------------------
    def open_relay(self):
        from kctool.ui.capture.relay import RelayDialog

        if self.relay_dialog is None:
            source = CaptureSource(self)
            source.connect_views(log=self.dock, map_=self.map, live=self.live)
            self.relay_dialog = RelayDialog(source, self.dock.window())
        if self.relay_dialog.isVisible():
            self.relay_dialog.raise_()  # opened again: bring it forward
        self.relay_dialog.show()
        return self.relay_dialog

    def on_relay_action_triggered(self) -> None:
        self.open_relay()

    def shutdown(self) -> None:
        self.close_replay()
        if self.relay_dialog is not None:
            self.relay_dialog.stop()


def install(dock: Any, bar: Any) -> CaptureActions:
    """Add the Capture button to the traffic log's bar; the dock keeps it as ``dock.capture``."""
    actions = CaptureActions(dock)
    bar.insertWidget(bar.indexOf(dock.export_button) + 1, actions.button)
    dock.export_menu.addSeparator()  # Export ▸ pcapng / pcap, beside the CSV entries
    dock.export_menu.addActions([actions.export_pcapng_action, actions.export_pcap_action])
    return actions
