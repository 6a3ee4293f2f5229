"""Variable service, spec §4 (0x00-0x03). An unknown variable name, or a member outside the
variable, is answered with exec code 0x01; nothing is written then."""

from __future__ import annotations

from kctool.protocol.commands.variables import VALUES_OFFSET
from kctool.protocol.header import ExecCode
from kctool.protocol.types import align4
from kctool.sim.handlers.context import Reply, Request
from kctool.sim.variables import UnknownVariable

FAILED = ExecCode.FAILED


def write_variable(req: Request, body: dict) -> Reply:
    try:
        req.vehicle.variables.write(body.get("name", ""), body.get("value", b""))
    except UnknownVariable:
        return FAILED, None
    return 0, None


def read_variable(req: Request, body: dict) -> Reply:
    name = body.get("name", "")
    try:
        value = req.vehicle.variables.read(name)
    except UnknownVariable:
        return FAILED, None
    return 0, {"name": name, "value": value}


def read_variables(req: Request, body: dict) -> Reply:
    table = req.vehicle.variables
    value_id = body.get("value_id", 0)
    values = bytearray()
    for var in body.get("variables", []):
        name = var.get("name", "")
        if name not in table:
            return FAILED, {"value_id": value_id, "total_length": 0}
        size = table.get(name).size
        for m in var.get("members", []):
            off, length = m.get("offset", 0), m.get("length", 0)
            if length <= 0 or off + length > size:
                return FAILED, {"value_id": value_id, "total_length": 0}
            values += table.read_member(name, off, length).ljust(align4(length), b"\0")
    return 0, {"value_id": value_id, "total_length": VALUES_OFFSET + len(values), "values": bytes(values)}


def write_variables(req: Request, body: dict) -> Reply:
    table = req.vehicle.variables
    writes = []
    for var in body.get("variables", []):
        name = var.get("name", "")
        if name not in table:
            return FAILED, None
        size = table.get(name).size
        for m in var.get("members", []):
            off, length = m.get("offset", 0), m.get("length", 0)
            if not 1 <= length <= 4 or off + length > size:
                return FAILED, None
            writes.append((name, off, length, m.get("value", 0)))
    for w in writes:
        table.write_member(*w)
    return 0, None


HANDLERS = {0x00: write_variable, 0x01: read_variable, 0x02: read_variables, 0x03: write_variables}
