"""`kctool map info | validate | route` on the real field map and the demo site."""

from __future__ import annotations

import json
from pathlib import Path

from maptexts import map_xml, point_xml
from kctool.cli import main
from kctool.resources import resource_path

DEMO = str(resource_path("maps", "demo-warehouse.xmap"))


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["map", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_info_field_map(capsys, field_map_path: Path) -> None:
    code, out, _ = run(capsys, "info", str(field_map_path))
    assert code == 0
    assert "points:  3 (LandMark 3)" in out
    assert "curves:  4 (straight_line 4)" in out
    assert "name='newNav'" in out and "map_version=22" in out
    assert "bounds:  x -4.888 to -2.162, y -12.828 to -6.428" in out


def test_info_json(capsys, field_map_path: Path) -> None:
    code, out, _ = run(capsys, "info", str(field_map_path), "--json")
    data = json.loads(out)
    assert code == 0 and data["counts"]["points"] == 3 and data["counts"]["curves"] == 4
    assert data["header"]["name"] == "newNav" and data["header"]["max_pos"] == [1000, 1000]
    assert data["bounds"]["min_x"] == -4.888219451292729


def test_info_demo(capsys) -> None:
    code, out, _ = run(capsys, "info", DEMO, "--json")
    counts = json.loads(out)["counts"]
    assert code == 0 and counts["points"] >= 150
    assert all(counts["areas_by_kind"].values())


def test_validate(capsys, field_map_path: Path, tmp_path: Path) -> None:
    for path in (str(field_map_path), DEMO):
        code, out, _ = run(capsys, "validate", path)
        assert code == 0 and out.strip().endswith("0 error(s), 0 warning(s)")
    bad = tmp_path / "bad.xmap"
    bad.write_bytes(map_xml(point_xml(1, 0, 0), point_xml(1, 1, 0)))
    code, out, _ = run(capsys, "validate", str(bad))
    assert code == 1 and f"{bad}:4: error: duplicate point id 1" in out
    code, out, _ = run(capsys, "validate", str(bad), "--json")
    assert code == 1 and json.loads(out)["issues"][0]["code"] == "duplicate-id"


def test_route(capsys, field_map_path: Path) -> None:
    code, out, _ = run(capsys, "route", str(field_map_path), "1", "3")
    assert code == 0 and out.startswith("route 1 -> 3: 9.125 m over 2 curve(s)")
    assert "curve 1-2" in out and "curve 2-1" in out
    code, out, _ = run(capsys, "route", str(field_map_path), "3", "1", "--json")
    data = json.loads(out)
    assert data["points"] == [3, 2, 1]
    assert [c["direction"] for c in data["curves"]] == ["forward", "backward"]


def test_route_errors_are_one_line(capsys, field_map_path: Path) -> None:
    code, _, err = run(capsys, "route", str(field_map_path), "3", "1", "--posture", "forward")
    assert code == 2 and err.count("\n") == 1
    assert "no route from point 3 to point 1" in err and "backward" in err
    code, _, err = run(capsys, "route", str(field_map_path), "1", "42")
    assert code == 2 and "point 42 is not on the map" in err


def test_route_demo(capsys) -> None:
    code, out, _ = run(capsys, "route", DEMO, "1", "100", "--json")
    data = json.loads(out)
    assert code == 0 and data["points"][0] == 1 and data["points"][-1] == 100


def test_max_size(capsys, field_map_path: Path) -> None:
    code, _, err = run(capsys, "info", str(field_map_path), "--max-size", "0.001")
    assert code == 2 and "refused" in err
