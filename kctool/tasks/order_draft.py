"""The dispatch order being drafted (0xAE), apart from any widget: picked points, the route
`OrderBuilder` derives between them, the actions put on its rows, the keys already sent for the
active order, and drafts loaded from order files or presets.

``OrderDraft(site_provider)`` — `site_provider()` gives the current `SiteMap` (or None: then only
a single point can be drafted). The draft is recomputed by `compute()`; `key` is the key Send
would build now (None with `error` saying why, or without points). Order ids and task keys are
never typed: the builder counts them, and `observe_order_id` raises the next id when the vehicle
reports a later order (ids never go back).

The order editor (kctool.ui.tasks.order_editor) shows this; kctool.ui.tasks.order_link sends it.
"""

from __future__ import annotations

import copy
import itertools
import re
from collections.abc import Callable
from typing import Any

from kctool.errors import KctoolError
from kctool.maps import SiteMap
from kctool.protocol import actions as A
from kctool.protocol.text import Text, text_of
from kctool.tasks.orders import OrderBuilder, OrderKey

#: a draft row: ("point" | "path", sequence number)
RowKey = tuple[str, int]


def parse_ids(text: str) -> list[int]:
    """Point ids typed as '1, 5 9' (commas, spaces or semicolons); raises ValueError."""
    return [int(t, 0) for t in re.split(r"[\s,;]+", text.strip()) if t]


class OrderDraft:
    def __init__(self, site_provider: Callable[[], SiteMap | None]) -> None:
        self.site_provider = site_provider
        self.builder = OrderBuilder(site_provider())
        self.next_order_id = 1
        #: picked points of the draft (click order); the route between them is derived
        self.targets: list[int] = []
        #: map picks already sent (the map keeps its flags; only picks after these are new)
        self.map_sent: list[int] = []
        #: draft actions: ("point" | "path", sequence) → action dicts
        self.actions: dict[RowKey, list[dict]] = {}
        #: rows of the keys sent for the active order: (kind, row dict, task key)
        self.sent_rows: list[tuple[str, dict, int]] = []
        self.key: OrderKey | None = None
        self.error: Text | str = ""  # why the draft cannot be built ("" while it can)
        #: a loaded draft: (point ids, points, paths) from the file, kept while the targets match
        self._fixed: tuple[list[int], list[dict], list[dict]] | None = None
        #: the last key `build_send` built and the builder copy that counted it (`mark_sent` adopts it)
        self._built: tuple[OrderKey, OrderBuilder] | None = None

    # -- state ---------------------------------------------------------------------------------
    @property
    def active(self) -> bool:
        """An order was sent and not cancelled or replaced."""
        return bool(self.builder.keys)

    def sync_site(self) -> SiteMap | None:
        site = self.site_provider()
        if site is not self.builder.site:
            from kctool.maps import RouteGraph

            self.builder.site = site
            self.builder.graph = RouteGraph(site) if site is not None else None
        return site

    def shown_ids(self) -> tuple[int, str]:
        """(order id, task key text) as the editor shows them: the active order's, else the draft's."""
        if self.active:
            k = self.builder.keys[-1]
            return k.order_id, f"{k.task_key} → {k.task_key + 1}" if self.targets else str(k.task_key)
        return (self.key.order_id if self.key else self.next_order_id), "1"

    def observe_order_id(self, order_id: int) -> bool:
        """A vehicle that ran orders before this tool: go on from its order id, never below it.
        True when the next id changed."""
        if not self.active and order_id >= self.next_order_id:
            self.next_order_id = order_id + 1
            return True
        return False

    # -- the draft -----------------------------------------------------------------------------
    def _scratch(self) -> OrderBuilder:
        """A copy of the builder to preview keys on without counting ids up."""
        b = copy.copy(self.builder)
        b.keys = list(self.builder.keys)
        return b

    def _make_key(self, builder: OrderBuilder, extend: bool) -> OrderKey:
        fixed = self._fixed if self._fixed is not None and self._fixed[0] == self.targets else None
        path_ids = [pa["path_id"] for pa in fixed[2]] if fixed is not None else None
        if extend:
            key = builder.extend(self.targets, path_ids=path_ids)
        else:
            # OrderBuilder has no setter for its next id; the tool raises it when the vehicle reports
            # a later order (observe_order_id), so the builder's counter is kept in step here
            builder._next_order = max(builder._next_order, self.next_order_id)
            key = builder.new_order(self.targets, path_ids=path_ids)
        if fixed is not None:  # the file's rows as they were (postures, angles, limits)
            for rows, saved in ((key.points, fixed[1]), (key.paths, fixed[2])):
                for row, old in zip(rows, saved):
                    row.update({k: copy.deepcopy(v) for k, v in old.items() if k not in ("sequence", "actions")})
        return key

    def compute(self) -> None:
        self.sync_site()
        self.key, self.error = None, ""
        if not self.targets:
            return
        try:
            self.key = self._make_key(self._scratch(), self.active)
        except KctoolError as e:
            self.error = text_of(e)  # a Text: the GUI shows it in the user's language
        if self.key is not None:  # drop actions whose row is gone
            keys = {("point", p["sequence"]) for p in self.key.points} | {
                ("path", p["sequence"]) for p in self.key.paths}
            self.actions = {k: v for k, v in self.actions.items() if k in keys}

    def rows(self) -> list[tuple[str, dict]]:
        """The draft's rows in sequence order (a join's first point repeats a sent row: left out)."""
        if self.key is None:
            return []
        rows: list[tuple[str, dict]] = []
        pts, pas = self.key.points, self.key.paths
        for i, pt in enumerate(pts):
            if not (i == 0 and self.key.joins_previous):
                rows.append(("point", pt))
            if i < len(pas):
                rows.append(("path", pas[i]))
        return rows

    def key_with_actions(self) -> OrderKey | None:
        """The draft as the 0xAE key Send would build now, actions attached (None: no draft)."""
        self.compute()
        if self.key is None:
            return None
        key = copy.deepcopy(self.key)
        for kind, rows in (("point", key.points), ("path", key.paths)):
            for i, row in enumerate(rows):
                if kind == "point" and i == 0 and key.joins_previous:
                    continue
                row["actions"] = copy.deepcopy(self.actions.get((kind, row["sequence"]), []))
        return key

    def load(self, key: OrderKey) -> None:
        """Make `key` (from a file or preset) the draft: its points, paths and actions; its order
        id when not below the count."""
        pts = [{k: v for k, v in r.items() if k != "actions"} for r in key.points]
        pas = [{k: v for k, v in r.items() if k != "actions"} for r in key.paths]
        ids = [r["point_id"] for r in key.points]
        self._fixed = (ids, pts, pas)
        if not self.active:
            self.next_order_id = max(self.next_order_id, key.order_id)
        used = [a.get("action_id", 0) for r in key.points + key.paths for a in r.get("actions", [])]
        if used:  # fresh action ids go on after the loaded ones
            self.builder._action_ids = itertools.count(max(used) + 1)
        self.targets = ids
        self.actions = {}
        self.compute()
        if self.key is not None:
            for kind, rows, saved in (("point", self.key.points, key.points), ("path", self.key.paths, key.paths)):
                for row, old in zip(rows, saved):
                    if old.get("actions"):
                        self.actions[(kind, row["sequence"])] = copy.deepcopy(old["actions"])

    def clear(self) -> None:
        """No points, no actions; the map's picks start over."""
        self.actions.clear()
        self.map_sent = []
        self.targets = []

    # -- actions of a row ----------------------------------------------------------------------
    def row_actions(self, kind: str, seq: int, *, sent: bool) -> list[dict]:
        if sent:
            return next((r["actions"] for k, r, _ in self.sent_rows if k == kind and r["sequence"] == seq), [])
        return self.actions.get((kind, seq), [])

    def add_action(self, row: RowKey, action_type: int, params: dict, exec_mode: int = 0) -> dict:
        """Put an action on a draft row; raises KctoolError (the builder's reason) if refused.
        Pause/resume/cancel inside an order name the order they steer: this one, unless typed."""
        if action_type in (A.PAUSE, A.RESUME, A.CANCEL):
            params.setdefault("order_id", 0)
            if not params["order_id"]:
                params["order_id"] = self.shown_ids()[0]
        a = self.builder.action(action_type, params, exec_mode=exec_mode)
        self.actions.setdefault(row, []).append(a)
        return a

    def remove_action(self, row: RowKey, index: int) -> None:
        """Remove action `index` of a draft row (the last one when `index` is out of range)."""
        acts = self.actions.get(row, [])
        if acts:
            del acts[index if 0 <= index < len(acts) else -1]

    # -- sending -------------------------------------------------------------------------------
    def build_send(self, *, extend: bool) -> tuple[OrderKey, dict] | None:
        """The key to send now and its 0xAE body (None: nothing to send); raises KctoolError when
        the key cannot be built. Nothing is counted yet: the key is built on a copy of the builder,
        which `mark_sent` takes over once the key went out — a key the bridge refused (disarmed)
        leaves the order id, the task key and the active order as they were."""
        self.compute()
        if self.key is None or (extend and not self.active):
            return None
        builder = self._scratch()
        key = self._make_key(builder, extend)
        for i, pt in enumerate(key.points):
            if i == 0 and key.joins_previous:
                continue
            for a in self.actions.get(("point", pt["sequence"]), []):
                key.add_point_action(i, a)
        for i, pa in enumerate(key.paths):
            for a in self.actions.get(("path", pa["sequence"]), []):
                key.add_path_action(i, a)
        body = key.body()
        self._built = (key, builder)
        return key, body

    def mark_sent(self, key: OrderKey, *, extend: bool, map_linked: bool) -> None:
        """`key` (from `build_send`) went out: it is counted (its order id, its task key, the
        active order), its rows join the sent ones, the draft starts empty. `map_linked`: the
        points were the map's picks (those picks are kept as sent)."""
        built, self._built = self._built, None
        if built is None or built[0] is not key:
            raise ValueError("mark_sent takes the key build_send returned last")
        self.builder = built[1]  # the copy that counted the key (build_send and this run back to back)
        if not extend:
            self.next_order_id = key.order_id + 1
            self.sent_rows = []
        for i, pt in enumerate(key.points):
            if not (i == 0 and key.joins_previous):
                self.sent_rows.append(("point", pt, key.task_key))
            if i < len(key.paths):
                self.sent_rows.append(("path", key.paths[i], key.task_key))
        self.map_sent = self.map_sent + self.targets if map_linked else []
        self.targets, self.actions = [], {}
        self.key, self.error = None, ""  # until the next compute()

    def new_order(self) -> None:
        """Forget the active order; the next Send opens the next order id with task key 1."""
        self.builder.finish()
        self.sent_rows = []
        self.clear()

    def instant(self, what: str, *, stop_now: bool = False) -> dict:
        """The 0xB2 body for "pause" | "resume" | "cancel" of the active order; raises KctoolError."""
        if what == "pause":
            return self.builder.pause(stop_now=stop_now)
        if what == "cancel":
            return self.builder.cancel(stop_now=stop_now)
        return self.builder.resume()

    def map_picks(self, ids: list[Any]) -> list[int]:
        """The map's picks as draft points: picks after those already sent extend the order."""
        ids = [int(i) for i in ids]
        sent = self.map_sent
        if sent and ids[:len(sent)] == sent:
            return ids[len(sent):]
        self.map_sent = []
        return ids
