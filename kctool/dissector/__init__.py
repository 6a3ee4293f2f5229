"""A Wireshark Lua dissector generated from the registry (`generate()`), and the field list it
must show for a decoded datagram (`expected_fields`), so tshark can be checked against kctool."""

from kctool.dissector.expected import expected_fields, expected_for, same_value, tshark_fields
from kctool.dissector.lua import PORTS, generate

__all__ = ["PORTS", "expected_fields", "expected_for", "generate", "same_value", "tshark_fields"]
