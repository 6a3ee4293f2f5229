"""The replay window: play/pause, 1×/5×/max, a time slider, what has been delivered."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QComboBox, QHBoxLayout, QLabel, QPushButton, QSlider, QVBoxLayout, QWidget,
)

from kctool.capture.replay import SPEEDS
from kctool.ui import i18n
from kctool.ui.capture.replay import ReplayController

SLIDER_STEPS = 1000


def _clock(t: float) -> str:
    m, s = divmod(max(t, 0.0), 60.0)
    return f"{int(m):d}:{s:06.3f}"


class ReplayWindow(QWidget):
    """A tool window over a `ReplayController` (it owns none of the views it feeds)."""

    def __init__(self, controller: ReplayController, name: str, parent: QWidget | None = None) -> None:
        super().__init__(parent, Qt.WindowType.Window)
        self.setObjectName("ReplayWindow")
        self.controller = controller
        self.name = name
        self.play_button = QPushButton()
        self.play_button.setObjectName("replayPlay")
        self.play_button.clicked.connect(self.on_play_button_clicked)
        self.speed_combo = QComboBox()
        for s in SPEEDS:
            self.speed_combo.addItem("", s)
        self.speed_combo.currentIndexChanged.connect(self.on_speed_combo_currentIndexChanged)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, SLIDER_STEPS)
        self.slider.sliderReleased.connect(self.on_slider_sliderReleased)
        self.slider.actionTriggered.connect(self.on_slider_actionTriggered)
        self.time_label = QLabel()
        self.count_label = QLabel()
        self.count_label.setObjectName("dimLabel")
        row = QHBoxLayout()
        row.addWidget(self.play_button)
        row.addWidget(self.speed_combo)
        row.addWidget(self.slider, 1)
        row.addWidget(self.time_label)
        lay = QVBoxLayout(self)
        lay.addLayout(row)
        lay.addWidget(self.count_label)
        controller.position_changed.connect(self.on_controller_position_changed)
        controller.state_changed.connect(self.on_controller_state_changed)
        i18n.language().changed.connect(self.retranslate)
        self.retranslate()
        self.resize(560, self.sizeHint().height())

    def retranslate(self, *_a: Any) -> None:
        self.setWindowTitle(self.tr("Replay: {name}").format(name=self.name))
        for i, text in enumerate((self.tr("1×"), self.tr("5×"), self.tr("max"))):
            self.speed_combo.setItemText(i, text)
        self.speed_combo.setToolTip(self.tr("Replay speed against the recorded times"))
        self.slider.setToolTip(self.tr("Drag to jump in the recording; what lies before is skipped"))
        self.on_controller_state_changed(self.controller.playing)
        self.on_controller_position_changed(self.controller.position())

    # slots ----------------------------------------------------------------------------------------
    def on_play_button_clicked(self) -> None:
        if self.controller.playing:
            self.controller.pause()
        else:
            self.controller.play()

    def on_speed_combo_currentIndexChanged(self, _i: int) -> None:
        self.controller.set_speed(float(self.speed_combo.currentData()))

    def _slider_time(self, value: int) -> float:
        return self.controller.duration * value / SLIDER_STEPS

    def on_slider_sliderReleased(self) -> None:
        self.controller.seek(self._slider_time(self.slider.value()))

    def on_slider_actionTriggered(self, action: int) -> None:
        if not self.slider.isSliderDown():  # a click on the track or a key: jump at once
            self.controller.seek(self._slider_time(self.slider.sliderPosition()))

    def on_controller_position_changed(self, t: float) -> None:
        d = self.controller.duration
        if not self.slider.isSliderDown():
            self.slider.blockSignals(True)
            self.slider.setValue(int(SLIDER_STEPS * t / d) if d > 0 else (SLIDER_STEPS if t else 0))
            self.slider.blockSignals(False)
        self.time_label.setText(f"{_clock(t)} / {_clock(d)}")
        self.count_label.setText(self.tr("{n} of {total} datagrams replayed").format(
            n=self.controller.clock.next, total=len(self.controller.plan.items)))

    def on_controller_state_changed(self, playing: bool) -> None:
        self.play_button.setText(self.tr("Pause") if playing else self.tr("Play"))

    def closeEvent(self, event) -> None:  # noqa: N802 - Qt's name
        self.controller.pause()
        super().closeEvent(event)
