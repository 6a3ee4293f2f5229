"""Laser navigation service, spec §5."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.meta import NO_YES, CodeTable, Required, choices
from kctool.protocol.registry import Command, Effect, Navigation, NavKind, ServiceGroup

G = ServiceGroup.LASER


class TaskStatus(CodeTable):
    """0x17 ``task_status`` / 0x1D ``status``."""

    NONE = 0, "无导航点任务", "no navigation task"
    WAITING = 1, "等待", "waiting"
    HEADING = 2, "正在前往导航点", "heading to the target"
    PAUSED = 3, "暂停", "paused"
    COMPLETED = 4, "完成", "completed"
    FAILED = 5, "失败", "failed"
    EXITED = 6, "退出", "exited"
    WAITING_DOOR = 7, "等待开/关门", "waiting for a door"


TASK_STATUS = choices(TaskStatus)


class Mode(CodeTable):
    """0x11 ``mode`` (and 0x17's ``mode``)."""

    MANUAL = 0, "切换至手动模式", "manual"
    AUTO = 1, "切换至自动模式", "automatic"


class LocalisationState(CodeTable):
    """0x17 ``localisation_state``."""

    FAILED = 0, "失败", "failed"
    OK = 1, "成功", "succeeded"
    LOCATING = 2, "定位中", "locating"
    DONE = 3, "定位完成", "done"


#: 0x17 ``map_name``: ASCII, zero-padded to this many bytes
MAP_NAME_WIDTH = 64
#: 0x1D passed / remaining point slots
NAV_POINT_SLOTS = 126

# §5.1 ----------------------------------------------------------------------------------------
SwitchModeRequest = T.struct(
    "SwitchModeRequest",
    T.u8("mode", "手自动切换", "mode", choices=Mode, default=int(Mode.AUTO),
         help_en="manual allows relocation (0x14); automatic allows navigation"),
    T.reserved(3),
)

# §5.2 ----------------------------------------------------------------------------------------
RelocateRequest = T.struct(
    "RelocateRequest",
    T.f64("x", "机器人坐标x", "x", unit="m"),
    T.f64("y", "机器人坐标y", "y", unit="m"),
    T.f64("angle", "机器人朝向角A", "heading", unit="rad"),
)

# §5.3 ----------------------------------------------------------------------------------------
PositionReply = T.struct(
    "PositionReply",
    T.f64("x", "机器人坐标x", "x", unit="m"),
    T.f64("y", "机器人坐标y", "y", unit="m"),
    T.f64("angle", "机器人朝向角A", "heading", unit="rad"),
    T.f64("confidence", "定位置信度", "localisation confidence"),
    T.u16("laser_count", "总激光数量", "laser beams", help_en="natural-feature localisation"),
    T.u16("valid_laser_count", "有效激光数量", "valid beams"),
    T.u16("matched_laser_count", "匹配到的有效激光数量", "matched beams"),
    T.u16("matched_reflector_count", "匹配到的反光柱数量", "matched reflectors",
          help_en="reflector localisation"),
    T.u16("point_id", "机器人所在路径点ID", "current point id", help_en="0: not on a point"),
    T.u16("path_id", "机器人所在的路径ID", "current path id", help_en="0: not on a path"),
    T.u16("advanced_area_id", "机器人所在的第一个高级区域ID", "first advanced area id",
          help_en="0: not in an advanced area"),
    T.u16("avoid_group", "机器人所在高级区域的避障分组编号", "obstacle-avoidance group",
          help_en="0: not in an advanced area"),
    T.f64("odom_x", "机器人里程计x坐标", "odometry x", unit="m"),
    T.f64("odom_y", "机器人里程计y坐标", "odometry y", unit="m"),
    T.f64("odom_angle", "机器人里程计的角度", "odometry heading", unit="rad"),
    T.table("advanced_area_ids", T.U16, "当前所在高级区域ID", "advanced area ids", capacity=4,
            help_en="ids of the advanced areas the vehicle is in; 0 = unused slot"),
)

# §5.4 ----------------------------------------------------------------------------------------
class NavOperation(CodeTable):
    """0x16 ``operation``."""

    START = 0, "开始导航", "start"
    CANCEL = 1, "取消导航", "cancel"
    PAUSE = 2, "暂停导航", "pause"
    RESUME = 3, "继续导航", "resume"
    CREATE_PAUSED = 4, "创建导航任务并暂停导航", "create paused"
    RETURN_HOME = 5, "返航（未启用）", "return home (inactive)"
    ONTO_PATH = 6, "从路径外导航到路径上", "from off-path onto the path"
    CANCEL_NOW = 7, "立即取消", "cancel at once"


class NavMode(CodeTable):
    """0x16 ``mode``."""

    TO_POINT = 0, "导航到路径点", "to a point"
    TO_PATH_POINT = 1, "导航到路径上的点", "to a point on a path"
    FREE = 2, "自由导航到地图坐标", "free navigation to a map coordinate"


NAV_OPERATIONS = choices(NavOperation)
NAV_MODES = choices(NavMode)

PathEnds = T.struct(
    "PathEnds",
    T.u16("start_id", "路径起点ID", "start point id"),
    T.u16("end_id", "路径终点ID", "end point id"),
)

NavigateRequest = T.struct(
    "NavigateRequest",
    T.u8("operation", "操作", "operation", choices=NavOperation),
    T.u8("mode", "导航方式", "navigation mode", choices=NavMode),
    T.u8("specify_path", "是否指定导航路径", "specified path", choices=NO_YES),
    T.u8("traffic_control", "是否启用交通管理", "traffic management", choices=NO_YES,
         help_en="1: every point and path must be requested before use"),
    T.ascii_text("point_id", 8, "路径点ID", "target point id", help_en="text; used with mode 0",
                 required=Required.when(operation={NavOperation.START, NavOperation.CREATE_PAUSED},
                                        mode={NavMode.TO_POINT})),
    T.u16("path_start_id", "目标路径起点ID", "target path start id", help_en="used with mode 1"),
    T.u16("path_end_id", "目标路径终点ID", "target path end id", help_en="used with mode 1"),
    T.f32("target_x", "目标点坐标x", "target x", unit="m", help_en="used with mode 1 (and 2)"),
    T.f32("target_y", "目标点坐标y", "target y", unit="m"),
    T.f32("target_theta", "目标点坐标theta", "target heading", unit="rad"),
    T.reserved(1),
    T.u8("stop_at_next_point", "取消时到下一个点停车", "stop at the next point (cancel)",
         choices=NO_YES, later_edition=True),
    T.count("path_point_count", T.U16, "path_points", "指定路径的路径点数量", "specified path point count",
            range=(0, 128)),
    T.table("path_points", T.U16, "指定路径的所有路径点ID", "specified path point ids", capacity=128,
            count="path_point_count", help_en="start and end included; used when 'specified path' is 1",
            required=Required.when(operation={NavOperation.START, NavOperation.CREATE_PAUSED}, specify_path={1})),
    T.f32("speed_factor", "速度系数", "speed factor", later_edition=True, help_en="0: unused"),
    T.reserved(8),
    T.count("forbidden_count", T.U8, "forbidden_paths", "禁止通行路径的路径数量", "forbidden path count",
            range=(0, 32)),
    T.reserved(3),
    T.table("forbidden_paths", PathEnds, "禁止通行路径", "forbidden paths", capacity=32,
            count="forbidden_count"),
)

# §5.5 ----------------------------------------------------------------------------------------
RunStatusReply = T.struct(
    "RunStatusReply",
    T.f64("temperature", "本体温度", "body temperature", unit="°C"),
    T.f64("x", "位置的X坐标", "x", unit="m"),
    T.f64("y", "位置的Y坐标", "y", unit="m"),
    T.f64("angle", "位置的朝向角度", "heading", unit="rad"),
    T.f64("battery", "电池电量", "battery level", range=(0.0, 1.0), help_en="0..1"),
    T.u8("blocked", "是否被阻挡", "blocked", choices={0: ("未被阻挡", "no"), 1: ("被阻挡", "yes")}),
    T.u8("charging", "是否在充电", "charging", choices={0: ("未在充电", "no"), 1: ("正在充电", "yes")}),
    T.u8("mode", "运行模式", "mode", choices={0: ("手动", "manual"), 1: ("自动", "automatic")}),
    T.u8("map_load_state", "地图载入状态", "map load state",
         choices={0: ("载入成功", "loaded"), 1: ("载入失败", "failed"), 2: ("未载入地图", "no map"),
                  3: ("正在载入地图", "loading")}),
    T.u32("target_id", "当前的目标点id", "current target point id"),
    T.f64("speed", "前进速度", "forward speed", unit="m/s"),
    T.f64("turn_speed", "转弯速度", "turning speed", unit="rad/s"),
    T.f64("voltage", "电池电压", "battery voltage", unit="V", help_en="positive while charging"),
    T.f64("current", "电流", "current", unit="A", help_en="positive while charging, negative discharging"),
    T.u8("task_status", "当前任务状态", "task status", choices=TaskStatus),
    T.u8("localisation_method", "当前定位方式", "localisation method",
         choices={1: ("二维码定位", "QR code"), 2: ("磁定位", "magnetic"),
                  3: ("激光无反定位", "laser, natural features"), 4: ("激光有反定位", "laser, reflectors"),
                  5: ("april_tag/高反码定位", "AprilTag / reflective code"), 6: ("gps定位", "GPS")},
         default=3),
    T.u16("map_version", "地图版本号", "map version"),
    T.reserved(4),
    T.f64("mileage", "累计行驶里程", "total mileage", unit="m"),
    T.f64("run_time", "本次运行时间", "time since power-on", unit="ms"),
    T.f64("total_run_time", "累计运行时间", "total running time", unit="ms"),
    T.u8("localisation_state", "机器人定位状态", "localisation state", choices=LocalisationState),
    T.u8("traffic_controlled", "交通管制", "traffic control",
         choices={0: ("未交通管制", "free"), 1: ("交通管制", "held")}),
    T.reserved(2),
    T.u32("map_count", "地图数量", "map count"),
    T.ascii_text("map_name", MAP_NAME_WIDTH, "当前地图名称", "current map name"),
    T.f32("confidence", "置信度", "confidence", range=(0.0, 1.0)),
)

# §5.6 ----------------------------------------------------------------------------------------
NavStatusReply = T.struct(
    "NavStatusReply",
    T.u8("status", "状态", "status", choices=TaskStatus),
    T.reserved(3),
    T.u16("target_id", "目标点ID", "target point id"),
    T.reserved(2),
    T.table("passed_points", T.U16, "已经经过的路径点ID", "passed point ids", capacity=NAV_POINT_SLOTS,
            help_en="0 marks an unused slot"),
    T.table("remaining_points", T.U16, "未经过的路径点ID", "remaining point ids", capacity=NAV_POINT_SLOTS,
            help_en="0 marks an unused slot"),
)

COMMANDS = [
    Command(0x11, "switch_mode", G, "手自动切换", "switch manual/automatic", SwitchModeRequest, None,
            Effect.WRITE, "5.1"),
    Command(0x14, "relocate", G, "机器人手动定位", "relocate (manual)", RelocateRequest, None,
            Effect.WRITE, "5.2", help_en="only in manual mode; confirm with 0x1F before navigating"),
    Command(0x15, "position", G, "获取机器人当前位置", "get position", None, PositionReply,
            Effect.READ, "5.3"),
    Command(0x16, "navigate", G, "导航控制", "navigation control", NavigateRequest, None,
            Effect.MOTION, "5.4",
            navigation=Navigation(
                NavKind.LASER, "operation",
                starts=frozenset({NavOperation.START, NavOperation.RESUME, NavOperation.CREATE_PAUSED,
                                  NavOperation.ONTO_PATH}),
                ends=frozenset({NavOperation.CANCEL, NavOperation.CANCEL_NOW}),
                cancel={"operation": int(NavOperation.CANCEL)})),
    Command(0x17, "run_status", G, "查询机器人运行状态", "get run status", None, RunStatusReply,
            Effect.READ, "5.5",
            # the table ends at 0xBC (188); real controllers and the spec's example send 0xC0 (192):
            # 4 zero bytes after the 0xB8 FLOAT32 (docs/protocol-notes.md finding 7)
            reply_padding=4),
    Command(0x1D, "nav_status", G, "查询机器人导航状态", "get navigation status", None, NavStatusReply,
            Effect.READ, "5.6"),
    Command(0x1F, "confirm_position", G, "确认机器人位置", "confirm position", None, None,
            Effect.WRITE, "5.7", help_en="needed after power-on and after a relocation"),
]
