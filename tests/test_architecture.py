"""The dependency rules of the four packages, checked on their source (an ``ast`` walk).

- ``campus_core`` (registries, declarative config fields) imports none of the others, and
  every package may import it;
- ``campus_scenario`` may import ``fusion``, ``observer`` and ``sumo_net``;
- ``fusion`` imports none of the project's other packages;
- ``observer`` imports only ``sumo_net``'s network types (``sumo_net.network``);
- ``sumo_net`` imports none of the others;
- only ``sumo_net/session.py`` imports libsumo (libsumo allows one simulation per process:
  one adapter owns it); sumolib is imported only inside ``sumo_net``.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("campus_core", "campus_scenario", "fusion", "observer", "sumo_net")
#: package -> the project modules (prefixes) it may import
ALLOWED: dict[str, tuple[str, ...]] = {
    "campus_core": ("campus_core",),
    "campus_scenario": ("campus_core", "campus_scenario", "fusion", "observer", "sumo_net"),
    "fusion": ("campus_core", "fusion"),
    "observer": ("campus_core", "observer", "sumo_net.network"),
    "sumo_net": ("campus_core", "sumo_net"),
}
LIBSUMO_HOME = "sumo_net/session.py"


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
        "(allowed: campus_core, observer, sumo_net.network)",
        "observer/bad.py:3: sumolib is imported only inside sumo_net",
    ]
