"""The import contracts in pyproject.toml hold: only kctool.ui imports Qt."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def test_import_contracts_hold():
    exe = shutil.which("lint-imports") or str(Path(sys.executable).parent / "lint-imports")
    if not Path(exe).exists():
        pytest.fail("lint-imports (import-linter) is not installed; install the test extra")
    r = subprocess.run([exe], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_contract_alone_fails_on_an_indirect_qt_import(tmp_path):
    """A Qt-free package reaching Qt through another module (here kctool.tasks → kctool.ui.i18n
    → PySide6) breaks the contract; no runtime import test is needed to notice."""
    exe = shutil.which("lint-imports") or str(Path(sys.executable).parent / "lint-imports")
    shutil.copytree(REPO / "kctool", tmp_path / "kctool",
                    ignore=shutil.ignore_patterns("__pycache__", "resources"))
    shutil.copy(REPO / "pyproject.toml", tmp_path / "pyproject.toml")
    (tmp_path / "kctool" / "tasks" / "probe.py").write_text(
        "def language():\n    from kctool.ui import i18n  # Qt, one module away\n\n    return i18n.lang()\n",
        encoding="utf-8")
    env = {"PYTHONPATH": str(tmp_path), "PATH": str(Path(sys.executable).parent) + ":/usr/bin:/bin",
           "HOME": str(tmp_path)}
    r = subprocess.run([exe], cwd=tmp_path, capture_output=True, text=True, timeout=180, env=env)
    assert r.returncode != 0, r.stdout
    assert "kctool.tasks is not allowed to import PySide6" in r.stdout
    assert "kctool.tasks.probe -> kctool.ui.i18n" in r.stdout


def _cycles(graph, modules) -> list[list[str]]:  # noqa: ANN001
    """Strongly connected groups of more than one module (Tarjan), among `modules`."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.find_modules_directly_imported_by(v):
            if w not in modules:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for m in sorted(modules):
        if m not in index:
            visit(m)
    return out


@pytest.mark.parametrize("package", ["kctool.tasks", "kctool.presets", "kctool.maps", "kctool.protocol.commands",
                                     "kctool.sim", "kctool.session"])
def test_no_import_circles(package):
    """Function-level imports count (grimp sees them): a lazy import is no way out of a circle."""
    grimp = pytest.importorskip("grimp")
    graph = grimp.build_graph("kctool", exclude_type_checking_imports=True)
    modules = {m for m in graph.modules if m == package or m.startswith(package + ".")}
    modules.discard(package)  # a package's __init__ re-exports its modules; that is no circle
    assert _cycles(graph, modules) == []


def test_the_cycle_finder_finds_a_cycle():
    class G:
        edges = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}

        def find_modules_directly_imported_by(self, m):  # noqa: ANN001
            return self.edges.get(m, set())

    assert _cycles(G(), {"a", "b", "c", "d"}) == [["a", "b", "c"]]


#: the most lines a class in kctool/ may span ("no class above ~400 lines": a folder per concern,
#: views apart from workflows)
CLASS_LINES = 400
#: classes still above it, each with why it was not split yet; an entry that has come under the
#: limit fails too, so the list only ever shrinks
CLASS_LINES_ALLOWED: dict[tuple[str, str], str] = {}


def _long_classes(root: Path, limit: int) -> dict[tuple[str, str], int]:
    import ast

    out = {}
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root.parent).as_posix()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=rel)):
            if isinstance(node, ast.ClassDef):
                lines = node.end_lineno - node.lineno + 1
                if lines > limit:
                    out[(rel, node.name)] = lines
    return out


def test_no_class_above_the_line_limit():
    found = _long_classes(REPO / "kctool", CLASS_LINES)
    too_long = {f"{path}:{name} ({n} lines)" for (path, name), n in found.items()
                if (path, name) not in CLASS_LINES_ALLOWED}
    assert not too_long, (f"classes above {CLASS_LINES} lines: {sorted(too_long)}; move a coherent part "
                          "(a workflow, a sub-view) into its own class")
    stale = sorted(f"{p}:{c}" for p, c in CLASS_LINES_ALLOWED if (p, c) not in found)
    assert not stale, f"no longer above {CLASS_LINES} lines, take them off CLASS_LINES_ALLOWED: {stale}"


def test_the_class_line_check_sees_a_long_class(tmp_path):
    pkg = tmp_path / "kctool"
    (pkg / "sub").mkdir(parents=True)
    body = "".join(f"    def m{i}(self):\n        return {i}\n" for i in range(201))
    (pkg / "sub" / "big.py").write_text("class Big:\n" + body + "\n\nclass Small:\n    pass\n", encoding="utf-8")
    assert _long_classes(pkg, CLASS_LINES) == {("kctool/sub/big.py", "Big"): 403}
