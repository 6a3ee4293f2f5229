"""Runtime control of a simulator by text commands: the `kctool sim` prompt, and the same
commands from the GUI or tests (`SimServer.control("drop 50")`).

Each command returns a one-line answer; bad input raises LocalProtocolError.
"""

from __future__ import annotations

import json

from kctool.errors import KctoolError, LocalProtocolError
from kctool.sim.core import Simulator
from kctool.sim.vehicle import Load

HELP = """\
status                      one-line state of the vehicle
ready                       relocated, confirmed, automatic (as after 0x14, 0x1F, 0x11)
place POINT                 put the vehicle on a map point
block on|off                injected block: the vehicle stops, 0x17 blocked=1
obstacle on|off             obstacle in the field: drives at 30 %, event 0x011F
battery LEVEL               battery level, 0..1 or percent
event CODE [LEVEL]          raise an 0xAF abnormal event (hex or decimal)
clear-events                drop every abnormal event
clear-event CODE            drop one abnormal event
load on|off                 put a load on the vehicle / take it off
var NAME VALUE              set a variable (JSON value: 1, 0.5, [1,2], "text")
traffic auto|ask            grant traffic resources automatically / wait for 0x71
time-scale F                simulated seconds per real second
drop|duplicate|reorder|corrupt PCT   fault percentages (0-100)
delay MS [JITTER_MS]        delay every reply
big-endian on|off           write the reply data_length big-endian (spec examples)
faults [off]                show the fault settings / switch every fault off
help                        this text"""


def _onoff(arg: str) -> bool:
    a = arg.lower()
    if a in ("on", "1", "yes", "true"):
        return True
    if a in ("off", "0", "no", "false"):
        return False
    raise LocalProtocolError(f"expected on or off, got {arg!r}")


def _number(arg: str, what: str) -> float:
    try:
        return float(arg)
    except ValueError:
        raise LocalProtocolError(f"{what}: {arg!r} is not a number") from None


def execute(sim: Simulator, line: str) -> str:
    """Run one control command on `sim` (the caller holds any lock needed). Status replies
    made before it are not reused after it (`Simulator.changed`), whatever it changed."""
    try:
        return _execute(sim, line)
    finally:
        sim.changed()


def _execute(sim: Simulator, line: str) -> str:
    words = line.split()
    if not words:
        return ""
    cmd, args = words[0].lower(), words[1:]

    def need(n: int) -> None:
        if len(args) < n:
            raise LocalProtocolError(f"{cmd}: needs {n} argument(s); try 'help'")

    if cmd in ("help", "?"):
        return HELP
    if cmd == "status":
        return " ".join(f"{k}={v}" for k, v in sim.status().items())
    if cmd == "ready":
        sim.make_ready()
        return "ready: relocated, confirmed, automatic (0x17 localisation state 3, mode 1)"
    if cmd == "place":
        need(1)
        try:
            sim.place(int(args[0]))
        except ValueError:
            raise LocalProtocolError(f"place: {args[0]!r} is not a point id") from None
        return f"placed on point {args[0]}"
    if cmd in ("block", "blocked"):
        need(1)
        sim.set_blocked(_onoff(args[0]))
        return f"blocked {'on' if sim.vehicle.blocked else 'off'}"
    if cmd == "obstacle":
        need(1)
        sim.set_obstacle(_onoff(args[0]))
        return f"obstacle {'on' if sim.vehicle.obstacle else 'off'}"
    if cmd == "battery":
        need(1)
        sim.set_battery(_number(args[0], "battery"))
        return f"battery {sim.vehicle.battery.level:.2f}"
    if cmd == "event":
        need(1)
        try:
            code = int(args[0], 0)
            level = int(args[1]) if len(args) > 1 else 2
        except ValueError:
            raise LocalProtocolError("event: CODE [LEVEL], e.g. event 0x2004 2") from None
        sim.raise_event(code, level)
        return f"event 0x{code:04X} level {level} raised"
    if cmd == "clear-event":
        need(1)
        try:
            code = int(args[0], 0)
        except ValueError:
            raise LocalProtocolError(f"clear-event: {args[0]!r} is not an event code") from None
        if code not in sim.vehicle.events:
            return f"event 0x{code:04X} was not active"
        sim.vehicle.clear_event(code)
        return f"event 0x{code:04X} cleared"
    if cmd == "clear-events":
        sim.vehicle.events.clear()
        return "events cleared"
    if cmd == "load":
        need(1)
        if _onoff(args[0]):
            if not sim.vehicle.loads:
                sim.vehicle.loads.append(Load(load_id="MANUAL"))
        else:
            sim.vehicle.loads.clear()
        sim.vehicle._sync_carry_variable()
        return f"loads: {[ld.load_id for ld in sim.vehicle.loads]}"
    if cmd == "var":
        need(2)
        try:
            value = json.loads(" ".join(args[1:]))
            sim.vehicle.variables.set_value(args[0], value)
        except (json.JSONDecodeError, KeyError, ValueError, TypeError) as exc:
            raise LocalProtocolError(f"var {args[0]}: {exc}") from None
        return f"{args[0]} = {sim.vehicle.variables.get(args[0]).value()!r}"
    if cmd == "traffic":
        need(1)
        sim.vehicle.traffic.auto_grant = args[0].lower() == "auto"
        return f"traffic {'granted automatically' if sim.vehicle.traffic.auto_grant else 'asks via 0x70/0x71'}"
    if cmd in ("time-scale", "timescale"):
        need(1)
        f = _number(args[0], "time-scale")
        if f <= 0:
            raise LocalProtocolError("time-scale must be positive")
        sim.config.time_scale = f
        return f"time scale {f:g}"
    if cmd in ("drop", "duplicate", "reorder", "corrupt"):
        need(1)
        sim.set_faults(**{cmd: _number(args[0], cmd)})
        return f"faults: {sim.faults.config.describe()}"
    if cmd == "delay":
        need(1)
        changes = {"delay_ms": _number(args[0], "delay")}
        if len(args) > 1:
            changes["jitter_ms"] = _number(args[1], "jitter")
        sim.set_faults(**changes)
        return f"faults: {sim.faults.config.describe()}"
    if cmd in ("big-endian", "bigendian"):
        need(1)
        sim.set_faults(big_endian_length=_onoff(args[0]))
        return f"faults: {sim.faults.config.describe()}"
    if cmd == "faults":
        if args and args[0].lower() == "off":
            from kctool.sim.faults import FaultConfig

            sim.set_faults(FaultConfig())
        return f"faults: {sim.faults.config.describe()}"
    raise LocalProtocolError(f"unknown command {cmd!r}; try 'help'")


__all__ = ["HELP", "KctoolError", "execute"]
