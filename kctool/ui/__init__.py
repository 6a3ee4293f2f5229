"""kctool desktop workbench (PySide6). Only this package imports Qt."""
