"""Real UDP on 127.0.0.1, port 0: a client written from the spec alone (socket + struct, not
our codec), garbage, faults, both ports, a fleet."""

from __future__ import annotations

import os
import socket
import struct

import pytest

from kctool import protocol as p
from kctool.sim import SimConfig, SimServer, start_fleet

# ---- written from udp2-protocol.txt §3.1 and §5.5.1 only --------------------------------------
SPEC_AUTH = bytes.fromhex("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f")
HEADER = struct.Struct("<16sBBHBBBBHH")  # auth, version, type, seq, service, command, exec, rsv, length, rsv2


def spec_request(command: int, seq: int, data: bytes = b"") -> bytes:
    return HEADER.pack(SPEC_AUTH, 0x01, 0x00, seq, 0x10, command, 0, 0, len(data), 0) + data


def spec_parse_run_status(data: bytes) -> dict:
    (auth, version, mtype, seq, service, command, exec_code, _r, length, _r2) = HEADER.unpack_from(data, 0)
    body = data[0x1C:]
    assert len(body) == length
    return {
        "auth": auth, "version": version, "type": mtype, "seq": seq, "service": service, "command": command,
        "exec": exec_code, "length": length,
        "x": struct.unpack_from("<d", body, 0x08)[0], "y": struct.unpack_from("<d", body, 0x10)[0],
        "battery": struct.unpack_from("<d", body, 0x20)[0], "mode": body[0x2A], "map_state": body[0x2B],
        "task_status": body[0x50], "loc_state": body[0x70],
        "map_name": body[0x78:0xB8].split(b"\0", 1)[0].decode("ascii"),
        "confidence": struct.unpack_from("<f", body, 0xB8)[0],
    }
# ------------------------------------------------------------------------------------------------


@pytest.fixture
def server(warehouse):
    with SimServer(SimConfig(ready=True, seed=3), ports=[0, 0], site=warehouse) as s:
        yield s


@pytest.fixture
def udp():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.settimeout(2.0)
    yield s
    s.close()


def recv_all(sock, wait=0.3):
    out = []
    sock.settimeout(wait)
    try:
        while True:
            out.append(sock.recvfrom(65535)[0])
    except TimeoutError:
        return out
    finally:
        sock.settimeout(2.0)


def test_spec_only_client_reads_run_status(server, udp):
    udp.sendto(spec_request(0x17, 4711), server.addresses[0])
    data, _ = udp.recvfrom(65535)
    st = spec_parse_run_status(data)
    assert st["auth"] == SPEC_AUTH and st["version"] == 1 and st["type"] == 1 and st["service"] == 0x10
    assert (st["seq"], st["command"], st["exec"]) == (4711, 0x17, 0)
    assert st["length"] == 0xC0  # 192: the table's 188 + 4 zero bytes, as real controllers send
    assert data[28 + 0xBC:] == bytes(4)
    assert (st["x"], st["y"]) == (5.0, 0.0) and 0 < st["battery"] <= 1
    assert st["mode"] == 1 and st["map_state"] == 0 and st["loc_state"] in (1, 3)
    assert st["map_name"] == "demo-warehouse" and 0 < st["confidence"] <= 1


def test_every_port_serves_every_command(server, udp):
    for addr in server.addresses:
        for cmd in (0x01, 0x17, 0xF2, 0xE2, 0xAF):
            body = {"name": "QR_ID"} if cmd == 0x01 else None
            udp.sendto(p.encode_request(cmd, body, sequence=cmd), addr)
            pk = p.decode(udp.recvfrom(65535)[0])
            assert pk.header["command"] == cmd and pk.exec_code == 0


def test_garbage_never_stops_the_server(server, udp):
    for n in range(200):
        udp.sendto(os.urandom(n % 90), server.addresses[n % 2])
    udp.sendto(b"", server.addresses[0])
    recv_all(udp, 0.2)
    udp.sendto(spec_request(0x17, 1), server.addresses[0])
    replies = [p.decode(d) for d in recv_all(udp, 0.5)]
    assert any(pk.header["sequence"] == 1 and pk.exec_code == 0 for pk in replies)
    assert server.running


def test_faults_over_udp(server, udp):
    addr = server.addresses[0]
    server.set_faults(drop=100)
    udp.sendto(spec_request(0x17, 2), addr)
    assert recv_all(udp, 0.3) == []
    server.set_faults(drop=0, duplicate=100)
    udp.sendto(spec_request(0x17, 3), addr)
    got = recv_all(udp, 0.3)
    assert len(got) == 2 and got[0] == got[1]
    server.control("faults off")
    server.control("big-endian on")
    udp.sendto(spec_request(0x17, 4), addr)
    data = udp.recvfrom(65535)[0]
    assert data[0x18:0x1A] == (len(data) - 28).to_bytes(2, "big")


def test_delay_over_udp(server, udp):
    import time

    server.set_faults(delay_ms=150)
    t0 = time.monotonic()
    udp.sendto(spec_request(0x17, 5), server.addresses[1])
    udp.recvfrom(65535)
    assert time.monotonic() - t0 >= 0.14


def test_subscription_over_udp(server, udp):
    udp.sendto(p.encode_request(0xB1, {"subscriptions": [{"command": 0xAF, "interval": 50, "duration": 300}],
                                       "uuid": "x"}, sequence=8), server.addresses[1])
    got = [p.decode(d) for d in recv_all(udp, 0.6)]
    assert got[0].header["command"] == 0xB1
    pushes = [pk for pk in got if pk.header["command"] == 0xAF]
    assert 3 <= len(pushes) <= 7


def test_motion_over_udp(warehouse, udp):
    with SimServer(SimConfig(ready=True, time_scale=50.0), ports=[0], site=warehouse) as s:
        udp.sendto(p.encode_request(0x16, {"operation": 0, "point_id": "3"}, sequence=1), s.addresses[0])
        assert p.decode(udp.recvfrom(65535)[0]).exec_code == 0
        import time

        time.sleep(0.3)  # 15 simulated seconds
        udp.sendto(spec_request(0x17, 2), s.addresses[0])
        st = spec_parse_run_status(udp.recvfrom(65535)[0])
        assert st["task_status"] == 4 and st["x"] == 15.0


def test_fleet_of_three(warehouse, udp):
    servers = start_fleet(3, SimConfig(ready=True), ports=[0])
    try:
        xs = set()
        for s in servers:
            udp.sendto(spec_request(0x17, 1), s.addresses[0])
            st = spec_parse_run_status(udp.recvfrom(65535)[0])
            xs.add((st["x"], st["y"]))
        assert len(xs) == 3
        assert len({s.ports[0] for s in servers}) == 3
    finally:
        for s in servers:
            s.stop()
    assert not any(s.running for s in servers)


def test_port_in_use_is_a_clean_error(server):
    from kctool.errors import KctoolError

    with pytest.raises(KctoolError):
        SimServer(SimConfig(), ports=[server.ports[0]], site=server.sim.site).start()


def test_stop_is_idempotent(warehouse):
    s = SimServer(SimConfig(), ports=[0], site=warehouse).start()
    s.stop()
    s.stop()
    assert not s.running
