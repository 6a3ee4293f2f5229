"""`kctool sim`: run the built-in controller simulator on UDP, with a control prompt."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import stat
import sys
import threading
import time

from kctool.errors import KctoolError, LocalProtocolError
from kctool.protocol import SPEC_AUTH_CODE
from kctool.resources import DEMO_SCHEME, demo_map_path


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
    p.add_argument("--map", metavar="FILE", help="site map .xmap, or demo:NAME for a bundled one "
                                                 "(default: demo:warehouse)")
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
    p.add_argument("--no-prompt", action="store_true",
                   help="do not read control commands from stdin (automatic when stdin is closed, "
                        "/dev/null or a terminal of a background job)")
    p.add_argument("-v", "--verbose", action="count", default=0,
                   help="log every accepted request and the exec code of every reply on stderr "
                        "(-vv: also ignored datagrams and debug detail)")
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
    map_path = args.map
    if map_path and map_path.startswith(DEMO_SCHEME):
        try:
            map_path = str(demo_map_path(map_path))
        except KeyError as exc:
            raise LocalProtocolError(f"--map: {exc.args[0]}") from None
    return SimConfig(auth_code=parse_auth(args.auth), accept_any_auth=args.accept_any_auth,
                     map_path=map_path, variables_path=args.variables,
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


def stdin_mode() -> str:
    """How the control prompt may use stdin: "terminal" (a terminal this process owns),
    "script" (a pipe or file: commands without a prompt), "background" (a terminal owned by
    another process group: reading would stop us with SIGTTIN) or "none" (closed, /dev/null)."""
    stream = sys.stdin
    if stream is None:
        return "none"
    try:
        fd = stream.fileno()
    except (OSError, ValueError, AttributeError):
        return "script"  # a replaced stream (tests): read it
    try:
        if os.isatty(fd):
            if hasattr(os, "tcgetpgrp") and os.tcgetpgrp(fd) != os.getpgrp():
                return "background"
            return "terminal"
        mode = os.fstat(fd).st_mode
    except OSError:
        return "none"
    if stat.S_ISCHR(mode):  # /dev/null and other devices: nothing will ever come
        return "none"
    return "script"


NO_PROMPT_REASONS = {
    "background": "stdin is a terminal of another process group (started in the background)",
    "none": "stdin is closed or not a terminal",
    "option": "--no-prompt",
}


def _no_prompt_note(reason: str) -> str:
    return (f"no control prompt: {NO_PROMPT_REASONS[reason]}; serving until Ctrl+C, "
            f"kill -INT {os.getpid()} or kill {os.getpid()}")


def _read_line(mode: str) -> str | None:
    """One control line; None when stdin cannot be read any more (closed, or we went to the
    background: SIGTTIN is ignored, so a background read fails with EIO instead of stopping us)."""
    if mode == "terminal":
        print("sim> ", end="", flush=True)
    try:
        line = sys.stdin.readline()
    except OSError:
        print("\n" + _no_prompt_note("background"), flush=True)
        return None
    if not line:
        print(f"stdin closed: no more control commands; serving until Ctrl+C or kill -INT {os.getpid()}",
              flush=True)
        return None
    return line


def _prompt(servers, mode: str) -> None:
    """Control commands from stdin: 'CMD', '@N CMD' for vehicle N, '@all CMD'."""
    if mode == "terminal":
        print("type 'help' for controls, Ctrl+C to stop" + (" ('@2 drop 50' targets vehicle 2)"
                                                            if len(servers) > 1 else ""), flush=True)
    else:
        print("reading control commands from stdin (not a terminal: no prompt); Ctrl+C or "
              f"kill -INT {os.getpid()} stops", flush=True)
    while True:
        line = _read_line(mode)
        if line is None:
            _serve_forever()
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


def _serve_forever() -> None:
    while True:  # the servers run in their own threads; this thread waits for a signal
        time.sleep(3600)


def _install_signals() -> dict:
    """Ctrl+C (SIGINT) and `kill` (SIGTERM) stop cleanly — also in a process started with SIGINT
    ignored (nohup, CI runners, `cmd &` in a script), where Python leaves SIGINT ignored.
    Returns the previous handlers (restored when the simulator stops)."""
    if threading.current_thread() is not threading.main_thread():
        return {}
    wanted = {signal.SIGINT: _interrupt, signal.SIGTERM: _interrupt}
    if hasattr(signal, "SIGTTIN"):
        wanted[signal.SIGTTIN] = signal.SIG_IGN  # a background read fails instead of stopping us
    return {sig: signal.signal(sig, handler) for sig, handler in wanted.items()}


def _restore_signals(previous: dict) -> None:
    for sig, handler in previous.items():
        signal.signal(sig, handler if handler is not None else signal.SIG_DFL)


def run(args: argparse.Namespace) -> int:
    from kctool.sim import SimServer, start_fleet
    from kctool.sim.server import DEFAULT_PORTS
    from kctool.support.logs import setup_logging

    setup_logging(console_level=logging.WARNING - 10 * min(args.verbose, 2))
    config = _config(args)
    ports = args.port or list(DEFAULT_PORTS)
    if args.robots == 1:
        servers = [SimServer(config, host=args.bind, ports=ports).start()]
    else:
        servers = start_fleet(args.robots, config, host=args.bind, ports=ports)
    previous = _install_signals()
    try:
        for s in servers:
            print(_banner(s), flush=True)
        mode = "option" if args.no_prompt else stdin_mode()
        if mode in ("terminal", "script"):
            _prompt(servers, mode)
        else:
            print(_no_prompt_note(mode), flush=True)
            _serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        for s in servers:
            s.stop()
        _restore_signals(previous)
    print("simulator stopped", flush=True)
    return 0


__all__ = ["parse_auth", "register", "run"]
