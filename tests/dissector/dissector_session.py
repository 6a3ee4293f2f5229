"""A simulator session covering every command both ways, recorded as a capture (test helper)."""

from __future__ import annotations

import importlib.util
import time
from pathlib import Path

from kctool import protocol as p
from kctool.capture import open_writer
from kctool.capture.recorder import SessionRecorder
from kctool.protocol import REGISTRY
from kctool.session.profile import ConnectionProfile
from kctool.sim.server import SimServer
from kctool.transport.blocking import BlockingClient

#: request bodies that get a successful reply with data from the simulator (others: defaults)
BODIES = {
    0x01: {"name": "QR_ID"},
    0x02: {"value_id": 7, "variables": [{"name": "QR_ID", "members": [{"offset": 0, "length": 4},
                                                                      {"offset": 0, "length": 2}]}]},
    0x11: {"mode": 1},
    0x16: {"operation": 0},
}


def record_session(path: Path) -> None:
    """Every command's request against the simulator; replies it answered with an error carry no
    data, so kctool's encoder adds one reply with every layout's defaults for those (same
    endpoints), and the spec's own example packets follow: every layout both ways."""
    srv = SimServer(ports=(0,)).start()
    try:
        prof = ConnectionProfile.single("127.0.0.1", srv.addresses[0][1], pacing_ms=50, timeout_ms=500,
                                        read_retries=1)
        with BlockingClient(prof) as client:
            rec = SessionRecorder(path, lambda: client.local_address)
            client.on_event = rec.on_event
            failed = []
            for cmd in REGISTRY:
                ex = client.request(cmd, BODIES.get(cmd.code))
                if cmd.reply is not None and (ex.reply is None or ex.reply.exec_code != 0):
                    failed.append(cmd)
            me = ("127.0.0.1", client.local_address[1])
            vehicle = srv.addresses[0]
            seq = 1000
            for cmd in failed:
                seq += 1
                rec.writer.write(time.time(), me, vehicle, p.encode_request(cmd, None, sequence=seq))
                rec.writer.write(time.time(), vehicle, me, p.encode_reply(cmd, None, sequence=seq))
            for ex in _spec_examples():
                if not ex.get("hex"):
                    continue  # the spec prints no bytes for this one
                data = bytes.fromhex(ex["hex"])
                src, dst = (vehicle, me) if ex["direction"] == "reply" else (me, vehicle)
                rec.writer.write(time.time(), src, dst, data)
            rec.close()
    finally:
        srv.stop()


def _spec_examples() -> list[dict]:
    here = Path(__file__).resolve().parent.parent / "protocol" / "spec_examples.py"
    spec = importlib.util.spec_from_file_location("kctool_spec_examples_dissector", here)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.SPEC_EXAMPLES


def write_exchange(path: Path, request: bytes, reply: bytes) -> None:
    with open_writer(path) as w:
        w.write(1_750_000_000.0, ("127.0.0.1", 50000), ("127.0.0.1", 17800), request)
        w.write(1_750_000_000.002, ("127.0.0.1", 17800), ("127.0.0.1", 50000), reply)
