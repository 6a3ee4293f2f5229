"""How the workbench's parts are arranged: side by side (the Commands workspace: form | request
bytes over the reply) or stacked (the Drive workspace, a narrow workbench beside a large map:
the drive picker, form and Send over the reply, which gets the whole width for its values, the
request bytes a fourth tab of the reply beside Fields, Raw and Diagnostics).

The workspaces choose (`Layout.compact`); the parts move between the splitters, nothing is
rebuilt, so the form's values, the reply shown and the bytes stay as they are.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QWidget

if TYPE_CHECKING:  # pragma: no cover
    from kctool.ui.workbench import Workbench


class WorkbenchArrangement:
    # stacked: the form's share of the height (0x16's fields at 1280×720, the reply keeping its
    # banner and ≥ 15 rows of fields)
    STACKED_FORM_SHARE = 0.42

    def __init__(self, bench: Workbench, form_box: QWidget, request_box: QWidget, reply_box: QWidget) -> None:
        self.bench, self.form_box, self.request_box, self.reply_box = bench, form_box, request_box, reply_box
        self.stacked = False
        self._wide_sizes: list[int] = []
        self._stacked_sizes: list[int] | None = None

    def set_stacked(self, on: bool) -> None:
        if on == self.stacked:
            return
        self.stacked = on
        b = self.bench
        ms = b.main_splitter
        if on:
            self._wide_sizes = ms.sizes()
            b.reply_panel.tabs.addTab(self.request_box, "")  # out of the right splitter
            ms.insertWidget(1, self.reply_box)  # the reply under the form, the full width
            b.right_splitter.setParent(b)
            b.right_splitter.hide()
            self.reply_box.layout().setContentsMargins(6, 2, 6, 2)
            ms.setOrientation(Qt.Orientation.Vertical)
            h = max(ms.height(), 400)
            ms.setSizes(self._stacked_sizes or self._stacked_split(h))
        else:
            self._stacked_sizes = ms.sizes()
            b.right_splitter.insertWidget(0, self.request_box)  # its tab goes with it
            b.right_splitter.insertWidget(1, self.reply_box)
            self.reply_box.layout().setContentsMargins(8, 8, 8, 8)
            ms.insertWidget(1, b.right_splitter)
            self.request_box.show()  # a tab page not in front was hidden by the tab widget
            b.right_splitter.show()
            ms.setOrientation(Qt.Orientation.Horizontal)
            ms.setSizes(self._wide_sizes)
        # the tab names the reply: its own title line would only take a row of it
        b.reply_panel.title.setVisible(not on)
        b.drive_picker.setVisible(on)
        b.command_title.setVisible(not on)  # the picker names the command
        b.retranslate()

    def _stacked_split(self, h: int) -> list[int]:
        form = int(h * self.STACKED_FORM_SHARE)
        return [form, h - form]

    def retranslate(self) -> None:
        tabs = self.bench.reply_panel.tabs
        i = tabs.indexOf(self.request_box)
        if i >= 0:
            tabs.setTabText(i, QCoreApplication.translate("Workbench", "Request bytes"))
            tabs.setTabToolTip(i, QCoreApplication.translate(
                "Workbench", "The request as it will go on the wire: 16 bytes a row, or 8 where the pane is narrow"))

    def default_sizes(self) -> None:
        """The split as on first start: side by side 42 % form, the request bytes a third of the
        height over the reply (≥ 15 rows at 1280×720); stacked, `STACKED_FORM_SHARE` form."""
        b = self.bench
        if self.stacked:
            b.main_splitter.setSizes(self._stacked_split(max(b.main_splitter.height(), 400)))
            return
        w = max(b.width(), 800)
        b.main_splitter.setSizes([int(w * 0.42), int(w * 0.58)])
        h = max(b.height(), 500)
        b.right_splitter.setSizes([int(h * 0.33), int(h * 0.67)])

    def splitter_states(self) -> tuple[bytes, bytes]:
        """The side-by-side split (main, right) to remember; a splitter's state holds its
        orientation, so the stacked one is never what is saved."""
        stacked = self.stacked
        if stacked:
            self.set_stacked(False)
        try:
            return self.bench.main_splitter.saveState(), self.bench.right_splitter.saveState()
        finally:
            if stacked:
                self.set_stacked(True)

    def show_reply_fields(self) -> None:
        """Stacked: a request went out, the reply's fields come to the front."""
        tabs = self.bench.reply_panel.tabs
        if self.stacked and tabs.currentWidget() is self.request_box:
            tabs.setCurrentIndex(0)
