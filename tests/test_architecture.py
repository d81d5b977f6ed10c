"""The code base's shape, read from the source (ARCHITECTURE.md): layers, no import cycles, sizes.

The import graph is built with ``ast`` from every module under src/motionsim, counting imports
inside functions too (a lazy import is still a dependency).  A package's ``__init__`` that a
submodule's import runs implicitly is not an edge: only what a module names.
"""

from __future__ import annotations

import ast
import re
import subprocess
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PKG = SRC / "motionsim"
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 80
#: a function longer than MAX_FUNCTION_LINES says why in a comment on the line above its ``def``
LONG_MARK = re.compile(r"#\s*long:")

# layer -> the layers it may import (besides itself and the package top's small modules)
LAYERS = {
    "core": {"core"},
    "data": {"core", "data"},
    "models": {"core", "data", "models"},
    "programs": {"core", "data", "models", "programs"},
}
FRONT_ENDS = ("cli", "web", "sweep", "envs")


def _modules() -> dict[str, Path]:
    out = {}
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(SRC).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _is_package(name: str) -> bool:
    return MODULES.get(name, Path()).name == "__init__.py"


def _resolve(importer: str, node: ast.ImportFrom) -> list[str]:
    if node.level:
        base = importer.split(".")
        if not _is_package(importer):
            base = base[:-1]
        base = base[: len(base) - (node.level - 1)]
        root = ".".join(base + ([node.module] if node.module else []))
    else:
        root = node.module or ""
    targets = []
    for alias in node.names:
        sub = f"{root}.{alias.name}"
        targets.append(sub if sub in MODULES else root)
    return targets


def _type_checking_nodes(tree) -> set[int]:
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for sub in ast.walk(node):
                skip.add(id(sub))
    return skip


def import_graph() -> dict[str, set[str]]:
    graph = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text(), str(path))
        skip = _type_checking_nodes(tree)
        deps = set()
        for node in ast.walk(tree):
            if id(node) in skip:
                continue
            if isinstance(node, ast.Import):
                deps.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                deps.update(_resolve(name, node))
        graph[name] = {d for d in deps if d in MODULES and d != name}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle (as a list of modules, first = last), or None."""
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and (PKG / parts[1]).is_dir() else None


def test_cycle_finder_finds_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set(), "c": {"a", "b"}}) is None


def test_no_import_cycles():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_layers():
    bad = []
    for mod, deps in import_graph().items():
        layer = layer_of(mod)
        if layer not in LAYERS:
            continue
        for d in deps:
            dl = layer_of(d)
            if dl is not None and dl not in LAYERS[layer]:
                bad.append(f"{mod} imports {d}")
    assert not bad, "layer rule broken (core < models < programs < front ends):\n" + "\n".join(sorted(bad))


def test_layer_rule_catches_core_importing_a_model():
    graph = {"motionsim.core.x": {"motionsim.models.rocket"}}
    layer = layer_of("motionsim.core.x")
    assert layer == "core" and layer_of("motionsim.models.rocket") not in LAYERS[layer]
    assert graph


def test_module_sizes():
    big = [f"{p.relative_to(SRC)}: {n} lines" for p in PKG.rglob("*.py")
           if (n := len(p.read_text().splitlines())) > MAX_MODULE_LINES]
    assert not big, f"modules over {MAX_MODULE_LINES} lines:\n" + "\n".join(big)


def long_functions() -> list[str]:
    out = []
    for path in PKG.rglob("*.py"):
        lines = path.read_text().splitlines()
        tree = ast.parse("\n".join(lines), str(path))
        for node in ast.walk(tree):
            if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            n = node.end_lineno - node.lineno + 1
            if n <= MAX_FUNCTION_LINES:
                continue
            above = lines[first - 2] if first >= 2 else ""
            if not LONG_MARK.search(above):
                out.append(f"{path.relative_to(SRC)}:{node.lineno} {node.name}: {n} lines")
    return out


def test_function_sizes():
    long = long_functions()
    assert not long, (f"functions over {MAX_FUNCTION_LINES} lines without a '# long: why' comment above them:\n"
                      + "\n".join(sorted(long)))


def test_no_guessing_in_the_front_ends():
    """The front ends call the program contract: no alias tables, introspection, fallbacks or argparse
    internals (the issue's grep, run on src/)."""
    pattern = r'STATE_KEYS\|_call_with\|StepperLander\|rsplit("\.", 1)\[0\]\|_actions'
    found = subprocess.run(["grep", "-rn", pattern, str(PKG)], capture_output=True, text=True).stdout
    assert found == "", found


@pytest.mark.parametrize("text,hit", [("x = STATE_KEYS", True), ("a.rsplit(\".\", 1)[0]", True), ("p._actions", True),
                                      ("ok = 1", False)])
def test_the_grep_finds_what_it_looks_for(tmp_path, text, hit):
    (tmp_path / "m.py").write_text(text + "\n")
    pattern = r'STATE_KEYS\|_call_with\|StepperLander\|rsplit("\.", 1)\[0\]\|_actions'
    found = subprocess.run(["grep", "-rn", pattern, str(tmp_path)], capture_output=True, text=True).stdout
    assert bool(found) is hit


def test_every_live_session_has_the_contracts_interface():
    """A real-time program's session gives what the game, the web socket and Gymnasium call."""
    from motionsim import programs
    from motionsim.core.program import LiveSession

    members = [n for n in vars(LiveSession) if not n.startswith("_")] + list(LiveSession.__annotations__)
    live = [p for p in programs.all_programs().values() if p.session is not None]
    assert [p.name for p in live] == ["lander"]
    for p in live:
        s = p.session("fair", 1)
        missing = [n for n in members if not hasattr(s, n)]
        assert not missing, f"{p.name}'s session lacks {missing}"
        assert set(p.session.choices()) >= {"scenarios", "bodies", "difficulties"}
