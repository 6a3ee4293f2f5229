"""The traffic log: every datagram the session sends or receives, in a filterable table.

`TrafficLogModel` (rows, lazy decoding, batching, the cap) and `TrafficFilterProxy` live in
`model.py` and hold no widgets; `TrafficLogDock` in `dock.py` is the view, filter bar and detail
pane the main window puts in its "traffic_log" dock::

    dock = TrafficLogDock()
    window.set_dock_widget("traffic_log", dock)
    dock.attach(bridge)          # a kctool.ui.session_bridge.SessionBridge
"""

from kctool.ui.traffic.dock import TrafficLogDock
from kctool.ui.traffic.model import Direction, TrafficFilterProxy, TrafficLogModel, TrafficRow

__all__ = ["Direction", "TrafficFilterProxy", "TrafficLogDock", "TrafficLogModel", "TrafficRow"]
