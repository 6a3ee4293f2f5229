"""The checklist format, declared once: which keys a file and each kind of step take.

The loader checks a file against these tables (unknown keys with a "did you mean", missing
required keys, wrong types, all with their line); the documentation and the dock's tooltips
read the same help texts.

Why our own table rather than msgspec or pydantic: both validate the *values* well but report
where a value sits as a path (``$.steps[2].expct``), not as a line of the file, and neither knows
the registry (a field's name and range come from the command's declaration, not from a model
we would write a second time). Lines come from PyYAML's node marks (`yamlsrc`), field checks
from the codec itself; what is left — a dozen keys and their types — is this table.
"""

from __future__ import annotations

from dataclasses import dataclass

NUMBER = (int, float)
TEXT = (str,)
MAPPING = (dict,)
LIST = (list,)
COMMAND = (str, int)  # a key ("run_status") or a code (0x17)


@dataclass(frozen=True)
class Key:
    name: str
    types: tuple[type, ...]
    help: str
    required: bool = False

    @property
    def type_name(self) -> str:
        if self.types is COMMAND:
            return "a command key or code"
        if self.types is NUMBER:
            return "a number"
        if self.types is MAPPING:
            return "a mapping"
        if self.types is LIST:
            return "a list"
        return "text"


def _keys(*keys: Key) -> dict[str, Key]:
    return {k.name: k for k in keys}


TOP = _keys(
    Key("checklist", TEXT, "the checklist's title, shown in the dock and the report", required=True),
    Key("description", TEXT, "what the checklist is for"),
    Key("site", TEXT, "the site it belongs to (shown in the report)"),
    Key("vehicle", TEXT, "the vehicle or vehicle type it is for (shown in the report)"),
    Key("variables", MAPPING, "default values of ${name} variables; --var and the site profile override them"),
    Key("steps", LIST, "the steps, run in order", required=True),
)

COMMON = _keys(
    Key("name", TEXT, "what the step checks, as the engineer reads it"),
    Key("note", TEXT, "a remark carried into the report"),
)

_SET = Key("set", MAPPING, "request field values (checked by the command's declaration at load time)")
_EXPECT = Key("expect", MAPPING, "conditions on the reply: exec and reply fields")
_SAVE = Key("save", MAPPING, "variable: reply field — keep reply values for later ${variable} use")
_REPLY_TIMEOUT = Key("reply_timeout", NUMBER, "seconds to wait for each reply (default: the profile's)")

KINDS: dict[str, dict[str, Key]] = {
    "send": _keys(Key("send", COMMAND, "the command to send", required=True), _SET, _EXPECT, _SAVE,
                  _REPLY_TIMEOUT),
    "poll": _keys(Key("poll", COMMAND, "the command to repeat", required=True), _SET,
                  Key("until", MAPPING, "conditions that end the poll with a pass", required=True),
                  Key("every", NUMBER, "seconds between requests (default 0.5)"),
                  Key("timeout", NUMBER, "seconds before the poll fails (default 30)"),
                  _SAVE, _REPLY_TIMEOUT),
    "wait": _keys(Key("wait", NUMBER, "seconds to wait", required=True)),
    "prompt": _keys(Key("prompt", TEXT, "the question the engineer answers pass or fail, with a comment",
                        required=True)),
    "preset": _keys(Key("preset", TEXT, "a saved preset, 'folder/name' (a task preset uploads its task)",
                        required=True), _EXPECT, _SAVE, _REPLY_TIMEOUT),
    "task": _keys(Key("task", TEXT, "a saved task file (kctool-task or kctool-order JSON), relative to "
                                    "the checklist", required=True), _REPLY_TIMEOUT),
    "include": _keys(Key("include", TEXT, "another checklist, relative to this one; its steps run here",
                         required=True),
                     Key("variables", MAPPING, "variables for the included checklist")),
}

#: condition operators: ``{gt: 0.2}``, ``{in: [2, 4]}``, ``{approx: 5.0, tol: 0.05}``; a plain value is eq
OPERATORS = {
    "eq": "equal to", "ne": "not equal to", "in": "one of", "not_in": "none of",
    "gt": "greater than", "ge": "at least", "lt": "less than", "le": "at most",
    "approx": "within tol of", "tol": "tolerance for approx (default 1e-6)",
}

#: the pseudo-field of conditions that is the reply header's execution code
EXEC = "exec"

DEFAULT_EVERY_S = 0.5
DEFAULT_POLL_TIMEOUT_S = 30.0


def keys_of(kind: str) -> dict[str, Key]:
    return {**COMMON, **KINDS[kind]}
