"""Task editors (issue 7): QR and magnetic tasks built segment by segment, checked, sent.

The Qt-free core is `kctool.tasks`; this package only shows and edits it."""

from kctool.ui.tasks.dock import TaskDock
from kctool.ui.tasks.segment_editor import MagneticTaskEditor, QrTaskEditor, TaskEditor
from kctool.ui.tasks.segment_list import SegmentListEditor
from kctool.ui.tasks.upload_bridge import BridgeUpload

__all__ = ["BridgeUpload", "MagneticTaskEditor", "QrTaskEditor", "SegmentListEditor", "TaskDock", "TaskEditor"]
