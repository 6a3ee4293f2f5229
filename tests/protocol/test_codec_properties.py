"""Property tests over every command of the registry, both directions.

- decode(encode(x)) == x for generated valid values;
- our plan-based codec and construct's own parse/build agree on the same declaration;
- any bytes (random, truncated, extended, mutated) decode without raising.
"""

from __future__ import annotations

import construct as cs
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool import protocol as p
from kctool.errors import LocalProtocolError
from kctool.protocol.codec import encode_body
from kctool.protocol.schema import schema_of

from strategies import strip_derived, values_for

LAYOUTS = [(c, mt) for c in p.REGISTRY for mt in (0, 1) if c.layout(mt) is not None]
IDS = [f"{c.hex}-{'reply' if mt else 'request'}" for c, mt in LAYOUTS]
pytestmark = pytest.mark.usefixtures("both_codec_paths")  # with the fast paths and without
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _to_plain(v):
    """construct's Containers as plain dicts, without reserved fields or construct internals."""
    if isinstance(v, dict):
        return {k: _to_plain(x) for k, x in v.items() if not k.startswith("_") and not k.startswith("reserved")}
    if isinstance(v, list):
        return [_to_plain(x) for x in v]
    return v


def test_registry_has_every_command_of_the_spec_and_supplement():
    spec = [0x00, 0x01, 0x02, 0x03, 0x11, 0x14, 0x15, 0x16, 0x17, 0x1D, 0x1F, 0xF0, 0xF1, 0xF2, 0xF5, 0xF6,
            0xF7, 0xF8, 0xE0, 0xE1, 0xE2, 0xE3, 0xAE, 0xAF, 0xB0, 0xB1, 0xB2, 0xB7, 0xB9]
    assert sorted(c.code for c in p.REGISTRY) == sorted(spec + [0x70, 0x71])
    assert len(p.REGISTRY) == 31


@pytest.mark.parametrize(("command", "mtype"), LAYOUTS, ids=IDS)
def test_round_trip_and_construct_agree(command, mtype):
    layout = command.layout(mtype)
    info = schema_of(layout)

    @SETTINGS
    @given(values_for(info))
    def check(value):
        try:
            data = encode_body(command, mtype, value)
        except LocalProtocolError as exc:  # only the 512-byte limit may refuse a generated value
            assert "at most 512" in str(exc)
            return
        datagram = p.build_datagram(command.code, mtype, data, sequence=7)
        packet = p.decode(datagram)
        assert packet.diagnostics == [] or all(d.code in ("exec-code",) for d in packet.diagnostics), \
            [str(d) for d in packet.diagnostics]
        assert strip_derived(info, packet.body) == value
        # construct, from the same declaration, builds the same bytes and parses the same value
        # (a reply's declared padding, Command.reply_padding, follows the table as zero bytes)
        padding = bytes(command.reply_padding if mtype else 0)
        assert layout.build(packet.body) + padding == data
        assert _to_plain(layout.parse(data)) == _to_plain(packet.body)

    check()


@pytest.mark.parametrize(("command", "mtype"), LAYOUTS, ids=IDS)
def test_defaults_encode_and_decode_cleanly(command, mtype):
    data = encode_body(command, mtype, {})
    packet = p.decode(p.build_datagram(command.code, mtype, data))
    assert [d for d in packet.diagnostics if d.severity >= p.Severity.WARNING] == []


@pytest.mark.parametrize(("command", "mtype"), LAYOUTS, ids=IDS)
def test_truncated_and_extended_datagrams_are_diagnosed(command, mtype):
    info = schema_of(command.layout(mtype))

    @settings(max_examples=25, deadline=None)
    @given(values_for(info), st.integers(1, 40), st.binary(min_size=1, max_size=9))
    def check(value, cut, extra):
        try:
            data = encode_body(command, mtype, value)
        except LocalProtocolError:
            return
        full = p.build_datagram(command.code, mtype, data)
        if data:
            short = full[: max(p.HEADER_SIZE, len(full) - cut)]
            pk = p.decode(short)
            if len(short) < len(full):
                assert any(d.code == "length-mismatch" for d in pk.errors())
        longer = p.build_datagram(command.code, mtype, data + extra)
        pk = p.decode(longer)
        last = info.fields[-1]
        if last.shape == "bytes" and last.size is None:  # a trailing "rest of the data" field absorbs them
            assert pk.body[last.name].endswith(extra)
        else:
            assert "trailing-bytes" in {d.code for d in pk.diagnostics}
            assert pk.body["trailing"] == extra

    check()


@settings(max_examples=400, deadline=None)
@given(st.binary(max_size=600))
def test_random_bytes_never_raise(data):
    packet = p.decode(data)
    assert isinstance(packet.diagnostics, list)


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(LAYOUTS), st.binary(max_size=520), st.booleans())
def test_random_bodies_under_a_valid_header_never_raise(layout, body, explain):
    command, mtype = layout
    packet = p.decode(p.build_datagram(command.code, mtype, body), explain=explain)
    assert packet.command is command
    if explain:
        assert all(s.offset + s.size <= len(packet.raw) for s in packet.spans)


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(LAYOUTS), st.data())
def test_mutated_datagrams_never_raise(layout, data):
    command, mtype = layout
    info = schema_of(command.layout(mtype))
    value = data.draw(values_for(info, max_table=2))
    try:
        raw = bytearray(p.build_datagram(command.code, mtype, encode_body(command, mtype, value)))
    except LocalProtocolError:
        return
    for _ in range(data.draw(st.integers(1, 6))):
        i = data.draw(st.integers(0, len(raw) - 1))
        raw[i] = data.draw(st.integers(0, 255))
    p.decode(bytes(raw), strict=True)
    p.decode(bytes(raw), explain=True)


def test_construct_is_a_real_reference_not_a_mirror():
    """construct rejects what it should: a short buffer is a construct error, not silence."""
    layout = p.REGISTRY.get(0x17).reply
    with pytest.raises(cs.ConstructError):
        layout.parse(b"\x00" * 10)
