"""`kctool send` and `kctool poll`: exchanges with a controller (or the simulator)."""

from __future__ import annotations

import argparse
import ipaddress
import json
import sys
import time

from kctool.cli.capture_cmds import recording
from kctool.cli.protocol_cmds import build_body, packet_json, parse_auth
from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import REGISTRY, SPEC_AUTH_CODE, ExecCode
from kctool.protocol.explain import body_line, body_lines
from kctool.protocol.registry import Command, Effect
from kctool.session.events import Exchange, ExchangeState, Retrying
from kctool.session.profile import (
    DEFAULT_PORT, MAX_PACING_MS, MIN_PACING_MS, NAVIGATION_PORT, ConnectionProfile,
)
from kctool.transport.blocking import BlockingClient
from kctool.transport.resolve import resolve_host

EXIT_TIMEOUT = 3
EXIT_EXEC_CODE = 4
EXIT_UNDECODABLE = 5
EXIT_REFUSED = 2  # a motion/write command to a vehicle without --yes, poll of a motion command

_EFFECT_TEXT = {Effect.MOTION: "can make the vehicle move", Effect.WRITE: "changes the vehicle's state"}


def _profile(args: argparse.Namespace) -> ConnectionProfile:
    auth = parse_auth(args.auth) if args.auth else SPEC_AUTH_CODE
    return ConnectionProfile.single(args.host, args.port, auth_code=auth, timeout_ms=args.timeout,
                                    read_retries=args.retries if args.retries is not None else 2,
                                    pacing_ms=args.pacing, bind_address=args.bind)


def _retries(args, command: Command) -> int | None:
    """None: the session's rule (read-only queries are retried, nothing else). A motion or write
    command is never repeated: its reply may be lost after the vehicle acted on it."""
    if args.retries and command.effect is not Effect.READ:
        raise LocalProtocolError(f"--retries {args.retries}: {command.hex} {command.en} "
                                 f"{_EFFECT_TEXT[command.effect]}; it is never sent twice automatically "
                                 f"(send it again yourself once you know the first did not arrive)")
    return args.retries


def is_loopback(host: str) -> bool:
    try:
        return ipaddress.ip_address(resolve_host(host)).is_loopback
    except (ValueError, KctoolError):
        return False


def confirm_target(args: argparse.Namespace, command: Command, *, ask=input) -> bool:
    """Motion and write commands to anything but this machine (the simulator) need `--yes`, or a
    'y' typed at the terminal. Returns True when the command may go out."""
    if command.effect is Effect.READ or args.yes or is_loopback(args.host):
        return True
    what = f"{command.hex} {command.en} {_EFFECT_TEXT[command.effect]}"
    if sys.stdin is not None and sys.stdin.isatty():
        try:
            answer = ask(f"{what}. Send it to {args.host}:{args.port}? [y/N] ")
        except EOFError:
            answer = ""
        if answer.strip().lower() in ("y", "yes"):
            return True
        print("not sent", file=sys.stderr)
        return False
    print(f"kctool: not sent: {what}; sending it to {args.host} (not this machine) needs --yes "
          f"(or run it in a terminal to confirm)", file=sys.stderr)
    return False


def _no_reply_advice(ex: Exchange, client: BlockingClient, args: argparse.Namespace) -> list[str]:
    addr = ex.endpoint.addr
    if addr in client.refused or (None in client.refused and len(client.refused) == 1):
        return [f"nothing listens on {addr[0]}:{addr[1]}: the OS got an ICMP port-unreachable back. "
                f"Check the port (the vehicle's logic unit listens on {DEFAULT_PORT}, its navigation "
                f"unit on {NAVIGATION_PORT}); for the simulator start `kctool sim` first."]
    auth = "the spec's example code" if not args.auth else "the code given with --auth"
    return ["check:",
            f"  - the address and port: {addr[0]}:{addr[1]} (the vehicle's two units: logic on "
            f"{DEFAULT_PORT}, laser navigation on {NAVIGATION_PORT})",
            f"  - the authorisation code (sent: {auth}); a controller may ignore requests with a wrong one",
            "  - a firewall on this PC or the network (UDP both ways), and the adapter (--bind ADDR)",
            f"  - a slow link: --timeout {args.timeout} ms per attempt"]


def _describe(ex: Exchange, lang: str) -> str:
    if ex.state is ExchangeState.TIMED_OUT:
        return (f"{ex.command.hex} {ex.command.name(lang)}: no reply from {ex.endpoint} after "
                f"{ex.attempts} attempt(s) of {ex.timeout * 1000:.0f} ms")
    pk = ex.reply
    rtt = f"{ex.rtt * 1000:.2f} ms"
    if not pk.ok:
        return f"{pk.summary(lang)}  rtt {rtt}  FAILED: the reply could not be decoded"
    if pk.exec_code:
        return f"{pk.summary(lang)}  rtt {rtt}  FAILED exec 0x{pk.exec_code:02X}: {pk.exec_meaning(lang)}"
    return f"{pk.summary(lang)}  rtt {rtt}"


def _exit_code(ex: Exchange) -> int:
    if ex.state is ExchangeState.TIMED_OUT:
        return EXIT_TIMEOUT
    if not ex.reply.ok:
        return EXIT_UNDECODABLE
    return EXIT_EXEC_CODE if ex.reply.exec_code else 0


def cmd_send(args: argparse.Namespace) -> int:
    command = REGISTRY.lookup(args.command)
    body = build_body(command, 0, args.set or [], args.from_json)
    retries = _retries(args, command)
    if not confirm_target(args, command):
        return EXIT_REFUSED
    with BlockingClient(_profile(args), on_event=_verbose(args)) as client, recording(args, client):
        ex = client.request(command, body, retries=retries)
        advice = _no_reply_advice(ex, client, args) if ex.state is ExchangeState.TIMED_OUT else []
    if args.json:
        out = {"state": ex.state.value, "attempts": ex.attempts, "endpoint": str(ex.endpoint),
               "sequence": ex.sequence, "rtt_ms": None if ex.rtt is None else round(ex.rtt * 1000, 3)}
        if ex.reply is not None:
            out["reply"] = packet_json(ex.reply, args.lang)
        json.dump(out, sys.stdout, ensure_ascii=False, indent=2)
        print()
    else:
        print(_describe(ex, args.lang))
        for line in advice:
            print(line, file=sys.stderr)
        if ex.reply is not None:
            for line in body_lines(ex.reply, args.lang):
                print("  " + line)
            for d in ex.reply.diagnostics:
                if d.code != "exec-code":
                    print("  " + str(d))
    return _exit_code(ex)


def cmd_poll(args: argparse.Namespace) -> int:
    command = REGISTRY.lookup(args.command)
    if command.effect is Effect.MOTION:
        print(f"kctool: not sent: poll repeats a request, and {command.hex} {command.en} "
              f"{_EFFECT_TEXT[command.effect]}; send it once with `kctool send {args.command}`",
              file=sys.stderr)
        return EXIT_REFUSED
    body = build_body(command, 0, args.set or [], args.from_json)
    if args.interval < MIN_PACING_MS:
        raise LocalProtocolError(f"--interval {args.interval} ms is below the controller's minimum "
                                 f"{MIN_PACING_MS} ms (spec §2)")
    retries = _retries(args, command)
    if not confirm_target(args, command):
        return EXIT_REFUSED
    fields = [f.strip() for f in args.fields.split(",")] if args.fields else None
    worst = 0
    t0 = time.monotonic()
    with BlockingClient(_profile(args), on_event=_verbose(args)) as client, recording(args, client):
        try:
            for ex in client.poll(command, body, interval=args.interval / 1000.0, count=args.count,
                                  retries=retries):
                stamp = f"{time.monotonic() - t0:8.3f}s seq={ex.sequence:<5}"
                if ex.state is ExchangeState.TIMED_OUT:
                    print(f"{stamp} timeout after {ex.attempts} attempt(s)", flush=True)
                    worst = max(worst, EXIT_TIMEOUT)
                    continue
                pk = ex.reply
                if args.json:
                    print(json.dumps({"t": round(time.monotonic() - t0, 3), "sequence": ex.sequence,
                                      "rtt_ms": round(ex.rtt * 1000, 3), **packet_json(pk, args.lang)},
                                     ensure_ascii=False), flush=True)
                    continue
                if not pk.ok:
                    print(f"{stamp} rtt={ex.rtt * 1000:6.2f}ms FAILED: reply not decodable: "
                          f"{pk.errors()[0]}", flush=True)
                    worst = max(worst, EXIT_UNDECODABLE)
                    continue
                exec_txt = "" if pk.exec_code == ExecCode.OK else f" exec=0x{pk.exec_code:02X} {pk.exec_meaning(args.lang)}"
                print(f"{stamp} rtt={ex.rtt * 1000:6.2f}ms{exec_txt} {body_line(pk, args.lang, fields)}",
                      flush=True)
                if pk.exec_code:
                    worst = max(worst, EXIT_EXEC_CODE)
        except KeyboardInterrupt:
            pass
    return worst


def _verbose(args):
    if not getattr(args, "verbose", False):
        return None

    def show(ev):
        if isinstance(ev, Retrying):
            print(f"  retrying {ev.exchange.command.hex} seq={ev.exchange.sequence} (attempt {ev.attempt})",
                  file=sys.stderr)
        elif hasattr(ev, "data") and hasattr(ev, "addr"):
            kind = type(ev).__name__.replace("Datagram", "")
            print(f"  {kind.lower():<8} {ev.addr[0]}:{ev.addr[1]} {ev.data.hex(' ')}", file=sys.stderr)
    return show


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("command", help="command code (0x17) or key (run_status); see `kctool commands`")
    p.add_argument("--host", default="127.0.0.1", help="controller address (default 127.0.0.1: the simulator)")
    p.add_argument("--port", type=int, default=DEFAULT_PORT, help=f"UDP port (default {DEFAULT_PORT})")
    p.add_argument("--auth", help="authorisation code, 16 bytes hex (default: the spec's example code)")
    p.add_argument("--set", action="append", metavar="FIELD=VALUE", help="set a request field (repeatable)")
    p.add_argument("--from-json", metavar="FILE", help="request fields as JSON (- for stdin)")
    p.add_argument("--timeout", type=int, default=1000, metavar="MS", help="per attempt (default 1000)")
    p.add_argument("--retries", type=int, default=None,
                   help="retries after a timeout (default: 2 for queries, 0 for anything else)")
    p.add_argument("--pacing", type=int, default=100, metavar="MS",
                   help=f"minimum gap between requests, {MIN_PACING_MS}-{MAX_PACING_MS} (default 100)")
    p.add_argument("--bind", metavar="ADDR", help="local address to send from (choose the network adapter)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--lang", choices=("en", "zh"), default="en", help="language of names and values (default en)")
    p.add_argument("-y", "--yes", action="store_true",
                   help="send a command that moves the vehicle or writes its state to a host that is not "
                        "this machine without asking")
    p.add_argument("-v", "--verbose", action="store_true", help="show every datagram in hex on stderr")
    p.add_argument("--pcap", metavar="OUT", help="record every datagram to a capture (.pcapng or .pcap)")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("send", help="one exchange with a controller; prints the parsed reply and RTT",
                       description="Exit codes: 0 answered with exec 0x00, 2 not sent (a motion/write "
                                   "command to another host without --yes, or a bad argument), 3 no reply, "
                                   "4 a failure exec code, 5 a reply that could not be decoded.")
    _common(p)
    p.set_defaults(func=cmd_send)
    p = sub.add_parser("poll", help="repeat an exchange; one line per reply",
                       description="Repeat a query (commands that move the vehicle are refused). Exit code: "
                                   "the worst of 0 ok, 3 a timeout, 4 a failure exec code, 5 an undecodable reply.")
    _common(p)
    p.add_argument("--interval", type=int, default=200, metavar="MS", help="between requests (default 200)")
    p.add_argument("--count", type=int, default=None, help="stop after N exchanges (default: until Ctrl+C)")
    p.add_argument("--fields", help="comma-separated field paths to show, e.g. x,y,task_status")
    p.set_defaults(func=cmd_poll)
