"""`kctool relay`, `kctool replay`, `kctool dissector`, and what `decode --pcap` and
`send/poll --pcap` call: the capture side of the command line (no Qt)."""

from __future__ import annotations

import argparse
import contextlib
import json
import signal
import sys
import time
from collections.abc import Iterator
from pathlib import Path

from kctool.capture import compile_filter, load_capture, open_writer, record_json
from kctool.capture.recorder import SessionRecorder
from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import Effect
from kctool.relay import Finding, Passed, UdpRelay
from kctool.session.profile import MIN_PACING_MS

EXIT_FINDINGS = 5


def parse_hostport(text: str, what: str) -> tuple[str, int]:
    host, sep, port = text.rpartition(":")
    if not sep:
        raise LocalProtocolError(f"{what} {text!r}: expected HOST:PORT (e.g. 127.0.0.1:17800)")
    try:
        p = int(port)
    except ValueError:
        raise LocalProtocolError(f"{what} {text!r}: port {port!r} is not a number") from None
    if not 0 <= p <= 65535:
        raise LocalProtocolError(f"{what} {text!r}: port {p} is out of range 0..65535")
    return host or "0.0.0.0", p


# decode --pcap ----------------------------------------------------------------------------------

def decode_pcap(args: argparse.Namespace) -> int:
    """Print every UDP 2.0 datagram of a capture (one JSON object per line with --json)."""
    log = load_capture(args.pcap)
    keep = compile_filter(getattr(args, "filter", None))
    lang = getattr(args, "lang", "en")
    shown = 0
    errors = False
    for rec in log.records:
        if not keep(rec):
            continue
        shown += 1
        errors = errors or not rec.packet.ok
        if args.json:
            print(json.dumps(record_json(rec, lang), ensure_ascii=False), flush=False)
        else:
            stamp = time.strftime("%H:%M:%S", time.localtime(rec.time)) + f".{int(rec.time * 1e6) % 1000000:06d}"
            rtt = f"  rtt {rec.rtt * 1000:.2f} ms" if rec.rtt is not None else ""
            print(f"{rec.index:6d} {stamp} {rec.src[0]}:{rec.src[1]} → {rec.dst[0]}:{rec.dst[1]}  "
                  f"{rec.summary(lang)}{rtt}")
            for d in rec.packet.diagnostics:
                if d.code != "exec-code":
                    print(f"         {d}")
    note = f"{shown} of {len(log.records)} UDP 2.0 datagram(s) shown; {log.packets} packet(s) in {args.pcap}"
    if log.skipped:
        note += "; " + log.skipped_text()
    print(note, file=sys.stderr)
    return 1 if errors else 0


@contextlib.contextmanager
def recording(args: argparse.Namespace, client) -> Iterator[SessionRecorder | None]:
    """`send/poll --pcap OUT`: record the client's datagrams while the block runs; the capture
    is put in place when it ends (also after Ctrl+C: what was seen is kept)."""
    path = getattr(args, "pcap", None)
    if not path:
        yield None
        return
    rec = SessionRecorder(path, lambda: client.local_address, lang=getattr(args, "lang", "en"))
    chained = client.on_event

    def both(ev) -> None:
        rec.on_event(ev)
        if chained is not None:
            chained(ev)
    client.on_event = both
    try:
        yield rec
    finally:
        client.on_event = chained
        rec.close()
        print(f"{rec.writer.count} datagram(s) written to {path}", file=sys.stderr)


# relay ------------------------------------------------------------------------------------------

def _relay_printer(args, writer):
    lang = args.lang

    def show(ev) -> None:
        if isinstance(ev, Passed):
            rec = ev.record
            if writer is not None:
                writer.write(ev.time, ev.src, ev.dst, ev.data, rec.summary(lang) if rec is not None else "")
            if args.quiet:
                return
            if rec is None:
                if args.json:
                    print(json.dumps({"time": round(ev.time, 6), "src": f"{ev.src[0]}:{ev.src[1]}",
                                      "dst": f"{ev.dst[0]}:{ev.dst[1]}", "not_kctool": True,
                                      "length": len(ev.data)}), flush=True)
                else:
                    print(f"{ev.side:>10} {ev.src[0]}:{ev.src[1]} → {ev.dst[0]}:{ev.dst[1]}  "
                          f"{len(ev.data)} byte(s), not UDP 2.0 (forwarded)", flush=True)
                return
            if args.json:
                print(json.dumps({"side": ev.side, **record_json(rec, lang)}, ensure_ascii=False), flush=True)
            else:
                rtt = f"  rtt {rec.rtt * 1000:.2f} ms" if rec.rtt is not None else ""
                arrow = "→" if ev.side == "dispatcher" else "←"
                print(f"{time.strftime('%H:%M:%S', time.localtime(ev.time))}.{int(ev.time * 1000) % 1000:03d} "
                      f"{arrow} {ev.src[0]}:{ev.src[1]} → {ev.dst[0]}:{ev.dst[1]}  {rec.summary(lang)}{rtt}",
                      flush=True)
        elif isinstance(ev, Finding):
            if args.json:
                print(json.dumps(ev.to_json(), ensure_ascii=False), flush=True)
            else:
                print(f"  FINDING {ev}", flush=True)
    return show


def cmd_relay(args: argparse.Namespace) -> int:
    if len(args.listen) != len(args.to):
        raise LocalProtocolError(f"{len(args.listen)} --listen but {len(args.to)} --to: give them in pairs")
    pairs = [(parse_hostport(a, "--listen"), parse_hostport(b, "--to")) for a, b in zip(args.listen, args.to)]
    writer = open_writer(args.pcap) if args.pcap else None
    relay = UdpRelay(pairs, on_event=_relay_printer(args, writer))
    for (listen, up), addr in zip(pairs, relay.addresses):
        print(f"relaying {addr[0]}:{addr[1]} ⇄ {up[0]}:{up[1]}", file=sys.stderr, flush=True)

    def stop(*_a):
        raise KeyboardInterrupt
    old = signal.signal(signal.SIGTERM, stop)
    end = time.monotonic() + args.duration if args.duration else None
    try:
        relay.serve(until=(lambda: time.monotonic() >= end) if end else None)
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, old)
        summary = relay.core.finish(time.time())
        relay.close()
        if writer is not None:
            writer.close()
    out = sys.stdout if args.json else sys.stderr
    if args.json:
        print(json.dumps({"summary": {"datagrams": dict(summary.datagrams), "exchanges": summary.exchanges,
                                      "unanswered": summary.unanswered, "not_kctool": summary.not_kctool,
                                      "findings": [{"finding": r, "side": s, "count": n}
                                                   for (r, s), n in sorted(summary.findings.items())]}}),
              file=out, flush=True)
    else:
        for line in summary.lines():
            print(line, file=out)
        if writer is not None:
            print(f"{writer.count} datagram(s) written to {args.pcap}", file=out)
    return EXIT_FINDINGS if args.fail_on_findings and summary.findings else 0


def _loopback(host: str) -> bool:
    import ipaddress

    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return host == "localhost"


# replay -----------------------------------------------------------------------------------------

def cmd_replay(args: argparse.Namespace) -> int:
    """Re-send a capture's requests to HOST:PORT at their recorded pace (or --speed)."""
    import socket

    from kctool.capture.replay import ReplayPlan

    log = load_capture(args.file)
    keep = compile_filter(args.filter)
    to = parse_hostport(args.to, "--to")
    plan = ReplayPlan.requests(log.records, keep, speed=args.speed)
    if not plan.items:
        print(f"{args.file}: no requests to replay ({log.skipped_text() or 'no UDP 2.0 datagrams'})", file=sys.stderr)
        return 1
    risky = sorted({i.record.packet.command.hex for i in plan.items
                    if i.record.packet.command is not None and i.record.packet.command.effect is not Effect.READ})
    if risky and not _loopback(to[0]) and not args.yes:
        print(f"kctool: not sent: the capture holds {', '.join(risky)}, which move the vehicle or write its "
              f"state, and {to[0]} is not this machine; add --yes to replay them there", file=sys.stderr)
        return 2
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1" if to[0].startswith("127.") else "", 0))
    gap = MIN_PACING_MS / 1000.0  # never faster than the controller takes requests (spec §2)
    last = -gap
    sock.settimeout(args.timeout / 1000.0)
    answered = 0
    t0 = time.monotonic()
    try:
        for item in plan.items:
            wait = max(t0 + item.at, last + gap) - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            sock.sendto(item.record.data, to)
            sent = last = time.monotonic()
            line = f"{item.at:8.3f}s  {item.record.summary(args.lang)}"
            try:
                while True:
                    data, _ = sock.recvfrom(65535)
                    if data[0x12:0x14] == item.record.data[0x12:0x14]:
                        break
                answered += 1
                from kctool.protocol import decode
                pk = decode(data, request=item.record.packet)
                line += f"  ⇒ exec=0x{pk.exec_code:02X} rtt {(time.monotonic() - sent) * 1000:.2f} ms"
            except (TimeoutError, socket.timeout):
                line += "  ⇒ no reply"
            except (ConnectionResetError, ConnectionRefusedError):
                line += "  ⇒ refused (nothing listens there)"
            print(line, flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        sock.close()
    print(f"{len(plan.items)} request(s) re-sent to {to[0]}:{to[1]}, {answered} answered", file=sys.stderr)
    return 0 if answered == len(plan.items) else 3


# dissector --------------------------------------------------------------------------------------

def cmd_dissector(args: argparse.Namespace) -> int:
    from kctool.dissector import generate

    text = generate()
    if args.out in (None, "-"):
        sys.stdout.write(text)
        return 0
    path = Path(args.out)
    from kctool.fileio import atomic_write_text

    try:
        atomic_write_text(path, text)
    except OSError as exc:
        raise KctoolError(f"{path}: cannot write: {exc.strerror or exc}") from None
    print(f"{path}: Wireshark dissector written ({len(text.splitlines())} lines); load it with "
          f"tshark -X lua_script:{path} or copy it into Wireshark's personal Lua plugins folder", file=sys.stderr)
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("relay", help="forward a dispatcher's traffic to a vehicle, decoded, with findings",
                       description="Sits between a dispatcher and a vehicle (or kctool sim): forwards every "
                       "datagram both ways unchanged, prints each decoded with its round trip, and reports "
                       "conformance findings. Exit code 5 with --fail-on-findings when any were found.")
    p.add_argument("--listen", action="append", required=True, metavar="HOST:PORT",
                   help="where the dispatcher sends (repeatable, paired with --to in order)")
    p.add_argument("--to", action="append", required=True, metavar="HOST:PORT",
                   help="the vehicle's address (repeatable)")
    p.add_argument("--pcap", metavar="OUT", help="also write everything to a capture (.pcapng or .pcap)")
    p.add_argument("--json", action="store_true", help="one JSON object per datagram and finding")
    p.add_argument("--quiet", action="store_true", help="print only findings and the summary")
    p.add_argument("--duration", type=float, default=None, metavar="S", help="stop after S seconds")
    p.add_argument("--fail-on-findings", action="store_true", help="exit 5 when there were findings (CI)")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.set_defaults(func=cmd_relay)

    p = sub.add_parser("replay", help="re-send a capture's requests to a controller or kctool sim",
                       description="Reads a pcap/pcapng (from kctool or elsewhere) and sends its requests "
                       "again, at the recorded pace times --speed, printing each reply.")
    p.add_argument("file", help="the capture")
    p.add_argument("--to", required=True, metavar="HOST:PORT", help="where to send (e.g. 127.0.0.1:17800)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="pace factor; 0 sends as fast as replies come (never faster than 50 ms apart)")
    p.add_argument("--filter", metavar="EXPR", help="only requests matching (see decode --pcap)")
    p.add_argument("--timeout", type=int, default=1000, metavar="MS", help="wait per reply (default 1000)")
    p.add_argument("-y", "--yes", action="store_true",
                   help="replay commands that move the vehicle or write its state to a host that is not this machine")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("dissector", help="write the Wireshark Lua dissector generated from the registry")
    p.add_argument("--out", metavar="FILE", default="kctool.lua", help="where (default kctool.lua; - for stdout)")
    p.set_defaults(func=cmd_dissector)
