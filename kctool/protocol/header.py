"""The 28-byte header every UDP 2.0 datagram starts with (spec §3.1).

::

    offset  size  field                     notes
    0x00    16    auth_code      U8[16]     protocol authorisation code (from Kecong sales)
    0x10     1    version        U8         always 0x01
    0x11     1    message_type   U8         0x00 request, 0x01 reply
    0x12     2    sequence       U16        +1 per request; a reply repeats its request's
    0x14     1    service        U8         always 0x10
    0x15     1    command        U8         command code (§3.2); a reply repeats it
    0x16     1    exec_code      U8         set by the controller in replies (§3.3); 0 in requests
    0x17     1    reserved       U8         0
    0x18     2    data_length    U16        length of the data area, at most 512
    0x1A     2    reserved_2     U8[2]      0
    0x1C     …    data area (layout chosen by command and message type)

Little-endian throughout. The data area follows at 0x1C.
"""

from __future__ import annotations

from kctool.protocol import labels
from kctool.protocol import types as T
from kctool.protocol.meta import CodeTable, choices

HEADER_SIZE = 28
MAX_DATA = 512
VERSION = 0x01
SERVICE_CODE = 0x10
REQUEST, REPLY = 0x00, 0x01

#: The authorisation code used by every example in the spec; the simulator's default.
SPEC_AUTH_CODE = bytes.fromhex("89dc0db105736d429c3261ddf54f066f")

class ExecCode(CodeTable):
    """Execution codes (spec §3.3, plus 0x80 and 0xFF from the supplement)."""

    OK = 0x00, "成功执行", "success"
    FAILED = 0x01, "执行失败，原因未知", "failed, reason unknown"
    WRONG_SERVICE = 0x02, "服务码错误", "wrong service code"
    WRONG_COMMAND = 0x03, "命令码错误", "wrong command code"
    BAD_HEADER = 0x04, "报文头部错误", "bad header"
    BAD_LENGTH = 0x05, "报文长度错误", "bad length"
    CONFLICT = 0x80, "与车辆当前导航状态冲突，无法执行", "conflicts with the vehicle's current navigation state"
    TOO_MANY_POINTS = 0x83, "路径点数量超过限制", "too many path points"
    SPLICE_OFFSET_MISMATCH = 0x84, "路径拼接偏移不匹配", "splice offset does not match"
    PATH_SEQUENCE_MISMATCH = 0x85, "拼接路径序列号不匹配", "splice path sequence number does not match"
    TASK_SEQUENCE_MISMATCH = 0x86, "拼接任务序列号不匹配", "splice task sequence number does not match"
    SPLICE_TOO_LONG = 0x87, "任务拼接超过最大任务数", "spliced task exceeds the maximum segment count"
    AUTH = 0xFF, "协议授权码错误", "wrong protocol authorisation code"


EXEC_CODES = choices(ExecCode)
EXEC_SUCCESS = ExecCode.OK

MESSAGE_TYPES = choices({REQUEST: ("请求报文", "request"), REPLY: ("应答报文", "reply")})

Header = T.struct(
    "Header",
    T.raw_bytes("auth_code", 16, "协议授权码", "authorisation code", default=SPEC_AUTH_CODE,
                help_en="16 bytes from Kecong sales; a wrong code is answered with exec code 0xFF",
                help_zh="联系科聪销售员获取"),
    T.u8("version", "协议版本号", "protocol version", default=VERSION, help_en="always 0x01"),
    T.u8("message_type", "报文类型", "message type", choices=MESSAGE_TYPES, default=REQUEST),
    T.u16("sequence", "通信序列号", "sequence number",
          help_en="+1 per request; the reply repeats the request's number"),
    T.u8("service", "服务码", "service code", default=SERVICE_CODE, help_en="always 0x10"),
    T.u8("command", "命令码", "command code", hex=True),
    T.u8("exec_code", "执行码", "execution code", choices=ExecCode, open_choices=True, hex=True,
         help_en="set by the controller in replies; 0 in requests"),
    T.reserved(1),
    T.u16("data_length", "报文数据区长度", "data length", unit="B",
          help_en="length of the data area; at most 512"),
    T.reserved(2),
)


def exec_meaning(code: int, lang: str = "en") -> str:
    for c in EXEC_CODES:
        if c.code == code:
            return c.label(lang)
    return labels.phrase(labels.UNDEFINED_EXEC, lang)
