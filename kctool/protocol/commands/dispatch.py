"""Dispatch navigation, spec §8 (navigation program 3.1.18 or later), with the supplement's
later-edition fields."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.actions import Action, ActionType, StopNow
from kctool.protocol.events import EVENT_CODES, EVENT_LEVELS
from kctool.protocol.meta import NO_YES, CodeTable, choices
from kctool.protocol.registry import Command, Effect, Limits, Navigation, NavKind, ServiceGroup

G = ServiceGroup.DISPATCH


class NavWay(CodeTable):
    """0xAE ``navigation_mode``."""

    SPLICE = 0, "路径拼接", "path splicing"
    FREE = 1, "自由导航", "free navigation"
    TARGET = 2, "目标点导航", "target-point navigation"


class Posture(CodeTable):
    """0xAE ``paths[].posture``."""

    FORWARD = 0, "正走", "forward"
    BACKWARD = 1, "倒走", "backward"
    CRAB_LEFT = 2, "左横移", "crab left"
    CRAB_RIGHT = 3, "右横移", "crab right"


class AgvState(CodeTable):
    """0xAF ``running.agv_state``."""

    IDLE = 0, "空闲", "idle"
    RUNNING = 1, "运行", "running"
    PAUSED = 2, "暂停", "paused"
    INITIALISING = 3, "初始化中", "initialising (cannot run tasks)"
    AWAITING_CONFIRMATION = 4, "人工确认", "awaiting confirmation"
    NOT_INITIALISED = 5, "未初始化", "not initialised (ability set not configured)"
    NAV_FAILED = 6, "导航失败", "navigation failed"


class ActionState(CodeTable):
    """0xAF ``actions[].state``."""

    WAITING = 0, "等待", "waiting"
    INITIALISING = 1, "初始化中", "initialising"
    RUNNING = 2, "执行中", "running"
    FINISHED = 3, "完成", "finished"
    FAILED = 4, "失败", "failed"
    CANCELLED = 5, "取消", "cancelled"
    PAUSED = 6, "暂停", "paused"


class SubscribeResult(CodeTable):
    """0xB1 reply ``errcode``."""

    OK = 0, "成功", "succeeded"
    FAILED = 1, "失败", "failed"


#: 0xB1 subscription slots
SUBSCRIPTION_SLOTS = 8

NAV_WAYS = choices(NavWay)

# §8.1 ----------------------------------------------------------------------------------------
_SEQ_HELP = "place in the whole order: points even (0, 2, 4 …), paths odd (1, 3, 5 …)"

MapPointRef = T.struct(
    "POINT_INFO",
    T.u32("point_id", "地图路径点ID", "map point id"),
    T.reserved(4),
)

FreeCoordinate = T.struct(
    "TPOINT",
    T.f32("x", "X坐标", "x", unit="m"),
    T.f32("y", "Y坐标", "y", unit="m"),
)

OrderPointById = T.struct(
    "Point",
    T.u32("sequence", "序列号", "sequence number", help_en=_SEQ_HELP),
    T.u32("point_id", "点ID", "point id"),
    T.f32("angle", "指定角度时路径点的车头角度", "heading at the point", unit="rad"),
    T.u8("angle_specified", "是否指定路径点角度", "heading specified", choices=NO_YES),
    T.count("action_count", T.U8, "actions", "动作结构体数组结构体个数", "action count"),
    T.reserved(6),
    T.table("actions", Action, "任务中点或边上动作结构体", "actions", count="action_count"),
)

OrderPointFree = T.struct(
    "Point(free)",
    T.u32("sequence", "序列号", "sequence number", help_en=_SEQ_HELP),
    T.f32("angle", "指定角度时路径点的车头角度", "heading at the point", unit="rad"),
    T.u8("angle_specified", "是否指定路径点角度", "heading specified", choices=NO_YES),
    T.count("action_count", T.U8, "actions", "动作结构体数组结构体个数", "action count"),
    T.u8("dynamic_kind", "指定DYNMIC_POINT内容", "point given as",
         choices={0: ("地图路径点ID", "map point id"), 1: ("地图自由位置坐标", "free map coordinate")}),
    T.reserved(1),
    T.variant("target", "dynamic_kind", {0: MapPointRef, 1: FreeCoordinate}, "DYNMIC_POINT", "point"),
    T.table("actions", Action, "任务中点或边上动作结构体", "actions", count="action_count"),
)

OrderPath = T.struct(
    "Path",
    T.u32("sequence", "序列号", "sequence number", help_en=_SEQ_HELP, default=1),
    T.u32("path_id", "段ID", "path id"),
    T.f32("fixed_angle", "agv固定角", "fixed heading", unit="rad", range=(-3.1415927, 3.1415927)),
    T.u8("fix_angle_mode", "是否固定角度", "fixed heading mode",
         choices={0: ("不使用", "off"), 1: ("固定地图角度", "fixed map angle"),
                  2: ("固定路径角度", "fixed angle to the path (not for laser navigation)")}),
    T.u8("posture", "行驶姿态", "driving posture", choices=Posture),
    T.count("action_count", T.U8, "actions", "动作结构体数组结构体个数", "action count"),
    T.reserved(1),
    T.f32("max_speed", "指定的目标最大速度", "maximum speed", unit="m/s", help_en="0: map default"),
    T.f32("max_angular_speed", "指定的目标最大角速度", "maximum angular speed", unit="rad/s",
          help_en="0: map default"),
    T.reserved(4),
    T.table("actions", Action, "任务中点或边上动作结构体", "actions", count="action_count"),
)

OrderRequest = T.struct(
    "OrderRequest",
    T.u32("order_id", "订单ID", "order id", default=1, help_en="counts up from 1; one id per order"),
    T.u32("task_key", "任务KEY", "task key", default=1,
          help_en="from 1 per order; +1 each time the resources sent change"),
    T.count("point_count", T.U8, "points", "点信息结构体数组中结构体个数", "point count"),
    T.count("path_count", T.U8, "paths", "边信息结构体数组中结构体个数", "path count"),
    T.u8("navigation_mode", "导航方式", "navigation mode", choices=NavWay,
         help_en="free navigation, where unsupported, must be answered 'target unreachable'"),
    T.reserved(1),
    T.table("points", T.Variant("navigation_mode", {int(NavWay.SPLICE): OrderPointById,
                                                int(NavWay.FREE): OrderPointFree,
                                                int(NavWay.TARGET): OrderPointById}),
            "任务中点信息结构体", "points", count="point_count"),
    T.table("paths", OrderPath, "任务中段信息结构体", "paths", count="path_count"),
)

# §8.2 ----------------------------------------------------------------------------------------
LocationStatus = T.struct(
    "LocationStatusInfo",
    T.f32("x", "机器人全局位置x坐标", "x", unit="m"),
    T.f32("y", "机器人全局位置y坐标", "y", unit="m"),
    T.f32("theta", "机器人绝对车体方向角", "heading", unit="rad"),
    T.u32("last_point_id", "最后通过点ID", "last point passed"),
    T.u32("last_path_id", "最后通过段ID", "last path passed"),
    T.u32("point_sequence", "点序列号", "sequence number of the last point"),
    T.u8("confidence", "定位置信度", "localisation confidence", unit="%", range=(0, 100), later_edition=True),
    T.reserved(7),
)

RunningStatus = T.struct(
    "RunningStatusInfo",
    T.f32("speed", "线速度", "speed", unit="m/s"),
    T.f32("acceleration", "线加速度", "acceleration", unit="m/s²"),
    T.f32("angular_speed", "角速度", "angular speed", unit="rad/s"),
    T.u8("work_mode", "工作模式", "work mode", choices={
        0: ("待机", "standby"), 1: ("手动", "manual"), 2: ("半自动", "semi-automatic"), 3: ("自动", "automatic"),
        4: ("示教", "teaching"), 5: ("服务", "service (upgrading)"), 6: ("维修", "maintenance")}),
    T.u8("agv_state", "AGV状态", "AGV state", choices=AgvState),
    T.u8("ability_configured", "能力集已配置", "ability set configured", choices=NO_YES, later_edition=True),
    T.reserved(5),
)

SequencedId = T.struct(
    "StateSequence",
    T.u32("sequence", "序列号", "sequence number"),
    T.u32("id", "ID", "id"),
)

TaskStatus = T.struct(
    "TaskStatusInfo",
    T.u32("order_id", "订单ID", "order id", help_en="0: no task"),
    T.u32("task_key", "任务KEY", "task key"),
    T.count("point_count", T.U8, "points", "点状态序列长度", "point count"),
    T.count("path_count", T.U8, "paths", "段状态序列长度", "path count"),
    T.reserved(2),
    T.table("points", SequencedId, "点状态序列", "points to go", count="point_count",
            help_en="received and not yet executed"),
    T.table("paths", SequencedId, "段状态序列", "paths to go", count="path_count"),
)

BatteryStatus = T.struct(
    "BatteryStatusInfo",
    T.f32("level", "电量百分比", "battery level", help_en="the spec's example sends 0..1"),
    T.f32("voltage", "电压", "voltage", unit="V"),
    T.f32("current", "电流", "current", unit="A"),
    T.u8("charge_state", "充电情况", "charging",
         choices={0: ("放电", "discharging"), 1: ("充电", "charging"), 2: ("充满电", "full")}),
    T.reserved(7),
)

AbnormalEvent = T.struct(
    "AbnormalEventStatusInfo",
    T.u16("event_code", "事件码", "event code", choices=EVENT_CODES, open_choices=True, hex=True),
    T.u16("level", "异常等级", "level", choices=EVENT_LEVELS),
    T.reserved(8),
)

ActionStatus = T.struct(
    "ActionInfo",
    T.u32("action_id", "动作id", "action id", help_en="0: no data"),
    T.u8("state", "动作状态", "state", choices=ActionState),
    T.reserved(7),
)

_info_size, _info_content = T.sized("size", T.U16, "content", T.Rest(), "信息内容size", "content size",
                                    "信息内容", "content")
ReportInfo = T.struct(
    "Info",
    _info_size,
    T.u16("message_type", "消息类型", "message type"),
    _info_content,
)

AgvStatusReply = T.struct(
    "AgvStatusReply",
    T.count("abnormal_count", T.U8, "abnormal_events", "异常事件状态信息长度", "abnormal event count"),
    T.count("action_count", T.U8, "actions", "动作状态长度", "action status count"),
    T.count("info_count", T.U8, "infos", "信息数量", "info count"),
    T.reserved(1),
    T.nested("location", LocationStatus, "位置状态信息", "location"),
    T.nested("running", RunningStatus, "运行状态信息", "running"),
    T.nested("task", TaskStatus, "任务状态信息", "task"),
    T.nested("battery", BatteryStatus, "电池状态信息", "battery"),
    T.table("abnormal_events", AbnormalEvent, "异常事件状态信息", "abnormal events", count="abnormal_count"),
    T.table("actions", ActionStatus, "动作状态", "action states", count="action_count"),
    T.table("infos", ReportInfo, "机器人上报需要处理的信息", "reported information", count="info_count"),
)

# §8.3 ----------------------------------------------------------------------------------------
LoadStatus = T.struct(
    "LoadStatusInfo",
    T.ascii_text("load_id", 64, "货物ID", "load id", help_en="filled where RFID is used"),
    T.u8("state", "货物状态", "state", choices={0: ("无货", "empty"), 1: ("有货", "loaded")}),
    T.u16("load_type", "货物类型", "load type", help_en="defined by the application"),
    T.u8("position_index", "货物的方位索引", "position index"),
    T.reserved(4),
)

LoadStatusReply = T.struct(
    "LoadStatusReply",
    T.count("load_count", T.U8, "loads", "载货状态的数量", "load count"),
    T.reserved(3),
    T.table("loads", LoadStatus, "载货状态信息结构体", "loads", count="load_count"),
)

# §8.4 ----------------------------------------------------------------------------------------
Subscription = T.struct(
    "Info",
    T.u16("command", "命令码", "command", hex=True, choices={0: ("不订阅", "unused"), 0xAF: ("AGV状态", "AGV status (0xAF)"),
                                                    0xB0: ("载货状态", "load status (0xB0)")},
          help_en="0 marks an unused slot", default=0xAF),
    T.u16("interval", "上报间隔时间", "interval", unit="ms", default=100),
    T.u32("duration", "上报持续时间", "duration", unit="ms", default=10000,
          help_en="renew before it runs out"),
    T.reserved(8),
)

SubscribeRequest = T.struct(
    "SubscribeRequest",
    T.table("subscriptions", Subscription, "订阅的信令信息结构体", "subscriptions", capacity=SUBSCRIPTION_SLOTS),
    T.ascii_text("uuid", 64, "uuid", "uuid", help_en="echoed in the reply"),
)

SubscribeReply = T.struct(
    "SubscribeReply",
    T.ascii_text("uuid", 64, "uuid", "uuid"),
    T.u8("errcode", "errcode", "result", choices=SubscribeResult),
)

# §8.6 / §8.7 ---------------------------------------------------------------------------------
Ability = T.struct(
    "Ability",
    T.u16("ability_type", "能力类型", "ability", default=1, open_choices=True,
          choices={0x01: ("调用方指定识别调整", "caller-specified recognition adjustment")}),
    T.reserved(2),
)

AbilityRequest = T.struct(
    "AbilityRequest",
    T.count("ability_count", T.U16, "abilities", "指定能力数量", "ability count"),
    T.reserved(2),
    T.table("abilities", Ability, "能力集合", "abilities", count="ability_count"),
)

Polygon = T.struct(
    "POLYGON",
    T.count("vertex_count", T.U8, "vertices", "多边形数量", "vertex count"),
    T.reserved(3),
    T.table("vertices", FreeCoordinate, "机器人实时占据的多边形", "vertices", count="vertex_count",
            help_en="counter-clockwise (boost::geometry polygon)"),
)

NearbyVehiclesRequest = T.struct(
    "NearbyVehiclesRequest",
    T.count("vehicle_count", T.U8, "vehicles", "周围机器人数量", "vehicle count"),
    T.reserved(3),
    T.table("vehicles", Polygon, "周围n个的实时多边形", "vehicle outlines", count="vehicle_count"),
)

COMMANDS = [
    Command(0xAE, "order", G, "路径拼接", "dispatch order", OrderRequest, None, Effect.MOTION, "8.1",
            navigation=Navigation(NavKind.ORDER, order_id="order_id")),
    Command(0xAF, "agv_status", G, "查询AGV状态", "get AGV status", None, AgvStatusReply, Effect.READ, "8.2",
            pushable=True),
    Command(0xB0, "load_status", G, "查询载货状态", "get load status", None, LoadStatusReply, Effect.READ, "8.3",
            pushable=True),
    Command(0xB1, "subscribe", G, "下发订阅信令", "subscribe", SubscribeRequest, SubscribeReply, Effect.READ,
            "8.4", help_en="the controller pushes 0xAF/0xB0 at the interval for the duration",
            limits=Limits(slots=SUBSCRIPTION_SLOTS)),
    Command(0xB2, "instant_action", G, "立即动作指令", "instant action", Action, None, Effect.MOTION, "8.5",
            navigation=Navigation(
                NavKind.ORDER, "action_type", ends=frozenset({ActionType.CANCEL}), order_id="params.order_id",
                cancel={"action_type": int(ActionType.CANCEL), "exec_mode": 0,
                        "params": {"stop_now": int(StopNow.AT_ONCE)}})),
    Command(0xB7, "set_abilities", G, "设置能力集指令", "set abilities", AbilityRequest, None, Effect.WRITE, "8.6"),
    Command(0xB9, "nearby_vehicles", G, "避障车附近其他车辆信息下发", "nearby vehicles", NearbyVehiclesRequest,
            None, Effect.WRITE, "8.7"),
]
