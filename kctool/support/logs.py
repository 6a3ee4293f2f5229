"""The rotating log file, faulthandler, and frozen-app safe standard streams.

`setup_logging()` is called once at start by the GUI and the CLI: a `RotatingFileHandler` in
the user log folder (`paths.log_dir()`, 4 MiB × 11 files) at DEBUG level — the session's
exchanges (logger ``kctool.session``) and every warning and error — plus, when asked, a console
handler on stderr at the level of ``-v``/``-vv``. `faulthandler` writes a hard crash's Python
stacks to ``faults.log`` in the same folder (a windowed build has no stderr to write them to).

A log folder that cannot be created never stops the tool: logging then goes to the console
only, and `log_file()` returns None.
"""

from __future__ import annotations

import faulthandler
import logging
import logging.handlers
import os
import sys
from pathlib import Path

from kctool.support import paths

LOG_NAME = "kctool.log"
FAULT_NAME = "faults.log"
#: a 20 Hz poll logs ~20 KB/s (two lines of hex per exchange): 4 MiB × 11 files keep the last
#: ~35 minutes of such a session, an hour or more of clicking through commands
MAX_BYTES = 4 * 1024 * 1024
BACKUPS = 10
FORMAT = "%(asctime)s %(name)s %(levelname)s %(message)s"

_state: dict[str, object] = {}


def ensure_std_streams() -> None:
    """A windowed (frozen) app has ``sys.stdout``/``sys.stderr`` = None: give them a sink so a
    ``print`` or a logging handler never raises."""
    for name in ("stdout", "stderr"):
        if getattr(sys, name) is None:
            setattr(sys, name, open(os.devnull, "w", encoding="utf-8"))  # noqa: SIM115 - lives as long as the process


def log_file() -> Path | None:
    """The current log file, when file logging is set up."""
    handler = _state.get("file")
    return Path(handler.baseFilename) if isinstance(handler, logging.FileHandler) else None


def log_files() -> list[Path]:
    """The log files in the log folder, newest first (the current one, then its backups)."""
    folder = paths.log_dir()
    if not folder.is_dir():
        return []
    return sorted((p for p in folder.glob(LOG_NAME + "*") if p.is_file()),
                  key=lambda p: p.stat().st_mtime, reverse=True)


def setup_logging(console_level: int | None = None, *, file: bool = True) -> Path | None:
    """Set up logging once (a second call only changes the console level). Returns the log file."""
    ensure_std_streams()
    root = logging.getLogger()
    _state.setdefault("root_level", root.level)
    root.setLevel(logging.DEBUG)
    console = _state.get("console")
    if console_level is not None:
        if not isinstance(console, logging.Handler):
            console = logging.StreamHandler(sys.stderr)
            console.setFormatter(logging.Formatter(FORMAT))
            root.addHandler(console)
            _state["console"] = console
        console.setLevel(console_level)
    if file and "file" not in _state:
        _state["file"] = None
        folder = paths.log_dir()
        try:
            folder.mkdir(parents=True, exist_ok=True)
            handler = logging.handlers.RotatingFileHandler(folder / LOG_NAME, maxBytes=MAX_BYTES,
                                                           backupCount=BACKUPS, encoding="utf-8", delay=True)
        except OSError as exc:
            logging.getLogger(__name__).warning("no log file (%s): %s", folder, exc)
        else:
            handler.setLevel(logging.DEBUG)
            handler.setFormatter(logging.Formatter(FORMAT))
            root.addHandler(handler)
            _state["file"] = handler
            _enable_faulthandler(folder / FAULT_NAME)
    return log_file()


def _enable_faulthandler(path: Path) -> None:
    try:
        stream = open(path, "a", encoding="utf-8")  # noqa: SIM115 - faulthandler needs it open
    except OSError:
        stream = sys.stderr if hasattr(sys.stderr, "fileno") else None
    _state["faults_before"] = faulthandler.is_enabled()
    try:
        if stream is not None:
            faulthandler.enable(file=stream, all_threads=True)
            _state["faults"] = stream
    except (OSError, ValueError, AttributeError):  # stderr without a file descriptor
        pass


def is_set_up() -> bool:
    return bool(_state)


def reset_for_tests() -> None:
    """Remove the handlers this module added and restore the root level (tests set up logging
    in a temporary folder; an in-process `kctool.cli.main` call sets it up too)."""
    root = logging.getLogger()
    if "root_level" in _state:
        root.setLevel(_state.pop("root_level"))
    for key in ("console", "file"):
        handler = _state.pop(key, None)
        if isinstance(handler, logging.Handler):
            root.removeHandler(handler)
            handler.close()
    stream = _state.pop("faults", None)
    if stream is not None and stream not in (sys.stderr, sys.__stderr__):
        faulthandler.disable()
        stream.close()
    if _state.pop("faults_before", False) and sys.__stderr__ is not None:
        faulthandler.enable(file=sys.__stderr__, all_threads=True)  # as it was (pytest turns it on)
