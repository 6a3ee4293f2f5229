"""Site maps (`.xmap`): a safe parser, a typed immutable model, geometry, routing, a faithful
writer and a validator. No Qt here (an import-linter contract keeps it so).

Typical use::

    from kctool.maps import load_map, geometry_of, route, validate
    site = load_map("site.xmap")
    r = route(site, 1, 42)              # Route(points=(1, …, 42), curves=(CurveKey…), length)
    shape = geometry_of(site).shape(site.curves[0])
    shape.point_at(1.5)                 # Pose(x, y, heading)
"""

from kctool.maps.errors import MapFileError, RouteError
from kctool.maps.geometry import (
    Bounds,
    CurvePaths,
    MapGeometry,
    Shape,
    body_heading,
    bounds,
    curve_length,
    curve_paths,
    geometry_of,
    nearest_curve,
    nearest_point,
    shape_of,
)
from kctool.maps.model import (
    AdvancedArea,
    Annotation,
    Area,
    Attrs,
    Curve,
    CurveEnd,
    CurveKey,
    DivideArea,
    ExamineArea,
    Header,
    OtherElement,
    PathTemplate,
    Point,
    Pose,
    Property,
    RequestDevice,
    ResourceRequestArea,
    SiteMap,
    TrafficArea,
    Vec2,
)
from kctool.maps.parser import DEFAULT_MAX_BYTES, load_map, parse_map
from kctool.maps.routing import Route, RouteGraph, Step, route
from kctool.maps.validate import Issue, ValidationReport, validate
from kctool.maps.writer import save_map, to_bytes

__all__ = [
    "AdvancedArea", "Annotation", "Area", "Attrs", "Bounds", "Curve", "CurveEnd", "CurveKey",
    "CurvePaths", "DEFAULT_MAX_BYTES", "DivideArea", "ExamineArea", "Header", "Issue",
    "MapFileError", "MapGeometry", "OtherElement", "PathTemplate", "Point", "Pose", "Property",
    "RequestDevice", "ResourceRequestArea", "Route", "RouteError", "RouteGraph", "Shape",
    "SiteMap", "Step", "TrafficArea", "ValidationReport", "Vec2", "body_heading", "bounds",
    "curve_length", "curve_paths", "geometry_of", "load_map", "nearest_curve",
    "nearest_point", "parse_map", "route", "save_map", "shape_of", "to_bytes", "validate",
]
