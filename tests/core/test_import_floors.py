"""Imports run one way: every module of riskplan stands on a floor, and imports only its own floor and those below.

The floors follow the data flow, from the ground (errors, config, ...) up to the command line. Every ``import`` and
``from ... import`` is read with ``ast``, at module level and inside functions (a lazy import is still a dependency),
so a climb shows as ``file:line -> module``. Modules that import each other in a loop are reported as well: a loop
inside one floor runs against the flow as much as a climb does.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "riskplan"

# Module prefix -> floor, lowest first; a module takes the floor of its longest matching prefix.
FLOORS: dict[str, int] = {
    "riskplan": 0,  # the package's face: __version__
    "riskplan.errors": 0,
    "riskplan.config": 0,
    "riskplan.registry": 0,
    "riskplan.parallel": 0,
    "riskplan.io": 0,
    "riskplan.geometry": 1,
    "riskplan.maps": 2,
    "riskplan.sumo": 3,
    "riskplan.data": 4,
    "riskplan.prediction": 5,
    "riskplan.risk": 6,
    "riskplan.planning": 7,
    "riskplan.sim": 8,
    "riskplan.scenarios": 8,
    "riskplan.experiments": 9,
    "riskplan.envs": 10,
    "riskplan.viz": 11,
    "riskplan.cli": 12,
}

def module_name(rel: str) -> str:
    """``riskplan/maps/lane_graph.py`` -> ``riskplan.maps.lane_graph``; a package's ``__init__`` is the package."""
    parts = list(Path(rel).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def floor_of(module: str) -> int | None:
    """Floor of the longest prefix of ``module`` in ``FLOORS`` (None: not riskplan's, or on no floor)."""
    parts = module.split(".")
    for end in range(len(parts), 0, -1):
        floor = FLOORS.get(".".join(parts[:end]))
        if floor is not None:
            return floor
    return None


def imported_modules(source: str, module: str, is_package: bool) -> list[tuple[int, str]]:
    """(line, module) of every import in ``source``, at any depth. ``from a import b`` yields ``a.b`` (b may be a
    submodule; for a plain name the prefix decides the floor); relative imports are resolved against ``module``."""
    found: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = module.split(".")[: len(module.split(".")) - node.level + (1 if is_package else 0)]
                base = ".".join(anchor + ([base] if base else []))
            found += [(node.lineno, f"{base}.{alias.name}") for alias in node.names]
    return found


def climbs(files: dict[str, str]) -> list[str]:
    """``file:line -> module`` for each import of a higher floor; ``files`` maps
    repo-relative paths to sources (their modules and riskplan's own are known by name)."""
    modules = {module_name(rel) for rel in files} | package_modules()
    out = []
    for rel, source in sorted(files.items()):
        module = module_name(rel)
        own = floor_of(module)
        for line, target in imported_modules(source, module, rel.endswith("__init__.py")):
            target = owner(target, modules)
            floor = floor_of(target)
            entry = f"{rel}:{line} -> {target}"
            if floor is not None and own is not None and floor > own:
                out += [] if entry in out else [entry]
    return out


def owner(target: str, modules: set[str]) -> str:
    """The module an imported name lives in (``a.b.Name`` -> ``a.b``); the name itself when no module is known."""
    name = target
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or target


def cycles(files: dict[str, str]) -> list[tuple[str, ...]]:
    """Sorted module names of every loop (strongly connected set of two or more modules) of the import graph."""
    modules = {module_name(rel): (rel, src) for rel, src in files.items()}
    graph: dict[str, set[str]] = {}
    for module, (rel, source) in modules.items():
        targets = {owner(target, set(modules)) for _, target in imported_modules(source, module,
                                                                             rel.endswith("__init__.py"))}
        graph[module] = {t for t in targets if t in modules and t != module}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []

    def visit(node: str) -> None:  # Tarjan's strongly connected components
        index[node] = low[node] = len(index)
        stack.append(node)
        for nxt in graph[node]:
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(tuple(sorted(component)))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return sorted(found)


@functools.cache
def package_files() -> dict[str, str]:
    return {p.relative_to(ROOT).as_posix(): p.read_text() for p in sorted(PACKAGE.rglob("*.py"))}


@functools.cache
def package_modules() -> frozenset[str]:
    return frozenset(module_name(rel) for rel in package_files())


def test_every_module_stands_on_a_floor():
    missing = [rel for rel in package_files() if floor_of(module_name(rel)) is None]
    assert not missing, f"modules on no floor (add their prefix to FLOORS): {missing}"


def test_imports_only_go_down():
    found = climbs(package_files())
    assert not found, "imports of a higher floor:\n" + "\n".join(found)


def test_no_import_loops():
    found = cycles(package_files())
    assert not found, "modules importing each other: " + "; ".join(" <-> ".join(c) for c in found)


@pytest.mark.parametrize(
    ("rel", "source", "expected"),
    [
        # maps (2) reaching data (4) at module level, and experiments (9) inside a function
        ("riskplan/maps/x.py", "from riskplan.data.sample import Sample\n", ["riskplan/maps/x.py:1 -> riskplan.data.sample"]),
        ("riskplan/maps/x.py", "def f():\n    import riskplan.experiments.results\n",
         ["riskplan/maps/x.py:2 -> riskplan.experiments.results"]),
        # a submodule named in the import list: from riskplan import cli
        ("riskplan/viz/x.py", "from riskplan import cli, errors\n", ["riskplan/viz/x.py:1 -> riskplan.cli"]),
        # relative import out of riskplan/data/ into riskplan/prediction/
        ("riskplan/data/x.py", "from ..prediction import base\n", ["riskplan/data/x.py:1 -> riskplan.prediction.base"]),
        # going down, staying on the floor, and third-party imports are fine
        ("riskplan/cli/x.py", "from riskplan.viz.frames import View\nimport numpy\n", []),
        ("riskplan/maps/x.py", "from riskplan.maps.lane_graph import LaneGraph\nfrom riskplan.geometry import f\n", []),
    ],
)
def test_climbs_are_found(rel, source, expected):
    assert climbs({rel: source}) == expected


def test_loops_are_found():
    files = {"riskplan/maps/a.py": "from riskplan.maps.b import B\n", "riskplan/maps/b.py": "def f():\n    from . import a\n",
             "riskplan/maps/c.py": "from riskplan.maps import a\n"}
    assert cycles(files) == [("riskplan.maps.a", "riskplan.maps.b")]
