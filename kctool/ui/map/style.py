"""Colours, symbols and sizes of the map canvas, in one place. Qt-free (hex strings).

Picking colours are reserved: nothing else on the canvas is green like a target flag, orange
like a pose arrow, cyan like a path preview or magenta like a point-on-path marker, so a goal
is never mistaken for a pose. Vehicle colours avoid those four and the red of forbidden curves.
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: Point class → (pyqtgraph symbol, size px, fill, outline). "other" covers unknown classes.
POINT_STYLES: dict[str, tuple[str, float, str, str]] = {
    "LandMark": ("o", 7.0, "#7cc4f8", "#1b3a57"),
    "ChargePoint": ("s", 11.0, "#f5d547", "#5a4a00"),
    "HomePoint": ("p", 13.0, "#b493ff", "#3a2370"),
    "ReturnPoint": ("d", 12.0, "#4dd4c6", "#0d4a44"),
    "other": ("t", 9.0, "#c8ccd2", "#3b3f45"),
}
POINT_CLASS_ORDER = ("LandMark", "ChargePoint", "HomePoint", "ReturnPoint", "other")


def point_class_key(class_name: str) -> str:
    """The `POINT_STYLES` key a point of `class_name` is drawn with ("other" for the rest)."""
    return class_name if class_name in POINT_STYLES else "other"


#: Area element name → (fill with alpha, outline), in drawing order (first drawn lowest).
#: Translucent so curves show through. Every kind of `kctool.maps.model.AREA_KINDS` needs an
#: entry here (and a legend label in `models._AREA_LABELS`); tests/ui/map/test_area_kinds.py
#: fails for a kind without one instead of it being silently never drawn.
AREA_STYLES: dict[str, tuple[str, str]] = {
    "divide_area": ("#3d8bfd24", "#3d8bfd99"),
    "traffic_area": ("#ffb02e2c", "#ffb02eb8"),
    "resource_request_area": ("#2ec4b62c", "#2ec4b6b8"),
    "advanced_area": ("#a66bff30", "#a66bffb0"),
    "examine_area": ("#ff5c5c2e", "#ff5c5cc0"),
}
AREA_ORDER = tuple(AREA_STYLES)

#: Picking markers.
TARGET = "#34d15a"
PATH = "#36c8f5"
POSE = "#ff9f1a"
POINT_ON_PATH = "#e05cf0"
HIGHLIGHT = "#ffffff"

#: Vehicles, in the order they are first seen.
VEHICLE_COLOURS = ("#4f9dff", "#f06ba8", "#f2c14e", "#8fe36f", "#c792ea", "#ff8c69", "#4dd0e1", "#e0e0e0")
ROUTE_PASSED = "#7d8590"


@dataclass(frozen=True)
class Theme:
    background: str
    grid_alpha: float
    axis: str
    curve: str
    curve_forbidden: str
    arrow: str
    label: str
    label_back: str
    area_label: str
    text_vehicle: str
    text_vehicle_back: str
    extra: dict[str, str] = field(default_factory=dict)


DARK = Theme(
    background="#1d2127",
    grid_alpha=0.10,
    axis="#8b929b",
    curve="#8796a8",
    curve_forbidden="#ff4d4f",
    arrow="#b7c3d1",
    label="#e6e9ee",
    label_back="#1d2127c8",
    area_label="#d5dae1",
    text_vehicle="#f3f5f7",
    text_vehicle_back="#101317d8",
)

LIGHT = Theme(
    background="#fbfbfc",
    grid_alpha=0.18,
    axis="#555b63",
    curve="#5b6675",
    curve_forbidden="#d92c2c",
    arrow="#3f4854",
    label="#1d2127",
    label_back="#fbfbfcd0",
    area_label="#30353c",
    text_vehicle="#111418",
    text_vehicle_back="#ffffffe0",
)

THEMES = {"dark": DARK, "light": LIGHT}

#: Level of detail.
LABEL_MAX_POINTS = 220       # id labels only when at most this many points are in view
NAME_MAX_POINTS = 70         # names beside the ids only when at most this many
ARROW_MIN_PX = 38.0          # a curve gets a direction arrow when at least this long on screen
ARROW_MAX = 4000             # never more arrows than this in one frame
DOTS_ABOVE = 4000            # more points than this in view: draw dots, not symbols
PICK_TOLERANCE_PX = 12.0     # how near a click must be to a point / curve

#: Vehicle footprint (metres) and trail.
FOOTPRINT = (1.0, 0.7)
TRAIL_SECONDS = 30.0
