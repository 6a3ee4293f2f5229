"""The codec's generated fast paths: the same answers as the general code, findings without a
second attempt, source that tracebacks and `inspect` can show, and a switch to turn them off."""

from __future__ import annotations

import inspect
import linecache
import os
import subprocess
import sys
import traceback

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol import codec
from kctool.protocol.codec import encode_body
from kctool.protocol.plan import compile_layout
from kctool.protocol.schema import schema_of

from spec_examples import SPEC_EXAMPLES, example_bytes
from strategies import values_for

#: tests of the fast paths themselves; the rest also run with KCTOOL_NO_FASTPATH=1 (both() then
#: compares the general path with itself, and the golden tests elsewhere check it)
needs_fast = pytest.mark.skipif(not p.fast_paths_enabled(),
                                reason="KCTOOL_NO_FASTPATH=1: this tests the fast paths themselves")

LAYOUTS = [(c, mt) for c in p.REGISTRY for mt in (0, 1) if c.layout(mt) is not None]
IDS = [f"{c.hex}-{'reply' if mt else 'request'}" for c, mt in LAYOUTS]


def both(data: bytes, **kw):
    """decode() with the fast paths, then without them."""
    fast = p.decode(data, **kw)
    old = p.set_fast_paths(False)
    try:
        general = p.decode(data, **kw)
    finally:
        p.set_fast_paths(old)
    return fast, general


def same(a: p.Packet, b: p.Packet) -> None:
    assert a.header == b.header
    assert repr(a.body) == repr(b.body)  # (repr: a mutated float may be NaN, never equal to itself)
    assert list(a.body) == list(b.body)  # keys in wire order both ways
    assert a.diagnostics == b.diagnostics
    assert a.derived == b.derived


WITH_BYTES = [e for e in SPEC_EXAMPLES if e.get("hex")]


@pytest.mark.parametrize("example", WITH_BYTES, ids=[e["id"] for e in WITH_BYTES])
def test_spec_examples_decode_the_same_with_and_without_fast_paths(example):
    same(*both(example_bytes(example["id"])))


@pytest.mark.parametrize(("command", "mtype"), LAYOUTS, ids=IDS)
def test_mutated_datagrams_decode_the_same_both_ways(command, mtype):
    """Valid values, then bytes flipped anywhere: every finding (enum-unknown, reserved-nonzero,
    out-of-range, not-ascii, counts, lengths) is the same, in the same order, both ways."""
    info = schema_of(command.layout(mtype))

    @settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(values_for(info), st.lists(st.tuples(st.integers(0, 600), st.integers(0, 255)), max_size=6))
    def check(value, flips):
        try:
            data = bytearray(p.build_datagram(command.code, mtype, encode_body(command, mtype, value)))
        except LocalProtocolError:  # only the 512-byte limit refuses a generated value
            return
        for pos, byte in flips:
            data[28 + pos % max(len(data) - 28, 1) if len(data) > 28 else pos % len(data)] = byte
        same(*both(bytes(data)))

    check()


@needs_fast
def test_spec_0x17_example_findings_come_from_the_fast_path_alone(monkeypatch):
    """The spec's 0x17 reply (method 0, reserved 01 00, big-endian length) is read in place
    once: the general decoder is never entered, and only the failed fields are reported."""
    data = example_bytes("5.5-reply")
    calls = []
    real = codec.decode_area
    monkeypatch.setattr(codec, "decode_area", lambda *a, **k: calls.append(a) or real(*a, **k))
    pk = p.decode(data)
    assert calls == []
    assert [(d.code, d.offset, d.field) for d in pk.diagnostics] == [
        ("big-endian-length", 0x18, "header.data_length"),
        ("enum-unknown", 0x1C + 0x51, "body.localisation_method"),
        ("reserved-nonzero", 0x1C + 0x72, "body.reserved_2"),
    ]
    assert pk.body["localisation_method"] == 0 and pk.body["map_name"] == "0590d0bf-fac1-4315-9441-f2e76c2fe6b8"


@needs_fast
def test_generated_source_is_shown_by_inspect_and_tracebacks():
    plan = compile_layout(p.REGISTRY.lookup(0x17).reply)
    fn = plan.fast_value
    assert "RunStatusReply" in fn.__code__.co_filename
    src = inspect.getsource(fn)
    assert src.startswith("def value_RunStatusReply") and "unpack_from(buf, pos)" in src
    assert linecache.getlines(fn.__code__.co_filename)
    with pytest.raises(Exception) as info:  # a buffer too short for the struct fails inside it
        fn(b"\0" * 10, 0, 0, [], "body.")
    text = "".join(traceback.format_exception(info.value))
    assert fn.__code__.co_filename in text and "v = unpack_from(buf, pos)" in text


@needs_fast
def test_switching_fast_paths_off_leaves_none_in_new_plans():
    layout = p.REGISTRY.lookup(0x17).reply
    assert p.fast_paths_enabled()
    assert compile_layout(layout).fast_value is not None
    old = p.set_fast_paths(False)
    try:
        assert compile_layout(layout).fast_value is None and compile_layout(layout).fast_pack is None
        data = p.encode_reply(0x17, {"x": 1.5}, sequence=3)
        assert p.decode(data).body["x"] == 1.5
    finally:
        p.set_fast_paths(old)
    assert compile_layout(layout).fast_value is not None


def test_environment_switch_turns_fast_paths_off():
    code = ("from kctool import protocol as p; from kctool.protocol.plan import compile_layout;"
            "print(p.fast_paths_enabled(), compile_layout(p.REGISTRY.lookup(0x17).reply).fast_value)")
    env = {**os.environ, "KCTOOL_NO_FASTPATH": "1"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert out.stdout.split() == ["False", "None"], out.stderr


SEGMENT = {"end_tag_id": 5, "segment_id": 1, "dx": 10, "dy": -3, "heading": 900, "stop": 0, "laser_mask": 1,
           "speed": 100, "rotation_limit": 0}


@pytest.mark.parametrize(("bad", "field"), [
    ({"total_segments": -1}, "total_segments"),
    ({"segments": [{**SEGMENT, "heading": 4000}]}, "heading"),  # out of range inside a table element
    ({"segments": [SEGMENT] * 31}, "segments"),  # more than 0xF5 takes
    ({"no_such_field": 1}, "no_such_field"),
])
def test_fast_encode_gives_the_general_bytes_and_errors(bad, field):
    body = {"total_segments": 2, "segments": [SEGMENT, {"end_tag_id": 6}]}  # a partial 2nd segment: defaults
    fast = p.encode_request(0xF5, body, sequence=2)
    old = p.set_fast_paths(False)
    try:
        assert p.encode_request(0xF5, body, sequence=2) == fast
        with pytest.raises(LocalProtocolError) as general:
            p.encode_request(0xF5, {**body, **bad})
    finally:
        p.set_fast_paths(old)
    with pytest.raises(LocalProtocolError) as quick:
        p.encode_request(0xF5, {**body, **bad})
    assert str(quick.value) == str(general.value) and field in str(quick.value)
    # unchecked: the range is not enforced, but the bytes still agree both ways
    loose = {**body, "segments": [{**SEGMENT, "heading": 4000}]}
    data = p.encode_request(0xF5, loose, unchecked=True)
    old = p.set_fast_paths(False)
    try:
        assert p.encode_request(0xF5, loose, unchecked=True) == data
    finally:
        p.set_fast_paths(old)


@needs_fast
def test_a_polled_fixed_reply_is_decoded_whole_in_one_generated_call(monkeypatch):
    """A clean 0x17 reply (192 bytes with its padding) goes through the whole-datagram decoder;
    so does a header quirk the general path only notes (big-endian length), and a body field
    that fails its check: the findings are the general path's, named from the raw bytes."""
    from kctool.protocol.plan import entry

    data = p.encode_reply(0x17, {"x": 2.5, "mode": 1}, sequence=9)
    pk = p.decode(data)  # builds the decoder for (reply, 0x17)
    fast = codec._DATAGRAMS[True][0x117]  # noqa: SLF001
    assert fast is not None and "datagram" in fast.__code__.co_filename
    assert inspect.getsource(fast).startswith("def datagram_RunStatusReply_reply(data):")
    assert fast(data) == pk and pk.body["x"] == 2.5 and pk.diagnostics == []
    calls = []
    monkeypatch.setattr(entry, "decode_area", lambda *a, **k: calls.append(a))
    bad = bytearray(data)
    bad[0x18:0x1A] = bad[0x18:0x1A][::-1]  # data_length written big-endian
    assert fast(bytes(bad)) is not None
    assert [d.code for d in p.decode(bytes(bad)).diagnostics] == ["big-endian-length"]
    bad = bytearray(data)
    bad[0x1C + 0x51] = 0  # localisation method 0: the body's own finding, still in one call
    assert [(d.code, d.offset) for d in p.decode(bytes(bad)).diagnostics] == [("enum-unknown", 0x1C + 0x51)]
    bad[0x19] = 1  # another data_length: the area to decode differs, the general decoder takes it
    assert fast(bytes(bad)) is None
    assert calls == []


@needs_fast
def test_findings_named_when_read_are_those_of_the_general_path():
    """A whole-datagram decode whose checks fail keeps the findings unnamed until they are read;
    then they equal the general path's, whatever the reader changed in the packet meanwhile,
    and strict decoding, appending and assigning work as on any list."""
    data = example_bytes("5.5-reply")
    pk = p.decode(data)
    assert callable(pk._diags)  # noqa: SLF001 - not named yet
    pk.body["localisation_method"] = 3  # a consumer's edit does not change what the bytes said
    pk.header["data_length"] = 192
    old = p.set_fast_paths(False)
    try:
        general = p.decode(data)
        general_strict = p.decode(data, strict=True)
    finally:
        p.set_fast_paths(old)
    assert pk.diagnostics == general.diagnostics and len(pk.diagnostics) == 3
    assert pk.body["localisation_method"] == 3
    assert p.decode(data, strict=True).diagnostics == general_strict.diagnostics
    assert not p.decode(data, strict=True).ok and p.decode(data).ok
    again = p.decode(data)
    again.diagnostics.append(general.diagnostics[0])
    assert len(again.diagnostics) == 4
    again.diagnostics = []
    assert again.diagnostics == [] and again == again and again != pk
    clean = p.decode(p.encode_reply(0x17, {"x": 1.0}, sequence=1))
    assert clean.diagnostics == [] and clean.derived == {} and "diagnostics=[]" in repr(clean)


@pytest.mark.parametrize("offset", range(0x10, 0x1C + 192))
def test_every_single_byte_change_of_0x17_decodes_the_same_both_ways(offset):
    """Header and body bytes one at a time, to values that fail each kind of check."""
    data = example_bytes("5.5-reply")
    for byte in (0x00, 0x01, 0x07, 0x08, 0x80, 0xFF):
        bad = bytearray(data)
        bad[offset] = byte
        same(*both(bytes(bad)))
