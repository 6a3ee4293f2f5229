"""kctool/protocol/enums.py: a named enum for every choices table, generated from the table."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.protocol import types as T
from kctool.protocol.commands.dispatch import AgvState
from kctool.protocol.commands.qr import QrControl
from kctool.protocol.enums import code_enum, member_name


def _choice_fields():
    for cmd in p.REGISTRY:
        for request, layout in ((True, cmd.request), (False, cmd.reply)):
            for f in T.fields_of(layout) if layout is not None else ():
                if f.meta.choices:
                    yield cmd, request, f


@pytest.mark.parametrize("cmd, is_request, f", list(_choice_fields()),
                         ids=lambda v: getattr(v, "hex", None) or getattr(v, "name", None) or str(v))
def test_every_top_level_table_has_its_enum(cmd, is_request, f):
    e = code_enum(cmd.code, f.name, request=is_request)
    assert {int(m) for m in e} == {c.code for c in f.meta.choices}
    for c in f.meta.choices:
        assert e(c.code).en == c.en and e(c.code).label("zh") == c.zh


def test_names_come_from_the_labels():
    charging = code_enum(0x17, "charging")
    assert charging.YES == 1 and charging.NO == 0
    assert code_enum(0x17, "task_status").HEADING == 2  # declared: TaskStatus
    assert code_enum(0x17, "map_load_state").NO_MAP == 2  # generated from the labels
    assert code_enum(0xE2, "run_status").DERAILED == 0x02
    assert member_name("0x04 reserved", 4) == "_0X04_RESERVED"


def test_declared_enums_are_returned_as_they_are():
    assert code_enum(0xF0, "control") is QrControl
    assert code_enum(0xAF, "running.agv_state") is AgvState


def test_errors_name_what_is_missing():
    with pytest.raises(KeyError):
        code_enum(0x17, "no_such_field")
    with pytest.raises(ValueError):
        code_enum(0x17, "x")
