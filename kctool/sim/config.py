"""Settings of one simulated vehicle."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from kctool.protocol import SPEC_AUTH_CODE
from kctool.sim.faults import FaultConfig


@dataclass
class SimConfig:
    """`map_path` None: the bundled demo warehouse. `start_point` None: the map's first
    landmark. `ready`: start in automatic mode with the position confirmed (a real vehicle
    starts manual and unconfirmed). `time_scale` speeds up simulated time (motion, battery,
    actions, relocation), not network timing (subscription intervals, fault delays).
    `accept_any_auth`: answer requests whatever authorisation code they carry (each reply
    repeats the request's code) and report the codes seen in `status()` and the log; else a
    code other than `auth_code` is answered 0xFF."""

    auth_code: bytes = SPEC_AUTH_CODE
    accept_any_auth: bool = False
    map_path: str | Path | None = None
    variables_path: str | Path | None = None
    start_point: int | None = None
    time_scale: float = 1.0
    ready: bool = False
    battery: float = 0.9
    faults: FaultConfig = field(default_factory=FaultConfig)
    seed: int | None = None
    name: str = "sim-1"
