"""Thin adapters that put the sans-I/O session on real sockets (blocking and asyncio).

The Qt adapter lives with the GUI (`kctool.ui`), which alone may import Qt.
"""
