"""Read `.xmap` files into the model (see model.py), as real field files write them.

Real files differ from spec §9.1 (supplement, last section): mixed-case attribute names,
empty values for numbers, ``secondary_id`` pairs sharing one curve id, a namespaced attribute
on curves, and full point copies inside ``start_pos``/``end_pos``. The parser reads only what
the model types and keeps every attribute as text beside it; the original bytes ride along
in `SiteMap.source` for the writer.

Speed matters (50k points / 60k curves in well under 1.5 s): the work per element is one
lookup of its attribute layout (cached per distinct attribute-name tuple) and one conversion
per typed field.
"""

from __future__ import annotations

import gc
import os
from typing import Any

from lxml import etree

from kctool.maps import schema
from kctool.maps.errors import MapFileError
from kctool.maps.model import (
    AREA_CLASSES,
    Annotation,
    Area,
    Attrs,
    Curve,
    CurveEnd,
    Header,
    OtherElement,
    PathTemplate,
    Point,
    Property,
    RequestDevice,
    SiteMap,
    Vec2,
)
from kctool.maps.safexml import DEFAULT_MAX_BYTES, iter_top_level, read_limited
from kctool.maps.schema import AttrField

__all__ = ["load_map", "parse_map", "DEFAULT_MAX_BYTES"]


def load_map(path: str | os.PathLike[str], *, max_bytes: int = DEFAULT_MAX_BYTES) -> SiteMap:
    """Read a map file. Raises MapFileError naming file, line and element on any problem;
    files over `max_bytes` are refused before parsing."""
    data = read_limited(path, max_bytes)
    return parse_map(data, source=str(path), max_bytes=max_bytes)


def parse_map(
    data: bytes, *, source: str = "<memory>", max_bytes: int = DEFAULT_MAX_BYTES
) -> SiteMap:
    """Parse map bytes; `source` names them in error messages."""
    stream = iter_top_level(data, source=source, max_bytes=max_bytes)
    # The model is acyclic; pausing the cyclic GC while building ~10^5 objects saves ~30 %.
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _Reader(source).read(stream, data)
    finally:
        if was_enabled:
            gc.enable()


_new_tuple = tuple.__new__  # Vec2(x, y) without NamedTuple's Python-level __new__


def _describe(el: etree._Element) -> str:
    tag = el.tag if isinstance(el.tag, str) else "?"
    ident = el.get("id")
    return f"{tag} id={ident}" if ident is not None else tag


def _get_ci(el: etree._Element, name: str) -> str | None:
    value = el.get(name)
    if value is None:
        low = name.lower()
        for key, val in el.items():
            if key.lower() == low:
                return val
    return value


class _Reader:
    """One parse: holds the file name for messages and the attribute-layout cache."""

    def __init__(self, source: str) -> None:
        self.source = source
        self._plans: dict[tuple[int, tuple[str, ...]], tuple[tuple[str, ...], tuple]] = {}

    # -- errors ---------------------------------------------------------------------------
    def error(self, el: etree._Element, message: str) -> MapFileError:
        return MapFileError(message, path=self.source, line=el.sourceline, element=_describe(el))

    # -- attributes -----------------------------------------------------------------------
    def fields(
        self, el: etree._Element, spec: tuple[AttrField, ...], kw: dict[str, Any]
    ) -> Attrs:
        """Fill `kw` with the typed fields of `spec` from `el`; return all attributes."""
        names = tuple(el.keys())
        cache_key = (id(spec), names)
        plan = self._plans.get(cache_key)
        if plan is None:
            plan = self._plan(spec, names)
        shared_names, present, defaults, missing = plan
        values = tuple(el.values())
        kw.update(defaults)
        for name, index, parse, f in present:
            text = values[index]
            if text:
                try:
                    kw[name] = parse(text)
                except ValueError as exc:
                    raise self.error(el, f"attribute {f.xml}={text!r} is {exc}") from None
            elif f.required:
                raise self.error(el, f"attribute {f.xml} is missing or empty")
        if missing:
            raise self.error(el, f"attribute {missing[0].xml} is missing or empty")
        return Attrs(shared_names, values)

    def _plan(self, spec: tuple[AttrField, ...], names: tuple[str, ...]) -> tuple:
        low: dict[str, int] = {}
        for i, name in enumerate(names):
            low.setdefault(name.lower(), i)
        present = []
        defaults = {}
        for f in spec:
            index = low.get(f.xml.lower())
            defaults[f.name] = f.default
            if index is not None:
                present.append((f.name, index, f.codec.parse, f))
        missing = tuple(f for f in spec if f.required and low.get(f.xml.lower()) is None)
        plan = (names, tuple(present), defaults, missing)
        self._plans[(id(spec), names)] = plan
        return plan

    def xy(self, el: etree._Element) -> Vec2:
        get = el.get
        try:
            x = float(get("x"))  # type: ignore[arg-type]
            y = float(get("y"))  # type: ignore[arg-type]
        except (TypeError, ValueError):
            return self._xy_slow(el)
        if x - x != 0.0 or y - y != 0.0:  # NaN or infinity
            return self._xy_slow(el)
        return _new_tuple(Vec2, (x, y))

    def _xy_slow(self, el: etree._Element) -> Vec2:
        """Case-insensitive names, and a clear message for bad numbers."""
        out: list[float] = []
        for f in schema.XY:
            text = _get_ci(el, f.xml)
            try:
                out.append(f.read(text))
            except ValueError as exc:
                raise self.error(el, f"attribute {f.xml} {exc}") from None
        return Vec2(out[0], out[1])

    def prop(self, el: etree._Element) -> Property:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.PROPERTY, kw)
        return Property(attrs=attrs, **kw)

    # -- document -------------------------------------------------------------------------
    def read(self, stream, data: bytes) -> SiteMap:  # noqa: ANN001 - iter_top_level()
        roots = 0
        header: Header | None = None
        templates: list[PathTemplate] = []
        points: list[Point] = []
        curves: list[Curve] = []
        areas: list[Area] = []
        annotations: list[Annotation] = []
        others: list[OtherElement] = []
        point = self.point
        curve = self.curve
        for root, index, el in stream:
            if index < 0:
                roots += 1
                if not isinstance(root.tag, str) or root.tag.upper() != "MAP":
                    raise self.error(
                        root, "the root element must be <MAP>; this is not a .xmap map")
                continue
            tag = el.tag
            low = tag.lower()
            if low == "advanced_point":
                points.append(point(el, index))
            elif low == "advanced_curve":
                curves.append(curve(el, index))
            elif low in AREA_CLASSES:
                areas.append(self.area(el, index, low))
            elif low == "path_template":
                templates.append(self.template(el, index))
            elif low == "header" and header is None:
                header = self.header(el, index)
            elif low == "annotation":
                annotations.append(self.annotation(el, index))
            else:
                others.append(
                    OtherElement(
                        tag=tag, attrs=Attrs.of(el.items()), line=el.sourceline,
                        source_index=index,
                    )
                )
        if not roots:
            raise MapFileError("no root element", path=self.source)
        return SiteMap(
            header=header or Header(),
            templates=tuple(templates),
            points=tuple(points),
            curves=tuple(curves),
            areas=tuple(areas),
            annotations=tuple(annotations),
            others=tuple(others),
            source=data,
            path=self.source,
        )

    def header(self, el: etree._Element, index: int) -> Header:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.HEADER, kw)
        for child in el:
            tag = child.tag
            if isinstance(tag, str):
                low = tag.lower()
                if low == "min_pos":
                    kw["min_pos"] = self.xy(child)
                elif low == "max_pos":
                    kw["max_pos"] = self.xy(child)
        return Header(attrs=attrs, line=el.sourceline, source_index=index, **kw)

    def template(self, el: etree._Element, index: int) -> PathTemplate:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.TEMPLATE, kw)
        props = tuple(
            self.prop(c) for c in el if isinstance(c.tag, str) and c.tag.lower() == "property"
        )
        return PathTemplate(
            attrs=attrs, properties=props, line=el.sourceline, source_index=index, **kw
        )

    def point(self, el: etree._Element, index: int) -> Point:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.POINT, kw)
        pos = None
        props: list[Property] = []
        for child in el:
            tag = child.tag
            if tag == "pos":
                pos = self.xy(child)
            elif tag == "original_path":
                continue
            elif isinstance(tag, str):
                low = tag.lower()
                if low == "pos":
                    pos = self.xy(child)
                elif low == "property":
                    props.append(self.prop(child))
        if pos is None:
            raise self.error(el, "has no <pos> child, so the point has no position")
        return Point(
            x=pos[0], y=pos[1], properties=tuple(props), attrs=attrs,
            line=el.sourceline, source_index=index, **kw,
        )

    def curve_end(self, el: etree._Element) -> CurveEnd:
        text = el.get("id")
        if text is None:
            text = _get_ci(el, "id")
        try:
            point_id = int(text)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            try:
                point_id = schema.INT.parse(text) if text else None
            except ValueError:
                point_id = None
        if point_id is None:
            raise self.error(el, f"attribute id={text!r} does not name a point")
        for child in el:
            tag = child.tag
            if tag == "pos" or (isinstance(tag, str) and tag.lower() == "pos"):
                x, y = self.xy(child)
                return _new_tuple(CurveEnd, (point_id, x, y))
        return CurveEnd(point_id)

    _CURVE_CHILD = {
        "start_pos": "start", "end_pos": "end", "control1_pos": "control1",
        "control2_pos": "control2",
    }

    def curve(self, el: etree._Element, index: int) -> Curve:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.CURVE, kw)
        props: list[Property] = []
        slot_of = self._CURVE_CHILD
        for child in el:
            tag = child.tag
            slot = slot_of.get(tag)  # type: ignore[call-overload]
            if slot is None:
                if not isinstance(tag, str):
                    continue
                low = tag.lower()
                if low == "property":
                    props.append(self.prop(child))
                    continue
                slot = slot_of.get(low)
                if slot is None or slot in kw:
                    continue
            if slot == "start" or slot == "end":
                kw[slot] = self.curve_end(child)
            else:
                kw[slot] = self.xy(child)
        if "start" not in kw or "end" not in kw:
            which = "start" if "start" not in kw else "end"
            raise self.error(el, f"has no <{which}_pos> child, so the curve has no {which}")
        return Curve(
            properties=tuple(props), attrs=attrs, line=el.sourceline, source_index=index, **kw
        )

    def area(self, el: etree._Element, index: int, tag: str) -> Area:
        kw: dict[str, Any] = {}
        attrs = self.fields(el, schema.AREA_FIELDS[tag], kw)
        vertices: list[Vec2] = []
        devices: list[RequestDevice] = []
        for child in el:
            ctag = child.tag
            if not isinstance(ctag, str):
                continue
            low = ctag.lower()
            if low == "posgroup":
                vertices.append(self.xy(child))
            elif low == "request_devices":
                devices.append(self.device(child))
        if devices:
            kw["devices"] = tuple(devices)
        cls = AREA_CLASSES[tag]
        return cls(
            vertices=tuple(vertices), attrs=attrs, line=el.sourceline, source_index=index, **kw
        )

    def device(self, el: etree._Element) -> RequestDevice:
        params = []
        for child in el:
            if isinstance(child.tag, str) and child.tag.lower() == "param":
                params.append((_get_ci(child, "name") or "", _get_ci(child, "value") or ""))
        return RequestDevice(
            type=_get_ci(el, "type") or "", params=tuple(params), attrs=Attrs.of(el.items())
        )

    def annotation(self, el: etree._Element, index: int) -> Annotation:
        pos = None
        for child in el:
            if isinstance(child.tag, str) and child.tag.lower() == "pos":
                pos = self.xy(child)
        text = _get_ci(el, "text")
        if text is None:
            text = (el.text or "").strip()
        return Annotation(
            text=text, pos=pos, attrs=Attrs.of(el.items()), line=el.sourceline,
            source_index=index,
        )
