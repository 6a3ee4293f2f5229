"""Write a SiteMap back to `.xmap`, changing in the file only what the model changed.

A map read from a file carries its original bytes. The writer parses them again (with the same
hardened parser), pairs each model object with its element through `source_index`, and
touches an attribute only when the typed value no longer equals what its original text reads
as; unknown attributes, unknown children, comments, whitespace and attribute order stay as
they were. Objects dropped from the model are dropped from the file; new objects (no
`source_index`) are written next to their kind, in the real tool's style. An unchanged map is
written back byte for byte.

Maps built from scratch (the demo site, benchmarks) are written whole: ``style="full"`` gives
every element the attribute set the vendor's tool writes; ``style="lean"`` only what the model
holds (small files for benchmarks).
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Sequence
from typing import Any, Literal

from lxml import etree

from kctool.fileio import atomic_write_bytes
from kctool.maps import schema
from kctool.maps.errors import MapFileError
from kctool.maps.model import (
    AREA_FIELDS,
    TOP_LEVEL_TAGS,
    Annotation,
    Area,
    Curve,
    CurveEnd,
    Header,
    OtherElement,
    PathTemplate,
    Point,
    Property,
    ResourceRequestArea,
    SiteMap,
    Vec2,
)
from kctool.maps.safexml import parse_document, top_level
from kctool.maps.schema import AttrField

Style = Literal["full", "lean"]
INDENT = "    "

# Attribute sets the vendor's tool writes (order and defaults as in field files). Only used
# for new elements in "full" style; typed fields override these defaults.
POINT_TEMPLATE: tuple[tuple[str, str], ...] = tuple(
    (k, v) for k, v in (
        ("class_name", "LandMark"), ("instance_name", ""), ("angle", "0"), ("id", ""),
        ("laseravoiding_area_id", "0"), ("obs_enable", "0"), ("Gyro", "0"),
        ("need_adjust", "0"), ("adjust_type", "roll_back"), ("navigation_laser", "1"),
        ("navigation_mag", "0"), ("navigation_qrcode", "0"), ("navigation_gnss", "0"),
        ("navigation_qrstrip", "0"), ("qr_id", "0"), ("enable_forbidden_direction", "0"),
        ("forbidden_direction", "0.000000"), ("allow_revolve", "1"), ("leave_point", "0"),
        ("enter_point", "0"), ("enable_spin_direction", ""), ("spin_direction", "both"),
        ("spin_vel", "0.000000"), ("tag_coord_spin", "0.000000"), ("x_deviation", "0"),
        ("y_deviation", "0"), ("angle_adjust", "0"), ("angle_adjust_enable", "0"),
        ("is_work_point", "0"), ("work_desc", ""), ("path_template_id", "2"),
        ("enable_rotate_vel", "0"), ("rotate_vel", "0.000000"), ("distance_precision", ""),
        ("theta_precision", ""), ("is_unrotate_point", ""), ("is_unavoid_point", ""),
        ("support_type", ""),
    )
)
_NS_IS = "is_"
CURVE_TEMPLATE: tuple[tuple[str, str], ...] = (
    ("class_name", ""), ("instance_name", ""), ("is_forbidden", "0"), ("user_id", ""),
    ("secondary_id", ""), ("id", ""), ("support_type", ""), ("curve_type", "straight_line"),
    ("radian", "0"), ("turn_angle", "0"), ("is_trafic", "0"), ("outdistance", "0.000000"),
    ("navigate_way", "0"), ("laseravoiding", "0"), ("RoadWidth", "1.2"),
    ("start_series_way", "-1"), ("end_series_way", "-1"), ("start_control_distance", "1"),
    ("end_control_distance", "1"), ("obs_enable", "0"), ("laseravoiding_area_id", "0"),
    ("set_value_qrstrip", "0"), ("start_strip_data", "0"), ("end_strip_data", "0"),
    ("y_offset_value_qr", ""), ("set_value_y_offset_qrstrip", ""), ("Direction", "forward"),
    ("line_velocity", "0.000000"), ("angle_velocity", "0.000000"),
    ("is_navi_fix_angle", "0"), ("nav_fix_angle", "0.000000"), ("detour", "0"),
    ("detour_offset", "-1.000000"), ("effective_condition", "0"), ("path_template_id", "1"),
    (f"{{{_NS_IS}}}suboptimal_path", ""), ("theta_precision", ""), ("turn_radius", ""),
)
HEADER_TEMPLATE: tuple[tuple[str, str], ...] = (
    ("type", ""), ("name", ""), ("resolution", "0.020"), ("reflector_diameter", "0.075000"),
    ("colum", "0"), ("row", "0"), ("distance", "0.000000"), ("map_line_speed", "0.000000"),
    ("map_angle_speed", "0.000000"), ("map_adjust_line_speed", "0.100000"),
    ("map_adjust_angle_speed", "0.100000"), ("map_version", "0"),
    ("longitude", "0.000000000000"), ("latitude", "0.000000000000"),
    ("compress", "0.000000000000"), ("nav_plan_strategy", "0"), ("support_type", ""),
    ("uuid", ""),
)

#: Order of kinds in a file; new elements go after the last element of their kind (or of
#: the nearest kind before it).
KIND_ORDER = TOP_LEVEL_TAGS


def to_bytes(site: SiteMap, *, style: Style = "full") -> bytes:
    """The map as `.xmap` bytes. `style` applies to elements the model adds."""
    if site.source is None:
        return _Writer(site, style).from_scratch()
    return _Writer(site, style).update()


def save_map(site: SiteMap, path: str | os.PathLike[str], *, style: Style = "full") -> None:
    """Write atomically (`kctool.fileio`: temp file, fsync, replace) so a crash never leaves half
    a map; an existing file keeps its mode."""
    atomic_write_bytes(path, to_bytes(site, style=style))


# libxml2 writes namespace declarations before all attributes; the vendor writes
# ``… path_template_id="1" xmlns:is_="is_" is_:suboptimal_path=""``. Put them back beside
# their first use so that unchanged curves stay byte-identical.
_NS_INSIDE = re.compile(rb'" xmlns:[\w.-]+="[^"]*" ')
_NS_FIRST = re.compile(rb'<([\w:.-]+) (xmlns:([\w.-]+)="[^"]*") ([^<>]*? )(\3:)')


def _kind(obj: object) -> str:
    if isinstance(obj, Point):
        return "advanced_point"
    if isinstance(obj, Curve):
        return "advanced_curve"
    if isinstance(obj, Area):
        return obj.tag
    if isinstance(obj, PathTemplate):
        return "path_template"
    if isinstance(obj, Header):
        return "header"
    if isinstance(obj, Annotation):
        return "annotation"
    if isinstance(obj, OtherElement):
        return obj.tag.lower()
    raise TypeError(f"not a map object: {obj!r}")


def _lower_tag(el: etree._Element) -> str | None:
    return el.tag.lower() if isinstance(el.tag, str) else None


def _same(f: AttrField, text: str, value: Any) -> bool:
    try:
        return f.read(text) == value
    except ValueError:
        return False


def _desired(base: Iterable[tuple[str, str]], spec: Sequence[AttrField], obj: Any,
             *, add_defaults: bool) -> list[tuple[str, str]]:
    """`base` attributes with the typed fields of `obj` written over them where they differ."""
    items = list(base)
    where = {}
    for i, (k, _) in enumerate(items):
        where.setdefault(k.lower(), i)
    for f in spec:
        value = getattr(obj, f.name)
        i = where.get(f.xml.lower())
        if i is not None:
            if not _same(f, items[i][1], value):
                items[i] = (items[i][0], f.codec.format(value))
        elif add_defaults or value != f.default or f.required:
            items.append((f.xml, f.codec.format(value)))
    return items


def _set_attrs(el: etree._Element, items: list[tuple[str, str]]) -> bool:
    if list(el.items()) == items:
        return False
    el.attrib.clear()
    for k, v in items:
        el.set(k, v)
    return True


def _children(el: etree._Element, tag: str) -> list[etree._Element]:
    return [c for c in el if _lower_tag(c) == tag]


def _nsmap_for(items: Iterable[tuple[str, str]]) -> dict[str, str] | None:
    nsmap = {}
    for k, _ in items:
        if k.startswith("{"):
            uri = k[1:k.index("}")]
            prefix = uri if uri.isidentifier() else f"ns{len(nsmap)}"
            nsmap[prefix] = uri
    return nsmap or None


def _new(tag: str, items: list[tuple[str, str]], parent: etree._Element | None = None
         ) -> etree._Element:
    nsmap = _nsmap_for(items)
    el = (etree.SubElement(parent, tag, nsmap=nsmap) if parent is not None
          else etree.Element(tag, nsmap=nsmap))
    for k, v in items:
        el.set(k, v)
    return el


def _xy_items(v: Vec2) -> list[tuple[str, str]]:
    return [("x", schema.format_float(v.x)), ("y", schema.format_float(v.y))]


def _indent(el: etree._Element, level: int) -> None:
    """Indent a freshly built subtree the way the vendor's tool does; leaves get `<a></a>`."""
    kids = [c for c in el]
    if not kids:
        if el.text is None:
            el.text = ""
        return
    el.text = "\n" + INDENT * (level + 1)
    for i, child in enumerate(kids):
        _indent(child, level + 1)
        child.tail = "\n" + INDENT * (level + (1 if i < len(kids) - 1 else 0))


class _Writer:
    def __init__(self, site: SiteMap, style: Style) -> None:
        self.site = site
        self.full = style == "full"
        self.changed = False

    # -- whole-file paths -----------------------------------------------------------------
    def objects(self) -> list[object]:
        s = self.site
        return [s.header, *s.templates, *s.points, *s.curves, *s.areas, *s.annotations,
                *s.others]

    def from_scratch(self) -> bytes:
        root = etree.Element("MAP")
        for obj in self.objects():
            root.append(self.build(obj))
        _indent(root, 0)
        return etree.tostring(root, encoding="UTF-8")

    def update(self) -> bytes:
        source = self.site.source
        assert source is not None
        name = self.site.path or "<map source>"
        root = parse_document(source, source=name, max_bytes=max(len(source), 1))
        children = top_level(root)
        claimed: dict[int, object] = {}
        new: list[object] = []
        for obj in self.objects():
            i = getattr(obj, "source_index", None)
            if isinstance(obj, Header) and i is None and obj == Header():
                continue  # the map had no header and the model did not add one
            if (i is not None and 0 <= i < len(children) and i not in claimed
                    and _lower_tag(children[i]) == _kind(obj)):
                claimed[i] = obj
            else:
                new.append(obj)
        for i, el in enumerate(children):
            obj = claimed.get(i)
            if obj is None:
                self.remove(el)
            else:
                self.sync(el, obj)
        for obj in new:
            self.insert(root, self.build(obj), _kind(obj))
        if not self.changed:
            return source
        if b"/>" not in source:  # the vendor writes <a></a>; keep that style throughout
            for el in root.iter():
                if isinstance(el.tag, str) and len(el) == 0 and el.text is None:
                    el.text = ""
        encoding = root.getroottree().docinfo.encoding or "UTF-8"
        head = source.lstrip(b"\xef\xbb\xbf \t\r\n")[:5]
        declare = head == b"<?xml" or encoding.upper() not in ("UTF-8", "UTF8")
        out = etree.tostring(root.getroottree(), encoding=encoding, xml_declaration=declare)
        if _NS_INSIDE.search(source):
            out = _NS_FIRST.sub(rb"<\1 \4\2 \5", out)
        if b"\r\n" in source and encoding.upper() in ("UTF-8", "UTF8"):
            out = out.replace(b"\n", b"\r\n")
        return out

    def remove(self, el: etree._Element) -> None:
        parent = el.getparent()
        prev = el.getprevious()
        if el.getnext() is None and prev is not None:
            prev.tail = el.tail  # keep the closing tag's indentation
        parent.remove(el)
        self.changed = True

    def insert(self, root: etree._Element, el: etree._Element, kind: str) -> None:
        _indent(el, 1)
        order = KIND_ORDER.index(kind) if kind in KIND_ORDER else len(KIND_ORDER)
        anchor = None
        for child in root:
            ck = _lower_tag(child)
            if ck is None:
                continue
            rank = KIND_ORDER.index(ck) if ck in KIND_ORDER else len(KIND_ORDER)
            if rank <= order:
                anchor = child
        if anchor is None:
            el.tail = root.text if root.text is not None else "\n" + INDENT
            root.text = "\n" + INDENT
            root.insert(0, el)
        else:
            el.tail = anchor.tail
            anchor.tail = "\n" + INDENT
            anchor.addnext(el)
        self.changed = True

    # -- syncing an existing element ------------------------------------------------------
    def attrs(self, el: etree._Element, spec: Sequence[AttrField], obj: Any) -> None:
        base = obj.attrs.items() if len(obj.attrs) else el.items()
        if _set_attrs(el, _desired(base, spec, obj, add_defaults=False)):
            self.changed = True

    def xy(self, el: etree._Element, v: Vec2) -> None:
        items = _desired(el.items(), schema.XY, v, add_defaults=True)
        if _set_attrs(el, items):
            self.changed = True

    def xy_child(self, parent: etree._Element, tag: str, v: Vec2 | None,
                 after: Sequence[str] = ()) -> None:
        found = _children(parent, tag)
        if v is None:
            for el in found:
                self.remove(el)
            return
        if found:
            self.xy(found[0], v)
            return
        el = _new(tag, _xy_items(v))
        el.text = ""
        self.place_child(parent, el, after)

    def place_child(self, parent: etree._Element, el: etree._Element,
                    after: Sequence[str]) -> None:
        anchor = None
        for child in parent:
            if _lower_tag(child) in after:
                anchor = child
        kids = list(parent)
        if anchor is not None:
            el.tail = anchor.tail
            anchor.addnext(el)
        elif kids:
            el.tail = parent.text
            parent.insert(0, el)
        else:
            parent.text = "\n" + INDENT * 2
            el.tail = "\n" + INDENT
            parent.append(el)
        self.changed = True

    def properties(self, el: etree._Element, props: tuple[Property, ...]) -> None:
        existing = _children(el, "property")
        for i, prop in enumerate(props):
            if i < len(existing):
                base = prop.attrs.items() if len(prop.attrs) else existing[i].items()
                if _set_attrs(existing[i], _desired(base, schema.PROPERTY, prop,
                                                    add_defaults=True)):
                    self.changed = True
            else:
                new = _new("property", self.prop_items(prop))
                new.text = ""
                self.place_child(el, new, ("property", "pos", "original_path"))
        for extra in existing[len(props):]:
            self.remove(extra)

    def sync(self, el: etree._Element, obj: object) -> None:
        if isinstance(obj, Point):
            self.attrs(el, schema.POINT, obj)
            self.xy_child(el, "pos", obj.xy, after=("original_path",))
            self.properties(el, obj.properties)
        elif isinstance(obj, Curve):
            self.attrs(el, schema.CURVE, obj)
            self.curve_end(el, "start_pos", obj.start)
            self.curve_end(el, "end_pos", obj.end)
            self.xy_child(el, "control1_pos", obj.control1, after=("start_pos", "end_pos"))
            self.xy_child(el, "control2_pos", obj.control2,
                          after=("start_pos", "end_pos", "control1_pos"))
            self.properties(el, obj.properties)
        elif isinstance(obj, Area):
            self.attrs(el, AREA_FIELDS[obj.tag], obj)
            self.vertices(el, obj.vertices)
            if isinstance(obj, ResourceRequestArea):
                self.devices(el, obj)
        elif isinstance(obj, PathTemplate):
            self.attrs(el, schema.TEMPLATE, obj)
            self.properties(el, obj.properties)
        elif isinstance(obj, Header):
            self.attrs(el, schema.HEADER, obj)
            self.xy_child(el, "min_pos", obj.min_pos)
            self.xy_child(el, "max_pos", obj.max_pos, after=("min_pos",))
        elif isinstance(obj, Annotation):
            self.annotation(el, obj)
        elif isinstance(obj, OtherElement):
            if len(obj.attrs) and _set_attrs(el, list(obj.attrs.items())):
                self.changed = True

    def curve_end(self, curve_el: etree._Element, tag: str, end: CurveEnd) -> None:
        found = _children(curve_el, tag)
        if not found:
            curve_el.insert(0 if tag == "start_pos" else 1, self.build_end(tag, end))
            self.changed = True
            return
        el = found[0]
        old = el.get("id")
        if old is None or not _same(schema.INT_FIELD_ID, old, end.point_id):
            point = self.site.points_by_id.get(end.point_id)
            if point is not None:  # a new endpoint: the embedded copy becomes that point
                items = self.point_items(point)
            else:
                items = [(k, v) for k, v in el.items()]
                items = [(k, str(end.point_id) if k.lower() == "id" else v) for k, v in items]
                if not any(k.lower() == "id" for k, _ in items):
                    items.append(("id", str(end.point_id)))
            if _set_attrs(el, items):
                self.changed = True
        if end.x is not None and end.y is not None:
            self.xy_child(el, "pos", Vec2(end.x, end.y), after=("original_path",))

    def vertices(self, el: etree._Element, vertices: tuple[Vec2, ...]) -> None:
        existing = _children(el, "posgroup")
        for i, v in enumerate(vertices):
            if i < len(existing):
                self.xy(existing[i], v)
            else:
                new = _new("posgroup", _xy_items(v))
                new.text = ""
                self.place_child(el, new, ("posgroup",))
        for extra in existing[len(vertices):]:
            self.remove(extra)

    def devices(self, el: etree._Element, area: ResourceRequestArea) -> None:
        existing = _children(el, "request_devices")
        current = []
        for d in existing:
            current.append((d.get("type") or "",
                            tuple((p.get("name") or "", p.get("value") or "")
                                  for p in _children(d, "param"))))
        wanted = [(d.type, d.params) for d in area.devices]
        if current == wanted:
            return
        for d in existing:
            self.remove(d)
        for dev in area.devices:
            new = self.build_device(dev)
            _indent(new, 2)
            self.place_child(el, new, ("posgroup", "request_devices"))

    def annotation(self, el: etree._Element, obj: Annotation) -> None:
        items = list(obj.attrs.items()) if len(obj.attrs) else list(el.items())
        has_text_attr = any(k.lower() == "text" for k, _ in items)
        if has_text_attr:
            items = [(k, obj.text if k.lower() == "text" else v) for k, v in items]
        elif (el.text or "").strip() != obj.text:
            el.text = obj.text
            self.changed = True
        if _set_attrs(el, items):
            self.changed = True
        if obj.pos is not None or _children(el, "pos"):
            self.xy_child(el, "pos", obj.pos)

    # -- building new elements ------------------------------------------------------------
    def prop_items(self, prop: Property) -> list[tuple[str, str]]:
        return _desired(prop.attrs.items(), schema.PROPERTY, prop, add_defaults=True)

    def point_items(self, p: Point) -> list[tuple[str, str]]:
        base = p.attrs.items() if len(p.attrs) else (POINT_TEMPLATE if self.full else ())
        return _desired(base, schema.POINT, p, add_defaults=False)

    def build_end(self, tag: str, end: CurveEnd) -> etree._Element:
        point = self.site.points_by_id.get(end.point_id)
        if self.full and point is not None:
            el = _new(tag, self.point_items(point))
            etree.SubElement(el, "original_path")
        else:
            el = _new(tag, [("id", str(end.point_id))])
        x = end.x if end.x is not None else (point.x if point else None)
        y = end.y if end.y is not None else (point.y if point else None)
        if x is not None and y is not None:
            _new("pos", _xy_items(Vec2(x, y)), el)
        return el

    def build_device(self, dev) -> etree._Element:  # noqa: ANN001
        items = list(dev.attrs.items()) if len(dev.attrs) else [("type", dev.type)]
        items = [(k, dev.type if k.lower() == "type" else v) for k, v in items]
        el = _new("request_devices", items)
        for name, value in dev.params:
            _new("param", [("name", name), ("value", value)], el)
        return el

    def build(self, obj: object) -> etree._Element:
        full = self.full
        if isinstance(obj, Point):
            el = _new("advanced_point", self.point_items(obj))
            if full:
                etree.SubElement(el, "original_path")
            _new("pos", _xy_items(obj.xy), el)
            for prop in obj.properties:
                _new("property", self.prop_items(prop), el)
            return el
        if isinstance(obj, Curve):
            base = obj.attrs.items() if len(obj.attrs) else (CURVE_TEMPLATE if full else ())
            el = _new("advanced_curve", _desired(base, schema.CURVE, obj, add_defaults=False))
            el.append(self.build_end("start_pos", obj.start))
            el.append(self.build_end("end_pos", obj.end))
            for tag, v in (("control1_pos", obj.control1), ("control2_pos", obj.control2)):
                if v is not None:
                    _new(tag, _xy_items(v), el)
            for prop in obj.properties:
                _new("property", self.prop_items(prop), el)
            return el
        if isinstance(obj, Area):
            el = _new(obj.tag, _desired(obj.attrs.items(), AREA_FIELDS[obj.tag], obj,
                                        add_defaults=full))
            for v in obj.vertices:
                _new("posgroup", _xy_items(v), el)
            if isinstance(obj, ResourceRequestArea):
                for dev in obj.devices:
                    el.append(self.build_device(dev))
            return el
        if isinstance(obj, PathTemplate):
            el = _new("path_template", _desired(obj.attrs.items(), schema.TEMPLATE, obj,
                                                add_defaults=True))
            for prop in obj.properties:
                _new("property", self.prop_items(prop), el)
            return el
        if isinstance(obj, Header):
            base = obj.attrs.items() if len(obj.attrs) else (HEADER_TEMPLATE if full else ())
            el = _new("header", _desired(base, schema.HEADER, obj, add_defaults=False))
            for tag, v in (("min_pos", obj.min_pos), ("max_pos", obj.max_pos)):
                if v is not None:
                    _new(tag, _xy_items(v), el)
            return el
        if isinstance(obj, Annotation):
            el = _new("annotation", list(obj.attrs.items()))
            if obj.text and not any(k.lower() == "text" for k in obj.attrs):
                el.set("text", obj.text)
            if obj.pos is not None:
                _new("pos", _xy_items(obj.pos), el)
            return el
        if isinstance(obj, OtherElement):
            return _new(obj.tag, list(obj.attrs.items()))
        raise MapFileError(f"cannot write {type(obj).__name__}")
