"""Captures: pcap/pcapng out and in, UDP 2.0 datagrams found and decoded. No Qt, no sockets.

    from kctool.capture import load_capture, open_writer
    log = load_capture("site.pcapng")     # records decoded, replies matched, others counted
    with open_writer("out.pcapng") as w:  # atomic; summaries as per-packet comments
        w.write(time.time(), ("10.0.0.2", 50000), ("10.0.0.9", 17800), datagram, "0x17 …")
"""

from kctool.capture.exchanges import ExchangeMatcher, Record, looks_like_kctool
from kctool.capture.filter import compile_filter
from kctool.capture.jsonout import record_json
from kctool.capture.load import CaptureLog, load_capture, write_records
from kctool.capture.reader import CaptureReader, UdpDatagram
from kctool.capture.writer import PcapngWriter, PcapWriter, frame, open_writer

__all__ = ["CaptureLog", "CaptureReader", "ExchangeMatcher", "PcapWriter", "PcapngWriter", "Record",
           "UdpDatagram", "compile_filter", "frame", "load_capture", "looks_like_kctool", "open_writer",
           "record_json", "write_records"]
