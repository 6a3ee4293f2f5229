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

from kctool.errors import KctoolError

#: Sub-command modules, in the order their commands appear in ``kctool --help``.
COMMAND_MODULES = (
    "kctool.cli.protocol_cmds",
    "kctool.cli.session_cmds",
    "kctool.cli.sim_cmd",
    "kctool.cli.map_cmds",
    "kctool.cli.run_cmd",
    "kctool.cli.capture_cmds",
    "kctool.cli.support_cmd",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="kctool",
        description="Test and commissioning tool for Kecong MRC vehicle controllers (UDP 2.0). "
                    "A bare `kctool` (no command) opens the GUI workbench; `kctool --demo` opens it "
                    "on the built-in simulator. The commands below work without a display.",
        epilog="`kctool COMMAND --help` describes each command. Logs: " + _log_dir_text() + ".",
    )
    parser.add_argument("--version", action=_VersionAction,
                        help="print the kctool, PySide6/Qt and Python versions and exit")
    parser.add_argument("--demo", action="store_true",
                        help="open the GUI with the built-in simulator running on the demo site")
    parser.add_argument("--self-test", action="store_true",
                        help="with the GUI: open the window, wait for its first paint, print what "
                             "loaded (map, translations, simulator) and exit (0: all there); "
                             "checks an installation")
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


class _VersionAction(argparse.Action):
    def __init__(self, option_strings, dest, **kwargs) -> None:
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        from kctool.support.versions import version_text

        print(version_text())
        parser.exit()


def _log_dir_text() -> str:
    try:
        from kctool.support.paths import log_dir

        return str(log_dir())
    except Exception:  # noqa: BLE001 - help text must never fail
        return "the user log folder"


def main(argv: Sequence[str] | None = None) -> int:
    from kctool.support.logs import ensure_std_streams, setup_logging

    ensure_std_streams()
    parser = build_parser()
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        return _gui(parser, demo=args.demo, self_test=args.self_test)
    setup_logging(console_level=_console_level(args))
    try:
        return int(func(args) or 0)
    except KctoolError as exc:
        print(f"kctool: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


def _console_level(args: argparse.Namespace) -> int:
    """-v: INFO (every accepted request, every reply's exec code), -vv: DEBUG; else warnings."""
    import logging

    v = getattr(args, "verbose", 0) or 0
    return logging.WARNING - 10 * min(int(v), 2)


def _gui(parser: argparse.ArgumentParser, *, demo: bool, self_test: bool = False) -> int:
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
    return run(["kctool"] + (["--demo"] if demo else []) + (["--self-test"] if self_test else []))
