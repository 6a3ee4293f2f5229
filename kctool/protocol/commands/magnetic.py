"""Magnetic navigation service, spec §7."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.meta import DISABLE_ENABLE, CodeTable, choices
from kctool.protocol.registry import Command, Effect, Navigation, NavKind, ServiceGroup

G = ServiceGroup.MAGNETIC

SEGMENT_TYPES = choices({0x0: ("直路", "straight"), 0x1: ("左岔路", "left fork"), 0x2: ("右岔路", "right fork"),
                         0x3: ("左右岔路", "left and right fork")})
MOTIONS = choices({
    0x00: ("前进", "forward"),
    0x01: ("前进+左转", "forward + left turn"),
    0x02: ("前进+右转", "forward + right turn"),
    0x03: ("后退", "backward"),
    0x04: ("后退+左转", "backward + left turn"),
    0x05: ("后退+右转", "backward + right turn"),
    0x06: ("原地左转90°+前进", "turn left 90° on the spot + forward"),
    0x07: ("原地右转90°+前进", "turn right 90° on the spot + forward"),
    0x08: ("原地左转90°+后退", "turn left 90° on the spot + backward"),
    0x09: ("原地右转90°+后退", "turn right 90° on the spot + backward"),
    0x0A: ("右横移", "crab right"),
    0x0B: ("左横移", "crab left"),
})

class MagneticControl(CodeTable):
    """0xE1 ``control`` (0x04 and 0x05 are listed without meaning in the spec)."""

    PAUSE = 0x00, "暂停任务", "pause"
    CONTINUE = 0x01, "继续任务", "continue"
    CANCEL = 0x02, "取消任务", "cancel"
    START = 0x03, "启动任务", "start"
    CLEAR_FAULT = 0x06, "清除故障", "clear fault"
    CANCEL_AFTER_TURN = 0x07, "转弯结束后取消任务", "cancel after the turn"


class MagneticNavStatus(CodeTable):
    """0xE2 ``nav_status``."""

    IDLE = 0x00, "空闲", "idle"
    PAUSED = 0x01, "导航任务被暂停", "paused"
    RUNNING = 0x02, "正在执行导航任务", "running"
    CANCELLED = 0x03, "导航任务被取消", "cancelled"
    DONE = 0x04, "完成导航任务", "completed"


# §7.1 ----------------------------------------------------------------------------------------
MagneticLandmark = T.struct(
    "MagneticLandmark",
    T.u16("segment_id", "路段ID", "segment id"),
    T.bits("motion_control", T.U8, (
        T.bit("motion", 4, "运动方式", "motion", choices=MOTIONS),
        T.bit("segment_type", 4, "路段类型", "segment type", choices=SEGMENT_TYPES),
    ), "运动控制", "motion control", help_en="high nibble: segment type; low nibble: motion"),
    T.u8("traffic_flag", "交通管理标志", "traffic control",
         choices={0: ("非交通管制", "not controlled"), 1: ("交通管制", "controlled")}),
    T.u16("length", "路段的长度", "length", unit="cm"),
    T.u16("speed", "直路速度", "straight speed", unit="cm/s"),
    T.u16("angular_speed", "角速度", "angular speed", unit="0.01 rad/s"),
    T.u16("derail_distance", "脱轨距离", "derail distance", unit="cm"),
)

Tagmark = T.struct(
    "Tagmark",
    T.u16("segment_id", "所属路段ID", "owning segment id"),
    T.reserved(2),
    T.u32("tag_id", "路标（路径点）ID", "tag (point) id",
          help_en="a tag between two segments is sent twice, once for each"),
)

MagneticTaskRequest = T.struct(
    "MagneticTaskRequest",
    T.count("landmark_count", T.U16, "landmarks", "路段数量", "segment count"),
    T.count("tagmark_count", T.U16, "tagmarks", "路标数量", "tag count"),
    T.f32("stop_distance", "停止距离", "stop distance", help_en="the spec gives no unit"),
    T.reserved(4),
    T.reserved(4),
    T.table("landmarks", MagneticLandmark, "路段信息", "segments", count="landmark_count"),
    T.table("tagmarks", Tagmark, "路标信息", "tags", count="tagmark_count"),
)

# §7.2 ----------------------------------------------------------------------------------------
MagneticControlRequest = T.struct(
    "MagneticControlRequest",
    T.u8("control", "控制指令", "control", choices=MagneticControl,
         help_en="0x04 and 0x05 are listed without meaning in the spec"),
    T.u8("traffic_control", "是否启用交通管理", "traffic management", choices=DISABLE_ENABLE),
    T.reserved(2),
)

# §7.3 ----------------------------------------------------------------------------------------
MagneticStatusReply = T.struct(
    "MagneticStatusReply",
    T.u8("run_status", "运行状态", "run status", choices={
        0x00: ("正常", "normal"), 0x01: ("地标故障", "landmark fault"), 0x02: ("脱轨故障", "derailed"),
        0x05: ("弧线转弯故障", "arc turn fault"), 0x06: ("直角转弯故障", "right-angle turn fault"),
        0xFF: ("未知故障", "unknown fault")}),
    T.reserved(1),
    T.u8("nav_status", "导航状态", "navigation status", choices=MagneticNavStatus),
    T.u8("tag_detected", "路标检测状态", "tag detected", choices={0: ("未检测到路标", "no"), 1: ("检测到路标", "yes")}),
    T.u16("segment_id", "所在路段ID", "current segment id"),
    T.u8("nav_blocked", "是否允许导航", "navigation allowed",
         choices={0: ("正常", "allowed"), 1: ("不允许导航，磁条检测异常", "not allowed: magnetic strip fault")}),
    T.u8("traffic_waiting", "等待交通管制", "waiting for traffic control", choices={0: ("不等待", "no"), 1: ("等待", "yes")}),
    T.f32("distance", "小车位置距离路段起点的距离", "distance from the segment start", unit="cm"),
    T.s16("heading", "小车朝向角", "heading", unit="°", range=(-180, 180)),
    T.u8("heading_valid", "小车朝向角是否有效", "heading valid", choices={0: ("无效", "no"), 1: ("有效", "yes")}),
    T.u8("localisation_state", "小车定位状态", "localisation state", choices={
        0: ("成功", "succeeded"), 1: ("需要重新定位", "needs relocation"), 2: ("定位中", "locating"),
        3: ("定位完成", "done")}),
    T.u16("traffic_segment_id", "等待的管制路段ID", "controlled segment waited for",
          help_en="valid while waiting for traffic control"),
    T.u16("path_start_id", "路径起点ID", "path start point id"),
)

# §7.4 ----------------------------------------------------------------------------------------
MagneticRelocateRequest = T.struct(
    "MagneticRelocateRequest",
    T.u16("segment_id", "所在路段ID", "segment id"),
    T.s16("heading", "小车朝向角", "heading", unit="°", range=(-180, 180)),
    T.f32("distance", "小车位置距离路段起点的距离", "distance from the segment start", unit="cm"),
    T.u16("start_point_id", "起始点ID", "start point id"),
    T.u8("segment_kind", "路段信息", "segment kind", choices={0: ("磁条", "magnetic strip"), 1: ("磁钉", "magnetic nails")}),
    T.reserved(1),
)

MagneticRelocateReply = T.struct(
    "MagneticRelocateReply",
    T.u8("status", "重定位状态", "relocation status", choices={0: ("重定位成功", "succeeded"), 1: ("重定位失败", "failed")}),
    T.reserved(3),
)

COMMANDS = [
    Command(0xE0, "magnetic_task", G, "任务信息下发", "magnetic task", MagneticTaskRequest, None,
            Effect.MOTION, "7.1", navigation=Navigation(NavKind.MAGNETIC)),
    Command(0xE1, "magnetic_control", G, "任务控制命令下发", "magnetic task control", MagneticControlRequest,
            None, Effect.MOTION, "7.2",
            navigation=Navigation(
                NavKind.MAGNETIC, "control",
                starts=frozenset({MagneticControl.CONTINUE, MagneticControl.START}),
                ends=frozenset({MagneticControl.CANCEL, MagneticControl.CANCEL_AFTER_TURN}),
                cancel={"control": int(MagneticControl.CANCEL)})),
    Command(0xE2, "magnetic_status", G, "运行状态获取", "get magnetic status", None, MagneticStatusReply,
            Effect.READ, "7.3"),
    Command(0xE3, "magnetic_relocate", G, "车辆重定位", "magnetic relocation", MagneticRelocateRequest,
            MagneticRelocateReply, Effect.WRITE, "7.4"),
]
