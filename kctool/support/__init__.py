"""Supportability without Qt: where the user's files live (incl. portable mode), the rotating
log file and faulthandler, frozen-app safety, version information and the support bundle.

The GUI's parts (the crash dialog, Help ▸ Create support bundle…, Help ▸ About) are in
``kctool.ui.support`` and use these.
"""
