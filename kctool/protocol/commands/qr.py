"""QR-code navigation service, spec §6: task control, tasks of up to 30 / 2048 / 1392 segments."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.actions import Action
from kctool.protocol.meta import DISABLE_ENABLE, NO_YES, CodeTable, choices
from kctool.protocol.registry import Command, Effect, Limits, Navigation, NavKind, ServiceGroup

G = ServiceGroup.QR

class QrControl(CodeTable):
    """0xF0 ``control`` (0xF7's is a subset, `SPLICE_CONTROL`); any other code cancels (§6.1)."""

    PAUSE_AT_POINT = 0x00, "到点暂停任务", "pause at the next point"
    CONTINUE = 0x01, "继续任务", "continue"
    CANCEL = 0x02, "取消任务", "cancel"
    START = 0x03, "启动任务", "start"
    PASS_TRAFFIC = 0x04, "允许通过交通管制路段", "pass the traffic-controlled section"
    CLEAR_FAULT = 0x06, "清除故障", "clear fault"
    CANCEL_AT_POINT = 0x07, "延时取消任务，到下一个二维码点取消任务", "cancel at the next QR point"
    PAUSE_NOW = 0x08, "立即暂停任务", "pause at once"
    START_NO_ADJUST = 0x09, "启动任务到点不调整", "start, no adjustment at points"
    FLEXIBLE = 0x0A, "柔性到点", "flexible arrival"


QR_CONTROL = choices(QrControl)

# Segment limits (spec §6.2, §6.4-§6.6).
#: 0xF1: one packet of at most 30 segments
QR_TASK_SEGMENTS = 30
#: 0xF5 / 0xF6: at most 2048 segments in all
LONG_TASK_SEGMENTS = 2048
#: 0xF5: 30 segments a packet
LONG_PACKET_SEGMENTS = 30
#: 0xF6: 20 segments a packet (and they must fit the data area with their actions)
ACTION_PACKET_SEGMENTS = 20
#: 0xF7: at most 1392 segments spliced
SPLICE_SEGMENTS = 1392


class QrRunStatus(CodeTable):
    """0xF2 / 0xF8 ``run_status`` (each reply adds codes of its own, see the layouts)."""

    DONE = 0x00, "空闲/完成导航任务", "idle / task completed"
    RUNNING = 0x01, "正在执行导航任务", "running"
    PAUSED = 0x02, "导航任务被暂停", "paused"
    TOO_MANY = 0x03, "任务段个数超限", "too many segments"
    OFF_TAG = 0x04, "需要小车停在正确的二维码标签上", "vehicle must stand on the right QR tag"
    DOWNLOAD_FAILED = 0x05, "任务下发失败", "task download failed"
    WRONG_TAG = 0x06, "当前检测标签ID错误", "wrong tag id detected"
    LOST_WHILE_LOCALISING = 0x07, "定位时脱离二维码", "lost the QR code while localising"
    LEFT_TRACK = 0x08, "运行时脱离二维码轨道", "left the QR track while running"
    BAD_TASK = 0x09, "当前执行的任务信息出错", "current task data wrong"
    IDLE = 0x0A, "空闲", "idle"


ROTATION_LIMIT = choices({0: ("双向", "both ways"), 1: ("顺时针", "clockwise"), 2: ("逆时针", "counter-clockwise")})
STOP_FLAG = choices({0: ("不必中止", "no stop"), 1: ("需要中止", "stop")})
LASER_MASK = choices({0: ("不屏蔽", "not masked"), 1: ("屏蔽", "masked")})
TURNTABLE_ACTIONS = choices({
    0x0000: ("无效", "none"),
    0x0001: ("转盘随动", "turntable follows"),
    0x0002: ("转盘动作-位置式", "turntable, position mode"),
    0x0003: ("转盘动作-速度式", "turntable, speed mode"),
})
QR_RUN_STATUS = {int(m): (m.zh, m.en) for m in QrRunStatus}


def _angle_limit_fields():
    return (
        T.u8("angle_limit_enabled", "是否启用角度限制", "angle limit", choices=DISABLE_ENABLE),
        T.u8("angle_limit", "角度限制值", "angle limit value", unit="°", range=(0, 90),
             help_en="effective when the angle limit is enabled"),
    )


def _segment_motion(dx_help: str = ""):
    return (
        T.s16("dx", "任务段起点到终点X方向距离", "dx start→end", unit="mm",
              help_en="positive towards +x (forward); 0 for motion on the spot" + dx_help),
        T.s16("dy", "任务段起点到终点Y方向距离", "dy start→end", unit="mm",
              help_en="positive towards +y; 0 for motion on the spot" + dx_help),
        T.u16("heading", "到任务段终点车头方向角度值", "heading at the end", unit="0.1°", range=(0, 3599)),
    )


# §6.1 ----------------------------------------------------------------------------------------
QrControlRequest = T.struct(
    "QrControlRequest",
    T.u8("control", "控制指令", "control", choices=QrControl, open_choices=True,
         help_en="other codes cancel the task"),
    T.u8("traffic_control", "是否启用交通管理", "traffic management", choices=DISABLE_ENABLE),
    T.reserved(2),
)

# §6.2 / §6.4 Landmark (16 bytes) --------------------------------------------------------------
#: the fields 0x00-0x0E that the 0xF1/0xF5 and the 0xF6 landmarks share
_QR_SEGMENT_HEAD = (
    T.u16("end_tag_id", "任务段终点二维码标签ID", "end tag id"),
    T.u16("segment_id", "任务路段ID", "segment id"),
    *_segment_motion(),
    T.u8("stop", "到该段终点后中止标志", "stop at the end", choices=STOP_FLAG),
    T.u8("laser_mask", "激光屏蔽使能", "laser masking", choices=LASER_MASK),
    T.u16("speed", "该任务路段运行线速度", "speed", unit="cm/s"),
    T.u8("rotation_limit", "角度旋转限制", "rotation direction", choices=ROTATION_LIMIT),
)

QrLandmark = T.struct(
    "QrLandmark",
    *_QR_SEGMENT_HEAD,
    T.reserved(1),
)

QrTaskRequest = T.struct(
    "QrTaskRequest",
    T.count("segment_count", T.U16, "segments", "任务段数量", "segment count", range=(1, QR_TASK_SEGMENTS)),
    *_angle_limit_fields(),
    T.reserved(2),
    T.reserved(2),
    T.table("segments", QrLandmark, "任务段信息", "segments", count="segment_count"),
)

# §6.3 ----------------------------------------------------------------------------------------
QrStatusReply = T.struct(
    "QrStatusReply",
    T.u8("run_status", "运行状态", "run status", choices={
        **QR_RUN_STATUS, 0x0B: ("交管时标签错误", "wrong tag under traffic control"),
        0x0C: ("运行时标签角度错误", "wrong tag angle while running")}),
    T.u8("waiting", "等待结束中止", "waiting to stop", choices={0: ("没有等待", "no"), 1: ("正在等待", "waiting")}),
    T.u16("heading", "小车车头方向角度", "heading", unit="0.1°", range=(0, 3599)),
    T.u32("last_tag_id", "最后一次读到的二维码ID号", "last tag id read"),
    T.f32("dx", "小车距离上一个二维码X轴方向的距离", "x from the last tag", unit="cm"),
    T.f32("dy", "小车距离上一个二维码Y轴方向的距离", "y from the last tag", unit="cm"),
    T.u32("waiting_tag_id", "等待结束中止的二维码ID", "tag id waited at", help_en="valid while waiting"),
)

# §6.4 ----------------------------------------------------------------------------------------
_TASK_INFO = (
    T.u16("total_segments", "总任务段数量", "total segment count", range=(1, LONG_TASK_SEGMENTS), default=1),
    *_angle_limit_fields(),
    T.reserved(8),
)

LongQrTaskRequest = T.struct(
    "LongQrTaskRequest",
    *_TASK_INFO,
    T.u16("segment_offset", "本次任务段偏移", "offset of this packet", help_en="0, 30, 60, …"),
    T.count("segment_count", T.U16, "segments", "本次任务段数量", "segments in this packet",
            range=(1, LONG_PACKET_SEGMENTS)),
    T.table("segments", QrLandmark, "任务段信息", "segments", count="segment_count"),
)

LongQrTaskReply = T.struct("LongQrTaskReply", *_TASK_INFO)

# §6.5 ----------------------------------------------------------------------------------------
TurntableAction = T.struct(
    "TurntableAction",
    T.u16("turntable", "ActionType动作类型", "turntable action", choices=TURNTABLE_ACTIONS, open_choices=True, hex=True),
    T.u8("blocking", "堵塞类型", "blocking", choices={0: ("不堵塞", "no"), 1: ("堵塞", "blocking")},
         help_en="blocking: navigation waits until the action is done"),
    T.reserved(1),
    T.nested("action", Action, "动作下发指令信息", "action",
             help_en="one action of the action set (12-byte head + parameters)"),
)

ADJUST_BITS = (
    T.bit("no_adjust_position", 1, "不调整前后", "no fore/aft adjustment", choices=NO_YES),
    T.bit("no_adjust_angle", 1, "不调整角度", "no angle adjustment", choices=NO_YES),
)

QrActionLandmark = T.struct(
    "QrActionLandmark",
    *_QR_SEGMENT_HEAD,
    T.u8("rotation_speed", "旋转速度", "rotation speed", unit="0.02 rad/s"),
    T.bits("adjust", T.U8, ADJUST_BITS, "调整限制", "adjustment limits",
           help_en="only for points that need adjusting"),
    T.count("action_count", T.U8, "actions", "携带动作数量", "action count", range=(0, 4)),
    T.u8("action_mode", "动作属性", "action attribute",
         choices={0: ("动作时不允许导航", "no navigation during actions"),
                  1: ("动作时允许导航", "navigation during actions")}),
    T.u8("action_order", "动作优先级", "action order",
         choices={0: ("该段任务前执行动作", "before the segment"), 1: ("该段任务后执行动作", "after the segment")}),
    T.table("actions", TurntableAction, "动作段信息", "actions", count="action_count"),
)

LongQrActionTaskRequest = T.struct(
    "LongQrActionTaskRequest",
    *_TASK_INFO,
    T.u16("segment_offset", "本次任务段偏移", "offset of this packet", help_en="0, 20, 40, …"),
    T.count("segment_count", T.U16, "segments", "本次任务段数量", "segments in this packet",
            range=(1, ACTION_PACKET_SEGMENTS),
            help_en="as many as fit in 512 bytes with their actions"),
    T.table("segments", QrActionLandmark, "任务段信息", "segments", count="segment_count"),
)

# §6.6 ----------------------------------------------------------------------------------------
SPLICE_CONTROL = QrControl.choices(
    QrControl.PAUSE_AT_POINT, QrControl.CONTINUE, QrControl.CANCEL, QrControl.START, QrControl.CLEAR_FAULT,
    QrControl.CANCEL_AT_POINT, QrControl.PAUSE_NOW)

SpliceLandmark = T.struct(
    "SpliceLandmark",
    T.u32("end_tag_id", "任务段终点二维码标签ID", "end tag id"),
    T.u16("segment_id", "任务路段ID", "segment id"),
    *_segment_motion(" (in the segment-start tag's frame)"),
    T.s8("gyro_compensation", "惯导角度补偿", "gyro angle compensation", unit="0.1°", range=(-100, 100),
         help_en="-10°..+10°; the spec types it U8 but gives a signed range"),
    T.u8("laser_mask", "激光屏蔽使能", "laser masking", choices=LASER_MASK),
    T.u16("speed", "该任务路段运行线速度", "speed", unit="cm/s"),
    T.u8("rotation_limit", "角度旋转限制", "rotation direction", choices=ROTATION_LIMIT),
    T.s8("rotation_speed", "旋转速度", "rotation speed", unit="0.02 rad/s"),
    T.u8("angle_limit", "角度限制值", "angle limit value", unit="°", range=(0, 90)),
    T.bits("adjust", T.U8, ADJUST_BITS + (
        T.bit("end_angle_limit", 1, "终点启用角度限制", "angle limit at the end", choices=NO_YES),
        T.bit("no_flexible_arrival", 1, "充电桩不柔性到点", "no flexible arrival at chargers", choices=NO_YES),
    ), "调整限制", "adjustment limits"),
    T.count("action_count", T.U8, "actions", "携带动作数量", "action count", range=(0, 4)),
    T.reserved(7),
    T.table("actions", TurntableAction, "动作段信息", "actions", count="action_count"),
)

_SPLICE_INFO = (
    T.u32("end_tag_id", "总任务终点二维码标签ID", "task end tag id"),
    T.u16("control", "控制指令", "control", choices=SPLICE_CONTROL, open_choices=True,
          help_en="other codes cancel the task"),
    T.u16("task_sequence", "任务序列号", "task sequence number"),
    T.u16("path_sequence", "路径序列号", "path sequence number", help_en="starts at 0"),
    T.count("segment_count", T.U16, "segments", "本次路径段数量", "segments in this packet",
            help_en="packet at most 512 bytes; at most 1392 segments spliced"),
    T.reserved(12),
    T.table("segments", SpliceLandmark, "任务段信息", "segments", count="segment_count"),
)

SpliceQrTaskRequest = T.struct("SpliceQrTaskRequest", *_SPLICE_INFO)
SpliceQrTaskReply = T.struct("SpliceQrTaskReply", *_SPLICE_INFO)

# §6.7 ----------------------------------------------------------------------------------------
QrSegmentStatusReply = T.struct(
    "QrSegmentStatusReply",
    T.u16("task_sequence", "任务序列号", "task sequence number"),
    T.u16("path_sequence", "路径序列号", "path sequence number"),
    T.u16("run_status", "运行状态", "run status",
          choices={**QR_RUN_STATUS, 0x00: ("完成导航任务", "task completed"),
                   0xFF: ("自动标定中", "auto-calibrating")}),
    T.u16("heading", "小车车头方向角度", "heading", unit="0.1°", range=(0, 3599)),
    T.u32("last_tag_id", "最后一次读到的二维码ID号", "last tag id read"),
    T.u32("waiting_tag_id", "等待结束中止的二维码ID", "tag id waited at"),
    T.f32("dx", "小车距离上一个二维码X轴方向的距离", "x from the last tag", unit="cm"),
    T.f32("dy", "小车距离上一个二维码Y轴方向的距离", "y from the last tag", unit="cm"),
    T.bits("other", T.U8, (
        T.bit("waiting", 1, "正在等待", "waiting", choices=NO_YES),
        T.bit("no_code_seen", 1, "没有扫到二维码", "no code in view", choices=NO_YES),
    ), "其他状态", "other status"),
    T.reserved(7),
)

#: a task upload: loading a QR task starts the QR navigation (as far as STOP is concerned)
_QR_UPLOAD = Navigation(NavKind.QR)

COMMANDS = [
    Command(0xF0, "qr_control", G, "二维码导航任务控制", "QR task control", QrControlRequest, None,
            Effect.MOTION, "6.1",
            navigation=Navigation(
                NavKind.QR, "control",
                starts=frozenset({QrControl.CONTINUE, QrControl.START, QrControl.PASS_TRAFFIC,
                                  QrControl.START_NO_ADJUST, QrControl.FLEXIBLE}),
                ends=frozenset({QrControl.CANCEL, QrControl.CANCEL_AT_POINT}), others_end=True,
                cancel={"control": int(QrControl.CANCEL)})),
    Command(0xF1, "qr_task", G, "下发二维码导航任务", "QR task (≤30 segments)", QrTaskRequest, None,
            Effect.MOTION, "6.2", navigation=_QR_UPLOAD,
            limits=Limits(segments=QR_TASK_SEGMENTS, segments_per_packet=QR_TASK_SEGMENTS)),
    Command(0xF2, "qr_status", G, "获取二维码导航状态", "get QR status", None, QrStatusReply,
            Effect.READ, "6.3"),
    Command(0xF5, "long_qr_task", G, "下发长路径二维码任务", "long QR task (≤2048 segments)",
            LongQrTaskRequest, LongQrTaskReply, Effect.MOTION, "6.4", navigation=_QR_UPLOAD,
            limits=Limits(segments=LONG_TASK_SEGMENTS, segments_per_packet=LONG_PACKET_SEGMENTS)),
    Command(0xF6, "long_qr_action_task", G, "下发长路径带动作二维码任务", "long QR task with actions",
            LongQrActionTaskRequest, LongQrTaskReply, Effect.MOTION, "6.5", navigation=_QR_UPLOAD,
            limits=Limits(segments=LONG_TASK_SEGMENTS, segments_per_packet=ACTION_PACKET_SEGMENTS)),
    Command(0xF7, "splice_qr_task", G, "下发可拼接的带动作二维码任务", "spliceable QR task with actions",
            SpliceQrTaskRequest, SpliceQrTaskReply, Effect.MOTION, "6.6", navigation=_QR_UPLOAD,
            limits=Limits(segments=SPLICE_SEGMENTS)),
    Command(0xF8, "qr_segment_status", G, "获取带任务段二维码导航状态", "get QR segment status", None,
            QrSegmentStatusReply, Effect.READ, "6.7"),
]
