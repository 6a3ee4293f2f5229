"""Traffic-resource commands 0x70/0x71 (supplement, later edition)."""

from __future__ import annotations

from kctool.protocol import types as T
from kctool.protocol.registry import Command, Effect, ServiceGroup

G = ServiceGroup.TRAFFIC

TrafficPath = T.struct(
    "PATH",
    T.u16("path_id", "路径ID", "path id"),
    T.u16("end_point_id", "路径终点ID", "path end point id"),
)

TrafficRequestReply = T.struct(
    "TrafficRequestReply",
    T.u8("request", "请求", "request", choices={0: ("无", "none"), 1: ("请求占用", "request to occupy")}),
    T.count("path_count", T.U8, "paths", "数量", "path count", range=(0, 16)),
    T.reserved(2),
    T.table("paths", TrafficPath, "路径", "paths", count="path_count"),
)

OccupationResultRequest = T.struct(
    "OccupationResultRequest",
    T.u8("result", "结果", "result", choices={0: ("失败", "failed"), 1: ("成功", "succeeded")}),
    T.count("path_count", T.U8, "paths", "数量", "path count", range=(0, 16)),
    T.reserved(2),
    T.table("paths", TrafficPath, "路径", "paths", count="path_count"),
)

COMMANDS = [
    Command(0x70, "traffic_request", G, "查询交通资源请求", "query traffic-resource request", None,
            TrafficRequestReply, Effect.READ, "supplement"),
    Command(0x71, "traffic_result", G, "通知占用结果", "notify occupation result", OccupationResultRequest,
            None, Effect.WRITE, "supplement"),
]
