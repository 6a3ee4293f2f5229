"""Navigation rules and STOP, derived from the commands' `Navigation` declarations. No I/O, no Qt.

Each MOTION command declares what it does to the vehicle's navigation (`registry.Navigation`):
which navigation it drives (laser 0x16, QR 0xF0-0xF7, magnetic 0xE0/0xE1, dispatch orders
0xAE/0xB2), which codes of which field start or end it, and — on one command per navigation —
the body that cancels it. This module reads only those declarations:

- `motion_effect(code, body)`: ("laser" | "qr" | "magnetic" | "order", "start" | "end") or None;
- `is_cancel(code, body)`: the request ends a navigation (what STOP sends; never gated);
- `cancel_request(kind, …)`: the (code, body) that cancels a navigation;
- `MotionTracker`: which navigation the vehicle may be running, and the cancels STOP sends.

Adding a navigation command is a declaration in ``kctool/protocol/commands``; nothing here
changes (``tests/protocol/test_navigation.py`` proves it with a temporary registry).
"""

from __future__ import annotations

import copy
import itertools
from typing import Any

from kctool.protocol import types as T
from kctool.protocol.meta import FieldMeta
from kctool.protocol.registry import Command, Navigation, NavKind, Registry

LASER, QR, MAGNETIC, ORDER = NavKind.LASER, NavKind.QR, NavKind.MAGNETIC, NavKind.ORDER
START, END = "start", "end"
#: action ids of the STOP's 0xB2 cancels (far from the small ids orders use)
STOP_ACTION_BASE = 0xFFFF0000


def _registry(registry: Registry | None) -> Registry:
    if registry is not None:
        return registry
    from kctool.protocol.codec import REGISTRY

    return REGISTRY


def _command(code: int | Command, registry: Registry | None) -> Command | None:
    return code if isinstance(code, Command) else _registry(registry).get(code)


def _field_meta(command: Command, name: str) -> FieldMeta | None:
    if command.request is None:
        return None
    for f in T.fields_of(command.request):
        if f.name == name:
            return f.meta
    return None


def _get(body: dict, path: str) -> Any:
    value: Any = body
    for part in path.split("."):
        value = value.get(part) if isinstance(value, dict) else None
    return value


def motion_effect(code: int | Command, body: dict, registry: Registry | None = None) -> tuple[NavKind, str] | None:
    """What a request does to the vehicle's navigation: (kind, "start" | "end"), or None.

    A field left out of `body` counts as its declared default (what the codec would send).
    """
    command = _command(code, registry)
    nav = command.navigation if command is not None else None
    if nav is None:
        return None
    if nav.code_field is None:
        return nav.kind, START
    meta = _field_meta(command, nav.code_field)
    value = body.get(nav.code_field)
    if value is None:
        value = (meta.default if meta is not None else None) or 0
    if value in nav.starts:
        return nav.kind, START
    if value in nav.ends:
        return nav.kind, END
    if nav.others_end and meta is not None and value not in meta.codes:
        return nav.kind, END
    return None


def is_cancel(code: int | Command, body: dict, registry: Registry | None = None) -> bool:
    """A request that ends a navigation (what STOP sends): never gated by arming."""
    eff = motion_effect(code, body, registry)
    return eff is not None and eff[1] == END


def canceller(kind: NavKind | str, registry: Registry | None = None) -> Command:
    """The command whose declaration carries the cancel of navigation `kind`."""
    for command in _registry(registry):
        nav = command.navigation
        if nav is not None and nav.kind == kind and nav.cancel is not None:
            return command
    raise LookupError(f"no command declares the cancel of {kind!s} navigation")


def navigation_kinds(registry: Registry | None = None) -> list[NavKind]:
    """Every navigation some command cancels, in declaration order of `NavKind`."""
    declared = {c.navigation.kind for c in _registry(registry) if c.navigation and c.navigation.cancel is not None}
    return [k for k in NavKind if k in declared]


def cancel_request(kind: NavKind | str, order_id: int | None = None, action_id: int | None = None,
                   registry: Registry | None = None) -> tuple[int, dict]:
    """(code, body) that cancels `kind`. Where the cancel names an order (``order_id`` declared),
    `order_id` and `action_id` are filled in."""
    command = canceller(kind, registry)
    nav: Navigation = command.navigation  # type: ignore[assignment]
    body = copy.deepcopy(dict(nav.cancel or {}))
    if nav.order_id is not None:
        body["action_id"] = action_id or 0
        _set(body, nav.order_id, order_id or 0)
    return command.code, body


def _set(body: dict, path: str, value: Any) -> None:
    *parents, last = path.split(".")
    for part in parents:
        body = body.setdefault(part, {})
    body[last] = value


def _order_id_of(command: Command, body: dict) -> int:
    nav = command.navigation
    if nav is None or nav.order_id is None:
        return 0
    return _get(body, nav.order_id) or 0


class MotionTracker:
    """Which navigation the vehicle may be running, from what the session sent and how it ended.

    Rules:
    - a start (0x16 start/resume, 0xF0 start/continue, 0xF1/F5/F6/F7, 0xE0, 0xE1 start/continue,
      0xAE) answered exec 0 makes its kind the active one (a controller runs one navigation);
    - a start that timed out may have arrived: its kind is added, the known one stays;
    - a cancel answered exec 0 ends its kind (an order's only if it names that order, or none);
      exec-code failures change nothing;
    - STOP sends the cancel of every active kind, most recent first (0x16 operation 1; 0xF0
      control 0x02; 0xE1 control 0x02; 0xB2 action 0x03 for the order id, stop_now 1);
    - nothing known (fresh session, or after a successful cancel): STOP sends every cancel that
      needs no order id (0x16, 0xF0, 0xE1), plus 0xB2 for the last order id this session sent.
    """

    def __init__(self, registry: Registry | None = None) -> None:
        self.registry = registry
        self.active: dict[str, dict] = {}
        self.last_order_id: int | None = None
        self._action_ids = itertools.count(1)

    def observe(self, command: Command, body: dict, outcome: str) -> None:
        """`outcome`: "ok" (exec 0), "failed" (another exec code) or "timeout"."""
        eff = motion_effect(command, body, self.registry)
        if eff is not None and eff == (ORDER, START):
            self.last_order_id = _order_id_of(command, body)
        if eff is None or outcome == "failed":
            return
        kind, verb = eff
        info = {"order_id": _order_id_of(command, body)} if kind == ORDER else {}
        if verb == START:
            if outcome == "ok":
                self.active = {kind: info}
            else:
                self.active.pop(kind, None)
                self.active[kind] = info
        elif outcome == "ok":
            if kind == ORDER:
                oid = _order_id_of(command, body)
                if oid not in (0, self.active.get(ORDER, {}).get("order_id")):
                    return
            self.active.pop(kind, None)

    @property
    def known(self) -> bool:
        return bool(self.active)

    def cancel_for(self, kind: NavKind | str, order_id: int | None = None) -> tuple[int, dict]:
        action_id = STOP_ACTION_BASE + next(self._action_ids) if self._needs_order(NavKind(kind)) else None
        return cancel_request(kind, order_id, action_id, self.registry)

    def _needs_order(self, kind: NavKind) -> bool:
        nav = canceller(kind, self.registry).navigation
        return nav is not None and nav.order_id is not None

    def cancels(self) -> list[tuple[int, dict]]:
        """The STOP requests, most recent navigation first."""
        if self.active:
            return [self.cancel_for(k, info.get("order_id")) for k, info in reversed(self.active.items())]
        out = []
        for kind in navigation_kinds(self.registry):
            if not self._needs_order(kind):
                out.append(self.cancel_for(kind))
            elif self.last_order_id:
                out.append(self.cancel_for(kind, self.last_order_id))
        return out
