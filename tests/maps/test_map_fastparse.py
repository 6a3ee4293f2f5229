"""The fast map reader (kctool/maps/fastparse.py, no tree) gives what the tree reader gives.

`parse_map` reads with the fast reader and falls back to the tree reader (`parse_map_tree`)
on anything it does not read exactly the same way. These tests compare the two on generated
maps — the whole model, every object's line and position, and for bad files the very same
error — and check that the fast reader really reads the files it is meant for (a test passing
because everything fell back would prove nothing)."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool.maps import MapFileError, parse_map
from kctool.maps.demo_site import demo_qr, demo_warehouse, synthetic_site
from kctool.maps.fastparse import Fallback, fast_parse
from kctool.maps.markup import structure
from kctool.maps.parser import PROGRESS_EVERY, Cancelled, parse_map_tree
from kctool.maps.writer import to_bytes


def _objects(site):
    yield site.header
    yield from site.templates
    yield from site.points
    yield from site.curves
    yield from site.areas
    yield from site.annotations
    yield from site.others


def _outcome(read, data: bytes):
    """What a reader makes of `data`: the site, or the error's full text."""
    try:
        return read(data, source="t.xmap")
    except MapFileError as exc:
        return f"MapFileError: {exc}"


def assert_same_reading(data: bytes) -> object:
    """parse_map (fast, or fallen back) and the tree reader agree on everything, lines too."""
    fast, tree = _outcome(parse_map, data), _outcome(parse_map_tree, data)
    if isinstance(tree, str) or isinstance(fast, str):
        assert fast == tree
        return fast
    assert fast == tree  # every compared field of every object
    assert fast.path == tree.path and fast.source == tree.source
    pairs = list(zip(_objects(fast), _objects(tree), strict=True))
    for a, b in pairs:
        assert type(a) is type(b)
        assert (a.line, a.source_index) == (b.line, b.source_index), a
        assert a.attrs == b.attrs
    for a, b in zip(fast.points + fast.curves, tree.points + tree.curves, strict=True):
        for f in dataclasses.fields(a):  # the same values, and of the same types
            assert type(getattr(a, f.name)) is type(getattr(b, f.name)), f.name
    return fast


# -- generated map texts ------------------------------------------------------------------

_NUM_OK = ["0", "1", "-2.5", "0.6666666666666666", "1e3", " 2 ", "+4", "-0", ""]
_INT_OK = ["1", "2", "3", "17", "0", " 5", "-1", "+2", ""]
_BOOL_OK = ["0", "1", "true", "false", "", "yes", "2"]


def _ONE_IN(k: int) -> st.SearchStrategy[bool]:  # noqa: N802 - reads as a phrase
    """True about once in `k` draws (hypothesis's integers favour their bounds)."""
    return st.sampled_from([False] * (k - 1) + [True])


def _values(ok: list[str], bad: list[str], one_in: int = 12):  # noqa: ANN202 - a strategy per mode
    """Good values; in odd maps, now and then (one in `one_in`) a bad one."""
    good = st.sampled_from(ok)
    if not bad:
        return lambda odd: good
    rare_bad = _ONE_IN(one_in).flatmap(lambda hit: st.sampled_from(bad) if hit else good)
    return lambda odd: rare_bad if odd else good


_NUM = _values(_NUM_OK, ["abc", "nan", "inf", "1_0", "3.0.1"])
_INT = _values(_INT_OK, ["3.0", "x", "2.5", "1e2"])
_BOOL = _values(_BOOL_OK, ["maybe", "0.5"])
_TEXT = _values(["", "A", "站点", "x&gt;y &lt;z", "it's", "q&quot;", "LandMark", "两 words", "&#x4e2d;"],
                ["a&amp;b", "&#38;", "&amp;#38;", "a\tb"], one_in=40)
_SPACE = st.sampled_from([" ", " ", " ", "\n", "\n    ", "\t", "  "])


@st.composite
def _attrs(draw, fields: list[tuple[str, st.SearchStrategy[str]]], *, odd: bool) -> str:
    """Some of `fields` (names maybe oddly cased), in a drawn order, with drawn spacing."""
    chosen = draw(st.lists(st.sampled_from(fields), unique_by=lambda f: f[0].lower(), max_size=len(fields)))
    out = []
    for name, kind in chosen:
        values = kind(odd)
        if odd and draw(_ONE_IN(10)):
            name = name.upper()
        quote = '"' if not odd or draw(st.booleans()) else "'"
        value = draw(values).replace(quote, "&quot;" if quote == '"' else "&apos;")
        out.append(f"{draw(_SPACE)}{name}={quote}{value}{quote}")
    return "".join(out)


def _element(tag: str, attrs: str, children: list[str], space: str) -> str:
    if not children:
        return f"<{tag}{attrs}{space}/>" if space != " " else f"<{tag}{attrs}></{tag}>"
    return f"<{tag}{attrs}{space}>" + "\n      ".join(children) + f"</{tag}>"


_POINT_FIELDS = [("id", _INT), ("class_name", _TEXT), ("instance_name", _TEXT), ("angle", _NUM),
                 ("Gyro", _BOOL), ("navigation_laser", _BOOL), ("qr_id", _INT), ("spin_direction", _TEXT),
                 ("path_template_id", _INT), ("unknown_attr", _TEXT)]
_CURVE_FIELDS = [("id", _INT), ("secondary_id", _TEXT), ("curve_type", lambda odd: st.sampled_from(
    ["straight_line", "bezier_curve", "convex", "Bezier_Curve", ""])), ("radian", _NUM), ("Direction", _TEXT),
    ("RoadWidth", _NUM), ("navigate_way", _INT), ("is_forbidden", _BOOL), ("path_template_id", _INT),
    ("xmlns:is_", lambda odd: st.just("is_")), ("user_id", _TEXT)]
_PROP_FIELDS = [("name", _TEXT), ("enable", _BOOL), ("value", _TEXT)]
_XY_FIELDS = [("x", _NUM), ("y", _NUM)]


@st.composite
def _xy_element(draw, tag: str, *, odd: bool) -> str:
    if odd and draw(_ONE_IN(8)):
        attrs = draw(_attrs(_XY_FIELDS, odd=True))  # x or y maybe missing, or bad
    else:
        attrs = f' x="{draw(st.sampled_from(["0", "1.5", "-4.888219451292729", "2"]))}"' \
                f' y="{draw(st.sampled_from(["0", "7", "-6.428413474428517", "1e-3"]))}"'
    return _element(tag, attrs, [], draw(_SPACE))


@st.composite
def _prop(draw, *, odd: bool) -> str:
    return _element("property", draw(_attrs(_PROP_FIELDS, odd=odd)), [], draw(_SPACE))


@st.composite
def _point(draw, *, odd: bool) -> str:
    attrs = f' id="{draw(st.integers(1, 30))}"' + draw(_attrs(_POINT_FIELDS[1:], odd=odd))
    if odd and draw(st.booleans()):
        attrs = draw(_attrs(_POINT_FIELDS, odd=True))
    kids = [draw(st.sampled_from(["<original_path></original_path>", "<original_path/>"]))] if draw(
        st.booleans()) else []
    if not odd or not draw(_ONE_IN(6)):
        kids.append(draw(_xy_element("pos", odd=odd)))
    kids += draw(st.lists(_prop(odd=odd), max_size=2))
    if odd:
        kids += draw(st.lists(st.sampled_from(['<POS x="1" y="2"/>', "<extra a='1'/>", '<Property name="p"/>',
                                               '<pos x="9" y="9"/>', "<original_path><pos x='5' y='5'/></original_path>"]),
                              max_size=2))
    kids = draw(st.permutations(kids)) if odd else kids
    return _element("advanced_point", attrs, kids, draw(_SPACE))


@st.composite
def _end(draw, tag: str, *, odd: bool) -> str:
    ident = draw(st.sampled_from(["1", "2", "3", "12"] + (["", "x", "3.0", " 4"] if odd else [])))
    attrs = f' id="{ident}"' if not odd or not draw(_ONE_IN(7)) else (' ID="2"' if draw(st.booleans()) else "")
    if draw(st.booleans()):  # a full copy of the point's attributes, as field files write them
        attrs += draw(_attrs(_POINT_FIELDS[1:], odd=odd))
    kids = ["<original_path/>"] if draw(st.booleans()) else []
    if not odd or not draw(_ONE_IN(5)):
        kids.append(draw(_xy_element("pos", odd=odd)))
    if odd:
        kids += draw(st.lists(st.sampled_from(['<POS x="3" y="4"/>', '<pos x="8" y="8"/>', "<note/>"]), max_size=2))
    return _element(tag, attrs, kids, draw(_SPACE))


@st.composite
def _curve(draw, *, odd: bool) -> str:
    attrs = f' id="{draw(st.integers(1, 30))}"' + draw(_attrs(_CURVE_FIELDS[1:], odd=odd))
    if "xmlns:is_=" in attrs and draw(st.booleans()):
        attrs += ' is_:suboptimal_path=""'
    kids = [draw(_end("start_pos", odd=odd)), draw(_end("end_pos", odd=odd))]
    if draw(st.booleans()):
        kids += [draw(_xy_element("control1_pos", odd=odd)), draw(_xy_element("control2_pos", odd=odd))]
    kids += draw(st.lists(_prop(odd=odd), max_size=2))
    if odd:
        kids += draw(st.lists(st.sampled_from(['<START_POS id="9"/>', '<end_pos id="7"/>', "<misc/>",
                                               '<Control1_Pos x="1" y="1"/>', '<property name="late"/>']),
                              max_size=2))
        kids = draw(st.permutations(kids))
        if draw(_ONE_IN(9)):
            kids = kids[1:]  # a curve without its start (or with only a late one)
    return _element("advanced_curve", attrs, kids, draw(_SPACE))


@st.composite
def _area(draw, *, odd: bool) -> str:
    tag = draw(st.sampled_from(["advanced_area", "divide_area", "examine_area", "traffic_area",
                                "resource_request_area"]))
    extra = [("area_type", _INT), ("ultrasonic", _BOOL), ("examine_open", _BOOL), ("traffic_count", _INT),
             ("goal_enable", _BOOL)]
    attrs = f' id="{draw(st.integers(1, 9))}"' + draw(_attrs([("class_name", _TEXT), ("instance_name", _TEXT),
                                                              *extra], odd=odd))
    kids = draw(st.lists(_xy_element("posgroup", odd=odd), max_size=4))
    if draw(st.booleans()):
        params = [f'<param name="{k}" value="{v}"/>' for k, v in draw(st.lists(
            st.tuples(st.sampled_from(["ip", "port", "Reg"]), st.sampled_from(["1", "a", ""])), max_size=2))]
        kids.append(_element("request_devices", f' type="{draw(st.sampled_from(["MODBUS_TCP", "HTTP"]))}"',
                             params, draw(_SPACE)))
    if odd and draw(st.booleans()):
        kids.append('<POSGROUP x="1" y="1"/>')
    return _element(tag, attrs, kids, draw(_SPACE))


@st.composite
def _header(draw, *, odd: bool) -> str:
    fields = [("name", _TEXT), ("type", _TEXT), ("resolution", _NUM), ("map_version", _INT), ("uuid", _TEXT)]
    kids = [draw(_xy_element(t, odd=odd)) for t in ("min_pos", "max_pos") if draw(st.booleans())]
    return _element("header", draw(_attrs(fields, odd=odd)), kids, draw(_SPACE))


@st.composite
def _template(draw, *, odd: bool) -> str:
    fields = [("name", _TEXT), ("template_type", lambda odd: st.sampled_from(["point", "line"])),
              ("is_default", _BOOL)]
    kids = draw(st.lists(_prop(odd=odd), max_size=3))
    return _element("path_template", f' id="{draw(st.integers(1, 3))}"' + draw(_attrs(fields, odd=odd)),
                    kids, draw(_SPACE))


_ODDITIES = st.sampled_from([
    "<!-- a comment <advanced_point id='99'> -->", "<annotation text='note'><pos x='1' y='2'/></annotation>",
    "<unknown_thing a='1'/>", '<Advanced_Point id="5"><pos x="1" y="1"/></Advanced_Point>',
    "<?pi some data?>", "<![CDATA[ <x> ]]>", '<header name="second"/>', "<pos x='1' y='1'/>",
    '<advanced_point id="6" name="a>b"><pos x="1" y="1"/></advanced_point>',
])


@st.composite
def map_texts(draw, *, odd: bool) -> bytes:
    """A map as text: header, templates, points, curves and areas in a drawn mix; `odd` adds
    what real files rarely have (case variants, bad values, missing parts, comments, …)."""
    parts = []
    if draw(st.booleans()):
        parts.append(draw(_header(odd=odd)))
    parts += draw(st.lists(_template(odd=odd), max_size=2))
    body = draw(st.lists(st.one_of(_point(odd=odd), _curve(odd=odd), _area(odd=odd)), max_size=8))
    if odd:
        if draw(_ONE_IN(3)):
            body += draw(st.lists(_ODDITIES, min_size=1, max_size=2))
        body = draw(st.permutations(body))
    parts += body
    sep = draw(st.sampled_from(["\n    ", "", "\n\n", "\r\n  "]))
    head = draw(st.sampled_from(["", '<?xml version="1.0" encoding="UTF-8"?>\n']))
    return (head + "<MAP>" + sep + sep.join(parts) + sep + "</MAP>\n").encode()


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(map_texts(odd=False))
def test_the_fast_reader_reads_plain_maps_itself_and_as_the_tree_reader_does(data: bytes) -> None:
    fast_parse(data)  # no Fallback: these are the files it exists for
    assert_same_reading(data)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(map_texts(odd=True))
def test_odd_maps_read_the_same_whichever_reader_takes_them(data: bytes) -> None:
    assert_same_reading(data)


def test_the_generated_odd_maps_exercise_both_readers() -> None:
    """The odd maps are not all fallbacks: many are still read fast, and some fall back."""
    outcomes = {"fast": 0, "fallback": 0}

    @settings(max_examples=200, deadline=None, database=None)
    @given(map_texts(odd=True))
    def run(data: bytes) -> None:
        try:
            fast_parse(data)
            outcomes["fast"] += 1
        except Fallback:
            outcomes["fallback"] += 1

    run()
    assert outcomes["fast"] >= 20 and outcomes["fallback"] >= 20, outcomes


# -- real and generated whole maps ----------------------------------------------------------

@pytest.mark.parametrize("site", [demo_warehouse(), demo_qr(), synthetic_site(300, 400)],
                         ids=["warehouse", "qr", "synthetic"])
@pytest.mark.parametrize("style", ["full", "lean"])
def test_written_maps_are_read_fast_and_the_same(site, style) -> None:  # noqa: ANN001
    data = to_bytes(site, style=style)
    fast_parse(data)
    read = assert_same_reading(data)
    assert len(read.points) == len(site.points) and len(read.areas) == len(site.areas)


def test_the_field_map_is_read_fast_and_the_same(field_map_path) -> None:  # noqa: ANN001
    data = field_map_path.read_bytes()
    fast_parse(data)
    assert_same_reading(data)


# -- lines --------------------------------------------------------------------------------

def test_lines_are_those_of_the_start_tags_closing_bracket() -> None:
    data = (b"<MAP>\n<advanced_point\n id='1'\n>\n<pos x='1'\n y='2'/></advanced_point>"
            b"<advanced_curve id='1'\r\n\r\n><start_pos id='1'/><end_pos id='1'/></advanced_curve>\r"
            b"<advanced_point id='2'\r><pos x='1' y='2'/></advanced_point>\n</MAP>")
    site = fast_parse(data)
    assert [p.line for p in site.points] == [4, 8]  # a lone \r is no newline, for libxml2 either
    assert site.curves[0].line == 8
    assert_same_reading(data)


def test_lines_stay_right_past_65535() -> None:
    """libxml2 numbers elements after line 65535 one too high (the tree reader shows it); the
    fast reader counts them itself."""
    points = "".join(f'<advanced_point id="{i}">\n<pos x="{i}" y="0"/>\n</advanced_point>\n' for i in range(1, 60))
    data = ("<MAP>" + "\n" * 70_000 + points + "</MAP>").encode()
    site = fast_parse(data)
    text = data.decode()
    expected = [text[: text.index(f'<advanced_point id="{p.id}">')].count("\n") + 1 for p in site.points]
    assert [p.line for p in site.points] == expected
    assert site.points[0].line == 70_001


def test_an_error_in_a_big_map_names_its_line_after_the_fallback() -> None:
    site = synthetic_site(3000, 3000)
    data = to_bytes(site, style="lean")
    bad_at = data.index(b'<advanced_point id="2500"')
    line = data.count(b"\n", 0, bad_at) + 1
    pos = data.index(b"<pos ", bad_at)
    broken = data[:pos] + b'<pos x="oops" ' + data[data.index(b"y=", pos):]
    with pytest.raises(MapFileError) as fast_error:
        parse_map(broken, source="big.xmap")
    with pytest.raises(MapFileError) as tree_error:
        parse_map_tree(broken, source="big.xmap")
    assert str(fast_error.value) == str(tree_error.value)
    assert fast_error.value.line == line + 1  # the <pos> child's own line
    assert "big.xmap" in str(fast_error.value) and "oops" in str(fast_error.value)


# -- progress -------------------------------------------------------------------------------

def _big(n: int = 3 * PROGRESS_EVERY) -> bytes:
    return to_bytes(synthetic_site(n, 10), style="lean")


def test_progress_is_the_tree_readers_on_the_fast_path() -> None:
    data = _big()
    fast: list[int] = []
    tree: list[int] = []
    parse_map(data, progress=fast.append)
    parse_map_tree(data, progress=tree.append)
    assert fast == tree == [PROGRESS_EVERY * k for k in range(1, len(tree) + 1)] and len(tree) >= 2


def test_progress_never_goes_back_when_the_fast_reader_gives_up_late() -> None:
    data = _big().replace(b"</MAP>", b"<annotation text='late'/></MAP>")
    seen: list[int] = []
    site = parse_map(data, progress=seen.append)
    assert site.annotations and seen == sorted(set(seen)) and len(seen) >= 2


@pytest.mark.parametrize("exc", [Cancelled, ValueError, KeyboardInterrupt])
def test_what_progress_raises_stops_the_parse_unchanged(exc) -> None:  # noqa: ANN001
    calls: list[int] = []

    def stop(n: int) -> None:
        calls.append(n)
        raise exc("stop")

    with pytest.raises(exc):
        parse_map(_big(), progress=stop)
    assert calls == [PROGRESS_EVERY]  # not read again by the tree reader


# -- the byte scan --------------------------------------------------------------------------

def test_structure_gives_depths_and_top_level_lines() -> None:
    depths, lines = structure(b'<?xml version="1.0"?>\n<MAP>\n <a x="1"/>\n <b>\n  <c/><d></d>\n </b>\n</MAP>')
    assert depths == [0, 1, 1, 2, 2]
    assert lines == [3, 4]


@pytest.mark.parametrize("data", [
    b"<MAP><!-- c --></MAP>", b"<MAP><![CDATA[x]]></MAP>", b"<!DOCTYPE MAP><MAP/>", b"<MAP><?pi x?></MAP>",
    b'<MAP a="x>y"/>', b"<MAP>a > b</MAP>", "<MAP/>".encode("utf-16"), "<MAP/>".encode("utf-16-le"),
    b"", b"no markup",
])
def test_structure_refuses_what_it_cannot_scan_exactly(data: bytes) -> None:
    assert structure(data) is None
    with pytest.raises(Fallback):
        fast_parse(data)


@pytest.mark.parametrize(("encoding", "name"), [
    ("gbk", "仓库站点"), ("gb18030", "仓库站点𠀀"), ("big5", "倉庫"), ("shift_jis", "倉庫ソ"), ("ISO-8859-1", "Dépôt"),
    ("utf-8", "站点"),
])
def test_declared_code_pages_are_read_fast(encoding: str, name: str) -> None:
    text = (f'<?xml version="1.0" encoding="{encoding}"?>\n<MAP>\n<header name="{name}"/>\n'
            f'<advanced_point id="1" instance_name="{name}"><pos x="1" y="2"/></advanced_point>\n</MAP>\n')
    data = text.encode(encoding)
    assert fast_parse(data).points[0].name == name
    assert assert_same_reading(data).header.name == name


def test_a_stateful_encoding_is_left_to_the_tree_reader() -> None:
    """ISO-2022-JP writes kanji with bytes such as '<' and '>': the byte scan cannot trust them."""
    data = ('<?xml version="1.0" encoding="ISO-2022-JP"?>\n<MAP><advanced_point id="1" instance_name="倉庫">'
            '<pos x="1" y="2"/></advanced_point></MAP>').encode("iso2022_jp")
    assert structure(data) is None
    assert_same_reading(data)
