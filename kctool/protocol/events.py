"""0xAF abnormal event codes (supplement "Event codes"): known codes and the kind ranges."""

from __future__ import annotations

from kctool.protocol import labels
from kctool.protocol.meta import choices

EVENT_LEVELS = choices({0x00: ("信息", "info"), 0x01: ("警告", "warning"), 0x02: ("错误", "error")})

EVENT_RANGES = (
    (0x0001, 0x0FFF, "导航", "navigation"),
    (0x1001, 0x1FFF, "车体", "vehicle body"),
    (0x2001, 0x2FFF, "安全", "safety"),
    (0x3001, 0x3FFF, "任务", "task"),
    (0x4001, 0x4FFF, "地图", "map"),
    (0x5001, 0x5FFF, "电池", "battery"),
    (0x6000, 0xFFFF, "用户自定义", "user-defined"),
)

_BATTERY = [
    "total voltage high", "total voltage low", "cell voltage high", "cell voltage low", "cell imbalance",
    "cell temperature imbalance", "charge over-current", "discharge over-current", "discharge over-temperature",
    "charge under-temperature", "discharge under-temperature", "SOC low", "positive insulation fault",
    "negative insulation fault", "max cell voltage limit", "min cell voltage limit",
    "max cell temperature limit", "BMS hardware fault",
]

_TABLE = {
    0x0000: ("无事件", "no event"),
    0x0001: ("站点位置校正失败", "station position correction failed"),
    0x0002: ("导航信号丢失", "navigation signal lost"),
    0x0003: ("地标信号异常", "landmark signal abnormal"),
    0x0004: ("导航传感器异常", "navigation sensor abnormal"),
    0x0005: ("单次任务点数过多", "too many points in one task (QR)"),
    0x0006: ("需要在码上定位", "needs localisation on a code (QR)"),
    0x0007: ("任务下载失败", "task download failed (QR)"),
    0x011F: ("障碍物减速", "slowing for an obstacle (laser)"),
    0x1001: ("IO板故障", "IO board fault"),
    0x1002: ("CANopen传感器错误", "CANopen sensor error"),
    0x1003: ("舵角错误", "steering angle error"),
    0x1004: ("伺服故障", "servo fault"),
    0x1005: ("网络通讯断开", "network communication lost"),
    0x1006: ("CAN通讯故障", "CAN communication fault"),
    0x2001: ("舵轮到达限位", "steering hit limit"),
    0x2002: ("轮子过热", "wheel overheated"),
    0x2003: ("硬件防撞使能/禁用", "hardware bumper enabled/disabled"),
    0x2004: ("用户急停", "user emergency stop"),
    0x2005: ("用户暂停", "user pause"),
    0x2006: ("硬件防撞触发", "hardware bumper collision"),
    0x2007: ("软件防撞触发", "software bumper collision"),
    0x2008: ("控制台暂停", "console pause"),
    0x2009: ("不可切换区域有障碍", "obstacle in a zone that cannot be switched"),
    0x200A: ("停止按钮按下", "stop button pressed"),
    0x200B: ("非接触安全继电器故障", "non-contact safety relay fault"),
    0x200C: ("非接触安全近场急停", "non-contact safety: near-field emergency stop"),
    0x200D: ("非接触安全中场停止", "non-contact safety: mid-field stop"),
    0x200E: ("非接触安全避障模式设置错误", "non-contact safety: obstacle mode setting error"),
    0x200F: ("非接触安全区域切换错误", "non-contact safety: zone switching error"),
    0x3001: ("任务错误", "wrong task"),
    0x3002: ("任务KEY序列错误", "task key sequence error"),
    0x3003: ("任务被强制中断", "task forcibly interrupted"),
    0x3004: ("任务衔接点不匹配", "task junction point mismatch"),
    0x3005: ("任务无法执行", "task cannot be executed"),
    0x3006: ("点序列错误", "point sequence error"),
    0x3007: ("路径序列错误", "path sequence error"),
    0x3008: ("恢复动作序列号错误", "resume-action sequence number error"),
    0x3009: ("路径行驶姿态错误", "driving posture error on path"),
    0x4001: ("任务点不可达", "task point unreachable"),
    0x4002: ("地图更新错误", "map update error"),
    0x4003: ("地图未校验", "map not verified"),
}
_TABLE.update({0x5001 + i: ("电池：" + name, "battery: " + name) for i, name in enumerate(_BATTERY)})

EVENT_CODES = choices(_TABLE)

# Names the simulator and the session use when raising events.
TASK_KEY_SEQUENCE_ERROR = 0x3002
TASK_JUNCTION_MISMATCH = 0x3004
POINT_SEQUENCE_ERROR = 0x3006
PATH_SEQUENCE_ERROR = 0x3007
TASK_POINT_UNREACHABLE = 0x4001
WRONG_TASK = 0x3001
#: events that mean the vehicle is held by an emergency stop (the status strip's "E-STOP")
EMERGENCY_STOP_EVENTS = frozenset({0x2004, 0x200A, 0x200C})


def describe_event(code: int, lang: str = "en") -> str:
    """A label for any event code: its own name where known, else its kind from the ranges."""
    for c in EVENT_CODES:
        if c.code == code:
            return c.label(lang)
    for lo, hi, zh, en in EVENT_RANGES:
        if lo <= code <= hi:
            return labels.phrase(labels.EVENT_OF_KIND, lang, kind=labels.text(zh, en, lang), code=f"{code:04X}")
    return f"0x{code:04X}"
