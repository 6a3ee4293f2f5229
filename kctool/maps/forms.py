"""How one kind of map element becomes one model object: the per-class forms both map readers
share (`parser`'s tree reader and `fastparse`'s parser-target reader).

A `Form` knows its model class's field order and defaults and, per distinct attribute-name
tuple (an element's "layout": real maps have a handful for 10^5 elements), a generated
extractor typing the attributes the schema declares. Objects are built by `builder`, which
bypasses the frozen dataclasses' slow generated ``__init__`` (the rules are in model.py).

Forms hold no per-file state, so they are made once per process (`forms()`): a small map no
longer pays for compiling builders and extractors on every load. The layout cache is bounded.
"""

from __future__ import annotations

import dataclasses
import linecache
import threading
from collections.abc import Callable
from typing import Any

from kctool.maps import schema
from kctool.maps.model import (
    AREA_CLASSES,
    AREA_FIELDS,
    Area,
    Curve,
    Header,
    PathTemplate,
    Point,
    Property,
)
from kctool.maps.schema import AttrField

__all__ = ["Form", "builder", "forms", "new", "new_tuple"]

new_tuple = tuple.__new__  # Vec2(x, y) without NamedTuple's Python-level __new__
new = object.__new__

#: A form forgets its layouts when it has seen more than this many (files with generated
#: attribute names would otherwise grow the cache without bound).
MAX_LAYOUTS = 512


def builder(cls: type) -> Callable[[list[Any]], Any]:
    """A constructor for a frozen, slotted model class taking every field's value in
    `dataclasses.fields` order — ~8x faster than calling the class.

    Why: the generated ``__init__`` of a frozen dataclass stores each field through
    ``object.__setattr__`` (~90 ns a field: ~2 µs for a 24-field Curve, 10^5 times per big
    map). Here the fields are stored into an instance of a mutable twin class with the same
    slots (plain slot stores, a few ns each), and the instance then becomes a `cls` by
    ``__class__`` assignment, which Python allows between classes with identical layouts
    (it raises TypeError otherwise, checked once below; the twin is not frozen, so a plain
    ``obj.__class__ = cls`` does it, at a quarter of ``object.__setattr__``'s cost). Nothing
    else differs: the model classes have no ``__post_init__`` and the caller passes a value
    for every field."""
    fields = dataclasses.fields(cls)
    names = tuple(f.name for f in fields)
    if getattr(cls, "__slots__", None) != names or cls.__bases__ != (object,) or hasattr(
        cls, "__post_init__"
    ) or not all(f.init for f in fields):
        # the rules stated in kctool/maps/model.py's docstring
        raise TypeError(f"{cls.__name__} is not a plain slotted dataclass")
    twin = type(f"_{cls.__name__}Builder", (), {"__slots__": names})
    # One unpacking assignment to all slots, generated the way dataclasses generates
    # __init__: `obj.id, obj.start, … = values`.
    targets = ", ".join(f"obj.{name}" for name in names)
    code = (
        "def build(values):\n"
        "    obj = new(twin)\n"
        f"    {targets}, = values\n"
        "    obj.__class__ = cls\n"
        "    return obj\n"
    )
    scope = {"new": new, "twin": twin, "cls": cls}
    exec(code, scope)  # noqa: S102 - code built above from the dataclass's own field names
    build = scope["build"]
    build.__doc__ = f"{cls.__name__} from the values of its {len(names)} fields, in order"
    build.__qualname__ = f"builder.<{cls.__name__}>"
    default = [None] * len(names)
    if type(build(default)) is not cls:  # a layout mismatch raises TypeError here
        raise TypeError(f"cannot build {cls.__name__}")
    return build


def _area_builder(cls: type) -> Callable[[list[Any]], Any]:
    """Areas inherit their slots, so they have no twin; they are few, the class call will do."""
    names = tuple(f.name for f in dataclasses.fields(cls))
    return lambda values: cls(**dict(zip(names, values)))


class Form:
    """How one kind of element becomes one model class.

    `base` holds the class's field defaults in field order, the schema's defaults winning;
    `layouts` caches, per distinct attribute-name tuple seen, which attribute feeds which
    field and how it is parsed."""

    __slots__ = ("cls", "spec", "at", "attrs_at", "base", "build", "layouts", "serial", "lock")

    def __init__(self, cls: type, spec: tuple[AttrField, ...]) -> None:
        fields = dataclasses.fields(cls)
        self.cls = cls
        self.spec = spec
        self.at = {f.name: i for i, f in enumerate(fields)}
        self.attrs_at = self.at["attrs"]
        base = [None if f.default is dataclasses.MISSING else f.default for f in fields]
        for f in spec:
            base[self.at[f.name]] = f.default
        self.base = base
        self.build = _area_builder(cls) if issubclass(cls, Area) else builder(cls)
        self.layouts: dict[tuple[str, ...], tuple] = {}
        self.serial = 0
        self.lock = threading.Lock()

    def layout(self, names: tuple[str, ...]) -> tuple:
        """``(names, extract)`` for elements whose attribute names are `names`: `extract(el,
        values, out, reader)` stores the typed attributes into `out` (field order) and raises
        ``reader.error(el, …)`` for a required one missing or empty; a value the fast
        conversion refuses goes to ``reader.parse_slow(el, field, text)``."""
        low: dict[str, int] = {}
        for i, name in enumerate(names):
            low.setdefault(name.lower(), i)
        present = []
        for f in self.spec:
            index = low.get(f.xml.lower())
            if index is not None:
                present.append((self.at[f.name], index, _fast_parse(f.codec), f))
        missing = tuple(f for f in self.spec if f.required and low.get(f.xml.lower()) is None)
        with self.lock:  # the GUI loads maps in worker threads; keep the serial numbers unique
            self.serial += 1
            plan = (names, _extractor(f"{self.cls.__name__} layout {self.serial}", present, missing))
            if len(self.layouts) >= MAX_LAYOUTS:
                self.layouts.clear()
            self.layouts[names] = plan
        return plan


def _extractor(label: str, present: list[tuple], missing: tuple) -> Callable[..., None]:
    """Straight-line code for one attribute layout (as dataclasses generates __init__): per
    typed attribute a local read, a truth test and one conversion; no loop, no unpacking of
    plan tuples. Conversions the fast parse refuses go to the codec's own (`parse_slow`)."""
    ns: dict[str, Any] = {"BOOLS": _BOOLS}
    src = ["def extract(el, values, out, reader):"]
    for k, (at, index, parse, f) in enumerate(present):
        ns[f"F{k}"] = f
        src.append(f"    t = values[{index}]")
        src.append("    if t:")
        if parse is None:
            src.append(f"        out[{at}] = t")
        elif parse is schema.FLOAT.parse:  # float() inline; NaN, infinity and refusals to the codec
            src += ["        try:", "            v = float(t)", "        except ValueError:",
                    f"            v = reader.parse_slow(el, F{k}, t)", "        if v - v:",
                    f"            v = reader.parse_slow(el, F{k}, t)", f"        out[{at}] = v"]
        elif parse is schema.BOOL.parse:  # the usual spellings from a dict, the rest to the codec
            src += ["        v = BOOLS.get(t)", "        if v is None:", f"            v = reader.parse_slow(el, F{k}, t)",
                    f"        out[{at}] = v"]
        else:
            ns[f"P{k}"] = parse
            src += ["        try:", f"            out[{at}] = P{k}(t)", "        except ValueError:",
                    f"            out[{at}] = reader.parse_slow(el, F{k}, t)"]
        if f.required:
            src += ["    else:", f"        raise reader.error(el, {f'attribute {f.xml} is missing or empty'!r})"]
    if missing:
        src.append(f"    raise reader.error(el, {f'attribute {missing[0].xml} is missing or empty'!r})")
    src.append("    return None")
    filename = f"<kctool map parser: {label}>"
    text = "\n".join(src) + "\n"
    linecache.cache[filename] = (len(text), None, text.splitlines(True), filename)
    exec(compile(text, filename, "exec"), ns)  # noqa: S102 - built above from the schema's own names
    return ns["extract"]


#: flag texts as map files write them, read without a Python call (anything else: the codec)
_BOOLS = {text: schema.BOOL.parse(text) for text in ("0", "1", "true", "false", "True", "False", "yes", "no")}


def _fast_parse(codec: schema.Codec) -> Callable[[str], Any] | None:
    """The parse to try first: None = keep the text; the `int` builtin for integers (what
    the codec tries first too; anything it refuses goes to the codec). Others: the codec."""
    if codec.parse is schema.STR.parse:
        return None
    if codec.parse is schema.INT.parse:
        return int
    return codec.parse


FORMS_OF: dict[type, tuple[AttrField, ...]] = {
    Header: schema.HEADER,
    PathTemplate: schema.TEMPLATE,
    Property: schema.PROPERTY,
    Point: schema.POINT,
    Curve: schema.CURVE,
    **{cls: AREA_FIELDS[tag] for tag, cls in AREA_CLASSES.items()},
}

_FORMS: dict[type, Form] = {}
_FORMS_LOCK = threading.Lock()


def forms() -> dict[type, Form]:
    """Model class → its `Form`, made on first use and shared by every later parse."""
    if not _FORMS:
        with _FORMS_LOCK:
            if not _FORMS:
                _FORMS.update({cls: Form(cls, spec) for cls, spec in FORMS_OF.items()})
    return _FORMS


def get_ci(attrs: Any, name: str) -> str | None:
    """Attribute `name` of an element or an attribute dict (anything with ``get`` and ``items``),
    matched exactly first and then in any case, as map editors write either."""
    value = attrs.get(name)
    if value is None:
        low = name.lower()
        for key, val in attrs.items():
            if key.lower() == low:
                return val
    return value
