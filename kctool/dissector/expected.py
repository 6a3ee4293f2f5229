"""What the generated dissector should show for a datagram, from kctool's own decoding.

`expected_fields(packet)` walks the same `model` tree the Lua generator walks and lists
``(field name, value)`` in the order Wireshark adds them, so a test (or ``kctool dissector
--check``) can compare tshark's output with kctool's decoder field by field.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from kctool.dissector.model import PROTO, Builder, Leaf, Node, Variant, abbr_base
from kctool.protocol import Packet
from kctool.protocol.header import Header

#: fields the dissector adds that are not decoded values (links, padding, reserved bytes)
NOT_VALUES = frozenset({f"{PROTO}.request_in", f"{PROTO}.response_in", f"{PROTO}.rtt_ms", f"{PROTO}.reserved",
                        f"{PROTO}.trailing", f"{PROTO}.command_name"})


@lru_cache(maxsize=None)
def _tree(code: int | None, mtype: int):
    from kctool.protocol import REGISTRY

    b = Builder()
    if code is None:
        return b.struct(Header, f"{PROTO}.header")
    cmd = REGISTRY.get(code)
    layout = cmd.layout(mtype) if cmd is not None else None
    return None if layout is None else b.struct(layout, abbr_base(cmd.key, mtype))


def _ref(scope: tuple, ref: str) -> Any:
    while ref.startswith("_."):
        scope = scope[1]
        ref = ref[2:]
    return scope[0].get(ref) if isinstance(scope[0], dict) else None


def _node(node: Node | Variant | Leaf | None, value: Any, scope: tuple, out: list) -> None:
    if node is None:
        return
    if isinstance(node, Leaf):  # raw bytes of a sized area
        if isinstance(value, (bytes, bytearray, str)) and value:
            out.append((node.abbr, _as_bytes(value)))
        return
    if isinstance(node, Variant):
        case = node.cases.get(_ref(scope, node.key))
        if case is None:
            if isinstance(value, (bytes, bytearray, str)) and value:
                out.append((node.raw.abbr, _as_bytes(value)))
            return
        node = case
    if not isinstance(value, dict):
        return
    inner = (value, scope)
    for f in node.fields:
        if f.name not in value:
            continue
        v = value[f.name]
        if isinstance(f, Leaf):
            _leaf(f, v, out)
        elif f.kind == "table":
            for item in v or []:
                _node(f.inner, item, inner, out)
        else:
            _node(f.inner, v, inner, out)


def _as_bytes(v: Any) -> bytes:
    return bytes.fromhex(v) if isinstance(v, str) else bytes(v)


def _leaf(f: Leaf, v: Any, out: list) -> None:
    if f.kind in ("number", "count", "size", "text"):
        out.append((f.abbr, v))
    elif f.kind in ("bytes", "padded", "rest"):
        if v:
            out.append((f.abbr, _as_bytes(v)))
    elif f.kind == "bits":
        word = sum(int(v.get(b.name, 0)) << shift for b, shift, _ in f.bits)
        out.append((f.abbr, word))
        out.extend((b.abbr, v.get(b.name, 0)) for b, _, _ in f.bits)
    elif f.kind == "list":
        out.extend((f.abbr, x) for x in v)


def expected_fields(packet: Packet) -> list[tuple[str, Any]]:
    """(field name, value) pairs, header first, for a decoded datagram."""
    if packet.header is None:
        return []
    return expected_for(packet.header["command"], packet.message_type, packet.body, packet.header,
                        packet.derived)


def expected_for(code: int, mtype: int, body: dict, header: dict | None = None,
                 derived: dict | None = None) -> list[tuple[str, Any]]:
    """The same from plain values: a decoded body, or the ``fields`` of ``kctool decode --json``
    (enum objects and hex strings are read back with `jsonify.from_json` and the field kinds)."""
    from kctool.protocol.jsonify import from_json

    out: list[tuple[str, Any]] = []
    if header is not None:
        _node(_tree(None, 0), header, (None, None), out)
    if mtype in (0, 1):
        _node(_tree(code, mtype), from_json(body), (None, None), out)
    for m in (derived or {}).get("members", []):
        out += [(f"{PROTO}.member.name", m["name"]), (f"{PROTO}.member.offset", m["offset"]),
                (f"{PROTO}.member.length", m["length"])]
        if m["length"]:
            out.append((f"{PROTO}.member.raw", _as_bytes(m["raw"])))
            if m["length"] <= 8:
                out.append((f"{PROTO}.member.value", m["value"]))
    return out


def tshark_fields(layer: Any) -> list[tuple[str, str]]:
    """The (field name, text) pairs of one packet's ``kctool`` layer in ``tshark -T json
    --no-duplicate-keys`` output, in document order (values of links and padding left out)."""
    out: list[tuple[str, str]] = []

    def walk(obj: Any) -> None:
        if isinstance(obj, dict):
            for k, v in obj.items():
                if k == "_ws.expert":
                    continue  # expert infos are findings, not fields
                if k.startswith(PROTO + ".") and not k.endswith("_tree") and k not in NOT_VALUES:
                    for x in (v if isinstance(v, list) else [v]):
                        if isinstance(x, str):
                            out.append((k, x))
                        else:
                            walk(x)
                else:
                    walk(v)
        elif isinstance(obj, list):
            for x in obj:
                walk(x)

    walk(layer)
    return out


def same_value(expected: Any, shown: str) -> bool:
    """Does tshark's text `shown` say the value kctool decoded?"""
    import math

    if isinstance(expected, bool):
        expected = int(expected)
    if isinstance(expected, (bytes, bytearray)):
        try:
            got = bytes.fromhex(shown.replace(":", ""))
        except ValueError:
            return False
        return got.rstrip(b"\0") == bytes(expected).rstrip(b"\0")
    if isinstance(expected, float):
        # Wireshark prints a FLOAT with 6 significant digits and a DOUBLE with 15 (%g)
        if shown in (format(expected, ".6g"), format(expected, ".15g")):
            return True
        try:
            got = float(shown)
        except ValueError:
            return False
        return math.isclose(got, expected, rel_tol=5e-6, abs_tol=1e-9)
    if isinstance(expected, int):
        try:
            return int(shown, 0) == expected
        except ValueError:
            return False
    return shown == expected
