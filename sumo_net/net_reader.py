"""SUMO ``.net.xml`` -> the paper's pedestrian network graph (section IV-A):
:func:`load_network` and the rules it follows.

The graph's types are in :mod:`sumo_net.network`, the buildings' reading in
:mod:`sumo_net.buildings`; this module reads SUMO networks with sumolib and joins their edges
into links.

Pieces
    A *piece* is one walkable SUMO way between two junctions: a footpath edge
    (``allow="pedestrian"``), or a road pair ``A->B`` / ``B->A`` with sidewalks. Two reverse
    edges form one pair when their raw shapes (the geometry netconvert built them from) agree
    within :data:`PAIR_TOLERANCE_M`; any other edges between the same two junctions are
    *parallel* pieces and stay apart (two different ways of an OpenStreetMap import).

Nodes (the node rule, :data:`NODE_RULES`, a parameter of :func:`load_network`)
    ``"junctions"``: every junction the author placed is a node and every piece is a path
    (hand-drawn and netedit-authored maps; the default for them).
    ``"decisions"``: nodes are decision points, as in the paper. First, junctions joined by a
    *glue* piece (one with a pedestrian lane shorter than ``glue_m``, i.e. squeezed between the
    junction shapes netconvert builds around crossings and walkingareas; on a road pair one
    sidewalk can be squeezed while the other is not, and a counter cannot count the walkers of
    the short one) form one junction cluster. A cluster
    with exactly two piece ends (degree 2 in the walking graph, glue not counted) only joins two
    pieces of one path and is merged into that path; every other cluster (a branch, a dead end)
    is a node. A path that would start and end at the same node keeps its middle junction as a
    node. The default for OpenStreetMap imports (detected from the ``highway.*`` /
    ``railway.*`` edge types netconvert's OSM typemaps give).

A node's id is its junction's id; for a cluster the natural-sort smallest junction id of the
cluster, its position the mean of the cluster's junctions.

Paths and links
    A *path* is the chain of pieces (and the junctions and clusters merged into it) between two
    nodes; it gives exactly two directed *links* ``A->B`` and ``B->A`` (walkers use footpaths
    and sidewalks in both directions). Walkingareas, crossings and internal edges are not links.

Link ids (suffix rule)
    ``FROM->TO`` with node ids. When several paths join the same two nodes, they are sorted by
    length (rounded to 1 cm; ties by their first SUMO edge id, natural order): the shortest
    keeps ``FROM->TO``, the k-th (k >= 2) is ``FROM->TO~k``, and its reverse link is
    ``TO->FROM~k``. So ``FROM->TO`` is always the shortest link between two nodes.

Link geometry rule
    Each piece's centre line is the centre line of its pedestrian lanes: the pointwise mean (at
    equal normalised arclength) of every pedestrian lane's shape oriented along the piece. For a
    footpath that is the lane itself; for a straight road pair it is the road's centre line and
    its length equals the sidewalk lanes' length. A link's geometry is its pieces' centre lines
    joined end to start; the straight joins cross the walkingareas (and crossings) of the merged
    junctions. Its length is the sum of its chain (:attr:`Link.pieces`: path pieces plus
    joins). Like SUMO's lanes, a link starts and ends where the end nodes' walkingareas end, so
    arclength 0 is the point where a walker enters the link.

Shuttle network
    *Drive links* (:class:`DriveLink`) are chains of SUMO edges with a lane for the shuttle's
    vehicle class, between drive decision points (``"junctions"``: every edge is a drive link;
    ``"decisions"``: edges are chained through junctions where the shuttle has exactly one way
    on and one way in, U-turns aside). A drive link that runs along the same edges as a walking
    link has that link's id; the others (roads without sidewalks) get ids from the same
    ``FROM->TO~k`` namespace. Only the largest strongly connected set of drive links is kept
    for the shuttle (it could get stuck anywhere else; when several components share the
    largest size, e.g. the two directions of a one-way circuit, all of them are kept); the rest
    are listed in the warnings.
"""

from __future__ import annotations

import itertools
import re
import xml.etree.ElementTree as ET
from collections import defaultdict
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Literal

import networkx as nx
import numpy as np
from shapely.geometry import LineString, Polygon

from sumo_net.buildings import read_building_polygons
from sumo_net.errors import InputError
from sumo_net.net_files import open_xml, poly_beside
from sumo_net.network import (
    SHUTTLE_VCLASS,
    SHUTTLE_VCLASSES,
    DriveLink,
    Link,
    LinkPiece,
    PedestrianNetwork,
    lane_edge,
    link_id,
    natural_key,
)

#: Node rules of :func:`load_network` (see the module notes).
NODE_RULES: tuple[str, ...] = ("junctions", "decisions")
NodeRule = Literal["auto", "junctions", "decisions"]

#: Two reverse edges are one road pair when their raw shapes are this close (Hausdorff, m).
#: netconvert gives both directions of a two-way way the same raw shape, so 1 m only absorbs
#: rounding and hand-placed shapes; distinct ways are further apart.
PAIR_TOLERANCE_M = 1.0

#: Default glue length (m) of the "decisions" rule: a pedestrian lane this short is squeezed
#: between two junction shapes (netconvert clamps such lanes to 0.1-0.2 m). Assumption: below
#: one walking stride (~0.7 m) no walker can stand on a lane between two walkingareas.
GLUE_M = 1.0


def _check_is_net(path: Path) -> dict[str, str]:
    """Check that ``path`` is a SUMO network (plain or gzipped) and return the attributes of
    its ``<location>`` element (empty when it has none)."""
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected a SUMO .net.xml)")
    try:
        with open_xml(path) as f:
            root = None
            for event, elem in ET.iterparse(f, events=("start", "end")):
                if root is None:
                    if elem.tag != "net":
                        raise InputError(f"{path}: not a SUMO network (root element "
                                         f"<{elem.tag}>, expected <net>)")
                    root = elem
                elif event == "end" and elem.tag == "location":
                    return dict(elem.attrib)
                elif event == "start" and elem.tag in ("edge", "junction"):
                    return {}
            if root is not None:
                return {}
    except ET.ParseError as exc:
        raise InputError(f"{path}: not a SUMO network (XML error: {exc})") from None
    except (OSError, EOFError) as exc:  # a truncated or corrupt gzip stream
        raise InputError(f"{path}: not a SUMO network (unreadable gzip data: {exc})") from None
    raise InputError(f"{path}: empty file (expected a SUMO .net.xml)")


def _centre_line(lines: list[np.ndarray]) -> np.ndarray:
    """Pointwise mean of polylines at equal normalised arclength, shape (m, 2)."""
    if len(lines) == 1:
        return lines[0]
    params = []
    for ln in lines:
        seg = np.hypot(*np.diff(ln, axis=0).T)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        params.append(s / s[-1] if s[-1] > 0 else np.linspace(0, 1, len(s)))
    u = np.unique(np.concatenate(params))
    acc = np.zeros((len(u), 2))
    for ln, s in zip(lines, params, strict=True):
        acc[:, 0] += np.interp(u, s, ln[:, 0])
        acc[:, 1] += np.interp(u, s, ln[:, 1])
    pts = acc / len(lines)
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-9])
    return pts[keep]



def detect_node_rule(net: Any, glue_m: float = GLUE_M) -> str:
    """The default node rule of a sumolib network (``node_rule = "auto"``).

    ``"decisions"`` for an OpenStreetMap import (edge types ``highway.*``, ``railway.*``,
    ``cycleway.*`` from netconvert's OSM typemaps) and for any map with a pedestrian lane
    shorter than ``glue_m`` between two junctions (a lane no stationary counter counts every
    walker on: an E1 loop with ``detectPersons`` misses walkers on lanes under 0.45 m at 0.1 s
    steps, see :mod:`campus_scenario.counters`; the rule merges such lanes into their
    junctions); else ``"junctions"`` (authored maps, whose junctions are the author's nodes).
    """
    for e in net.getEdges(withInternal=False):
        t = e.getType() or ""
        if t.startswith(("highway.", "railway.", "cycleway.")):
            return "decisions"
    for e in net.getEdges(withInternal=False):
        if e.getFunction() not in ("", "normal"):
            continue
        for ln in e.getLanes():
            if "pedestrian" in ln.getPermissions() and float(ln.getLength()) < glue_m:
                return "decisions"
    return "junctions"


def _normal_edges(net: Any) -> list[Any]:
    return [e for e in net.getEdges(withInternal=False) if e.getFunction() in ("", "normal")
            and e.getFromNode() is not e.getToNode()]


def drivable_part_m(net: Any, vclass: str) -> tuple[float, int]:
    """Length (m, sum of lane lengths) and edge count of the largest strongly connected set
    of SUMO edges a vehicle of ``vclass`` can drive round (edges with a lane and connections
    open to it); (0, n) when its n edges form no loop."""
    edges = [e for e in _normal_edges(net)
             if any(vclass in ln.getPermissions() for ln in e.getLanes())]
    ids = {e.getID() for e in edges}
    g = nx.DiGraph()
    for e in edges:
        g.add_node(e.getID(), length=float(e.getLength()))
        for f, cons in e.getOutgoing().items():
            if f.getID() in ids and any(
                    c.allows(vclass) and vclass in c.getFromLane().getPermissions()
                    and vclass in c.getToLane().getPermissions() for c in cons):
                g.add_edge(e.getID(), f.getID())
    best = 0.0
    for comp in nx.strongly_connected_components(g):
        if len(comp) > 1 or any(g.has_edge(x, x) for x in comp):
            best = max(best, sum(g.nodes[x]["length"] for x in comp))
    return best, len(edges)


def choose_vclass(net: Any, candidates: tuple[str, ...] = SHUTTLE_VCLASSES
                  ) -> tuple[str | None, str]:
    """The shuttle's vehicle class on a map (``shuttle.vclass = "auto"``).

    The candidate whose largest strongly connected drivable part (:func:`drivable_part_m`) is
    longest; on equal lengths (within 1 m) the first in ``candidates``' order.

    Returns
    -------
    vclass : str or None
        None when no candidate can drive a loop.
    note : str
        Why none works (empty otherwise): the classes the map's lanes allow, and for each
        candidate whether no lane allows it or its lanes form no loop.
    """
    best: tuple[float, int] | None = None
    chosen: str | None = None
    reasons: list[str] = []
    for k, c in enumerate(candidates):
        length, n = drivable_part_m(net, c)
        if length > 0 and (best is None or length > best[0] + 1.0):
            best, chosen = (length, k), c
        if length <= 0:
            reasons.append(f"{c}: no lane allows it" if n == 0 else
                           f"{c}: {n} edge(s), no loop it can drive round")
    if chosen is not None:
        return chosen, ""
    allowed = sorted({v for e in _normal_edges(net) for ln in e.getLanes()
                      for v in ln.getPermissions()})
    return None, (f"the map's lanes allow {', '.join(allowed) or 'nothing'}; "
                  + "; ".join(reasons))


def resolve_vclass(net_path: str | Path, vclass: str = "auto") -> str:
    """``vclass``, or for ``"auto"`` the class :func:`choose_vclass` picks on the network file
    (:data:`SHUTTLE_VCLASS` when none drives a loop)."""
    if vclass != "auto":
        return vclass
    import sumolib  # local: keeps `import sumo_net` light

    net_path = Path(net_path)
    _check_is_net(net_path)
    try:
        net = sumolib.net.readNet(str(net_path), withInternal=True,
                                  withPedestrianConnections=True)
    except Exception as exc:  # sumolib raises assorted SAX/attribute errors on bad nets
        raise InputError(f"{net_path}: not a readable SUMO network ({exc})") from None
    return choose_vclass(net)[0] or SHUTTLE_VCLASS


def drive_note(net: Any, vclass: str) -> str:
    """Why a fixed ``vclass`` drives nowhere on ``net`` (empty when it can drive a loop)."""
    length, n = drivable_part_m(net, vclass)
    if length > 0:
        return ""
    allowed = sorted({v for e in _normal_edges(net) for ln in e.getLanes()
                      for v in ln.getPermissions()})
    why = "no lane allows it" if n == 0 else f"its {n} edge(s) form no loop it can drive round"
    return (f"vehicle class {vclass!r}: {why} (the map's lanes allow "
            f"{', '.join(allowed) or 'nothing'}; shuttle.vclass = \"auto\" tries "
            f"{', '.join(SHUTTLE_VCLASSES)})")


@dataclass
class _Piece:
    """One walkable way between junctions ``a`` and ``b`` (a < b, string order)."""

    a: str
    b: str
    edges: list[Any]  # sumolib edges with pedestrian lanes, in file order
    lanes: list[tuple[str, bool]]  # (lane id, edge runs a -> b)
    centre: LineString  # oriented a -> b
    halfwidth: float
    lane_len_max: float
    drive: dict[tuple[str, str], str]  # (from, to) junction ids -> edge the shuttle drives
    glue: bool = False
    ja: str = ""  # SUMO junctions of a and b (a, b are walk vertices: a junction, or one
    jb: str = ""  # side "J/k" of a junction whose walkingareas are not connected)
    lane_len_min: float = 0.0  # its shortest pedestrian lane (m)


def _same_way(e: Any, f: Any) -> bool:
    """Whether reverse edges e and f are the two directions of one way."""
    ie, jf = e.getID(), f.getID()
    if ie == "-" + jf or jf == "-" + ie:
        return True
    return LineString(e.getRawShape()).hausdorff_distance(
        LineString(f.getRawShape())) <= PAIR_TOLERANCE_M


def _pieces(net: Any, vclass: str, warnings: list[str]) -> tuple[list[_Piece], list[Any]]:
    groups: dict[tuple[str, str], list[tuple[Any, list]]] = {}
    drive_edges: list[Any] = []
    no_ped: list[str] = []
    for e in net.getEdges(withInternal=False):
        if e.getFunction() not in ("", "normal"):
            continue
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        if a == b:
            warnings.append(f"edge {e.getID()} is a loop at junction {a}; ignored")
            continue
        ped = [ln for ln in e.getLanes() if "pedestrian" in ln.getPermissions()]
        if any(vclass in ln.getPermissions() for ln in e.getLanes()):
            drive_edges.append(e)
            if not ped:
                no_ped.append(e.getID())
        groups.setdefault(tuple(sorted((a, b))), []).append((e, ped))
    pieces: list[_Piece] = []
    for (a, b), members in groups.items():
        walk = [(e, ped) for e, ped in members if ped]
        if not walk:
            continue
        used: set[int] = set()
        for i, (e, _ped) in enumerate(walk):
            if i in used:
                continue
            used.add(i)
            part = [walk[i]]
            for j in range(i + 1, len(walk)):
                f = walk[j][0]
                if j not in used and f.getFromNode() is e.getToNode() and _same_way(e, f):
                    used.add(j)
                    part.append(walk[j])
                    break
            pieces.append(_make_piece(a, b, part, members, vclass))
    pieces = _split_sides(pieces, _walk_sides(net), vclass, groups)
    if no_ped:
        warnings.extend(f"edge {x} has no pedestrian lane; not a link" for x in no_ped)
    return pieces, drive_edges


def _make_piece(a: str, b: str, part: list[tuple[Any, list]], members: list[tuple[Any, list]],
                vclass: str) -> _Piece:
    shapes: list[np.ndarray] = []
    lanes: list[tuple[str, bool]] = []
    widths: list[float] = []
    lengths: list[float] = []
    for _e, ped in part:
        for ln in ped:
            widths.append(float(ln.getWidth()))
            lengths.append(float(ln.getLength()))
    for e, ped in part:
        for ln in ped:
            pts = np.asarray(ln.getShape(), dtype=float)[:, :2]
            fwd = e.getFromNode().getID() == a
            if not fwd:
                pts = pts[::-1]
            shapes.append(pts)
            lanes.append((ln.getID(), fwd))
    geom = LineString(_centre_line(shapes))
    halfwidth = max(
        float(geom.distance(LineString(sh).interpolate(0.5, normalized=True))) + w / 2.0
        for sh, w in zip(shapes, widths, strict=True)
    )
    drive: dict[tuple[str, str], str] = {}
    for e, _ped in part:
        if any(vclass in ln.getPermissions() for ln in e.getLanes()):
            drive.setdefault((e.getFromNode().getID(), e.getToNode().getID()), e.getID())
    # a reverse road edge without sidewalk still lets the shuttle drive the way back
    for f, ped in members:
        key = (f.getFromNode().getID(), f.getToNode().getID())
        if ped or key in drive or not any(vclass in ln.getPermissions() for ln in f.getLanes()):
            continue
        if any(_same_way(e, f) for e, _p in part):
            drive[key] = f.getID()
    return _Piece(a, b, [e for e, _p in part], lanes, geom, halfwidth, max(lengths), drive,
                  ja=a, jb=b, lane_len_min=min(lengths))


def _walk_sides(net: Any) -> dict[tuple[str, str], str]:
    """(normal pedestrian lane id, "s" | "e") -> walk vertex of that lane end.

    Lane ends at a junction that reach each other over its walkingareas and crossings share a
    vertex named after the junction; a junction whose walkingareas fall apart (no crossing
    between two sides of a road) gets one vertex per side: ``J``, ``J/2``, ``J/3`` ... in the
    order of their smallest lane id.
    """
    uf = _UnionFind()
    ends: dict[tuple[str, str], str] = {}

    def key(ln: Any, at_end: bool) -> str:
        if ln.getEdge().getFunction() in ("walkingarea", "crossing", "internal"):
            return ln.getID()
        return f"{ln.getID()}\0{'e' if at_end else 's'}"

    for e in net.getEdges(withInternal=True):
        normal = e.getFunction() in ("", "normal")
        for ln in e.getLanes():
            if "pedestrian" not in ln.getPermissions():
                continue
            if normal:
                ends[(ln.getID(), "s")] = e.getFromNode().getID()
                ends[(ln.getID(), "e")] = e.getToNode().getID()
                uf.find(key(ln, False))
                uf.find(key(ln, True))
            for c in ln.getOutgoing():
                to = c.getToLane()
                if "pedestrian" in to.getPermissions():
                    uf.union(key(ln, True), key(to, False))
    by_junction: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for (lane, end), j in ends.items():
        root = uf.find(f"{lane}\0{end}")
        by_junction[j][root].append(lane)
    out: dict[tuple[str, str], str] = {}
    for j, roots in by_junction.items():
        order = sorted(roots, key=lambda r: min(natural_key(x) for x in roots[r]))
        name = {r: (j if k == 0 else f"{j}/{k + 1}") for k, r in enumerate(order)}
        for (lane, end), jj in ends.items():
            if jj == j:
                out[(lane, end)] = name[uf.find(f"{lane}\0{end}")]
    return out


def _split_sides(pieces: list[_Piece], side: dict[tuple[str, str], str], vclass: str,
                 members_of: dict[tuple[str, str], list[tuple[Any, list]]]) -> list[_Piece]:
    """Give each piece its walk vertices; a piece whose lanes end at different sides of a
    junction splits into one piece per pair of sides."""
    out: list[_Piece] = []
    for p in pieces:
        groups: dict[tuple[str, str], list[str]] = {}
        for lane, fwd in p.lanes:
            sa = side.get((lane, "s" if fwd else "e"), p.a)
            sb = side.get((lane, "e" if fwd else "s"), p.b)
            groups.setdefault((sa, sb), []).append(lane)
        if len(groups) == 1:
            (sa, sb), = groups
            p.a, p.b = sa, sb
            out.append(p)
            continue
        for (sa, sb), lanes in groups.items():
            part = [(e, [ln for ln in e.getLanes() if ln.getID() in lanes]) for e in p.edges]
            q = _make_piece(p.ja, p.jb, [x for x in part if x[1]], members_of[(p.ja, p.jb)],
                            vclass)
            q.a, q.b = sa, sb
            out.append(q)
    return out


class _UnionFind:
    def __init__(self) -> None:
        self.parent: dict[str, str] = {}

    def find(self, x: str) -> str:
        p = self.parent.setdefault(x, x)
        while p != self.parent[p]:
            self.parent[p] = self.parent[self.parent[p]]
            p = self.parent[p]
        self.parent[x] = p
        return p

    def union(self, x: str, y: str) -> None:
        rx, ry = self.find(x), self.find(y)
        if rx != ry:
            self.parent[ry] = rx


@dataclass
class _Chain:
    """A path between two node clusters: pieces with their traversal direction."""

    steps: list[tuple[int, bool]]  # (piece index, traversed a -> b)
    start: str  # node cluster of the first step's start
    end: str


def _walk_chains(pieces: list[_Piece], cluster_of: dict[str, str], node_set: set[str],
                 glue_graphs: dict[str, nx.Graph]) -> tuple[list[_Chain], list[list[int]]]:
    """Follow pieces from node clusters through degree-2 clusters; also return rings (piece
    index lists of cycles that touch no node)."""
    ends: dict[str, list[tuple[int, bool]]] = defaultdict(list)  # cluster -> (piece, leaves a)
    for i, p in enumerate(pieces):
        if p.glue:
            continue
        ends[cluster_of[p.a]].append((i, True))
        ends[cluster_of[p.b]].append((i, False))
    used: set[int] = set()
    chains: list[_Chain] = []

    def follow(start: str, i: int, from_a: bool) -> _Chain:
        steps: list[tuple[int, bool]] = []
        cur_piece, cur_fwd = i, from_a
        while True:
            used.add(cur_piece)
            p = pieces[cur_piece]
            exit_j = p.b if cur_fwd else p.a
            c = cluster_of[exit_j]
            steps.append((cur_piece, cur_fwd))
            if c in node_set:
                return _Chain(steps, start, c)
            others = [(k, f) for k, f in ends[c] if k != cur_piece or (
                f != (not cur_fwd))]
            # the other piece end at this degree-2 cluster
            nxt = [(k, f) for k, f in others if k not in used]
            if not nxt:  # closed ring back into itself
                return _Chain(steps, start, c)
            k, f = nxt[0]
            enter_j = pieces[k].a if f else pieces[k].b
            if enter_j != exit_j:
                g = glue_graphs[c]
                js = nx.shortest_path(g, exit_j, enter_j, weight="length_m")
                for u, v in itertools.pairwise(js):
                    gi = g.edges[u, v]["piece"]
                    steps.append((gi, pieces[gi].a == u))
            cur_piece, cur_fwd = k, f

    for c in sorted(node_set, key=natural_key):
        for i, from_a in ends.get(c, []):
            if i in used:
                continue
            chains.append(follow(c, i, from_a))
    rings: list[list[int]] = []
    for i, p in enumerate(pieces):
        if not p.glue and i not in used:
            ch = follow(cluster_of[p.a], i, True)
            rings.append([k for k, _f in ch.steps if not pieces[k].glue])
    return chains, rings


def _compose(pieces: list[_Piece], chain: _Chain, node_of_cluster: dict[str, str],
             cluster_of: dict[str, str]) -> dict[str, Any]:
    """Geometry and lane attributes of a chain in its own direction start -> end."""
    coords: list[np.ndarray] = []
    steps: list[LinkPiece] = []
    lanes: list[str] = []
    lane_fwd: list[bool] = []
    lane_piece: list[int] = []
    edges: list[str] = []
    walk: list[tuple[str, bool]] = []
    via: list[str] = []
    s = 0.0
    single = len(chain.steps) == 1
    for n, (i, along) in enumerate(chain.steps):
        p = pieces[i]
        line = np.asarray(p.centre.coords, dtype=float)
        if not along:
            line = line[::-1]
        if n > 0:
            j = p.a if along else p.b
            gap = float(np.hypot(*(line[0] - coords[-1][-1])))
            steps.append(LinkPiece("join", (j,), s, gap))
            s += gap
            via.append(j)
        seg = float(LineString(line).length) if len(line) > 1 else 0.0
        steps.append(LinkPiece("path", tuple(e.getID() for e in p.edges), s, seg))
        s += seg
        coords.append(line)
        k_piece = len(steps) - 1
        for lane, fwd in p.lanes:
            lanes.append(lane)
            lane_fwd.append(fwd if along else not fwd)
            lane_piece.append(k_piece)
        for e in p.edges:
            if e.getID() not in edges:
                edges.append(e.getID())
        walk.append([(lane_edge(ln), f if along else not f) for ln, f in p.lanes])
    if single:
        geom = pieces[chain.steps[0][0]].centre
        if not chain.steps[0][1]:
            geom = geom.reverse()
    else:
        pts = np.vstack(coords)
        keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-9])
        pts = pts[keep]
        geom = LineString(pts if len(pts) > 1 else np.vstack([pts, pts + 1e-6]))
    return {"geometry": geom, "pieces": tuple(steps), "lanes": lanes, "lane_fwd": lane_fwd,
            "lane_piece": lane_piece, "edges": edges, "walk_opts": walk,
            "walk": _pick_walk(walk), "via": via,
            "halfwidth": max(pieces[i].halfwidth for i, _a in chain.steps)}


def _pick_walk(opts: list[list[tuple[str, bool]]]) -> list[tuple[str, bool]]:
    """Per piece, the lane walked forward if there is one (the sidewalk on the right)."""
    return [next((x for x in o if x[1]), o[0]) for o in opts]


def _reverse_attrs(d: dict[str, Any]) -> dict[str, Any]:
    steps_l: list[LinkPiece] = []
    s = 0.0
    for p in reversed(d["pieces"]):
        steps_l.append(LinkPiece(p.kind, p.ids, s, p.length_m))
        s += p.length_m
    steps = tuple(steps_l)
    n = len(d["pieces"])
    return {"geometry": d["geometry"].reverse(), "pieces": steps, "lanes": d["lanes"],
            "lane_fwd": [not f for f in d["lane_fwd"]],
            "lane_piece": [n - 1 - k for k in d["lane_piece"]], "edges": d["edges"],
            "walk_opts": [[(e, not f) for e, f in opts] for opts in reversed(d["walk_opts"])],
            "walk": _pick_walk([[(e, not f) for e, f in opts]
                                for opts in reversed(d["walk_opts"])]),
            "via": list(reversed(d["via"])), "halfwidth": d["halfwidth"]}


def _chain_drive(pieces: list[_Piece], chain: _Chain, forward: bool) -> tuple[str, ...]:
    out: list[str] = []
    steps = chain.steps if forward else list(reversed(chain.steps))
    for i, along in steps:
        p = pieces[i]
        go_ab = along == forward
        e = p.drive.get((p.ja, p.jb) if go_ab else (p.jb, p.ja))
        if e is None:
            return ()
        out.append(e)
    return tuple(out)


def _collapse(warnings: list[str], limit: int = 10) -> list[str]:
    """Keep at most ``limit`` warnings of each kind; summarise the rest in one line."""
    kinds: dict[str, list[str]] = defaultdict(list)
    order: list[str] = []
    for w in warnings:
        k = re.sub(r"\S*\d\S*", "#", w)
        if k not in kinds:
            order.append(k)
        kinds[k].append(w)
    out: list[str] = []
    for k in order:
        ws = kinds[k]
        out.extend(ws[:limit])
        if len(ws) > limit:
            out.append(f"... and {len(ws) - limit} more like: {ws[0]}")
    return out


def _drive_network(net: Any, drive_edges: list[Any], rule: str, links: list[Link],
                   warnings: list[str], vclass: str = SHUTTLE_VCLASS
                   ) -> tuple[list[DriveLink], dict[str, tuple[str, ...]], set[str]]:
    """Drive links (chains of drive edges), their successors (restricted to the largest
    strongly connected component) and the edge ids of the kept drive links."""
    ids = {e.getID() for e in drive_edges}
    by_id = {e.getID(): e for e in drive_edges}

    def is_reverse(e: Any, f: Any) -> bool:
        return f.getToNode() is e.getFromNode() and _same_way(e, f)

    out_e: dict[str, list[str]] = {}
    in_e: dict[str, list[str]] = defaultdict(list)
    for e in drive_edges:
        # a connection the shuttle may take: its lanes and the connection itself allow its
        # class (sumolib also lists the sidewalks' connections, and a connection may allow
        # only some classes, e.g. a turnaround for bicycles)
        nxt = [f.getID() for f, cons in e.getOutgoing().items() if f.getID() in ids and any(
            c.allows(vclass) and vclass in c.getFromLane().getPermissions()
            and vclass in c.getToLane().getPermissions() for c in cons)]
        out_e[e.getID()] = nxt
        for f in nxt:
            in_e[f].append(e.getID())
    cont: dict[str, str] = {}
    if rule == "decisions":
        for e in drive_edges:
            fw = [f for f in out_e[e.getID()] if not is_reverse(e, by_id[f])]
            if len(fw) == 1:
                f = fw[0]
                back = [g for g in in_e[f] if not is_reverse(by_id[f], by_id[g])]
                if back == [e.getID()] and f != e.getID():
                    cont[e.getID()] = f
    has_pred = set(cont.values())
    chains: list[list[str]] = []
    seen: set[str] = set()
    order = sorted(ids, key=natural_key)
    for start in [x for x in order if x not in has_pred] + order:
        if start in seen:
            continue
        ch = [start]
        seen.add(start)
        while ch[-1] in cont and cont[ch[-1]] not in seen:
            ch.append(cont[ch[-1]])
            seen.add(ch[-1])
        chains.append(ch)
    by_edges = {lk.drive_edges: lk.id for lk in links if lk.drive_edges}
    taken = {lk.id for lk in links}
    dls: list[DriveLink] = []
    for ch in chains:
        es = tuple(ch)
        a, b = by_id[es[0]].getFromNode().getID(), by_id[es[-1]].getToNode().getID()
        lid = by_edges.get(es)
        walk = lid
        if lid is None:
            lid, k = link_id(a, b), 1
            while lid in taken:
                k += 1
                lid = f"{link_id(a, b)}~{k}"
        taken.add(lid)
        length = float(sum(by_id[x].getLength() for x in es))
        pts = [p[:2] for x in es for p in next(
            (ln for ln in by_id[x].getLanes() if vclass in ln.getPermissions()),
            by_id[x].getLanes()[0]).getShape()]
        dls.append(DriveLink(lid, a, b, es, length, walk,
                             geometry=LineString(pts) if len(pts) > 1 else None))
    by_chain = {d.edges: d.id for d in dls}
    for i, d in enumerate(dls):
        back = []
        for x in reversed(d.edges):
            e = by_id[x]
            r = next((f for f in e.getToNode().getOutgoing()
                      if f.getID() in ids and f.getToNode() is e.getFromNode()
                      and _same_way(e, f)), None)
            if r is None:
                break
            back.append(r.getID())
        rid = by_chain.get(tuple(back)) if len(back) == len(d.edges) else None
        if rid is not None:
            dls[i] = DriveLink(d.id, d.from_node, d.to_node, d.edges, d.length_m, d.link, rid,
                               d.geometry)
    first = {d.edges[0]: d.id for d in dls}
    succ: dict[str, tuple[str, ...]] = {}
    for d in dls:
        nxt = []
        for f in out_e[d.edges[-1]]:
            s = first.get(f)
            if s is not None and s not in nxt:
                nxt.append(s)
        succ[d.id] = tuple(sorted(nxt, key=natural_key))
    g = nx.DiGraph()
    g.add_nodes_from(succ)
    for a, ss in succ.items():
        g.add_edges_from((a, b) for b in ss)
    # only components with a cycle let the shuttle drive on for ever
    comps = sorted((c for c in nx.strongly_connected_components(g)
                    if len(c) > 1 or any(x in succ[x] for x in c)),
                   key=lambda c: (-len(c), min(natural_key(x) for x in c)))
    # every component of the largest size (a one-way circuit has two, one per direction)
    keep = set().union(*(c for c in comps if len(c) == len(comps[0]))) if comps else set()
    dropped = [d.id for d in dls if d.id not in keep]
    if dls and not comps:
        warnings.append(f"the shuttle has no cycle to drive: none of the {len(dls)} edge "
                        "chain(s) open to it lies on a loop it can drive round (none is kept "
                        "as a drive link)")
    elif dropped:
        warnings.append(
            f"{len(dropped)} of {len(dls)} drive link(s) outside the shuttle's largest strongly "
            f"connected component (dead ends, one-way stubs at the map edge); the shuttle "
            f"does not use them: {', '.join(sorted(dropped, key=natural_key)[:8])}"
            + (" ..." if len(dropped) > 8 else ""))
    kept = [d for d in dls if d.id in keep]
    succ = {d.id: tuple(x for x in succ[d.id] if x in keep) for d in kept}
    kept_edges = {e for d in kept for e in d.edges}
    return kept, succ, kept_edges


def _check_junctions(net: Any, net_path: Path) -> None:
    """Every junction an edge names must be defined (with coordinates) in the file."""
    for e in net.getEdges(withInternal=False):
        for role, nd in (("from", e.getFromNode()), ("to", e.getToNode())):
            if getattr(nd, "_coord", None) is None:
                raise InputError(f"{net_path}: edge {e.getID()!r} names junction "
                                 f"{nd.getID()!r} ({role}), which the file does not define "
                                 "(expected a <junction> with x and y)")


def load_network(
    net_path: str | Path,
    poly_path: str | Path | None = None,
    vclass: str = SHUTTLE_VCLASS,
    node_rule: NodeRule = "auto",
    glue_m: float = GLUE_M,
) -> PedestrianNetwork:
    """Read any SUMO network (netconvert- or netedit-written) as a :class:`PedestrianNetwork`.

    Parameters
    ----------
    net_path : str or Path
        The ``.net.xml`` (or ``.net.xml.gz``).
    poly_path : str or Path, optional
        Buildings. Default: ``X.poly.xml`` (else ``X.poly.xml.gz``) beside the network if it
        exists, else none.
    vclass : str
        SUMO vehicle class of the shuttle; an edge is drivable when a lane allows it.
        ``"auto"``: the class that drives the largest strongly connected part of the map
        (:func:`choose_vclass`).
    node_rule : {"auto", "junctions", "decisions"}
        Which junctions are nodes (module notes). ``"auto"``: ``"decisions"`` for an
        OpenStreetMap import and for a map with pedestrian lanes shorter than ``glue_m``,
        ``"junctions"`` otherwise (:func:`detect_node_rule`).
    glue_m : float
        ``"decisions"`` only: pedestrian lanes shorter than this (m) join their junctions into
        one cluster.

    Raises
    ------
    InputError
        Missing file, not a SUMO net, no pedestrian lanes, unreadable polygon file, unknown
        node rule.
    """
    import sumolib  # local: keeps `import sumo_net` light

    net_path = Path(net_path)
    if node_rule not in ("auto", *NODE_RULES):
        raise InputError(f"node_rule {node_rule!r}: expected one of auto, "
                         f"{', '.join(NODE_RULES)}")
    location = _check_is_net(net_path)
    try:
        net = sumolib.net.readNet(str(net_path), withInternal=True,
                                  withPedestrianConnections=True)
    except KeyError as exc:  # an element without a required attribute
        raise InputError(f"{net_path}: not a readable SUMO network: an element lacks the "
                         f"attribute {exc} (expected x and y on every junction, from/to on "
                         "every edge)") from None
    except Exception as exc:  # sumolib raises assorted SAX/attribute errors on bad nets
        raise InputError(f"{net_path}: not a readable SUMO network ({exc})") from None
    _check_junctions(net, net_path)
    rule = detect_node_rule(net, glue_m) if node_rule == "auto" else node_rule
    if vclass == "auto":
        chosen, note = choose_vclass(net)
        vclass = chosen or SHUTTLE_VCLASS
    else:
        note = drive_note(net, vclass)

    warnings: list[str] = []
    pieces, drive_edges = _pieces(net, vclass, warnings)
    if not pieces:
        raise InputError(f"{net_path}: the network has no pedestrian lanes (no lane allows "
                         "'pedestrian'; add sidewalks or footpaths)")
    lane_len: dict[str, float] = {}
    for p in pieces:
        for e in p.edges:
            for ln in e.getLanes():
                if "pedestrian" in ln.getPermissions():
                    lane_len[ln.getID()] = float(ln.getLength())

    # clusters and nodes
    uf = _UnionFind()
    for p in pieces:
        uf.find(p.a)
        uf.find(p.b)
        # a piece with a lane no counter counts every walker on is inside its junctions
        if rule == "decisions" and p.lane_len_min < glue_m:
            p.glue = True
            uf.union(p.a, p.b)
    cluster_of = {j: uf.find(j) for j in list(uf.parent)}
    members: dict[str, list[str]] = defaultdict(list)
    for j, c in cluster_of.items():
        members[c].append(j)
    degree: dict[str, int] = defaultdict(int)
    for p in pieces:
        if not p.glue:
            degree[cluster_of[p.a]] += 1
            degree[cluster_of[p.b]] += 1
    glue_graphs: dict[str, nx.Graph] = defaultdict(nx.Graph)
    for i, p in enumerate(pieces):
        if p.glue:
            g = glue_graphs[cluster_of[p.a]]
            length = float(p.centre.length)
            if not g.has_edge(p.a, p.b) or g.edges[p.a, p.b]["length_m"] > length:
                g.add_edge(p.a, p.b, piece=i, length_m=length)
    if rule == "junctions":
        node_set = set(members)
    else:
        # degree 0: a cluster of glue only (a side reached by no path) is no node
        node_set = {c for c in members if degree[c] not in (0, 2)}
    while True:
        chains, rings = _walk_chains(pieces, cluster_of, node_set, glue_graphs)
        promote: set[str] = set()
        for ch in chains:
            if ch.start != ch.end:
                continue
            # a path from a node back to itself: its middle junction becomes a node
            inner = [cluster_of[pieces[i].b if along else pieces[i].a]
                     for i, along in ch.steps[:-1]]
            inner = [c for c in dict.fromkeys(inner) if c not in node_set]
            if inner:
                promote.add(inner[len(inner) // 2])
        for ring in rings:
            promote.add(cluster_of[pieces[ring[0]].a])
        if not promote:
            break
        node_set |= promote
    node_of_cluster = {c: min(members[c], key=natural_key) for c in node_set}

    # links
    links: list[Link] = []
    by_pair: dict[tuple[str, ...], list[tuple[str, str, _Chain, dict[str, Any]]]] = \
        defaultdict(list)
    for ch in chains:
        a, b = node_of_cluster[ch.start], node_of_cluster[ch.end]
        if a == b:
            # both ends in one junction cluster: a way inside the node, walked as glue
            for i, _along in ch.steps:
                p = pieces[i]
                g = glue_graphs[cluster_of[p.a]]
                if cluster_of[p.a] == cluster_of[p.b] and not g.has_edge(p.a, p.b):
                    g.add_edge(p.a, p.b, piece=i, length_m=float(p.centre.length))
            if rule == "junctions":
                warnings.append(f"path of edge {pieces[ch.steps[0][0]].edges[0].getID()} is a "
                                f"loop at node {a}; ignored")
            continue
        d = _compose(pieces, ch, node_of_cluster, cluster_of)
        if len(ch.steps) == 1:
            p = pieces[ch.steps[0][0]]
            # a single piece keeps the piece's own orientation (a < b) as the canonical one
            if not ch.steps[0][1]:
                ch = _Chain([(ch.steps[0][0], True)], ch.end, ch.start)
                d = _compose(pieces, ch, node_of_cluster, cluster_of)
                a, b = b, a
        elif b < a:
            ch = _Chain([(i, not f) for i, f in reversed(ch.steps)], ch.end, ch.start)
            d = _compose(pieces, ch, node_of_cluster, cluster_of)
            a, b = b, a
        by_pair[tuple(sorted((a, b)))].append((a, b, ch, d))
    end_junction: dict[tuple[str, str], str] = {}
    for group in by_pair.values():
        group.sort(key=lambda cd: (round(float(cd[3]["geometry"].length), 2),
                                   natural_key(cd[3]["edges"][0])))
        for k, (a, b, ch, d) in enumerate(group):
            suffix = "" if k == 0 else f"~{k + 1}"
            first, last = pieces[ch.steps[0][0]], pieces[ch.steps[-1][0]]
            j0 = first.a if ch.steps[0][1] else first.b
            j1 = last.b if ch.steps[-1][1] else last.a
            for f, t, dd, fwd, (js, jt) in ((a, b, d, True, (j0, j1)),
                                            (b, a, _reverse_attrs(d), False, (j1, j0))):
                drive = _chain_drive(pieces, ch, fwd)
                lid = link_id(f, t) + suffix
                if len(dd["pieces"]) == 1:  # the exact length of this direction's geometry
                    p0 = dd["pieces"][0]
                    dd = {**dd, "pieces": (LinkPiece(p0.kind, p0.ids, 0.0,
                                                     float(dd["geometry"].length)),)}
                end_junction[(lid, "from")], end_junction[(lid, "to")] = js, jt
                links.append(Link(
                    id=lid, from_node=f, to_node=t, geometry=dd["geometry"],
                    length_m=float(dd["geometry"].length), ped_lanes=tuple(dd["lanes"]),
                    ped_edges=tuple(dd["edges"]), drive_edge=drive[0] if drive else None,
                    lane_forward=tuple(dd["lane_fwd"]),
                    walk_halfwidth_m=round(dd["halfwidth"], 3), pieces=dd["pieces"],
                    lane_piece=tuple(dd["lane_piece"]), walk_path=tuple(dd["walk"]),
                    drive_edges=drive, via_junctions=tuple(dd["via"]),
                ))
    links.sort(key=lambda lk: natural_key(lk.id))

    # nodes
    nodes: dict[str, tuple[float, float]] = {}
    node_junctions: dict[str, tuple[str, ...]] = {}
    junction_of = {v: j for p in pieces for v, j in ((p.a, p.ja), (p.b, p.jb))}
    if rule == "junctions":
        used = {lk.from_node for lk in links}
        for nd in sorted(net.getNodes(), key=lambda n: natural_key(n.getID())):
            if nd.getType() == "internal":
                continue
            if nd.getID() in used or nd.getIncoming() or nd.getOutgoing():
                x, y = nd.getCoord()[:2]
                nodes[nd.getID()] = (float(x), float(y))
        for v in sorted(used - set(nodes), key=natural_key):  # sides "J/k" of a junction
            x, y = net.getNode(junction_of[v]).getCoord()[:2]
            nodes[v] = (float(x), float(y))
    else:
        for c in sorted(node_set, key=lambda c: natural_key(node_of_cluster[c])):
            js = sorted(members[c], key=natural_key)
            xy = np.mean([net.getNode(junction_of[j]).getCoord()[:2] for j in js], axis=0)
            nodes[node_of_cluster[c]] = (float(xy[0]), float(xy[1]))
            node_junctions[node_of_cluster[c]] = tuple(js)

    # the shuttle's network
    dls, successors, kept_edges = _drive_network(net, drive_edges, rule, links, warnings,
                                                 vclass)
    links = [lk if all(e in kept_edges for e in lk.drive_edges) else
             replace(lk, drive_edge=None, drive_edges=()) for lk in links]

    buildings: list[Polygon] = []
    if poly_path is None:
        poly_path = poly_beside(net_path)
    if poly_path is not None:
        rep = read_building_polygons(Path(poly_path))
        buildings = rep.kept
        warnings.extend(rep.warnings(Path(poly_path)))

    pn = PedestrianNetwork(
        nodes, links, buildings=buildings, drive_successors=successors, source=net_path,
        warnings=warnings, lane_lengths_m=lane_len, drive_links=dls, node_rule=rule,
        node_junctions=node_junctions, drive_lines=_drive_lines(net, kept_edges, vclass),
        glue={node_of_cluster[c]: _glue_walk_graph(glue_graphs[c], pieces)
              for c in node_set if c in glue_graphs},
        link_end_junctions=end_junction, vclass=vclass, drive_note=note,
        location=location)
    for n in pn.isolated_nodes():
        pn.warnings.append(f"junction {n} is isolated (no pedestrian path)")
    for lk in links:
        if lk.length_m < 5.0 and lk.from_node < lk.to_node:
            pn.warnings.append(f"path {lk.path_id} is only {lk.length_m:.1f} m long (< 5 m)")
    pn.warnings = _collapse(pn.warnings)
    return pn


def _drive_lines(net: Any, edges: set[str], vclass: str) -> tuple[LineString, ...]:
    """Centre lines of the shuttle's lanes on ``edges`` and of the junction lanes joining
    them (connections open to ``vclass``)."""
    out: list[LineString] = []

    def add(lane: Any) -> None:
        pts = [p[:2] for p in lane.getShape()]
        if len(pts) > 1:
            out.append(LineString(pts))

    for eid in sorted(edges, key=natural_key):
        e = net.getEdge(eid)
        for ln in e.getLanes():
            if vclass in ln.getPermissions():
                add(ln)
        for f, cons in e.getOutgoing().items():
            if f.getID() not in edges:
                continue
            for c in cons:
                via = c.getViaLaneID()
                if via and c.allows(vclass) and vclass in c.getFromLane().getPermissions():
                    add(net.getLane(via))
    return tuple(out)


def _glue_walk_graph(g: nx.Graph, pieces: list[_Piece]) -> nx.Graph:
    out = nx.Graph()
    for u, v, data in g.edges(data=True):
        p = pieces[data["piece"]]
        e = p.edges[0]
        start = u if e.getFromNode().getID() == (p.ja if p.a == u else p.jb) else v
        out.add_edge(u, v, edge=e.getID(), **{"from": start}, length_m=data["length_m"])
    return out
