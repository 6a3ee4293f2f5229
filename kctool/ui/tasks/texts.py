"""Button and label texts of the task editors.

Strings go through Qt's `tr()` like the rest of the GUI. The Chinese catalogue
(`resources/i18n/kctool_zh_CN.ts`) does not carry these strings yet, so while Chinese is on and
`tr()` hands the English back unchanged, the vendor tool's own Chinese wording below is used —
the labels an engineer knows from the vendor's tool (存入任务段参数 …). Once the catalogue has
them (tools/update_translations.py), `tr()` wins and this table is only a fallback.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication

from kctool.ui import i18n

CONTEXT = "TaskEditor"

_ZH = {
    "Store segment": "存入任务段参数",
    "Update": "修改",
    "Delete": "删除",
    "Up": "上移",
    "Down": "下移",
    "Duplicate": "复制",
    "Send task": "发送任务",
    "Cancel": "取消",
    "Build from map": "从地图生成",
    "Save…": "保存…",
    "Load…": "打开…",
    "Import CSV…": "导入 CSV…",
    "Export CSV…": "导出 CSV…",
    "Task parameters": "任务参数",
    "Segments": "任务段",
    "Landmarks (segments)": "路段",
    "Tagmarks": "标签",
    "QR task": "二维码任务",
    "Magnetic task": "磁导航任务",
    "Tasks": "任务",
    "Task command": "任务命令",
}


def tr(text: str) -> str:
    out = QCoreApplication.translate(CONTEXT, text)
    if out == text and i18n.lang() == "zh":
        return _ZH.get(text, text)
    return out
