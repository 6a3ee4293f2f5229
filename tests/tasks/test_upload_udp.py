"""The blocking helper over real UDP on 127.0.0.1."""

from __future__ import annotations

import time

from kctool.session.profile import ConnectionProfile
from kctool.tasks import PacketAcked, Task, UploadState, upload_blocking
from kctool.transport.blocking import BlockingClient
from peer import FakeQrController, UdpPeer


def test_blocking_upload_over_loopback():
    segs = [dict(end_tag_id=i + 1, dx=1200, speed=80) for i in range(100)]
    ctrl = FakeQrController()
    seen = []
    with UdpPeer(ctrl) as peer, \
            BlockingClient(ConnectionProfile.single("127.0.0.1", peer.port, pacing_ms=50)) as client:
        t0 = time.monotonic()
        result = upload_blocking(client, 0xF5, Task.new(0xF5, segs), on_event=seen.append)
        wall = time.monotonic() - t0
    assert result.state is UploadState.DONE, result.message
    assert [e.progress.packets_done for e in seen if isinstance(e, PacketAcked)] == [1, 2, 3, 4]
    assert ctrl.complete and len(ctrl.task) == 100
    assert wall < 4 * 0.05 + 0.5  # three pacing gaps, and no waiting on a timer


def test_blocking_upload_reports_a_refusal():
    ctrl = FakeQrController()
    with UdpPeer(ctrl) as peer, \
            BlockingClient(ConnectionProfile.single("127.0.0.1", peer.port, pacing_ms=50)) as client:
        result = upload_blocking(client, 0xF5, {"segments": [dict(end_tag_id=i + 1) for i in range(40)]},
                                 faults={1: {"segment_offset": 29}})
    assert result.state is UploadState.FAILED and result.exec_code == 0x84
