"""The simulator's control raises and clears 0xAF events, and the event log follows them
through the simulator's own 0xAF replies."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.live.events import EventLog
from kctool.sim import SimConfig
from kctool.sim.control import execute
from kctool.sim.core import Simulator

ADDR = ("127.0.0.1", 40000)


def agv_status(sim: Simulator, seq: int, now: float) -> p.Packet:
    out = sim.receive_datagram(p.encode_request(0xAF, sequence=seq), ADDR, now)
    assert len(out) == 1
    return p.decode(out[0].data)


def test_raise_and_clear_one_event_through_the_control_prompt():
    sim = Simulator(SimConfig(ready=True, seed=1))
    sim.handle_timer(1000.0)
    log = EventLog()
    assert execute(sim, "event 0x2004 2") == "event 0x2004 level 2 raised"
    execute(sim, "event 0x011F 1")
    assert log.feed(agv_status(sim, 1, 1000.1), 1.0, 1.0)
    assert sorted(log.active) == [0x011F, 0x2004] and [o.code for o in log.new_errors] == [0x2004]
    assert execute(sim, "clear-event 0x2004") == "event 0x2004 cleared"
    assert execute(sim, "clear-event 0x2004") == "event 0x2004 was not active"
    assert log.feed(agv_status(sim, 2, 1000.2), 2.0, 2.0)
    estop = next(o for o in log.occurrences if o.code == 0x2004)
    assert sorted(log.active) == [0x011F] and estop.cleared == 2.0
    execute(sim, "clear-events")
    log.feed(agv_status(sim, 3, 1000.3), 3.0, 3.0)
    assert not log.active
    with pytest.raises(LocalProtocolError, match="not an event code"):
        execute(sim, "clear-event nope")
    assert "clear-event CODE" in execute(sim, "help")
