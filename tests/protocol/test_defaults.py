"""One rule for a layout's default body (kctool/protocol/defaults.py)."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.protocol.commands.qr import QrActionLandmark, SpliceLandmark
from kctool.protocol.defaults import default_body, element_default
from kctool.tasks.kinds import TaskKind, default_record, spec_of

REQUESTS = [c for c in p.REGISTRY if c.request is not None]


@pytest.mark.parametrize("command", REQUESTS, ids=lambda c: c.hex)
def test_every_default_body_encodes(command):
    data = p.encode_request(command.code, default_body(command.request), sequence=1)
    packet = p.decode(data)
    assert not [d for d in packet.diagnostics if d.severity is p.Severity.ERROR]


def test_counted_tables_get_the_rows_their_range_requires():
    body = default_body(p.REGISTRY.get(0xF5).request)
    assert len(body["segments"]) == 1 and body["total_segments"] == 1
    assert default_body(p.REGISTRY.get(0xF6).request)["segments"][0]["actions"] == []  # range 0..4


def test_fields_start_at_their_declared_default_and_zero_otherwise():
    body = default_body(p.REGISTRY.get(0x11).request)
    assert body == {"mode": 1}  # declared default: automatic
    nav = default_body(p.REGISTRY.get(0x16).request)
    assert nav["point_id"] == "" and nav["target_x"] == 0.0 and isinstance(nav["target_x"], float)
    assert "path_point_count" not in nav and "reserved" not in nav  # derived / zero-filled by the codec
    action = default_body(p.REGISTRY.get(0xB2).request)
    assert action["action_type"] == 1 and action["params"] == {"order_id": 0, "stop_now": 0}  # PAUSE's case
    sub = default_body(p.REGISTRY.get(0xB1).request)
    assert sub == {"subscriptions": [], "uuid": ""}


def test_bits_are_a_dict_of_their_bits():
    assert default_body(SpliceLandmark)["adjust"] == {"no_adjust_position": 0, "no_adjust_angle": 0,
                                                      "end_angle_limit": 0, "no_flexible_arrival": 0}


def test_a_fresh_copy_each_call():
    a = default_body(QrActionLandmark)
    a["actions"].append({})
    assert default_body(QrActionLandmark)["actions"] == []


@pytest.mark.parametrize("kind", list(TaskKind), ids=lambda k: k.hex)
def test_task_segments_and_new_table_rows_use_the_same_rule(kind):
    spec = spec_of(kind)
    assert default_record(spec.segment_layout) == default_body(spec.segment_layout)
    table = spec.header_schema.field(spec.table)
    assert element_default(table, None) == default_body(spec.segment_layout)
