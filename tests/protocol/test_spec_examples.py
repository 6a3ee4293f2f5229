"""Golden tests: every example packet of the spec, decoded and (where valid) re-encoded.

ONE table (`ROWS`) drives both directions. Each row names a spec example
(`spec_examples.SPEC_EXAMPLES`) and gives, decoded BY HAND from the field tables (not copied
from the decoder):

* the header the 28 bytes carry,
* the body fields the field table gives for the data bytes (reserved bytes are not fields),
* exactly the set of diagnostics (severity, code, datagram offset) the decoder must emit,
* how encoding the body must reproduce the bytes:
  - "exact": the example itself,
  - "fixed": the example after the documented ruling, built here by explicit byte edits
    (little-endian length, reserved bytes zeroed, trailing bytes dropped …),
  - "prefix": the example is a fragment; the encoded data area must start with its data,
  - None: the bytes are not a valid packet of that command (nothing to reproduce).

Some examples are wrong in ways no decoder can see (a 15-byte auth code, a reply copied from
its request); for those the table has the as-printed row (what the bytes say) and a
"/repaired" row (the documented repair). The two examples the spec gives only as a parse
listing (0xAE §8.1.2, 0xAF §8.2.2) are encode → decode rows built from the listed values,
with the data area written out by hand at the table's offsets.

docs/protocol-notes.md explains every deviation and ruling.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import pytest

from kctool import protocol as p
from kctool.protocol import Severity

_here = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("kctool_spec_examples", _here / "spec_examples.py")
spec_examples = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(spec_examples)
SPEC_EXAMPLES = spec_examples.SPEC_EXAMPLES
BY_ID = spec_examples.BY_ID

AUTH = bytes.fromhex("89 dc 0d b1 05 73 6d 42 9c 32 61 dd f5 4f 06 6f")
W, E, I = Severity.WARNING, Severity.ERROR, Severity.INFO


def printed(example_id: str) -> bytes:
    return bytes.fromhex(BY_ID[example_id]["hex"])


def edit(data: bytes, *changes: tuple[int, bytes]) -> bytes:
    """Overwrite bytes at datagram offsets (the documented corrections)."""
    out = bytearray(data)
    for offset, new in changes:
        out[offset:offset + len(new)] = new
    return bytes(out)


def le_length(data: bytes) -> bytes:
    """The datagram with its header data length rewritten little-endian from its real size."""
    return edit(data, (0x18, (len(data) - 28).to_bytes(2, "little")))


def header(command: int, message_type: int, data_length: int, *, exec_code: int = 0, sequence: int = 0,
           service: int = 0x10, version: int = 1, auth_code: bytes = AUTH) -> dict:
    return {"auth_code": auth_code, "version": version, "message_type": message_type, "sequence": sequence,
            "service": service, "command": command, "exec_code": exec_code, "data_length": data_length}


@dataclass
class Row:
    id: str  # pytest id
    example: str  # SPEC_EXAMPLES id
    data: bytes | None  # the datagram decoded; None: built by encoding `body` (hex=None examples)
    header: dict
    body: dict
    diagnostics: set  # {(severity, code, offset)}
    encode: str | None = None  # "exact" | "fixed" | "prefix" | None
    fixed: bytes | None = None  # expected encoding for "fixed"
    encode_body: dict | None = None  # body to encode, when it differs from `body`
    request: dict | None = None  # request body for decode(request=…)
    derived: dict | None = None  # expected Packet.derived
    #: expected data area of the encoding (hex=None rows), written by hand at the table's offsets
    data_hex: str | None = None
    #: spec deviation id -> diagnostic code it produces in THIS row (None: not diagnosable)
    deviations: dict = field(default_factory=dict)


# -- hand decodes -------------------------------------------------------------------------------

# 0x15 reply (§5.3.2), repaired by inserting the missing auth byte 6f at 0x0F.
_POS_0x15 = printed("5.3-reply")[:15] + b"\x6f" + printed("5.3-reply")[15:]
_BODY_0x15 = {
    "x": 30.760128810880932,                 # data+0x00 21 7b 3f cd 97 c2 3e 40
    "y": -16.97497235194661,                 # data+0x08 6a 1d be c9 97 f9 30 c0
    "angle": 0.010589982133976935,           # data+0x10 5e fb 71 57 33 b0 85 3f
    "confidence": 0.9640127420425415,        # data+0x18 00 00 00 40 31 d9 ee 3f
    "laser_count": 0, "valid_laser_count": 0, "matched_laser_count": 0, "matched_reflector_count": 0,
    "point_id": 1,                           # data+0x28 01 00
    "path_id": 24,                           # data+0x2A 18 00
    "advanced_area_id": 4,                   # data+0x2C 04 00 (the field the spec's listing drops)
    "avoid_group": 2,                        # data+0x2E 02 00
    "odom_x": -2.4068200266861286,           # data+0x30 54 cc af db 2a 41 03 c0
    "odom_y": 0.907522457785279,             # data+0x38 96 58 92 89 6c 0a ed 3f
    "odom_angle": 0.03478422962774985,       # data+0x40 00 e2 55 11 3d cf a1 3f
    "advanced_area_ids": [4],                # data+0x48 04 00 00 00 00 00 00 00 (0 = unused slot)
}

# 0x15 reply as printed: the header layout puts command 0x00 (write variable, request) at 0x15.
_GARBLED = printed("5.3-reply")
_BODY_0x15_AS_PRINTED = {
    # data+0x00 U8[16] "name": 7b 3f cd 97 c2 3e 40 6a 1d be c9 97 f9 30 c0 5e (not ASCII)
    "name": bytes.fromhex("7b3fcd97c23e406a1dbec997f930c05e").decode("ascii", "backslashreplace"),
    # data+0x10 "value": the remaining 63 bytes (the value's zero padding is not part of it)
    "value": bytes.fromhex("fb715733b0853f" "0000004031d9ee3f" "0000000000000000" "0100180004000200"
                           "54ccafdb2a4103c0" "965892896c0aed3f" "00e255113dcfa13f" "04"),
}

_BODY_0x17 = {
    "temperature": 0.0,
    "x": 30.76012882411063,                  # data+0x08 56 4d 78 cd 97 c2 3e 40
    "y": -16.974972332038934,                # data+0x10 b1 9c 68 c9 97 f9 30 c0
    "angle": 0.010589942602925714,           # data+0x18 98 2d 2b 09 2e b0 85 3f
    "battery": 0.0,
    "blocked": 0, "charging": 0, "mode": 1, "map_load_state": 0,
    "target_id": 1,                          # data+0x2C 01 00 00 00
    "speed": 0.0, "turn_speed": 0.0, "voltage": 0.0, "current": 0.0,
    "task_status": 4,                        # data+0x50
    "localisation_method": 0,                # data+0x51 (not in the table's 1..6)
    "map_version": 0,
    "mileage": 316.9969355442994,            # data+0x58 c6 6f af 72 f3 cf 73 40
    "run_time": 1162.5372190475464,          # data+0x60 00 00 c0 1c 26 2a 92 40
    "total_run_time": 395820.5467348099,     # data+0x68 00 40 db 2f b2 28 18 41
    "localisation_state": 1, "traffic_controlled": 0,
    "map_count": 0,                          # data+0x74 00 00 00 00
    "map_name": "0590d0bf-fac1-4315-9441-f2e76c2fe6b8",  # data+0x78 U8[64]
    "confidence": 0.988511323928833,         # data+0xB8 14 0f 7d 3f
}

_NAV_0x16 = {
    "operation": 0, "mode": 0, "specify_path": 0, "traffic_control": 0, "point_id": "",
    "path_start_id": 0, "path_end_id": 0, "target_x": 0.0, "target_y": 0.0, "target_theta": 0.0,
    "stop_at_next_point": 0,                 # later-edition field in reserved byte 0x1D
    "path_point_count": 3,                   # data+0x1E 03 00
    "path_points": [1, 2, 3],                # the count governs; the 4th id (4) is beyond it
    "speed_factor": 0.0,                     # later-edition field at 0x120
    "forbidden_count": 0, "forbidden_paths": [],
}

_SEGMENT = dict(dx=1, dy=1, heading=1, stop=0, laser_mask=0, speed=1, rotation_limit=0)

_ORDER_0xAE = {  # §8.1.2 listing
    "order_id": 3, "task_key": 2, "point_count": 2, "path_count": 1, "navigation_mode": 0,
    "points": [
        {"sequence": 1, "point_id": 1, "angle": 0.0, "angle_specified": 0, "action_count": 0, "actions": []},
        {"sequence": 1, "point_id": 2, "angle": 0.0, "angle_specified": 0, "action_count": 0, "actions": []},
    ],
    "paths": [
        {"sequence": 1, "path_id": 4, "fixed_angle": 0.0, "fix_angle_mode": 0, "posture": 0, "action_count": 0,
         "max_speed": 1.0, "max_angular_speed": 1.0, "actions": []},   # 00 00 80 3f = 1.0
    ],
}

_AGV_0xAF = {  # §8.2.2 listing
    "abnormal_count": 1, "action_count": 0, "info_count": 0,
    "location": {"x": 31.052627563476562,        # c8 6b f8 41
                 "y": -16.524749755859375,       # b0 32 84 c1
                 "theta": -0.011393380351364613,  # 4d ab 3a bc
                 "last_point_id": 2, "last_path_id": 4, "point_sequence": 0,
                 "confidence": 0},               # later-edition byte 0x18, not listed -> 0
    "running": {"speed": 0.0, "acceleration": 0.0, "angular_speed": 0.0, "work_mode": 1, "agv_state": 0,
                "ability_configured": 0},        # later-edition byte 0x0E, not listed -> 0
    "task": {"order_id": 0, "task_key": 0, "point_count": 0, "path_count": 0, "points": [], "paths": []},
    "battery": {"level": 0.3174999952316284,     # 5c 8f a2 3e
                "voltage": 48.0,                 # 00 00 40 42
                "current": -1.5,                 # 00 00 c0 bf
                "charge_state": 0},
    "abnormal_events": [{"event_code": 0x010A, "level": 2}],  # 0a 01, 02 00
    "actions": [],
    "infos": [],
}

ROWS = [
    # ---- §4 variables --------------------------------------------------------------------------
    Row("4.1-request", "4.1-request", printed("4.1-request"),
        header(0x00, 0, 272),
        {"name": "QR_ID", "value": b"\x01"},   # value 01 00 00 00 + 252 zeros; padding is not kept
        set(), encode="exact"),
    Row("4.1-reply", "4.1-reply", printed("4.1-reply"),
        header(0x00, 0, 272),                 # typed as a request, declares 272 bytes, carries none
        {},
        # the data ends with the header: "truncated" points at its last byte (never past the datagram)
        {(E, "length-mismatch", 0x18), (E, "truncated", 0x1C - 1)},
        deviations={"reply-typed-as-request": None, "length-mismatch": "length-mismatch"}),
    Row("4.1-reply/repaired", "4.1-reply", edit(printed("4.1-reply"), (0x11, b"\x01"), (0x18, b"\0\0")),
        header(0x00, 1, 0), {}, set(), encode="exact",
        deviations={"reply-typed-as-request": None, "length-mismatch": None}),  # both repaired
    Row("4.2-request", "4.2-request", printed("4.2-request"),
        header(0x01, 0, 16), {"name": "QR_ID"}, set(), encode="exact"),
    Row("4.2-reply", "4.2-reply", printed("4.2-reply"),
        header(0x01, 1, 0x1400),
        {"name": "QR_ID", "value": b"\x01"},   # 4 value bytes 01 00 00 00
        {(W, "big-endian-length", 0x18), (W, "short-value", 0x2C)},
        # the builder pads the value to U8[256]: the example's bytes, then 252 zeros
        encode="fixed", fixed=edit(printed("4.2-reply"), (0x18, (272).to_bytes(2, "little"))) + bytes(252),
        deviations={"big-endian-length": "big-endian-length", "short-value": "short-value"}),
    Row("4.3-request", "4.3-request", printed("4.3-request"),
        header(0x02, 0, 56),
        {"variable_count": 2, "value_id": 1, "variables": [
            {"name": "IsCarry", "member_count": 1, "members": [{"offset": 0, "length": 1}]},
            {"name": "QR_ID", "member_count": 1, "members": [{"offset": 0, "length": 4}]}]},
        set(), encode="exact"),
    Row("4.3-reply", "4.3-reply", printed("4.3-reply"),
        header(0x02, 1, 0x1000),
        {"value_id": 1, "total_length": 16, "values": bytes.fromhex("00000000 01000000")},
        {(W, "big-endian-length", 0x18)},
        encode="fixed", fixed=le_length(printed("4.3-reply")),
        request={"variable_count": 2, "value_id": 1, "variables": [
            {"name": "IsCarry", "members": [{"offset": 0, "length": 1}]},
            {"name": "QR_ID", "members": [{"offset": 0, "length": 4}]}]},
        derived={"members": [
            {"name": "IsCarry", "offset": 0, "length": 1, "raw": b"\x00", "value": 0},
            {"name": "QR_ID", "offset": 0, "length": 4, "raw": b"\x01\x00\x00\x00", "value": 1}]},
        deviations={"big-endian-length": "big-endian-length"}),
    Row("4.4-request", "4.4-request", printed("4.4-request"),
        header(0x03, 0, 60),
        {"variable_count": 2, "variables": [
            {"name": "IsCarry", "member_count": 1, "members": [{"offset": 0, "length": 1, "value": 1}]},
            {"name": "QR_ID", "member_count": 1, "members": [{"offset": 0, "length": 4, "value": 1}]}]},
        set(), encode="exact"),
    # ---- §5 laser navigation -------------------------------------------------------------------
    Row("5.1-request", "5.1-request", printed("5.1-request"),
        header(0x11, 0, 4), {"mode": 1}, set(), encode="exact"),
    Row("5.2-request", "5.2-request", printed("5.2-request"),
        header(0x14, 0, 24), {"x": 12.0, "y": 12.0, "angle": 1.0}, set(), encode="exact"),
    Row("5.3-reply", "5.3-reply", _GARBLED,
        # one byte short of auth code: the 28-byte layout sees garbage
        header(0x00, 0, 80, sequence=0x1000, service=0x15, auth_code=_GARBLED[:16]),
        _BODY_0x15_AS_PRINTED,
        {(W, "bad-service", 0x14), (W, "reserved-nonzero", 0x1A), (E, "length-mismatch", 0x18),
         (W, "not-ascii", 0x1C), (W, "short-value", 0x2C)},
        deviations={"auth-code-15-bytes": "bad-service", "big-endian-length": None,
                    "parse-listing-misaligned": None, "parse-listing-missing-field": None}),
    Row("5.3-reply/repaired", "5.3-reply", _POS_0x15,
        header(0x15, 1, 0x5000), _BODY_0x15,
        {(W, "big-endian-length", 0x18)},
        encode="fixed", fixed=le_length(_POS_0x15),
        deviations={"auth-code-15-bytes": None, "big-endian-length": "big-endian-length",
                    "parse-listing-misaligned": None, "parse-listing-missing-field": None}),
    Row("5.4-request", "5.4-request", printed("5.4-request"),
        header(0x16, 0, 432), _NAV_0x16,
        {(W, "count-mismatch", 0x1C + 0x20 + 3 * 2)},   # the 4th id, beyond the count
        # the count governs: the corrected datagram has the 4th id slot zeroed
        encode="fixed", fixed=edit(printed("5.4-request"), (0x42, b"\0\0")),
        deviations={"count-mismatch": "count-mismatch", "inconsistent-flags": None}),
    Row("5.5-reply", "5.5-reply", printed("5.5-reply"),
        header(0x17, 1, 0xC000), _BODY_0x17,   # data+0xBC..0xBF: the declared zero padding (finding 7)
        {(W, "big-endian-length", 0x18),
         (W, "reserved-nonzero", 0x1C + 0x72),
         (W, "enum-unknown", 0x1C + 0x51)},           # positioning mode 0 is not in the table (1..6)
        # corrected: little-endian length of 192 (the padded form real controllers send), reserved 0x72 zeroed
        encode="fixed",
        fixed=edit(printed("5.5-reply"), (0x18, (192).to_bytes(2, "little")), (0x1C + 0x72, b"\0\0")),
        deviations={"big-endian-length": "big-endian-length", "trailing-bytes": None,
                    "reserved-nonzero": "reserved-nonzero", "enum-unknown": "enum-unknown",
                    "parse-listing-misaligned": None}),
    Row("5.6-reply", "5.6-reply", printed("5.6-reply"),
        header(0x1D, 1, 0xC000),
        {"status": 4, "target_id": 1},        # the arrays are cut short
        {(E, "length-mismatch", 0x18), (E, "truncated", 0x1C + 0x08)},
        encode="prefix", encode_body={"status": 4, "target_id": 1, "passed_points": [], "remaining_points": []},
        deviations={"wrong-length": "length-mismatch", "truncated": "truncated", "parse-listing-extra": None}),
    # ---- §6 QR navigation ----------------------------------------------------------------------
    Row("6.3-reply", "6.3-reply", printed("6.3-reply"),
        header(0xF2, 1, 0x1400),
        {"run_status": 0x0A, "waiting": 0, "heading": 1800, "last_tag_id": 10, "dx": 0.0, "dy": 0.0,
         "waiting_tag_id": 10},
        {(W, "big-endian-length", 0x18)},
        encode="fixed", fixed=le_length(printed("6.3-reply")),
        deviations={"big-endian-length": "big-endian-length", "parse-listing-label": None}),
    Row("6.4-request", "6.4-request", printed("6.4-request"),
        header(0xF5, 0, 48),
        {"total_segments": 2, "angle_limit_enabled": 0, "angle_limit": 0, "segment_offset": 1,
         "segment_count": 1,
         "segments": [dict(end_tag_id=12, segment_id=1, **_SEGMENT)],
         # the second Landmark (end tag 14, segment 2) lies beyond the count
         "trailing": bytes.fromhex("0e00 0200 0100 0100 0100 00 00 0100 00 00")},
        {(W, "trailing-bytes", 0x1C + 0x20)},
        # the count governs: the corrected datagram carries one Landmark (data length 0x20)
        encode="fixed", fixed=edit(printed("6.4-request")[:0x1C + 0x20], (0x18, b"\x20\x00")),
        deviations={"count-mismatch": "trailing-bytes", "batch-offset": None, "parse-listing-order": None}),
    Row("6.4-reply", "6.4-reply", printed("6.4-reply"),
        header(0xF5, 1, 0x1000, exec_code=0x84),
        {"total_segments": 2, "angle_limit_enabled": 0, "angle_limit": 0,
         "trailing": bytes.fromhex("01000100")},
        {(W, "big-endian-length", 0x18), (I, "exec-code", 0x16), (W, "trailing-bytes", 0x1C + 0x0C)},
        encode="fixed", fixed=edit(printed("6.4-reply")[:-4], (0x18, (12).to_bytes(2, "little"))),
        deviations={"big-endian-length": "big-endian-length", "trailing-bytes": "trailing-bytes"}),
    # ---- §8 dispatch: parse listings only --------------------------------------------------------
    Row("8.1-request", "8.1-request", None,
        header(0xAE, 0, 80), _ORDER_0xAE, set(),
        data_hex=("03000000 02000000 02 01 00 00"                             # order 3, key 2, 2 points, 1 path, mode 0
                  "01000000 01000000 00000000 00 00 000000000000"              # point: seq 1, id 1
                  "01000000 02000000 00000000 00 00 000000000000"              # point: seq 1, id 2
                  "01000000 04000000 00000000 00 00 00 00 0000803f 0000803f 00000000"),  # path: seq 1, id 4
        deviations={"hex-missing": None, "duplicate-sequence": None}),
    Row("8.2-reply", "8.2-reply", None,
        header(0xAF, 1, 100), _AGV_0xAF, set(),
        data_hex=("01 00 00 00"                                                # 1 event, 0 actions, 0 infos
                  "c86bf841 b03284c1 4dab3abc 02000000 04000000 00000000 0000000000000000"  # location (32)
                  "00000000 00000000 00000000 01 00 000000000000"              # running (20)
                  "00000000 00000000 00 00 0000"                               # task (12)
                  "5c8fa23e 00004042 0000c0bf 00 00000000000000"               # battery (20)
                  "0a01 0200 0000000000000000"),                               # abnormal event (12)
        deviations={"hex-missing": None}),
]


def _encoder(message_type: int) -> Callable[..., bytes]:
    return p.encode_reply if message_type == 1 else p.encode_request


def _diag_set(packet) -> set:
    return {(d.severity, d.code, d.offset) for d in packet.diagnostics}


def _without_trailing(body: dict) -> dict:
    return {k: v for k, v in body.items() if k != "trailing"}


@pytest.mark.usefixtures("both_codec_paths")  # with the fast paths and without
@pytest.mark.parametrize("row", ROWS, ids=[r.id for r in ROWS])
def test_spec_example(row: Row) -> None:
    example = BY_ID[row.example]
    h = row.header

    if row.data is None:  # a listing-only example: encode the listed values first
        assert example["hex"] is None
        kwargs = {"exec_code": h["exec_code"]} if h["message_type"] == 1 else {}
        if "enum-unknown" in row.deviations:  # re-encoding a value outside the table needs the fault mode
            kwargs["unchecked"] = True
        data = _encoder(h["message_type"])(h["command"], row.body, sequence=h["sequence"],
                                           auth_code=h["auth_code"], **kwargs)
        expected = bytes.fromhex(row.data_hex.replace(" ", ""))
        assert data[28:].hex(" ") == expected.hex(" "), "encoded data area differs from the hand layout"
        assert data[:28].hex(" ") == p.build_datagram(h["command"], h["message_type"], expected,
                                                      exec_code=h["exec_code"])[:28].hex(" ")
    else:
        data = row.data

    # decode -------------------------------------------------------------------------------------
    packet = p.decode(data, request=row.request)
    assert packet.header == h
    assert packet.body == row.body
    if row.derived is not None:
        assert packet.derived == row.derived

    # encode -------------------------------------------------------------------------------------
    if row.encode is not None:
        kwargs = {"exec_code": h["exec_code"]} if h["message_type"] == 1 else {}
        if "enum-unknown" in row.deviations:  # re-encoding a value outside the table needs the fault mode
            kwargs["unchecked"] = True
        body = row.encode_body if row.encode_body is not None else _without_trailing(row.body)
        out = _encoder(h["message_type"])(example["command"], body, sequence=h["sequence"],
                                          auth_code=h["auth_code"], **kwargs)
        if row.encode == "exact":
            assert out.hex(" ") == data.hex(" ")
        elif row.encode == "fixed":
            assert row.fixed is not None
            assert out.hex(" ") == row.fixed.hex(" ")
        elif row.encode == "prefix":
            assert out[28:28 + len(data) - 28].hex(" ") == data[28:].hex(" ")
        else:  # pragma: no cover - table typo
            raise AssertionError(row.encode)

    # diagnostics last, so a disagreement here does not hide the checks above ------------------
    got = _diag_set(packet)
    assert got == row.diagnostics, (
        f"diagnostics differ: missing {sorted(map(str, row.diagnostics - got))}, "
        f"unexpected {sorted(map(str, got - row.diagnostics))}")


# -- the table covers the examples module ------------------------------------------------------


def test_every_example_has_a_row() -> None:
    assert {e["id"] for e in SPEC_EXAMPLES} == {r.example for r in ROWS}


@pytest.mark.parametrize("row", ROWS, ids=[r.id for r in ROWS])
def test_row_accounts_for_every_deviation(row: Row) -> None:
    """Each row says, for every deviation of its example, which diagnostic it produces."""
    example = BY_ID[row.example]
    assert set(row.deviations) == {d for d, _ in example["deviations"]}
    codes = {c for _, c, _ in row.diagnostics}
    for deviation, code in row.deviations.items():
        if code is not None:
            assert code in codes, f"{deviation} should show as {code}"


def test_examples_module_is_plain_data() -> None:
    for e in SPEC_EXAMPLES:
        assert set(e) == {"id", "section", "command", "direction", "hex", "spec_parse", "deviations"}
        assert e["direction"] in ("request", "reply")
        if e["hex"] is not None:
            assert e["hex"] == " ".join(e["hex"].split())
            bytes.fromhex(e["hex"])
        for label, value in e["spec_parse"]:
            assert isinstance(label, str) and isinstance(value, str)
        for deviation, text in e["deviations"]:
            assert deviation and text


def test_strict_mode_escalates_the_big_endian_length() -> None:
    packet = p.decode(printed("6.3-reply"), strict=True)
    assert {(d.severity, d.code) for d in packet.diagnostics} == {(E, "big-endian-length")}
