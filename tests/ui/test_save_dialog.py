"""The live docks' exports through their buttons and menu actions: the file dialog picks the
path, the file is written, a failing write is a warning naming the file (never a traceback),
and cancelling writes nothing (kctool.ui.save_dialog)."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFileDialog, QMessageBox

from kctool import protocol as p
from kctool.live.export import read_csv
from kctool.ui.events.dock import EventsDock
from kctool.ui.live_text import render
from kctool.ui.plots.dock import PlotDock
from kctool.ui.plots.live import LiveValues


@pytest.fixture
def dialogs(monkeypatch):
    """Answers the save dialog with `answer["path"]` and records the warnings shown."""
    answer = {"path": "", "asked": []}
    warnings = []

    def ask(parent, title, name, file_filter):  # noqa: ANN001
        answer["asked"].append((title, name, file_filter))
        return answer["path"], file_filter

    monkeypatch.setattr(QFileDialog, "getSaveFileName", ask)
    monkeypatch.setattr(QMessageBox, "warning", lambda parent, title, text: warnings.append((title, text)))
    return answer, warnings


def test_events_export_button_writes_warns_and_cancels(qtbot, tmp_path, dialogs):
    answer, warnings = dialogs
    live = LiveValues(100)
    dock = EventsDock(live)
    qtbot.addWidget(dock)
    live.feed(p.decode(p.encode_reply(0xAF, {"abnormal_events": [{"event_code": 0x2004, "level": 2}]})))
    answer["path"] = str(tmp_path / "events.csv")
    qtbot.mouseClick(dock.export_button, Qt.MouseButton.LeftButton)
    assert answer["asked"] == [("Export events", "events.csv", "CSV (*.csv)")]
    assert [r[2] for r in read_csv(tmp_path / "events.csv")[1:]] == ["0x2004"] and warnings == []
    (tmp_path / "a-file").write_text("")
    bad = tmp_path / "a-file" / "events.csv"  # its folder is a file: the write fails
    answer["path"] = str(bad)
    qtbot.mouseClick(dock.export_button, Qt.MouseButton.LeftButton)
    assert len(warnings) == 1 and warnings[0][0] == "Export failed" and warnings[0][1].startswith(f"{bad}: ")
    answer["path"] = ""  # cancelled
    qtbot.mouseClick(dock.export_button, Qt.MouseButton.LeftButton)
    assert len(warnings) == 1 and sorted(f.name for f in tmp_path.iterdir()) == ["a-file", "events.csv"]


def test_plot_exports_report_what_they_wrote(qtbot, tmp_path, settings, dialogs):
    answer, warnings = dialogs
    live = LiveValues(1000)
    dock = PlotDock(live, settings)
    qtbot.addWidget(dock)
    dock.resize(900, 500)
    dock.show()
    qtbot.waitExposed(dock)
    dock.plot_field(0x17, "battery")
    t0 = live.now() - 30 * 0.05
    for i in range(30):
        live.feed(p.decode(p.encode_reply(0x17, {"battery": 0.9 - i * 0.001})), t0 + i * 0.05)
    dock.redraw()
    messages = []
    dock.message.connect(lambda m: messages.append(render(m)))  # a Msg record, shown in the language
    answer["path"] = str(tmp_path / "plot.csv")
    dock.actions_.export_csv_dialog()
    rows = len(read_csv(tmp_path / "plot.csv")) - 1
    assert rows == 30 and messages == [f"{rows} row(s) written to {tmp_path / 'plot.csv'}"]
    answer["path"] = str(tmp_path / "plot.png")
    dock.actions_.export_png_dialog()
    assert (tmp_path / "plot.png").stat().st_size > 0 and messages[-1] == f"Plot written to {tmp_path / 'plot.png'}"
    (tmp_path / "a-file").write_text("")
    answer["path"] = str(tmp_path / "a-file" / "plot.csv")  # its folder is a file: the write fails
    dock.actions_.export_csv_dialog()
    assert len(messages) == 2 and [w[0] for w in warnings] == ["Export failed"]
    assert answer["asked"][0][1:] == ("plot.csv", "CSV (*.csv)") and answer["asked"][1][1:] == ("plot.png", "PNG (*.png)")
