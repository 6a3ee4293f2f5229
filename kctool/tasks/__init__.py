"""Task tools (issue 7), Qt-free: segment lists, derivation, packet splitting, checks, building
from a map, uploading, dispatch orders and task files. See docs/tasks.md.

Typical use::

    from kctool.tasks import Task, split_task, check_task, segments_from_map, Uploader
    task = Task.new(0xF5, segments_from_map(site, [1, 2, 14, 26], 0xF5))
    task.segments.store(end_tag_id=1203, dx=1200, heading=0, speed=80)   # 存入任务段参数
    findings = check_task(None, task)
    packets = split_task(None, task)          # offsets 0, 30, 60 … filled in
"""

from kctool.tasks.checks import Finding, check_task
from kctool.tasks.csvfile import format_segments_csv, parse_segments_csv, read_segments_csv, write_segments_csv
from kctool.tasks.errors import FileProblem, TaskError, TaskFileError
from kctool.tasks.from_map import segments_from_map, tenth_degrees
from kctool.tasks.jsonfile import dumps_task, load_task, loads_task, save_task, task_from_dict, task_to_dict
from kctool.tasks.kinds import KindSpec, TaskKind, resolve_kind, spec_of
from kctool.tasks.orders import OrderBuilder, OrderKey
from kctool.tasks.packets import Totals
from kctool.tasks.segments import Change, SegmentList
from kctool.tasks.split import packet_ranges, packet_sizes, split_task
from kctool.tasks.task import Task
from kctool.tasks.upload import (
    PacketAcked, PacketSent, PacketState, PacketStatus, Progress, Uploader, UploadFinished, UploadState,
    upload_blocking,
)

__all__ = [
    "Change", "FileProblem", "Finding", "KindSpec", "OrderBuilder", "OrderKey", "PacketAcked", "PacketSent",
    "PacketState", "PacketStatus", "Progress", "SegmentList", "Task", "TaskError", "TaskFileError", "TaskKind",
    "Totals", "UploadFinished", "UploadState", "Uploader", "check_task", "dumps_task", "format_segments_csv",
    "load_task", "loads_task", "packet_ranges", "packet_sizes", "parse_segments_csv", "read_segments_csv",
    "resolve_kind", "save_task", "segments_from_map", "spec_of", "split_task", "task_from_dict", "task_to_dict",
    "tenth_degrees", "upload_blocking", "write_segments_csv",
]
