"""The parser's ``__class__`` fast path (`forms.builder`) gives the very objects the plain
constructor gives, and refuses model classes it cannot build that way (rules in model.py)."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import pytest

from kctool.maps import model
from kctool.maps.demo_site import synthetic_site
from kctool.maps.forms import builder as _builder
from kctool.maps.parser import parse_map
from kctool.maps.writer import save_map

BUILT = (model.Header, model.PathTemplate, model.Property, model.Point, model.Curve)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    path = tmp_path_factory.mktemp("map") / "site.xmap"
    save_map(synthetic_site(40, 60), path, style="full")
    return parse_map(path.read_bytes())


def _objects(site):
    yield site.header
    for t in site.templates:
        yield t
        yield from t.properties
    for p in site.points:
        yield p
        yield from p.properties
    for c in site.curves:
        yield c
        yield from c.properties


def _plain(obj):
    """The same object through the class's own constructor."""
    cls = type(obj)
    return cls(**{f.name: getattr(obj, f.name) for f in dataclasses.fields(cls)})


def test_parsed_objects_equal_the_constructors(site):
    kinds = set()
    for obj in _objects(site):
        plain = _plain(obj)
        kinds.add(type(obj))
        assert type(obj) is type(plain)
        assert obj == plain and hash(obj) == hash(plain) and repr(obj) == repr(plain)
        for f in dataclasses.fields(obj):  # every slot set, to the same value
            assert getattr(obj, f.name) == getattr(plain, f.name), f.name
        assert pickle.loads(pickle.dumps(obj)) == plain
        assert copy.deepcopy(obj) == plain
        assert dataclasses.replace(obj) == plain
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, dataclasses.fields(obj)[0].name, None)
    assert kinds == set(BUILT)


def test_builder_output_equals_the_constructor_for_each_class():
    for cls in BUILT:
        fields = dataclasses.fields(cls)
        values = [f"v{i}" for i in range(len(fields))]
        built = _builder(cls)(values)
        assert built == cls(**{f.name: v for f, v in zip(fields, values)})
        assert type(built) is cls and not hasattr(built, "__dict__")


def test_builder_refuses_classes_that_break_the_rules():
    @dataclasses.dataclass(frozen=True, slots=True)
    class Computed:
        a: int

        def __post_init__(self):
            pass

    @dataclasses.dataclass(frozen=True, slots=True)
    class Derived(model.Property):
        extra: int = 0

    @dataclasses.dataclass(frozen=True, slots=True)
    class NotInit:
        a: int
        b: int = dataclasses.field(init=False, default=0)

    for cls in (Computed, Derived, NotInit, model.AdvancedArea):  # an area inherits its slots
        with pytest.raises(TypeError):
            _builder(cls)
