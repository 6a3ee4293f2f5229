"""The one declaration of which XML attribute feeds which model field.

The parser reads through these tables, the writer writes through them, and both use the same
codec, so "did the model change this value?" is answered by parsing the original text again
and comparing — an untouched value is written back byte for byte. Attribute names are matched
case-insensitively (real files write ``Gyro``, ``Direction``, ``RoadWidth``); `xml` is the
spelling used when an attribute has to be added.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


def _parse_str(text: str) -> str:
    return text


def _parse_int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        pass
    try:
        value = float(text)  # "3.0" is seen in hand-edited files
    except ValueError:
        raise ValueError("not an integer") from None
    if not value.is_integer():
        raise ValueError("not an integer")
    return int(value)


def _parse_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError("not a number") from None
    if not math.isfinite(value):
        raise ValueError("not a finite number")
    return value


_TRUE = {"1", "true", "yes"}
_FALSE = {"0", "false", "no"}


def _parse_bool(text: str) -> bool:
    low = text.strip().lower()
    if low in _TRUE:
        return True
    if low in _FALSE:
        return False
    try:
        return _parse_int(low) != 0
    except ValueError:
        raise ValueError("not a 0/1 flag") from None


def format_float(value: float) -> str:
    """Shortest text that reads back as the same float: ``1.2``, ``0``, ``-4.888219451292729``."""
    text = repr(float(value))
    if text.endswith(".0"):
        text = text[:-2]
    return "0" if text == "-0" else text


@dataclass(frozen=True, slots=True)
class Codec:
    name: str
    parse: Callable[[str], Any]
    format: Callable[[Any], str]


STR = Codec("text", _parse_str, str)
INT = Codec("integer", _parse_int, str)
OPT_INT = Codec("integer", _parse_int, lambda v: "" if v is None else str(v))
FLOAT = Codec("number", _parse_float, format_float)
BOOL = Codec("0/1 flag", _parse_bool, lambda v: "1" if v else "0")
BOOL_TF = Codec("true/false flag", _parse_bool, lambda v: "true" if v else "false")


@dataclass(frozen=True, slots=True)
class AttrField:
    """`xml` attribute ↔ model field `name`. An empty attribute reads as `default`;
    a `required` one must be present and non-empty."""

    xml: str
    name: str
    codec: Codec
    default: Any = None
    required: bool = False

    def read(self, text: str | None) -> Any:
        """Raises ValueError (with the reason) for text the codec refuses."""
        if text is None or text == "":
            if self.required:
                raise ValueError("is missing or empty")
            return self.default
        try:
            return self.codec.parse(text)
        except ValueError as exc:
            raise ValueError(f"is {text!r}, {exc}") from None


F = AttrField

HEADER = (
    F("name", "name", STR, ""),
    F("type", "type", STR, ""),
    F("resolution", "resolution", FLOAT, 0.0),
    F("reflector_diameter", "reflector_diameter", FLOAT, 0.0),
    F("map_version", "map_version", INT, 0),
    F("map_line_speed", "map_line_speed", FLOAT, 0.0),
    F("map_angle_speed", "map_angle_speed", FLOAT, 0.0),
    F("map_adjust_line_speed", "map_adjust_line_speed", FLOAT, 0.0),
    F("map_adjust_angle_speed", "map_adjust_angle_speed", FLOAT, 0.0),
    F("support_type", "support_type", STR, ""),
    F("uuid", "uuid", STR, ""),
)

TEMPLATE = (
    F("id", "id", INT, required=True),
    F("name", "name", STR, ""),
    F("template_type", "template_type", STR, ""),
    F("is_default", "is_default", BOOL_TF, False),
)

PROPERTY = (
    F("name", "name", STR, ""),
    F("enable", "enable", BOOL, False),
    F("value", "value", STR, ""),
)

POINT = (
    F("class_name", "class_name", STR, "LandMark"),
    F("instance_name", "name", STR, ""),
    F("angle", "angle", FLOAT, 0.0),
    F("id", "id", INT, required=True),
    F("Gyro", "gyro", BOOL, False),
    F("navigation_laser", "navigation_laser", BOOL, True),
    F("navigation_mag", "navigation_mag", BOOL, False),
    F("navigation_qrcode", "navigation_qrcode", BOOL, False),
    F("navigation_gnss", "navigation_gnss", BOOL, False),
    F("navigation_qrstrip", "navigation_qrstrip", BOOL, False),
    F("qr_id", "qr_id", INT, 0),
    F("enable_forbidden_direction", "enable_forbidden_direction", BOOL, False),
    F("forbidden_direction", "forbidden_direction", FLOAT, 0.0),
    F("allow_revolve", "allow_revolve", BOOL, True),
    F("spin_direction", "spin_direction", STR, "both"),
    F("spin_vel", "spin_vel", FLOAT, 0.0),
    F("path_template_id", "path_template_id", OPT_INT, None),
)

CURVE = (
    F("class_name", "class_name", STR, ""),
    F("instance_name", "name", STR, ""),
    F("is_forbidden", "is_forbidden", BOOL, False),
    F("secondary_id", "secondary_id", STR, ""),
    F("id", "id", INT, required=True),
    F("curve_type", "curve_type", STR, "straight_line"),
    F("radian", "radian", FLOAT, 0.0),
    F("turn_angle", "turn_angle", FLOAT, 0.0),
    F("navigate_way", "navigate_way", INT, 0),
    F("RoadWidth", "road_width", FLOAT, 0.0),
    F("Direction", "direction", STR, "forward"),
    F("line_velocity", "line_velocity", FLOAT, 0.0),
    F("angle_velocity", "angle_velocity", FLOAT, 0.0),
    F("is_navi_fix_angle", "is_navi_fix_angle", INT, 0),
    F("nav_fix_angle", "nav_fix_angle", FLOAT, 0.0),
    F("path_template_id", "path_template_id", OPT_INT, None),
)

AREA = (
    F("class_name", "class_name", STR, ""),
    F("instance_name", "name", STR, ""),
    F("id", "id", INT, required=True),
)

# Each area kind's own attributes are declared with its class (`model.Area.xml_extra`);
# `model.AREA_FIELDS` joins them to these.

INT_FIELD_ID = F("id", "id", INT, required=True)

XY = (F("x", "x", FLOAT, required=True), F("y", "y", FLOAT, required=True))
