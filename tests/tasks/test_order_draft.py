"""The order draft (kctool.tasks.order_draft) without a widget: preview, send, extend, map picks,
row actions, loaded drafts, the vehicle's order ids and instant actions."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.errors import KctoolError
from kctool.protocol import actions as A
from kctool.tasks.jsonfile import order_from_dict, order_to_dict
from kctool.tasks.order_draft import OrderDraft, parse_ids


@pytest.fixture
def draft(demo_qr):
    return OrderDraft(lambda: demo_qr)


def send(d: OrderDraft, *, extend: bool = False, map_linked: bool = False) -> dict:
    key, body = d.build_send(extend=extend)
    d.mark_sent(key, extend=extend, map_linked=map_linked)
    return body


def test_the_preview_counts_nothing_and_sending_counts_the_order_id(draft):
    draft.targets = [1, 3]
    draft.compute()
    assert [pt["point_id"] for pt in draft.key.points] == [1, 2, 3]
    assert [(k, r["sequence"]) for k, r in draft.rows()] == [("point", 0), ("path", 1), ("point", 2),
                                                             ("path", 3), ("point", 4)]
    draft.compute()  # previewing again is still order 1
    assert draft.key.order_id == 1 and draft.shown_ids() == (1, "1") and not draft.active
    body = send(draft)
    assert (body["order_id"], body["task_key"]) == (1, 1)
    assert p.decode(p.encode_request(0xAE, body, sequence=1)).ok
    assert draft.active and draft.targets == [] and draft.key is None
    assert [r["sequence"] for _k, r, _t in draft.sent_rows] == [0, 1, 2, 3, 4]


def test_extend_joins_the_last_point_and_a_new_order_counts_on(draft):
    draft.targets = [1, 3]
    send(draft)
    draft.targets = [15]
    draft.compute()
    assert draft.shown_ids() == (1, "1 → 2")
    assert [k for k, _r in draft.rows()] == ["path", "point"]  # the join repeats the sent point 3
    body = send(draft, extend=True)
    assert (body["order_id"], body["task_key"]) == (1, 2) and body["points"][0]["point_id"] == 3
    draft.new_order()
    assert not draft.active and draft.sent_rows == []
    draft.targets = [5, 6]
    assert send(draft)["order_id"] == 2


def test_actions_stay_on_their_rows_and_go_out_with_the_key(draft):
    draft.targets = [1, 2]
    draft.compute()
    fork = draft.add_action(("point", 2), A.FORK_LIFT, {"height": 0.8})
    draft.add_action(("path", 1), A.TRAY_LIFT, {"move": 2}, exec_mode=1)
    draft.remove_action(("path", 1), 7)  # out of range: the last one
    assert draft.row_actions("point", 2, sent=False) == [fork] and not draft.row_actions("path", 1, sent=False)
    draft.targets = [1]  # the row with the action is gone: so is its action
    draft.compute()
    assert draft.actions == {}
    draft.targets = [1, 2]
    draft.compute()
    draft.add_action(("point", 2), A.FORK_LIFT, {"height": 0.5})
    body = send(draft)
    assert body["points"][1]["actions"][0]["params"]["height"] == 0.5
    assert draft.row_actions("point", 2, sent=True)[0]["action_type"] == A.FORK_LIFT


def test_pause_inside_an_order_names_the_order_it_steers(draft):
    draft.targets = [1, 2]
    draft.compute()
    a = draft.add_action(("point", 0), A.PAUSE, {})
    assert a["params"]["order_id"] == 1


def test_map_picks_after_the_sent_ones_extend_the_order(draft):
    assert draft.map_picks([1, 3]) == [1, 3]
    draft.targets = [1, 3]
    send(draft, map_linked=True)
    assert draft.map_sent == [1, 3]
    assert draft.map_picks(["1", "3", "15"]) == [15]  # the map still shows 1 and 3 flagged
    assert draft.map_picks([2]) == [2] and draft.map_sent == []  # picks started over


def test_a_loaded_draft_keeps_its_rows_actions_and_order_id(draft, demo_qr):
    other = OrderDraft(lambda: demo_qr)
    other.targets = [1, 3]
    other.compute()
    other.add_action(("point", 4), A.FORK_LIFT, {"height": 0.7})
    doc = order_to_dict(other.key_with_actions())
    doc["order_id"] = 9  # a file saved by a tool that had counted further
    doc["points"][0]["angle"], doc["points"][0]["angle_specified"] = 1.5, 1
    key = order_from_dict(doc, path="test")
    draft.load(key)
    assert draft.targets == [1, 2, 3]
    assert draft.key.order_id == 9 and draft.key.points[0]["angle"] == 1.5  # the file's rows as they were
    assert draft.row_actions("point", 4, sent=False)[0]["params"]["height"] == 0.7
    fresh = draft.add_action(("point", 0), A.FORK_LIFT, {"height": 0.1})
    assert fresh["action_id"] > draft.row_actions("point", 4, sent=False)[0]["action_id"]


def test_the_vehicles_later_order_id_is_never_gone_below(draft):
    assert draft.observe_order_id(41) and draft.next_order_id == 42
    assert not draft.observe_order_id(7) and draft.next_order_id == 42
    draft.targets = [1, 2]
    assert send(draft)["order_id"] == 42
    assert not draft.observe_order_id(99)  # while an order of ours runs, its id stays


def test_a_draft_that_cannot_be_built_says_why_and_counts_nothing(draft):
    draft.targets = [1, 999_999]
    draft.compute()
    assert draft.key is None and draft.error
    assert draft.build_send(extend=False) is None and not draft.active


def test_instant_actions_name_the_active_order(draft):
    draft.targets = [1, 2]
    send(draft)
    pause, resume, cancel = draft.instant("pause", stop_now=True), draft.instant("resume"), draft.instant("cancel")
    assert (pause["action_type"], pause["params"]) == (A.PAUSE, {"order_id": 1, "stop_now": 1})
    assert resume["action_type"] == A.RESUME and resume["params"]["order_id"] == 1
    assert cancel["action_type"] == A.CANCEL and cancel["params"]["stop_now"] == 0
    draft.new_order()
    with pytest.raises(KctoolError):
        draft.instant("pause")


def test_typed_point_ids():
    assert parse_ids(" 1, 5;9  0x10 ") == [1, 5, 9, 16]
    with pytest.raises(ValueError):
        parse_ids("1, a")


def test_a_key_built_but_not_marked_sent_counts_nothing(draft):
    """Send refused by the bridge (disarmed): `build_send` without `mark_sent` leaves the order
    id, the task key and the active order as they were."""
    draft.targets = [1, 3]
    refused, _body = draft.build_send(extend=False)
    assert refused.order_id == 1 and not draft.active and draft.shown_ids() == (1, "1")
    assert draft.targets == [1, 3] and draft.sent_rows == []
    assert send(draft)["order_id"] == 1  # the same id when it goes out at last
    draft.targets = [15]
    draft.build_send(extend=True)  # refused
    assert draft.builder.task_key == 1 and draft.shown_ids() == (1, "1 → 2")
    draft.build_send(extend=False)  # a new order refused: the active one stays
    assert draft.active and draft.builder.order_id == 1 and len(draft.sent_rows) == 5
    assert (send(draft, extend=True)["order_id"], draft.builder.task_key) == (1, 2)


def test_mark_sent_takes_only_the_key_just_built(draft):
    draft.targets = [1, 3]
    old, _ = draft.build_send(extend=False)
    draft.build_send(extend=False)
    with pytest.raises(ValueError):
        draft.mark_sent(old, extend=False, map_linked=False)
    assert not draft.active
