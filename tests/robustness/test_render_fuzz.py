"""Rendering any decode result never raises (issue 14 §5): `summary()`, `explain_text`, the
CLI's JSON and its body lines, for fuzzed datagrams — truncated, mutated and random — and
every diagnostic points inside the datagram. KCTOOL_FUZZ_EXAMPLES raises the example count
(a nightly run: KCTOOL_FUZZ_EXAMPLES=20000)."""

from __future__ import annotations

import json
import os

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kctool import protocol as p
from kctool.cli.protocol_cmds import packet_json
from kctool.protocol.explain import body_line, body_lines, explain_text

EXAMPLES = int(os.environ.get("KCTOOL_FUZZ_EXAMPLES", "300"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _valid(cmd: p.Command, reply: bool, seq: int) -> bytes:
    if reply:
        return p.encode_reply(cmd, {}, sequence=seq) if cmd.reply is not None else \
            p.build_datagram(cmd.code, p.REPLY, b"", sequence=seq, auth_code=p.SPEC_AUTH_CODE)
    return p.encode_request(cmd, {}, sequence=seq)


@st.composite
def datagrams(draw) -> bytes:
    """Valid datagrams of every command, then cut, extended, or with random bytes overwritten;
    and plain random bytes."""
    kind = draw(st.sampled_from(["mutated", "cut", "random"]))
    if kind == "random":
        return draw(st.binary(max_size=120))
    cmd = draw(st.sampled_from(list(p.REGISTRY)))
    data = bytearray(_valid(cmd, draw(st.booleans()), draw(st.integers(0, 0xFFFF))))
    if kind == "cut":
        return bytes(data[:draw(st.integers(0, len(data)))])
    for _ in range(draw(st.integers(1, 6))):
        pos = draw(st.integers(0, len(data) - 1))
        data[pos] = draw(st.integers(0, 255))
    if draw(st.booleans()):
        data += draw(st.binary(max_size=40))
    return bytes(data)


def _render_everything(data: bytes) -> p.Packet:
    for strict in (False, True):
        packet = p.decode(data, strict=strict, explain=True)
        for lang in ("en", "zh"):
            assert isinstance(packet.summary(lang), str)
            assert isinstance(explain_text(packet, lang), str)
            json.dumps(packet_json(packet, lang), ensure_ascii=False)
            list(body_lines(packet, lang))
            body_line(packet, lang, None)
            for d in packet.diagnostics:
                str(d)
    return packet


@FUZZ
@given(datagrams())
def test_rendering_never_raises_and_findings_point_inside(data):
    packet = _render_everything(data)
    for d in p.decode(data).diagnostics + packet.diagnostics:
        assert d.offset is None or 0 <= d.offset < len(data), (d, len(data))


@FUZZ
@given(st.integers(0, p.HEADER_SIZE + 4), st.sampled_from(list(p.REGISTRY)))
def test_short_replies_summarise_without_success(n, cmd):
    """17–22-byte datagrams used to raise in `summary()`; a reply that does not decode never
    reads "success"."""
    data = _valid(cmd, True, 7)[:n]
    packet = _render_everything(data)
    if not packet.ok:
        assert "success" not in packet.summary("en")


def test_0x02_reply_findings_stay_inside_the_datagram():
    request = {"value_id": 1, "variables": [{"name": "v", "members": [{"offset": 0, "length": 4}] * 3}]}
    cmd = p.REGISTRY.get(0x02)
    full = p.encode_reply(cmd, {"value_id": 1, "values": b"\1\2\3\4"}, sequence=1)
    for n in range(len(full) + 1):
        pk = p.decode(full[:n], request=request)
        for d in pk.diagnostics:
            assert d.offset is None or 0 <= d.offset < n, (n, d)
