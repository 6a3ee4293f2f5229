"""`kctool sim` as a field client sees it: UDP only, struct code written from the spec.

This module imports nothing from kctool, on purpose: every layout below is typed from
udp2-protocol.txt / supplement.md (section numbers in the comments), so a change to the
registry cannot silently drift the simulator away from what clients written against real
controllers expect. It starts ``python -m kctool sim --accept-any-auth --variables FILE
--ready`` on free loopback ports and checks, for every command, the reply header (echoes,
reserved bytes zero, data length as sent) and the reply's data length from the spec's table,
plus the field quirks of issue 12: a 192-byte 0x17, any authorisation code, field-style
variable names like ``Screen.ForkUp`` and values sent short or padded.
"""

from __future__ import annotations

import os
import re
import signal
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VARIABLES = REPO / "kctool" / "resources" / "sim" / "field-variables.csv"

# §3.1 header: auth U8[16], version U8, type U8, sequence U16, service U8, command U8, exec U8,
# reserved U8, data length U16 (little-endian, §2), reserved U8[2]; data at 0x1C
HEADER = struct.Struct("<16sBBHBBBBH2s")
SPEC_CODE = bytes.fromhex("89dc0db105736d429c3261ddf54f066f")
FIELD_CODE = bytes.fromhex("a1b2c3d4e5f60718293a4b5c6d7e8f90")  # a per-vehicle code, not the spec's
OTHER_CODE = bytes(range(0xF0, 0x100))
REFUSED_UNDERSTOOD = {0x02, 0x03, 0x04, 0x05, 0xFF}  # exec codes saying the request was not understood


def name16(text: str) -> bytes:
    return text.encode("ascii").ljust(16, b"\0")


def align4(n: int) -> int:
    return (n + 3) // 4 * 4


# -- the simulator, as a subprocess -------------------------------------------------------------

@pytest.fixture(scope="module")
def sim():
    if not VARIABLES.is_file():
        pytest.skip(f"sample variables file missing: {VARIABLES}")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen(
        [sys.executable, "-m", "kctool", "sim", "--port", "0", "--no-prompt", "--ready", "--accept-any-auth",
         "--variables", str(VARIABLES)],
        cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        banner = proc.stdout.readline()
        ports = [int(x) for x in re.findall(r"127\.0\.0\.1:(\d+)", banner)]
        assert ports, f"no banner: {banner!r} {proc.stderr.read() if proc.poll() is not None else ''}"
        yield ("127.0.0.1", ports[0]), proc
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.communicate()


class Client:
    def __init__(self, addr) -> None:
        self.addr = addr
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(3.0)
        self.seq = 100

    def exchange(self, command: int, data: bytes = b"", auth: bytes = FIELD_CODE) -> tuple[dict, bytes]:
        """One request; the reply with our sequence and command (pushes, sequence 0, are skipped)."""
        self.seq += 1
        request = HEADER.pack(auth, 1, 0, self.seq, 0x10, command, 0, 0, len(data), b"\0\0") + data
        self.sock.sendto(request, self.addr)
        deadline = time.monotonic() + 3.0
        while True:
            self.sock.settimeout(max(0.05, deadline - time.monotonic()))
            raw, _ = self.sock.recvfrom(65535)
            h = parse_header(raw)
            if h["sequence"] == self.seq and h["command"] == command:
                return h, raw[28:]
            assert time.monotonic() < deadline, f"no reply to 0x{command:02X}"

    def close(self) -> None:
        self.sock.close()


def parse_header(raw: bytes) -> dict:
    assert len(raw) >= 28, f"{len(raw)}-byte reply"
    auth, ver, mtype, seq, service, cmd, exec_code, rsv, length, rsv2 = HEADER.unpack_from(raw)
    return {"auth": auth, "version": ver, "type": mtype, "sequence": seq, "service": service, "command": cmd,
            "exec": exec_code, "reserved": rsv, "length": length, "reserved_2": rsv2, "size": len(raw) - 28}


@pytest.fixture
def client(sim):
    c = Client(sim[0])
    yield c
    c.close()


# -- expected reply data lengths, from the spec's tables ---------------------------------------

def af_length(d: bytes) -> int:
    """§8.2 0xAF: counts, LocationStatusInfo 32, RunningStatusInfo 20, TaskStatusInfo 12 + 8 per
    point + 8 per path, BatteryStatusInfo 20, 12 per abnormal event, 12 per action, infos."""
    abnormal, actions, infos = d[0], d[1], d[2]
    task = 4 + 32 + 20
    points, paths = d[task + 8], d[task + 9]
    n = task + 12 + 8 * points + 8 * paths + 20 + 12 * abnormal + 12 * actions
    for _ in range(infos):
        size = struct.unpack_from("<H", d, n)[0]
        n += 4 + align4(size)
    return n


FIXED = {  # reply data bytes per the spec's tables (0 = "应答数据格式：无")
    0x00: 0, 0x01: 16 + 256, 0x03: 0, 0x11: 0, 0x14: 0, 0x15: 0x50, 0x16: 0, 0x17: 0xC0, 0x1D: 0x200, 0x1F: 0,
    0xF0: 0, 0xF1: 0, 0xF2: 0x14, 0xF5: 0x0C, 0xF6: 0x0C, 0xF8: 0x20, 0xE0: 0, 0xE1: 0, 0xE2: 0x14,
    0xE3: 4, 0xAE: 0, 0xB1: 64 + 1, 0xB2: 0, 0xB7: 0, 0xB9: 0, 0x71: 0,
}
COMPUTED = {
    0x02: lambda d: struct.unpack_from("<H", d, 4)[0],  # §4.3 "应答数据总长度": the whole data area
    0xF7: lambda d: 0x18 + 16 * struct.unpack_from("<H", d, 0x0A)[0],
    0xAF: af_length,
    0xB0: lambda d: 4 + 0x48 * d[0],  # §8.3 LoadStatusInfo is 0x48 bytes
    0x70: lambda d: 4 + 4 * d[1],  # supplement: U8 request, U8 count, U8[2], count × PATH (U16, U16)
}

SEG_F5 = struct.pack("<HHhhHBBHBB", 12, 1, 0, 0, 0, 0, 0, 50, 0, 0)  # §6.2/6.4 Landmark, 16 bytes
REQUESTS = {  # one valid request per command, typed from the tables
    0x00: name16("Screen.ForkDown") + b"\x01".ljust(256, b"\0"),                      # §4.1
    0x01: name16("Screen.ForkUp"),                                                   # §4.2
    0x02: struct.pack("<B3xI", 1, 7) + name16("Screen.ForkUp") + struct.pack("<IHH", 1, 0, 1),  # §4.3
    0x03: struct.pack("<B3x", 1) + name16("B2GW") + struct.pack("<IHHI", 1, 0, 4, 99),   # §4.4
    0x11: struct.pack("<B3x", 1),                                                    # §5.1 automatic
    0x14: struct.pack("<ddd", 5.0, 0.0, 0.0),                                        # §5.2
    0x15: b"", 0x17: b"", 0x1D: b"", 0x1F: b"",
    0x16: struct.pack("<BBBB8sHHfffBBH", 1, 0, 0, 0, b"", 0, 0, 0.0, 0.0, 0.0, 0, 0, 0)
          + bytes(2 * 128) + bytes(4) + bytes(8) + struct.pack("<B3x", 0) + bytes(4 * 32),  # §5.4 cancel, 432 B
    0xF0: struct.pack("<BB2x", 0x02, 0),                                             # §6.1 cancel
    0xF1: struct.pack("<HBBhh", 1, 0, 0, 0, 0) + SEG_F5,                             # §6.2
    0xF2: b"",
    0xF5: struct.pack("<HBB8xHH", 1, 0, 0, 0, 1) + SEG_F5,                            # §6.4
    0xF6: struct.pack("<HBB8xHH", 1, 0, 0, 0, 1) + bytes(20),                         # §6.5, one 20-byte segment
    0xF7: struct.pack("<IHHHH12x", 12, 0x02, 1, 0, 0),                               # §6.6 control only
    0xF8: b"", 0xE2: b"",
    0xE0: struct.pack("<HHf8x", 0, 0, 0.0),                                          # §7.1 empty task
    0xE1: struct.pack("<B3x", 0x02),                                                 # §7.2 cancel
    0xE3: struct.pack("<hhfHBB", 0, 0, 0.0, 1, 0, 0),                                # §7.4 onto point 1
    0xAE: struct.pack("<IIBBBB", 1, 1, 0, 0, 0, 0),                                  # §8.1 (refused: no points)
    0xAF: b"", 0xB0: b"", 0x70: b"",
    0xB1: struct.pack("<HHI8x", 0xAF, 200, 600) + bytes(16 * 7) + name16("conf").ljust(64, b"\0"),  # §8.4
    0xB2: struct.pack("<HBBIB3x", 0x0001, 0, 0, 1, 8) + bytes(8),                     # §8.5 an action, 8 param bytes
    0xB7: struct.pack("<H2x", 0),                                                    # §8.6 no abilities
    0xB9: struct.pack("<B3x", 0),                                                    # §8.7 no vehicles
    0x71: struct.pack("<BB2x", 1, 0),                                                # supplement
}
ALL_COMMANDS = sorted(set(FIXED) | set(COMPUTED))


def check_reply(h: dict, data: bytes, command: int, auth: bytes, seq: int) -> None:
    assert (h["version"], h["type"], h["service"], h["command"], h["sequence"]) == (1, 1, 0x10, command, seq)
    assert h["auth"] == auth, "with --accept-any-auth the reply repeats the request's code"
    assert h["reserved"] == 0 and h["reserved_2"] == b"\0\0", "reserved header bytes are zero (0x17, 0x1A)"
    assert h["length"] == h["size"], "data_length is little-endian and matches the data"


@pytest.mark.parametrize("command", ALL_COMMANDS, ids=lambda c: f"0x{c:02X}")
def test_every_command_has_the_spec_reply_length(client, command):
    data = REQUESTS[command]
    h, reply = client.exchange(command, data)
    check_reply(h, reply, command, FIELD_CODE, client.seq)
    assert h["exec"] not in REFUSED_UNDERSTOOD, f"exec 0x{h['exec']:02X}: the hand-built request was not understood"
    expected = FIXED[command] if command in FIXED else COMPUTED[command](reply)
    if h["exec"] == 0:
        assert len(reply) == expected
    else:  # a refusal carries no data, or the reply's own layout
        assert len(reply) in (0, expected)


def test_run_status_is_192_bytes_padded_with_zeros_and_says_ready(client):
    deadline = time.monotonic() + 5.0
    while True:  # an earlier test may have relocated it (0xE3): "locating" (2) for a second, then "done"
        h, d = client.exchange(0x17)
        if d[0x70] != 2 or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    assert h["exec"] == 0 and len(d) == 0xC0 and h["length"] == 0xC0
    assert d[0xBC:0xC0] == bytes(4)                      # after the 0xB8 FLOAT32: the 4 bytes real controllers send
    assert d[0x54:0x58] == bytes(4) and d[0x72:0x74] == bytes(2)  # reserved U8[4] and U8[2] of §5.5
    x, y = struct.unpack_from("<dd", d, 0x08)
    battery = struct.unpack_from("<d", d, 0x20)[0]
    mode, map_state = d[0x2A], d[0x2B]
    loc_method, loc_state = d[0x51], d[0x70]
    assert mode == 1 and map_state == 0 and loc_state == 3 and 1 <= loc_method <= 6  # --ready: relocated, done
    assert 0.0 <= battery <= 1.0 and all(v == v for v in (x, y))
    assert d[0x78:0xB8].split(b"\0", 1)[0].decode("ascii")          # the map name
    confidence = struct.unpack_from("<f", d, 0xB8)[0]
    assert 0.0 < confidence <= 1.0


@pytest.mark.parametrize("auth", [FIELD_CODE, OTHER_CODE, SPEC_CODE], ids=["field", "other", "spec"])
def test_any_auth_code_is_answered_with_that_code(client, auth):
    h, d = client.exchange(0x17, auth=auth)
    check_reply(h, d, 0x17, auth, client.seq)
    assert h["exec"] == 0 and len(d) == 0xC0


def test_field_style_variables_read_write_short_and_padded(client):
    # 0x00 written short: name + the value's own byte (17 data bytes), as field clients send it
    h, d = client.exchange(0x00, name16("Screen.ForkUp") + b"\x01")
    assert h["exec"] == 0 and d == b""
    h, d = client.exchange(0x01, name16("Screen.ForkUp"))
    assert h["exec"] == 0 and len(d) == 272 and d[:16] == name16("Screen.ForkUp")
    assert d[16:20] == b"\x01\0\0\0" and d[20:] == bytes(252)  # declared 4 bytes, padded to U8[256]
    # 0x00 padded to the full U8[256]
    h, _ = client.exchange(0x00, name16("B2GW") + struct.pack("<I", 0x01020304).ljust(256, b"\0"))
    assert h["exec"] == 0
    # 0x02: two members, each padded to 4 bytes, in request order (§4.3)
    req = struct.pack("<B3xI", 2, 9) + name16("B2GW") + struct.pack("<IHH", 1, 0, 4) \
        + name16("Button.TopLimit") + struct.pack("<IHH", 1, 0, 1)
    h, d = client.exchange(0x02, req)
    assert h["exec"] == 0
    value_id, total = struct.unpack_from("<IH", d, 0)
    assert value_id == 9 and total == len(d) == 8 + 4 + 4
    assert d[8:12] == struct.pack("<I", 0x01020304) and d[12:16] == b"\0\0\0\0"
    # 0x03 writes a member; 0x01 reads it back
    write = struct.pack("<B3x", 1) + name16("Button.TopLimit") + struct.pack("<IHHI", 1, 0, 1, 1)
    h, _ = client.exchange(0x03, write)
    assert h["exec"] == 0
    h, d = client.exchange(0x01, name16("Button.TopLimit"))
    assert h["exec"] == 0 and d[16] == 1


def test_zero_variable_reads_as_zero_bytes_and_unknown_names_fail(client):
    h, d = client.exchange(0x01, name16("Screen.ForkDown"))
    assert h["exec"] == 0 and len(d) == 272
    h, d = client.exchange(0x00, name16("Screen.Nope") + b"\x01")
    assert h["exec"] == 0x01 and d == b""
    h, d = client.exchange(0x01, name16("Screen.Nope"))
    assert h["exec"] == 0x01


def test_navigation_status_reports_512_bytes(client):
    h, d = client.exchange(0x1D)
    assert h["exec"] == 0 and len(d) == 512
    status = d[0]
    assert 0 <= status <= 7 and d[1:4] == bytes(3) and d[6:8] == bytes(2)
