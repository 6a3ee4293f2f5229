"""`kctool --help` says a bare `kctool` opens the GUI, every option of every command has help
text, and `kctool --version` names kctool, PySide6/Qt and Python (issue 11 §1, §4)."""

from __future__ import annotations

import argparse
import platform

import pytest

from kctool import __version__
from kctool.cli import build_parser, main


def _parsers(parser: argparse.ArgumentParser, path: str = "kctool"):
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _parsers(sub, f"{path} {name}")


def test_help_says_a_bare_kctool_opens_the_gui(capsys):
    with pytest.raises(SystemExit) as done:
        main(["--help"])
    assert done.value.code == 0
    out = " ".join(capsys.readouterr().out.split())
    assert "A bare `kctool` (no command) opens the GUI workbench" in out and "--demo" in out


def test_every_option_of_every_command_has_help():
    missing = []
    for path, parser in _parsers(build_parser()):
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            if not action.help or action.help == argparse.SUPPRESS:
                missing.append(f"{path} {'/'.join(action.option_strings) or action.dest}")
    assert not missing, "options without help: " + ", ".join(missing)


def test_every_command_has_a_one_line_summary():
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    helps = {c.dest: c.help for c in sub._choices_actions}
    assert set(helps) == set(sub.choices) and all(helps.values()), helps


def test_version_names_kctool_pyside_qt_and_python(capsys):
    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    out = capsys.readouterr().out.strip()
    assert out.startswith(f"kctool {__version__}")
    assert "PySide6 6." in out and "(Qt 6." in out and f"Python {platform.python_version()}" in out
