"""Commissioning checklists (issue 16), Qt-free: YAML files of steps with expectations, a
sans-I/O run engine, the CLI's blocking adapter and the hand-over reports. See docs/checklists.md.

    from kctool.checklists import load_checklist, ChecklistRun
    cl = load_checklist("first-drive.yaml", variables={"target": "2"})
"""

from kctool.checklists.engine import Answer, Ask, ChecklistRun, Refused, Send, Sleep, Upload, UploadOutcome
from kctool.checklists.errors import ChecklistError, Problem
from kctool.checklists.loader import load_checklist, loads_checklist
from kctool.checklists.model import Checklist, Condition, Step
from kctool.checklists.results import RunInfo, RunReport, StepResult, StepState, Summary

__all__ = ["Answer", "Ask", "Checklist", "ChecklistError", "ChecklistRun", "Condition", "Problem", "Refused",
           "RunInfo", "RunReport", "Send", "Sleep", "Step", "StepResult", "StepState", "Summary", "Upload",
           "UploadOutcome", "load_checklist", "loads_checklist"]
