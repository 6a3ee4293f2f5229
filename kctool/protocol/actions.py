"""The action set (supplement "Action set"): actions inside 0xAE points/paths, 0xB2 instant
actions, and the action carried by QR turntable actions in 0xF6/0xF7.

An `Action` is a 12-byte head (type, execution mode, id, parameter length) followed by its
parameters, padded to 4 bytes. Parameters of the known types are declared field by field; any
other type keeps its parameters as raw bytes.
"""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.meta import CodeTable, choices


class ActionType(CodeTable):
    """The action set's known types; other types carry raw parameter bytes."""

    PAUSE = 0x01, "暂停", "pause"
    RESUME = 0x02, "恢复", "resume"
    CANCEL = 0x03, "取消任务", "cancel task"
    FORK_LIFT = 0x12, "叉车升降", "fork lift"
    TRAY_LIFT = 0x16, "托盘升降", "tray lift"


class ExecMode(CodeTable):
    PARALLEL = 0x00, "移动和动作间都可并行", "move and actions in parallel"
    NO_MOVEMENT = 0x01, "动作间可以并行，不能移动", "actions in parallel, no movement"
    EXCLUSIVE = 0x02, "只能执行当前动作", "only this action"


class StopNow(CodeTable):
    """PAUSE / CANCEL ``stop_now``."""

    AT_NEXT_POINT = 0, "到下一个点停止", "stop at the next point"
    AT_ONCE = 1, "立即平缓停止", "stop at once, gently"


#: plain ints (they end up in widgets' item data, where an enum member would not compare equal)
PAUSE, RESUME, CANCEL, FORK_LIFT, TRAY_LIFT = (int(m) for m in (ActionType.PAUSE, ActionType.RESUME, ActionType.CANCEL,
                                                               ActionType.FORK_LIFT, ActionType.TRAY_LIFT))
ACTION_TYPES = choices(ActionType)
EXEC_MODES = choices(ExecMode)
STOP_NOW = choices(StopNow)
MOVE_UP_DOWN = choices({1: ("上升", "up"), 2: ("下降", "down")})

PauseParams = T.struct(
    "PauseParams",
    T.u32("order_id", "订单ID", "order id"),
    T.u8("stop_now", "立即停止", "stop now", choices=StopNow),
    T.reserved(3),
)

ResumeParams = T.struct(
    "ResumeParams",
    T.u32("order_id", "订单ID", "order id"),
    T.u32("task_key", "任务KEY", "task key"),
)

CancelParams = T.struct(
    "CancelParams",
    T.u32("order_id", "订单ID", "order id"),
    T.u8("stop_now", "立即停止", "stop now", choices=StopNow),
    T.reserved(3),
)

ForkLiftParams = T.struct(
    "ForkLiftParams",
    T.f32("height", "高度", "height", unit="m"),
    T.u8("height_mode", "高度含义", "height meaning",
         choices={0: ("相对高度", "relative"), 1: ("绝对高度", "absolute")}),
    T.u8("move", "升降", "move", choices=MOVE_UP_DOWN, default=1),
    T.u8("task_op", "任务操作", "task operation",
         choices={0: ("无", "none"), 1: ("开始", "start"), 2: ("暂停", "pause"),
                  3: ("继续", "continue"), 4: ("放弃", "abandon")}),
    T.reserved(1),
)

TrayLiftParams = T.struct(
    "TrayLiftParams",
    T.u8("move", "升降", "move", choices=MOVE_UP_DOWN, default=1),
    T.reserved(3),
)

ACTION_PARAMS = {
    PAUSE: PauseParams,
    RESUME: ResumeParams,
    CANCEL: CancelParams,
    FORK_LIFT: ForkLiftParams,
    TRAY_LIFT: TrayLiftParams,
}

_param_size, _params = T.sized(
    "param_size", T.U8, "params", T.Variant("action_type", ACTION_PARAMS),
    "参数长度", "parameter length", "参数内容", "parameters",
    help_en="layout chosen by the action type; unknown types keep raw bytes (4-byte aligned)",
)

Action = T.struct(
    "Action",
    T.u16("action_type", "动作类型", "action type", choices=ActionType, open_choices=True, hex=True,
          default=int(PAUSE), help_en="see the action set; other types carry raw parameter bytes"),
    T.u8("exec_mode", "执行动作并行方式", "execution mode", choices=ExecMode),
    T.reserved(1),
    T.u32("action_id", "动作ID", "action id"),
    _param_size,
    T.reserved(3),
    _params,
)
