"""The package's import graph: no cycle between modules, and the layering DESIGN.md states.

Walks every module under ``service/gmmgrasp`` with ``ast`` (nothing is imported): module-level
imports only, since ``if TYPE_CHECKING:`` blocks and imports inside functions do not run at import
time (they are how a heavy or optional dependency is loaded lazily).
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "service" / "gmmgrasp"


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _runtime_imports(tree: ast.Module, module: str, is_package: bool) -> set[str]:
    """Modules ``module`` imports when it is imported (top level, outside ``if TYPE_CHECKING``)."""
    out: set[str] = set()
    pending: list[ast.stmt] = list(tree.body)
    while pending:
        node = pending.pop()
        if isinstance(node, ast.If) and not _is_type_checking(node):
            pending.extend(node.body + node.orelse)
        elif isinstance(node, ast.Try):
            pending.extend(node.body + node.orelse + node.finalbody)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = module.split(".") if is_package else module.split(".")[:-1]
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join([*anchor, *([base] if base else [])])
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names)  # ``from pkg import module``
    return out


def import_graph() -> dict[str, set[str]]:
    """``module -> the gmmgrasp modules it imports at import time``."""
    files = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        imported = _runtime_imports(tree, name, path.name == "__init__.py")
        # (Importing a.b.c first runs a.b's __init__, but a package importing its own submodules is no
        # cycle: the package is in sys.modules by then. So no submodule -> parent edges here.)
        # Nor edges to an ancestor (``from gmmgrasp.kinematics import _kernels`` inside kinematics/).
        graph[name] = {m for m in imported if m in files and m != name and not name.startswith(f"{m}.")}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle (``[a, b, ..., a]``) or None, by depth-first search."""
    state: dict[str, int] = {}  # 1: on the stack, 2: done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return [*stack[stack.index(nxt) :], nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_the_walk_sees_the_imports() -> None:
    graph = import_graph()
    assert "gmmgrasp.se3" in graph["gmmgrasp.robots.model"]
    assert "gmmgrasp.robots.model" in graph["gmmgrasp.kinematics.arm"]
    assert "gmmgrasp.kinematics.arm" in graph["gmmgrasp.kinematics"]  # from gmmgrasp.kinematics.arm import
    assert "gmmgrasp.se3" in graph["gmmgrasp.conversions"]


def test_find_cycle_finds_one() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycle() -> None:
    cycle = find_cycle(import_graph())
    assert cycle is None, " -> ".join(cycle or [])


def test_robots_do_not_import_kinematics() -> None:
    """Robot specs and models are data: loading one compiles no kernel (issue 16: the cycle is gone)."""
    graph = import_graph()
    reached, todo = set(), ["gmmgrasp.robots"]
    while todo:
        m = todo.pop()
        if m not in reached:
            reached.add(m)
            todo.extend(graph[m])
    assert not {m for m in reached if m.startswith(("gmmgrasp.kinematics", "gmmgrasp.api"))}


ADAPTERS = ("gmmgrasp.api", "gmmgrasp.bus")
#: Modules allowed to import the HTTP adapter: itself and the process wiring.
API_WIRING = ("gmmgrasp.api", "gmmgrasp.serve", "gmmgrasp.cli")


def test_only_the_wiring_imports_the_http_adapter() -> None:
    graph = import_graph()
    offenders = sorted(
        f"{m} -> {d}"
        for m, deps in graph.items()
        if not m.startswith(API_WIRING)
        for d in deps
        if d == "gmmgrasp.api" or d.startswith("gmmgrasp.api.")
    )
    assert not offenders, offenders


#: Packages a serving process does not load: the table build, reports and tests use them, and OMPL and
#: python-fcl only the optional OMPL planner and the independent re-validation (``bench/memory.py``).
NOT_FOR_SERVING = ("sklearn", "matplotlib", "ray", "tqdm", "toppra", "pandas", "ompl", "fcl")


def test_serving_imports_none_of_the_packages_it_does_not_use() -> None:
    """``import gmmgrasp.serve`` in a fresh interpreter (the imports are the module-level ones a serving
    process runs before it loads anything; the warm-up's lazy imports are measured by bench/memory.py)."""
    import subprocess
    import sys

    probe = "import sys, gmmgrasp.serve; print(' '.join(sorted({m.split('.')[0] for m in sys.modules})))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    loaded = set(out.split())
    assert "fastapi" in loaded and "numba" in loaded  # the probe saw the serving imports
    assert not loaded & set(NOT_FOR_SERVING), sorted(loaded & set(NOT_FOR_SERVING))
