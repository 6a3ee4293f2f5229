"""Small .xmap snippets for map tests (a module of its own: a test importing from
`conftest` would pick whichever conftest.py Python found first)."""

from __future__ import annotations


def point_xml(pid: int, x: float, y: float, cls: str = "LandMark", extra: str = "") -> str:
    return (f'<advanced_point class_name="{cls}" instance_name="" angle="0" id="{pid}" {extra}>'
            f'<pos x="{x}" y="{y}"/></advanced_point>')


def curve_xml(cid: int, a: tuple[int, float, float], b: tuple[int, float, float], *,
              sec: str = "", ctype: str = "straight_line", direction: str = "forward",
              extra: str = "", c1: tuple[float, float] | None = None,
              c2: tuple[float, float] | None = None) -> str:
    ctrl = ""
    if c1 is not None and c2 is not None:
        ctrl = (f'<control1_pos x="{c1[0]}" y="{c1[1]}"/>'
                f'<control2_pos x="{c2[0]}" y="{c2[1]}"/>')
    return (f'<advanced_curve id="{cid}" secondary_id="{sec}" curve_type="{ctype}" '
            f'Direction="{direction}" {extra}>'
            f'<start_pos id="{a[0]}"><pos x="{a[1]}" y="{a[2]}"/></start_pos>'
            f'<end_pos id="{b[0]}"><pos x="{b[1]}" y="{b[2]}"/></end_pos>{ctrl}'
            f'</advanced_curve>')


def map_xml(*parts: str, header: str = '<header name="t"/>') -> bytes:
    return ("<MAP>\n" + header + "\n" + "\n".join(parts) + "\n</MAP>\n").encode()
