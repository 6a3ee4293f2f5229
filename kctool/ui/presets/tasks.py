"""Task presets between the Presets dock and the Tasks dock.

`attach_task_presets(window, panel, task_dock, editors)` gives every task editor a
Save as preset… (the Presets dock's name/folder/note dialog, `PresetsPanel.ask_save_task`) and
opens an activated task preset in the editor that takes its kind: the Tasks dock is shown on
that editor's tab with the task loaded.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP

from kctool.presets import Preset
from kctool.ui.live_text import Msg
from kctool.ui.presets.dock import PresetsPanel

ORDER_FORMAT = "kctool-order"


def editor_for(task: dict, editors: Sequence[Any]) -> Any | None:
    """The editor that takes `task` (a task preset's dict): the order editor for kctool-order,
    else the one whose `kinds` holds the task's kind."""
    if task.get("format") == ORDER_FORMAT:
        return next((e for e in editors if not hasattr(e, "kinds")), None)
    try:
        code = int(str(task.get("kind", "")), 0)
    except ValueError:
        return None
    return next((e for e in editors if any(int(k) == code for k in getattr(e, "kinds", ()))), None)


def show_editor(window: Any, task_dock: Any, editor: Any) -> None:
    """Raise the Tasks dock on `editor`'s tab."""
    tabs = task_dock.tabs
    for i in range(tabs.count()):
        page = tabs.widget(i)
        if page is editor or getattr(page, "widget", lambda: None)() is editor:
            tabs.setCurrentIndex(i)
    dock = getattr(window, "docks", {}).get("tasks")
    if dock is not None:
        dock.show()
        dock.raise_()


def open_task_preset(window: Any, panel: PresetsPanel, task_dock: Any, editors: Sequence[Any],
                     preset: Preset) -> bool:
    task = preset.task or {}
    editor = editor_for(task, editors)
    if editor is None:
        panel.message.emit(Msg("PresetsPanel", QT_TRANSLATE_NOOP("PresetsPanel", "No task editor takes the preset “{name}”"),
            name=preset.name))
        return False
    show_editor(window, task_dock, editor)
    if not editor.load_task_dict(task, source=f"preset “{preset.name}”"):
        return False
    panel.message.emit(Msg("PresetsPanel", QT_TRANSLATE_NOOP("PresetsPanel", "Loaded task preset “{name}”"),
        name=preset.name))
    return True


def attach_task_presets(window: Any, panel: PresetsPanel, task_dock: Any, editors: Sequence[Any]) -> None:
    editors = list(editors)
    for ed in editors:
        ed.set_preset_saver(lambda task, name, ed=ed: panel.ask_save_task(task, name, ed))
    panel.task_preset_activated.connect(
        lambda preset: open_task_preset(window, panel, task_dock, editors, preset))
    task_dock.task_presets = editors  # for tests and later wiring
