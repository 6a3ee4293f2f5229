"""Copies of field-value trees: the dicts and lists the codec decodes to and encodes from.

`copy.deepcopy` handles any object graph (a memo of every object it visited, a dispatch per
type); a value tree is dicts and lists of numbers, strings and bytes, with no shared parts and
no cycles. `copy_values` copies exactly those containers and hands any other kind of object to
`copy.deepcopy`, so what it returns never shares a mutable part with what it was given. Five to
ten times faster on a 2048-segment task (bench/roundtrip.py: the upload's first packet waits
for the task's copies).
"""

from __future__ import annotations

import copy
from typing import Any

#: kinds of value that are never changed in place: returned as they are
_IMMUTABLE = frozenset({int, float, str, bytes, bool, type(None)})


def copy_values(value: Any) -> Any:
    """A copy of `value` sharing nothing mutable with it (dicts and lists copied level by level)."""
    kind = type(value)
    if kind is dict:
        return {k: v if type(v) in _IMMUTABLE else copy_values(v) for k, v in value.items()}
    if kind is list:
        return [v if type(v) in _IMMUTABLE else copy_values(v) for v in value]
    if kind in _IMMUTABLE:
        return value
    return copy.deepcopy(value)
