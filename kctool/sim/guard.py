"""The simulator never lies: a request is accepted and answered, or refused with no effect.

Three checks around every command handler (see `Simulator._answer`):

1. **At the request** (`request_problem`): a value no state or reply can hold is refused with
   exec 0x01 before the handler runs — a non-finite float anywhere in the body (NaN, ±inf:
   0x16 ``target_theta = inf``, a NaN heading) and a field the decoder found outside its
   declared codes (`enum-unknown`: 0xF5 ``angle_limit_enabled = 2``; ranges are left to the
   handlers, which answer them with their own codes, e.g. 0x83 for too many segments),
   except where the handler defines the answer (0xB1 subscribing a command that cannot be
   pushed: errcode 1).
2. **Around the handler** (`snapshot` / `restore`): commands that change state (effect WRITE
   or MOTION, and the 0xB1 subscription) run on a snapshot; if the handler raises, or its
   reply cannot be encoded, the state is put back and the request is answered 0x01.
3. **After the handler** (`report_problem`): every status reply that reports vehicle state
   (0x15 0x17 0x1D 0xF2 0xF8 0xE2 0xAF 0xB0 0x70) must still encode; if one does not (a
   relocation to x = 1e300 cannot be a 0xAF FLOAT), the request is refused and rolled back.

So the state the simulator keeps is always valid for every reply that reports it — refused at
the request, never saturated (a real controller would not silently move the vehicle
somewhere else either).
"""

from __future__ import annotations

import io
import math
import pickle
import re
from typing import Any

from kctool import protocol as p
from kctool.errors import KctoolError
from kctool.protocol.registry import Effect

#: the status replies that report the state a request may change: the registry's queries that
#: take no request data (0x15 0x17 0x1D 0xF2 0xF8 0xE2 0xAF 0xB0 0x70)
REPORTS = tuple(c.code for c in p.REGISTRY if c.effect is Effect.READ and c.request is None and c.reply is not None)
#: READ commands that nonetheless change controller state (the subscription table)
STATEFUL_READS = frozenset({0xB1})


#: decoder findings on a request that mean "this value is outside what the field can be"
UNREPRESENTABLE = frozenset({"enum-unknown"})
#: request fields whose handler defines the answer to codes beyond the field's table
#: (0xB1: a command that cannot be pushed is answered errcode 1, spec §8.4)
DEFINED_BEYOND_TABLE = {0xB1: re.compile(r"body\.subscriptions\[\d+\]\.command")}


def _handler_defines(code: int, field: str | None) -> bool:
    pattern = DEFINED_BEYOND_TABLE.get(code)
    return bool(pattern and field and pattern.fullmatch(field))


def changes_state(cmd: p.Command) -> bool:
    return cmd.effect is not Effect.READ or cmd.code in STATEFUL_READS


def _non_finite(value: Any, path: str) -> str | None:
    if type(value) is float:
        return None if math.isfinite(value) else path
    if isinstance(value, dict):
        for k, v in value.items():
            hit = _non_finite(v, f"{path}.{k}" if path else k)
            if hit:
                return hit
    elif isinstance(value, list):
        for i, v in enumerate(value):
            hit = _non_finite(v, f"{path}[{i}]")
            if hit:
                return hit
    return None


def request_problem(packet: p.Packet) -> str | None:
    """Why this request must be refused before its handler runs, or None."""
    cmd = packet.command
    for d in packet.diagnostics:
        if d.code in UNREPRESENTABLE and not _handler_defines(cmd.code, d.field):
            return f"{d.message}"
    where = _non_finite(packet.body, "")
    if where:
        return f"{where}: a non-finite number (NaN or infinity) is no value a controller can take"
    return None


class _Snapshot:
    __slots__ = ("vehicle", "controller")

    def __init__(self, data: bytes, shared: dict) -> None:
        self.vehicle, self.controller = data, shared  # the pickled state, the objects kept by reference


def _map_memo(site: Any) -> dict:
    """deepcopy memo entries for the map: its points, curves and curve shapes are shared, never
    copied (tasks refer to them; they do not change). Built once per map."""
    memo = getattr(site, "_guard_memo", None)
    if memo is None:
        shared: list = [site, site.site, site.geometry, *site.site.points, *site.site.curves]
        shared += [site.geometry.shape(i) for i in range(len(site.site.curves))]
        memo = {id(o): o for o in shared}
        site._guard_memo = memo
    return memo


class _Pickler(pickle.Pickler):
    """Pickles the state, keeping the live vehicle, controller and map objects by reference."""

    def __init__(self, file, shared: dict) -> None:
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.shared = shared

    def persistent_id(self, obj: Any) -> int | None:
        return id(obj) if id(obj) in self.shared else None


class _Unpickler(pickle.Unpickler):
    def __init__(self, file, shared: dict) -> None:
        super().__init__(file)
        self.shared = shared

    def persistent_load(self, pid: int) -> Any:
        return self.shared[pid]


def snapshot(controller: Any) -> _Snapshot:
    """A copy of the controller's and the vehicle's state, restorable in place (objects
    inside keep pointing at the live vehicle, controller and map). Pickled: several times
    faster than copy.deepcopy for the simulator's object graphs."""
    v = controller.vehicle
    shared = dict(_map_memo(v.site))
    shared[id(v)], shared[id(controller)] = v, controller
    for assembler in (controller.f5, controller.f6):  # segments received so far: decoded request
        for seg in assembler.segments:                # bodies nobody changes, kept by reference
            shared[id(seg)] = seg
    buf = io.BytesIO()
    _Pickler(buf, shared).dump((v.__dict__, controller.__dict__))
    return _Snapshot(buf.getvalue(), shared)


def restore(controller: Any, snap: _Snapshot) -> None:
    vd, cd = _Unpickler(io.BytesIO(snap.vehicle), snap.controller).load()
    v = controller.vehicle
    v.__dict__.clear()
    v.__dict__.update(vd)
    controller.__dict__.clear()
    controller.__dict__.update(cd)


def report_problem(query) -> str | None:
    """Encode every status reply from the current state; the first that fails, or None.
    `query(code)` returns the reply body a status request would get now."""
    for code in REPORTS:
        cmd = p.REGISTRY.get(code)
        try:
            p.encode_body(cmd, p.REPLY, query(code))
        except KctoolError as exc:
            return f"the state would break the {cmd.hex} reply: {exc}"
        except Exception as exc:  # noqa: BLE001 - a handler bug: refuse, never keep a broken state
            return f"the state would break the {cmd.hex} reply ({type(exc).__name__}: {exc})"
    return None
