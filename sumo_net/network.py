"""The paper's pedestrian network graph (section IV-A) as data: nodes, directed links, the
shuttle's drive links and the buildings that occlude its sensors.

:class:`PedestrianNetwork` holds the graph G = (N, L); :class:`Link` is one directed link
``FROM->TO`` between two decision points with its geometry (map frame, m) and the SUMO lanes
and edges its walkers use; :class:`LinkPiece` one step of a link's chain of SUMO edges;
:class:`DriveLink` one directed link of the shuttle's network. The types need neither SUMO
nor sumolib: :meth:`PedestrianNetwork.from_polylines` builds a network for tests and synthetic
studies, and :func:`sumo_net.net_reader.load_network` reads one from a SUMO ``.net.xml``
(whose module notes give the rules: which junctions are nodes, how links are chained, named
and drawn).

Link ids
    ``FROM->TO`` with node ids (:func:`link_id`); the k-th (k >= 2) of several paths between
    the same two nodes, by length, is ``FROM->TO~k`` (:attr:`Link.suffix`), its reverse link
    ``TO->FROM~k``. Links are ordered by :func:`natural_key` of their ids everywhere.
"""

from __future__ import annotations

import itertools
import re
from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import networkx as nx
import numpy as np
from shapely.geometry import LineString, Polygon

#: SUMO vehicle class the shuttle drives as. A GEM is a small low-speed vehicle; campus roads
#: are often OpenStreetMap ``highway=service``, which SUMO's OSM typemap opens to ``delivery``
#: (and bicycles, pedestrians) but not to ``passenger``. On every other road type of SUMO's OSM
#: typemaps ``delivery`` may drive where ``passenger`` may, and on authored maps a road lane
#: that only disallows pedestrians allows both, so ``delivery`` drives everything a passenger
#: car could plus the service roads (measured on the Helsinki extract of ``tests/data/osm``:
#: 30 drive links, 1,252 m, against 12 drive links, 613 m, as ``passenger``).
SHUTTLE_VCLASS = "delivery"

#: Vehicle classes a shuttle may drive as, in the order ``shuttle.vclass = "auto"`` prefers
#: them on ties (:func:`sumo_net.net_reader.choose_vclass`): :data:`SHUTTLE_VCLASS` first, then
#: the classes authors open their roads to (``passenger`` and the car-like classes that
#: ``disallow`` lists usually keep), then the larger vehicles a campus road may be open to.
SHUTTLE_VCLASSES: tuple[str, ...] = (
    SHUTTLE_VCLASS, "passenger", "private", "taxi", "evehicle", "bus", "coach", "custom1")


@dataclass(frozen=True)
class LinkPiece:
    """One step of a link's chain, in the link's direction.

    Attributes
    ----------
    kind : str
        ``"path"`` (SUMO edges carrying walkers) or ``"join"`` (the straight walk across a
        merged junction's walkingarea / crossing between two path pieces).
    ids : tuple of str
        SUMO edge ids of a path piece (1 for a footpath, 2 for a road pair); the junction id(s)
        of a join.
    start_m, length_m : float
        Where the step starts on the link's geometry and how long it is (m).
    """

    kind: str
    ids: tuple[str, ...]
    start_m: float
    length_m: float


@dataclass(frozen=True)
class Link:
    """One directed link ``FROM->TO`` of the pedestrian network.

    Attributes
    ----------
    id : str
        ``"FROM->TO"`` with node (junction) ids, ``"FROM->TO~k"`` for the k-th parallel path.
    from_node, to_node : str
        Node ids.
    geometry : shapely.LineString
        Path centre line in the map frame (m), oriented FROM -> TO.
    length_m : float
        Length of ``geometry`` (m) = the sum of :attr:`pieces`' lengths.
    ped_lanes : tuple of str
        SUMO lane ids that carry this link's walkers, in chain order FROM -> TO (both directions
        of a path share them; on a road pair the lanes of both sidewalks).
    ped_edges : tuple of str
        SUMO edge ids of ``ped_lanes`` (each once, in chain order).
    drive_edge : str or None
        First SUMO edge of :attr:`drive_edges`, or None if the shuttle cannot drive this link.
    lane_forward : tuple of bool
        For each of ``ped_lanes``: True when its edge runs FROM -> TO (walkers of this link
        walk it forward), False when it runs TO -> FROM (they walk it backward).
    walk_halfwidth_m : float
        How far from ``geometry`` walkers can be: the outer edge of the farthest pedestrian
        lane (m; e.g. 5.2 for 2 m sidewalks beside a 3.2 m road lane each side). 0 when
        unknown (synthetic networks).
    pieces : tuple of LinkPiece
        The chain FROM -> TO: path pieces and the joins between them. Empty for synthetic
        links (then the link is one piece of length ``length_m``).
    lane_piece : tuple of int
        For each of ``ped_lanes``: index into :attr:`pieces` of the piece it belongs to.
    walk_path : tuple of (str, bool)
        The SUMO edges one walker of this link walks, in order, with True where it walks the
        edge forward (the edge runs FROM -> TO; a sidewalk on the right where there is one).
    drive_edges : tuple of str
        SUMO edges the shuttle drives along this link FROM -> TO (every piece has one), or ().
    via_junctions : tuple of str
        SUMO junctions inside the link (merged degree-2 junctions and clusters), in order.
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
    pieces: tuple[LinkPiece, ...] = field(default=(), repr=False)
    lane_piece: tuple[int, ...] = ()
    walk_path: tuple[tuple[str, bool], ...] = ()
    drive_edges: tuple[str, ...] = ()
    via_junctions: tuple[str, ...] = ()

    @property
    def drivable(self) -> bool:
        """Whether the shuttle can drive this link."""
        return self.drive_edge is not None

    @property
    def suffix(self) -> str:
        """``"~k"`` of a parallel path's links, else ``""``."""
        i = self.id.rfind("~")
        return self.id[i:] if i > self.id.rfind("->") else ""

    @property
    def reverse_id(self) -> str:
        """Id of the opposite link ``TO->FROM`` (same path)."""
        return link_id(self.to_node, self.from_node) + self.suffix

    @property
    def path_id(self) -> str:
        """Undirected path id ``A--B`` (``A--B~k``) with the two node ids sorted."""
        a, b = sorted((self.from_node, self.to_node))
        return f"{a}--{b}{self.suffix}"


@dataclass(frozen=True)
class DriveLink:
    """One directed link of the shuttle's network: a chain of SUMO edges.

    Attributes
    ----------
    id : str
        ``FROM->TO`` (``~k``): the walking link's id where it drives along one.
    from_node, to_node : str
        SUMO junction ids of its ends.
    edges : tuple of str
        SUMO edge ids in driving order.
    length_m : float
        Sum of the edges' lane lengths (m; junction interiors not counted).
    link : str or None
        Id of the walking link it drives along, if any.
    reverse : str or None
        Id of the drive link that runs the same way back (the reverse edges in reverse
        order), if there is one.
    geometry : shapely.LineString or None
        The centre line of the shuttle's lanes along :attr:`edges`, joined across the
        junctions (m); None for synthetic networks.
    """

    id: str
    from_node: str
    to_node: str
    edges: tuple[str, ...]
    length_m: float
    link: str | None = None
    reverse: str | None = None
    geometry: LineString | None = field(default=None, repr=False, compare=False)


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
        Node id -> map-frame position (m).
    links : sequence of Link
        Directed links; their order is the network's link order everywhere (arrays, CSV rows).
    buildings : sequence of shapely.Polygon, optional
        Static obstacles (m) that occlude sensors.
    drive_successors : mapping of str to tuple of str, optional
        Drive link id -> drive link ids the shuttle may take next at its end. Defaults to
        every drivable link leaving ``TO`` except the U-turn, which is allowed only at a dead end.
    source : Path, optional
        File the network was read from.
    warnings : sequence of str, optional
        Problems found while reading (shown by ``campus-mod net info``).
    lane_lengths_m : mapping of str to float, optional
        SUMO pedestrian lane id -> lane length (m), every pedestrian lane of the network
        (also those inside node clusters, which belong to no link).
    drive_links : sequence of DriveLink, optional
        The shuttle's links. Default: one per drivable link, with the link's id and edges.
    node_rule : str
        Which node rule built the network (:data:`sumo_net.net_reader.NODE_RULES`, or
        ``"synthetic"``).
    node_junctions : mapping of str to tuple of str, optional
        Node id -> the SUMO junctions it stands for (more than one for a cluster).
    drive_lines : sequence of shapely.LineString, optional
        Where the shuttle can drive, as centre lines (m): the lanes of its drive links' edges
        and the junction interiors between them. Empty for synthetic networks, whose drive
        links run along their links.
    glue : mapping of str to networkx.Graph, optional
        Node id -> graph of the glue pieces inside its junction cluster (vertices SUMO
        junctions; edge attributes ``edge`` (SUMO edge id), ``from`` (the junction it starts
        at), ``length_m``), for the nodes that stand for several junctions.
    link_end_junctions : mapping of (str, str) to str, optional
        (link id, ``"from"`` | ``"to"``) -> the SUMO junction where the link starts / ends.
        With ``glue`` it lets :meth:`walk_edges` join two links that meet at different
        junctions of one cluster.
    vclass : str
        SUMO vehicle class of the shuttle's drive links.
    drive_note : str
        Why there is no drive link (empty when there are some).
    location : mapping of str to str, optional
        The net file's ``<location>`` element (its projection: ``projParameter``,
        ``netOffset``).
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
        drive_links: Sequence[DriveLink] | None = None,
        node_rule: str = "synthetic",
        node_junctions: Mapping[str, tuple[str, ...]] | None = None,
        drive_lines: Sequence[LineString] = (),
        glue: Mapping[str, nx.Graph] | None = None,
        link_end_junctions: Mapping[tuple[str, str], str] | None = None,
        vclass: str = SHUTTLE_VCLASS,
        drive_note: str = "",
        location: Mapping[str, str] | None = None,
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
        self.node_rule = node_rule
        #: SUMO vehicle class the shuttle drives as (its drive links are that class's).
        self.vclass = vclass
        #: Why the shuttle has no drive link (empty when it has some): the classes the map's
        #: lanes allow and what each candidate class lacks.
        self.drive_note = drive_note
        #: The net file's ``<location>`` attributes (``netOffset``, ``projParameter``, ...);
        #: empty for synthetic networks.
        self.location: dict[str, str] = dict(location or {})
        #: Node id -> SUMO junction ids it stands for.
        self.node_junctions: dict[str, tuple[str, ...]] = {
            n: tuple((node_junctions or {}).get(n, (n,))) for n in self.nodes}
        #: SUMO pedestrian lane id -> SUMO's lane length (m); empty for synthetic networks.
        self.lane_lengths_m: dict[str, float] = dict(lane_lengths_m or {})
        #: Node graph: an arc FROM -> TO per node pair, attribute ``link`` = the shortest link
        #: between them (the unsuffixed one), ``links`` = all parallel links, ``length_m``.
        self.graph = nx.DiGraph()
        for n, xy in self.nodes.items():
            self.graph.add_node(n, xy=xy)
        #: Node id -> graph of the glue pieces inside its junction cluster, and (link id,
        #: "from" | "to") -> the SUMO junction where the link starts / ends (used by
        #: :meth:`walk_edges`).
        self._glue: dict[str, nx.Graph] = dict(glue or {})
        self._link_end_junction: dict[tuple[str, str], str] = dict(link_end_junctions or {})
        #: Where the shuttle can drive, as centre lines (m); empty for synthetic networks.
        self.drive_lines: tuple[LineString, ...] = tuple(drive_lines)
        self._out: dict[str, list[Link]] = defaultdict(list)
        for lk in self.links.values():
            self._out[lk.from_node].append(lk)
            if self.graph.has_edge(lk.from_node, lk.to_node):
                data = self.graph.edges[lk.from_node, lk.to_node]
                data["links"].append(lk)
                if lk.length_m < data["length_m"]:
                    data.update(link=lk, length_m=lk.length_m)
            else:
                self.graph.add_edge(lk.from_node, lk.to_node, link=lk, links=[lk],
                                    length_m=lk.length_m)
        if drive_links is None:
            drive_links = [
                DriveLink(lk.id, lk.from_node, lk.to_node, lk.drive_edges or (lk.drive_edge,),
                          lk.length_m, lk.id)
                for lk in self.links.values() if lk.drivable]
        self.drive_links: dict[str, DriveLink] = {d.id: d for d in drive_links}
        if drive_successors is None:
            drive_successors = self._default_drive_successors()
        #: Drive link id -> drive link ids the shuttle may take at its end.
        self.drive_successors: dict[str, tuple[str, ...]] = {
            lid: tuple(drive_successors.get(lid, ())) for lid in self.drive_links
        }

    def projection(self):
        """The network's own projection (:class:`sumo_net.geo.MapProjection`: map frame <->
        lon/lat), or None when the net file carries none (then only the map frame exists)."""
        from sumo_net.geo import map_projection  # local: pyproj only for geo input/output

        return map_projection(self.location, str(self.source or "network"))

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
                        drive_edges=(f"{f}to{t}",) if can else (),
                    )
                )
        return cls(nodes, links, buildings=buildings)

    def _default_drive_successors(self) -> dict[str, tuple[str, ...]]:
        out: dict[str, tuple[str, ...]] = {}
        starts: dict[str, list[DriveLink]] = defaultdict(list)
        for d in self.drive_links.values():
            starts[d.from_node].append(d)
        for d in self.drive_links.values():
            nxt = [x.id for x in starts[d.to_node]]
            rev = self.links[d.link].reverse_id if d.link in self.links else None
            forward = [x for x in nxt if x != rev]
            out[d.id] = tuple(forward if forward else nxt)
        return out

    # -- queries ------------------------------------------------------------------------------
    @property
    def node_ids(self) -> list[str]:
        """Node ids in network order."""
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

    def drive_link(self, did: str) -> DriveLink:
        """The drive link with id ``did``."""
        try:
            return self.drive_links[did]
        except KeyError:
            raise KeyError(f"unknown drive link {did!r}") from None

    def drive_reverse_id(self, did: str) -> str | None:
        """Id of the way back of drive link ``did``: the reverse of its walking link when it
        drives along one, else :attr:`DriveLink.reverse` (None when there is no way back)."""
        d = self.drive_link(did)
        if d.link is not None and d.link in self.links:
            return self.links[d.link].reverse_id
        return d.reverse

    def node_xy(self, node: str) -> np.ndarray:
        """Position of a node, shape (2,), m."""
        return np.asarray(self.nodes[node], dtype=float)

    def links_from(self, node: str) -> list[Link]:
        """Links that start at ``node`` (parallel links included)."""
        return list(self._out.get(node, ()))

    @property
    def drivable_links(self) -> list[Link]:
        """Walking links the shuttle can drive along (in its strongly connected component)."""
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
        """Line graph of drive links: an arc a -> b when the shuttle may take b after a."""
        g = nx.DiGraph()
        g.add_nodes_from(self.drive_successors)
        for a, succ in self.drive_successors.items():
            g.add_edges_from((a, b) for b in succ)
        return g

    def shuttle_components(self) -> list[set[str]]:
        """Strongly connected components (sets of drive link ids) of the shuttle's line graph."""
        return [set(c) for c in nx.strongly_connected_components(self.shuttle_graph())]

    def isolated_nodes(self) -> list[str]:
        """Nodes with no link."""
        return [n for n in self.nodes if self.graph.degree(n) == 0]

    def walk_edges(self, link_ids: Sequence[str]) -> tuple[list[str], bool, bool]:
        """SUMO edges a walker following ``link_ids`` walks, and whether the first / last
        edge is walked backward.

        Each link contributes its :attr:`Link.walk_path`; between two links that meet in a
        node cluster at different junctions, the shortest chain of the cluster's glue edges is
        inserted (SUMO walks must list connected edges).

        Raises
        ------
        ValueError
            Empty route or links that are not consecutive.
        """
        if not link_ids:
            raise ValueError("empty route")
        edges: list[str] = []
        fwd: list[bool] = []
        prev: Link | None = None
        for lid in link_ids:
            lk = self.link(lid)
            if prev is not None:
                if prev.to_node != lk.from_node:
                    raise ValueError(f"{prev.id} does not lead to {lid}")
                for e, f in self._node_glue(prev, lk):
                    edges.append(e)
                    fwd.append(f)
            path = lk.walk_path or _fallback_walk_path(lk)
            for e, f in path:
                edges.append(e)
                fwd.append(f)
            prev = lk
        return edges, not fwd[0], not fwd[-1]

    def _node_glue(self, a: Link, b: Link) -> list[tuple[str, bool]]:
        if a.to_node not in self._glue:
            return []
        g, end_j = self._glue[a.to_node], self._link_end_junction
        ja, jb = end_j.get((a.id, "to")), end_j.get((b.id, "from"))
        if ja is None or jb is None or ja == jb:
            return []
        try:
            js = nx.shortest_path(g, ja, jb, weight="length_m")
        except (nx.NetworkXNoPath, nx.NodeNotFound):
            return []
        out = []
        for u, v in itertools.pairwise(js):
            e, edge_from = g.edges[u, v]["edge"], g.edges[u, v]["from"]
            out.append((e, edge_from == u))
        return out

    def __repr__(self) -> str:
        return (
            f"PedestrianNetwork({len(self.nodes)} nodes, {len(self.links)} links, "
            f"{len(self.buildings)} buildings)"
        )


def _fallback_walk_path(lk: Link) -> tuple[tuple[str, bool], ...]:
    if not lk.ped_lanes:
        return ()
    k = lk.lane_forward.index(True) if True in lk.lane_forward else 0
    return ((lane_edge(lk.ped_lanes[k]), lk.lane_forward[k]),)


def natural_key(s: str) -> tuple:
    """Sort key that orders '2' before '10' and 'n2->n10' sensibly (the order of link ids)."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", s))
