"""The shape of the code: no import cycles, the dependency direction of docs/DEVELOPING.md,
no private name used outside its module, no module over 400 lines.

The import graph is grimp's (every import, function-level ones included; imports under
``if TYPE_CHECKING:`` are left out, as they never run).
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

grimp = pytest.importorskip("grimp")

ROOT = Path(__file__).resolve().parent.parent
MAX_LINES = 400

# the dependency direction, lowest first: a module may import its own group and the groups
# before it, never one after it (docs/DEVELOPING.md draws the same picture)
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    ("core", ("subsume",)),  # every subsume.* module not named below
    ("sim", ("subsume.sim", "subsume.gym")),
    ("viz", ("subsume.viz",)),  # pictures and recordings of stacks, worlds and runs
    ("genetics", ("subsume.genetics",)),
    ("hdl", ("subsume.hdl",)),  # its closed-loop benches drive the simulated robot
    ("cli", ("subsume.cli", "subsume.genetics.cli", "subsume.genetics.evaluate_cmd", "subsume.hdl.cli")),
]
# groups that may not see each other although one is above the other
APART = {("hdl", "genetics")}
# library names with a leading underscore that are documented public API
PUBLIC = {"os._exit"}


def group(module: str) -> str:
    best, best_len = "core", 0
    for name, prefixes in LAYERS:
        for p in prefixes:
            if (module == p or module.startswith(p + ".")) and len(p) > best_len:
                best, best_len = name, len(p)
    return best


@pytest.fixture(scope="module")
def graph() -> nx.DiGraph:
    g = grimp.build_graph("subsume", exclude_type_checking_imports=True)
    out = nx.DiGraph()
    for m in g.modules:
        out.add_node(m)
        for d in g.find_modules_directly_imported_by(m):
            out.add_edge(m, d)
    return out


def test_no_import_cycles(graph: nx.DiGraph) -> None:
    cycles = [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1]
    assert cycles == []


def test_dependencies_point_one_way(graph: nx.DiGraph) -> None:
    order = [name for name, _ in LAYERS]
    wrong = []
    for a, b in graph.edges:
        ga, gb = group(a), group(b)
        if ga == gb or b == "subsume":
            continue
        if order.index(gb) > order.index(ga) or (ga, gb) in APART:
            wrong.append(f"{a} ({ga}) imports {b} ({gb})")
    assert wrong == []


def _sources() -> list[Path]:
    files = [p for d in ("subsume", "genetics", "hdl") for p in (ROOT / d).rglob("*.py")]
    # subsume/genetics and subsume/hdl are links to the top-level folders: read each file once
    return sorted({p.resolve() for p in files})


def test_no_module_is_too_long() -> None:
    long = {str(p.relative_to(ROOT)): n for p in _sources() if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert long == {}


def _private_uses(path: Path) -> list[str]:
    """``from m import _x`` and ``m._x`` for a module ``m`` imported by name, in one file."""
    tree = ast.parse(path.read_text(), str(path))
    modules: set[str] = set()
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    found.append(f"{path.name}:{node.lineno} from {node.module} import {a.name}")
                else:
                    modules.add(a.asname or a.name)
        elif isinstance(node, ast.Import):
            for a in node.names:
                modules.add(a.asname or a.name.split(".")[0])
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and f"{node.value.id}.{node.attr}" not in PUBLIC
        ):
            found.append(f"{path.name}:{node.lineno} {node.value.id}.{node.attr}")
    return found


def test_no_private_name_is_used_outside_its_module() -> None:
    files = _sources() + sorted((ROOT / "tests").rglob("*.py")) + sorted((ROOT / "benchmarks").rglob("*.py"))
    found = [u for p in files for u in _private_uses(p)]
    # a library's private names are no better than ours
    assert found == []


def test_the_checker_can_fail(tmp_path: Path) -> None:
    bad = tmp_path / "bad.py"
    bad.write_text("import os\nfrom subsume.layer import _hidden\nos._exit(0)\nos._wrap_close\n")
    assert len(_private_uses(bad)) == 2
    assert group("subsume.genetics.cli") == "cli" and group("subsume.engine") == "core"
    assert group("subsume.sim.laser") == "sim" and group("subsume.hdl.gateware.top") == "hdl"
