"""The fast way `parse_map` reads a map: lxml's parser-target interface, no tree.

Why: the tree reader (`parser._Reader` over `safexml.iter_top_level`) pays libxml2 for a tree
of every element, lxml for a Python proxy of each element it touches and a str per attribute
read, then frees the tree element by element — on a 50k-point map its XML stream alone costs
0.85x the lxml floor before any model object exists. A parser target is handed each element's
tag and a dict of its attributes straight from libxml2's callbacks: no tree, no proxies, no
tree surgery. The model objects are then built from those dicts with the same `forms` (typed
per attribute layout, frozen classes through the ``__class__`` fast path) as the tree reader.

What it reads: exactly what the tree reader reads, for files as controllers' map editors and
kctool write them (lower-case element names, points and curves in any order, headers,
templates, areas). Anything else raises `Fallback` and `parse_map` reads the file again with the
tree reader, so that every message, line number and lenient reading stays the tree reader's
own: an error of any kind (the fast reader never reports one itself), comments, CDATA,
processing instructions, a DOCTYPE, annotations, unknown or oddly cased elements, a curve
end without a usable id, a number `float()` refuses, a raw ``>`` in an attribute value, an
``&amp;`` (a target is handed ``&#38;`` for it).
A fast attempt costs nothing it keeps; a file that falls back costs one fast attempt more
than before (usually a fraction: most fall back at the first odd element).

Where: a target is not told where an element is, nor (without an ``end`` callback per
element, 0.3 µs each) how deep. `markup.structure` finds both in the bytes first, vectorised:
each start tag's depth and each top-level element's line (libxml2's ``sourceline``, right past
line 65535 where libxml2's own are off by one); the reader checks it saw as many start tags.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from lxml import etree

from kctool.maps.forms import Form, forms, get_ci, new, new_tuple
from kctool.maps.markup import structure
from kctool.maps.model import (
    AREA_CLASSES,
    Attrs,
    Curve,
    CurveEnd,
    Header,
    PathTemplate,
    Point,
    Property,
    RequestDevice,
    SiteMap,
    Vec2,
)
from kctool.maps.safexml import target_parser

__all__ = ["Fallback", "fast_parse"]


class Fallback(Exception):
    """The fast reader cannot read this file exactly as the tree reader would (the message
    says why, for tests and debugging); the caller reads it with the tree reader."""


class _FromProgress(Exception):
    """Carries an exception the caller's progress callback raised through lxml untouched."""

    def __init__(self, exc: BaseException) -> None:
        super().__init__(exc)
        self.exc = exc


#: a reference to '&': without entity substitution libxml2 hands a target "&#38;" where the
#: tree has "&" (every other reference arrives decoded)
_AMPERSAND = re.compile(rb"&(?:amp|#0*38|#x0*26);")
#: child names the tree reader matches in any case among a point's or a curve's children
_CHILD_NAMES = frozenset({"pos", "property", "start_pos", "end_pos", "control1_pos", "control2_pos"})


class _Refuse:
    """The `reader` a form's extractor reports to: a value the fast conversion refuses is
    tried with the codec (``"3.0"`` as an integer), anything worse is the tree reader's to
    report."""

    @staticmethod
    def parse_slow(el: None, f: Any, text: str) -> Any:  # noqa: ARG004 - the extractor's signature
        try:
            return f.codec.parse(text)
        except ValueError:
            raise Fallback(f"attribute {f.xml}={text!r}") from None

    @staticmethod
    def error(el: None, message: str) -> Fallback:  # noqa: ARG004
        return Fallback(message)


_REFUSE = _Refuse()


def _fields(form: Form, attrib: dict[str, str]) -> list[Any]:
    """`form`'s field values from an attribute dict: defaults, typed attributes, `attrs`."""
    names = tuple(attrib)
    plan = form.layouts.get(names) or form.layout(names)
    values = tuple(attrib.values())
    out = form.base.copy()
    plan[1](None, values, out, _REFUSE)
    attrs = new(Attrs)
    attrs.names = plan[0]
    attrs.values = values
    out[form.attrs_at] = attrs
    return out


class _Rare:
    """A header, path template or area being read: few per map, so a method call per child
    is fine. `child`/`grandchild` get the element's children and their children (the
    tree reader matches these names in any case); `build` returns the model object."""

    def __init__(self, form: Form, attrib: dict[str, str], xy: Callable[[dict[str, str]], Vec2]) -> None:
        self.form = form
        self.out = _fields(form, attrib)
        self.xy = xy
        self.props: list[Property] = []
        self.vertices: list[Vec2] = []
        self.devices: list[RequestDevice] = []
        self.device: list | None = None  # [type, params, attrs] of the request_devices open now

    def child(self, tag: str, attrib: dict[str, str], prop: Callable[[dict[str, str]], Property]) -> None:
        self.close_device()
        low = tag.lower()
        at = self.form.at
        if "min_pos" in at:  # header
            if low in ("min_pos", "max_pos"):
                self.out[at[low]] = self.xy(attrib)
        elif "properties" in at:  # path template
            if low == "property":
                self.props.append(prop(attrib))
        elif low == "posgroup":
            self.vertices.append(self.xy(attrib))
        elif low == "request_devices" and "devices" in at:
            self.device = [get_ci(attrib, "type") or "", [], Attrs(tuple(attrib), tuple(attrib.values()))]

    def grandchild(self, tag: str, attrib: dict[str, str]) -> None:
        if self.device is not None and tag.lower() == "param":
            self.device[1].append((get_ci(attrib, "name") or "", get_ci(attrib, "value") or ""))

    def close_device(self) -> None:
        if self.device is not None:
            kind, params, attrs = self.device
            self.devices.append(RequestDevice(type=kind, params=tuple(params), attrs=attrs))
            self.device = None

    def build(self, line: int, index: int) -> Any:
        self.close_device()
        at, out = self.form.at, self.out
        if "properties" in at:
            out[at["properties"]] = tuple(self.props)
        elif "vertices" in at:
            out[at["vertices"]] = tuple(self.vertices)
            if self.devices:
                out[at["devices"]] = tuple(self.devices)
        out[at["line"]] = line
        out[at["source_index"]] = index
        return self.form.build(out)


def fast_parse(data: bytes, *, source: str = "<memory>", progress: Callable[[int], None] | None = None,
               every: int = 2048) -> SiteMap:
    """`data` (already through `safexml.precheck`) read into a SiteMap without a tree, or
    `Fallback`. `progress(n)` is called as `parse_map` documents, every `every` top-level
    elements; what it raises propagates unchanged."""
    found = structure(data)
    if found is None:
        raise Fallback("comments, CDATA, a DOCTYPE, processing instructions, a raw '>' or UTF-16")
    if data.find(b"&") >= 0 and _AMPERSAND.search(data):
        raise Fallback("an '&' in a value: libxml2 hands a parser target '&#38;' for it")
    depths, lines = found
    target = _Target(depths, lines, progress, every)
    parser = target_parser(target)
    try:
        etree.fromstring(data, parser)
    except _FromProgress as carried:
        raise carried.exc from None
    except (etree.LxmlError, ValueError, LookupError, IndexError) as exc:  # the tree reader says it better
        raise Fallback(f"lxml: {exc!r}") from None
    if len(parser.error_log):  # namespace errors: a target parser logs what the tree raises
        raise Fallback(f"lxml: {parser.error_log[0].message}")
    return target.site(data, source, len(depths))


class _Target:
    """lxml's parser target: ``start`` per element (see `_reader`); no ``end``, no ``data``,
    so lxml calls no Python for end tags and text."""

    def __init__(self, depths: list[int], lines: list[int], progress: Callable[[int], None] | None,
                 every: int) -> None:
        self.points: list[Point] = []
        self.curves: list[Curve] = []
        self.templates: list[PathTemplate] = []
        self.areas: list[Any] = []
        self.header: list[Header] = []
        self.start, self.finish = _reader(depths, lines, progress, every, self)

    @staticmethod
    def doctype(*_args: object) -> None:
        raise Fallback("DOCTYPE")  # the tree reader refuses it with its message and line

    def close(self) -> None:
        return None

    def site(self, data: bytes, source: str, starts: int) -> SiteMap:
        if self.finish() != starts:
            raise Fallback("the parser and the byte scan disagree on the start tags")
        return SiteMap(header=self.header[0] if self.header else Header(), templates=tuple(self.templates),
                       points=tuple(self.points), curves=tuple(self.curves), areas=tuple(self.areas),
                       source=data, path=source)


def _reader(depths: list[int], lines: list[int], progress: Callable[[int], None] | None, every: int,
            into_lists: _Target) -> tuple[Callable[[str, dict[str, str]], None], Callable[[], int]]:
    """The ``start(tag, attrib)`` callback, and ``finish()`` that builds the element read last
    and returns how many start tags were seen: one closure over the parse's state.

    Longer than the usual limit on purpose: it runs once per element (half a million on a
    50k-point map), and each Python call, attribute look-up or loop it avoids is paid that
    many times. Points' and curves' children are handled inline; headers, templates and areas
    (a handful per map) go through `_Rare`. `depths` gives each start tag's depth (the parent
    of an element is the last one started one level up); a top-level element is built when
    the next one starts, or by ``finish``."""
    table = forms()
    pform, cform, propform = table[Point], table[Curve], table[Property]
    p_layouts, p_layout, p_base, p_attrs, p_build = (pform.layouts, pform.layout, pform.base,
                                                    pform.attrs_at, pform.build)
    c_layouts, c_layout, c_base, c_attrs, c_build = (cform.layouts, cform.layout, cform.base,
                                                    cform.attrs_at, cform.build)
    P_X, P_Y, P_PROPS, P_LINE, P_INDEX = (pform.at[k] for k in ("x", "y", "properties", "line", "source_index"))
    C_START, C_END, C_C1, C_C2, C_PROPS, C_LINE, C_INDEX = (
        cform.at[k] for k in ("start", "end", "control1", "control2", "properties", "line", "source_index"))
    rare_forms = {"header": table[Header], "path_template": table[PathTemplate],
                  **{tag: table[cls] for tag, cls in AREA_CLASSES.items()}}
    points, curves = into_lists.points, into_lists.curves
    floats: dict[str | None, float] = {}  # coordinate text → value (texts repeat: ends embed copies)
    point_ids: dict[str | None, int] = {}  # curve-end id text → point id
    EndTuple = CurveEnd

    def xy(attrib: dict[str, str]) -> Vec2:
        tx = attrib.get("x")
        ty = attrib.get("y")
        x = floats.get(tx)
        y = floats.get(ty)
        if x is None or y is None:
            try:
                x = float(tx)  # type: ignore[arg-type]
                y = float(ty)  # type: ignore[arg-type]
            except (TypeError, ValueError):
                raise Fallback("x/y missing or not numbers") from None
            if x - x != 0.0 or y - y != 0.0:  # NaN or infinity
                raise Fallback("x/y not finite")
            floats[tx] = x
            floats[ty] = y
        return new_tuple(Vec2, (x, y))

    def end_id(text: str | None) -> int:
        """A curve end's point id from its text, the first time that text is seen."""
        try:
            point_id = int(text)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            raise Fallback(f"curve end id={text!r}") from None
        point_ids[text] = point_id
        return point_id

    def prop(attrib: dict[str, str]) -> Property:
        return propform.build(_fields(propform, attrib))

    def odd_child(tag: str) -> None:
        if tag.lower() in _CHILD_NAMES:
            raise Fallback(f"child <{tag}>")  # the tree reader matches it in any case

    g = 0  # start tags seen
    kind = 0  # what is being read: 1 point, 2 curve, 3 a `_Rare` element, 0 nothing yet
    cur: list[Any] = []  # the point's or curve's field values
    rare: _Rare | None = None
    index = 0  # of the next top-level element
    pos: Vec2 | None = None
    props: list[Property] | None = None
    s_id = e_id = None
    s_x = s_y = e_x = e_y = None
    c1 = c2 = None
    into = 0  # the curve end a <pos> at depth 3 belongs to: 1 start, 2 end, 0 none

    def finish() -> int:
        nonlocal kind
        if kind == 1:
            if pos is None:
                raise Fallback("point without <pos>")
            cur[P_X], cur[P_Y] = pos
            if props:
                cur[P_PROPS] = tuple(props)
            cur[P_LINE] = lines[index - 1]
            cur[P_INDEX] = index - 1
            points.append(p_build(cur))
        elif kind == 2:
            if s_id is None or e_id is None:
                raise Fallback("curve without start or end")
            cur[C_START] = new_tuple(EndTuple, (s_id, s_x, s_y))
            cur[C_END] = new_tuple(EndTuple, (e_id, e_x, e_y))
            cur[C_C1] = c1
            cur[C_C2] = c2
            if props:
                cur[C_PROPS] = tuple(props)
            cur[C_LINE] = lines[index - 1]
            cur[C_INDEX] = index - 1
            curves.append(c_build(cur))
        elif kind == 3:
            obj = rare.build(lines[index - 1], index - 1)  # type: ignore[union-attr]
            if isinstance(obj, Header):
                if into_lists.header:
                    raise Fallback("a second <header>")  # the tree reader keeps it as an unknown element
                into_lists.header.append(obj)
            elif isinstance(obj, PathTemplate):
                into_lists.templates.append(obj)
            else:
                into_lists.areas.append(obj)
        kind = 0
        return g

    def start(tag: str, attrib: dict[str, str]) -> None:
        # one call per element of the map: `_fields` is written out inline for the two hot kinds
        # (points and curves) on purpose: a call more per element adds up over a 50k map
        nonlocal g, kind, cur, rare, index, pos, props, s_id, e_id, s_x, s_y, e_x, e_y, c1, c2, into
        d = depths[g]
        g += 1
        if d == 2:
            if kind == 2:
                if tag == "start_pos":
                    text = attrib.get("id")
                    s_id = point_ids.get(text)
                    if s_id is None:
                        s_id = end_id(text)
                    s_x = s_y = None
                    into = 1
                elif tag == "end_pos":
                    text = attrib.get("id")
                    e_id = point_ids.get(text)
                    if e_id is None:
                        e_id = end_id(text)
                    e_x = e_y = None
                    into = 2
                elif tag == "control1_pos":
                    x = floats.get(attrib.get("x"))
                    y = floats.get(attrib.get("y"))
                    c1 = xy(attrib) if x is None or y is None else new_tuple(Vec2, (x, y))
                    into = 0
                elif tag == "control2_pos":
                    x = floats.get(attrib.get("x"))
                    y = floats.get(attrib.get("y"))
                    c2 = xy(attrib) if x is None or y is None else new_tuple(Vec2, (x, y))
                    into = 0
                else:
                    into = 0
                    if tag == "property":
                        if props is None:
                            props = []
                        props.append(prop(attrib))
                    else:
                        odd_child(tag)
            elif kind == 1:
                if tag == "pos":
                    pos = xy(attrib)
                elif tag == "property":
                    if props is None:
                        props = []
                    props.append(prop(attrib))
                elif tag != "original_path":
                    odd_child(tag)
            else:
                rare.child(tag, attrib, prop)  # type: ignore[union-attr]
        elif d == 3:
            if into:
                if tag == "pos":  # the point's copy: the first <pos> of the end counts
                    if into == 1:
                        if s_x is None:
                            s_x = floats.get(attrib.get("x"))
                            s_y = floats.get(attrib.get("y"))
                            if s_x is None or s_y is None:
                                s_x, s_y = xy(attrib)
                    elif e_x is None:
                        e_x = floats.get(attrib.get("x"))
                        e_y = floats.get(attrib.get("y"))
                        if e_x is None or e_y is None:
                            e_x, e_y = xy(attrib)
                elif tag != "original_path" and tag.lower() == "pos":
                    raise Fallback(f"<{tag}> in a curve end")
            elif kind == 3:
                rare.grandchild(tag, attrib)  # type: ignore[union-attr]
        elif d == 1:
            if kind:
                finish()
            if progress is not None and index and not index % every:
                try:
                    progress(index)
                except BaseException as exc:  # noqa: BLE001 - handed back to the caller as is
                    raise _FromProgress(exc) from None
            into = 0
            if tag == "advanced_point":
                names = tuple(attrib)
                plan = p_layouts.get(names) or p_layout(names)
                values = tuple(attrib.values())
                cur = p_base.copy()
                plan[1](None, values, cur, _REFUSE)
                attrs = new(Attrs)
                attrs.names = plan[0]
                attrs.values = values
                cur[p_attrs] = attrs
                pos = props = None
                kind = 1
            elif tag == "advanced_curve":
                names = tuple(attrib)
                plan = c_layouts.get(names) or c_layout(names)
                values = tuple(attrib.values())
                cur = c_base.copy()
                plan[1](None, values, cur, _REFUSE)
                attrs = new(Attrs)
                attrs.names = plan[0]
                attrs.values = values
                cur[c_attrs] = attrs
                s_id = e_id = c1 = c2 = props = None
                kind = 2
            else:
                form = rare_forms.get(tag)
                if form is None:
                    raise Fallback(f"top-level <{tag}>")  # annotations, unknown or oddly cased elements
                rare = _Rare(form, attrib, xy)
                kind = 3
            index += 1
        elif d == 0:
            if tag != "MAP":
                raise Fallback(f"root <{tag}>")  # the tree reader refuses or accepts it

    return start, finish
