"""Codec speed against hand-written ``struct`` code for the same layouts, interleaved in one run.

    python3 bench/codec.py [--quick] [--json]

Each line states its goal and prints PASS or MISS (issue 18 §1/§6):

  0x17 decode, field-style 192-byte reply (188-byte table + 4 zero padding bytes, as controllers
       send), ``p.decode(datagram)``                                        ≤ 1.5x struct
  0x17 decode, the spec's own example (192 bytes, localisation method 0, reserved 01 00,
       big-endian data_length): three findings reported                    ≤ 2x struct
  0xAF decode, AgvStatusReply with 3+2+2+2+1 table entries                  ≤ 3x struct
  0xF5 encode, 30 segments given as dicts (ours checks every range)         ≤ 3x struct
  0xF5 encode, 1 segment (the fixed per-call overhead)                      ≤ 3x struct
  0xF5 encode, 30 segments, ``unchecked=True``                              info
  0x17 spec example, decode and read ``packet.diagnostics``                 info

Findings of a whole-datagram decode are named when ``packet.diagnostics`` is first read (the
general path's code over the raw bytes); the info line shows what a reader of them pays. A
MISS line is followed by where that case's time goes (cProfile's top entries per call) and why.

The baselines are what a competent hand-written decoder/encoder does with precompiled
``struct.Struct`` objects: one unpack of the header and of each fixed run, header and body built
as dict literals (same keys, same nesting, reserved bytes left out, ASCII cut at NUL and decoded);
they check nothing (no enum/range/reserved checks, no findings, no Packet object). The bench
verifies that both sides produce equal values (equal bytes for the encoders) and warns if not.
The 0xF5 baseline is a plain pack with no range checks.

Timing: ``_harness.interleaved`` — blocks of ~5 ms of ours and of the baseline alternate, 40
rounds (12 with --quick); the ratio is of the minima, the median ratio is shown beside it.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from _harness import header, interleaved, profile_top, verdict  # noqa: E402

from kctool import protocol as p  # noqa: E402

# --------------------------------------------------------------------------------------------
# Sample data, encoded by our codec (the F5 baseline's bytes are compared with ours).

RUN_STATUS = dict(
    temperature=36.5, x=1.25, y=-2.5, angle=0.5, battery=0.8, blocked=0, charging=1, mode=1,
    map_load_state=0, target_id=42, speed=0.3, turn_speed=0.1, voltage=48.2, current=-1.5, task_status=2,
    localisation_method=3, map_version=7, mileage=12345.6, run_time=1e6, total_run_time=1e8,
    localisation_state=1, traffic_controlled=0, map_count=3, map_name="warehouse-A", confidence=0.95,
)

AGV_STATUS = dict(
    location=dict(x=1.5, y=2.25, theta=0.5, last_point_id=11, last_path_id=12, point_sequence=4, confidence=97),
    running=dict(speed=0.5, acceleration=0.125, angular_speed=0.25, work_mode=3, agv_state=1,
                 ability_configured=1),
    task=dict(order_id=7, task_key=2,
              points=[dict(sequence=2 * i, id=100 + i) for i in range(3)],
              paths=[dict(sequence=2 * i + 1, id=200 + i) for i in range(2)]),
    battery=dict(level=0.75, voltage=48.5, current=-2.0, charge_state=0),
    abnormal_events=[dict(event_code=0x0101, level=1), dict(event_code=0x0202, level=2)],
    actions=[dict(action_id=5, state=2), dict(action_id=6, state=0)],
    infos=[dict(message_type=3, content=b"hello world!")],
)

LONG_QR_TASK = dict(
    total_segments=30, angle_limit_enabled=1, angle_limit=30, segment_offset=0,
    segments=[dict(end_tag_id=1000 + i, segment_id=i + 1, dx=500 * (i % 3 - 1), dy=250, heading=(i * 90) % 3600,
                   stop=int(i == 29), laser_mask=i % 2, speed=100 + i, rotation_limit=i % 3) for i in range(30)],
)

# --------------------------------------------------------------------------------------------
# Hand-written struct baselines.

HEADER = struct.Struct("<16sBBHBBBxH2x")
HEADER_SIZE = HEADER.size  # 28


def _split_header(data: bytes) -> dict:
    """The header as a dict literal; like the body baselines, it checks nothing."""
    a, v, m, q, s, c, e, n = HEADER.unpack_from(data, 0)
    return {"auth_code": a, "version": v, "message_type": m, "sequence": q, "service": s, "command": c,
            "exec_code": e, "data_length": n}


RUN_STATUS_S = struct.Struct("<5d4BI4d2BH4x3d2B2xI64sf")


def struct_decode_0x17(data: bytes):
    (t, x, y, a, bat, blk, chg, mode, mls, tid, spd, tsp, vol, cur, ts, lm, mv, mil, rt, trt, ls, tc, mc,
     name, conf) = RUN_STATUS_S.unpack_from(data, HEADER_SIZE)
    body = {"temperature": t, "x": x, "y": y, "angle": a, "battery": bat, "blocked": blk, "charging": chg,
            "mode": mode, "map_load_state": mls, "target_id": tid, "speed": spd, "turn_speed": tsp,
            "voltage": vol, "current": cur, "task_status": ts, "localisation_method": lm, "map_version": mv,
            "mileage": mil, "run_time": rt, "total_run_time": trt, "localisation_state": ls,
            "traffic_controlled": tc, "map_count": mc, "map_name": name.split(b"\0", 1)[0].decode("ascii"),
            "confidence": conf}
    return _split_header(data), body


AGV_FIXED = struct.Struct("<3Bx" "3f3IB7x" "3f3B5x" "2I2B2x")  # counts, location, running, task head
SEQ_ID = struct.Struct("<2I")
BATTERY = struct.Struct("<3fB7x")
ABNORMAL = struct.Struct("<2H8x")
ACTION = struct.Struct("<IB7x")
INFO_HEAD = struct.Struct("<2H")
LOCATION_NAMES = ("x", "y", "theta", "last_point_id", "last_path_id", "point_sequence", "confidence")
RUNNING_NAMES = ("speed", "acceleration", "angular_speed", "work_mode", "agv_state", "ability_configured")
TASK_NAMES = ("order_id", "task_key", "point_count", "path_count")
SEQ_ID_NAMES = ("sequence", "id")
BATTERY_NAMES = ("level", "voltage", "current", "charge_state")
ABNORMAL_NAMES = ("event_code", "level")
ACTION_NAMES = ("action_id", "state")


def _records(s: struct.Struct, names: tuple, data: bytes, pos: int, n: int):
    end = pos + s.size * n
    if end > len(data):
        raise ValueError("short table")
    return [dict(zip(names, t)) for t in s.iter_unpack(data[pos:end])], end


def struct_decode_0xAF(data: bytes):
    header = _split_header(data)
    v = AGV_FIXED.unpack_from(data, HEADER_SIZE)
    pos = HEADER_SIZE + AGV_FIXED.size
    n_abn, n_act, n_info = v[0], v[1], v[2]
    task = dict(zip(TASK_NAMES, v[16:20]))
    task["points"], pos = _records(SEQ_ID, SEQ_ID_NAMES, data, pos, v[18])
    task["paths"], pos = _records(SEQ_ID, SEQ_ID_NAMES, data, pos, v[19])
    battery = dict(zip(BATTERY_NAMES, BATTERY.unpack_from(data, pos)))
    pos += BATTERY.size
    abnormal, pos = _records(ABNORMAL, ABNORMAL_NAMES, data, pos, n_abn)
    actions, pos = _records(ACTION, ACTION_NAMES, data, pos, n_act)
    infos = []
    for _ in range(n_info):
        size, mtype = INFO_HEAD.unpack_from(data, pos)
        pos += 4
        if pos + size > len(data):
            raise ValueError("short info")
        infos.append({"size": size, "message_type": mtype, "content": data[pos:pos + size]})
        pos += -(-size // 4) * 4
    body = {
        "abnormal_count": n_abn, "action_count": n_act, "info_count": n_info,
        "location": dict(zip(LOCATION_NAMES, v[3:10])),
        "running": dict(zip(RUNNING_NAMES, v[10:16])),
        "task": task, "battery": battery, "abnormal_events": abnormal, "actions": actions, "infos": infos,
    }
    return header, body


TASK_INFO = struct.Struct("<H2B8xHH")
SEGMENT = struct.Struct("<2H2hH2BHBx")
AUTH = p.SPEC_AUTH_CODE


def struct_encode_0xF5(body: dict, sequence: int) -> bytes:
    """Plain pack, no range checks (a bad value raises struct.error only if it overflows the type)."""
    segs = body["segments"]
    pack = SEGMENT.pack
    parts = [TASK_INFO.pack(body["total_segments"], body["angle_limit_enabled"], body["angle_limit"],
                            body["segment_offset"], len(segs))]
    parts += [pack(s["end_tag_id"], s["segment_id"], s["dx"], s["dy"], s["heading"], s["stop"],
                   s["laser_mask"], s["speed"], s["rotation_limit"]) for s in segs]
    data = b"".join(parts)
    return HEADER.pack(AUTH, 1, 0, sequence, 0x10, 0xF5, 0, len(data)) + data


# --------------------------------------------------------------------------------------------
# Measuring.

#: printed under a MISS line, beside its profile
WHY = ("what is left beyond the baseline is the work the baseline skips, each a Python-level "
       "step: the dispatch by command, the checks (merged into one expression), the Packet "
       "object; one unpack and the dict literals are already the baseline's own")


def spec_0x17_example() -> bytes:
    """The spec's §5.5 reply, bytes as printed (tests/protocol/spec_examples.py)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "protocol"))
    from spec_examples import example_bytes

    return example_bytes("5.5-reply")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    ap.add_argument("--quick", action="store_true", help="fewer rounds (development)")
    args = ap.parse_args(argv)

    d17 = p.encode_reply(0x17, RUN_STATUS, sequence=1)
    spec17 = spec_0x17_example()
    dAF = p.encode_reply(0xAF, AGV_STATUS, sequence=1)
    one_seg = dict(LONG_QR_TASK, total_segments=1, segments=LONG_QR_TASK["segments"][:1])
    warnings: list[str] = []

    def check_decode(key: str, data: bytes, baseline, expect: tuple[str, ...] = ()) -> None:
        pk = p.decode(data)
        got = tuple(d.code for d in pk.diagnostics)
        if got != expect:
            warnings.append(f"{key}: our decoder reports {[str(d) for d in pk.diagnostics]}, expected {expect}")
        h, b = baseline(data)
        if h != pk.header:
            warnings.append(f"{key}: header dicts differ: ours {pk.header!r} struct {h!r}")
        if b != pk.body:
            warnings.append(f"{key}: body dicts differ:\n  ours   {pk.body!r}\n  struct {b!r}")

    if len(d17) != HEADER_SIZE + 192:
        warnings.append(f"0x17: our reply is {len(d17) - HEADER_SIZE} data bytes, not the field's 192")
    check_decode("0x17 decode", d17, struct_decode_0x17)
    check_decode("0x17 spec example", spec17, struct_decode_0x17,
                 ("big-endian-length", "enum-unknown", "reserved-nonzero"))
    check_decode("0xAF decode", dAF, struct_decode_0xAF)
    for body, n in ((LONG_QR_TASK, 30), (one_seg, 1)):
        ours_f5 = p.encode_request(0xF5, body, sequence=1)
        if struct_encode_0xF5(body, 1) != ours_f5:
            warnings.append(f"0xF5 encode ({n}): the struct baseline's bytes differ from ours")
        if len(ours_f5) != HEADER_SIZE + 16 + n * 16:
            warnings.append(f"0xF5 encode ({n}): {len(ours_f5)} bytes, expected {HEADER_SIZE + 16 + n * 16}")

    cases = [
        ("0x17 decode, field-style 192-byte reply", 1.5,
         lambda: p.decode(d17), lambda: struct_decode_0x17(d17)),
        ("0x17 decode, the spec's example (3 findings)", 2.0,
         lambda: p.decode(spec17), lambda: struct_decode_0x17(spec17)),
        ("0xAF decode (AgvStatusReply, 3+2+2+2+1)", 3.0,
         lambda: p.decode(dAF), lambda: struct_decode_0xAF(dAF)),
        ("0xF5 encode, 30 segments, checked", 3.0,
         lambda: p.encode_request(0xF5, LONG_QR_TASK, sequence=1), lambda: struct_encode_0xF5(LONG_QR_TASK, 1)),
        ("0xF5 encode, 1 segment (fixed overhead)", 3.0,
         lambda: p.encode_request(0xF5, one_seg, sequence=1), lambda: struct_encode_0xF5(one_seg, 1)),
        ("0xF5 encode, 30 segments, unchecked=True", None,
         lambda: p.encode_request(0xF5, LONG_QR_TASK, sequence=1, unchecked=True),
         lambda: struct_encode_0xF5(LONG_QR_TASK, 1)),
        ("0x17 spec example, decode + read diagnostics", None,
         lambda: p.decode(spec17).diagnostics, lambda: struct_decode_0x17(spec17)),
    ]
    results = []
    for name, target, ours, base in cases:
        pair = interleaved(ours, base)
        ratio = pair.ratio_min
        met = None if target is None else ratio <= target
        results.append({
            "profile": [] if met is not False else profile_top(ours, 2000),
            "case": name, "ours_us": min(pair.subject) * 1e6, "struct_us": min(pair.baseline) * 1e6,
            "ours_median_us": statistics.median(pair.subject) * 1e6,
            "struct_median_us": statistics.median(pair.baseline) * 1e6,
            "ratio": round(ratio, 2), "ratio_median": round(pair.ratio_median, 2), "target": target,
            "met": met,
        })

    if args.json:
        print(json.dumps({"python": platform.python_version(), "statistic": "min (and median) of interleaved "
                          "blocks, µs/op", "results": results, "warnings": warnings}, indent=2, ensure_ascii=False))
    else:
        header("kctool codec vs hand-written struct (µs per call)")
        w = max(len(r["case"]) for r in results)
        print(f"{'case':<{w}} | {'ours µs min (med)':>17} | {'struct µs min (med)':>19} | {'ratio (med)':>12} | goal  |")
        for r in results:
            tgt = "-" if r["target"] is None else f"≤{r['target']:g}×"
            print(f"{r['case']:<{w}} | {r['ours_us']:7.2f} ({r['ours_median_us']:6.2f}) | "
                  f"{r['struct_us']:8.2f} ({r['struct_median_us']:7.2f}) | {r['ratio']:5.2f}× ({r['ratio_median']:4.2f}) | "
                  f"{tgt:>5} | {verdict(r['met'])}")
            if r["profile"]:
                print("  where it goes (cProfile, own time per call):")
                print("\n".join(r["profile"]))
                print(f"  why: {WHY}")
        print("Baselines: header and body as dict literals from one unpack each, no checks, no Packet; "
              "0xF5: plain pack, no range checks.")
    for msg in warnings:
        print(f"WARNING: {msg}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
