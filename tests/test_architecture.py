"""The dependency rules of the four packages, checked on their source (an ``ast`` walk).

- ``campus_core`` (registries, declarative config fields) imports none of the others, and
  every package may import it;
- ``campus_scenario`` may import ``fusion``, ``observer`` and ``sumo_net``;
- ``fusion`` imports none of the project's other packages;
- ``observer`` imports only ``sumo_net``'s network types (``sumo_net.network``) and the
  reader of SUMO networks (``sumo_net.net_reader``: ``estimate`` loads the map a log is on);
- ``sumo_net`` imports none of the others;
- no import cycle between the project's modules, module-level or function-local (imports
  under ``if TYPE_CHECKING:`` are for type checkers and never run, so they do not count);
- module names are unique across the packages, except each package's own ``config``,
  ``errors`` and ``__init__``, and ``fusion/kernels/X.py``, the compiled kernels of
  ``fusion/X.py``;
- only ``sumo_net/session.py`` imports libsumo (libsumo allows one simulation per process:
  one adapter owns it); sumolib is imported only inside ``sumo_net``.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("campus_core", "campus_scenario", "fusion", "observer", "sumo_net")
#: package -> the project modules (prefixes) it may import
ALLOWED: dict[str, tuple[str, ...]] = {
    "campus_core": ("campus_core",),
    "campus_scenario": ("campus_core", "campus_scenario", "fusion", "observer", "sumo_net"),
    "fusion": ("campus_core", "fusion"),
    "observer": ("campus_core", "observer", "sumo_net.network", "sumo_net.net_reader"),
    "sumo_net": ("campus_core", "sumo_net"),
}
LIBSUMO_HOME = "sumo_net/session.py"
#: module names every package may have one of
PER_PACKAGE_NAMES = ("__init__", "config", "errors")
#: folder whose modules mirror (are the compiled kernels of) the modules of its parent
KERNEL_MIRRORS = ("fusion/kernels",)


def _type_checking_only(node: ast.AST) -> bool:
    """``if TYPE_CHECKING:`` (or ``typing.TYPE_CHECKING``)."""
    if not isinstance(node, ast.If):
        return False
    t = node.test
    return (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or (
        isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING")


def _runtime_nodes(tree: ast.AST):
    """Every node of ``tree`` except those inside ``if TYPE_CHECKING:`` blocks."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if _type_checking_only(child):
                stack.extend(child.orelse)
            else:
                stack.append(child)


def imports_of(path: Path, root: Path = ROOT) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import in a file below ``root``, nested ones
    included."""
    pkg = path.relative_to(root).with_suffix("").parts
    out = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: resolve against the file's package
                base = ".".join(pkg[: len(pkg) - node.level])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module or ""
            out.append((node.lineno, mod))
    return out


def _module_name(path: Path, root: Path) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph(root: Path = ROOT) -> nx.DiGraph:
    """The project's modules and the imports between them that run (function-local ones
    included, ``TYPE_CHECKING`` blocks not); each edge keeps ``where`` (``file:line``).

    ``from a.b import c`` is an edge to ``a.b.c`` when that is a module, else to ``a.b``.
    """
    files = {_module_name(p, root): p for pkg in PACKAGES for p in (root / pkg).rglob("*.py")}
    g = nx.DiGraph()
    g.add_nodes_from(files)
    for mod, path in sorted(files.items()):
        rel = path.relative_to(root).as_posix()
        pkg = path.relative_to(root).with_suffix("").parts
        for node in _runtime_nodes(ast.parse(path.read_text(), filename=str(path))):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = ".".join(pkg[: len(pkg) - node.level])
                    src = f"{base}.{node.module}" if node.module else base
                else:
                    src = node.module or ""
                targets = [f"{src}.{a.name}" if f"{src}.{a.name}" in files else src
                           for a in node.names]
            for t in targets:
                if t in files and t != mod and not g.has_edge(mod, t):
                    g.add_edge(mod, t, where=f"{rel}:{node.lineno}")
    return g


def cycles(root: Path = ROOT) -> list[str]:
    """One message per group of modules that import each other in a ring, naming one ring
    through the group and where each of its imports is."""
    g = import_graph(root)
    out = []
    for group in nx.strongly_connected_components(g):
        if len(group) < 2:
            continue
        # start at the group's first module by name, so the message is the same every run
        ring = nx.find_cycle(g.subgraph(group), source=min(group))
        path = " -> ".join([a for a, _ in ring] + [ring[0][0]])
        where = ", ".join(g.edges[a, b]["where"] for a, b in ring)
        out.append(f"import cycle: {path} ({where})")
    return sorted(out)


def duplicate_names(root: Path = ROOT) -> list[str]:
    """One message per module name that two or more modules share (beyond the allowed
    per-package names and kernel mirrors)."""
    by_name: dict[str, list[str]] = defaultdict(list)
    for pkg in PACKAGES:
        for p in sorted((root / pkg).rglob("*.py")):
            rel = p.relative_to(root).as_posix()
            if p.stem in PER_PACKAGE_NAMES or (
                    p.parent.relative_to(root).as_posix() in KERNEL_MIRRORS
                    and (p.parent.parent / p.name).exists()):
                continue
            by_name[p.stem].append(rel)
    return [f"module name {name!r} is used by {', '.join(paths)}: give each a name that "
            "says what it does" for name, paths in sorted(by_name.items()) if len(paths) > 1]


def violations(root: Path = ROOT) -> list[str]:
    """Every import that breaks a rule, as ``file:line: message``."""
    bad = []
    for package in PACKAGES:
        for path in sorted((root / package).rglob("*.py")):
            rel = path.relative_to(root).as_posix()
            for line, mod in imports_of(path, root):
                top = mod.split(".")[0]
                where = f"{rel}:{line}"
                if top in PACKAGES and not any(
                        mod == a or mod.startswith(a + ".") for a in ALLOWED[package]):
                    bad.append(f"{where}: {package} must not import {mod} "
                               f"(allowed: {', '.join(ALLOWED[package])})")
                if top == "libsumo" and rel != LIBSUMO_HOME:
                    bad.append(f"{where}: only {LIBSUMO_HOME} may import libsumo")
                if top == "sumolib" and package != "sumo_net":
                    bad.append(f"{where}: sumolib is imported only inside sumo_net")
    return bad


def test_package_dependencies_point_one_way() -> None:
    assert violations() == []


def test_no_import_cycles() -> None:
    assert cycles() == []


def test_module_names_are_unique() -> None:
    assert duplicate_names() == []


def test_the_cycle_check_catches_a_planted_cycle(tmp_path: Path) -> None:
    for package in PACKAGES:
        (tmp_path / package).mkdir()
        (tmp_path / package / "__init__.py").write_text("")
    (tmp_path / "observer" / "alpha.py").write_text("from observer.beta import B\n")
    (tmp_path / "observer" / "beta.py").write_text(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from observer import gamma\n"
        "def f():\n    from observer import alpha\n")
    # beta -> gamma only for type checkers: not a cycle
    (tmp_path / "observer" / "gamma.py").write_text("import observer.beta\n")
    assert cycles(tmp_path) == [
        "import cycle: observer.alpha -> observer.beta -> observer.alpha "
        "(observer/alpha.py:1, observer/beta.py:5)"]


def test_the_name_check_catches_a_planted_duplicate(tmp_path: Path) -> None:
    for package in PACKAGES:
        (tmp_path / package).mkdir()
        (tmp_path / package / "config.py").write_text("")
    (tmp_path / "fusion" / "kernels").mkdir()
    for rel in ("fusion/lidar.py", "fusion/kernels/lidar.py", "fusion/kernels/common.py",
                "observer/outputs.py", "sumo_net/outputs.py"):
        (tmp_path / rel).write_text("")
    assert duplicate_names(tmp_path) == [
        "module name 'outputs' is used by observer/outputs.py, sumo_net/outputs.py: give each "
        "a name that says what it does"]


def test_the_check_catches_planted_violations(tmp_path: Path) -> None:
    for package in PACKAGES:
        (tmp_path / package).mkdir()
        (tmp_path / package / "__init__.py").write_text("")
    (tmp_path / "fusion" / "bad.py").write_text("from observer.geometry import link_geometry\n")
    (tmp_path / "observer" / "bad.py").write_text(
        "def f():\n    from sumo_net.session import SumoSession\n    import sumolib\n")
    (tmp_path / "campus_scenario" / "bad.py").write_text("import libsumo\n")
    (tmp_path / "sumo_net" / "ok.py").write_text("import sumolib\nfrom . import network\n")
    found = violations(tmp_path)
    assert found == [
        "campus_scenario/bad.py:1: only sumo_net/session.py may import libsumo",
        "fusion/bad.py:1: fusion must not import observer.geometry (allowed: campus_core, fusion)",
        "observer/bad.py:2: observer must not import sumo_net.session "
        "(allowed: campus_core, observer, sumo_net.network, sumo_net.net_reader)",
        "observer/bad.py:3: sumolib is imported only inside sumo_net",
    ]
