"""Map element kinds are declared once (kctool/maps/model.py `AREA_KINDS`).

The recipe "add a map area type" (docs/architecture.md) is done here for real: a copy of
``kctool/maps`` gets one more area class in `AREA_KINDS`, and in a fresh interpreter that copy
parses a map with the new element, keeps its attributes, writes it back in file order and
validates it — with no other file changed.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

from kctool.maps import load_map, parse_map, safexml, to_bytes, writer
from kctool.maps.model import AREA_CLASSES, AREA_FIELDS, AREA_KINDS, TOP_LEVEL_TAGS

REPO = Path(__file__).resolve().parents[2]


def test_every_list_of_kinds_derives_from_the_declaration():
    tags = tuple(cls.tag for cls in AREA_KINDS)
    assert tuple(AREA_CLASSES) == tags and tuple(AREA_FIELDS) == tags
    assert safexml.KNOWN_TOP == TOP_LEVEL_TAGS == writer.KIND_ORDER
    assert TOP_LEVEL_TAGS[4:4 + len(tags)] == tags
    for cls in AREA_KINDS:  # each declared attribute feeds a field of the class
        names = {f.name for f in cls.__dataclass_fields__.values()}
        assert all(f.name in names for f in AREA_FIELDS[cls.tag]), cls.tag


NEW_KIND = '''

@dataclass(frozen=True, slots=True, kw_only=True)
class ParkingArea(Area):
    """Test-only kind added by tests/maps/test_kinds.py."""

    tag: ClassVar[str] = "parking_area"
    xml_extra: ClassVar[tuple[S.AttrField, ...]] = (S.F("slots", "slots", S.INT, 1),)
    slots: int = 1
'''

SCRIPT = textwrap.dedent('''
    from kctool.maps import parse_map, to_bytes, validate
    from kctool.maps.model import AREA_CLASSES
    data = b"""<?xml version="1.0" encoding="UTF-8"?>
    <map>
    <header map_name="t" map_version="1"/>
    <advanced_point class_name="LandMark" instance_name="LM1" id="1"><pos x="0" y="0"/></advanced_point>
    <parking_area class_name="ParkingArea" instance_name="P1" id="7" slots="3">
    <posGroup x="0" y="0"/><posGroup x="1" y="0"/><posGroup x="1" y="1"/>
    </parking_area>
    <divide_area class_name="DivideArea" instance_name="D1" id="8">
    <posGroup x="0" y="0"/><posGroup x="2" y="0"/><posGroup x="2" y="2"/>
    </divide_area>
    </map>
    """
    site = parse_map(data)
    (area,) = [a for a in site.areas if a.tag == "parking_area"]
    assert type(area) is AREA_CLASSES["parking_area"] and area.slots == 3 and area.id == 7, area
    assert len(area.vertices) == 3
    again = parse_map(to_bytes(site))
    assert [a.tag for a in again.areas] == [a.tag for a in site.areas]
    assert [a for a in again.areas if a.tag == "parking_area"][0].slots == 3
    report = validate(site)
    assert not [i for i in report.issues if i.severity == "error"], report.issues
    print("ok", [a.tag for a in site.areas])
''')


def test_adding_an_area_kind_is_one_declaration(tmp_path):
    pkg = tmp_path / "kctool"
    shutil.copytree(REPO / "kctool", pkg, ignore=shutil.ignore_patterns("__pycache__", "resources", "ui"))
    model = pkg / "maps" / "model.py"
    src = model.read_text(encoding="utf-8")
    anchor = "#: Every area kind, in the order"
    assert anchor in src
    src = src.replace(anchor, NEW_KIND.strip("\n") + "\n\n\n" + anchor, 1)
    src = src.replace("TrafficArea, ResourceRequestArea)", "TrafficArea, ResourceRequestArea, ParkingArea)", 1)
    model.write_text(src, encoding="utf-8")
    r = subprocess.run([sys.executable, "-c", SCRIPT], cwd=tmp_path, capture_output=True, text=True, timeout=120,
                       env={"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"})
    assert r.returncode == 0, r.stdout + r.stderr
    assert "parking_area" in r.stdout


def test_the_real_map_round_trips_every_kind_it_has():
    sample = REPO.parent / "shared" / "maps"
    files = sorted(sample.glob("*.xmap")) if sample.is_dir() else []
    if not files:
        import pytest

        pytest.skip("../shared/maps is absent (the field map is not part of the project)")
    site = load_map(files[0])
    again = parse_map(to_bytes(site))
    assert [(a.tag, a.id) for a in again.areas] == [(a.tag, a.id) for a in site.areas]
