"""The support bundle: one zip an engineer can mail home.

Contents: ``versions.json`` (kctool, build, Python, PySide6/Qt, libraries), ``settings.ini``
with every authorisation code masked, the last log files (``logs/``), the traffic log of this
run as CSV (``traffic.csv``, when the caller has one), the opened map's name and SHA-256
(``map.json``) and ``manifest.json`` saying what is in it and what was left out and why.
Written atomically (`kctool.fileio.atomic_open`).
"""

from __future__ import annotations

import hashlib
import json
import re
import zipfile
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from kctool.fileio import atomic_open
from kctool.support import logs, paths
from kctool.support.versions import version_info

MASK = "********"
#: 16-byte authorisation codes as they appear in settings: 32 hex digits, optionally spaced
_AUTH_HEX = re.compile(r"(?<![0-9A-Fa-f])(?:[0-9A-Fa-f]{2}[ :-]?){15}[0-9A-Fa-f]{2}(?![0-9A-Fa-f])")
_AUTH_KEY = re.compile(r"(auth[_ ]?code|auth)(\\?\"\s*:\s*\\?\")([^\"\\]*)", re.IGNORECASE)
MAX_LOG_FILES = 3


def mask_secrets(text: str) -> str:
    """Settings text with authorisation codes replaced by ``********`` — both by key
    (``"auth_code": "…"``, also inside JSON stored as an INI string) and any 16-byte hex run."""
    text = _AUTH_KEY.sub(lambda m: m.group(1) + m.group(2) + MASK, text)
    return _AUTH_HEX.sub(MASK, text)


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


@dataclass
class BundleInput:
    settings_file: Path | None = None
    log_files: list[Path] | None = None
    traffic_csv: str | None = None
    map_path: Path | None = None
    map_name: str | None = None
    extra: dict = field(default_factory=dict)

    @classmethod
    def defaults(cls) -> BundleInput:
        return cls(settings_file=paths.settings_file(), log_files=logs.log_files())


def build_bundle(out: Path | str, given: BundleInput | None = None) -> Path:
    """Write the bundle to ``out`` and return its path."""
    given = given or BundleInput.defaults()
    out = Path(out)
    manifest: dict = {"created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
                      "contents": {}, "left_out": {}}
    entries: dict[str, bytes] = {}

    def add(name: str, data: bytes, what: str) -> None:
        entries[name] = data
        manifest["contents"][name] = what

    add("versions.json", _json(version_info() | given.extra), "kctool, Python, PySide6/Qt and library versions")
    _add_settings(given.settings_file, add, manifest)
    _add_logs(given.log_files, add, manifest)
    if given.traffic_csv is not None:
        add("traffic.csv", given.traffic_csv.encode("utf-8"), "traffic log of this run")
    else:
        manifest["left_out"]["traffic.csv"] = "no traffic log in this run (the GUI's Help menu adds it)"
    _add_map(given, add, manifest)
    entries["manifest.json"] = _json(manifest)
    _write_zip_atomically(out, entries)
    return out


def _add_settings(path: Path | None, add, manifest: dict) -> None:
    if path is None or not path.is_file():
        manifest["left_out"]["settings.ini"] = f"no settings file ({path})"
        return
    text = path.read_bytes().decode("utf-8", errors="replace")
    add("settings.ini", mask_secrets(text).encode("utf-8"), f"settings ({path.name}), auth codes masked")


def _add_logs(files: list[Path] | None, add, manifest: dict) -> None:
    chosen = [p for p in (files or []) if p.is_file()][:MAX_LOG_FILES]
    if not chosen:
        manifest["left_out"]["logs/"] = f"no log files in {paths.log_dir()}"
    for p in chosen:
        add(f"logs/{p.name}", mask_secrets(p.read_bytes().decode("utf-8", errors="replace")).encode("utf-8"),
            "log file")


def _add_map(given: BundleInput, add, manifest: dict) -> None:
    if given.map_path is None:
        manifest["left_out"]["map.json"] = "no map opened"
        return
    info = {"name": given.map_name or given.map_path.stem, "file": given.map_path.name}
    try:
        info |= {"sha256": file_sha256(given.map_path), "bytes": given.map_path.stat().st_size}
    except OSError as exc:
        info["error"] = f"cannot read: {exc.strerror}"
    add("map.json", _json(info), "the opened map's name and checksum")


def _json(data) -> bytes:
    return (json.dumps(data, ensure_ascii=False, indent=2, default=str) + "\n").encode("utf-8")


def _write_zip_atomically(out: Path, entries: dict[str, bytes]) -> None:
    with atomic_open(out, "wb") as f, zipfile.ZipFile(f, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for name, data in entries.items():
            z.writestr(name, data)
