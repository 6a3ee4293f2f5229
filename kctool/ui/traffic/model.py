"""The traffic log's item models: one row per datagram sent, received, or reported as an anomaly.

A row keeps the raw bytes and the few header numbers the columns and filters need (sequence,
command code, exec code, RTT); everything else is decoded lazily by the protocol core. The
one-line summary (``explain.body_line``) is computed the first time a row is shown, filtered or
exported, and cached; a background warmer fills the cache in small time slices so a text filter
over 100k rows reads strings instead of decoding.

Appends are coalesced: events go to a pending list and a single-shot timer (50 ms) inserts them
with one ``beginInsertRows``/``endInsertRows``, so 1000 datagrams/s cost the view ~20 updates/s.
At most `cap` rows are kept (oldest dropped first).

No widgets here (the dock is in `dock.py`).
"""

from __future__ import annotations

import bisect
import enum
import time
from collections.abc import Iterable, Iterator
from typing import Any

from PySide6.QtCore import (
    QAbstractProxyModel, QAbstractTableModel, QModelIndex, QObject, QPersistentModelIndex, Qt, QTimer, Signal,
)
from PySide6.QtGui import QColor

from kctool.protocol import REGISTRY, ExecCode, Packet, decode, decode_header, exec_meaning
from kctool.protocol.diagnostics import Severity
from kctool.protocol.explain import body_line
from kctool.session.events import (
    BadDatagram, DatagramReceived, DatagramSent, DuplicateReply, LateReply, UnmatchedReply,
)
from kctool.ui import i18n
from kctool.ui.traffic.background import is_background

DEFAULT_CAP = 100_000
BATCH_MS = 50
#: the summary warmer works at most this long per tick (ms), every WARM_INTERVAL_MS: ≤ 10 % of a core
WARM_BUDGET_MS = 8
WARM_INTERVAL_MS = 80


class Direction(enum.IntEnum):
    SENT = 0
    RECEIVED = 1
    ANOMALY = 2


class Column(enum.IntEnum):
    TIME = 0
    DIRECTION = 1
    ENDPOINT = 2
    SEQUENCE = 3
    COMMAND = 4
    EXEC = 5
    RTT = 6
    SUMMARY = 7


ROW_ROLE = Qt.ItemDataRole.UserRole + 1  # the TrafficRow behind an index

_DISPLAY = Qt.ItemDataRole.DisplayRole
_TOOLTIP = Qt.ItemDataRole.ToolTipRole
_FOREGROUND = Qt.ItemDataRole.ForegroundRole
_ALIGN = Qt.ItemDataRole.TextAlignmentRole
_ARROWS = {Direction.SENT: "→", Direction.RECEIVED: "←", Direction.ANOMALY: "⚠"}
_RIGHT = int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
_CENTRE = int(Qt.AlignmentFlag.AlignCenter)
_OK = QColor("#1b5e20")
_FAIL = QColor("#b71c1c")
_SENT = QColor("#2b4c7e")
_RECEIVED = QColor("#1b5e20")
_WARN = QColor("#8d5b00")
_DIR_COLOURS = {Direction.SENT: _SENT, Direction.RECEIVED: _RECEIVED, Direction.ANOMALY: _WARN}


class TrafficRow:
    """One logged datagram. `time` is the session clock (``time.monotonic()`` seconds, as the
    bridge stamps events); `rtt` seconds on the received row that answered an exchange."""

    __slots__ = ("direction", "time", "data", "addr", "sequence", "code", "exec_code", "rtt", "attempt",
                 "exchange_id", "request", "anomaly", "reason", "summary", "bad", "background")

    def __init__(self, direction: Direction, time_: float, data: bytes, addr: tuple[str, int],
                 sequence: int | None, code: int | None, exec_code: int | None = None,
                 rtt: float | None = None, attempt: int = 1, exchange_id: int | None = None,
                 request: dict | None = None, anomaly: str = "", reason: str = "") -> None:
        self.direction = direction
        self.time = time_
        self.data = data
        self.addr = addr
        self.sequence = sequence
        self.code = code
        self.exec_code = exec_code
        self.rtt = rtt
        self.attempt = attempt
        self.exchange_id = exchange_id
        self.request = request  # the request body, only where the decoder needs it (0x02's reply)
        self.anomaly = anomaly  # "late", "duplicate", "unmatched", "bad"
        self.reason = reason
        self.summary: str | None = None  # cached one-line body, in the model's language
        self.bad = False  # the decoder reported an error (known once summarised)
        self.background = False  # traffic the engineer did not ask for (kctool.ui.traffic.background)

    @property
    def endpoint(self) -> str:
        return f"{self.addr[0]}:{self.addr[1]}"

    @property
    def rtt_ms(self) -> float | None:
        return None if self.rtt is None else self.rtt * 1000.0


def _header_numbers(packet: Packet | None, data: bytes) -> tuple[int | None, int | None, int | None]:
    h = packet.header if packet is not None else decode_header(data)
    if not h:
        return None, None, None
    return h.get("sequence"), h.get("command"), h.get("exec_code") if h.get("message_type") == 1 else None


def row_from_event(ev: Any, fallback_time: float | None = None) -> TrafficRow | None:
    """A row for a session event (DatagramSent, DatagramReceived or an anomaly); None for others.

    Anomaly events carry no time stamp: `fallback_time` (the datagram they are about) is used."""
    if isinstance(ev, DatagramSent):
        ex = ev.exchange
        if ex is not None:
            row = TrafficRow(Direction.SENT, ev.time, ev.data, ev.addr, ex.sequence, ex.command.code,
                             attempt=ev.attempt, exchange_id=ex.id)
            row.background = is_background(ex, row.code, False)
            return row
        seq, code, _ = _header_numbers(None, ev.data)
        return TrafficRow(Direction.SENT, ev.time, ev.data, ev.addr, seq, code, attempt=ev.attempt)
    if isinstance(ev, DatagramReceived):
        seq, code, exec_code = _header_numbers(ev.packet, ev.data)
        ex = ev.exchange
        rtt = request = ex_id = None
        if ex is not None:
            ex_id = ex.id
            if ex.reply is ev.packet:  # this datagram answered it (not a late or duplicate copy)
                rtt = ex.rtt
            if ex.command.reply_hook is not None:
                request = ex.body
        row = TrafficRow(Direction.RECEIVED, ev.time, ev.data, ev.addr, seq, code, exec_code, rtt,
                         exchange_id=ex_id, request=request)
        row.background = is_background(ex, code, True)
        return row
    when = time.monotonic() if fallback_time is None else fallback_time
    if isinstance(ev, (LateReply, DuplicateReply)):
        pk = ev.packet
        seq, code, exec_code = _header_numbers(pk, pk.raw)
        ex = ev.exchange
        row = TrafficRow(Direction.ANOMALY, when, pk.raw, ex.endpoint.addr, seq, code, exec_code,
                         exchange_id=ex.id, anomaly="late" if isinstance(ev, LateReply) else "duplicate")
        row.background = is_background(ex, code, True)  # a late answer to the map's poll
        return row
    if isinstance(ev, UnmatchedReply):
        pk = ev.packet
        seq, code, exec_code = _header_numbers(pk, pk.raw)
        row = TrafficRow(Direction.ANOMALY, when, pk.raw, ev.addr, seq, code, exec_code,
                         anomaly="unmatched", reason=ev.reason)
        row.background = is_background(None, code, True)  # a push after its subscription ended
        return row
    if isinstance(ev, BadDatagram):
        seq, code, exec_code = _header_numbers(ev.packet, ev.data)
        return TrafficRow(Direction.ANOMALY, when, ev.data, ev.addr, seq, code, exec_code,
                          anomaly="bad", reason=ev.reason)
    return None


class TrafficLogModel(QAbstractTableModel):
    """The log's rows, oldest first; columns as in `Column`.

    Feed it with `append_event(ev)` (or `append_row`); rows appear within `batch_ms`, or at once
    with `flush()`. `ROW_ROLE` gives the `TrafficRow` of an index; `packet(row)` its full
    decoding (with spans, for the detail pane).

    Signals:
        batch_appended(int added, int dropped): one coalesced insert happened (`dropped`: oldest
            rows removed by the cap in the same step).
        counts_changed(): `total`, `missed` or `dropped` changed (at most once per batch).
    """

    batch_appended = Signal(int, int)
    counts_changed = Signal()

    def __init__(self, parent: QObject | None = None, *, cap: int = DEFAULT_CAP, batch_ms: int = BATCH_MS) -> None:
        super().__init__(parent)
        self._rows: list[TrafficRow] = []
        self._pending: list[TrafficRow] = []
        self._cap = max(1, cap)
        self._base = 0  # absolute number of rows[0] since the last clear
        self._t0: float | None = None
        self._wall_offset = time.time() - time.monotonic()
        self._last_rx_time: float | None = None
        self._lang = i18n.lang()
        self._command_text: dict[int, str] = {}
        self._header_text: list[str] | None = None
        self._paused = False
        self.total = 0  # datagrams and anomalies seen since the last clear (logged or not)
        self.missed = 0  # seen while paused, not logged
        self.dropped = 0  # logged, then removed by the cap
        self.background = 0  # background rows logged now
        self._wall_clock = False
        self._flush_timer = QTimer(self)
        self._flush_timer.setSingleShot(True)
        self._flush_timer.setInterval(batch_ms)
        self._flush_timer.timeout.connect(self.flush)
        self._warm_next = 0  # absolute row number the warmer looks at next
        self._warm_timer = QTimer(self)
        self._warm_timer.setInterval(WARM_INTERVAL_MS)
        self._warm_timer.timeout.connect(self.on_warm_timer_timeout)
        i18n.language().changed.connect(self.retranslate)

    # configuration ----------------------------------------------------------------------------

    @property
    def cap(self) -> int:
        return self._cap

    def set_cap(self, cap: int) -> None:
        """Keep at most `cap` rows (≥ 1); excess oldest rows go at once."""
        self._cap = max(1, int(cap))
        self._drop_oldest(len(self._rows) - self._cap)
        self.counts_changed.emit()

    @property
    def paused(self) -> bool:
        return self._paused

    def set_paused(self, paused: bool) -> None:
        """While paused, events are counted (`missed`) but not logged."""
        if paused and not self._paused:
            self.flush()
        self._paused = bool(paused)
        self.counts_changed.emit()

    # feeding ----------------------------------------------------------------------------------

    def append_event(self, ev: Any) -> None:
        """Log a DatagramSent, DatagramReceived, LateReply, DuplicateReply, UnmatchedReply or
        BadDatagram (anything else is ignored)."""
        if isinstance(ev, DatagramReceived):
            self._last_rx_time = ev.time
        row = row_from_event(ev, self._last_rx_time)
        if row is not None:
            self.append_row(row)

    def append_row(self, row: TrafficRow) -> None:
        self.total += 1
        if self._paused:
            self.missed += 1
        else:
            if self._t0 is None:
                self._t0 = row.time
            self._pending.append(row)
        if not self._flush_timer.isActive():
            self._flush_timer.start()

    def pending_count(self) -> int:
        return len(self._pending)

    def flush(self) -> None:
        """Insert the pending rows now (one insert; the cap applied in the same step)."""
        self._flush_timer.stop()
        batch, self._pending = self._pending, []
        if not batch:
            self.counts_changed.emit()
            return
        if len(batch) > self._cap:
            self.dropped += len(batch) - self._cap
            batch = batch[-self._cap:]
        over = len(self._rows) + len(batch) - self._cap
        dropped = self._drop_oldest(over)
        n = len(self._rows)
        self.beginInsertRows(QModelIndex(), n, n + len(batch) - 1)
        self._rows.extend(batch)
        self.background += sum(1 for r in batch if r.background)
        self.endInsertRows()
        if not self._warm_timer.isActive():
            self._warm_timer.start()
        self.batch_appended.emit(len(batch), dropped)
        self.counts_changed.emit()

    def _drop_oldest(self, k: int) -> int:
        k = min(k, len(self._rows))
        if k <= 0:
            return 0
        self.beginRemoveRows(QModelIndex(), 0, k - 1)
        self.background -= sum(1 for r in self._rows[:k] if r.background)
        del self._rows[:k]
        self._base += k
        self.dropped += k
        self.endRemoveRows()
        return k

    def clear(self) -> None:
        """Forget every row and count; times restart from the next row."""
        self.beginResetModel()
        self._rows.clear()
        self._pending.clear()
        self._base = self._warm_next = 0
        self._t0 = None
        self.total = self.missed = self.dropped = self.background = 0
        self.endResetModel()
        self.counts_changed.emit()

    # rows -------------------------------------------------------------------------------------

    def rows(self) -> list[TrafficRow]:
        """The logged rows, oldest first (the model's own list: read, do not modify)."""
        return self._rows

    def row(self, r: int) -> TrafficRow:
        return self._rows[r]

    def time_of(self, row: TrafficRow) -> float:
        """Seconds since the first row."""
        return row.time - (self._t0 if self._t0 is not None else row.time)

    @property
    def wall_clock(self) -> bool:
        return self._wall_clock

    def set_wall_clock(self, on: bool) -> None:
        """The time column: wall-clock time with ms (True) or seconds since the first row."""
        self._wall_clock = bool(on)
        self._header_text = None
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, 0)
        if self._rows:
            self.dataChanged.emit(self.index(0, 0), self.index(len(self._rows) - 1, 0))

    def clock_text(self, row: TrafficRow) -> str:
        if self._wall_clock:
            t = row.time + self._wall_offset
            return time.strftime("%H:%M:%S", time.localtime(t)) + f".{int(t * 1000) % 1000:03d}"
        return f"{self.time_of(row):.3f}"

    def wall_time_text(self, row: TrafficRow) -> str:
        t = row.time + self._wall_offset
        return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(t)) + f".{int(t * 1000) % 1000:03d}"

    def command_text(self, code: int | None) -> str:
        """"0x17 get run status" in the current language."""
        if code is None:
            return ""
        text = self._command_text.get(code)
        if text is None:
            cmd = REGISTRY.get(code)
            text = f"{cmd.hex} {cmd.name(self._lang)}" if cmd is not None else f"0x{code:02X} ?"
            self._command_text[code] = text
        return text

    def summary(self, row: TrafficRow) -> str:
        """The row's one-line summary (decoded on first use, then cached)."""
        s = row.summary
        if s is None:
            s = row.summary = self._summarise(row)
        return s

    def _summarise(self, row: TrafficRow) -> str:
        packet = decode(row.data, request=row.request)
        lang = self._lang
        line = body_line(packet, lang)
        if packet.header is None:
            line = packet.summary(lang)
        errors = [d for d in packet.diagnostics if d.severity is Severity.ERROR]
        row.bad = bool(errors)
        if errors and not line:
            line = f"[{errors[0].code}] {errors[0].message}"
        parts = []
        if row.direction is Direction.ANOMALY:
            parts.append(self.anomaly_text(row))
        elif row.attempt > 1:
            parts.append(self.tr("attempt {n}").format(n=row.attempt))
        if line:
            parts.append(line)
        return " · ".join(parts)

    def anomaly_text(self, row: TrafficRow) -> str:
        kind = row.anomaly
        if kind == "late":
            return self.tr("late reply (request {id} had timed out)").format(id=row.exchange_id)
        if kind == "duplicate":
            return self.tr("duplicate reply (request {id} already answered)").format(id=row.exchange_id)
        if kind == "unmatched":
            return self.tr("unmatched reply: {reason}").format(reason=row.reason)
        return self.tr("bad datagram: {reason}").format(reason=row.reason)

    def direction_text(self, direction: Direction) -> str:
        return {Direction.SENT: self.tr("sent"), Direction.RECEIVED: self.tr("received"),
                Direction.ANOMALY: self.tr("anomaly")}[direction]

    def packet(self, row: TrafficRow) -> Packet:
        """The row decoded with field spans (for the detail pane)."""
        return decode(row.data, request=row.request, explain=True)

    def ensure_summaries(self, rows: Iterable[TrafficRow] | None = None) -> None:
        for row in self._rows if rows is None else rows:
            if row.summary is None:
                row.summary = self._summarise(row)

    def unsummarised(self) -> int:
        return sum(1 for r in self._rows if r.summary is None)

    def records(self, rows: Iterable[TrafficRow] | None = None) -> Iterator[dict[str, Any]]:
        """Plain values per row for exporters (`export.FIELDS`), in the current language."""
        for row in self._rows if rows is None else rows:
            yield {
                "time": f"{self.time_of(row):.3f}",
                "wall_clock": self.wall_time_text(row),
                "direction": row.direction.name.lower(),
                "endpoint": row.endpoint,
                "sequence": "" if row.sequence is None else row.sequence,
                "command": "" if row.code is None else f"0x{row.code:02X}",
                "command_name": "" if row.code is None else self.command_text(row.code).split(" ", 1)[-1],
                "exec_code": "" if row.exec_code is None else f"0x{row.exec_code:02X}",
                "rtt_ms": "" if row.rtt is None else f"{row.rtt * 1000:.3f}",
                "summary": self.summary(row),
                "hex": row.data.hex(" "),
            }

    # Qt model API -----------------------------------------------------------------------------

    def rowCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self._rows)

    def columnCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(Column)

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = _DISPLAY) -> Any:
        if orientation != Qt.Orientation.Horizontal:
            return None
        if role == _DISPLAY:
            if self._header_text is None:
                self._header_text = self._headers()
            return self._header_text[section]
        if role == _TOOLTIP:
            return self._header_tips()[section]
        return None

    def _headers(self) -> list[str]:
        return [self.tr("Clock") if self._wall_clock else self.tr("Time"), "", self.tr("Endpoint"), self.tr("Seq"), self.tr("Command"),
                self.tr("Exec"), self.tr("RTT ms"), self.tr("Summary")]

    def _header_tips(self) -> list[str]:
        return [self.tr("Seconds since the first row (wall-clock time in each row's tooltip)"),
                self.tr("→ sent · ← received · ⚠ anomaly (late, duplicate or unmatched reply, bad datagram)"),
                self.tr("The controller's address and port"),
                self.tr("Sequence number"),
                self.tr("Command code and name"),
                self.tr("Execution code of a reply (green: success)"),
                self.tr("Round-trip time of the reply that answered a request, in milliseconds"),
                self.tr("The data area in one line")]

    def data(self, index: QModelIndex | QPersistentModelIndex, role: int = _DISPLAY) -> Any:
        r = index.row()
        if not 0 <= r < len(self._rows):
            return None
        row = self._rows[r]
        c = index.column()
        if role == _DISPLAY:
            if c == 0:
                return self.clock_text(row)
            if c == 1:
                return _ARROWS[row.direction]
            if c == 2:
                return f"{row.addr[0]}:{row.addr[1]}"
            if c == 3:
                return "" if row.sequence is None else str(row.sequence)
            if c == 4:
                return self.command_text(row.code)
            if c == 5:
                return "" if row.exec_code is None else f"0x{row.exec_code:02X}"
            if c == 6:
                return "" if row.rtt is None else f"{row.rtt * 1000:.1f}"
            if c == 7:
                return self.summary(row)
            return None
        if role == _FOREGROUND:
            if c == 1:
                return _DIR_COLOURS[row.direction]
            if c == 5 and row.exec_code is not None:
                return _OK if row.exec_code == ExecCode.OK else _FAIL
            if c == 7:
                self.summary(row)
                if row.bad:
                    return _FAIL
                if row.direction is Direction.ANOMALY:
                    return _WARN
            return None
        if role == _ALIGN:
            if c in (0, 3, 6):
                return _RIGHT
            if c in (1, 5):
                return _CENTRE
            return None
        if role == _TOOLTIP:
            return self._tooltip(row, c)
        if role == ROW_ROLE:
            return row
        return None

    def _tooltip(self, row: TrafficRow, c: int) -> str | None:
        if c == 0:
            return self.wall_time_text(row)
        if c == 1:
            text = self.direction_text(row.direction)
            if row.direction is Direction.ANOMALY:
                text += ": " + self.anomaly_text(row)
            elif row.direction is Direction.SENT and row.attempt > 1:
                text += " · " + self.tr("attempt {n}").format(n=row.attempt)
            return text
        if c == 4 and row.code is not None:
            cmd = REGISTRY.get(row.code)
            return f"{cmd.hex} {cmd.name(self._lang)} ({cmd.key})" if cmd else self.command_text(row.code)
        if c == 5 and row.exec_code is not None:
            return f"0x{row.exec_code:02X} {exec_meaning(row.exec_code, self._lang)}"
        if c == 7:
            return self.summary(row) or None
        return None

    # language and the summary warmer ----------------------------------------------------------

    def retranslate(self, *_args: Any) -> None:
        """Summaries and command names follow `i18n.lang()`; cached ones are redone lazily."""
        self._lang = i18n.lang()
        self._command_text.clear()
        self._header_text = None
        for row in self._rows:
            row.summary = None
        self._warm_next = self._base
        if self._rows:
            self._warm_timer.start()
            self.dataChanged.emit(self.index(0, 0), self.index(len(self._rows) - 1, len(Column) - 1))
        self.headerDataChanged.emit(Qt.Orientation.Horizontal, 0, len(Column) - 1)

    def warm(self, budget_s: float) -> bool:
        """Summarise not-yet-summarised rows for up to `budget_s` seconds; True when all are."""
        rows = self._rows
        i = max(self._warm_next - self._base, 0)
        deadline = time.perf_counter() + budget_s
        n = len(rows)
        while i < n:
            row = rows[i]
            if row.summary is None:
                row.summary = self._summarise(row)
            i += 1
            if not i & 15 and time.perf_counter() >= deadline:
                break
        self._warm_next = self._base + i
        return i >= n

    def on_warm_timer_timeout(self) -> None:
        if self.warm(WARM_BUDGET_MS / 1000.0):
            self._warm_timer.stop()


class TrafficFilterProxy(QAbstractProxyModel):
    """Filters a `TrafficLogModel` by command code, direction and free text, without blocking.

    The text matches (case-insensitively) the cached summary, the endpoint, the command's hex
    and names in both languages, and the raw bytes ("17 00 1c" or "17001c" as hex). Row order
    stays chronological. Not dynamic: rows are judged when they arrive or when a filter changes,
    not when a language switch rewrites the summaries.

    Judging a row may need its summary (a decode, ~30 µs), so 100k rows can take seconds. A
    filter change therefore judges rows in chunks of at most `CHUNK_MS` of work each, the first
    at once (a small log is filtered before `set_filters` returns), the rest from a zero-delay
    timer, so the GUI thread handles input between chunks; matches appear as they are found.
    New rows are judged as they arrive (or when the scan reaches them). `scanning()` tells
    whether a scan is still going; `finish()` completes it at once (exports do).

    Signals:
        scan_progress(int judged, int total): after each chunk of a scan.
    """

    scan_progress = Signal(int, int)

    #: at most this much judging per chunk (ms): well under the 100 ms a GUI may stall
    CHUNK_MS = 30

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._code: int | None = None
        self._direction: Direction | None = None
        self._needle = ""
        self._name_codes: frozenset[int] = frozenset()
        self._hex_bytes: bytes | None = None
        self._hex_text: str | None = None
        self._hide_background = True  # "Show background traffic" is off by default
        self._active = False
        #: while filtering: absolute row numbers (`TrafficLogModel._base` + row) that passed
        self._map: list[int] = []
        self._scan_next = 0  # absolute number of the next row the scan judges
        self._scan_timer = QTimer(self)
        self._scan_timer.setInterval(0)
        self._scan_timer.timeout.connect(self.on_scan_timer_timeout)
        self._removing: tuple[int, int] | None = None  # proxy rows between rowsAboutToBeRemoved and rowsRemoved

    def source(self) -> TrafficLogModel:
        return self.sourceModel()  # type: ignore[return-value]

    def setSourceModel(self, model: TrafficLogModel) -> None:  # noqa: N802 - Qt override
        old = self.sourceModel()
        if old is not None:
            for sig, slot in self._wiring(old):
                sig.disconnect(slot)
        self.beginResetModel()
        super().setSourceModel(model)
        for sig, slot in self._wiring(model):
            sig.connect(slot)
        self._restart()
        self.endResetModel()
        self._scan(self.CHUNK_MS)

    def _wiring(self, m: TrafficLogModel) -> list:
        return [(m.rowsAboutToBeInserted, self.on_source_rowsAboutToBeInserted),
                (m.rowsInserted, self.on_source_rowsInserted),
                (m.rowsAboutToBeRemoved, self.on_source_rowsAboutToBeRemoved),
                (m.rowsRemoved, self.on_source_rowsRemoved),
                (m.modelAboutToBeReset, self.beginResetModel),
                (m.modelReset, self.on_source_modelReset),
                (m.dataChanged, self.on_source_dataChanged),
                (m.headerDataChanged, self.headerDataChanged)]

    # filters ----------------------------------------------------------------------------------

    @property
    def command(self) -> int | None:
        return self._code

    @property
    def direction(self) -> Direction | None:
        return self._direction

    @property
    def text(self) -> str:
        return self._needle

    def set_command(self, code: int | None) -> None:
        """Only rows of command `code` (None: all)."""
        self._change(lambda: setattr(self, "_code", code))

    def set_direction(self, direction: Direction | None) -> None:
        """Only sent, received or anomaly rows (None: all)."""
        self._change(lambda: setattr(self, "_direction", None if direction is None else Direction(direction)))

    def set_text(self, text: str) -> None:
        self._change(lambda: self._set_needle(text))

    def set_filters(self, *, command: int | None = None, direction: Direction | None = None,
                    text: str = "") -> None:
        def apply() -> None:
            self._code = command
            self._direction = None if direction is None else Direction(direction)
            self._set_needle(text)
        self._change(apply)

    def _set_needle(self, text: str) -> None:
        needle = text.strip().lower()
        self._needle = needle
        self._name_codes = frozenset(c.code for c in REGISTRY if needle and needle in
                                     f"{c.hex} {c.en} {c.zh} {c.key}".lower())
        compact = needle.replace(" ", "").replace(":", "")
        self._hex_bytes = self._hex_text = None
        if compact and not needle.startswith("0x") and all(ch in "0123456789abcdef" for ch in compact):
            if len(compact) % 2 == 0:
                self._hex_bytes = bytes.fromhex(compact)
            else:
                self._hex_text = compact

    def _change(self, apply) -> None:
        apply()
        self.beginResetModel()
        self._restart()
        self.endResetModel()
        self._scan(self.CHUNK_MS)

    def _restart(self) -> None:
        self._active = bool(self._code is not None or self._direction is not None or self._needle
                            or self._hide_background)
        self._map = []
        src = self.sourceModel()
        self._scan_next = src._base if src is not None else 0  # noqa: SLF001
        self._scan_timer.stop()

    def is_filtering(self) -> bool:
        return self._active

    def scanning(self) -> bool:
        """True while rows logged before the last filter change are still being judged."""
        src = self.sourceModel()
        return self._active and src is not None and self._scan_next < src._base + len(src._rows)  # noqa: SLF001

    def finish(self) -> None:
        """Judge every remaining row now (blocking), e.g. before exporting what the filter shows."""
        while self.scanning():
            self._scan(1000.0)

    @property
    def shows_background(self) -> bool:
        return not self._hide_background

    def set_show_background(self, on: bool) -> None:
        """Show (True) or hide the background traffic (polls, pushes, renewals)."""
        if (not on) != self._hide_background:
            self._change(lambda: setattr(self, "_hide_background", not on))

    def is_filtering_by_user(self) -> bool:
        """A command, direction or text filter is set (hiding background alone is not one)."""
        return bool(self._code is not None or self._direction is not None or self._needle)

    def accepts(self, row: TrafficRow) -> bool:
        """Whether `row` passes the current filters (its summary is computed if needed)."""
        if self._hide_background and row.background:
            return False
        if self._code is not None and row.code != self._code:
            return False
        if self._direction is not None and row.direction is not self._direction:
            return False
        needle = self._needle
        if not needle:
            return True
        if row.code in self._name_codes:
            return True
        if self._hex_bytes is not None and self._hex_bytes in row.data:
            return True
        if self._hex_text is not None and self._hex_text in row.data.hex():
            return True
        if needle in f"{row.addr[0]}:{row.addr[1]}":
            return True
        s = row.summary
        if s is None:
            s = self.sourceModel().summary(row)
        return needle in s.lower()

    # the scan ---------------------------------------------------------------------------------

    def _scan(self, budget_ms: float) -> None:
        """Judge rows from `_scan_next` for up to `budget_ms`; append the matches in one insert."""
        if not self.scanning():
            return
        src = self.sourceModel()
        rows, base = src._rows, src._base  # noqa: SLF001 — the hot path skips QModelIndex creation
        i = self._scan_next - base
        n = len(rows)
        accepts = self.accepts
        found: list[int] = []
        deadline = time.perf_counter() + budget_ms / 1000.0
        while i < n:
            if accepts(rows[i]):
                found.append(base + i)
            i += 1
            if not i & 15 and time.perf_counter() >= deadline:
                break
        self._scan_next = base + i
        self._append(found)
        if i < n:
            self._scan_timer.start()
        else:
            self._scan_timer.stop()
        self.scan_progress.emit(i, n)

    def _append(self, found: list[int]) -> None:
        if found:
            k = len(self._map)
            self.beginInsertRows(QModelIndex(), k, k + len(found) - 1)
            self._map.extend(found)
            self.endInsertRows()

    def on_scan_timer_timeout(self) -> None:
        self._scan(self.CHUNK_MS)

    # following the source ---------------------------------------------------------------------

    def on_source_rowsAboutToBeInserted(self, _parent: QModelIndex, first: int, last: int) -> None:  # noqa: N802
        if not self._active:
            self.beginInsertRows(QModelIndex(), first, last)

    def on_source_rowsInserted(self, _parent: QModelIndex, first: int, last: int) -> None:  # noqa: N802
        if not self._active:
            self.endInsertRows()
        elif not self._scan_timer.isActive():  # caught up: judge the new rows as they arrive
            self._scan(1000.0)

    def _proxy_span(self, first: int, last: int) -> tuple[int, int]:
        """Proxy rows [a, b) that show source rows first..last."""
        base = self.sourceModel()._base  # noqa: SLF001
        return bisect.bisect_left(self._map, base + first), bisect.bisect_right(self._map, base + last)

    def on_source_rowsAboutToBeRemoved(self, _parent: QModelIndex, first: int, last: int) -> None:  # noqa: N802
        if not self._active:
            self.beginRemoveRows(QModelIndex(), first, last)
            return
        a, b = self._proxy_span(first, last)
        self._removing = (a, b)
        if b > a:
            self.beginRemoveRows(QModelIndex(), a, b - 1)

    def on_source_rowsRemoved(self, _parent: QModelIndex, first: int, last: int) -> None:  # noqa: N802
        if not self._active:
            self.endRemoveRows()
            return
        a, b = self._removing or (0, 0)
        self._removing = None
        if b > a:
            del self._map[a:b]
            self.endRemoveRows()
        src = self.sourceModel()
        self._scan_next = max(self._scan_next, src._base)  # noqa: SLF001 - rows dropped before the scan reached them

    def on_source_modelReset(self) -> None:  # noqa: N802
        self._restart()
        self.endResetModel()

    def on_source_dataChanged(self, top_left: QModelIndex, bottom_right: QModelIndex, roles=()) -> None:  # noqa: N802
        n = self.rowCount()
        if n:
            self.dataChanged.emit(self.index(0, top_left.column()), self.index(n - 1, bottom_right.column()))

    # Qt proxy API -----------------------------------------------------------------------------

    def _source_row(self, r: int) -> int:
        return r if not self._active else self._map[r] - self.sourceModel()._base  # noqa: SLF001

    def rowCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:  # noqa: N802
        if parent.isValid():
            return 0
        if not self._active:
            src = self.sourceModel()
            return 0 if src is None else len(src._rows)  # noqa: SLF001
        return len(self._map)

    def columnCount(self, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> int:  # noqa: N802
        return 0 if parent.isValid() else len(Column)

    def index(self, row: int, column: int, parent: QModelIndex | QPersistentModelIndex = QModelIndex()) -> QModelIndex:
        if parent.isValid() or not (0 <= row < self.rowCount() and 0 <= column < len(Column)):
            return QModelIndex()
        return self.createIndex(row, column)

    def parent(self, index: QModelIndex | QPersistentModelIndex = QModelIndex()) -> QModelIndex:  # type: ignore[override]
        return QModelIndex()

    def mapToSource(self, proxy_index: QModelIndex | QPersistentModelIndex) -> QModelIndex:  # noqa: N802
        if not proxy_index.isValid() or not 0 <= proxy_index.row() < self.rowCount():
            return QModelIndex()
        return self.sourceModel().index(self._source_row(proxy_index.row()), proxy_index.column())

    def mapFromSource(self, source_index: QModelIndex | QPersistentModelIndex) -> QModelIndex:  # noqa: N802
        if not source_index.isValid():
            return QModelIndex()
        r = source_index.row()
        if self._active:
            target = self.sourceModel()._base + r  # noqa: SLF001
            k = bisect.bisect_left(self._map, target)
            if k >= len(self._map) or self._map[k] != target:
                return QModelIndex()
            r = k
        return self.index(r, source_index.column())

    def data(self, index: QModelIndex | QPersistentModelIndex, role: int = _DISPLAY) -> Any:
        return self.sourceModel().data(self.mapToSource(index), role)

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = _DISPLAY) -> Any:  # noqa: N802
        return self.sourceModel().headerData(section, orientation, role)

    def source_rows(self) -> list[TrafficRow]:
        """The rows that pass the filter, oldest first (the scan is finished first)."""
        src = self.source()
        if not self._active:
            return list(src.rows())
        self.finish()
        rows, base = src._rows, src._base  # noqa: SLF001
        return [rows[a - base] for a in self._map]
