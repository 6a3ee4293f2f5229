"""Atomic file writes: a reader (or the next start after a crash) sees the old file or the new
one, never a part of one. Every file kctool writes goes through here.

    atomic_write_text(path, text)                      # presets, task / order JSON, reports
    atomic_write_bytes(path, data)                     # maps
    with atomic_open(path, "w", encoding="utf-8-sig", newline="") as f:
        csv.writer(f).writerows(rows)                  # CSV exports, written as a stream
    clean_leftovers(folder)                            # at start: temp files a kill left behind

How: the data goes to a temp file in the same folder (``.<name>.<random>.kctool-tmp``, so the
rename never crosses a file system), is flushed and fsynced, takes the mode the old file had
(or what a plain ``open()`` would give a new one), then replaces the target with `os.replace`;
the folder is fsynced so the rename itself survives a power cut (POSIX). On Windows a replace
fails with `PermissionError` while another process (an editor, a virus scanner, Explorer's
preview) holds the target open; that is retried for about a second before giving up. Any
failure removes the temp file and leaves the old file as it was.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import time
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

#: every temp file ends so; `clean_leftovers` removes only these
TEMP_SUFFIX = ".kctool-tmp"
#: leftovers younger than this may belong to a save running in another kctool: kept
STALE_SECONDS = 60.0
#: Windows refuses to replace a file another process holds open (retried, see `_replace`)
_WINDOWS = os.name == "nt"
_REPLACE_DELAYS = (0.01, 0.02, 0.05, 0.1, 0.1, 0.2, 0.2, 0.3)
#: told the folder of every save before its temp file is made (the GUI remembers the folders,
#: so its next start cleans what a kill left there: kctool.ui.startup_files); must not raise
save_listeners: list[Any] = []


def temp_path_for(path: Path) -> Path:
    return path.with_name(f".{path.name}.{secrets.token_hex(4)}{TEMP_SUFFIX}")


def _mode_for(path: Path) -> int | None:
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        return None  # a new file: the 0o666 we create it with, less the umask


def _replace(tmp: Path, path: Path) -> None:
    for delay in (*_REPLACE_DELAYS, None):
        try:
            os.replace(tmp, path)
            return
        except PermissionError:
            if delay is None or not _WINDOWS:
                raise
            time.sleep(delay)


def _fsync_folder(folder: Path) -> None:
    if not hasattr(os, "O_DIRECTORY"):
        return  # Windows: NTFS journals the rename; there is no directory handle to sync
    try:
        fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike[str], mode: str = "wb", **open_kw: Any) -> Iterator[IO[Any]]:
    """A file object for writing `path` atomically: the target is replaced only when the block
    ends without an exception. `mode` is "w" (text; `encoding`, `newline` as for `open`) or "wb".
    """
    if mode not in ("w", "wb"):
        raise ValueError(f"atomic_open writes whole files: mode 'w' or 'wb', not {mode!r}")
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    for listener in list(save_listeners):
        with contextlib.suppress(Exception):
            listener(target.parent)
    _clean_siblings(target)
    keep = _mode_for(target)
    tmp = temp_path_for(target)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0), 0o666)
    try:
        with os.fdopen(fd, mode, **open_kw) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        if keep is not None:
            os.chmod(tmp, keep)
        _replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    _fsync_folder(target.parent)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    with atomic_open(path, "wb") as f:
        f.write(data)


def atomic_write_text(path: str | os.PathLike[str], text: str, *, encoding: str = "utf-8",
                      newline: str | None = "\n") -> None:
    """`text` as `encoding` (``"utf-8-sig"`` for files Excel opens); ``\\n`` line ends unless
    `newline` says otherwise (None: the platform's)."""
    with atomic_open(path, "w", encoding=encoding, newline=newline) as f:
        f.write(text)


def _clean_siblings(target: Path) -> None:
    """Stale temp files of earlier, interrupted saves of this very file."""
    now = time.time()
    for p in target.parent.glob(f".{_glob_escape(target.name)}.*{TEMP_SUFFIX}"):
        with contextlib.suppress(OSError):
            if now - p.stat().st_mtime >= STALE_SECONDS:
                p.unlink()


def _glob_escape(name: str) -> str:
    return "".join(f"[{c}]" if c in "*?[]" else c for c in name)


def is_leftover(path: Path) -> bool:
    return path.name.startswith(".") and path.name.endswith(TEMP_SUFFIX)


def clean_leftovers(folder: str | os.PathLike[str], *, recursive: bool = True,
                    older_than: float = STALE_SECONDS, now: float | None = None) -> list[Path]:
    """Remove the temp files interrupted saves left in `folder` (and below it); returns them.

    Only kctool's own temp files (``.*.kctool-tmp``) older than `older_than` seconds are
    touched; nothing else in the folder is. A folder that does not exist has none.
    """
    root = Path(folder)
    if not root.is_dir():
        return []
    now = time.time() if now is None else now
    found = root.rglob("*" + TEMP_SUFFIX) if recursive else root.glob("*" + TEMP_SUFFIX)
    removed = []
    for p in found:
        try:
            if not is_leftover(p) or not p.is_file() or now - p.stat().st_mtime < older_than:
                continue
            p.unlink()
            removed.append(p)
        except OSError:
            continue  # gone already, or not ours to remove: the next start tries again
    return removed


# -- reading ------------------------------------------------------------------------------------

#: files kctool reads at start are small; a bigger one is refused before it is read
MAX_JSON_BYTES = 16 * 1024 * 1024
#: deeper nesting than any file kctool writes (a preset body nests about 6 deep)
MAX_JSON_DEPTH = 64

_BOMS = ((b"\xef\xbb\xbf", "utf-8"), (b"\xff\xfe\x00\x00", "utf-32-le"), (b"\x00\x00\xfe\xff", "utf-32-be"),
         (b"\xff\xfe", "utf-16-le"), (b"\xfe\xff", "utf-16-be"))


def decode_text(data: bytes, *, path: str | None = None) -> str:
    """UTF-8 text (a byte-order mark, UTF-8/16/32, is honoured and dropped); else InputFileError."""
    from kctool.errors import InputFileError

    encoding, skip = "utf-8", 0
    for bom, enc in _BOMS:
        if data.startswith(bom):
            encoding, skip = enc, len(bom)
            break
    try:
        return data[skip:].decode(encoding)
    except UnicodeDecodeError as exc:  # the offset in the file, its byte-order mark counted
        at = exc.start + skip
        raise InputFileError(f"not {encoding.upper()} text (byte {at} is 0x{data[at]:02X}); "
                             "save it as UTF-8", path=path) from None


def _depth_exceeds(value: Any, limit: int) -> bool:
    stack = [(value, 1)]
    while stack:
        v, d = stack.pop()
        if isinstance(v, (dict, list)):
            if d > limit:
                return True
            stack.extend((x, d + 1) for x in (v.values() if isinstance(v, dict) else v))
    return False


def loads_json(text: str, *, path: str | None = None, max_depth: int = MAX_JSON_DEPTH) -> Any:
    """`json.loads` that raises only InputFileError: bad syntax (with its line), nesting deeper
    than `max_depth`, numbers Python refuses (integers of thousands of digits)."""
    import json

    from kctool.errors import InputFileError

    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputFileError(f"not JSON: {exc.msg} (column {exc.colno})", path=path, line=exc.lineno) from None
    except RecursionError:
        raise InputFileError(f"not a kctool file: JSON nested deeper than {max_depth} levels", path=path) from None
    except ValueError:  # "Exceeds the limit (4300 digits) for integer string conversion"
        raise InputFileError("not usable JSON: a number with thousands of digits", path=path) from None
    if _depth_exceeds(value, max_depth):
        raise InputFileError(f"not a kctool file: JSON nested deeper than {max_depth} levels", path=path)
    return value


def read_json(path: str | os.PathLike[str], *, max_bytes: int = MAX_JSON_BYTES,
              max_depth: int = MAX_JSON_DEPTH) -> Any:
    """The JSON value of a file, or InputFileError naming the file (and line) — never another
    exception, whatever the file holds: unreadable, too big, not text, not JSON, too deep."""
    from kctool.errors import InputFileError

    where = str(path)
    try:
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise InputFileError(f"cannot read: {exc.strerror or exc}", path=where) from None
    if len(data) > max_bytes:
        raise InputFileError(f"larger than {max_bytes // (1024 * 1024)} MB; not a kctool file", path=where)
    if not data.strip():
        raise InputFileError("the file is empty", path=where)
    return loads_json(decode_text(data, path=where), path=where, max_depth=max_depth)
