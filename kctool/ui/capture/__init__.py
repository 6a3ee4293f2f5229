"""The GUI side of captures: import/export in the traffic log, replay window, relay session.

Imported, replayed and relayed traffic reaches the views through a `CaptureSource`, which has
the session bridge's signals: the traffic log, map and live values need no special case."""

from kctool.ui.capture.actions import CaptureActions, install
from kctool.ui.capture.replay import ReplayController
from kctool.ui.capture.source import CaptureSource

__all__ = ["CaptureActions", "CaptureSource", "ReplayController", "install"]
