"""Saved tasks and orders as the packets a `task` or task-preset step uploads."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from kctool.fileio import read_json
from kctool.protocol import REGISTRY
from kctool.protocol.registry import Command

ORDER_CODE = 0xAE


def task_packets(doc: dict[str, Any], *, path: str | None = None) -> tuple[Command, list[dict[str, Any]]]:
    """(upload command, request bodies) for a task dict (kctool-task or kctool-order)."""
    from kctool.tasks import split_task, task_from_dict
    from kctool.tasks.jsonfile import ORDER_FORMAT, order_from_dict

    if isinstance(doc, dict) and doc.get("format") == ORDER_FORMAT:
        key = order_from_dict(doc, path=path)
        return REGISTRY.get(ORDER_CODE), [key.body()]
    task = task_from_dict(doc, path=path)
    return REGISTRY.get(task.kind.value), split_task(task.kind, task)


def load_task_packets(path: Path) -> tuple[Command, list[dict[str, Any]]]:
    """The packets of a saved task or order file; InputFileError for anything else a file can
    hold (unreadable, too big, not text, not JSON, nested too deep: `fileio.read_json`)."""
    return task_packets(read_json(path), path=str(path))
