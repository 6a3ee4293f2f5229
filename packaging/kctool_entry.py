"""Entry point of the frozen build: both executables run this (`kctool`: the GUI, windowed on
Windows; `kctool-cli`: the console one). A bare `kctool-cli` prints the help instead of opening
the GUI; everything else is `kctool.cli.main`."""

import os
import sys


def _run() -> int:
    from kctool.support.logs import ensure_std_streams

    ensure_std_streams()  # windowed builds start with sys.stdout/sys.stderr = None
    from kctool.cli import main

    exe = os.path.splitext(os.path.basename(sys.executable))[0].lower()
    args = sys.argv[1:]
    if exe.endswith("-cli") and not args:
        args = ["--help"]
    return main(args)


if __name__ == "__main__":
    sys.exit(_run())
