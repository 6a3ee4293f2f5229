"""The map's notes (pick notes, the map status line, load reports) kept as records, so that a
status line shows them again in a new language instead of keeping the English (issue 13 §7).

The map's catalogue entries format positionally (``"Loading {0}…"``, ``"{0}: {1} points, …"``),
as they were written for ``self.tr(...).format(...)``; `note` keeps such an entry with its
arguments as a `Msg`, rendered through Qt's translator each time it is shown::

    panel.on_message(note("MapPanel", QT_TRANSLATE_NOOP("MapPanel", "Loading {0}…"), name))

Mark the source with ``QT_TRANSLATE_NOOP`` at the call, so lupdate files it under the context.
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QCoreApplication

from kctool.ui.live_text import Msg, render


def note(context: str, source: str, *args: Any) -> Msg:
    """`source` (a catalogue entry of `context`) formatted with `args`, in the language current
    whenever it is rendered; an argument may itself be a `Msg`. A translation whose placeholders
    do not fit never loses the line: the English is shown instead."""

    def text() -> str:
        values = [render(a) if isinstance(a, Msg) else a for a in args]
        translated = QCoreApplication.translate(context, source)
        try:
            return translated.format(*values)
        except (IndexError, KeyError, ValueError):
            return source.format(*values)

    return Msg(None, "{text}", text=text)


__all__ = ["note"]
