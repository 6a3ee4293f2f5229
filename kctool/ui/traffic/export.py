"""CSV export of traffic-log rows (plain values from `TrafficLogModel.records`; no Qt here).

Columns, one row per datagram::

    time          seconds since the first logged row, ms precision ("12.345")
    wall_clock    local date and time with milliseconds ("2025-03-01 14:02:11.038")
    direction     sent | received | anomaly
    endpoint      host:port of the controller
    sequence      header sequence number (empty when there is no header)
    command       command code as hex ("0x17")
    command_name  the command's name in the GUI's language
    exec_code     a reply's execution code as hex ("0x00"), empty for requests
    rtt_ms        round trip of the reply that answered a request, ms ("3.214"), else empty
    summary       the one-line body (in the GUI's language); anomalies say what was wrong
    hex           the whole datagram, bytes separated by spaces

UTF-8 with a byte-order mark, so Excel opens Chinese summaries correctly.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from kctool.fileio import atomic_open

FIELDS = ("time", "wall_clock", "direction", "endpoint", "sequence", "command", "command_name",
          "exec_code", "rtt_ms", "summary", "hex")


def write_csv(path: Path | str, records: Iterable[dict[str, Any]]) -> int:
    """Write `records` to `path`; returns the number of data rows written. Raises OSError."""
    n = 0
    with atomic_open(path, "w", newline="", encoding="utf-8-sig") as f:  # a crash leaves the old file
        w = csv.DictWriter(f, fieldnames=FIELDS, extrasaction="ignore")
        w.writeheader()
        for rec in records:
            w.writerow(rec)
            n += 1
    return n
