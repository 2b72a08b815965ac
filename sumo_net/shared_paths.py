"""Shared paths: a copy of a SUMO network whose walkable paths the shuttle may drive too.

The paper's shuttle and its walkers "travel through the same traffic network". On most real
maps the walkers' footways are closed to vehicles, so the shuttle sees the campus only from
its roads. :func:`open_paths` writes a copy of a network in which every walkable path (an edge
whose lanes are for pedestrians, and none of them for the shuttle) with a pedestrian lane at
least ``min_width_m`` wide also allows the shuttle's vehicle class, shared with the walkers.

How (netconvert builds vehicle connections through a junction only for lanes that allow
vehicles when it builds the net, so permissions cannot be opened at run time):

1. ``netconvert -s NET --plain-output-prefix p`` writes the network back as plain XML;
2. the opened edges' lanes get the class added to ``allow`` (or removed from ``disallow``);
   a one-way footway edge gets a reverse edge ``-ID`` with the same lanes and shape reversed,
   so that the shuttle can drive it both ways (walkers may walk either edge: the pair is one
   path with two pedestrian lanes, as a road's two sidewalks);
3. the explicit connections at every junction an opened edge touches are dropped, so that
   netconvert computes them again with the new permissions (connections elsewhere, the
   author's, are kept); crossings and traffic lights are kept;
4. netconvert rebuilds the network with the options it was built with (``p.netccfg``).

Edges of OpenStreetMap type ``highway.steps`` are never opened (stairs).

What SUMO's vehicles do with persons on a shared lane (striping model, SUMO 1.28): a
vehicle brakes for a person ahead of it on its lane walking its way and follows at the
person's pace; it does not pass persons on a one-lane path, and persons do not step aside for
it. A person walking *towards* it on the same lane is not avoided by either: the two pass
through each other (SUMO resolves no conflict between a vehicle and an oncoming person on a
lane). Measured on the Northwestern campus extract (tests/data/northwestern, 10 min): on shared
paths the shuttle averaged 2.70 m/s against 3.33 m/s on the roads (width_gain, seed 1; set
speed 3.5 m/s), 6.4 % of its steps below 1 m/s (0.2 % on the roads); walkers ahead in its lane
going its way stayed at least 2.9 m from its front bumper, oncoming ones came within 0.05 m
(least_visited, seed 4). The test asserts > 0.3 m to every walker it follows.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from sumo_net.errors import InputError
from sumo_net.net_files import net_stem

#: Ways the shuttle may drive (``shuttle.drive``, ``--shuttle-drive``).
SHUTTLE_DRIVES: tuple[str, ...] = ("roads", "paths")

#: Default narrowest pedestrian lane (m) the shuttle drives with ``drive = "paths"``: a GEM's
#: width (about 1.40 m) plus 0.25 m clearance each side (assumption). SUMO's OpenStreetMap
#: typemap gives footways, pedestrian ways and paths 2 m lanes, so they qualify.
MIN_PATH_WIDTH_M = 1.9

#: SUMO's default lane width (m), for lanes whose width the file leaves unset.
DEFAULT_LANE_WIDTH_M = 3.2

#: Bump when the rewrite changes, so cached copies are rebuilt.
_VERSION = "1"


@dataclass(frozen=True)
class OpenedPaths:
    """What :func:`open_paths` wrote.

    Attributes
    ----------
    net : Path
        The rewritten network.
    opened : tuple of str
        SUMO edge ids whose lanes now allow the shuttle.
    added : tuple of str
        Reverse edges added for one-way footways.
    """

    net: Path
    opened: tuple[str, ...]
    added: tuple[str, ...]


def _allows(el: ET.Element, edge: ET.Element, vclass: str) -> bool:
    for e in (el, edge):
        allow, disallow = e.get("allow"), e.get("disallow")
        if allow is not None:
            toks = allow.split()
            return vclass in toks or "all" in toks
        if disallow is not None:
            return vclass not in disallow.split()
    return True


def _width(lane: ET.Element | None, edge: ET.Element) -> float:
    for e in (lane, edge):
        if e is not None and e.get("width") not in (None, "-1", "-1.00"):
            return float(e.get("width"))
    return DEFAULT_LANE_WIDTH_M


def _open(el: ET.Element, vclass: str) -> None:
    if el.get("allow") is not None:
        toks = el.get("allow", "").split()
        if vclass not in toks:
            el.set("allow", " ".join([*toks, vclass]))
    elif el.get("disallow") is not None:
        toks = [t for t in el.get("disallow", "").split() if t != vclass]
        if toks:
            el.set("disallow", " ".join(toks))
        else:
            del el.attrib["disallow"]


def _lanes(edge: ET.Element) -> list[tuple[int, ET.Element | None]]:
    n = int(edge.get("numLanes", "1"))
    given = {int(ln.get("index", "0")): ln for ln in edge.findall("lane")}
    return [(i, given.get(i)) for i in range(n)]


def rewrite_plain(edg: ET.ElementTree, con: ET.ElementTree | None, vclass: str,
                  min_width_m: float, tll: ET.ElementTree | None = None
                  ) -> tuple[list[str], list[str]]:
    """Open the walkable paths of plain-XML edges in place (steps 2 and 3 of the module
    notes; at a traffic light whose connections are dropped, its program is dropped too and
    netconvert builds the default one). Returns the opened and the added edge ids."""
    root = edg.getroot()
    edges = root.findall("edge")
    ends = {(e.get("from"), e.get("to")) for e in edges}
    ids = {e.get("id") for e in edges}
    opened: list[str] = []
    added: list[str] = []
    touched: set[str] = set()
    for e in edges:
        if "steps" in (e.get("type") or ""):
            continue
        lanes = _lanes(e)
        ped = [(i, ln) for i, ln in lanes if _allows(ln if ln is not None else e, e,
                                                      "pedestrian")]
        if not ped or any(_allows(ln if ln is not None else e, e, vclass) for _i, ln in lanes):
            continue
        wide = [(i, ln) for i, ln in ped if _width(ln, e) >= min_width_m]
        if not wide:
            continue
        for _i, ln in wide:
            target = ln if ln is not None and (ln.get("allow") is not None
                                               or ln.get("disallow") is not None) else e
            _open(target, vclass)
        opened.append(e.get("id", ""))
        touched.update((e.get("from", ""), e.get("to", "")))
        if (e.get("to"), e.get("from")) not in ends:
            rev = ET.fromstring(ET.tostring(e))
            rid = "-" + e.get("id", "")
            while rid in ids:
                rid = "-" + rid
            rev.set("id", rid)
            rev.set("from", e.get("to", ""))
            rev.set("to", e.get("from", ""))
            if rev.get("shape"):
                rev.set("shape", " ".join(reversed(rev.get("shape", "").split())))
            rev.tail = e.tail
            root.insert(list(root).index(e) + 1, rev)
            ids.add(rid)
            ends.add((e.get("to"), e.get("from")))
            added.append(rid)
    to_node = {e.get("id"): e.get("to") for e in root.findall("edge")}
    if con is not None and touched:
        croot = con.getroot()
        for tag in ("connection", "prohibition"):
            for c in list(croot.findall(tag)):
                frm = c.get("from") or (c.get("prohibitor") or "").split("->")[0]
                if to_node.get(frm) in touched:
                    croot.remove(c)
    if tll is not None and touched:
        troot = tll.getroot()
        dropped_tl: set[str] = set()
        for c in list(troot.findall("connection")):
            if to_node.get(c.get("from")) in touched:
                dropped_tl.add(c.get("tl", ""))
        for c in list(troot.findall("connection")):
            if c.get("tl") in dropped_tl:
                troot.remove(c)
        for t in list(troot.findall("tlLogic")):
            if t.get("id") in dropped_tl:
                troot.remove(t)
    return opened, added


def _netconvert() -> Path:
    import sumo  # the eclipse-sumo wheel's binaries

    return Path(sumo.SUMO_HOME) / "bin" / "netconvert"


def _run(cmd: list[str], cwd: Path, what: str, src: Path) -> None:
    env = dict(os.environ)
    try:
        import sumo

        env.setdefault("SUMO_HOME", str(sumo.SUMO_HOME))
    except ImportError:  # pragma: no cover - the wheel is a dependency
        pass
    res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, check=False)
    if res.returncode != 0:
        msg = next((ln for ln in res.stderr.splitlines() if ln.startswith("Error")),
                   res.stderr.strip().splitlines()[-1] if res.stderr.strip() else "failed")
        raise InputError(f"{src}: netconvert could not {what} ({msg})")


def open_paths(src: Path, out: Path, vclass: str,
               min_width_m: float = MIN_PATH_WIDTH_M) -> OpenedPaths:
    """Write a copy of network ``src`` whose walkable paths ``vclass`` may drive (module notes).

    Parameters
    ----------
    src : Path
        A SUMO ``.net.xml`` (or ``.net.xml.gz``); it is not changed.
    out : Path
        The ``.net.xml`` to write (may be ``src`` itself: then it is replaced).
    vclass : str
        The shuttle's SUMO vehicle class.
    min_width_m : float
        Narrowest pedestrian lane opened (m).

    Raises
    ------
    InputError
        netconvert failed on the network.
    """
    src, out = Path(src).resolve(), Path(out).resolve()
    with tempfile.TemporaryDirectory(prefix="campus-mod-paths-") as tmp:
        d = Path(tmp)
        _run([str(_netconvert()), "-s", str(src), "--plain-output-prefix", "p"], d,
             "write it as plain XML", src)
        edg = ET.parse(d / "p.edg.xml")
        con_path = d / "p.con.xml"
        con = ET.parse(con_path) if con_path.is_file() else None
        tll_path = d / "p.tll.xml"
        tll = ET.parse(tll_path) if tll_path.is_file() else None
        opened, added = rewrite_plain(edg, con, vclass, min_width_m, tll)
        edg.write(d / "p.edg.xml", encoding="UTF-8", xml_declaration=True)
        for tree, path in ((con, con_path), (tll, tll_path)):
            if tree is not None:
                tree.write(path, encoding="UTF-8", xml_declaration=True)
        _run([str(_netconvert()), "-c", "p.netccfg", "-o", "shared.net.xml"], d,
             "rebuild it with shared paths", src)
        out.parent.mkdir(parents=True, exist_ok=True)
        part = out.with_name(out.name + ".part")
        shutil.move(str(d / "shared.net.xml"), part)
        os.replace(part, out)
    return OpenedPaths(out, tuple(opened), tuple(added))


def shared_paths_net(src: Path, vclass: str, min_width_m: float = MIN_PATH_WIDTH_M,
                     cache: Path | None = None) -> OpenedPaths:
    """:func:`open_paths` of ``src`` into a cache keyed by the file's bytes, the class and the
    width (a run loads the same map many times; the user's file is never changed).

    Parameters
    ----------
    cache : Path, optional
        Directory of the copies (default: ``campus-mod-shared-paths`` in the system's
        temporary directory).
    """
    src = Path(src)
    h = hashlib.sha256()
    with open(src, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    h.update(f"{vclass}|{min_width_m!r}|{_VERSION}".encode())
    cache = cache or Path(tempfile.gettempdir()) / "campus-mod-shared-paths"
    out = cache / h.hexdigest()[:20] / f"{net_stem(src)}.paths.net.xml"
    if out.is_file():
        return OpenedPaths(out, (), ())
    return open_paths(src, out, vclass, min_width_m)
