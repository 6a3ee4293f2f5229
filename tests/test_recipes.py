"""The recipes of docs/architecture.md, each done for real in a temporary registry.

- add a command: one `Command` declaration (+ its simulator handler) and the codec, the
  simulator, the form defaults, the navigation rules and the label catalogue all know it;
- a reply field from a later edition: a field declared in reserved bytes, `later_edition=True`;
- a simulator fault: one field of `FaultConfig`, applied by `FaultInjector`.

(Map area type: tests/maps/test_kinds.py; language: tests/ui/test_i18n_catalogue.py.)
"""

from __future__ import annotations

import contextlib

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol import labels, navigation
from kctool.protocol import types as T
from kctool.protocol.defaults import default_body
from kctool.protocol.layouts import decode_layout, encode_layout
from kctool.protocol.registry import Command, Effect, Navigation, NavKind, ServiceGroup
from kctool.sim import handlers as sim_handlers
from kctool.sim import SimConfig
from kctool.sim.core import Simulator
from kctool.sim.faults import FaultConfig, FaultInjector
from kctool.sim.outgoing import Outgoing

# -- add a command ------------------------------------------------------------------------------

LiftRequest = T.struct(
    "LiftRequest",
    T.u8("operation", "操作", "lift operation", choices={1: ("上升", "raise"), 2: ("停止", "stop lifting")},
         default=1),
    T.reserved(1),
    T.u16("height", "高度", "lift height", unit="mm", range=(0, 2000)),
)
LiftReply = T.struct("LiftReply", T.u16("height", "当前高度", "current lift height", unit="mm"), T.reserved(2))
LIFT = Command(0x60, "lift", ServiceGroup.LASER, "顶升", "lift", LiftRequest, LiftReply, Effect.MOTION, "test",
               navigation=Navigation(NavKind.LASER, "operation", starts=frozenset({1}), ends=frozenset({2})))


@contextlib.contextmanager
def temporary_command(cmd: Command, handler):  # noqa: ANN001
    """The registry and the simulator's handler table with one more command, for this block."""
    reg = p.REGISTRY
    reg._by_code[cmd.code], reg._by_key[cmd.key] = cmd, cmd
    sim_handlers.HANDLERS[cmd.code] = handler
    try:
        yield
    finally:
        del reg._by_code[cmd.code], reg._by_key[cmd.key]
        del sim_handlers.HANDLERS[cmd.code]


def lift_handler(req, body):  # noqa: ANN001
    return p.ExecCode.OK, {"height": body.get("height", 0)}


def test_add_a_command():
    with temporary_command(LIFT, lift_handler):
        assert p.REGISTRY.lookup("lift") is LIFT and p.REGISTRY.lookup("0x60") is LIFT
        body = default_body(LIFT.request)
        assert body == {"operation": 1, "height": 0}
        data = p.encode_request(0x60, {"height": 1200}, sequence=5)
        packet = p.decode(data)
        assert packet.ok and packet.command is LIFT and packet.body["height"] == 1200
        # the simulator serves it through its handler table
        sim = Simulator()
        (reply,) = sim.receive_datagram(data, ("127.0.0.1", 40000), 0.0)
        answer = p.decode(reply.data)
        assert answer.exec_code == p.ExecCode.OK and answer.body == {"height": 1200}
        # out of range: the codec refuses it by the declared range, naming the field
        with pytest.raises(LocalProtocolError, match="height"):
            p.encode_request(0x60, {"height": 5000})
        # navigation and STOP follow from the declaration
        assert navigation.motion_effect(0x60, {"operation": 1}) == ("laser", "start")
        assert navigation.is_cancel(0x60, {"operation": 2})
        # its labels are in the catalogue
        assert ("lift height", "高度") in labels.strings() and ("stop lifting", "停止") in labels.strings()
    assert 0x60 not in p.REGISTRY


# -- a reply field from a later edition ---------------------------------------------------------

OLD = T.struct("StatusOld", T.u16("speed", "速度", "speed"), T.reserved(2))
NEW = T.struct("StatusNew", T.u16("speed", "速度", "speed"),
               T.u8("load", "载重", "load", unit="%", range=(0, 100), later_edition=True), T.reserved(1))


def test_a_later_edition_reply_field_reads_old_and_new_replies():
    old_bytes = encode_layout(OLD, {"speed": 7})
    new_bytes = encode_layout(NEW, {"speed": 7, "load": 40})
    assert len(old_bytes) == len(new_bytes) == 4  # the field took reserved bytes: the size holds
    value, diags = decode_layout(NEW, old_bytes)
    assert value["load"] == 0 and not [d for d in diags if d.severity is p.Severity.ERROR]
    value, _ = decode_layout(NEW, new_bytes)
    assert value["speed"] == 7 and value["load"] == 40
    load = next(f for f in T.fields_of(NEW) if f.name == "load")
    assert load.meta.later_edition  # forms and the hex view mark it; the old layout's decode still works
    value, diags = decode_layout(OLD, new_bytes)
    assert value["speed"] == 7  # an old reader sees non-zero reserved bytes and says so
    assert any("reserved" in (d.message + (d.field or "")) for d in diags)


# -- a simulator fault --------------------------------------------------------------------------

def test_a_simulator_fault_is_a_config_field_the_injector_applies():
    cfg = FaultConfig().changed(duplicate=100.0)
    inj = FaultInjector(cfg, seed=1)
    out = inj.process([Outgoing(b"\x01\x02", ("127.0.0.1", 1))], 0.0)
    assert [o.data for o in out] == [b"\x01\x02", b"\x01\x02"]
    assert cfg.describe() == "duplicate=100.0"
    sim = Simulator(SimConfig(faults=cfg))  # the simulator applies it to every reply
    replies = sim.receive_datagram(p.encode_request(0x17, sequence=3), ("127.0.0.1", 40000), 0.0)
    assert len(replies) == 2 and replies[0].data == replies[1].data
