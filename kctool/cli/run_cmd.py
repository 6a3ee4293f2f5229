"""`kctool run CHECKLIST.yaml`: run a commissioning checklist against a controller or the simulator.

Exit codes: 0 every step passed, 1 a step failed (or the run was stopped), 2 the file is invalid
(each problem with file, line and field). See docs/checklists.md.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from kctool.errors import InputFileError, LocalProtocolError

EXIT_FAILED = 1


def register(sub: argparse._SubParsersAction) -> None:
    from kctool.session.profile import DEFAULT_PORT, MAX_PACING_MS, MIN_PACING_MS

    p = sub.add_parser("run", help="run a commissioning checklist (YAML); per-step pass/fail, JUnit and reports",
                       description="Run a checklist's steps in order against a controller (default: the simulator "
                                   "on 127.0.0.1). Exit codes: 0 every step passed, 1 a step failed, 2 the file "
                                   "is invalid. Commands that move the vehicle or write its state need --arm "
                                   "unless the target is a loopback address (the simulator).")
    p.add_argument("checklist", help="the checklist file (.yaml), or a packaged example: demo:first-drive, "
                                     "demo:variables-check, demo:qr-task")
    p.add_argument("--host", help="controller address (default 127.0.0.1, or the site profile's)")
    p.add_argument("--port", type=int, default=None, help=f"UDP port (default {DEFAULT_PORT})")
    p.add_argument("--profile", metavar="FILE",
                   help="site profile (YAML/JSON): name, site, vehicle, endpoints, auth_code, pacing_ms, variables")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="set a ${variable} (repeatable; beats the profile and the file)")
    p.add_argument("--arm", action="store_true",
                   help="allow commands that move the vehicle or write its state on a non-loopback target")
    p.add_argument("--junit", metavar="OUT.xml", help="write a JUnit XML result (one test case per step)")
    p.add_argument("--report", metavar="OUT.html", help="write the hand-over report (.html, or .md for Markdown)")
    p.add_argument("--pcap", metavar="OUT.pcapng", help="write every datagram of the run to a capture file")
    p.add_argument("--dry-run", action="store_true", help="check the file and print the packets it would send")
    p.add_argument("--non-interactive", action="store_true", help="prompt steps fail instead of asking")
    p.add_argument("--from-step", type=int, default=1, metavar="N", help="start at step N (default 1)")
    p.add_argument("--presets", metavar="DIR", help="preset folder for preset steps (default: the user's presets)")
    p.add_argument("--auth", help="authorisation code, 16 bytes hex (default: the spec's example code)")
    p.add_argument("--timeout", type=int, default=None, metavar="MS", help="reply timeout per attempt (default 1000)")
    p.add_argument("--pacing", type=int, default=None, metavar="MS",
                   help=f"minimum gap between requests, {MIN_PACING_MS}-{MAX_PACING_MS} (default 100)")
    p.add_argument("--operator", default="", help="the engineer's name, for the report")
    p.set_defaults(func=cmd_run)


# -- site profile --------------------------------------------------------------------------------
def read_profile(path: str) -> dict[str, Any]:
    from kctool.checklists.yamlsrc import YamlSyntaxError, load_yaml

    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputFileError(f"cannot read the site profile: {exc.strerror or exc}", path=path) from None
    try:
        doc = load_yaml(text)
    except YamlSyntaxError as exc:
        raise InputFileError(str(exc), path=path, line=exc.line) from None
    if not isinstance(doc, dict):
        raise InputFileError("a site profile is a mapping (name, site, endpoints, variables …)", path=path)
    return dict(doc)


def build_profile(args: argparse.Namespace, site: dict[str, Any]):
    from kctool.cli.sim_cmd import parse_auth
    from kctool.session.profile import DEFAULT_PORT, ConnectionProfile

    conn = {k: v for k, v in site.items() if k in ("name", "site", "auth_code", "endpoints", "pacing_ms",
                                                   "timeout_ms", "read_retries", "bind_address")}
    if args.host or args.port or not conn.get("endpoints"):
        conn["endpoints"] = {"variables": f"{args.host or site.get('host', '127.0.0.1')}:{args.port or DEFAULT_PORT}"}
    if args.auth:
        conn["auth_code"] = parse_auth(args.auth).hex()
    if args.pacing is not None:
        conn["pacing_ms"] = args.pacing
    if args.timeout is not None:
        conn["timeout_ms"] = args.timeout
    return ConnectionProfile.from_dict(conn)


# -- the command ---------------------------------------------------------------------------------
def cmd_run(args: argparse.Namespace) -> int:
    from kctool.checklists import load_checklist
    from kctool.checklists.variables import parse_var

    site = read_profile(args.profile) if args.profile else {}
    given: dict[str, Any] = dict(site.get("variables") or {})
    for text in args.var:
        name, value = parse_var(text)
        given[name] = value
    presets = _presets(args)
    checklist = load_checklist(checklist_path(args.checklist), variables=given, presets=presets)
    if not 1 <= args.from_step <= len(checklist.steps):
        raise LocalProtocolError(f"--from-step {args.from_step}: the checklist has steps 1..{len(checklist.steps)}")
    profile = build_profile(args, site)
    if args.dry_run:
        return dry_run(checklist, profile)
    return _run(args, checklist, profile, site, presets)


def checklist_path(text: str) -> Path:
    """The file for a CHECKLIST argument: a path, or a packaged example — ``demo:first-drive``, or
    a path that does not exist whose file name is an example's (``resources/checklists/first-drive.yaml``
    as the README of a checkout names it)."""
    from kctool.resources import DEMO_SCHEME, resource_path

    folder = resource_path("checklists")
    if text.startswith(DEMO_SCHEME):
        name = text[len(DEMO_SCHEME):]
        path = folder / (name if name.endswith((".yaml", ".yml")) else name + ".yaml")
        if "/" in name or "\\" in name or not path.is_file():
            known = ", ".join(DEMO_SCHEME + p.stem for p in sorted(folder.glob("*.yaml")))
            raise InputFileError(f"no packaged checklist {text!r} (known: {known})")
        return path
    path = Path(text)
    packaged = folder / path.name
    if not path.exists() and path.suffix in (".yaml", ".yml") and packaged.is_file():
        print(f"{text} not found; using the packaged example {packaged}", file=sys.stderr)
        return packaged
    return path


def _presets(args: argparse.Namespace):
    from kctool.presets import PresetStore

    if args.presets:
        return PresetStore(args.presets)
    try:
        return PresetStore()
    except OSError:
        return None


def _run(args, checklist, profile, site: dict, presets) -> int:
    from kctool.checklists import ChecklistRun, RunInfo
    from kctool.checklists.blocking import BlockingRunner, is_loopback_target
    from kctool.checklists.report import write_junit, write_report
    from kctool.transport.blocking import BlockingClient

    target = ", ".join(sorted({str(ep) for ep in profile.endpoints.values()}))
    info = RunInfo(vehicle=str(site.get("vehicle") or checklist.vehicle), site=str(site.get("site") or checklist.site),
                   profile=profile.name if args.profile else "command line", target=target, operator=args.operator)
    run = ChecklistRun(checklist, info=info, presets=presets, listener=_printer(checklist))
    exempt = is_loopback_target(profile)
    print(f"{checklist.title}: {len(checklist.steps)} step(s) against {target}"
          + ("" if exempt or args.arm else " (disarmed: motion and write steps will be refused; --arm allows them)"),
          flush=True)
    capture = _open_capture(args.pcap)
    try:
        with BlockingClient(profile) as client:
            if capture is not None:
                client.on_event = _capture_hook(capture, _local_address(client))
            runner = BlockingRunner(client, run, ask=_terminal_ask(args.non_interactive), armed=args.arm,
                                    exempt=exempt)
            report = runner.execute(args.from_step - 1)
            if runner.stop_exchanges:
                print("STOP sent: " + ", ".join(f"{ex.command.hex} ({ex.state.value})" for ex in runner.stop_exchanges))
    finally:
        if capture is not None:
            capture.close()
    s = report.summary
    print(f"{'PASSED' if s.ok else 'FAILED'}: {s.passed} passed, {s.failed} failed, {s.skipped} skipped"
          + (f", {s.pending} not run" if s.pending else ""))
    for path, write in ((args.junit, write_junit), (args.report, write_report)):
        if not path:
            continue
        try:
            write(report, path)
        except OSError as exc:
            raise InputFileError(f"cannot write it: {exc.strerror or exc}", path=path) from None
        print(f"{'JUnit' if write is write_junit else 'report'}: {path}")
    if args.pcap:
        print(f"capture: {args.pcap}")
    return 0 if s.ok else EXIT_FAILED


def _printer(checklist):
    from kctool.checklists.results import StepState

    marks = {StepState.PASSED: "PASS", StepState.FAILED: "FAIL", StepState.SKIPPED: "SKIP"}

    live = sys.stdout.isatty()

    def show(index: int, r) -> None:
        if r.state is StepState.RUNNING and live:  # a drive can take minutes: say what runs
            print(f"{r.step.number:>5} …{'':12}{r.step.title}", end="\r", flush=True)
            return
        if r.state not in marks:
            return
        print(f"{r.step.number:>5} {marks[r.state]} {r.elapsed:7.2f} s  {r.step.title}", flush=True)
        if r.state is StepState.FAILED:
            if r.message and not r.message.startswith("expected "):
                print(f"{'':13}{r.message}")
            for c in r.failed_checks:
                print(f"{'':13}expected {c.expected}, got {c.got_text}")
        elif r.state is StepState.PASSED and r.saved:
            print(f"{'':13}saved " + ", ".join(f"{k}={v!r}" for k, v in r.saved.items()))
    return show


def _terminal_ask(non_interactive: bool):
    from kctool.checklists.results import Answer

    def ask(op) -> Answer:
        if non_interactive:
            return Answer(False, "not answered: --non-interactive")
        print(f"\r      ? {op.text}", flush=True)
        try:
            while True:
                verdict = input("        pass or fail [p/f]: ").strip().lower()
                if verdict in ("p", "pass", "y", "yes", "f", "fail", "n", "no"):
                    break
            comment = input("        comment: ").strip()
        except EOFError:
            return Answer(False, "no answer (end of input)")
        return Answer(verdict in ("p", "pass", "y", "yes"), comment)
    return ask


def _open_capture(path: str | None):
    if not path:
        return None
    from kctool.capture import open_writer

    return open_writer(path)


def _local_address(client) -> tuple[str, int]:
    """Our end of the exchanges as the capture shows it (an unbound socket says 0.0.0.0)."""
    host, port = client.local_address[:2]
    if host in ("0.0.0.0", "::"):
        host = client.profile.bind_address or "127.0.0.1"
    return host, port


def _capture_hook(writer, local: tuple[str, int]):
    from kctool.session.events import DatagramReceived, DatagramSent

    def on_event(ev: Any) -> None:
        if isinstance(ev, DatagramSent):
            writer.write(time.time(), local, ev.addr, ev.data, _summary(ev.data))
        elif isinstance(ev, DatagramReceived):
            writer.write(time.time(), ev.addr, local, ev.data, ev.packet.summary())
    return on_event


def _summary(data: bytes) -> str:
    from kctool.protocol import decode

    return decode(data).summary()


# -- dry run -------------------------------------------------------------------------------------
def dry_run(checklist, profile) -> int:
    """Print every step and the datagrams it would send (variables saved at run time left open)."""
    from kctool.checklists.tasks import load_task_packets
    from kctool.checklists.variables import names_in, request_body, substitute
    from kctool.protocol import encode_request

    seq = 1
    known = dict(checklist.variables)
    print(f"{checklist.title}: {len(checklist.steps)} step(s), dry run (nothing is sent)")
    for s in checklist.steps:
        print(f"{s.number:>5} {s.kind:<7} {s.title}")
        if s.kind in ("send", "poll"):
            open_vars = sorted({v for v in names_in(s.set) if v not in known} | set())
            if open_vars:
                print(f"{'':13}values saved at run time: {', '.join(open_vars)}")
            else:
                body = request_body(s.command, substitute(s.set, {**known, **s.scope}))
                data = encode_request(s.command, body, sequence=seq, auth_code=profile.auth_code)
                print(f"{'':13}{s.command.hex} → {profile.endpoint_for(s.command)}  {json.dumps(_jsonable(body))}")
                print(f"{'':13}{data.hex(' ')}")
            seq += 1
            for c in s.until or s.expect:
                print(f"{'':13}{'until' if s.until else 'expect'} {c.describe()}")
        elif s.kind == "task" and s.task_path is not None:
            cmd, packets = load_task_packets(s.task_path)
            for i, body in enumerate(packets):
                data = encode_request(cmd, body, sequence=seq, auth_code=profile.auth_code)
                print(f"{'':13}{cmd.hex} packet {i + 1}/{len(packets)}: {data.hex(' ')}")
                seq += 1
        elif s.kind == "prompt":
            print(f"{'':13}asks: {s.text}")
        for var in s.save:
            known.setdefault(var, f"${{{var}}}")
    return 0


def _jsonable(v: Any) -> Any:
    if isinstance(v, (bytes, bytearray)):
        return bytes(v).hex(" ")
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_jsonable(x) for x in v]
    return v
