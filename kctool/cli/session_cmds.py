"""`kctool send` and `kctool poll`: exchanges with a controller (or the simulator)."""

from __future__ import annotations

import argparse
import json
import sys
import time

from kctool.cli.protocol_cmds import build_body, packet_json, parse_auth
from kctool.errors import LocalProtocolError
from kctool.protocol import REGISTRY, SPEC_AUTH_CODE
from kctool.protocol.explain import body_line, body_lines
from kctool.session.events import Exchange, ExchangeState, Retrying
from kctool.session.profile import DEFAULT_PORT, MAX_PACING_MS, MIN_PACING_MS, ConnectionProfile
from kctool.transport.blocking import BlockingClient

EXIT_TIMEOUT = 3
EXIT_EXEC_CODE = 4


def _profile(args: argparse.Namespace) -> ConnectionProfile:
    auth = parse_auth(args.auth) if args.auth else SPEC_AUTH_CODE
    return ConnectionProfile.single(args.host, args.port, auth_code=auth, timeout_ms=args.timeout,
                                    read_retries=args.retries if args.retries is not None else 2,
                                    pacing_ms=args.pacing, bind_address=args.bind)


def _retries(args, command) -> int | None:
    return args.retries  # None: the session's rule (read-only queries only)


def _describe(ex: Exchange, lang: str) -> str:
    if ex.state is ExchangeState.TIMED_OUT:
        return (f"{ex.command.hex} {ex.command.name(lang)}: no reply from {ex.endpoint} after "
                f"{ex.attempts} attempt(s) of {ex.timeout * 1000:.0f} ms")
    pk = ex.reply
    rtt = f"{ex.rtt * 1000:.2f} ms"
    status = "ok" if pk.exec_code == 0 else f"FAILED exec 0x{pk.exec_code:02X}: {pk.exec_meaning(lang)}"
    return f"{pk.summary(lang)}  rtt {rtt}  {status}" if pk.exec_code else f"{pk.summary(lang)}  rtt {rtt}"


def _exit_code(ex: Exchange) -> int:
    if ex.state is ExchangeState.TIMED_OUT:
        return EXIT_TIMEOUT
    return EXIT_EXEC_CODE if ex.reply.exec_code else 0


def cmd_send(args: argparse.Namespace) -> int:
    command = REGISTRY.lookup(args.command)
    body = build_body(command, 0, args.set or [], args.from_json)
    with BlockingClient(_profile(args), on_event=_verbose(args)) as client:
        ex = client.request(command, body, retries=_retries(args, command))
    if args.json:
        out = {"state": ex.state.value, "attempts": ex.attempts, "endpoint": str(ex.endpoint),
               "sequence": ex.sequence, "rtt_ms": None if ex.rtt is None else round(ex.rtt * 1000, 3)}
        if ex.reply is not None:
            out["reply"] = packet_json(ex.reply, args.lang)
        json.dump(out, sys.stdout, ensure_ascii=False, indent=2)
        print()
    else:
        print(_describe(ex, args.lang))
        if ex.reply is not None:
            for line in body_lines(ex.reply, args.lang):
                print("  " + line)
            for d in ex.reply.diagnostics:
                if d.code != "exec-code":
                    print("  " + str(d))
    return _exit_code(ex)


def cmd_poll(args: argparse.Namespace) -> int:
    command = REGISTRY.lookup(args.command)
    body = build_body(command, 0, args.set or [], args.from_json)
    if args.interval < MIN_PACING_MS:
        raise LocalProtocolError(f"--interval {args.interval} ms is below the controller's minimum "
                                 f"{MIN_PACING_MS} ms (spec §2)")
    fields = [f.strip() for f in args.fields.split(",")] if args.fields else None
    worst = 0
    t0 = time.monotonic()
    with BlockingClient(_profile(args), on_event=_verbose(args)) as client:
        try:
            for ex in client.poll(command, body, interval=args.interval / 1000.0, count=args.count,
                                  retries=_retries(args, command)):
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
                exec_txt = "" if pk.exec_code == 0 else f" exec=0x{pk.exec_code:02X} {pk.exec_meaning(args.lang)}"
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
    p.add_argument("--lang", choices=("en", "zh"), default="en")
    p.add_argument("-v", "--verbose", action="store_true", help="show every datagram in hex on stderr")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("send", help="one exchange with a controller; prints the parsed reply and RTT",
                       description="Exit codes: 0 answered with success, 3 no reply, 4 a failure exec code.")
    _common(p)
    p.set_defaults(func=cmd_send)
    p = sub.add_parser("poll", help="repeat an exchange; one line per reply")
    _common(p)
    p.add_argument("--interval", type=int, default=200, metavar="MS", help="between requests (default 200)")
    p.add_argument("--count", type=int, default=None, help="stop after N exchanges (default: until Ctrl+C)")
    p.add_argument("--fields", help="comma-separated field paths to show, e.g. x,y,task_status")
    p.set_defaults(func=cmd_poll)
