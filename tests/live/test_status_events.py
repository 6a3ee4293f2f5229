"""The vehicle status from replies and pushes, and 0xAF events as they appear and clear."""

from __future__ import annotations

from kctool import protocol as p
from kctool.live.events import EventLog
from kctool.live.setup import PlotSetup
from kctool.live.status import STALE_S, VehicleStatus


def reply(code, body):
    return p.decode(p.encode_reply(code, body))


def test_status_takes_each_item_from_the_newest_source():
    st = VehicleStatus()
    assert st.apply(reply(0x17, {"mode": 1, "localisation_state": 1, "battery": 0.9, "task_status": 2,
                                 "target_id": 7, "speed": 0.5, "confidence": 0.95}), 10.0)
    assert st.get("mode").text() == "automatic" and st.get("mode").text("zh") == "自动"
    assert st.get("task").text() == "heading to the target" and st.get("target").value == 7
    assert st.attention() == []
    agv = {"location": {"confidence": 40}, "running": {"speed": 1.25, "work_mode": 1},
           "battery": {"level": 0.1, "charge_state": 0},
           "abnormal_events": [{"event_code": 0x2004, "level": 2}]}
    assert st.apply(reply(0xAF, agv), 11.0)
    assert st.get("speed").value == 1.25 and st.get("confidence").value == 0.4
    assert st.get("mode").text() == "manual"  # 0xAF's work mode, its own label
    assert st.attention() == ["estop", "battery"]
    st.apply(reply(0x17, {"blocked": 1, "localisation_state": 2, "charging": 1, "battery": 0.1}), 12.0)
    assert st.attention() == ["estop", "blocked", "localisation"]  # charging: battery low is fine
    assert not st.stale(12.0 + STALE_S) and st.stale(12.1 + STALE_S)
    assert st.age(13.0) == 1.0


def test_requests_and_failed_replies_change_nothing():
    st = VehicleStatus()
    assert not st.apply(p.decode(p.encode_request(0x17)), 1.0)
    assert not st.apply(p.decode(p.encode_reply(0x17, {}, exec_code=1)), 1.0)
    assert not st.apply(reply(0x00, {}), 1.0) and st.last_time is None


def test_events_appear_clear_and_count():
    log = EventLog()
    agv = lambda *ev: reply(0xAF, {"abnormal_events": [{"event_code": c, "level": lv} for c, lv in ev]})  # noqa: E731
    assert log.feed(agv((0x2004, 2), (0x011F, 1)), 1.0, 100.0)
    assert [o.code for o in log.new_errors] == [0x2004]
    assert not log.feed(agv((0x2004, 2), (0x011F, 1)), 2.0, 101.0)  # nothing new
    assert log.feed(agv((0x011F, 1)), 3.0, 102.0)
    first = log.occurrences[0]
    assert first.cleared == 3.0 and not first.active and first.meaning("zh") == "用户急停"
    assert first.meaning() == "user emergency stop"
    log.feed(agv((0x2004, 2), (0x011F, 1)), 4.0, 103.0)
    assert log.occurrences[-1].count == 2 and log.occurrences[-1].active
    text = log.csv_text(lambda w: f"{w:.0f}")
    lines = text.splitlines()
    assert text.startswith("\ufeff") and lines[0].endswith("count")
    assert lines[1] == "100,102,0x2004,error,用户急停,user emergency stop,1"


def test_plot_setup_round_trips_and_lists_what_it_dropped():
    s = PlotSetup(series=[(0x17, "battery"), (0xAF, "task.points[1].id")], window_s=120, layout="axes")
    back = PlotSetup.from_json(s.to_json())
    assert back == s and back.problems == []
    bad = PlotSetup.from_json({"series": [{"command": "0x17", "path": "map_name"}, {"path": "x"},
                                          {"command": "0x17", "path": "x"}], "window_s": 5})
    assert bad.series == [(0x17, "x")] and bad.window_s == 60 and len(bad.problems) == 3
    assert PlotSetup.from_json("junk").problems
