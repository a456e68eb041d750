"""The layer rule: every import of every project module — those inside functions included — points
to its own layer or below, no two modules import each other (directly or round a cycle), and no
module takes another module's ``_private`` names.

Layers, from the bottom (``docs/architecture.md``)::

    0 sumo_scenarios               where the towns, weathers and suites lie
    0 harness.core                 types, errors, atomic writes, config, dataset format, versions
    1 harness.maps                 towns, MapInfo, routes, suite generation
    2 harness.sim, render          the SUMO world; the rasterizer
    3 harness.agents               the Agent protocol, brake, the expert
    4 harness.eval                 the closed loop, criteria, checks, scoring profiles, scoring
    5 model                        CIL++ and its training (imports only core, maps and render)
    6 harness.runs, harness.data   runner, results, replay, video, agent specs; collection
    6 harness.gym_env              the Gymnasium environment
    7 harness.cli, harness.suitegen  the entry points
    7 harness.study                ``sumodrive study``: a grid of collect -> train -> evaluate cells
    8 sumodrive                    the installed package's own modules (version, Python API, ``python -m``)

Everything is imported under the one installed name: ``harness/`` is ``sumodrive.harness``, ``model/``
is ``sumodrive.model``, ``render/`` is ``sumodrive.render`` (``pyproject.toml``); an import of the bare
folder names is refused too, since the wheel puts nothing but ``sumodrive`` on the import path.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("harness", "render", "model", "sumo_scenarios")
OWN = "sumodrive"  # the installed import name; its own folder holds the top-level modules
LAYERS = {
    "sumo_scenarios": 0,  # the scenario data's paths
    "harness.core": 0,
    "harness.maps": 1,
    "harness.sim": 2,
    "render": 2,
    "harness.agents": 3,
    "harness.eval": 4,
    "model": 5,
    "harness.runs": 6,
    "harness.data": 6,
    "harness.gym_env": 6,
    "harness.cli": 7,
    "harness.suitegen": 7,
    "harness.study": 7,
    "harness": 7,  # the package's own __init__
    OWN: 8,
}


def canonical(module: str) -> str | None:
    """A project module's name in the layer table: ``sumodrive.harness.core.x`` is ``harness.core.x``;
    ``sumodrive`` and its own modules stay as they are; None for what is not ours."""
    parts = module.split(".")
    if parts[0] != OWN:
        return None
    return ".".join(parts[1:]) if len(parts) > 1 and parts[1] in PACKAGES else module


def layer_of(module: str) -> int:
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        if ".".join(parts[:n]) in LAYERS:
            return LAYERS[".".join(parts[:n])]
    raise KeyError(f"{module} is in no layer; add it to LAYERS in tests/test_layers.py and docs/architecture.md")


def module_name(path: Path, root: Path = ROOT) -> str:
    rel = path.relative_to(root).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def project_modules(root: Path = ROOT) -> dict[str, Path]:
    return {module_name(p, root): p for pkg in (*PACKAGES, OWN) for p in sorted((root / pkg).rglob("*.py"))}


def bare_imports(path: Path) -> list[str]:
    """Imports of a file that name a project folder without ``sumodrive.`` (``from harness.x import y``)."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
            [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else []  # fmt: skip
        out += [f"{path}:{node.lineno}: {n}" for n in names if n.split(".")[0] in PACKAGES]
    return out


def imports_of(path: Path, modules: dict[str, Path], root: Path = ROOT) -> list[tuple[int, str, tuple[str, ...]]]:
    """(line, imported project module, names taken) for every import statement of a file, at any
    depth, in the layer table's names (``sumodrive.`` dropped); ``from pkg import mod`` counts as
    importing ``pkg.mod``."""
    out = []
    me = module_name(path, root)
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, canonical(a.name), ()) for a in node.names if canonical(a.name)]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative import
                pkg = me.split(".")[: len(me.split(".")) - node.level + (path.name == "__init__.py")]
                base = ".".join([*pkg, base] if base else pkg)
            elif canonical(base) is None:
                continue
            else:
                base = canonical(base)
            names = tuple(a.name for a in node.names)
            subs = [f"{base}.{n}" for n in names if f"{base}.{n}" in modules]
            out += [(node.lineno, s, ()) for s in subs]
            rest = tuple(n for n in names if f"{base}.{n}" not in modules)
            if rest or not subs:
                out.append((node.lineno, base, rest))
    return out


def violations(root: Path = ROOT) -> tuple[list[str], list[str], list[str]]:
    """(upward imports, private names taken, cycles), each a list of readable lines."""
    modules = project_modules(root)
    upward, private, graph = [], [], {m: set() for m in modules}
    for mod, path in modules.items():
        for line, target, names in imports_of(path, modules, root):
            where = f"{path.relative_to(root)}:{line}"
            if layer_of(target) > layer_of(mod):
                upward.append(f"{where}: {mod} (layer {layer_of(mod)}) imports {target} (layer {layer_of(target)})")
            taken = [n for n in names if n.startswith("_") and not n.startswith("__")]
            if target.rsplit(".", 1)[-1].startswith("_") and not target.endswith("__init__"):
                taken.append(target)
            if taken and target != mod:
                private.append(f"{where}: {mod} takes {', '.join(taken)} from {target}")
            if target in graph and target != mod:
                graph[mod].add(target)
    return upward, private, find_cycles(graph)


def find_cycles(graph: dict[str, set[str]]) -> list[str]:
    """Every strongly connected group of two or more modules (Tarjan), as 'a -> b -> a' lines."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(" <-> ".join(sorted(group)))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_every_module_has_a_layer():
    for mod in project_modules():
        layer_of(mod)


def test_every_import_names_the_installed_package():
    bare = [line for path in project_modules().values() for line in bare_imports(path)]
    assert not bare, "imports without the sumodrive. prefix:\n" + "\n".join(bare)


def test_no_import_points_up_a_layer():
    upward, _private, _cycles = violations()
    assert not upward, "imports against the layer rule:\n" + "\n".join(upward)


def test_no_module_takes_private_names_of_another():
    _upward, private, _cycles = violations()
    assert not private, "private names imported:\n" + "\n".join(private)


def test_no_import_cycles_between_modules():
    _upward, _private, cycles = violations()
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


@pytest.mark.parametrize(
    "module,source,expect",
    [
        ("render/extra.py", "def f():\n    from sumodrive.harness.eval.loop import run_loop\n", "upward"),
        ("harness/core/extra.py", "import sumodrive.harness.maps.mapinfo\n", "upward"),
        ("harness/maps/extra.py", "from sumodrive.harness.maps.towns import _private_thing\n", "private"),
        ("harness/sim/extra.py", "from sumodrive.harness.sim import extra2\n", "cycle"),
    ],
)
def test_the_rule_catches_what_it_forbids(tmp_path, module, source, expect):
    for pkg in (*PACKAGES, OWN):
        (tmp_path / pkg).mkdir()
    for rel in ("harness/maps/towns.py", "harness/sim/extra2.py", "harness/eval/loop.py", "harness/maps/mapinfo.py"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text("from sumodrive.harness.sim import extra\n" if rel.endswith("extra2.py") else "")
    (tmp_path / module).parent.mkdir(parents=True, exist_ok=True)
    (tmp_path / module).write_text(source)
    upward, private, cycles = violations(tmp_path)
    found = {"upward": upward, "private": private, "cycle": cycles}
    assert found[expect], (expect, found)
    assert all(not v for k, v in found.items() if k != expect), found
