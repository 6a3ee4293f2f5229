"""kctool.tasks stays Qt-free (the GUI editors come on top of it, not inside it)."""

from __future__ import annotations

import subprocess
import sys


def test_importing_the_task_tools_loads_no_qt():
    code = ("import sys, kctool.tasks, kctool.tasks.upload, kctool.tasks.orders; "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('PySide6', 'shiboken6', 'pyqtgraph')]; "
            "print(bad); sys.exit(1 if bad else 0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
