"""The reply panel shows the packet the session decoded, with its request: a 0x02 reply's
members by name, exactly as the traffic log's detail shows the same datagram."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from kctool.ui.reply.panel import ReplyPanel
from kctool.ui.traffic import Direction

BODY = {"value_id": 7, "variables": [{"name": "QR_ID", "members": [{"offset": 0, "length": 4}]},
                                     {"name": "TaskState", "members": [{"offset": 0, "length": 2}]}]}


def tree_rows(tree):
    out = []
    stack = [(tree.topLevelItem(i), 0) for i in range(tree.topLevelItemCount())]
    while stack:
        item, depth = stack.pop(0)
        out.append((depth, item.text(0), item.text(1), item.text(2)))
        stack[0:0] = [(item.child(i), depth + 1) for i in range(item.childCount())]
    return out


@pytest.fixture
def demo(qtbot, settings, store):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    from apphelpers import app_window_factory

    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    yield make()
    cleanup()


def test_a_0x02_reply_shows_members_by_name_identical_to_the_traffic_log(qtbot, demo):
    window, controller = demo
    controller.simulator.server.control("var QR_ID 4242")
    window.select_command(0x02, BODY)
    wb = window.workbench
    assert wb.can_send(), wb.send_block_reason()
    qtbot.mouseClick(wb.send_button, Qt.MouseButton.LeftButton)
    panel = wb.reply_panel
    qtbot.waitUntil(lambda: panel.state() == "reply" and panel.packet().command.code == 0x02, timeout=3000)
    rows = tree_rows(panel.tree)
    assert (2, "QR_ID@0", "4242", "4 B") in rows and any(r[1] == "TaskState@0" for r in rows)
    assert not any(r[1] == "words" for r in rows)
    assert "members" in [r[1] for r in rows]

    from apphelpers import docks_of  # on sys.path: the fixture put it there

    log = docks_of(controller).traffic_log
    log.model.flush()
    seq = panel.packet().header["sequence"]
    visible = log.visible_rows()
    index = next(i for i, r in enumerate(visible)
                 if r.direction is Direction.RECEIVED and r.code == 0x02 and r.sequence == seq)
    log.select_row(index)
    qtbot.waitUntil(lambda: log.detail.panel is not None and log.detail.panel.state() == "reply", timeout=2000)
    assert tree_rows(log.detail.panel.tree) == rows


def test_spans_are_added_to_the_sessions_packet_once_and_lazily(qtbot):
    from kctool import protocol as p

    req = p.encode_request(0x02, BODY)
    reply = p.encode_reply(0x02, {"value_id": 7, "total_length": 16,
                                  "values": (5).to_bytes(4, "little") + (3).to_bytes(4, "little")})
    packet = p.decode(reply, request=p.decode(req))
    assert packet.spans is None and packet.derived["members"][0]["value"] == 5
    panel = ReplyPanel()
    qtbot.addWidget(panel)
    panel.show_reply(packet)
    assert panel.packet() is packet and packet.spans  # the same packet, now with spans
    assert packet.derived["members"][1]["name"] == "TaskState"
    assert panel.find_item("body.value_id") is not None
