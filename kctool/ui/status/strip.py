"""The vehicle status strip: one line under the connection bar, in every workspace.

Mode, localisation and confidence, task status and target, battery and charging, speed,
blocked / e-stop, and the age of the newest value — from what the session already receives
(`LiveValues.status`); nothing is sent unless "Poll" is on (0x17 once a second, tagged
``("status", "poll")``). States that need attention get a colour *and* a sign and words
("✖ E-STOP", "⚠ blocked"), never colour alone. A new error event flashes the strip and shows
its meaning. Right-click a value: "Plot this field".
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QPoint, Qt, QTimer, Signal
from PySide6.QtWidgets import QCheckBox, QHBoxLayout, QLabel, QMenu, QWidget

from kctool.live.fields import plottable
from kctool.live.status import STALE_S
from kctool.protocol import REGISTRY
from kctool.ui import i18n

#: how often the age is refreshed (ms), how long a new error flashes (ms) and how fast
AGE_MS = 250
FLASH_MS = 4000
BLINK_MS = 250
POLL_MS = 1000
REFRESH_MS = 100
POLL_TAG = ("status", "poll")
_RUN_STATUS = REGISTRY.lookup("run_status").code

_STYLE = {
    "": "",
    "bad": "background:#b71c1c; color:white; border-radius:3px; padding:0 4px; font-weight:bold;",
    "warn": "background:#ffe082; color:#3e2723; border-radius:3px; padding:0 4px;",
    "ok": "",
}


class StatusStrip(QWidget):
    """Signals:
        plot_requested(int, str): "Plot this field" on a value (command code, path)."""

    plot_requested = Signal(int, str)

    def __init__(self, live: Any, settings: Any = None, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("statusStrip")
        self.live = live
        self.settings = settings
        self.bridge: Any = None
        self.connected = lambda: True
        self.labels: dict[str, QLabel] = {}
        lay = QHBoxLayout(self)
        lay.setContentsMargins(6, 1, 6, 1)
        lay.setSpacing(12)
        for key in ("mode", "localisation", "task", "battery", "speed", "safety", "event"):
            lab = QLabel()
            lab.setObjectName(f"status_{key}")
            lab.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
            lab.customContextMenuRequested.connect(lambda pos, k=key: self.on_label_menu(k, pos))
            lay.addWidget(lab)
            self.labels[key] = lab
        self.labels["event"].hide()
        lay.addStretch(1)
        self.age_label = QLabel()
        self.age_label.setObjectName("status_age")
        lay.addWidget(self.age_label)
        self.poll_check = QCheckBox()
        self.poll_check.setObjectName("statusPoll")
        self.poll_check.toggled.connect(self.on_poll_toggled)
        lay.addWidget(self.poll_check)
        self._flash_left = 0
        self._blink_on = False
        self._flash_event = None
        self.age_timer = QTimer(self)
        self.age_timer.setInterval(AGE_MS)
        self.age_timer.timeout.connect(self.refresh)
        self.age_timer.start()
        self.blink_timer = QTimer(self)
        self.blink_timer.setInterval(BLINK_MS)
        self.blink_timer.timeout.connect(self.on_blink_timer_timeout)
        self.poll_timer = QTimer(self)
        self.poll_timer.setInterval(POLL_MS)
        self.poll_timer.timeout.connect(self.on_poll_timer_timeout)
        self.polls_sent = 0
        # values arrive at up to 20 Hz per source: redraw at most every REFRESH_MS
        self.refresh_timer = QTimer(self)
        self.refresh_timer.setSingleShot(True)
        self.refresh_timer.setInterval(REFRESH_MS)
        self.refresh_timer.timeout.connect(self.refresh)
        live.status_changed.connect(self.on_live_status_changed)
        live.new_errors.connect(self.on_live_new_errors)
        live.events_changed.connect(self.on_live_events_changed)
        i18n.language().changed.connect(self.retranslate)
        if settings is not None:
            self.poll_check.setChecked(settings.get("status/poll"))
        self.retranslate()

    def set_bridge(self, bridge: Any, connected=None) -> None:
        self.bridge = bridge
        if connected is not None:
            self.connected = connected

    # rendering --------------------------------------------------------------------------------
    def _item_text(self, item: str) -> str:
        it = self.live.status.get(item)
        return "—" if it is None else it.text(i18n.lang())

    def _set(self, key: str, text: str, level: str = "", tip: str = "") -> None:
        lab = self.labels[key]
        if lab.text() != text:
            lab.setText(text)
        lab.setProperty("attention", level)
        _style(lab, _STYLE.get(level, ""))
        if lab.toolTip() != tip:
            lab.setToolTip(tip)

    def refresh(self, *_args) -> None:
        st = self.live.status
        now = self.live.now()
        lang = i18n.lang()
        self._set("mode", self.tr("Mode: {v}").format(v=self._item_text("mode")))
        loc = self._item_text("localisation")
        conf = st.get("confidence")
        conf_text = "" if conf is None else f" · {conf.value * 100:.0f} %"
        bad_loc = st.not_localised()
        self._set("localisation", ("⚠ " if bad_loc else "") + self.tr("Localisation: {v}").format(v=loc) + conf_text,
                  "warn" if bad_loc else "")
        task = self._item_text("task")
        target = st.get("target")
        tgt = "" if target is None or not target.value else " → " + self.tr("point {id}").format(id=int(target.value))
        self._set("task", self.tr("Task: {v}").format(v=task) + tgt)
        bat = st.get("battery")
        bat_text = "—" if bat is None else f"{bat.value * 100:.0f} %"
        charging = st.is_charging()
        low = st.battery_low()
        self._set("battery", ("⚠ " if low else "") + self.tr("Battery: {v}").format(v=bat_text)
                  + (" · " + self.tr("charging") if charging else "") + (" · " + self.tr("low") if low else ""),
                  "warn" if low else "")
        spd = st.get("speed")
        self._set("speed", self.tr("Speed: {v}").format(v="—" if spd is None else f"{spd.value:.2f} m/s"))
        if st.is_estop():
            from kctool.protocol.events import describe_event

            why = ", ".join(describe_event(c, lang) for c in st.estop)
            self._set("safety", "✖ " + self.tr("E-STOP"), "bad", why)
        elif st.is_blocked():
            self._set("safety", "⚠ " + self.tr("blocked"), "bad")
        else:
            self._set("safety", "✓ " + self.tr("not blocked") if st.get("blocked") is not None else "", "")
        age = st.age(now)
        stale = st.stale(now)
        if age is None:
            self.age_label.setText(self.tr("no status received yet"))
        else:
            self.age_label.setText(self.tr("updated {s} s ago").format(s=f"{age:.1f}")
                                   + (" · " + self.tr("stale") if stale else ""))
        self.age_label.setToolTip(self.tr("Greyed when the newest value is older than {s} s").format(s=f"{STALE_S:g}"))
        grey = "color:#9e9e9e;" if stale else ""
        _style(self.age_label, grey)
        for key in ("mode", "localisation", "task", "battery", "speed"):
            lab = self.labels[key]
            if stale and not lab.property("attention"):
                _style(lab, grey)
        self.setProperty("stale", stale)

    def retranslate(self, *_args) -> None:
        self.poll_check.setText(self.tr("Poll"))
        self.poll_check.setToolTip(self.tr("Ask 0x17 once a second; off: the strip only shows what "
                                           "the session receives anyway"))
        self._render_event()
        self.refresh()

    def on_live_status_changed(self) -> None:
        if not self.refresh_timer.isActive():
            self.refresh_timer.start()

    # flashing on new errors ---------------------------------------------------------------------
    def on_live_new_errors(self, occurrences: list) -> None:
        self._flash_event = occurrences[-1]
        self._flash_left = FLASH_MS // BLINK_MS
        self._render_event()
        self.blink_timer.start()

    def on_live_events_changed(self, _changed: list) -> None:
        if self._flash_event is not None and not self._flash_event.active:
            self._flash_event = None
        self._render_event()

    def _render_event(self) -> None:
        lab = self.labels["event"]
        active = [o for o in self.live.events.active.values() if o.is_error]
        occ = self._flash_event or (active[-1] if active else None)
        if occ is None:
            lab.hide()
            return
        lang = i18n.lang()
        more = len(active) - 1 if occ in active else len(active)
        text = f"⚠ {occ.code_text} {occ.meaning(lang)}" + (f" (+{more})" if more > 0 else "")
        self._set("event", text, "bad", self.tr("Error event from the vehicle (0xAF); see the Events dock"))
        lab.show()

    @property
    def flashing(self) -> bool:
        return self.blink_timer.isActive()

    def on_blink_timer_timeout(self) -> None:
        self._flash_left -= 1
        self._blink_on = not self._blink_on and self._flash_left > 0
        self.setAutoFillBackground(True)
        self.setStyleSheet("#statusStrip { background:#ffcdd2; }" if self._blink_on else "")
        if self._flash_left <= 0:
            self.blink_timer.stop()
            self.setStyleSheet("")

    # polling (off unless asked) -----------------------------------------------------------------
    def on_poll_toggled(self, on: bool) -> None:
        if self.settings is not None:
            self.settings.set("status/poll", bool(on))
        if on:
            self.poll_timer.start()
        else:
            self.poll_timer.stop()

    def on_poll_timer_timeout(self) -> None:
        if not self.poll_check.isChecked() or self.bridge is None or not self.connected():
            return
        self.bridge.request(_RUN_STATUS, retries=0, tag=POLL_TAG)
        self.polls_sent += 1

    # plot this field ----------------------------------------------------------------------------
    def plot_source(self, key: str) -> tuple[int, str] | None:
        """The field a strip value came from, if it is plottable."""
        item = {"mode": "mode", "localisation": "localisation", "task": "task", "battery": "battery",
                "speed": "speed", "safety": "blocked"}.get(key)
        it = self.live.status.get(item) if item else None
        if it is None or plottable(it.code, it.path) is None:
            return None
        return it.code, it.path

    def on_label_menu(self, key: str, pos: QPoint) -> None:
        src = self.plot_source(key)
        if src is None:
            return
        menu = QMenu(self)
        menu.addAction(self.tr("Plot this field"), lambda: self.plot_requested.emit(*src))
        menu.exec(self.labels[key].mapToGlobal(pos))


def _style(widget: QWidget, sheet: str) -> None:
    """Set a style sheet only when it changes (each set re-polishes the widget)."""
    if widget.styleSheet() != sheet:
        widget.setStyleSheet(sheet)
