"""A plot setup (series, window, layout, XY): saved with the window layout and as named presets.

`PlotSetup.from_json` never raises on what a file or a setting holds: bad entries are dropped
and listed in `problems` (shown to the user), the rest loads.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from kctool.live.fields import plottable
from kctool.protocol import REGISTRY

FORMAT = 1
#: sliding window bounds (s) and the choices the dock offers
WINDOW_MIN_S, WINDOW_MAX_S = 10, 600
WINDOWS_S = (10, 30, 60, 120, 300, 600)
LAYOUTS = ("axes", "stacked")


@dataclass
class PlotSetup:
    series: list[tuple[int, str]] = field(default_factory=list)  # (command code, path)
    window_s: int = 60
    layout: str = "stacked"  # "axes": one plot, own y axis per series; "stacked": one plot each
    autoscale: bool = True
    xy: bool = False
    xy_source: int = REGISTRY.lookup("run_status").code
    xy_samples: int = 200
    problems: list[str] = field(default_factory=list, compare=False)

    def to_json(self) -> dict[str, Any]:
        return {"format": FORMAT, "series": [{"command": f"0x{c:02X}", "path": p} for c, p in self.series],
                "window_s": self.window_s, "layout": self.layout, "autoscale": self.autoscale,
                "xy": self.xy, "xy_source": f"0x{self.xy_source:02X}", "xy_samples": self.xy_samples}

    @classmethod
    def from_json(cls, data: Any) -> PlotSetup:
        s = cls()
        if not isinstance(data, dict):
            s.problems.append("plot setup: not an object; defaults used")
            return s
        for i, item in enumerate(data.get("series") or []):
            try:
                code = int(str(item["command"]), 0)
                path = str(item["path"])
            except (KeyError, TypeError, ValueError):
                s.problems.append(f"series[{i}]: needs 'command' and 'path'; skipped")
                continue
            if REGISTRY.get(code) is None or plottable(code, path) is None:
                s.problems.append(f"series[{i}]: 0x{code:02X} {path} is not a number of that reply; skipped")
                continue
            s.series.append((code, path))
        w = data.get("window_s", s.window_s)
        if isinstance(w, (int, float)) and WINDOW_MIN_S <= w <= WINDOW_MAX_S:
            s.window_s = int(w)
        else:
            s.problems.append(f"window_s: {w!r} is not {WINDOW_MIN_S}..{WINDOW_MAX_S} s; {s.window_s} s used")
        if data.get("layout", s.layout) in LAYOUTS:
            s.layout = data.get("layout", s.layout)
        s.autoscale = bool(data.get("autoscale", True))
        s.xy = bool(data.get("xy", False))
        try:
            src = int(str(data.get("xy_source", f"0x{s.xy_source:02X}")), 0)
            if src in XY_SOURCES:
                s.xy_source = src
        except ValueError:
            s.problems.append("xy_source: not a command code; 0x17 used")
        n = data.get("xy_samples", s.xy_samples)
        if isinstance(n, int) and 2 <= n <= 100_000:
            s.xy_samples = n
        return s


#: commands whose x, y and heading make a trajectory: code → (x path, y path, heading path)
XY_SOURCES = {
    REGISTRY.lookup("run_status").code: ("x", "y", "angle"),
    REGISTRY.lookup("position").code: ("x", "y", "angle"),
}
