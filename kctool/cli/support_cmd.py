"""`kctool support-bundle OUT.zip`: settings (auth codes masked), logs, versions in one zip."""

from __future__ import annotations

import argparse
from pathlib import Path

from kctool.errors import InputFileError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "support-bundle", help="write a zip for support: versions, settings (auth codes masked), logs",
        description="One zip an engineer can mail home: versions.json, settings.ini with every "
                    "authorisation code masked, the last log files, the map's name and checksum "
                    "(--map) and a traffic log CSV (--traffic, e.g. one exported from the GUI). "
                    "The GUI's Help ▸ Create support bundle… adds this run's traffic and map itself.")
    p.add_argument("out", metavar="OUT.zip", help="the zip file to write (replaced if it exists)")
    p.add_argument("--map", metavar="FILE", help="a map to name and checksum in the bundle (demo:NAME works)")
    p.add_argument("--traffic", metavar="CSV", help="a traffic log CSV to include")
    p.set_defaults(func=cmd_support_bundle)


def cmd_support_bundle(args: argparse.Namespace) -> int:
    from kctool.resources import resolve_map_argument
    from kctool.support.bundle import BundleInput, build_bundle

    given = BundleInput.defaults()
    if args.map:
        try:
            given.map_path = resolve_map_argument(args.map)
        except KeyError as exc:
            raise InputFileError(str(exc.args[0]), path=args.map) from None
        if not given.map_path.is_file():
            raise InputFileError("no such file", path=args.map)
    if args.traffic:
        try:
            given.traffic_csv = Path(args.traffic).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputFileError(f"cannot read: {getattr(exc, 'strerror', None) or exc}", path=args.traffic) from None
    out = build_bundle(args.out, given)
    print(f"support bundle written: {out} ({out.stat().st_size} bytes)")
    return 0
