"""Button and label texts of the task editors, in one Qt translation context.

Some of these reach `tr()` as variables (the editors build button rows in loops), so each is
marked below for lupdate; literal `tr("…")` calls elsewhere in the task editors are filed by
lupdate under the empty context, which `tr()` consults second.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

CONTEXT = "TaskEditor"

#: texts used through variables; the marks make lupdate extract them
MARKED = (
    QT_TRANSLATE_NOOP("TaskEditor", "Store segment (存入任务段参数)"),  # the vendor tool's name, for finding it
    QT_TRANSLATE_NOOP("TaskEditor", "Update"),
    QT_TRANSLATE_NOOP("TaskEditor", "Delete"),
    QT_TRANSLATE_NOOP("TaskEditor", "Up"),
    QT_TRANSLATE_NOOP("TaskEditor", "Down"),
    QT_TRANSLATE_NOOP("TaskEditor", "Duplicate"),
    QT_TRANSLATE_NOOP("TaskEditor", "Send task"),
    QT_TRANSLATE_NOOP("TaskEditor", "Start"),
    QT_TRANSLATE_NOOP("TaskEditor", "Cancel"),
    QT_TRANSLATE_NOOP("TaskEditor", "Build from map"),
    QT_TRANSLATE_NOOP("TaskEditor", "Save…"),
    QT_TRANSLATE_NOOP("TaskEditor", "Load…"),
    QT_TRANSLATE_NOOP("TaskEditor", "Import CSV…"),
    QT_TRANSLATE_NOOP("TaskEditor", "Export CSV…"),
    QT_TRANSLATE_NOOP("TaskEditor", "Task parameters"),
    QT_TRANSLATE_NOOP("TaskEditor", "Segments"),
    QT_TRANSLATE_NOOP("TaskEditor", "Landmarks (segments)"),
    QT_TRANSLATE_NOOP("TaskEditor", "Tagmarks"),
    QT_TRANSLATE_NOOP("TaskEditor", "QR task"),
    QT_TRANSLATE_NOOP("TaskEditor", "Magnetic task"),
    QT_TRANSLATE_NOOP("TaskEditor", "Tasks"),
    QT_TRANSLATE_NOOP("TaskEditor", "Task command"),
    QT_TRANSLATE_NOOP("TaskEditor", "packet %v/%m"),
    QT_TRANSLATE_NOOP("TaskEditor", "packet {n}/{total} · segments {first}–{last}"),
    QT_TRANSLATE_NOOP("TaskEditor", "{segments} segment(s) · {packets} packet(s) · bytes per packet: {sizes}"),
)


def tr(text: str) -> str:
    out = QCoreApplication.translate(CONTEXT, text)
    if out == text:  # literal tr("…") calls in plain functions: lupdate files them under ""
        out = QCoreApplication.translate("", text)
    return out
