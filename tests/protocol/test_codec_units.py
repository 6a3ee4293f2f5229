"""Specific codec behaviours: whole, truncated and extended inputs; overrides; limits; explain."""

from __future__ import annotations

import pytest

from kctool import protocol as p
from kctool.errors import LocalProtocolError, RemoteProtocolError
from kctool.protocol.explain import explain_text, spans_at


def codes(packet):
    return [d.code for d in packet.diagnostics]


def test_short_datagram_keeps_the_header_fields_it_has():
    full = p.encode_request(0x17, sequence=0x1234)
    pk = p.decode(full[:20])
    assert not pk.ok and "truncated" in codes(pk)
    assert pk.header["version"] == 1 and pk.header["message_type"] == 0 and pk.header["sequence"] == 0x1234
    assert pk.errors()[0].offset is not None


def test_truncated_body_decodes_what_is_there():
    data = p.encode_request(0xF5, {"total_segments": 2, "segments": [{"end_tag_id": 5}, {"end_tag_id": 6}]})
    cut = p.build_datagram(0xF5, 0, data[28:-10])  # header length agrees; the data is cut
    pk = p.decode(cut)
    assert pk.body["segments"][0]["end_tag_id"] == 5
    assert pk.body["segments"][1]["end_tag_id"] == 6  # the second segment's first fields survive
    err = next(d for d in pk.diagnostics if d.code == "truncated")
    # the data ends at 28 + 16 + 16 + 6 = len(cut): the finding points at the last byte there is
    # (issue 14 §5: never an offset outside the datagram)
    assert err.field.startswith("body.segments[1].") and err.offset == 28 + 16 + 16 + 6 - 1 == len(cut) - 1
    with pytest.raises(RemoteProtocolError, match="segment_count. says 2, but the data holds only 1"):
        pk.raise_for_errors()


def test_declared_length_disagreements():
    good = p.encode_request(0x11, {"mode": 1})
    longer = good + b"\xAA\xBB"
    assert codes(p.decode(longer)) == ["length-mismatch", "trailing-bytes"]
    big = p.build_datagram(0x11, 0, good[28:], big_endian_length=True)
    pk = p.decode(big)
    assert codes(pk) == ["big-endian-length"] and pk.body["mode"] == 1
    shorter = p.build_datagram(0x11, 0, good[28:], overrides={"data_length": 9})
    assert "length-mismatch" in [d.code for d in p.decode(shorter).errors()]


def test_header_problems_are_named():
    data = p.build_datagram(0x99, 0, b"", overrides={"version": 2, "service": 0x11, "reserved": b"\x01"})
    pk = p.decode(data)
    assert set(codes(pk)) == {"bad-version", "bad-service", "reserved-nonzero", "unknown-command"}
    assert {d.offset for d in pk.diagnostics} == {0x10, 0x14, 0x17, 0x15}
    bad_type = p.build_datagram(0x17, 7, b"")
    assert "bad-message-type" in [d.code for d in p.decode(bad_type).errors()]


def test_strict_turns_warnings_into_errors():
    data = p.build_datagram(0x11, 0, bytes([1, 0, 0, 9]))  # reserved byte set
    assert p.decode(data).ok
    assert not p.decode(data, strict=True).ok


def test_enum_outside_its_codes_is_kept_and_warned():
    data = p.build_datagram(0x11, 0, bytes([7, 0, 0, 0]))
    pk = p.decode(data)
    assert pk.body["mode"] == 7 and codes(pk) == ["enum-unknown"] and pk.diagnostics[0].offset == 28


def test_counts_are_derived_unless_overridden_for_fault_testing():
    body = {"segment_count": 9, "segments": [{}, {}]}
    assert p.decode(p.encode_request(0xF1, body)).body["segment_count"] == 2
    faulty = p.encode_request(0xF1, body, keep_counts=True)
    pk = p.decode(faulty)
    assert pk.body["segment_count"] == 9 and "count-mismatch" in [d.code for d in pk.errors()]


def test_data_area_limit_is_refused_clearly():
    segs = [{"end_tag_id": i} for i in range(30)]
    assert len(p.encode_request(0xF5, {"segments": segs})) == 28 + 16 + 30 * 16
    big = {"variables": [{"name": f"v{i}", "members": [{"offset": 0, "length": 4}] * 4} for i in range(10)]}
    with pytest.raises(LocalProtocolError, match="at most 512"):
        p.encode_request(0x03, big)


def test_unknown_action_types_keep_raw_parameters():
    body = {"action_type": 0x44, "action_id": 3, "params": b"\x01\x02\x03\x04\x05"}
    pk = p.decode(p.encode_request(0xB2, body))
    assert pk.ok and pk.body["params"] == b"\x01\x02\x03\x04\x05" and pk.body["param_size"] == 5
    assert len(pk.raw) == 28 + 12 + 8  # padded to 4 bytes


def test_wrong_types_name_the_field():
    with pytest.raises(LocalProtocolError, match=r"segments\[0\]\.speed: expected an integer"):
        p.encode_request(0xF1, {"segments": [{"speed": 1.5}]})
    with pytest.raises(LocalProtocolError, match="not ASCII"):
        p.encode_request(0x01, {"name": "变量"})
    with pytest.raises(LocalProtocolError, match="expected a list"):
        p.encode_request(0xF1, {"segments": 3})
    with pytest.raises(LocalProtocolError, match="expected a number"):
        p.encode_request(0x14, {"x": "1"})
    with pytest.raises(LocalProtocolError, match="no such field"):
        p.encode_request(0x14, {"z": 1.0})
    with pytest.raises(LocalProtocolError, match="no data"):
        p.encode_request(0x17, {"x": 1.0})


def test_explain_spans_link_bytes_and_fields_both_ways():
    data = p.encode_request(0xF1, {"segments": [{"end_tag_id": 7, "speed": 30}]})
    pk = p.decode(data, explain=True)
    by_path = {s.path: s for s in pk.spans}
    speed = by_path["body.segments[0].speed"]
    assert (speed.offset, speed.size, speed.value) == (28 + 8 + 12, 2, 30)
    assert data[speed.offset:speed.offset + 2] == (30).to_bytes(2, "little")
    covering = [s.path for s in spans_at(pk.spans, speed.offset)]
    assert covering == ["body.segments", "body.segments[0]", "body.segments[0].speed"]
    text = explain_text(pk)
    assert "speed [U16] speed = 30 cm/s" in text


def test_header_only_decode_is_fast_path_consistent():
    data = p.encode_reply(0x17, {}, sequence=77, exec_code=0x80)
    assert p.decode_header(data)["sequence"] == 77
    assert p.decode_header(data)["exec_code"] == 0x80
    assert p.decode_header(data[:27]) is None


def test_count_ranges_hold_both_ways():
    # decode: a count outside its range is reported (0xF1 takes at most 30 segments)
    raw = p.encode_request(0xF1, {"segments": [{}] * 31}, unchecked=True)
    assert "out-of-range" in codes(p.decode(raw))
    # encode: a table below its count's minimum is refused, a missing one takes the minimum
    with pytest.raises(LocalProtocolError, match="at least 1 required"):
        p.encode_request(0xF5, {"segments": []})
    assert p.decode(p.encode_request(0xF5)).body["segment_count"] == 1
