"""SUMO ``.net.xml`` -> the paper's pedestrian network graph (section IV-A).

A *node* is a SUMO junction that ends at least one pedestrian path. A *path* is the set of
normal SUMO edges between the same two junctions whose lanes carry walkers: a footpath edge
(``allow="pedestrian"``), or a road pair ``A->B`` / ``B->A`` with sidewalks. Every path gives
exactly two directed *links*, ``A->B`` and ``B->A`` (walkers use a footpath or sidewalk in both
directions). Walkingareas, crossings and internal edges are not links.

Link geometry rule: the centre line of the path's pedestrian lanes, i.e. the pointwise mean
(at equal normalised arclength) of every pedestrian lane's shape oriented ``FROM->TO``. For a
footpath that is the lane itself; for a straight road pair it is the road's centre line, and
its length equals the sidewalk lanes' length; on a curve it is the mean of the inner and outer
sidewalk. Like SUMO's lanes, it starts and ends where the junction's walkingarea ends, so
arclength 0 is the point where a walker enters the link.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import networkx as nx
import numpy as np
import shapely
from shapely.geometry import LineString, Polygon

from sumo_net.errors import InputError

#: SUMO vehicle class the shuttle drives as (a GEM is a small passenger vehicle).
SHUTTLE_VCLASS = "passenger"


@dataclass(frozen=True)
class Link:
    """One directed link ``FROM->TO`` of the pedestrian network.

    Attributes
    ----------
    id : str
        ``"FROM->TO"`` with SUMO junction ids.
    from_node, to_node : str
        SUMO junction ids.
    geometry : shapely.LineString
        Path centre line in the map frame (m), oriented FROM -> TO.
    length_m : float
        Length of ``geometry`` (m).
    ped_lanes : tuple of str
        SUMO lane ids that carry this link's walkers (both directions of a path share them).
    ped_edges : tuple of str
        SUMO edge ids of ``ped_lanes``.
    drive_edge : str or None
        SUMO edge the shuttle drives along FROM -> TO, or None if it cannot drive this link.
    lane_forward : tuple of bool
        For each of ``ped_lanes``: True when its edge runs FROM -> TO (walkers of this link
        walk it forward), False when it runs TO -> FROM (they walk it backward).
    walk_halfwidth_m : float
        How far from ``geometry`` walkers can be: the outer edge of the farthest pedestrian
        lane (m; e.g. 5.2 for 2 m sidewalks beside a 3.2 m road lane each side). 0 when
        unknown (synthetic networks).
    """

    id: str
    from_node: str
    to_node: str
    geometry: LineString = field(repr=False)
    length_m: float
    ped_lanes: tuple[str, ...] = ()
    ped_edges: tuple[str, ...] = ()
    drive_edge: str | None = None
    lane_forward: tuple[bool, ...] = ()
    walk_halfwidth_m: float = 0.0

    @property
    def drivable(self) -> bool:
        """Whether the shuttle can drive this link."""
        return self.drive_edge is not None

    @property
    def reverse_id(self) -> str:
        """Id of the opposite link ``TO->FROM``."""
        return link_id(self.to_node, self.from_node)

    @property
    def path_id(self) -> str:
        """Undirected path id ``A--B`` with the two junction ids sorted."""
        a, b = sorted((self.from_node, self.to_node))
        return f"{a}--{b}"


def lane_edge(lane_id: str) -> str:
    """SUMO edge id of a lane id (``"3to7_0"`` -> ``"3to7"``)."""
    return lane_id.rsplit("_", 1)[0]


def link_id(from_node: str, to_node: str) -> str:
    """Directed link id ``FROM->TO``."""
    return f"{from_node}->{to_node}"


class PedestrianNetwork:
    """Nodes, directed links and buildings of a campus, as the paper's graph G = (N, L).

    Parameters
    ----------
    nodes : mapping of str to (float, float)
        Junction id -> map-frame position (m).
    links : sequence of Link
        Directed links; their order is the network's link order everywhere (arrays, CSV rows).
    buildings : sequence of shapely.Polygon, optional
        Static obstacles (m) that occlude sensors.
    drive_successors : mapping of str to tuple of str, optional
        Link id -> drivable link ids the shuttle may take next at the link's end. Defaults to
        every drivable link leaving ``TO`` except the U-turn, which is allowed only at a dead end.
    source : Path, optional
        File the network was read from.
    lane_lengths_m : mapping of str to float, optional
        SUMO pedestrian lane id -> lane length (m).
    warnings : sequence of str, optional
        Problems found while reading (shown by ``campus-mod net info``).
    """

    def __init__(
        self,
        nodes: Mapping[str, tuple[float, float]],
        links: Sequence[Link],
        buildings: Sequence[Polygon] = (),
        drive_successors: Mapping[str, tuple[str, ...]] | None = None,
        source: Path | None = None,
        warnings: Sequence[str] = (),
        lane_lengths_m: Mapping[str, float] | None = None,
    ) -> None:
        self.nodes: dict[str, tuple[float, float]] = {
            k: (float(v[0]), float(v[1])) for k, v in nodes.items()
        }
        self.links: dict[str, Link] = {}
        for lk in links:
            if lk.id in self.links:
                raise ValueError(f"duplicate link {lk.id}")
            for n in (lk.from_node, lk.to_node):
                if n not in self.nodes:
                    raise ValueError(f"link {lk.id} uses unknown node {n}")
            self.links[lk.id] = lk
        self.buildings: tuple[Polygon, ...] = tuple(buildings)
        self.source = source
        self.warnings: list[str] = list(warnings)
        #: SUMO pedestrian lane id -> SUMO's lane length (m); empty for synthetic networks.
        self.lane_lengths_m: dict[str, float] = dict(lane_lengths_m or {})
        self.graph = nx.DiGraph()
        for n, xy in self.nodes.items():
            self.graph.add_node(n, xy=xy)
        for lk in self.links.values():
            self.graph.add_edge(lk.from_node, lk.to_node, link=lk, length_m=lk.length_m)
        if drive_successors is None:
            drive_successors = self._default_drive_successors()
        self.drive_successors: dict[str, tuple[str, ...]] = {
            lid: tuple(drive_successors.get(lid, ())) for lid, lk in self.links.items()
            if lk.drivable
        }

    # -- construction helpers -------------------------------------------------------------
    @classmethod
    def from_polylines(
        cls,
        nodes: Mapping[str, tuple[float, float]],
        paths: Iterable[tuple[str, str] | tuple[str, str, Sequence[tuple[float, float]]]],
        drivable: bool | Iterable[tuple[str, str]] = True,
        buildings: Sequence[Polygon] = (),
    ) -> PedestrianNetwork:
        """Build a network without SUMO, for tests and synthetic studies.

        Parameters
        ----------
        nodes : mapping of str to (float, float)
            Node id -> position (m).
        paths : iterable
            ``(a, b)`` for a straight path between nodes, or ``(a, b, points)`` with the
            full polyline from a to b (m). Each path gives links ``a->b`` and ``b->a``.
        drivable : bool or iterable of (str, str)
            True: every link is drivable; False: none; else the directed pairs that are.
        buildings : sequence of shapely.Polygon
            Static obstacles.
        """
        drive_set: set[tuple[str, str]] | None = None
        if not isinstance(drivable, bool):
            drive_set = {(str(a), str(b)) for a, b in drivable}
        links: list[Link] = []
        for p in paths:
            a, b = str(p[0]), str(p[1])
            pts = list(p[2]) if len(p) > 2 else [nodes[a], nodes[b]]  # type: ignore[misc]
            line = LineString(pts)
            for f, t, geom in ((a, b, line), (b, a, line.reverse())):
                can = drivable if drive_set is None else (f, t) in drive_set
                links.append(
                    Link(
                        id=link_id(f, t), from_node=f, to_node=t, geometry=geom,
                        length_m=float(geom.length), ped_lanes=(), ped_edges=(),
                        drive_edge=f"{f}to{t}" if can else None,
                    )
                )
        return cls(nodes, links, buildings=buildings)

    def _default_drive_successors(self) -> dict[str, tuple[str, ...]]:
        out: dict[str, tuple[str, ...]] = {}
        for lk in self.links.values():
            if not lk.drivable:
                continue
            nxt = [
                self.graph.edges[lk.to_node, m]["link"].id
                for m in self.graph.successors(lk.to_node)
                if self.graph.edges[lk.to_node, m]["link"].drivable
            ]
            forward = [x for x in nxt if x != lk.reverse_id]
            out[lk.id] = tuple(forward if forward else nxt)
        return out

    # -- queries ------------------------------------------------------------------------------
    @property
    def node_ids(self) -> list[str]:
        """Junction ids in network order."""
        return list(self.nodes)

    @property
    def link_ids(self) -> list[str]:
        """Directed link ids in network order."""
        return list(self.links)

    def link(self, lid: str) -> Link:
        """The link with id ``lid`` (``"FROM->TO"``)."""
        try:
            return self.links[lid]
        except KeyError:
            raise KeyError(f"unknown link {lid!r}") from None

    def node_xy(self, node: str) -> np.ndarray:
        """Position of a node, shape (2,), m."""
        return np.asarray(self.nodes[node], dtype=float)

    def links_from(self, node: str) -> list[Link]:
        """Links that start at ``node``."""
        return [self.graph.edges[node, m]["link"] for m in self.graph.successors(node)]

    @property
    def drivable_links(self) -> list[Link]:
        """Links the shuttle can drive."""
        return [lk for lk in self.links.values() if lk.drivable]

    @property
    def lengths_m(self) -> np.ndarray:
        """Link lengths in network order, shape (L,), m."""
        return np.array([lk.length_m for lk in self.links.values()], dtype=float)

    @property
    def walk_halfwidth_m(self) -> float:
        """Largest :attr:`Link.walk_halfwidth_m` of the network (m; 0 when unknown)."""
        return max((lk.walk_halfwidth_m for lk in self.links.values()), default=0.0)

    @property
    def total_path_length_m(self) -> float:
        """Sum of undirected path lengths (each path counted once), m."""
        seen: dict[str, float] = {}
        for lk in self.links.values():
            seen.setdefault(lk.path_id, lk.length_m)
        return float(sum(seen.values()))

    def walker_components(self) -> list[set[str]]:
        """Strongly connected components of the node graph for walkers."""
        return [set(c) for c in nx.strongly_connected_components(self.graph)]

    def shuttle_graph(self) -> nx.DiGraph:
        """Line graph of drivable links: an arc a -> b when the shuttle may take b after a."""
        g = nx.DiGraph()
        g.add_nodes_from(self.drive_successors)
        for a, succ in self.drive_successors.items():
            g.add_edges_from((a, b) for b in succ)
        return g

    def shuttle_components(self) -> list[set[str]]:
        """Strongly connected components (sets of link ids) of the shuttle's line graph."""
        return [set(c) for c in nx.strongly_connected_components(self.shuttle_graph())]

    def isolated_nodes(self) -> list[str]:
        """Junctions with no link."""
        return [n for n in self.nodes if self.graph.degree(n) == 0]

    def __repr__(self) -> str:
        return (
            f"PedestrianNetwork({len(self.nodes)} nodes, {len(self.links)} links, "
            f"{len(self.buildings)} buildings)"
        )


# -- loading ------------------------------------------------------------------------------------
def _check_is_net(path: Path) -> None:
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected a SUMO .net.xml)")
    try:
        for _event, elem in ET.iterparse(path, events=("start",)):
            if elem.tag != "net":
                raise InputError(
                    f"{path}: not a SUMO network (root element <{elem.tag}>, expected <net>)"
                )
            return
    except ET.ParseError as exc:
        raise InputError(f"{path}: not a SUMO network (XML error: {exc})") from None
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


def read_buildings(path: Path) -> list[Polygon]:
    """Read building polygons from a SUMO ``.poly.xml``.

    Parameters
    ----------
    path : Path
        Additional file with ``<poly>`` elements (map frame, m).

    Returns
    -------
    list of shapely.Polygon
        One per ``<poly>`` with at least three points (open outlines are closed).
    """
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected a SUMO .poly.xml)")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path}: unreadable polygon file (XML error: {exc})") from None
    if root.tag != "additional":
        raise InputError(
            f"{path}: not a SUMO polygon file (root element <{root.tag}>, expected <additional>)"
        )
    polys: list[Polygon] = []
    for el in root.iter("poly"):
        pid = el.get("id", "?")
        try:
            pts = [tuple(float(c) for c in p.split(",")[:2]) for p in el.get("shape", "").split()]
        except ValueError:
            raise InputError(
                f"{path}: poly {pid!r} field 'shape': expected 'x,y x,y ...' numbers"
            ) from None
        if len(pts) < 3:
            raise InputError(f"{path}: poly {pid!r} field 'shape': expected at least 3 points")
        poly = shapely.make_valid(Polygon(pts))
        if poly.geom_type == "Polygon" and not poly.is_empty:
            polys.append(poly)
        else:
            polys.extend(g for g in getattr(poly, "geoms", []) if g.geom_type == "Polygon")
    return polys


def load_network(
    net_path: str | Path,
    poly_path: str | Path | None = None,
    vclass: str = SHUTTLE_VCLASS,
) -> PedestrianNetwork:
    """Read any SUMO network (netconvert- or netedit-written) as a :class:`PedestrianNetwork`.

    Parameters
    ----------
    net_path : str or Path
        The ``.net.xml``.
    poly_path : str or Path, optional
        Buildings. Default: ``X.poly.xml`` beside ``X.net.xml`` if it exists, else none.
    vclass : str
        SUMO vehicle class of the shuttle; a link is drivable when an edge ``FROM->TO``
        has a lane that allows it.

    Raises
    ------
    InputError
        Missing file, not a SUMO net, no pedestrian lanes, unreadable polygon file.
    """
    import sumolib  # local: keeps `import sumo_net` light

    net_path = Path(net_path)
    _check_is_net(net_path)
    try:
        net = sumolib.net.readNet(str(net_path))
    except Exception as exc:  # sumolib raises assorted SAX/attribute errors on bad nets
        raise InputError(f"{net_path}: not a readable SUMO network ({exc})") from None

    groups: dict[tuple[str, str], list] = {}
    drive: dict[tuple[str, str], str] = {}
    warnings: list[str] = []
    for e in net.getEdges(withInternal=False):
        if e.getFunction() not in ("", "normal"):
            continue
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        if a == b:
            warnings.append(f"edge {e.getID()} is a loop at junction {a}; ignored")
            continue
        ped = [ln for ln in e.getLanes() if "pedestrian" in ln.getPermissions()]
        if any(vclass in ln.getPermissions() for ln in e.getLanes()):
            drive.setdefault((a, b), e.getID())
        if ped:
            groups.setdefault(tuple(sorted((a, b))), []).append((e, ped))
        elif (a, b) in drive and drive[(a, b)] == e.getID():
            warnings.append(f"edge {e.getID()} has no pedestrian lane; not a link")
    if not groups:
        raise InputError(f"{net_path}: the network has no pedestrian lanes (no lane allows "
                         "'pedestrian'; add sidewalks or footpaths)")

    used: set[str] = set()
    links: list[Link] = []
    lane_len: dict[str, float] = {}
    for (a, b), members in groups.items():
        shapes: list[np.ndarray] = []
        lanes: list[str] = []
        widths: list[float] = []
        for _e, ped in members:
            for ln in ped:
                lane_len[ln.getID()] = float(ln.getLength())
                widths.append(float(ln.getWidth()))
        edges: list[str] = []
        fwd: list[bool] = []
        for e, ped in members:
            edges.append(e.getID())
            for ln in ped:
                pts = np.asarray(ln.getShape(), dtype=float)[:, :2]
                fwd.append(e.getFromNode().getID() == a)
                if not fwd[-1]:
                    pts = pts[::-1]
                shapes.append(pts)
                lanes.append(ln.getID())
        centre = _centre_line(shapes)
        geom = LineString(centre)
        halfwidth = max(
            float(geom.distance(LineString(sh).interpolate(0.5, normalized=True))) + w / 2.0
            for sh, w in zip(shapes, widths, strict=True)
        )
        used.update((a, b))
        for f, t, g, forward in ((a, b, geom, fwd), (b, a, geom.reverse(), [not x for x in fwd])):
            links.append(
                Link(
                    id=link_id(f, t), from_node=f, to_node=t, geometry=g,
                    length_m=float(g.length), ped_lanes=tuple(lanes), ped_edges=tuple(edges),
                    drive_edge=drive.get((f, t)), lane_forward=tuple(forward),
                    walk_halfwidth_m=round(halfwidth, 3),
                )
            )
    links.sort(key=lambda lk: _natural_key(lk.id))
    nodes: dict[str, tuple[float, float]] = {}
    for nd in sorted(net.getNodes(), key=lambda n: _natural_key(n.getID())):
        if nd.getType() == "internal":
            continue
        if nd.getID() in used or nd.getIncoming() or nd.getOutgoing():
            x, y = nd.getCoord()[:2]
            nodes[nd.getID()] = (float(x), float(y))

    edge_to_link = {lk.drive_edge: lk.id for lk in links if lk.drive_edge}
    successors: dict[str, tuple[str, ...]] = {}
    for lk in links:
        if not lk.drive_edge:
            continue
        out = []
        for nxt in net.getEdge(lk.drive_edge).getOutgoing():
            lid = edge_to_link.get(nxt.getID())
            if lid is not None and lid not in out:
                out.append(lid)
        successors[lk.id] = tuple(sorted(out, key=_natural_key))

    if poly_path is None:
        beside = net_path.with_name(net_path.name.removesuffix(".net.xml") + ".poly.xml")
        buildings = read_buildings(beside) if beside.is_file() else []
    else:
        buildings = read_buildings(Path(poly_path))

    pn = PedestrianNetwork(nodes, links, buildings=buildings, drive_successors=successors,
                           source=net_path, warnings=warnings, lane_lengths_m=lane_len)
    for n in pn.isolated_nodes():
        pn.warnings.append(f"junction {n} is isolated (no pedestrian path)")
    for lk in links:
        if lk.length_m < 5.0 and lk.from_node < lk.to_node:
            pn.warnings.append(f"path {lk.path_id} is only {lk.length_m:.1f} m long (< 5 m)")
    return pn


def _natural_key(s: str) -> tuple:
    """Sort key that orders '2' before '10' and 'n2->n10' sensibly."""
    import re

    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", s))
