"""Saved request forms ("presets"), one readable JSON file each, grouped in folders (sites).

No Qt here: the GUI's presets dock, the CLI and tests use the same store.
"""

from kctool.presets.store import FORMAT_VERSION, Preset, PresetStore, default_root
from kctool.presets.validate import Dropped, Resolved, body_from_json, body_to_json, resolve

__all__ = ["FORMAT_VERSION", "Dropped", "Preset", "PresetStore", "default_root", "Resolved", "resolve",
           "body_from_json", "body_to_json"]
