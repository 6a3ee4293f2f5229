"""The GUI side of supportability: the crash dialog, Help ▸ Create support bundle…, Help ▸ About,
and the installation self-test (``kctool --demo --self-test``). `attach_support(parts)`
(the application's `AppParts`, kctool.ui.parts) wires them into the main window; the data comes from the Qt-free kctool.support."""

from kctool.ui.support.attach import attach_support

__all__ = ["attach_support"]
