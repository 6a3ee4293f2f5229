"""PlotJuggler-style UDP JSON: one object per sample batch, for engineers who already use it.

PlotJuggler's UDP server with the JSON parser takes objects whose numeric leaves become series
(``/0x17/battery``); `message` builds one from the samples of one packet. Sending is the Qt
adapter's job (loopback only).
"""

from __future__ import annotations

import json

DEFAULT_PORT = 9870


def message(samples: dict[str, float], t_wall: float) -> bytes:
    """``{"timestamp": …, "0x17": {"battery": 0.8}}`` from ``{"0x17:battery": 0.8}``."""
    out: dict = {"timestamp": round(t_wall, 6)}
    for key, v in samples.items():
        code, _, path = key.partition(":")
        out.setdefault(code, {})[path] = v
    return json.dumps(out, separators=(",", ":")).encode()
