"""The preset store: folders (one per site) of JSON files, one preset per file.

Layout on disk::

    <root>/                     platformdirs.user_data_dir("kctool")/presets by default
        Unsorted presets.json   presets outside any folder
        Site A/
            go to 12.json
            long task.json

A file (sorted keys, indent 2, UTF-8, bytes as hex — it diffs cleanly)::

    {"body": {...}, "command": {"code": 22, "hex": "0x16", "key": "navigate"},
     "created": "2024-05-01T08:00:00+00:00", "format": "kctool-preset", "format_version": 1,
     "modified": "...", "name": "go to 12", "note": "..."}

Writes are atomic (temporary file in the same folder, fsync, `os.replace`): a crash mid-save
leaves the old file or the new one, never half a file. The preset's name lives inside the
file; the file name is a safe spelling of it.

A task preset (format version 2) holds a whole task instead of one command's body: ``"task"``
is the task file's JSON (``kctool-task`` with its ``kind``, or ``kctool-order`` for 0xAE), and
``"command"`` names the task's command for the list. Command presets are still written as
version 1, so files that never held a task do not change.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from kctool.errors import InputFileError
from kctool.fileio import atomic_write_text, clean_leftovers, read_json
from kctool.protocol.jsonify import plain
from kctool.protocol.registry import Command

FORMAT = "kctool-preset"
FORMAT_VERSION = 2
#: the version a command preset (no task) is written as; readers before tasks read it
COMMAND_VERSION = 1
SUFFIX = ".json"
_UNSAFE = re.compile(r'[\\/:*?"<>|\x00-\x1f]')
_RESERVED = {"con", "prn", "aux", "nul", *(f"com{i}" for i in range(1, 10)), *(f"lpt{i}" for i in range(1, 10))}


def default_root() -> Path:
    """The user data folder's presets (beside the executable in portable mode)."""
    from kctool.support.paths import presets_dir

    return presets_dir()


def now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def safe_name(name: str) -> str:
    """A file or folder name for `name` that every platform accepts."""
    s = _UNSAFE.sub("_", name).strip().strip(".")
    if not s:
        s = "_"
    if s.lower().split(".")[0] in _RESERVED:
        s = "_" + s
    return s[:120]


@dataclass
class Preset:
    name: str
    folder: str  # "" for presets outside any folder
    command_key: str
    command_code: int
    body: dict[str, Any]  # JSON form: bytes as hex text
    note: str = ""
    created: str = ""
    modified: str = ""
    path: Path | None = field(default=None, compare=False)
    #: a task preset: the task's JSON dict (kctool-task with its kind, or kctool-order); else None
    task: dict[str, Any] | None = None

    @property
    def is_task(self) -> bool:
        return self.task is not None

    def to_json(self) -> dict[str, Any]:
        d = {
            "format": FORMAT, "format_version": COMMAND_VERSION if self.task is None else FORMAT_VERSION,
            "name": self.name,
            "command": {"key": self.command_key, "code": self.command_code, "hex": f"0x{self.command_code:02X}"},
            "body": self.body, "note": self.note, "created": self.created, "modified": self.modified,
        }
        if self.task is not None:
            d["task"] = self.task
        return d

    @classmethod
    def from_json(cls, data: Any, *, folder: str = "", path: Path | None = None) -> "Preset":
        where = str(path) if path else None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise InputFileError("not a kctool preset (no \"format\": \"kctool-preset\")", path=where)
        version = data.get("format_version")
        if not isinstance(version, int) or version > FORMAT_VERSION:
            raise InputFileError(f"preset format version {version!r}; this kctool reads up to {FORMAT_VERSION}",
                                 path=where)
        data = migrate(data)
        cmd = data.get("command") or {}
        if not isinstance(cmd, dict):
            raise InputFileError(f"\"command\" must be an object with its \"key\" and \"code\", not {cmd!r:.40}",
                                 path=where)
        name = data.get("name")
        if not isinstance(name, str) or not name.strip():
            name = path.stem if path else "unnamed"
        body = data.get("body") or {}
        if not isinstance(body, dict):
            raise InputFileError("\"body\" must be an object of fields", path=where)
        task = data.get("task")
        if task is not None and not (isinstance(task, dict) and isinstance(task.get("format"), str)):
            raise InputFileError("\"task\" must be a task object (with its \"format\")", path=where)
        code = cmd.get("code")
        code = code if isinstance(code, int) and not isinstance(code, bool) and 0 <= code <= 0xFF else -1
        key = cmd.get("key")
        if code == -1 and not (isinstance(key, str) and key) and task is None:
            raise InputFileError("\"command\" names no command (a \"key\" or a \"code\" 0..255)", path=where)
        return cls(name=name, folder=folder, command_key=key if isinstance(key, str) else "",
                   command_code=code, body=body,
                   note=str(data.get("note") or ""), created=str(data.get("created") or ""),
                   modified=str(data.get("modified") or ""), path=path, task=task)


def migrate(data: dict) -> dict:
    """Bring an older format version up to `FORMAT_VERSION`: version 1 (command presets) reads
    as version 2 without a task."""
    return data


def task_command(task: dict) -> Command | None:
    """The command a task dict stands for: its kind (kctool-task) or 0xAE (kctool-order)."""
    from kctool.protocol import REGISTRY

    if task.get("format") == "kctool-order":
        code: Any = 0xAE
    else:
        try:
            code = int(str(task.get("kind", "")), 0)
        except ValueError:
            return None
    return REGISTRY.get(code)


def dumps(data: Any) -> str:
    return json.dumps(data, sort_keys=True, indent=2, ensure_ascii=False) + "\n"


def atomic_write(path: Path, text: str) -> None:
    """Write `text` to `path` so that readers see the old or the new content, never a mix
    (`kctool.fileio.atomic_write_text`)."""
    atomic_write_text(path, text)


def read_preset(path: Path, folder: str = "") -> Preset:
    """The preset in `path`, or InputFileError naming the file and what is wrong — never another
    exception, whatever the file holds (tests/robustness/test_hostile_files.py)."""
    return Preset.from_json(read_json(path), folder=folder, path=path)


class PresetExists(InputFileError):
    """A preset or folder of that name is already there."""


class PresetStore:
    """Presets under `root` (created on first write). Every method raises `InputFileError` (or
    its `PresetExists`) with a sentence for the user; none leaves a half-written file."""

    def __init__(self, root: Path | str | None = None) -> None:
        self.root = Path(root) if root is not None else default_root()
        #: temp files of saves a crash interrupted, removed when the store opened (at start)
        self.leftovers_removed: list[Path] = clean_leftovers(self.root)

    # folders --------------------------------------------------------------------------------

    def folder_path(self, folder: str) -> Path:
        return self.root / safe_name(folder) if folder else self.root

    def folders(self) -> list[str]:
        if not self.root.is_dir():
            return []
        return sorted((p.name for p in self.root.iterdir() if p.is_dir() and not p.name.startswith(".")),
                      key=str.casefold)

    def create_folder(self, name: str) -> str:
        name = safe_name(name)
        p = self.root / name
        if p.exists():
            raise PresetExists(f"a folder named {name!r} exists already", path=str(p))
        p.mkdir(parents=True)
        return name

    def rename_folder(self, old: str, new: str) -> str:
        new = safe_name(new)
        src, dst = self.folder_path(old), self.root / new
        if dst.exists():
            raise PresetExists(f"a folder named {new!r} exists already", path=str(dst))
        os.replace(src, dst)
        return new

    def delete_folder(self, name: str, *, recursive: bool = False) -> None:
        if not name:
            raise InputFileError("the top level is not a folder to delete")
        p = self.folder_path(name)
        if recursive:
            shutil.rmtree(p)
        else:
            try:
                p.rmdir()
            except OSError:
                raise InputFileError(f"folder {name!r} is not empty", path=str(p)) from None

    # presets --------------------------------------------------------------------------------

    def scan(self) -> tuple[list[Preset], list[InputFileError]]:
        """Every readable preset, and an error for each file that is not one."""
        presets: list[Preset] = []
        problems: list[InputFileError] = []
        for folder in ["", *self.folders()]:
            d = self.folder_path(folder)
            if not d.is_dir():
                continue
            for path in sorted(d.glob("*" + SUFFIX)):
                if path.name.startswith("."):
                    continue
                try:
                    presets.append(read_preset(path, folder))
                except InputFileError as exc:
                    problems.append(exc)
        presets.sort(key=lambda p: (p.folder.casefold(), p.name.casefold()))
        return presets, problems

    def list(self, folder: str | None = None) -> list[Preset]:
        presets, _ = self.scan()
        return [p for p in presets if folder is None or p.folder == folder]

    def path_for(self, folder: str, name: str) -> Path:
        return self.folder_path(folder) / (safe_name(name) + SUFFIX)

    def get(self, folder: str, name: str) -> Preset:
        return read_preset(self.path_for(folder, name), folder)

    def exists(self, folder: str, name: str) -> bool:
        return self.path_for(folder, name).exists()

    def save(self, preset: Preset, *, overwrite: bool = False) -> Preset:
        """Write `preset` to its folder under its name; returns it with `path` and `modified` set."""
        path = self.path_for(preset.folder, preset.name)
        if path.exists() and not overwrite and path != preset.path:
            raise PresetExists(f"a preset named {preset.name!r} exists already", path=str(path))
        stamp = now_iso()
        saved = replace(preset, created=preset.created or stamp, modified=stamp, path=path)
        atomic_write(path, dumps(saved.to_json()))
        return saved

    def create(self, folder: str, name: str, command: Command, body: dict, note: str = "", *,
               overwrite: bool = False) -> Preset:
        name, created = self._name_and_created(folder, name, overwrite)
        preset = Preset(name, folder, command.key, command.code, plain(body), note, created)
        return self.save(preset, overwrite=overwrite)

    def _name_and_created(self, folder: str, name: str, overwrite: bool) -> tuple[str, str]:
        """The cleaned name, and the creation time a replaced preset keeps."""
        name = name.strip()
        if not name:
            raise InputFileError("a preset needs a name")
        created = ""
        if overwrite and self.exists(folder, name):
            try:
                created = self.get(folder, name).created
            except InputFileError:
                pass
        return name, created

    def create_task(self, folder: str, name: str, task: dict, note: str = "", *,
                    overwrite: bool = False) -> Preset:
        """A task preset: `task` is the task's JSON dict (`task_to_dict` / `order_to_dict`)."""
        if not isinstance(task, dict) or not isinstance(task.get("format"), str):
            raise InputFileError("not a task to save (no \"format\")")
        name, created = self._name_and_created(folder, name, overwrite)
        cmd = task_command(task)
        preset = Preset(name, folder, cmd.key if cmd else "", cmd.code if cmd else -1, {}, note, created,
                        task=json.loads(json.dumps(task)))
        return self.save(preset, overwrite=overwrite)

    def rename(self, preset: Preset, new_name: str) -> Preset:
        new_name = new_name.strip()
        if not new_name:
            raise InputFileError("a preset needs a name")
        old_path = preset.path or self.path_for(preset.folder, preset.name)
        new_path = self.path_for(preset.folder, new_name)
        if new_path.exists() and new_path != old_path:
            raise PresetExists(f"a preset named {new_name!r} exists already", path=str(new_path))
        renamed = self.save(replace(preset, name=new_name, path=new_path), overwrite=True)
        if old_path != new_path and old_path.exists():
            old_path.unlink()
        return renamed

    def move(self, preset: Preset, folder: str) -> Preset:
        if folder == preset.folder:
            return preset
        old_path = preset.path or self.path_for(preset.folder, preset.name)
        moved = self.save(replace(preset, folder=folder, path=None))
        old_path.unlink(missing_ok=True)
        return moved

    def unique_name(self, folder: str, name: str) -> str:
        if not self.exists(folder, name):
            return name
        n = 2
        while self.exists(folder, f"{name} ({n})"):
            n += 1
        return f"{name} ({n})"

    def duplicate(self, preset: Preset, new_name: str | None = None) -> Preset:
        name = new_name or self.unique_name(preset.folder, preset.name)
        return self.save(replace(preset, name=name, created="", path=None))

    def delete(self, preset: Preset) -> None:
        path = preset.path or self.path_for(preset.folder, preset.name)
        try:
            path.unlink()
        except FileNotFoundError:
            pass
        except OSError as exc:
            raise InputFileError(f"cannot delete: {exc.strerror}", path=str(path)) from None

    # exchange -------------------------------------------------------------------------------

    def export(self, preset: Preset, dest: Path | str) -> Path:
        dest = Path(dest)
        atomic_write(dest, dumps(preset.to_json()))
        return dest

    def import_file(self, src: Path | str, folder: str = "") -> Preset:
        """Copy a preset file into `folder`; a name in use gets a " (2)" suffix."""
        preset = read_preset(Path(src), folder)
        preset = replace(preset, folder=folder, name=self.unique_name(folder, preset.name), path=None)
        return self.save(preset)
