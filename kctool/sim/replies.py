"""Status replies made once per state and reused while nothing they report has changed.

A controller is polled: 0x17 every 50 ms, with a vehicle standing still between tasks most of
the time. Building the reply (the handler's values, then the codec) is most of the simulator's
Python per request, and after 50 ms of idle time that code runs cold (bench/roundtrip.py). So
a status query without request data (`guard.REPORTS`) that arrives while the vehicle is quiet
(`Simulator._quiet`: no task, no action, not locating, not charging) is answered from the bytes
made for the current *state version*:

- `Simulator._version` goes up on everything that can change what a report shows: every
  request but these pure reports, every vehicle update that did more than let an idle clock
  run (`Vehicle.advance` says so), every control method, and every `SimServer.locked()` block
  (the one way other threads reach the core). A reply made at an older version is never used.
- What an idle vehicle's clock still moves (0x17: battery level and voltage, run times) is
  packed afresh into every reply: each command names those fields (`handlers.LIVE`) and the
  one function the handler itself takes them from; their offsets and wire types come from the
  command's declared layout. A value outside its declared range means a fresh encode, which
  names it. A command whose live fields do not sit at fixed offsets is not reused (0xAF).
- Reuse is the adapter's choice (`Simulator.reuse_replies`, on in `SimServer`): in process,
  tests and tools may change the vehicle's attributes directly, so there every reply is made
  afresh. With ``KCTOOL_SIM_VERIFY_REUSE=1`` (the simulator tests set it) every reused reply is
  also made afresh and compared; a difference is logged, counted in `MISMATCHES`, and the fresh
  reply goes out.
"""

from __future__ import annotations

import logging
import os
import struct
from collections.abc import Callable, Sequence
from typing import Any

from kctool import protocol as p
from kctool.protocol import types as T
from kctool.protocol.header import Header

log = logging.getLogger("kctool.sim")

SEQ_AT = T.offset_of(Header, "sequence")
AUTH_SIZE = T.offset_of(Header, "version")
#: every reused reply checked against a fresh one (tests); differences counted here
VERIFY = os.environ.get("KCTOOL_SIM_VERIFY_REUSE", "") not in ("", "0")
MISMATCHES: list[str] = []


class ReusedReply:
    """One reply datagram for state `version`, as one `struct` call: the authorisation code, the
    sequence number and the live fields packed between the bytes that stay (slices of the reply
    the codec made)."""

    __slots__ = ("version", "pack", "slots", "live", "checks")

    def __init__(self, version: int, pack: Callable[..., bytes], slots: list, live: Callable | None,
                 checks: tuple[tuple[int, float, float], ...]) -> None:
        self.version, self.pack, self.slots, self.live, self.checks = version, pack, slots, live, checks

    def render(self, auth: bytes, sequence: int, vehicle: Any) -> bytes | None:
        """The reply for `sequence`; None when a live value is outside its field's range (a fresh
        encode then says what is wrong)."""
        args = self.slots.copy()
        args[0] = auth
        args[2] = sequence
        live = self.live
        if live is not None:
            values = live(vehicle)
            for i, lo, hi in self.checks:
                if not lo <= values[i] <= hi:
                    return None
            args[4::2] = values
        return self.pack(*args)


class ReplyPlan:
    """Where a command's live fields sit in its reply datagram, from the declared layout."""

    __slots__ = ("command", "fields", "live", "fmt", "cuts", "end", "checks")

    def __init__(self, command: p.Command, fields: Sequence[str], live: Callable | None) -> None:
        self.command, self.fields, self.live = command, tuple(fields), live
        layout = command.reply
        by_name = {sc.name: sc for sc in T.fields_of(layout)}
        spots = []
        for name in self.fields:
            sc = by_name[name]
            code = T.fmt_code(sc.subcon)
            meta = sc.meta
            if code is None or meta.choices:
                raise ValueError(f"{command.hex}: live field {name!r} is not a plain number")
            spots.append((p.HEADER_SIZE + T.offset_of(layout, name), code, meta.range))
        spots.sort()
        # [auth][version, type][sequence][header rest + body up to the first live field][live]…[tail]
        fmt, cuts, checks, pos = f"<{AUTH_SIZE}s{SEQ_AT - AUTH_SIZE}sH", [], [], SEQ_AT + 2
        for i, (offset, code, rng) in enumerate(spots):
            fmt += f"{offset - pos}s{code}"
            cuts.append((pos, offset))
            if rng is not None:
                checks.append((i, rng[0], rng[1]))
            pos = offset + struct.calcsize("<" + code)
        self.fmt, self.cuts, self.end, self.checks = fmt, cuts, pos, tuple(checks)

    def reuse(self, version: int, datagram: bytes, vehicle: Any) -> ReusedReply | None:
        """A ReusedReply of `datagram` (just made by the handler and the codec for the current
        state), or None where rendering it again would not give the same bytes (its live
        fields do not hold what the live function gives now: the two disagree, and this reply
        is made afresh every time)."""
        tail = len(datagram) - self.end
        if tail < 0:
            return None
        values = self.live(vehicle) if self.live is not None else ()
        if len(values) != len(self.fields):
            return None
        slots: list[Any] = [None, datagram[AUTH_SIZE:SEQ_AT], 0]
        for (start, end), value in zip(self.cuts, values):
            slots += [datagram[start:end], value]
        slots.append(datagram[self.end:])
        reused = ReusedReply(version, struct.Struct(self.fmt + f"{tail}s").pack, slots, self.live, self.checks)
        try:
            again = reused.render(datagram[:AUTH_SIZE], int.from_bytes(datagram[SEQ_AT:SEQ_AT + 2], "little"),
                                  vehicle)
        except (struct.error, TypeError):
            again = None
        if again != datagram:
            log.warning("simulator: the %s reply's live fields do not match its handler; not reused",
                        self.command.hex)
            return None
        return reused


def plans(live: dict[int, tuple[Sequence[str], Callable | None]], codes: Sequence[int]) -> dict[int, ReplyPlan]:
    """A ReplyPlan for every report in `codes` that `live` names, skipping those whose live
    fields do not sit at fixed offsets of a fixed layout."""
    out = {}
    for code in codes:
        if code not in live:
            continue
        fields, fn = live[code]
        try:
            out[code] = ReplyPlan(p.REGISTRY.get(code), fields, fn)
        except (ValueError, KeyError, TypeError) as exc:  # a layout the plan cannot cut: made afresh
            log.debug("simulator: 0x%02X replies are not reused: %s", code, exc)
    return out


def verified(reused: bytes, fresh: bytes, code: int) -> bytes:
    """With VERIFY on: the fresh reply, after noting any difference from the reused one."""
    if reused != fresh:
        MISMATCHES.append(f"0x{code:02X}: reused {reused.hex()} != fresh {fresh.hex()}")
        log.error("simulator: a reused 0x%02X reply differed from a fresh one; sent the fresh one", code)
    return fresh
