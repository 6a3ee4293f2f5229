"""``kctool map …``: inspect, check and route on `.xmap` site maps without the GUI."""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

from kctool.maps.geometry import geometry_of
from kctool.maps.parser import DEFAULT_MAX_BYTES, load_map
from kctool.maps.routing import RouteGraph
from kctool.maps.validate import validate
from kctool.resources import resolve_map_argument


def register(subparsers: argparse._SubParsersAction) -> None:
    top = subparsers.add_parser("map", help="inspect, validate and route on .xmap site maps")
    sub = top.add_subparsers(dest="map_command", metavar="ACTION", required=True)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("file", metavar="FILE",
                       help=".xmap map file, or demo:NAME for a bundled demo map "
                            "(demo:warehouse, demo:qr)")
        p.add_argument("--max-size", type=float, metavar="MB",
                       default=DEFAULT_MAX_BYTES / (1024 * 1024),
                       help="refuse files larger than this (default %(default).0f MB)")

    p = sub.add_parser("info", help="header, counts by kind and bounds")
    common(p)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_info)

    p = sub.add_parser("validate", help="report duplicate ids, broken curves, unreachable "
                       "points …; exit 1 if there are errors")
    common(p)
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("route", help="shortest route between two point ids")
    common(p)
    p.add_argument("start", metavar="FROM", type=int, help="start point id")
    p.add_argument("goal", metavar="TO", type=int, help="goal point id")
    p.add_argument("--posture", action="append", metavar="P",
                   choices=("forward", "backward", "leftward", "rightward"),
                   help="allowed driving posture (repeat; default: all)")
    p.add_argument("--include-forbidden", action="store_true",
                   help="also use curves marked is_forbidden")
    p.add_argument("--ignore-examine-areas", action="store_true",
                   help="drive through closed examine (maintenance) areas")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(func=cmd_route)


def _load(args: argparse.Namespace):  # noqa: ANN202
    try:
        path = resolve_map_argument(args.file)
    except KeyError as exc:
        raise SystemExit(f"kctool map: {exc.args[0]}") from None
    return load_map(path, max_bytes=int(args.max_size * 1024 * 1024))


def _counts_text(d: dict[str, int]) -> str:
    return ", ".join(f"{k} {v}" for k, v in d.items() if v) or "none"


def _emit(data: Any) -> None:
    json.dump(data, sys.stdout, ensure_ascii=False, indent=2)
    sys.stdout.write("\n")


def cmd_info(args: argparse.Namespace) -> int:
    site = _load(args)
    geo = geometry_of(site)
    counts = site.counts()
    b = geo.bounds()
    h = site.header
    total = float(geo.lengths[[math.isfinite(x) for x in geo.lengths]].sum()) \
        if len(geo.lengths) else 0.0
    if args.json:
        _emit({
            "file": args.file,
            "header": dict(h.attrs) | {
                "min_pos": list(h.min_pos) if h.min_pos else None,
                "max_pos": list(h.max_pos) if h.max_pos else None,
            },
            "counts": counts,
            "bounds": b._asdict() if b else None,
            "curve_length_total": round(total, 6),
        })
        return 0
    print(args.file)
    print(f"  header:  name={h.name!r} type={h.type!r} resolution={h.resolution:g} "
          f"map_version={h.map_version}")
    print(f"  speeds:  line {h.map_line_speed:g} m/s, angle {h.map_angle_speed:g} rad/s, "
          f"adjust {h.map_adjust_line_speed:g} m/s / {h.map_adjust_angle_speed:g} rad/s")
    if h.min_pos and h.max_pos:
        print(f"  declared extent: ({h.min_pos.x:g}, {h.min_pos.y:g}) to "
              f"({h.max_pos.x:g}, {h.max_pos.y:g})")
    if b:
        print(f"  bounds:  x {b.min_x:.3f} to {b.max_x:.3f}, y {b.min_y:.3f} to {b.max_y:.3f} "
              f"({b.width:.2f} x {b.height:.2f} m)")
    print(f"  points:  {counts['points']} ({_counts_text(counts['points_by_class'])})")
    print(f"  curves:  {counts['curves']} ({_counts_text(counts['curves_by_type'])}), "
          f"{total:.2f} m in all")
    print(f"  areas:   {counts['areas']} ({_counts_text(counts['areas_by_kind'])})")
    print(f"  path templates {counts['path_templates']}, annotations {counts['annotations']}, "
          f"other elements {counts['other_elements']}")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    site = _load(args)
    report = validate(site)
    if args.json:
        _emit({
            "file": args.file,
            "ok": report.ok,
            "issues": [
                {"severity": i.severity, "code": i.code, "message": i.message, "line": i.line}
                for i in report.issues
            ],
        })
    else:
        for line in report.lines():
            print(line)
        print(f"{args.file}: {len(report.errors)} error(s), {len(report.warnings)} warning(s)")
    return 0 if report.ok else 1


def cmd_route(args: argparse.Namespace) -> int:
    site = _load(args)
    graph = RouteGraph(site, postures=args.posture, include_forbidden=args.include_forbidden,
                       respect_examine_areas=not args.ignore_examine_areas)
    r = graph.route(args.start, args.goal)
    if args.json:
        _emit({
            "from": args.start,
            "to": args.goal,
            "length": round(r.length, 6),
            "points": list(r.points),
            "curves": [{"id": s.curve.id, "secondary_id": s.curve.secondary_id,
                        "from": s.start, "to": s.end, "direction": s.direction,
                        "length": round(s.length, 6)} for s in r.steps],
        })
        return 0
    print(f"route {args.start} -> {args.goal}: {r.length:.3f} m over {len(r.steps)} curve(s)")
    for s in r.steps:
        print(f"  {s.start:>6} -> {s.end:<6} curve {str(s.curve):<8} {s.direction:<9} "
              f"{s.length:8.3f} m")
    return 0
