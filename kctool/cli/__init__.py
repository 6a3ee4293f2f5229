"""The `kctool` command line.

Each sub-command family lives in its own module exposing ``register(subparsers)``; a module
sets ``func`` on its parser with ``set_defaults(func=...)``, and that function returns the exit
code. Errors of the project's own types are printed as one sentence, never as a traceback.
The CLI imports no Qt: the bare ``kctool`` (no sub-command) and ``kctool --demo`` hand over to
the GUI, imported only then.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from kctool import __version__
from kctool.errors import KctoolError

#: Sub-command modules, in the order their commands appear in ``kctool --help``.
COMMAND_MODULES = (
    "kctool.cli.protocol_cmds",
    "kctool.cli.session_cmds",
    "kctool.cli.sim_cmd",
    "kctool.cli.map_cmds",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="kctool",
        description="Test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0).",
    )
    parser.add_argument("--version", action="version", version=f"kctool {__version__}")
    parser.add_argument("--demo", action="store_true",
                        help="open the GUI with the built-in simulator running on the demo site")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:  # a family not built yet must not break the rest
            if exc.name != name:
                raise
            continue
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        return _gui(parser, demo=args.demo)
    try:
        return int(func(args) or 0)
    except KctoolError as exc:
        print(f"kctool: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


def _gui(parser: argparse.ArgumentParser, *, demo: bool) -> int:
    """The bare ``kctool``: the workbench window (Qt imported here, never at CLI start)."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
                                                 or os.environ.get("QT_QPA_PLATFORM")):
        # Qt would abort the process with a plugin message; say what is wrong instead
        print("kctool: no display to open the workbench on (DISPLAY is not set). Run it on a desktop, "
              "over ssh -X, or under xvfb-run; the sub-commands (kctool --help) work without one.",
              file=sys.stderr)
        return 2
    try:
        from kctool.ui.app import run
    except ImportError as exc:  # a CLI-only install without PySide6
        print(f"kctool: the GUI is not available ({exc}); sub-commands still work:", file=sys.stderr)
        parser.print_help()
        return 2
    return run(["kctool", "--demo"] if demo else ["kctool"])
