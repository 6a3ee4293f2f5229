"""Generates the bundled demo sites and the synthetic benchmark map.

    python3 -m kctool.maps.demo_site                # rewrites kctool/resources/maps/demo-*.xmap
    python3 -m kctool.maps.demo_site --large OUT    # 50k points / 60k curves, for bench/

The demo warehouse (60 × 40 m) has a two-way ring road with arc corners, nine one-way pick
aisles (alternating north/south, Bézier entries), a two-way cross road, dock stations entered
forward on a Bézier and left reversing, four chargers, two home points behind return points,
and one of every area kind — including a closed examine area on the cross road (routes go
round it) and a resource request area with a MODBUS_TCP door. The QR variant is a grid of QR
tags driven in straight lines. Output is deterministic, so the committed files can be checked
against a fresh run.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Iterable
from pathlib import Path

from kctool.maps.model import (
    AdvancedArea,
    Area,
    Curve,
    CurveEnd,
    DivideArea,
    ExamineArea,
    Header,
    PathTemplate,
    Point,
    Property,
    RequestDevice,
    ResourceRequestArea,
    SiteMap,
    TrafficArea,
    Vec2,
)
from kctool.maps.writer import save_map

_KAPPA = 4 * (math.sqrt(2) - 1) / 3  # cubic Bézier handle length of a quarter circle


def default_templates() -> tuple[PathTemplate, ...]:
    """The vendor tool's two default templates (point id 2, line id 1)."""
    def props(rows: Iterable[tuple[str, int, str]]) -> tuple[Property, ...]:
        return tuple(Property(n, bool(e), v) for n, e, v in rows)

    point = props([
        ("need_spin_arrival_goal", 0, "false"), ("need_spin_arrival_goal_full", 0, "false"),
        ("is_station", 0, "false"), ("odom_loc_at_recog_point", 0, "false"),
        ("readjustment", 0, "false"), ("is_flexible_to_point", 0, "false"),
        ("reflective_rejust", 0, "false"), ("fork_lift_strategy", 0, "0"),
        ("is_unavoid_point", 0, "false"), ("is_unrotate_point", 0, "false"),
        ("distance_precision", 1, "0.1"), ("angle_precision", 1, "5"),
        ("walk_distance_precision", 1, "0.01"), ("walk_angle_precision", 1, "0.5"),
    ])
    line = props([
        ("vel_line_empty", 1, "0.4"), ("vel_line_full", 1, "0.1"),
        ("stop_dist_empty", 0, "0.005"), ("stop_dist_full", 0, "0.01"),
        ("need_request", 1, "true"), ("min_look_ahead_distance", 0, "0.3"),
        ("laser_position_strategy", 0, "0"), ("switch_to_odom_loc", 0, "false"),
        ("driving_attitude_empty", 0, "0"), ("driving_attitude_full", 0, "1"),
        ("nav_control_way", 0, "0"), ("path_cost", 0, "1"), ("suboptimal_ratio", 0, "0.0"),
        ("is_unavoid_path", 0, "false"), ("distance_precision", 1, "0.1"),
        ("angle_precision", 1, "5"), ("walk_distance_precision", 0, "0.01"),
        ("walk_angle_precision", 0, "0.5"),
    ])
    return (
        PathTemplate(id=2, name="系统初始路径点模板", template_type="point", is_default=True,
                     properties=point),
        PathTemplate(id=1, name="系统初始路径模板", template_type="line", is_default=True,
                     properties=line),
    )


class _Builder:
    """Collects points and curves; ids are handed out in creation order."""

    def __init__(self, *, qr: bool = False) -> None:
        self.points: list[Point] = []
        self.by_xy: dict[tuple[float, float], Point] = {}
        self.curves: list[Curve] = []
        self.qr = qr
        self._curve_id = 0

    def point(self, x: float, y: float, *, cls: str = "LandMark", name: str = "",
              angle: float = 0.0, qr_id: int = 0, revolve: bool = True) -> Point:
        key = (round(x, 6), round(y, 6))
        if key in self.by_xy:
            return self.by_xy[key]
        p = Point(id=len(self.points) + 1, x=float(x), y=float(y), angle=angle,
                  class_name=cls, name=name, qr_id=qr_id, allow_revolve=revolve,
                  navigation_laser=not self.qr, navigation_qrcode=self.qr,
                  path_template_id=2)
        self.points.append(p)
        self.by_xy[key] = p
        return p

    def _curve(self, cid: int, sec: str, a: Point, b: Point, ctype: str,
               c1: Vec2 | None, c2: Vec2 | None, radian: float, direction: str,
               speed: float) -> None:
        if c1 is None:  # the vendor tool stores thirds of the chord on straight lines
            c1 = Vec2(a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3)
            c2 = Vec2(a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3)
        self.curves.append(Curve(
            id=cid, secondary_id=f"{cid}-{sec}", start=CurveEnd(a.id, a.x, a.y),
            end=CurveEnd(b.id, b.x, b.y), curve_type=ctype, control1=c1, control2=c2,
            radian=radian, direction=direction, line_velocity=speed, road_width=1.2,
            navigate_way=1 if self.qr else 0, path_template_id=1,
        ))

    def road(self, a: Point, b: Point, *, ctype: str = "straight_line",
             controls: tuple[Vec2, Vec2] | None = None, radian: float = 0.0,
             two_way: bool = True, direction: str = "forward", back_direction: str = "forward",
             speed: float = 0.0) -> None:
        """One curve a→b, and b→a too when `two_way` (same id, secondary ids -1/-2)."""
        self._curve_id += 1
        cid = self._curve_id
        c1, c2 = controls if controls else (None, None)
        self._curve(cid, "1", a, b, ctype, c1, c2, radian, direction, speed)
        if two_way:
            back_type = {"convex": "concave_arc", "concave_arc": "convex"}.get(ctype, ctype)
            self._curve(cid, "2", b, a, back_type, c2, c1, radian, back_direction, speed)

    def quarter_arc(self, a: Point, b: Point, center: Vec2, *, speed: float) -> None:
        """A two-way 90° arc; control points on the bulge side (Bézier handles of the arc)."""
        ta = Vec2(a.x - center.x, a.y - center.y)
        tb = Vec2(b.x - center.x, b.y - center.y)
        cross = ta.x * tb.y - ta.y * tb.x  # > 0: a→b runs anticlockwise round the centre
        sign = 1 if cross > 0 else -1
        c1 = Vec2(a.x - sign * ta.y * _KAPPA, a.y + sign * ta.x * _KAPPA)
        c2 = Vec2(b.x + sign * tb.y * _KAPPA, b.y - sign * tb.x * _KAPPA)
        # Anticlockwise round a centre on the left: the arc bulges right → concave_arc.
        ctype = "concave_arc" if cross > 0 else "convex"
        self.road(a, b, ctype=ctype, controls=(c1, c2), radian=math.pi / 2, speed=speed)


def _rect(x0: float, y0: float, x1: float, y1: float) -> tuple[Vec2, ...]:
    return (Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1))


def demo_warehouse() -> SiteMap:
    """The demo warehouse (see the module docstring). Long on purpose: it reads as the site's
    plan, ring, aisles, spurs and areas in order, and splitting it would scatter that plan."""
    b = _Builder()
    ring_speed, aisle_speed, spur_speed = 1.0, 0.6, 0.3
    xs = [5.0 * i for i in range(1, 12)]  # 5 … 55
    bottom = [b.point(x, 0.0, name=f"R-S{int(x):02d}") for x in xs]
    right = [b.point(60.0, 5.0 * j, name=f"R-E{5 * j:02d}") for j in range(1, 8)]
    top = [b.point(x, 40.0, name=f"R-N{int(x):02d}") for x in reversed(xs)]
    left = [b.point(0.0, 5.0 * j, name=f"R-W{5 * j:02d}") for j in range(7, 0, -1)]
    # Ring road, anticlockwise: straight sides, arc corners.
    for side in (bottom, right, top, left):
        for p, q in zip(side, side[1:]):
            b.road(p, q, speed=ring_speed)
    b.quarter_arc(bottom[-1], right[0], Vec2(55.0, 5.0), speed=ring_speed / 2)
    b.quarter_arc(right[-1], top[0], Vec2(55.0, 35.0), speed=ring_speed / 2)
    b.quarter_arc(top[-1], left[0], Vec2(5.0, 35.0), speed=ring_speed / 2)
    b.quarter_arc(left[-1], bottom[0], Vec2(5.0, 5.0), speed=ring_speed / 2)

    # Pick aisles at x = 10 … 50, one-way, alternating; Bézier turn-ins from the ring.
    ring_at = {(p.x, p.y): p for p in bottom + top}
    for n, x in enumerate(range(10, 55, 5)):
        aisle = [b.point(float(x), float(y), name=f"A{n + 1}-{k + 1:02d}", angle=math.pi / 2)
                 for k, y in enumerate(range(5, 36, 3))]
        north = n % 2 == 0
        if not north:
            aisle.reverse()
        for p, q in zip(aisle, aisle[1:]):
            b.road(p, q, two_way=False, speed=aisle_speed)
        first, last = aisle[0], aisle[-1]
        if north:
            entry = ring_at[(x - 5.0, 0.0)]
            ex = ring_at[(x, 40.0)]
            b.road(entry, first, ctype="bezier_curve", two_way=False, speed=aisle_speed,
                   controls=(Vec2(x - 2.5, 0.0), Vec2(float(x), 2.5)))
            b.road(last, ex, two_way=False, speed=aisle_speed)
        else:
            entry = ring_at[(x + 5.0, 40.0)] if x + 5 <= 55 else ring_at[(x, 40.0)]
            ex = ring_at[(x, 0.0)]
            b.road(entry, first, ctype="bezier_curve", two_way=False, speed=aisle_speed,
                   controls=(Vec2(entry.x - 2.5, 40.0), Vec2(float(x), 37.5)))
            b.road(last, ex, two_way=False, speed=aisle_speed)

    # Cross road at y = 20 through every aisle, two-way.
    cross = [b.by_xy[(0.0, 20.0)]] + [b.by_xy[(float(x), 20.0)] for x in range(10, 55, 5)]
    cross.append(b.by_xy[(60.0, 20.0)])
    for p, q in zip(cross, cross[1:]):
        b.road(p, q, speed=aisle_speed)

    # Dock stations below and above the ring: in forward on a Bézier, out reversing.
    for x in range(10, 55, 10):
        for y_ring, y_st, tag, sgn in ((0.0, -4.0, "D", -1), (40.0, 44.0, "U", 1)):
            ring = b.by_xy[(x - 5.0, y_ring)] if sgn < 0 else b.by_xy[(x + 5.0, y_ring)]
            st = b.point(float(x), y_st, name=f"{tag}OCK-{x:02d}", angle=sgn * math.pi / 2)
            under = b.by_xy[(float(x), y_ring)]
            b.road(ring, st, ctype="bezier_curve", two_way=False, speed=spur_speed,
                   controls=(Vec2((ring.x + x) / 2, y_ring), Vec2(float(x), y_ring + sgn * 1.5)))
            b.road(st, under, two_way=False, direction="backward", speed=spur_speed)

    # Chargers west of the ring, home points behind return points east of it.
    for k, y in enumerate((10.0, 15.0, 20.0, 25.0)):
        cp = b.point(-3.0, y, cls="ChargePoint", name=f"CP{k + 1}", angle=0.0)
        b.road(b.by_xy[(0.0, y)], cp, direction="backward", back_direction="forward",
               speed=spur_speed)
    for k, y in enumerate((20.0, 30.0)):
        rp = b.point(62.5, y, cls="ReturnPoint", name=f"RET{k + 1}")
        hp = b.point(65.0, y, cls="HomePoint", name=f"HOME{k + 1}")
        b.road(b.by_xy[(60.0, y)], rp, speed=spur_speed)
        b.road(rp, hp, speed=spur_speed)

    door = RequestDevice("MODBUS_TCP", (
        ("ip", "192.168.100.200"), ("port", "502"), ("release_addr", "1000"),
        ("release_data", "0"), ("release_state", "0"), ("release_state_addr", "1001"),
        ("request_addr", "1000"), ("request_data", "1"), ("request_state", "1"),
        ("request_state_addr", "1001"),
    ))
    areas: list[Area] = [
        AdvancedArea(id=1, name="充电区超声屏蔽", vertices=_rect(-5.0, 8.0, 1.0, 27.0),
                     area_type=1, ultrasonic=True),
        DivideArea(id=1, name="1 号车工作区域", vertices=_rect(-5.0, -5.0, 30.0, 45.0)),
        DivideArea(id=2, name="2 号车工作区域", vertices=_rect(30.0, -5.0, 66.0, 45.0)),
        ExamineArea(id=1, name="横道检修", vertices=_rect(26.0, 19.0, 29.0, 21.0),
                    examine_open=False),
        ExamineArea(id=2, name="备用检修区", vertices=_rect(61.5, 33.0, 66.0, 38.0),
                    examine_open=True),
        TrafficArea(id=1, name="充电通道", vertices=_rect(-4.5, 8.5, 0.5, 26.5),
                    traffic_count=1),
        TrafficArea(id=2, name="东侧路口", vertices=_rect(57.0, 17.0, 63.0, 23.0),
                    traffic_count=2),
        ResourceRequestArea(id=1, name="东侧防火门", vertices=_rect(58.5, 9.0, 61.5, 13.0),
                            devices=(door,)),
    ]
    header = Header(name="demo-warehouse", type="2D_Nature", resolution=0.02,
                    reflector_diameter=0.075, map_version=1, map_adjust_line_speed=0.1,
                    map_adjust_angle_speed=0.1, min_pos=Vec2(-5.0, -5.0),
                    max_pos=Vec2(66.0, 45.0))
    return SiteMap(header=header, templates=default_templates(), points=tuple(b.points),
                   curves=tuple(b.curves), areas=tuple(areas))


def demo_qr(cols: int = 12, rows: int = 10, spacing: float = 1.2) -> SiteMap:
    """A QR-code site: tags on a grid (qr_id = row·100 + col + 1001), straight two-way roads
    between neighbours, a charger and a home point off the grid's west edge."""
    b = _Builder(qr=True)
    grid = [[b.point(c * spacing, r * spacing, qr_id=1001 + r * 100 + c,
                     name=f"Q{r:02d}{c:02d}") for c in range(cols)] for r in range(rows)]
    for r in range(rows):
        for c in range(cols):
            if c + 1 < cols:
                b.road(grid[r][c], grid[r][c + 1], speed=0.8)
            if r + 1 < rows:
                b.road(grid[r][c], grid[r + 1][c], speed=0.8)
    cp = b.point(-spacing, 0.0, cls="ChargePoint", name="CP1", qr_id=1000)
    hp = b.point(-spacing, spacing, cls="HomePoint", name="HOME1", qr_id=1100)
    b.road(grid[0][0], cp, direction="backward", back_direction="forward", speed=0.3)
    b.road(grid[1][0], hp, direction="backward", back_direction="forward", speed=0.3)
    header = Header(name="demo-qr", type="2D_QRCode", resolution=0.02, map_version=1,
                    map_adjust_line_speed=0.1, map_adjust_angle_speed=0.1,
                    min_pos=Vec2(-2 * spacing, -spacing),
                    max_pos=Vec2(cols * spacing, rows * spacing))
    areas = (TrafficArea(id=1, name="充电口", traffic_count=1,
                         vertices=_rect(-1.8 * spacing, -0.5 * spacing, 0.5 * spacing,
                                        1.5 * spacing)),)
    return SiteMap(header=header, templates=default_templates(), points=tuple(b.points),
                   curves=tuple(b.curves), areas=areas)


def synthetic_site(n_points: int = 50_000, n_curves: int = 60_000, spacing: float = 2.0
                   ) -> SiteMap:
    """A large grid map for benchmarks: one-way rows (alternating), vertical links until
    `n_curves`, every 7th curve a Bézier and every 11th an arc."""
    cols = max(2, int(math.sqrt(n_points * 1.25)))
    points = tuple(
        Point(id=i + 1, x=(i % cols) * spacing, y=(i // cols) * spacing, path_template_id=2)
        for i in range(n_points)
    )
    pairs: list[tuple[int, int]] = []
    for i in range(n_points):
        if len(pairs) >= n_curves:
            break
        if (i + 1) % cols and i + 1 < n_points:
            row = i // cols
            pairs.append((i, i + 1) if row % 2 == 0 else (i + 1, i))
    col = 0
    while len(pairs) < n_curves and col < cols:
        for i in range(col, n_points - cols, cols):
            if len(pairs) >= n_curves:
                break
            up = (i // cols) % 2 == 0
            pairs.append((i, i + cols) if up == (col % 2 == 0) else (i + cols, i))
        col += 1
    curves = []
    for k, (i, j) in enumerate(pairs):
        a, b = points[i], points[j]
        dx, dy = b.x - a.x, b.y - a.y
        ctype, radian = "straight_line", 0.0
        c1 = Vec2(a.x + dx / 3, a.y + dy / 3)
        c2 = Vec2(a.x + 2 * dx / 3, a.y + 2 * dy / 3)
        if k % 7 == 3:
            ctype = "bezier_curve"
            c1, c2 = Vec2(c1.x - dy * 0.2, c1.y + dx * 0.2), Vec2(c2.x - dy * 0.2, c2.y + dx * 0.2)
        elif k % 11 == 5:
            ctype, radian = "convex", 0.6
        curves.append(Curve(
            id=k + 1, secondary_id=f"{k + 1}-1", start=CurveEnd(a.id, a.x, a.y),
            end=CurveEnd(b.id, b.x, b.y), curve_type=ctype, control1=c1, control2=c2,
            radian=radian, road_width=1.2, path_template_id=1,
        ))
    header = Header(name=f"synthetic-{n_points}", type="2D_Nature", resolution=0.02)
    return SiteMap(header=header, templates=default_templates(), points=points,
                   curves=tuple(curves))


def write_demo_maps(folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for name, site in (("demo-warehouse.xmap", demo_warehouse()), ("demo-qr.xmap", demo_qr())):
        path = folder / name
        save_map(site, path, style="full")
        out.append(path)
    return out


def main(argv: list[str] | None = None) -> int:
    from kctool.resources import resource_path

    ap = argparse.ArgumentParser(prog="python3 -m kctool.maps.demo_site", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=resource_path("maps"),
                    help="folder for the demo maps (default: kctool/resources/maps)")
    ap.add_argument("--large", type=Path, metavar="FILE",
                    help="write the synthetic benchmark map here instead")
    ap.add_argument("--points", type=int, default=50_000)
    ap.add_argument("--curves", type=int, default=60_000)
    args = ap.parse_args(argv)
    if args.large:
        save_map(synthetic_site(args.points, args.curves), args.large, style="lean")
        print(args.large)
        return 0
    for path in write_demo_maps(args.out):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
