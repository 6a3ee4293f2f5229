"""Live values, Qt-free: numeric samples of decoded fields in bounded ring buffers, the vehicle
status a session has seen, and the 0xAF events as they appear and clear.

Everything here takes decoded `Packet` bodies and times (monotonic seconds) and keeps state;
the Qt views in `kctool.ui.plots`, `kctool.ui.status` and `kctool.ui.events` only display it.
"""
