"""Variable service, spec §4: read and write the controller's configured variables."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.header import HEADER_SIZE
from kctool.protocol.meta import Required
from kctool.protocol.registry import Command, Effect, ServiceGroup

G = ServiceGroup.VARIABLES

_NAME_HELP = "variable name as configured in the controller, ASCII, at most 16 bytes"

# §4.1 / §4.2 ---------------------------------------------------------------------------------

WriteVariableRequest = T.struct(
    "WriteVariableRequest",
    T.ascii_text("name", 16, "变量名", "variable name", help_en=_NAME_HELP, required=Required()),
    T.padded_bytes("value", 256, "变量值", "variable value",
                   help_en="the variable's bytes, little-endian; its size depends on its type"),
)

ReadVariableRequest = T.struct(
    "ReadVariableRequest",
    T.ascii_text("name", 16, "变量名", "variable name", help_en=_NAME_HELP, required=Required()),
)

ReadVariableReply = T.struct(
    "ReadVariableReply",
    T.ascii_text("name", 16, "变量名", "variable name"),
    T.padded_bytes("value", 256, "变量值", "variable value"),
)

# §4.3 read several ---------------------------------------------------------------------------

ReadValueMember = T.struct(
    "ReadValueMember",
    T.u16("offset", "变量成员偏移", "member offset", unit="B"),
    T.u16("length", "变量成员长度", "member length", unit="B", default=4),
)

ReadStrValue = T.struct(
    "ReadStrValue",
    T.ascii_text("name", 16, "变量名", "variable name", help_en=_NAME_HELP, required=Required()),
    T.count("member_count", T.U32, "members", "变量成员数量", "member count", range=(1, 0xFFFFFFFF)),
    T.table("members", ReadValueMember, "变量成员", "members", count="member_count"),
)

ReadVariablesRequest = T.struct(
    "ReadVariablesRequest",
    T.count("variable_count", T.U8, "variables", "变量数量", "variable count"),
    T.reserved(3),
    T.u32("value_id", "变量序列号", "value id",
          help_en="echoed in the reply so the caller can match it to this request", default=1),
    T.table("variables", ReadStrValue, "变量", "variables", count="variable_count"),
)

ReadVariablesReply = T.struct(
    "ReadVariablesReply",
    T.u32("value_id", "变量序列号", "value id"),
    T.u16("total_length", "应答数据总长度", "total length", unit="B",
          help_en="length of the whole data area (8 + values); 0 means the request was malformed"),
    T.reserved(2),
    T.rest_bytes("values", "变量值", "values",
                 help_en="each requested member, 4-byte aligned, packed in request order"),
)


#: where a 0x02 reply's values start in the datagram (header + value_id, total_length, reserved)
VALUES_OFFSET = T.offset_of(ReadVariablesReply, "values")
VALUES_AT = HEADER_SIZE + VALUES_OFFSET
#: where a 0x02 reply's value_id sits in the datagram
VALUE_ID_AT = HEADER_SIZE + T.offset_of(ReadVariablesReply, "value_id")
#: a value member occupies its length rounded up to this many bytes
VALUE_ALIGN = 4


def split_read_values(reply: dict, request: dict | None) -> tuple[dict, list]:
    """Split a 0x02 reply's values by the request's member list (or into raw 4-byte words)."""
    from kctool.protocol.diagnostics import Diagnostic, Severity

    values: bytes = reply.get("values", b"")
    diags: list = []
    if request is None:
        words = [values[i:i + VALUE_ALIGN] for i in range(0, len(values), VALUE_ALIGN)]
        return {"words": words}, diags
    if request.get("value_id") != reply.get("value_id"):
        diags.append(Diagnostic(Severity.WARNING, "value-id-mismatch",
                                f"reply value_id {reply.get('value_id')} does not match the request's "
                                f"{request.get('value_id')}", VALUE_ID_AT, "value_id"))
    out, pos = [], 0
    for var in request.get("variables", []):
        for m in var.get("members", []):
            length = m.get("length", 0)
            width = T.align4(length)
            raw = values[pos:pos + length]
            if pos + width > len(values):
                diags.append(Diagnostic(Severity.ERROR, "truncated",
                                        f"values end before member {var.get('name')}@{m.get('offset')} "
                                        f"({length} byte(s))", VALUES_AT + pos, "values"))
                return {"members": out}, diags
            out.append({"name": var.get("name", ""), "offset": m.get("offset", 0), "length": length,
                        "raw": raw, "value": int.from_bytes(raw, "little")})
            pos += width
    if pos < len(values):
        diags.append(Diagnostic(Severity.WARNING, "trailing-bytes",
                                f"{len(values) - pos} value byte(s) beyond the requested members",
                                VALUES_AT + pos, "values"))
    return {"members": out}, diags


# §4.4 write several --------------------------------------------------------------------------

WriteValueMember = T.struct(
    "WriteValueMember",
    T.u16("offset", "变量成员偏移", "member offset", unit="B"),
    T.u16("length", "变量成员长度", "member length", unit="B", range=(1, 4), default=4),
    T.u32("value", "变量成员值", "member value"),
)

WriteStrValue = T.struct(
    "WriteStrValue",
    T.ascii_text("name", 16, "变量名", "variable name", help_en=_NAME_HELP, required=Required()),
    T.count("member_count", T.U32, "members", "变量成员数量", "member count"),
    T.table("members", WriteValueMember, "变量成员", "members", count="member_count"),
)

WriteVariablesRequest = T.struct(
    "WriteVariablesRequest",
    T.count("variable_count", T.U8, "variables", "变量数量", "variable count"),
    T.reserved(3),
    T.table("variables", WriteStrValue, "变量", "variables", count="variable_count"),
)

COMMANDS = [
    Command(0x00, "write_variable", G, "写变量值", "write variable", WriteVariableRequest, None,
            Effect.WRITE, "4.1"),
    Command(0x01, "read_variable", G, "读变量值", "read variable", ReadVariableRequest, ReadVariableReply,
            Effect.READ, "4.2"),
    Command(0x02, "read_variables", G, "读多变量值", "read several variables", ReadVariablesRequest,
            ReadVariablesReply, Effect.READ, "4.3", reply_hook=split_read_values),
    Command(0x03, "write_variables", G, "写多变量值", "write several variables", WriteVariablesRequest, None,
            Effect.WRITE, "4.4"),
]
