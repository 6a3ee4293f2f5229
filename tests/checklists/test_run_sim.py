"""`kctool run` against the simulator over loopback UDP: examples pass, failures say expected/got."""

from __future__ import annotations

import socket
import threading
import time
import xml.etree.ElementTree as ET

import pytest

from kctool.checklists import Answer, ChecklistRun, StepState, load_checklist, loads_checklist
from kctool.checklists.blocking import BlockingRunner, gate_reason, is_loopback_target
from kctool.cli import main
from kctool.protocol import REGISTRY, decode
from kctool.session.events import DatagramSent
from kctool.session.profile import ConnectionProfile
from kctool.transport.blocking import BlockingClient


def run_cli(server, *args):
    host, port = server.addresses[0]
    return main(["run", *map(str, args), "--host", host, "--port", str(port)])


@pytest.fixture(autouse=True)
def engineer(monkeypatch):
    """Answers every terminal prompt: pass, with a comment (as `kctool run` asks them)."""
    answers = []

    def answer(prompt=""):
        answers.append(prompt)
        return "p" if "pass or fail" in prompt else "seen on site"
    monkeypatch.setattr("builtins.input", answer)
    return answers


@pytest.mark.parametrize("name", ["first-drive.yaml", "variables-check.yaml", "qr-task.yaml"])
def test_each_example_passes_against_the_simulator(sim_server, examples, tmp_path, capsys, name):
    junit, html = tmp_path / "out.xml", tmp_path / "out.html"
    assert run_cli(sim_server, examples / name, "--junit", junit, "--report", html) == 0
    out = capsys.readouterr().out
    steps = load_checklist(examples / name).steps
    assert out.count(" PASS ") == len(steps) and " FAIL " not in out
    suite = ET.parse(junit).getroot()
    assert suite.get("tests") == str(len(steps)) and suite.get("failures") == "0"
    assert all(tc.find("failure") is None for tc in suite.iter("testcase"))
    page = html.read_text(encoding="utf-8")
    assert "PASSED" in page and "89 dc 0d b1" in page  # the packets' hex (auth code first)


def test_first_drive_moves_the_simulated_vehicle_to_the_target(sim_server, examples, capsys):
    assert run_cli(sim_server, examples / "first-drive.yaml") == 0
    with sim_server.locked() as sim:
        v = sim.vehicles[0] if hasattr(sim, "vehicles") else sim.vehicle
        assert v.point_id == 2 and v.confirmed
    assert "saved final_x=10.0" in capsys.readouterr().out


def test_an_expectation_that_cannot_hold_fails_with_expected_and_got(sim_server, write, tmp_path, capsys):
    path = write("bad.yaml", "checklist: bad\nsteps:\n  - send: run_status\n    expect:\n"
                             "      battery: {gt: 1.5}\n      x: {approx: 99.0, tol: 0.05}\n  - wait: 0\n")
    junit = tmp_path / "bad.xml"
    assert run_cli(sim_server, path, "--junit", junit) == 1
    out = capsys.readouterr().out
    assert "1 FAIL" in out.replace("    ", " ") or " FAIL " in out
    assert "expected battery > 1.5, got 0.9" in out
    assert "expected x ≈ 99.0 ± 0.05, got 5" in out
    assert "FAILED: 1 passed, 1 failed" in out
    failure = ET.parse(junit).getroot().find("testcase/failure")
    assert failure is not None and "expected battery > 1.5" in failure.text


def test_a_poll_that_never_meets_until_times_out_cleanly(sim_server, write, capsys):
    path = write("poll.yaml", "checklist: p\nsteps:\n  - poll: run_status\n    every: 0.1\n    timeout: 0.6\n"
                              "    until: {task_status: 4}\n  - send: position\n")
    t0 = time.monotonic()
    assert run_cli(sim_server, path) == 1
    assert time.monotonic() - t0 < 3.0
    out = capsys.readouterr().out
    assert "timed out after 0.6 s" in out and "expected task_status == 4, got 0" in out
    assert out.count(" PASS ") == 1  # the step after the poll still ran


def test_an_invalid_file_exits_2_with_a_line_numbered_error(sim_server, write, capsys):
    path = write("typo.yaml", "checklist: t\nsteps:\n  - send: run_status\n    expct: {exec: 0}\n")
    assert run_cli(sim_server, path) == 2
    err = capsys.readouterr().err
    assert f"{path}:4: step 1: unknown key 'expct'; did you mean 'expect'?" in err
    assert "Traceback" not in err


def test_dry_run_prints_the_packets_and_sends_nothing(write, capsys):
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as listener:
        listener.bind(("127.0.0.1", 0))
        listener.settimeout(0.3)
        path = write("d.yaml", "checklist: d\nsteps:\n  - send: switch_mode\n    set: {mode: manual}\n")
        assert main(["run", str(path), "--dry-run", "--port", str(listener.getsockname()[1])]) == 0
        with pytest.raises(socket.timeout):
            listener.recvfrom(2048)
    out = capsys.readouterr().out
    assert "0x11" in out and "10 11 00 00 04 00 00 00 00 00 00 00" in out  # header tail + mode 0


def test_prompts_fail_under_non_interactive_and_ask_on_the_terminal(sim_server, write, tmp_path, engineer, capsys):
    path = write("q.yaml", "checklist: q\nsteps:\n  - prompt: Did the fork move up?\n")
    assert run_cli(sim_server, path, "--non-interactive") == 1
    assert "not answered: --non-interactive" in capsys.readouterr().out and not engineer
    report = tmp_path / "q.md"
    assert run_cli(sim_server, path, "--report", report) == 0
    assert "Did the fork move up?" in capsys.readouterr().out and len(engineer) == 2
    assert "Answer: **pass** — “seen on site”" in report.read_text(encoding="utf-8")


def test_a_prompt_reads_in_the_reports_as_it_was_asked(sim_server, write, tmp_path, engineer, capsys):
    """${…} filled in: on the terminal, in the hand-over report and in the HTML details."""
    path = write("q.yaml", "checklist: q\nsteps:\n  - send: run_status\n    save: {here: target_id}\n"
                           "  - prompt: Is the vehicle at point ${here} and ${to}?\n")
    report, html = tmp_path / "q.md", tmp_path / "q.html"
    assert run_cli(sim_server, path, "--var", "to=B7", "--report", report) == 0
    assert "Is the vehicle at point 0 and B7?" in capsys.readouterr().out and engineer
    md = report.read_text(encoding="utf-8")
    assert "Question: Is the vehicle at point 0 and B7?" in md  # (the step title stays the file's text)
    assert run_cli(sim_server, path, "--var", "to=B7", "--report", html) == 0
    assert "question: Is the vehicle at point 0 and B7?" in html.read_text(encoding="utf-8")


def test_variables_from_the_command_line_and_a_site_profile(sim_server, write, examples, capsys):
    profile = write("site.yaml", "name: AGV-07\nsite: Hall 3\nvariables: {target: '3'}\n")
    assert run_cli(sim_server, examples / "first-drive.yaml", "--profile", profile) == 0
    with sim_server.locked() as sim:
        v = sim.vehicles[0] if hasattr(sim, "vehicles") else sim.vehicle
        assert v.point_id == 3
    capsys.readouterr()
    assert run_cli(sim_server, examples / "first-drive.yaml", "--profile", profile, "--var", "target=2") == 0
    with sim_server.locked() as sim:  # --var beats the profile
        v = sim.vehicles[0] if hasattr(sim, "vehicles") else sim.vehicle
        assert v.point_id == 2


# -- arming and STOP -------------------------------------------------------------------------
def test_the_cli_arming_rule():
    nav = REGISTRY.get(0x16)
    assert is_loopback_target(ConnectionProfile.single("127.0.0.1"))
    assert not is_loopback_target(ConnectionProfile.single("192.168.100.178"))
    far = "192.168.100.178:17800"
    assert "needs --arm" in gate_reason(nav, {"operation": 0}, armed=False, exempt=False, target=far)
    assert gate_reason(nav, {"operation": 0}, armed=True, exempt=False, target=far) == ""
    assert gate_reason(nav, {"operation": 1}, armed=False, exempt=False, target=far) == ""  # a cancel
    assert gate_reason(REGISTRY.get(0x17), {}, armed=False, exempt=False, target=far) == ""


def test_an_unarmed_motion_step_on_a_non_simulator_target_is_refused_without_a_datagram(write):
    """A plain UDP listener (not the simulator) stands for a real vehicle: nothing reaches it."""
    cl = loads_checklist("checklist: m\nsteps:\n  - send: navigate\n    set: {operation: 0, point_id: '2'}\n"
                         "  - send: switch_mode\n    set: {mode: 1}\n")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as listener:
        listener.bind(("127.0.0.1", 0))
        listener.settimeout(0.5)
        with BlockingClient(ConnectionProfile.single(*listener.getsockname(), timeout_ms=200)) as client:
            run = ChecklistRun(cl)
            report = BlockingRunner(client, run, ask=lambda op: Answer(False), exempt=False).execute()
            assert client.session.pending == 0
        with pytest.raises(socket.timeout):
            listener.recvfrom(2048)
    assert [r.state for r in report.results] == [StepState.FAILED, StepState.FAILED]
    assert report.results[0].message.startswith("refused: disarmed: 0x16 navigation control moves the vehicle")
    assert "writes the vehicle's state" in report.results[1].message
    assert report.results[0].packets == []


def test_stop_during_a_running_drive_aborts_within_one_pacing_interval(write):
    from kctool.sim import SimConfig, SimServer

    text = ("checklist: long drive\nsteps:\n  - send: navigate\n    set: {operation: 0, point_id: '11'}\n"
            "  - poll: nav_status\n    every: 0.5\n    timeout: 60\n    until: {status: 4}\n  - send: position\n")
    with SimServer(SimConfig(ready=True, seed=1), ports=[0]) as server:  # real time: 50 m at 0.5 m/s
        profile = ConnectionProfile.single(*server.addresses[0], pacing_ms=100)
        sent: list[tuple[float, bytes]] = []
        with BlockingClient(profile) as client:
            client.on_event = lambda ev: sent.append((client.clock(), ev.data)) if isinstance(ev, DatagramSent) else None
            polling = threading.Event()
            run = ChecklistRun(loads_checklist(text),
                               listener=lambda i, r: polling.set() if i == 1 and r.state is StepState.RUNNING else None)
            runner = BlockingRunner(client, run, ask=lambda op: Answer(False))
            done: list = []
            worker = threading.Thread(target=lambda: done.append(runner.execute()), daemon=True)
            worker.start()
            assert polling.wait(5.0)
            time.sleep(0.7)  # between two polls: the vehicle is driving
            runner.stop("STOP pressed")
            worker.join(5.0)
            assert done, "the run ended"
        report = done[0]
        cancels = [(t, d) for t, d in sent if decode(d).header["command"] == 0x16 and decode(d).body["operation"] == 1]
        assert cancels, "STOP sent the laser cancel (0x16 operation 1)"
        assert cancels[0][0] - runner.stop_requested_at <= profile.pacing_ms / 1000.0
        assert [r.state for r in report.results] == [StepState.PASSED, StepState.FAILED, StepState.SKIPPED]
        assert report.results[1].message == "aborted: STOP pressed"
        assert report.info.aborted == "STOP pressed" and report.info.stop_packets
        assert runner.stop_exchanges[0].reply.exec_code == 0
        with server.locked() as sim:
            v = sim.vehicles[0] if hasattr(sim, "vehicles") else sim.vehicle
            assert v.point_id != 11


def test_ctrl_c_is_stop_the_cancel_goes_out_and_the_rest_is_skipped(write):
    from kctool.sim import SimConfig, SimServer

    cl = loads_checklist("checklist: c\nsteps:\n  - send: navigate\n    set: {operation: 0, point_id: '11'}\n"
                         "  - prompt: Is the vehicle moving?\n  - send: position\n")

    def ctrl_c(_op):
        raise KeyboardInterrupt

    with SimServer(SimConfig(ready=True, seed=1), ports=[0]) as server:
        with BlockingClient(ConnectionProfile.single(*server.addresses[0])) as client:
            runner = BlockingRunner(client, ChecklistRun(cl), ask=ctrl_c)
            report = runner.execute()
        assert [r.state for r in report.results] == [StepState.PASSED, StepState.FAILED, StepState.SKIPPED]
        assert report.info.aborted == "interrupted (Ctrl+C)"
        assert [(ex.command.code, ex.body) for ex in runner.stop_exchanges] == [(0x16, {"operation": 1})]
        assert runner.stop_exchanges[0].reply.exec_code == 0
        with server.locked() as sim:
            v = sim.vehicles[0] if hasattr(sim, "vehicles") else sim.vehicle
            assert v.task is None or not v.task.active


def test_preset_steps_send_saved_presets_and_task_presets(sim_server, write, tmp_path, capsys):
    import json

    from kctool.presets import PresetStore
    from kctool.resources import resource_path

    store = PresetStore(tmp_path / "presets")
    store.create("Hall 3", "manual", REGISTRY.get(0x11), {"mode": 0})
    store.create("Hall 3", "automatic", REGISTRY.get(0x11), {"mode": 1})
    task = json.loads(resource_path("checklists", "qr-task.json").read_text(encoding="utf-8"))
    store.create_task("Hall 3", "two tags", task)
    path = write("p.yaml", "checklist: presets\nsteps:\n  - preset: Hall 3/manual\n  - send: run_status\n"
                           "    expect: {mode: 0}\n  - preset: Hall 3/automatic\n  - preset: Hall 3/two tags\n"
                           "  - send: qr_control\n    set: {control: 3}\n  - poll: qr_status\n    every: 0.2\n"
                           "    timeout: 20\n    until: {run_status: 0, last_tag_id: 1003}\n")
    assert run_cli(sim_server, path, "--presets", tmp_path / "presets") == 0
    out = capsys.readouterr().out
    assert out.count(" PASS ") == 6


def test_included_checklists_run_in_place_with_their_variables(sim_server, write, capsys):
    write("read.yaml", "checklist: read one\nsteps:\n  - send: read_variable\n    set: {name: '${var}'}\n"
                       "    save: {raw: value}\n")
    path = write("outer.yaml", "checklist: outer\nsteps:\n  - include: read.yaml\n    variables: {var: QR_ID}\n"
                               "  - send: write_variable\n    set: {name: Counter, value: '${raw}'}\n")
    assert run_cli(sim_server, path) == 0
    out = capsys.readouterr().out
    assert "1.1 PASS" in out and "read one › send 0x01 read variable" in out and "2 PASS" in out


def test_a_saved_value_that_does_not_fit_fails_its_step_not_the_run(sim_server, write, capsys):
    path = write("v.yaml", "checklist: v\nsteps:\n  - send: run_status\n    save: {name: map_name}\n"
                           "  - send: relocate\n    set: {x: '${name}'}\n  - send: position\n")
    assert run_cli(sim_server, path) == 1
    out = capsys.readouterr().out
    assert "2 FAIL" in " ".join(out.split()) and "3 PASS" in " ".join(out.split())
    assert "demo-warehouse" in out  # the value that did not fit, named by the codec


def test_packaged_examples_by_name_and_by_the_readme_path(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no resources/ here: the README's path falls back to the package
    assert main(["run", "demo:qr-task", "--dry-run"]) == 0
    assert "QR task upload and status" in capsys.readouterr().out
    assert main(["run", "resources/checklists/first-drive.yaml", "--dry-run"]) == 0
    captured = capsys.readouterr()
    assert "First drive: 10 step(s)" in captured.out and "using the packaged example" in captured.err
    assert main(["run", "demo:nope"]) == 2
    assert "known: demo:first-drive, demo:qr-task, demo:variables-check" in capsys.readouterr().err


def test_task_steps_upload_dispatch_orders_too(sim_server, write, tmp_path, capsys):
    """A saved kctool-order file goes out as 0xAE; the simulator drives it (0xAF until idle)."""
    from kctool.maps import load_map
    from kctool.resources import resource_path
    from kctool.tasks import OrderBuilder
    from kctool.tasks.jsonfile import dumps_order

    site = load_map(resource_path("maps", "demo-warehouse.xmap"))
    (tmp_path / "order.json").write_text(dumps_order(OrderBuilder(site).new_order([1, 2])), encoding="utf-8")
    path = write("o.yaml", "checklist: o\nsteps:\n  - send: switch_mode\n    set: {mode: manual}\n"
                           "  - send: relocate\n    set: {x: 5, y: 0, angle: 0}\n"
                           "  - poll: run_status\n    every: 0.1\n    until: {localisation_state: 3}\n"
                           "  - send: confirm_position\n  - send: switch_mode\n    set: {mode: automatic}\n"
                           "  - task: order.json\n"
                           "  - poll: agv_status\n    every: 0.2\n    timeout: 20\n    until: {location.last_point_id: 2, running.agv_state: 0}\n")
    assert run_cli(sim_server, path) == 0
    assert "6 PASS" in " ".join(capsys.readouterr().out.split())


def test_conditions_may_use_values_saved_earlier_in_the_run(sim_server, write, capsys):
    path = write("s.yaml", "checklist: s\nsteps:\n  - send: position\n    save: {px: x, here: point_id}\n"
                           "  - send: run_status\n    expect: {x: {approx: '${px}', tol: 0.001}}\n"
                           "  - poll: position\n    timeout: 1\n    until: {point_id: '${here}'}\n"
                           "  - send: run_status\n    expect: {x: {gt: '${px}'}}\n")
    assert run_cli(sim_server, path) == 1
    out = capsys.readouterr().out
    assert " ".join(out.split()).count("PASS") == 3
    assert "expected x > 5.0, got 5" in out  # the saved value, put in when the step ran
