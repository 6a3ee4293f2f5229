"""Uploading a split task through the session, against a fake controller that enforces the
spec's splice rules, over the in-memory link with a fake clock."""

from __future__ import annotations

import pytest

from kctool.session.core import Session
from kctool.session.events import DatagramSent, LateReply
from kctool.session.profile import ConnectionProfile
from kctool.tasks import (
    PacketAcked, PacketSent, PacketState, Task, TaskError, Uploader, UploadFinished, UploadState, split_task,
)
from peer import FakeQrController, make_upload_link

PEER = ("10.0.0.2", 17800)


def task(n=100, kind=0xF5):
    return Task.new(kind, [dict(end_tag_id=i + 1, dx=1200, heading=0, speed=80) for i in range(n)])


def setup(kind=0xF5, n=100, pacing_ms=100, timeout_ms=1000, faults=None, **peer_kw):
    session = Session(ConnectionProfile.single(*PEER, pacing_ms=pacing_ms, timeout_ms=timeout_ms))
    peer = FakeQrController(**peer_kw)
    link = make_upload_link(session, peer, peer_addr=PEER)
    t = task(n, kind)
    up = Uploader(session, split_task(None, t), kind=kind, faults=faults)
    link.uploaders.append(up)
    return link, peer, up, t


def of(link, cls):
    return [(t, e) for t, e in link.upload_events if isinstance(e, cls)]


def test_four_packets_acknowledged_in_order_with_progress():
    link, peer, up, t = setup()
    up.start(link.now)
    link.run(until=5.0)
    assert up.ok and up.result.state is UploadState.DONE
    assert [b["segment_offset"] for _, _, b in peer.received] == [0, 30, 60, 90]
    assert peer.complete and [s["end_tag_id"] for s in peer.task] == [s["end_tag_id"] for s in t.segments]
    acks = [e for _, e in of(link, PacketAcked)]
    assert [e.index for e in acks] == [0, 1, 2, 3]
    assert [(e.progress.packets_done, e.progress.segments_done) for e in acks] == [(1, 30), (2, 60), (3, 90),
                                                                                   (4, 100)]
    assert acks[-1].progress.packets_total == 4 and acks[-1].progress.segments_total == 100
    assert [s.state for s in up.status] == [PacketState.ACKED] * 4
    assert [s.position for s in up.status] == ["offset 0", "offset 30", "offset 60", "offset 90"]
    (_, done), = of(link, UploadFinished)
    assert "4 packet(s), 100 segment(s)" in done.message


def test_no_time_is_wasted_between_packets():
    link, peer, up, _ = setup(pacing_ms=100)
    up.start(link.now)
    link.run(until=5.0)
    sent = [ev.time for ev in link.events if isinstance(ev, DatagramSent)]
    # one pacing slot each: the next packet is queued as soon as the ack arrives (5 ms later)
    assert sent == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert [t for t, _, _ in peer.received] == pytest.approx(sent)
    assert up.result.elapsed == pytest.approx(0.305)
    assert [t for t, _ in of(link, PacketSent)] == pytest.approx(sent)


def test_a_forced_bad_offset_is_refused_with_its_meaning_and_stops_the_upload():
    link, peer, up, _ = setup(faults={1: {"segment_offset": 31}})
    up.start(link.now)
    link.run(until=5.0)
    assert up.state is UploadState.FAILED
    r = up.result
    assert (r.index, r.exec_code) == (1, 0x84)
    assert r.meaning_en == "splice offset does not match" and r.meaning_zh == "路径拼接偏移不匹配"
    assert "packet 2 of 4 (offset 30) refused: exec code 0x84 splice offset does not match" in r.message
    assert len(peer.received) == 2  # nothing after the refusal
    assert [s.state for s in up.status] == [PacketState.ACKED, PacketState.REFUSED, PacketState.WAITING,
                                            PacketState.WAITING]
    assert up.status[1].meaning("zh") == "路径拼接偏移不匹配"
    assert r.progress.packets_done == 1 and r.progress.segments_done == 30


def test_a_timeout_stops_the_upload():
    link, peer, up, _ = setup(timeout_ms=300, silent={2})
    up.start(link.now)
    link.run(until=5.0)
    assert up.state is UploadState.FAILED and up.result.index == 2 and up.result.exec_code is None
    assert "no reply within 300 ms" in up.result.message
    assert len(peer.received) == 3 and up.status[2].state is PacketState.TIMED_OUT
    assert up.result.elapsed == pytest.approx(0.2 + 0.3)


def test_cancel_mid_way():
    link, peer, up, _ = setup()
    up.start(link.now)
    link.run(until=0.202)  # packets 0 and 1 acknowledged, packet 2 on the wire
    assert up.progress.packets_done == 2 and up.status[2].state is PacketState.SENT
    (fin,) = up.cancel(link.now)
    assert fin.state is UploadState.CANCELLED and "after 2 of 4" in fin.message
    link.run(until=5.0)
    assert len(peer.received) == 3  # packet 3 was never sent
    assert up.status[2].state is PacketState.CANCELLED and up.status[3].state is PacketState.WAITING
    assert any(isinstance(e, LateReply) for e in link.events)  # the controller's answer came too late
    assert up.cancel(link.now) == []  # once is enough


def test_0xF7_upload_is_accepted_by_the_splice_rules():
    link, peer, up, t = setup(kind=0xF7, n=60)
    up.start(link.now)
    link.run(until=5.0)
    assert up.ok and len(up.status) == 4
    assert [b["path_sequence"] for _, _, b in peer.received] == [0, 1, 2, 3]
    assert len(peer.task) == 60


def test_0xF7_wrong_task_sequence_gets_0x86():
    link, peer, up, _ = setup(kind=0xF7, n=60, faults={2: {"task_sequence": 9}})
    up.start(link.now)
    link.run(until=5.0)
    assert up.result.exec_code == 0x86 and "task sequence number does not match" in up.result.message


def test_cannot_start_twice_or_with_nothing():
    link, _, up, _ = setup()
    up.start(link.now)
    with pytest.raises(TaskError, match="already running"):
        up.start(link.now)
    with pytest.raises(TaskError, match="nothing to upload"):
        Uploader(link.session, [], kind=0xF5)
    with pytest.raises(TaskError, match="packets 0..3"):
        Uploader(link.session, split_task(None, task()), kind=0xF5, faults={7: {}})
