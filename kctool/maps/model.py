"""The typed, immutable model of a site map (`.xmap`).

Everything is a frozen dataclass so that the canvas, the simulator and the CLI can share one
map without defensive copies; an edit is ``dataclasses.replace`` and gives a new object.
Each object also keeps the attributes exactly as read (`attrs`, order and spelling kept), its
line in the file and its position among the root's children (`source_index`), which is how the
writer puts an edited object back where it came from without losing what the model does not
know. Typed fields win over `attrs` where the two disagree.

Units: coordinates in metres (map frame), angles in radians, speeds in m/s and rad/s.

Rules for the element classes the parser builds in bulk (`Header`, `PathTemplate`,
`Property`, `Point`, `Curve`): the parser skips their generated ``__init__`` (it stores each
field through ``object.__setattr__``, ~8x slower) and fills a mutable twin with the same slots
before switching ``__class__`` (`kctool.maps.forms.builder`). That is only the same object as
the constructor's while each such class
- is ``@dataclass(frozen=True, slots=True)`` directly on `object` (no inherited slots: a base
  class changes the slot layout and the ``__class__`` switch is refused);
- has no ``__post_init__`` and no ``field(init=False)`` (nothing the constructor would compute);
- keeps every invariant in the values the parser passes (it passes one for every field).
`builder` refuses a class breaking the first two before it builds anything, and
``tests/maps/test_map_builder.py`` compares its objects with the constructor's. Areas inherit
from `Area`, so the parser calls their constructor.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import ClassVar, NamedTuple

from kctool.maps import schema as S

#: Point classes the spec names; any other class_name is kept as written.
POINT_CLASSES = ("LandMark", "ChargePoint", "HomePoint", "ReturnPoint")
#: Curve shapes the spec names; an unknown curve_type is drawn as a straight line.
CURVE_TYPES = ("straight_line", "bezier_curve", "convex", "concave_arc")
#: Driving postures along a curve (the vehicle always travels from start to end).
DIRECTIONS = ("forward", "backward", "leftward", "rightward")


class Vec2(NamedTuple):
    x: float
    y: float


class Pose(NamedTuple):
    """x, y in metres; angle in radians (map frame, counter-clockwise from +x)."""

    x: float
    y: float
    angle: float


class CurveKey(NamedTuple):
    """Identifies a curve: real maps reuse one `id` for both directions of a road and tell
    them apart by `secondary_id` (``"1-1"``, ``"1-2"``); the spec's maps leave it empty."""

    id: int
    secondary_id: str = ""

    def __str__(self) -> str:
        return self.secondary_id or str(self.id)


class Attrs(Mapping[str, str]):
    """The attributes of one element as read: order and spelling kept, immutable.

    Namespaced names use lxml's Clark form (``{is_}suboptimal_path``). Equality is
    order-sensitive, because the writer keeps the order. `get_ci` ignores case.
    """

    __slots__ = ("names", "values")

    def __init__(self, names: tuple[str, ...] = (), values: tuple[str, ...] = ()) -> None:
        self.names = names
        self.values = values

    @classmethod
    def of(cls, pairs: Mapping[str, str] | Iterator[tuple[str, str]] | list[tuple[str, str]]) -> Attrs:
        items = list(pairs.items()) if isinstance(pairs, Mapping) else list(pairs)
        return cls(tuple(k for k, _ in items), tuple(v for _, v in items))

    def __getitem__(self, key: str) -> str:
        try:
            return self.values[self.names.index(key)]
        except ValueError:
            raise KeyError(key) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self.names)

    def __len__(self) -> int:
        return len(self.names)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Attrs):
            return self.names == other.names and self.values == other.values
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self.names, self.values))

    def __repr__(self) -> str:
        return f"Attrs({dict(zip(self.names, self.values))!r})"

    def get_ci(self, key: str, default: str | None = None) -> str | None:
        low = key.lower()
        for name, value in zip(self.names, self.values):
            if name.lower() == low:
                return value
        return default


NO_ATTRS = Attrs()


def _source() -> dataclasses.Field:  # line / source_index: where it came from, not what it is
    return field(default=None, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Property:
    """A ``<property name= enable= value=>`` child; `value` is kept as text."""

    name: str
    enable: bool = False
    value: str = ""
    attrs: Attrs = field(default=NO_ATTRS, repr=False)


def _find_property(props: tuple[Property, ...], name: str) -> Property | None:
    for prop in props:
        if prop.name == name:
            return prop
    return None


@dataclass(frozen=True, slots=True, kw_only=True)
class Header:
    name: str = ""
    type: str = ""
    resolution: float = 0.0
    reflector_diameter: float = 0.0
    map_version: int = 0
    map_line_speed: float = 0.0
    map_angle_speed: float = 0.0
    map_adjust_line_speed: float = 0.0
    map_adjust_angle_speed: float = 0.0
    support_type: str = ""
    uuid: str = ""
    #: As written; `max_pos` is often a placeholder (1000, 1000) — use geometry.bounds().
    min_pos: Vec2 | None = None
    max_pos: Vec2 | None = None
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()


@dataclass(frozen=True, slots=True, kw_only=True)
class PathTemplate:
    """Default properties for points (``template_type="point"``) or curves (``"line"``)."""

    id: int
    name: str = ""
    template_type: str = ""
    is_default: bool = False
    properties: tuple[Property, ...] = ()
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()

    def prop(self, name: str) -> Property | None:
        return _find_property(self.properties, name)


@dataclass(frozen=True, slots=True, kw_only=True)
class Point:
    """A station (``advanced_point``). `name` is the file's ``instance_name``."""

    id: int
    x: float
    y: float
    angle: float = 0.0
    class_name: str = "LandMark"
    name: str = ""
    gyro: bool = False
    navigation_laser: bool = True
    navigation_mag: bool = False
    navigation_qrcode: bool = False
    navigation_gnss: bool = False
    navigation_qrstrip: bool = False
    #: QR tag number under the point; 0 means none.
    qr_id: int = 0
    allow_revolve: bool = True
    #: "both", "clock" or "unclock" (anticlockwise).
    spin_direction: str = "both"
    spin_vel: float = 0.0
    enable_forbidden_direction: bool = False
    forbidden_direction: float = 0.0
    path_template_id: int | None = None
    properties: tuple[Property, ...] = ()
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()

    @property
    def pose(self) -> Pose:
        return Pose(self.x, self.y, self.angle)

    @property
    def xy(self) -> Vec2:
        return Vec2(self.x, self.y)

    def prop(self, name: str) -> Property | None:
        return _find_property(self.properties, name)


class CurveEnd(NamedTuple):
    """An end of a curve: the point id, plus the coordinates the file embeds beside it
    (a copy that can be stale; the point's own coordinates are authoritative)."""

    point_id: int
    x: float | None = None
    y: float | None = None


@dataclass(frozen=True, slots=True, kw_only=True)
class Curve:
    """A directed road from `start` to `end` (``advanced_curve``).

    `direction` is the driving posture on it (forward, backward = reversing, leftward,
    rightward = crab), not the way of travel, which is always start → end. Arcs bend by
    `radian` (central angle, rad). Speeds of 0 mean "use the vehicle's configuration".
    """

    id: int
    start: CurveEnd
    end: CurveEnd
    secondary_id: str = ""
    curve_type: str = "straight_line"
    control1: Vec2 | None = None
    control2: Vec2 | None = None
    radian: float = 0.0
    direction: str = "forward"
    line_velocity: float = 0.0
    angle_velocity: float = 0.0
    is_forbidden: bool = False
    #: 0 laser navigation, 1 QR navigation.
    navigate_way: int = 0
    road_width: float = 0.0
    turn_angle: float = 0.0
    #: 0 off, 1 fixed map angle, 2 fixed angle to the path.
    is_navi_fix_angle: int = 0
    nav_fix_angle: float = 0.0
    class_name: str = ""
    name: str = ""
    path_template_id: int | None = None
    properties: tuple[Property, ...] = ()
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()

    @property
    def key(self) -> CurveKey:
        return CurveKey(self.id, self.secondary_id)

    @property
    def start_id(self) -> int:
        return self.start.point_id

    @property
    def end_id(self) -> int:
        return self.end.point_id

    def prop(self, name: str) -> Property | None:
        return _find_property(self.properties, name)


@dataclass(frozen=True, slots=True, kw_only=True)
class Area:
    """A polygon area; subclasses add what each kind means. `tag` is the element name.

    An area kind is declared once, here: a subclass with its `tag` and its own attributes
    (`xml_extra`, which attribute feeds which field, beside the `schema.AREA` every area has),
    listed in `AREA_KINDS`. The parser, the safe XML stream, the writer's element order and the
    validator derive from that list; the canvas needs its style (``kctool/ui/map/style.py``,
    a test fails for a kind without one). Recipe: docs/architecture.md.
    """

    tag: ClassVar[str] = ""
    xml_extra: ClassVar[tuple[S.AttrField, ...]] = ()
    id: int
    vertices: tuple[Vec2, ...] = ()
    name: str = ""
    class_name: str = ""
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()


@dataclass(frozen=True, slots=True, kw_only=True)
class AdvancedArea(Area):
    """Sensor-override area: `ultrasonic` / `laseravoiding` true means that sensor is muted."""

    tag: ClassVar[str] = "advanced_area"
    xml_extra: ClassVar[tuple[S.AttrField, ...]] = (
        S.F("area_type", "area_type", S.INT, 0),
        S.F("ultrasonic", "ultrasonic", S.BOOL, False),
        S.F("laseravoiding", "laseravoiding", S.BOOL, False),
    )
    area_type: int = 0
    ultrasonic: bool = False
    laseravoiding: bool = False


@dataclass(frozen=True, slots=True, kw_only=True)
class DivideArea(Area):
    """Work area assigned to vehicles."""

    tag: ClassVar[str] = "divide_area"


@dataclass(frozen=True, slots=True, kw_only=True)
class ExamineArea(Area):
    """Maintenance (no-go) area. The file's ``examine_open="1"`` means the ban is *off*;
    a missing attribute counts as closed, the safe reading."""

    tag: ClassVar[str] = "examine_area"
    xml_extra: ClassVar[tuple[S.AttrField, ...]] = (S.F("examine_open", "examine_open", S.BOOL, False),)
    examine_open: bool = False

    @property
    def closed(self) -> bool:
        return not self.examine_open


@dataclass(frozen=True, slots=True, kw_only=True)
class TrafficArea(Area):
    """At most `traffic_count` vehicles inside at once."""

    tag: ClassVar[str] = "traffic_area"
    xml_extra: ClassVar[tuple[S.AttrField, ...]] = (
        S.F("traffic_count", "traffic_count", S.INT, 1),
        S.F("goal_enable", "goal_enable", S.BOOL, False),
    )
    traffic_count: int = 1
    goal_enable: bool = False


@dataclass(frozen=True, slots=True)
class RequestDevice:
    """A device asked before entering a resource request area (``MODBUS_TCP``, ``HTTP``)."""

    type: str
    params: tuple[tuple[str, str], ...] = ()
    attrs: Attrs = field(default=NO_ATTRS, repr=False)

    def param(self, name: str, default: str | None = None) -> str | None:
        for key, value in self.params:
            if key == name:
                return value
        return default


@dataclass(frozen=True, slots=True, kw_only=True)
class ResourceRequestArea(Area):
    tag: ClassVar[str] = "resource_request_area"
    devices: tuple[RequestDevice, ...] = ()


#: Every area kind, in the order areas follow curves in real files: the one list of kinds.
AREA_KINDS: tuple[type[Area], ...] = (AdvancedArea, DivideArea, ExamineArea, TrafficArea, ResourceRequestArea)

#: Element name → area class.
AREA_CLASSES: dict[str, type[Area]] = {cls.tag: cls for cls in AREA_KINDS}

#: Element name → its attributes (the common `schema.AREA` ones, then the kind's own).
AREA_FIELDS: dict[str, tuple[S.AttrField, ...]] = {cls.tag: S.AREA + cls.xml_extra for cls in AREA_KINDS}

#: Top-level element names in the order real files have them (the writer keeps that order; the
#: XML stream asks libxml2 for these).
TOP_LEVEL_TAGS: tuple[str, ...] = ("header", "path_template", "advanced_point", "advanced_curve",
                                   *AREA_CLASSES, "annotation")


@dataclass(frozen=True, slots=True, kw_only=True)
class Annotation:
    """A text note on the canvas; its layout is not in the spec, so attributes are kept
    as read and only `text` and `pos` (a ``<pos>`` child, if any) are typed."""

    text: str = ""
    pos: Vec2 | None = None
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()


@dataclass(frozen=True, slots=True, kw_only=True)
class OtherElement:
    """A top-level element kctool does not know; kept so that saving loses nothing."""

    tag: str
    attrs: Attrs = field(default=NO_ATTRS, repr=False)
    line: int | None = _source()
    source_index: int | None = _source()


@dataclass(frozen=True, kw_only=True)
class SiteMap:
    """One site map. Lookups are built on first use and cached (the map is immutable).

    `source` holds the original file bytes, so that the writer can keep what the model does
    not represent (whitespace, comments, unknown children); `path` is where it was read.
    """

    header: Header = field(default_factory=Header)
    templates: tuple[PathTemplate, ...] = ()
    points: tuple[Point, ...] = ()
    curves: tuple[Curve, ...] = ()
    areas: tuple[Area, ...] = ()
    annotations: tuple[Annotation, ...] = ()
    others: tuple[OtherElement, ...] = ()
    source: bytes | None = field(default=None, compare=False, repr=False)
    path: str | None = field(default=None, compare=False)

    @cached_property
    def points_by_id(self) -> Mapping[int, Point]:
        """Point id → point; with duplicate ids the first in the file wins."""
        table: dict[int, Point] = {}
        for point in self.points:
            table.setdefault(point.id, point)
        return table

    @cached_property
    def curves_by_key(self) -> Mapping[CurveKey, Curve]:
        table: dict[CurveKey, Curve] = {}
        for curve in self.curves:
            table.setdefault(curve.key, curve)
        return table

    @cached_property
    def curves_by_ends(self) -> Mapping[tuple[int, int], tuple[Curve, ...]]:
        """(start point id, end point id) → curves in file order."""
        table: dict[tuple[int, int], list[Curve]] = {}
        for curve in self.curves:
            table.setdefault((curve.start.point_id, curve.end.point_id), []).append(curve)
        return {k: tuple(v) for k, v in table.items()}

    def point(self, point_id: int) -> Point:
        """Raises KeyError for an unknown id."""
        return self.points_by_id[point_id]

    def curve(self, key: CurveKey | tuple[int, str]) -> Curve:
        """Raises KeyError for an unknown key."""
        return self.curves_by_key[CurveKey(*key)]

    def curve_between(self, start_id: int, end_id: int) -> Curve:
        """The first curve from `start_id` to `end_id`; KeyError if none."""
        return self.curves_by_ends[(start_id, end_id)][0]

    def curves_between(self, start_id: int, end_id: int) -> tuple[Curve, ...]:
        return self.curves_by_ends.get((start_id, end_id), ())

    def areas_of(self, kind: type[Area]) -> tuple[Area, ...]:
        return tuple(a for a in self.areas if isinstance(a, kind))

    def counts(self) -> dict[str, object]:
        """Counts by kind: points by class, curves by type, areas by element name."""
        by_class: dict[str, int] = {}
        for p in self.points:
            by_class[p.class_name] = by_class.get(p.class_name, 0) + 1
        by_type: dict[str, int] = {}
        for c in self.curves:
            by_type[c.curve_type] = by_type.get(c.curve_type, 0) + 1
        by_area: dict[str, int] = {tag: 0 for tag in AREA_CLASSES}
        for a in self.areas:
            by_area[a.tag] = by_area.get(a.tag, 0) + 1
        return {
            "points": len(self.points),
            "points_by_class": by_class,
            "curves": len(self.curves),
            "curves_by_type": by_type,
            "areas": len(self.areas),
            "areas_by_kind": by_area,
            "path_templates": len(self.templates),
            "annotations": len(self.annotations),
            "other_elements": len(self.others),
        }
