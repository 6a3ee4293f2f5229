"""A whole capture file as kctool records: `load_capture(path)`."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from kctool.capture.exchanges import ExchangeMatcher, Record
from kctool.capture.reader import CaptureReader
from kctool.capture.writer import open_writer


@dataclass
class CaptureLog:
    path: str
    format: str
    records: list[Record]
    packets: int  # every packet in the file
    skipped: Counter = field(default_factory=Counter)  # not kctool's, by reason

    @property
    def skipped_total(self) -> int:
        return sum(self.skipped.values())

    def skipped_text(self) -> str:
        """"3 skipped (2 not UDP 2.0, 1 not UDP)" or ""."""
        if not self.skipped:
            return ""
        parts = ", ".join(f"{n} {why}" for why, n in self.skipped.most_common())
        return f"{self.skipped_total} skipped ({parts})"


def load_capture(path: Path | str) -> CaptureLog:
    """Every UDP 2.0 datagram of a pcap/pcapng file, decoded and matched. Raises InputFileError."""
    reader = CaptureReader(path)
    matcher = ExchangeMatcher()
    records = []
    for dg in reader:
        rec = matcher.feed(dg.time, dg.src, dg.dst, dg.payload, index=dg.index, comment=dg.comment)
        if rec is not None:
            records.append(rec)
    skipped = Counter(reader.skipped)
    skipped.update(matcher.skipped)
    return CaptureLog(str(path), reader.format, records, reader.packets, skipped)


def write_records(path: Path | str, records: Iterable[Record], fmt: str | None = None,
                  lang: str = "en") -> int:
    """Write records as a capture (pcapng with summaries as comments, or pcap); returns the count."""
    with open_writer(path, fmt) as w:
        for r in records:
            w.write(r.time, r.src, r.dst, r.data, r.summary(lang))
        return w.count
