"""Map sources (SUMO plain XML) -> ``.net.xml`` with the netconvert of the eclipse-sumo wheel.

Sources are what netedit writes with "Save plain XML" (or ``netconvert --plain-output-prefix``):
``*.nod.xml`` and ``*.edg.xml``, optionally ``*.con.xml`` (connections), ``*.typ.xml`` (edge
types) and ``*.poly.xml`` (buildings). The network is built with walkingareas (persons would
otherwise jump over junctions) and guessed crossings, with node positions kept as authored
(``--offset.disable-normalization``) so that the buildings line up without conversion.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from sumo_net.errors import InputError

#: netconvert options every campus network is built with (see notes on SUMO 1.28).
NETCONVERT_OPTIONS: tuple[str, ...] = (
    "--walkingareas",
    "--crossings.guess",
    "--offset.disable-normalization",
    "--no-warnings",
)


def sumo_binary(name: str) -> Path:
    """Path of a SUMO program shipped by the eclipse-sumo wheel (not looked up on PATH).

    Parameters
    ----------
    name : str
        ``"netconvert"``, ``"sumo"``, ``"sumo-gui"``, ``"netedit"``, ...
    """
    try:
        import sumo
    except ImportError:  # pragma: no cover - a broken install
        raise InputError(
            "the eclipse-sumo package is not installed (pip install eclipse-sumo)"
        ) from None
    exe = Path(sumo.SUMO_HOME) / "bin" / name
    if os.name == "nt":  # pragma: no cover
        exe = exe.with_suffix(".exe")
    if not exe.is_file():
        raise InputError(f"{exe}: SUMO program {name!r} not found in the eclipse-sumo package")
    return exe


def sumo_env() -> dict[str, str]:
    """Environment with SUMO_HOME pointing at the wheel (silences netconvert's warnings)."""
    import sumo

    env = dict(os.environ)
    env.setdefault("SUMO_HOME", str(sumo.SUMO_HOME))
    return env


@dataclass(frozen=True)
class MapSources:
    """The plain-XML files of one map."""

    nodes: Path
    edges: Path
    connections: Path | None = None
    types: Path | None = None
    polygons: Path | None = None

    @classmethod
    def find(cls, sources: Sequence[str | Path]) -> MapSources:
        """Collect sources from a directory and/or explicit files.

        Parameters
        ----------
        sources : sequence of str or Path
            A directory holding ``*.nod.xml``, ``*.edg.xml`` (and optional files), or the
            files themselves.
        """
        files: list[Path] = []
        for s in sources:
            p = Path(s)
            if p.is_dir():
                files.extend(sorted(p.glob("*.xml")))
            elif p.is_file():
                files.append(p)
            else:
                raise InputError(f"{p}: no such file or directory (expected map sources)")
        found: dict[str, Path] = {}
        for f in files:
            for kind in ("nod", "edg", "con", "typ", "poly"):
                if f.name.endswith(f".{kind}.xml"):
                    if kind in found:
                        raise InputError(
                            f"{f}: a second *.{kind}.xml (already have {found[kind]}); "
                            "give one file of each kind"
                        )
                    found[kind] = f
        for kind, what in (("nod", "nodes"), ("edg", "edges")):
            if kind not in found:
                where = ", ".join(str(s) for s in sources)
                raise InputError(f"{where}: no *.{kind}.xml ({what}) among the map sources")
        return cls(found["nod"], found["edg"], found.get("con"), found.get("typ"),
                   found.get("poly"))


def build_network(sources: Sequence[str | Path], out: str | Path) -> Path:
    """Run netconvert on plain-XML sources and write ``out`` (and its ``.poly.xml``).

    Parameters
    ----------
    sources : sequence of str or Path
        A directory or files, see :meth:`MapSources.find`.
    out : str or Path
        Output ``X.net.xml``. Buildings, when given, are copied to ``X.poly.xml`` beside it.

    Returns
    -------
    Path
        The written network. Nothing is left behind when netconvert fails.

    Raises
    ------
    InputError
        Missing sources, or netconvert's own error message.
    """
    src = MapSources.find(sources)
    out = Path(out)
    if not out.name.endswith(".net.xml"):
        raise InputError(f"{out}: the output must end in .net.xml")
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = [str(sumo_binary("netconvert")), "-n", str(src.nodes), "-e", str(src.edges)]
    if src.connections:
        cmd += ["-x", str(src.connections)]
    if src.types:
        cmd += ["-t", str(src.types)]
    with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
        tmp_net = Path(tmp) / out.name
        res = subprocess.run(
            [*cmd, *NETCONVERT_OPTIONS, "-o", str(tmp_net)],
            capture_output=True, text=True, env=sumo_env(), check=False,
        )
        if res.returncode != 0 or not tmp_net.is_file():
            msg = " ".join(
                ln.strip() for ln in (res.stderr + res.stdout).splitlines()
                if ln.startswith("Error")
            ) or (res.stderr.strip().splitlines() or ["netconvert failed"])[-1]
            raise InputError(f"{src.edges.parent}: netconvert failed: {msg}")
        if src.polygons is not None:
            from sumo_net.buildings import read_buildings

            read_buildings(src.polygons)  # validate before anything is written
        # netconvert records its output path in the file's header: name the real one
        text = tmp_net.read_text()
        tmp_net.write_text(text.replace(str(tmp_net), out.name, 1))
        os.replace(tmp_net, out)
    if src.polygons is not None:
        poly_out = out.with_name(out.name.removesuffix(".net.xml") + ".poly.xml")
        if src.polygons.resolve() != poly_out.resolve():
            shutil.copyfile(src.polygons, poly_out)
    return out


def write_plain(net: str | Path, prefix: str | Path) -> list[Path]:
    """Write a network back as plain XML (netedit's "save plain XML"), for round trips.

    Parameters
    ----------
    net : str or Path
        A ``.net.xml``.
    prefix : str or Path
        Output prefix; writes ``PREFIX.nod.xml``, ``PREFIX.edg.xml``, ``PREFIX.con.xml``, ...

    Returns
    -------
    list of Path
        The files written.
    """
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    res = subprocess.run(
        [str(sumo_binary("netconvert")), "-s", str(net), "--plain-output-prefix", str(prefix),
         "--offset.disable-normalization", "--no-warnings"],
        capture_output=True, text=True, env=sumo_env(), check=False,
    )
    if res.returncode != 0:
        raise InputError(f"{net}: netconvert could not read it: {res.stderr.strip()}")
    return sorted(prefix.parent.glob(prefix.name + ".*.xml"))
