"""`kctool sim`: run the built-in controller simulator on UDP, with a control prompt."""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading
import time

from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import SPEC_AUTH_CODE


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "sim", help="run the built-in vehicle controller simulator",
        description="Simulate MRC vehicle controllers speaking UDP 2.0 (every command, on every port). "
                    "Type 'help' at the prompt for runtime controls (faults, block, battery …).")
    p.add_argument("--bind", default="127.0.0.1", metavar="HOST", help="address to listen on (default 127.0.0.1)")
    p.add_argument("--port", type=int, action="append", metavar="PORT",
                   help="UDP port; repeat for several (default 17800 and 17804; 0 = any free port)")
    p.add_argument("--auth", metavar="HEX", help="16-byte authorisation code as 32 hex digits "
                                                 "(default: the spec's example code)")
    p.add_argument("--accept-any-auth", action="store_true",
                   help="answer requests whatever authorisation code they carry (replies repeat it); "
                        "the codes seen are reported by 'status' and logged")
    p.add_argument("--map", metavar="FILE", help="site map .xmap (default: the bundled demo warehouse)")
    p.add_argument("--variables", metavar="FILE",
                   help="variable table, JSON or CSV (name,type,size,value; see docs/simulator.md and the "
                        "sample kctool/resources/sim/field-variables.csv; default: the bundled variables.json)")
    p.add_argument("--time-scale", type=float, default=1.0, metavar="F",
                   help="simulated seconds per real second (motion, battery, actions)")
    p.add_argument("--robots", type=int, default=1, metavar="N",
                   help="run N vehicles; vehicle i listens on each port + 10 × (i − 1)")
    p.add_argument("--start", type=int, metavar="POINT", help="start point id (first vehicle)")
    p.add_argument("--ready", action="store_true",
                   help="start in automatic mode with the position confirmed (a real vehicle starts manual)")
    p.add_argument("--battery", type=float, default=0.9, metavar="LEVEL", help="initial battery level 0..1")
    p.add_argument("--seed", type=int, help="random seed for the faults (reproducible runs)")
    f = p.add_argument_group("faults (change them at run time at the prompt)")
    f.add_argument("--drop", type=float, default=0.0, metavar="PCT", help="drop this percentage of replies")
    f.add_argument("--delay", type=float, default=0.0, metavar="MS", help="delay every reply")
    f.add_argument("--jitter", type=float, default=0.0, metavar="MS", help="add up to this much random delay")
    f.add_argument("--duplicate", type=float, default=0.0, metavar="PCT", help="send this percentage twice")
    f.add_argument("--reorder", type=float, default=0.0, metavar="PCT", help="hold back this percentage by one reply")
    f.add_argument("--corrupt", type=float, default=0.0, metavar="PCT", help="flip a bit in this percentage")
    f.add_argument("--big-endian-length", action="store_true",
                   help="write the reply data_length big-endian, as the spec's examples do")
    p.add_argument("--no-prompt", action="store_true", help="do not read control commands from stdin")
    p.add_argument("-v", "--verbose", action="count", default=0, help="log requests (-vv: everything)")
    p.set_defaults(func=run)


def parse_auth(text: str | None) -> bytes:
    if text is None:
        return SPEC_AUTH_CODE
    clean = text.replace(" ", "").replace(":", "").replace("-", "")
    if clean.lower().startswith("0x"):
        clean = clean[2:]
    try:
        code = bytes.fromhex(clean)
    except ValueError:
        raise LocalProtocolError(f"--auth: {text!r} is not hex") from None
    if len(code) != 16:
        raise LocalProtocolError(f"--auth: the code is 16 bytes (32 hex digits), got {len(code)}")
    return code


def _config(args: argparse.Namespace):
    from kctool.sim import FaultConfig, SimConfig

    if args.time_scale <= 0:
        raise LocalProtocolError("--time-scale must be positive")
    if not 1 <= args.robots <= 100:
        raise LocalProtocolError("--robots must be 1..100")
    faults = FaultConfig(drop=args.drop, delay_ms=args.delay, jitter_ms=args.jitter, duplicate=args.duplicate,
                         reorder=args.reorder, corrupt=args.corrupt, big_endian_length=args.big_endian_length)
    return SimConfig(auth_code=parse_auth(args.auth), accept_any_auth=args.accept_any_auth,
                     map_path=args.map, variables_path=args.variables,
                     start_point=args.start, time_scale=args.time_scale, ready=args.ready, battery=args.battery,
                     faults=faults, seed=args.seed)


def _banner(server) -> str:
    sim = server.sim
    where = ", ".join(f"{h}:{p}" for h, p in server.addresses)
    v = sim.vehicle
    state = "relocated, confirmed, automatic" if sim.vehicle.confirmed else "manual, position not confirmed"
    return (f"{sim.config.name}: UDP 2.0 simulator on {where} — every command on every port; "
            f"map {sim.site.name!r} ({len(sim.site.site.points)} points), start point {v.point_id or '-'} "
            f"({v.pose.x:.2f}, {v.pose.y:.2f}), {state}; "
            f"auth {'any (--accept-any-auth)' if sim.config.accept_any_auth else sim.config.auth_code.hex()}; "
            f"time scale {sim.config.time_scale:g}; faults {sim.faults.config.describe()}")


def _prompt(servers) -> None:
    """Control commands from stdin: 'CMD', '@N CMD' for vehicle N, '@all CMD'."""
    interactive = sys.stdin.isatty()
    print("type 'help' for controls, Ctrl+C to stop" + (" ('@2 drop 50' targets vehicle 2)" if len(servers) > 1
                                                        else ""), flush=True)
    while True:
        if interactive:
            print("sim> ", end="", flush=True)
        line = sys.stdin.readline()
        if not line:
            while True:  # stdin closed: keep serving until interrupted
                time.sleep(3600)
        line = line.strip()
        targets = servers[:1]
        if line.startswith("@"):
            head, _, line = line.partition(" ")
            if head == "@all":
                targets = servers
            else:
                try:
                    targets = [servers[int(head[1:]) - 1]]
                except (ValueError, IndexError):
                    print(f"no vehicle {head[1:]!r}; there are {len(servers)}", flush=True)
                    continue
        for s in targets:
            try:
                answer = s.control(line)
            except KctoolError as exc:
                answer = f"error: {exc}"
            if answer:
                prefix = f"{s.sim.config.name}: " if len(servers) > 1 else ""
                print(prefix + answer, flush=True)


def _interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    from kctool.sim import SimServer, start_fleet

    logging.basicConfig(level=logging.WARNING - 10 * min(args.verbose, 2),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    config = _config(args)
    ports = args.port or [17800, 17804]
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _interrupt)  # `kill` stops as cleanly as Ctrl+C
    if args.robots == 1:
        servers = [SimServer(config, host=args.bind, ports=ports).start()]
    else:
        servers = start_fleet(args.robots, config, host=args.bind, ports=ports)
    try:
        for s in servers:
            print(_banner(s), flush=True)
        if args.no_prompt:
            while True:
                time.sleep(3600)
        _prompt(servers)
    except KeyboardInterrupt:
        pass
    finally:
        for s in servers:
            s.stop()
    print("simulator stopped", flush=True)
    return 0


__all__ = ["parse_auth", "register", "run"]
