"""tshark with the generated dissector against kctool's decode on generated values: every
command both ways, tables, variants and bit fields filled by the registry's own strategies."""

from __future__ import annotations

import importlib.util
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from tshark_check import TSHARK, compare, tshark_json

from kctool import protocol as p
from kctool.capture import load_capture, open_writer
from kctool.dissector import generate
from kctool.errors import LocalProtocolError
from kctool.protocol.schema import schema_of

_here = Path(__file__).resolve().parent.parent / "protocol" / "strategies.py"
_spec = importlib.util.spec_from_file_location("kctool_strategies_dissector", _here)
strategies = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(strategies)

LAYOUTS = [(c, mt) for c in p.REGISTRY for mt in (0, 1) if c.layout(mt) is not None]
A, B = ("127.0.0.1", 40000), ("127.0.0.1", 17804)


@st.composite
def sessions(draw):
    """One datagram per layout, sequence numbers distinct, requests and replies paired."""
    out = []
    for i, (cmd, mt) in enumerate(LAYOUTS):
        value = draw(strategies.values_for(schema_of(cmd.layout(mt)), max_table=3))
        try:
            data = (p.encode_reply if mt else p.encode_request)(cmd, value, sequence=i + 1)
        except LocalProtocolError:
            continue  # beyond what the protocol allows (a data area over 512 bytes): not sent
        out.append((mt, data))
    return out


@pytest.mark.skipif(TSHARK is None, reason="tshark is not installed (.ci/run installs it)")
# each example is a tshark run (~1 s): a few, and no shrinking (the failing frame is named anyway)
@settings(max_examples=4, deadline=None, phases=[Phase.generate],
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(sessions())
def test_generated_values_show_the_same_in_tshark(items):
    with tempfile.TemporaryDirectory() as tmp:
        lua, cap = Path(tmp) / "kctool.lua", Path(tmp) / "gen.pcapng"
        lua.write_text(generate(), encoding="utf-8")
        with open_writer(cap) as w:
            for k, (mt, data) in enumerate(items):
                w.write(1_750_000_000 + k * 0.01, *((B, A) if mt else (A, B)), data)
        records = load_capture(cap).records
        assert len(records) == len(items) >= len(LAYOUTS) - 4
        problems, compared = compare(tshark_json(lua, cap), records)
    assert not problems, "\n".join(problems[:30])
    assert compared > 500
