"""Read `.xmap` files into the model (see model.py), as real field files write them.

Real files differ from spec §9.1 (supplement, last section): mixed-case attribute names,
empty values for numbers, ``secondary_id`` pairs sharing one curve id, a namespaced attribute
on curves, and full point copies inside ``start_pos``/``end_pos``. The parser reads only what
the model types and keeps every attribute as text beside it; the original bytes ride along
in `SiteMap.source` for the writer.

Two readers give one result. `parse_map` first tries the fast reader (fastparse.py: lxml's
parser-target interface, no tree), which reads files as map editors write them and gives up
on anything else; this module's tree reader (`_Reader` over `safexml.iter_top_level`, also
`parse_map_tree`) then reads the file and is the one that reports every error, with its line.
Both type attributes through the same per-layout forms (forms.py: one conversion per typed
field, objects built without the frozen dataclasses' slow generated ``__init__``);
tests/maps/test_map_fastparse.py holds them to the same result.
"""

from __future__ import annotations

import gc
import os
from collections.abc import Callable
from typing import Any

from lxml import etree

from kctool.maps import schema
from kctool.maps.errors import MapFileError
from kctool.maps.forms import Form, forms, get_ci, new, new_tuple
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
from kctool.maps.fastparse import Fallback, fast_parse
from kctool.maps.safexml import DEFAULT_MAX_BYTES, iter_top_level, precheck, read_limited
from kctool.maps.schema import AttrField

__all__ = ["load_map", "parse_map", "parse_map_tree", "estimate_elements", "Cancelled",
           "DEFAULT_MAX_BYTES", "PROGRESS_EVERY"]

#: a `progress` callback is called once per this many top-level elements
PROGRESS_EVERY = 2048


class Cancelled(Exception):
    """Raised by a `progress` callback to stop a parse (the user pressed Cancel)."""


def load_map(path: str | os.PathLike[str], *, max_bytes: int = DEFAULT_MAX_BYTES,
             progress: Callable[[int], None] | None = None) -> SiteMap:
    """Read a map file. Raises MapFileError naming file, line and element on any problem;
    files over `max_bytes` are refused before parsing. `progress`: see `parse_map`."""
    data = read_limited(path, max_bytes)
    return parse_map(data, source=str(path), max_bytes=max_bytes, progress=progress)


def estimate_elements(data: bytes) -> int:
    """About how many top-level elements `data` holds (points and curves, as written in
    lower case), for a progress bar; at least 1."""
    return max(1, data.count(b"<advanced_point") + data.count(b"<advanced_curve"))


def parse_map(
    data: bytes, *, source: str = "<memory>", max_bytes: int = DEFAULT_MAX_BYTES,
    progress: Callable[[int], None] | None = None,
) -> SiteMap:
    """Parse map bytes; `source` names them in error messages.

    `progress(n)` is called with the number of top-level elements read so far, every
    `PROGRESS_EVERY` of them (from the parsing thread); it may raise `Cancelled` (or anything)
    to stop the parse, which then raises that.

    Two readers, one result: the fast one (kctool/maps/fastparse.py: lxml's parser-target
    interface, no tree) reads files as map editors write them; anything it does not read
    exactly as the tree reader (`parse_map_tree`) would — every error among them — makes it
    give up, and the tree reader reads the file from the start (progress then continues from
    the highest number reported, it never goes back)."""
    precheck(data, source, max_bytes)
    # The model is acyclic; pausing the cyclic GC while building ~10^5 objects saves ~30 %.
    was_enabled = gc.isenabled()
    gc.disable()
    reported = [0]
    try:
        try:
            if progress is None:
                return fast_parse(data, source=source)
            return fast_parse(data, source=source, progress=_counting(progress, reported), every=PROGRESS_EVERY)
        except Fallback:
            pass
        if progress is not None and reported[0]:
            progress = _onward(progress, reported[0])
        return _read_tree(data, source, max_bytes, progress)
    finally:
        if was_enabled:
            gc.enable()


def parse_map_tree(
    data: bytes, *, source: str = "<memory>", max_bytes: int = DEFAULT_MAX_BYTES,
    progress: Callable[[int], None] | None = None,
) -> SiteMap:
    """`parse_map` with the tree reader only: the reference the fast reader is tested against,
    and what reads every file the fast reader gives up on."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _read_tree(data, source, max_bytes, progress)
    finally:
        if was_enabled:
            gc.enable()


def _read_tree(data: bytes, source: str, max_bytes: int, progress: Callable[[int], None] | None) -> SiteMap:
    stream = iter_top_level(data, source=source, max_bytes=max_bytes)
    if progress is not None:
        stream = _reporting(stream, progress)
    return _Reader(source).read(stream, data)


def _counting(progress: Callable[[int], None], reported: list[int]) -> Callable[[int], None]:
    def report(n: int) -> None:
        reported[0] = n
        progress(n)

    return report


def _onward(progress: Callable[[int], None], done: int) -> Callable[[int], None]:
    """`progress`, silent until the count passes `done` (reported by a fast attempt)."""
    def report(n: int) -> None:
        if n > done:
            progress(n)

    return report


def _reporting(stream, progress: Callable[[int], None]):  # noqa: ANN001, ANN202 - iter_top_level()
    """`stream`, calling `progress` every `PROGRESS_EVERY` elements: a generator step per
    element only when someone asked for progress (the GUI's loader), none on the fast path."""
    every = PROGRESS_EVERY
    for item in stream:
        index = item[1]
        if index > 0 and not index % every:
            progress(index)
        yield item


_new_tuple = new_tuple
_new = new
_UNSET: Any = object()  # "no child has set this slot yet" (None is a real value for control points)


def _describe(el: etree._Element) -> str:
    tag = el.tag if isinstance(el.tag, str) else "?"
    ident = el.get("id")
    return f"{tag} id={ident}" if ident is not None else tag


class _Reader:
    """One parse: holds the file name for messages and the per-class attribute layouts."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.forms = forms()
        self.floats: dict[str, float] = {}  # coordinate text → value, see xy()
        self.point_ids: dict[str, int] = {}  # curve-end id text → point id, see curve_end()
        # field positions the two hot kinds fill after fields(), looked up once per parse
        at = self.forms[Curve].at
        self.curve_at = tuple(at[n] for n in ("start", "end", "control1", "control2", "properties", "line",
                                              "source_index"))
        at = self.forms[Point].at
        self.point_at = tuple(at[n] for n in ("x", "y", "properties", "line", "source_index"))

    # -- errors ---------------------------------------------------------------------------
    def error(self, el: etree._Element, message: str) -> MapFileError:
        return MapFileError(message, path=self.source, line=el.sourceline, element=_describe(el))

    # -- attributes -----------------------------------------------------------------------
    def fields(self, el: etree._Element, form: Form) -> list[Any]:
        """The values of `form`'s class in field order: defaults, then the typed attributes
        of `el`, and `attrs` (all attributes as read). The caller fills in the rest."""
        names = tuple(el.keys())
        plan = form.layouts.get(names)
        if plan is None:
            plan = form.layout(names)
        shared_names, extract = plan
        values = tuple(el.values())
        out = form.base.copy()
        extract(el, values, out, self)
        # Sharing the layout's names tuple keeps one copy per layout, not one per element;
        # Attrs is filled directly, its __init__ would be a Python call per element.
        attrs = _new(Attrs)
        attrs.names = shared_names
        attrs.values = values
        out[form.attrs_at] = attrs
        return out

    def parse_slow(self, el: etree._Element, f: AttrField, text: str) -> Any:
        """The codec's own parse (``"3.0"`` as an integer), or its reason in a MapFileError."""
        try:
            return f.codec.parse(text)
        except ValueError as exc:
            raise self.error(el, f"attribute {f.xml}={text!r} is {exc}") from None

    def xy(self, el: etree._Element) -> Vec2:
        """The element's ``x``/``y``. Coordinate texts repeat (each curve end embeds a copy of
        its point; grids share rows and columns), so parsed ones are remembered for this
        parse: a dict hit costs a fifth of float() on 17 digits, and equal texts share one
        float object. Only finite numbers are remembered; anything else takes the slow path."""
        get = el.get
        floats = self.floats
        tx = get("x")
        ty = get("y")
        x = floats.get(tx)  # type: ignore[arg-type]
        y = floats.get(ty)  # type: ignore[arg-type]
        if x is None or y is None:
            try:
                x = float(tx)  # type: ignore[arg-type]
                y = float(ty)  # type: ignore[arg-type]
            except (TypeError, ValueError):
                return self._xy_slow(el)
            if x - x != 0.0 or y - y != 0.0:  # NaN or infinity
                return self._xy_slow(el)
            floats[tx] = x  # type: ignore[index]
            floats[ty] = y  # type: ignore[index]
        return _new_tuple(Vec2, (x, y))

    def _xy_slow(self, el: etree._Element) -> Vec2:
        """Case-insensitive names, and a clear message for bad numbers."""
        out: list[float] = []
        for f in schema.XY:
            text = get_ci(el, f.xml)
            try:
                out.append(f.read(text))
            except ValueError as exc:
                raise self.error(el, f"attribute {f.xml} {exc}") from None
        return Vec2(out[0], out[1])

    def prop(self, el: etree._Element) -> Property:
        form = self.forms[Property]
        return form.build(self.fields(el, form))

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
            # Exact names first: real files write them in lower case.
            if tag == "advanced_point":
                points.append(point(el, index))
                continue
            if tag == "advanced_curve":
                curves.append(curve(el, index))
                continue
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
        form = self.forms[Header]
        at = form.at
        out = self.fields(el, form)
        for child in el:
            tag = child.tag
            if isinstance(tag, str):
                low = tag.lower()
                if low == "min_pos":
                    out[at["min_pos"]] = self.xy(child)
                elif low == "max_pos":
                    out[at["max_pos"]] = self.xy(child)
        out[at["line"]] = el.sourceline
        out[at["source_index"]] = index
        return form.build(out)

    def template(self, el: etree._Element, index: int) -> PathTemplate:
        form = self.forms[PathTemplate]
        at = form.at
        out = self.fields(el, form)
        out[at["properties"]] = tuple(
            self.prop(c) for c in el if isinstance(c.tag, str) and c.tag.lower() == "property"
        )
        out[at["line"]] = el.sourceline
        out[at["source_index"]] = index
        return form.build(out)

    def point(self, el: etree._Element, index: int) -> Point:
        form = self.forms[Point]
        out = self.fields(el, form)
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
        at_x, at_y, at_props, at_line, at_index = self.point_at
        out[at_x], out[at_y] = pos
        if props:
            out[at_props] = tuple(props)
        out[at_line] = el.sourceline
        out[at_index] = index
        return form.build(out)

    def curve_end(self, el: etree._Element) -> CurveEnd:
        text = el.get("id")
        # Every point id is written in several curve ends; remember the parsed ones.
        point_id = self.point_ids.get(text)  # type: ignore[arg-type]
        if point_id is None:
            point_id = self.curve_end_id(el, text)
        for child in el:
            tag = child.tag
            if tag == "pos" or (isinstance(tag, str) and tag.lower() == "pos"):
                # the point's embedded copy, inline: a curve has two ends, a big map 10^5 curves
                floats = self.floats
                x = floats.get(child.get("x"))  # type: ignore[arg-type]
                y = floats.get(child.get("y"))  # type: ignore[arg-type]
                if x is None or y is None:
                    x, y = self.xy(child)
                return _new_tuple(CurveEnd, (point_id, x, y))
        return CurveEnd(point_id)

    def curve_end_id(self, el: etree._Element, text: str | None) -> int:
        if text is None:
            text = get_ci(el, "id")
        try:
            point_id = int(text)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            try:
                point_id = schema.INT.parse(text) if text else None
            except ValueError:
                point_id = None
        if point_id is None:
            raise self.error(el, f"attribute id={text!r} does not name a point")
        if el.get("id") is not None:
            self.point_ids[text] = point_id  # type: ignore[index]
        return point_id

    #: Curve child (lower case) → its field.
    _CURVE_CHILD = {
        "start_pos": "start", "end_pos": "end", "control1_pos": "control1",
        "control2_pos": "control2",
    }

    def curve(self, el: etree._Element, index: int) -> Curve:
        form = self.forms[Curve]
        out = self.fields(el, form)
        start = end = control1 = control2 = _UNSET
        props: list[Property] = []
        # Children as real files write them take the first branches; a child's name is
        # matched as written (the last of a kind wins), else in lower case (an oddly cased
        # duplicate never overrides one read before).
        for child in el:
            tag = child.tag
            if tag == "start_pos":
                start = self.curve_end(child)
            elif tag == "end_pos":
                end = self.curve_end(child)
            elif tag == "control1_pos":
                control1 = self.xy(child)
            elif tag == "control2_pos":
                control2 = self.xy(child)
            elif isinstance(tag, str):
                low = tag.lower()
                if low == "property":
                    props.append(self.prop(child))
                elif low == "start_pos" and start is _UNSET:
                    start = self.curve_end(child)
                elif low == "end_pos" and end is _UNSET:
                    end = self.curve_end(child)
                elif low == "control1_pos" and control1 is _UNSET:
                    control1 = self.xy(child)
                elif low == "control2_pos" and control2 is _UNSET:
                    control2 = self.xy(child)
        if start is _UNSET or end is _UNSET:
            which = "start" if start is _UNSET else "end"
            raise self.error(el, f"has no <{which}_pos> child, so the curve has no {which}")
        at_start, at_end, at_c1, at_c2, at_props, at_line, at_index = self.curve_at
        out[at_start] = start
        out[at_end] = end
        out[at_c1] = None if control1 is _UNSET else control1
        out[at_c2] = None if control2 is _UNSET else control2
        if props:
            out[at_props] = tuple(props)
        out[at_line] = el.sourceline
        out[at_index] = index
        return form.build(out)

    def area(self, el: etree._Element, index: int, tag: str) -> Area:
        form = self.forms[AREA_CLASSES[tag]]
        at = form.at
        out = self.fields(el, form)
        vertices: list[Vec2] = []
        devices: list[RequestDevice] = []
        for child in el:
            ctag = child.tag
            if not isinstance(ctag, str):
                continue
            low = ctag.lower()
            if low == "posgroup":
                vertices.append(self.xy(child))
            elif low == "request_devices" and "devices" in at:  # elsewhere: kept as unknown content
                devices.append(self.device(child))
        if devices:
            out[at["devices"]] = tuple(devices)
        out[at["vertices"]] = tuple(vertices)
        out[at["line"]] = el.sourceline
        out[at["source_index"]] = index
        return form.build(out)

    def device(self, el: etree._Element) -> RequestDevice:
        params = []
        for child in el:
            if isinstance(child.tag, str) and child.tag.lower() == "param":
                params.append((get_ci(child, "name") or "", get_ci(child, "value") or ""))
        return RequestDevice(
            type=get_ci(el, "type") or "", params=tuple(params), attrs=Attrs.of(el.items())
        )

    def annotation(self, el: etree._Element, index: int) -> Annotation:
        pos = None
        for child in el:
            if isinstance(child.tag, str) and child.tag.lower() == "pos":
                pos = self.xy(child)
        text = get_ci(el, "text")
        if text is None:
            text = (el.text or "").strip()
        return Annotation(
            text=text, pos=pos, attrs=Attrs.of(el.items()), line=el.sourceline,
            source_index=index,
        )
