"""The status strip: values with their registry labels, attention by sign and words as well as
colour, the age greyed when stale, a flash on a new error, polling only when asked, Plot."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QObject, Signal

from kctool import protocol as p
from kctool.live.status import STALE_S
from kctool.ui import i18n
from kctool.ui.plots.live import LiveValues
from kctool.ui.status.strip import POLL_TAG, StatusStrip


class FakeBridge(QObject):
    reply_received = Signal(object, object, float)
    pushed = Signal(object, object)

    def __init__(self):
        super().__init__()
        self.requests = []

    def request(self, command, body=None, **kw):
        self.requests.append((command, kw.get("tag")))


def reply(code, body):
    return p.decode(p.encode_reply(code, body))


@pytest.fixture
def strip(qtbot, settings):
    live = LiveValues(100)
    s = StatusStrip(live, settings)
    qtbot.addWidget(s)
    s.show()
    return s


def test_values_and_attention(qtbot, strip):
    live = strip.live
    live.feed(reply(0x17, {"mode": 1, "localisation_state": 1, "confidence": 0.93, "task_status": 2,
                           "target_id": 12, "battery": 0.8, "charging": 0, "speed": 0.42}))
    qtbot.waitUntil(lambda: strip.labels["mode"].text() == "Mode: automatic", timeout=1000)
    t = {k: lab.text() for k, lab in strip.labels.items()}
    assert t["mode"] == "Mode: automatic" and t["localisation"] == "Localisation: succeeded · 93 %"
    assert t["task"] == "Task: heading to the target → point 12" and t["battery"] == "Battery: 80 %"
    assert t["speed"] == "Speed: 0.42 m/s" and t["safety"] == "✓ not blocked"
    assert all(not strip.labels[k].property("attention") for k in ("mode", "localisation", "battery", "safety"))
    live.feed(reply(0x17, {"mode": 0, "localisation_state": 0, "battery": 0.1, "blocked": 1}))
    qtbot.waitUntil(lambda: strip.labels["mode"].text() == "Mode: manual", timeout=1000)
    t = {k: lab.text() for k, lab in strip.labels.items()}
    assert t["localisation"].startswith("⚠ Localisation: failed")
    assert t["battery"] == "⚠ Battery: 10 % · low" and t["safety"] == "⚠ blocked"
    assert strip.labels["safety"].property("attention") == "bad"
    assert strip.labels["battery"].property("attention") == "warn"
    live.feed(reply(0xAF, {"abnormal_events": [{"event_code": 0x2004, "level": 2}]}))
    qtbot.waitUntil(lambda: "E-STOP" in strip.labels["safety"].text(), timeout=1000)
    assert strip.labels["safety"].text() == "✖ E-STOP" and "user emergency stop" in strip.labels["safety"].toolTip()
    assert strip.flashing and "0x2004 user emergency stop" in strip.labels["event"].text()


def test_age_greys_when_stale(qtbot, strip, monkeypatch):
    live = strip.live
    assert strip.age_label.text() == "no status received yet"
    now = live.now()
    live.feed(reply(0x17, {"mode": 1}), now)
    strip.refresh()
    assert "updated" in strip.age_label.text() and "stale" not in strip.age_label.text()
    monkeypatch.setattr(live, "now", lambda: now + STALE_S + 0.5)
    strip.refresh()
    assert strip.age_label.text().endswith("· stale") and "#9e9e9e" in strip.age_label.styleSheet()
    assert "#9e9e9e" in strip.labels["mode"].styleSheet()


def test_polls_only_when_turned_on(qtbot, strip):
    bridge = FakeBridge()
    strip.set_bridge(bridge, lambda: True)
    strip.on_poll_timer_timeout()  # off: the timer is not running
    assert not strip.poll_timer.isActive()
    strip.poll_check.setChecked(True)
    assert strip.poll_timer.isActive() and strip.settings.get("status/poll")
    strip.on_poll_timer_timeout()
    assert bridge.requests == [(0x17, POLL_TAG)]
    strip.poll_check.setChecked(False)
    assert not strip.poll_timer.isActive()


def test_plot_source_and_chinese(qtbot, strip):
    strip.live.feed(reply(0xAF, {"battery": {"level": 0.5}, "running": {"speed": 1.0, "work_mode": 3}}))
    strip.refresh()
    assert strip.plot_source("battery") == (0xAF, "battery.level")
    assert strip.plot_source("speed") == (0xAF, "running.speed")
    assert strip.plot_source("safety") is None  # no blocked value seen yet
    got = []
    strip.plot_requested.connect(lambda c, path: got.append((c, path)))
    strip.plot_requested.emit(*strip.plot_source("battery"))
    assert got == [(0xAF, "battery.level")]
    i18n.set_language("zh")
    assert strip.labels["mode"].text() == "模式：自动"
    assert strip.labels["battery"].text() == "电量：50 %"
