"""The co-simulation loop's logic without SUMO: a scripted session stands in for libsumo.

The fake implements the part of :class:`sumo_net.session.SumoSession`'s public API that the
loop uses (:class:`sumo_net.session_api.Session`). Vehicles drive their route at their set
speed, edge by edge with a junction between edges (by default each edge takes ``EDGE_STEPS``
steps and each junction one); like SUMO, a vehicle passes as many edges in one step as its
speed carries it over, its route keeps the passed edges in front (the route index counts
them) and it arrives, i.e. stops existing, when it drives past the end of its route. Persons
follow scripted (road, lane position) timelines. Nothing here starts SUMO.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from campus_scenario.cosim import CoSimulation
from campus_scenario.groundtruth import TruthRecorder
from campus_scenario.oracle import OraclePerception
from campus_scenario.policy import LeastVisited
from observer.config import ObserverConfig
from sumo_net.errors import InputError
from sumo_net.network import DriveLink, PedestrianNetwork, lane_edge
from sumo_net.session import NOBODY, NearbyPersons

STEP_S = 0.5
EDGE_STEPS = 6  # steps a fake vehicle spends on an edge of the default length
SPEED_MPS = 3.5
STEP_M = SPEED_MPS * STEP_S  # 1.75 m: exact in binary, so the step pattern is exact


class ScriptedSession:
    """A stand-in for SumoSession driven by scripts.

    Parameters
    ----------
    persons : dict
        person id -> (speed factor, speed (m/s), [(t_s, road, lane position), ...], arrival
        time (s)): the person departs at the first time and is on ``road`` from each time on,
        walking forward along lanes (not on ``":..."`` junction areas) at ``speed``.
    nearby : NearbyPersons
        What every subscribed vehicle sees each step.
    edge_m : dict, optional
        Edge id -> length (m); other edges are ``EDGE_STEPS`` steps of driving long.
    junction_m : float, optional
        Length of the junction between two edges (m; default one step of driving).
    """

    def __init__(self, persons: dict | None = None, nearby: NearbyPersons = NOBODY,
                 edge_m: dict[str, float] | None = None, junction_m: float = STEP_M) -> None:
        self.time_s = 0.0
        self.persons = persons or {}
        self.nearby = nearby
        self.edge_m = dict(edge_m or {})
        self.junction_m = float(junction_m)
        self.vehicles: dict[str, dict] = {}
        self.pending: list[str] = []
        self.calls: list[tuple] = []
        self.entered: dict[str, list[str]] = {}  # vehicle -> every edge it entered, in order
        self.subscriptions: dict[str, float] = {}
        self._departed: tuple[str, ...] = ()
        self._arrived: tuple[str, ...] = ()
        self._arrived_vehicles: tuple[str, ...] = ()

    def _length(self, edge: str) -> float:
        return self.edge_m.get(edge, EDGE_STEPS * STEP_M)

    # -- stepping
    def step(self) -> float:
        self.time_s = round(self.time_s + STEP_S, 9)
        for vid in self.pending:  # SUMO inserts a vehicle added "now" in the next step
            self.vehicles[vid]["alive"] = True
        self.pending = []
        arrived = []
        for vid, v in list(self.vehicles.items()):
            if v["alive"] and not self._drive(vid, v, v["speed"] * STEP_S):
                del self.vehicles[vid]  # it drove past the end of its route: it arrives
                arrived.append(vid)
        self._arrived_vehicles = tuple(arrived)
        t = self.time_s
        self._departed = tuple(p for p, (_, _, tl, _) in self.persons.items()
                               if abs(tl[0][0] - t) < 1e-9)
        self._arrived = tuple(p for p, (_, _, _, ta) in self.persons.items()
                              if abs(ta - t) < 1e-9)
        return t

    def _drive(self, vid: str, v: dict, d: float) -> bool:
        """Move ``d`` metres along the route; False when it runs out."""
        v["x"] += d
        while True:
            if not v["junction"]:
                length = self._length(v["route"][v["i"]])
                if v["x"] < length:
                    return True
                if v["i"] + 1 >= len(v["route"]):
                    return False
                v["x"] -= length
                v["junction"] = True
            if v["x"] < self.junction_m:
                return True
            v["x"] -= self.junction_m
            v["i"] += 1
            v["junction"] = False
            self.entered[vid].append(v["route"][v["i"]])

    def _where(self, pid: str) -> tuple[str, float]:
        _, speed, timeline, _ = self.persons[pid]
        t0, road, pos = timeline[0]
        for t, r, x in timeline:
            if t <= self.time_s + 1e-9:
                t0, road, pos = t, r, x
        return road, pos if road.startswith(":") else pos + speed * (self.time_s - t0)

    # -- persons
    def person_ids(self) -> np.ndarray:
        return np.array([p for p in self.persons if self._present(p)], dtype=object)

    def _present(self, pid: str) -> bool:
        _, _, timeline, t_arrive = self.persons[pid]
        return timeline[0][0] <= self.time_s + 1e-9 < t_arrive

    def departed_person_ids(self) -> tuple[str, ...]:
        return self._departed

    def arrived_person_ids(self) -> tuple[str, ...]:
        return self._arrived

    def person_road(self, pid: str) -> str:
        return self._where(pid)[0]

    def person_lane(self, pid: str) -> str:
        road = self._where(pid)[0]
        return road if road.startswith(":") else f"{road}_0"

    def person_lane_position(self, pid: str) -> float:
        return self._where(pid)[1]

    def person_speed_factor(self, pid: str) -> float:
        return self.persons[pid][0]

    # -- vehicles
    def vehicle_id_list(self) -> tuple[str, ...]:
        return tuple(v for v, d in self.vehicles.items() if d["alive"])

    def arrived_vehicle_ids(self) -> tuple[str, ...]:
        return self._arrived_vehicles

    def vehicle_pose(self, vid: str) -> tuple[float, float, float]:
        v = self.vehicles[vid]
        return float(v["i"]), float(v["x"]), 0.25

    def vehicle_road(self, vid: str) -> str:
        v = self.vehicles[vid]
        return ":junction_0" if v["junction"] else v["route"][v["i"]]

    def vehicle_route_index(self, vid: str) -> int:
        return self.vehicles[vid]["i"]

    def add_vehicle(self, vid: str, edges: Sequence[str], type_id: str = "DEFAULT_VEHTYPE",
                    depart_pos: float = 0.0, speed_mps: float | None = None) -> None:
        self.calls.append(("add", self.time_s, vid, tuple(edges)))
        self.vehicles[vid] = {"route": list(edges), "i": 0, "x": float(depart_pos),
                              "junction": False, "alive": False,
                              "speed": SPEED_MPS if speed_mps is None else speed_mps}
        self.entered[vid] = [edges[0]]
        self.pending.append(vid)

    def set_route(self, vid: str, edges: Sequence[str]) -> None:
        v = self.vehicles[vid]
        assert edges[0] == v["route"][v["i"]], "a new route must begin with the current edge"
        self.calls.append(("route", self.time_s, vid, tuple(edges)))
        # like SUMO: the passed edges stay in front, the route index is unchanged
        v["route"] = v["route"][:v["i"]] + list(edges)

    def subscribe_persons_near(self, vid: str, radius_m: float) -> None:
        self.subscriptions[vid] = radius_m

    def persons_near(self, vid: str) -> NearbyPersons:
        assert vid in self.subscriptions
        return self.nearby


class RecordingPerception(OraclePerception):
    """The oracle, also recording what the loop hands it."""

    def __init__(self) -> None:
        super().__init__(ObserverConfig(), 5.0)
        self.seen: list[tuple[float, str, tuple]] = []

    def observe(self, t_s, vehicle, pose, persons) -> None:
        self.seen.append((t_s, vehicle, pose))
        super().observe(t_s, vehicle, pose, persons)


def _loop(net, starts, warmup_steps=0, session=None, desired=1.5):
    truth = TruthRecorder(net, {lane_edge(k): v for k, v in net.lane_lengths_m.items()},
                          STEP_S, desired, 0.215)
    perception = RecordingPerception()
    loop = CoSimulation(net, LeastVisited(net), perception, truth, starts, SPEED_MPS,
                        np.random.default_rng(0), warmup_steps)
    return loop, session or ScriptedSession(), perception


def test_steering_routes_every_link_end_to_a_successor(mini_net) -> None:
    loop, s, _ = _loop(mini_net, ["1->2", "3->4"])
    n_steps = 40 * (EDGE_STEPS + 1)
    assert loop.run(s, n_steps)
    # the shuttles never ran out of route: both still drive after 40 links
    assert set(s.vehicle_id_list()) == {"gem0", "gem1"}
    edge_link = {lk.drive_edge: lk.id for lk in mini_net.drivable_links}
    routes = [c for c in s.calls if c[0] == "route"]
    adds = [c for c in s.calls if c[0] == "add"]
    assert [a[2] for a in adds] == ["gem0", "gem1"] and all(a[1] == 0.0 for a in adds)
    for *_, (cur, nxt) in routes:
        # [current, next] with next a drivable successor of the current link
        assert edge_link[nxt] in mini_net.drive_successors[edge_link[cur]]
    # one routing per edge entered: a fake vehicle enters a new edge every EDGE_STEPS + 1
    # steps; the start edge is routed at insertion and once more when the loop first sees it
    per_vehicle = {v: sum(1 for c in routes if c[2] == v) for v in ("gem0", "gem1")}
    assert per_vehicle == dict.fromkeys(per_vehicle, 1 + n_steps // (EDGE_STEPS + 1))
    # visits: the start link and every routed link, fleet-wide
    assert sum(loop.policy.visits.values()) == 2 + len(routes)


def test_no_u_turn_unless_it_is_the_only_way(mini_net) -> None:
    loop, s, _ = _loop(mini_net, ["1->2"])
    loop.run(s, 30 * (EDGE_STEPS + 1))
    edge_link = {lk.drive_edge: lk.id for lk in mini_net.drivable_links}
    for c in s.calls:
        if c[0] == "route":
            cur, nxt = edge_link[c[3][0]], edge_link[c[3][1]]
            options = mini_net.drive_successors[cur]
            if nxt == mini_net.link(cur).reverse_id:
                assert options == (nxt,)


def test_poses_logged_every_step_after_insertion_and_perception_after_subscription(
        mini_net) -> None:
    warm = 4
    loop, s, perception = _loop(mini_net, ["1->2"], warmup_steps=warm)
    n = 20
    assert loop.run(s, n)
    add = next(c for c in s.calls if c[0] == "add")
    assert add[1] == pytest.approx(warm * STEP_S)  # inserted when the warm-up ends
    times = [p[0] for p in loop.poses]
    # SUMO shows an inserted vehicle from the next step on: one pose per later step
    assert times == pytest.approx([k * STEP_S for k in range(warm + 1, n + 1)])
    assert all(p[1] == "gem0" for p in loop.poses)
    assert s.subscriptions == {"gem0": perception.candidate_radius_m}
    # the first pose step only subscribes; perception sees every later one, with its pose
    assert [x[0] for x in perception.seen] == pytest.approx(times[1:])
    assert [x[2] for x in perception.seen] == [tuple(p[2:]) for p in loop.poses[1:]]


def test_ground_truth_entries_are_interpolated_inside_the_step(mini_net) -> None:
    # p0 departs on 1->2's sidewalk walking forward (1to2_0 from 0), crosses a walkingarea and
    # walks 2->3 (2to3_0 forward); speed factor 0.8 of 1.5 m/s = 1.2 m/s
    v = 1.2
    L = mini_net.lane_lengths_m["1to2_0"]
    t_leave = 2.0 + L / v  # reaches the end of its first lane
    t_wa = np.ceil(t_leave / STEP_S) * STEP_S
    t_next = t_wa + 3 * STEP_S  # three steps on the walkingarea, then 2to3_0
    d_next = 0.35  # already walked on 2to3_0 when first seen there
    timeline = [(2.0, "1to2", 0.0), (t_wa, ":2_w0", 1.0), (t_next, "2to3", d_next)]
    s = ScriptedSession({"p0": (0.8, v, timeline, t_next + 30.0)})
    loop, s, _ = _loop(mini_net, ["3->4"], session=s)
    loop.run(s, round((t_next + 10) / STEP_S))
    e = loop.truth.entries_frame()
    assert list(e["link"]) == ["1->2", "2->3"]
    assert e["t_s"].iloc[0] == pytest.approx(2.0)
    # first seen on 2to3 at t_next with d_next walked: it entered d_next / v earlier
    assert e["t_s"].iloc[1] == pytest.approx(t_next - d_next / v)
    assert e["speed_mps"].tolist() == pytest.approx([v, v])
    # event-driven: far fewer polls than steps on the lanes
    assert loop.truth.polls < 20


# -- real-map steering: drive links of several edges, some shorter than one step ---------------
class RecordingPolicy(LeastVisited):
    """The paper's policy, recording what the loop tells it and asks of it."""

    def __init__(self, net) -> None:
        super().__init__(net)
        self.log: list[tuple[str, str, str]] = []

    def visited(self, vehicle, link) -> None:
        self.log.append(("visited", vehicle, link))
        super().visited(vehicle, link)

    def choose(self, vehicle, link, options, rng):
        self.log.append(("choose", vehicle, link))
        return super().choose(vehicle, link, options, rng)


SQUARE = {"A": (0.0, 0.0), "B": (100.0, 0.0), "C": (100.0, 100.0), "D": (0.0, 100.0)}
#: Drive chains of the square's eight links (edges in driving order, m): most links start or
#: end with edges of 0.1-0.2 m, as at the junction clusters of an OpenStreetMap import, which
#: a 3.5 m/s shuttle passes inside one 0.5 s step together with the junction (0.3 m) after it.
SQUARE_CHAINS = {
    "A->B": [("ab0", 0.2), ("ab1", 96.0), ("ab2", 0.15)],
    "B->A": [("ba0", 0.1), ("ba1", 96.0)],
    "B->C": [("bc0", 0.2), ("bc1", 0.1), ("bc2", 95.0), ("bc3", 0.2)],
    "C->B": [("cb0", 95.0), ("cb1", 0.1)],
    "C->D": [("cd0", 0.15), ("cd1", 40.0), ("cd2", 0.2), ("cd3", 0.1), ("cd4", 50.0)],
    "D->C": [("dc0", 96.0)],
    "D->A": [("da0", 0.2), ("da1", 96.0), ("da2", 0.1)],
    "A->D": [("ad0", 0.1), ("ad1", 96.0)],
}


def _square(chains=SQUARE_CHAINS, extra_drive=()):
    """The square A-B-C-D of two-way paths whose links the shuttle drives as ``chains``, plus
    ``extra_drive`` drive links that are no walking link: (id, from, to, [(edge, m)])."""
    base = PedestrianNetwork.from_polylines(SQUARE, [("A", "B"), ("B", "C"), ("C", "D"),
                                                     ("D", "A")], drivable=False)
    links = []
    for lk in base.links.values():
        ch = chains.get(lk.id)
        links.append(replace(lk, drive_edge=ch[0][0], drive_edges=tuple(e for e, _ in ch))
                     if ch else lk)
    dls = [DriveLink(lid, lid[0], lid[-1], tuple(e for e, _ in ch), sum(m for _, m in ch), lid)
           for lid, ch in chains.items()]
    dls += [DriveLink(did, a, b, tuple(e for e, _ in ch), sum(m for _, m in ch), None)
            for did, a, b, ch in extra_drive]
    succ = {d.id: tuple(x.id for x in dls if x.from_node == d.to_node) for d in dls}
    net = PedestrianNetwork(SQUARE, links, drive_links=dls, drive_successors=succ)
    edge_m = {e: m for _lid, ch in chains.items() for e, m in ch}
    edge_m.update({e: m for *_x, ch in extra_drive for e, m in ch})
    return net, edge_m


def _drive_square(net, edge_m, starts, n_steps, policy=None, session=None):
    s = session or ScriptedSession(edge_m=edge_m, junction_m=0.3)
    truth = TruthRecorder(net, {}, STEP_S, 1.5, 0.215)
    policy = policy or RecordingPolicy(net)
    loop = CoSimulation(net, policy, RecordingPerception(), truth, starts, SPEED_MPS,
                        np.random.default_rng(0), 0)
    loop.run(s, n_steps)
    return loop, s, policy


def _links_driven(net, edges: list[str]) -> list[str]:
    """The drive links a list of entered edges runs through (each chain entered at its
    first edge)."""
    first = {d.edges[0]: d.id for d in net.drive_links.values()}
    return [first[e] for e in edges if e in first]


def test_shuttle_passing_sub_step_edges_never_runs_out_of_route() -> None:
    net, edge_m = _square()
    n_steps = 4000  # 2000 s: about 70 links each
    _, s, policy = _drive_square(net, edge_m, ["A->B", "C->D"], n_steps)
    assert set(s.vehicle_id_list()) == {"gem0", "gem1"}  # both still drive
    for vid in ("gem0", "gem1"):
        driven = _links_driven(net, s.entered[vid])
        assert len(driven) > 60
        told = [lk for what, v, lk in policy.log if what == "visited" and v == vid]
        # the start link is told twice (at insertion and when first steered), then every
        # drive link the shuttle entered, in order, each once
        assert told[0] == told[1] == driven[0]
        assert told[1:] == driven[:len(told) - 1]
        assert len(told) - 1 in (len(driven), len(driven) + 1)
    # every route handed to SUMO is the rest of the current chain plus whole chains that follow
    # one another, reaching at least two steps of driving beyond the current chain
    for _kind, _t, _vid, edges in s.calls:
        whole = _split_route(net, edges)
        for a, b in itertools.pairwise(whole):
            assert b in net.drive_successors[a]
        assert sum(net.drive_link(x).length_m for x in whole[1:]) >= 2 * STEP_M


def _split_route(net, edges) -> list[str]:
    """The drive links a route runs through: the tail of the one its first edge is on, then
    whole ones (asserting that it is made of them)."""
    d = next(d for d in net.drive_links.values() if edges[0] in d.edges)
    k = d.edges.index(edges[0])
    assert tuple(edges[:len(d.edges) - k]) == d.edges[k:]
    out, rest = [d.id], list(edges[len(d.edges) - k:])
    first = {d.edges[0]: d for d in net.drive_links.values()}
    while rest:
        d = first[rest[0]]
        assert tuple(rest[:len(d.edges)]) == d.edges
        out.append(d.id)
        rest = rest[len(d.edges):]
    return out


def test_drive_links_that_are_no_walking_link_are_driven_and_visited_by_their_ids() -> None:
    # roads without sidewalks (sidewalks mapped as separate footways): drive links of their own
    chains = {"A->B": SQUARE_CHAINS["A->B"], "B->A": SQUARE_CHAINS["B->A"]}
    extra = [("B->C~2", "B", "C", [("r0", 0.1), ("r1", 0.2)]),  # a whole link within a step
             ("C->D~2", "C", "D", [("r2", 99.0)]), ("D->A~2", "D", "A", [("r3", 0.2)]),
             ("A->D~2", "A", "D", [("r4", 99.0)]), ("D->C~2", "D", "C", [("r5", 0.15)]),
             ("C->B~2", "C", "B", [("r6", 99.0)])]
    net, edge_m = _square(chains, extra)
    loop, s, policy = _drive_square(net, edge_m, ["B->C~2"], 3000)
    assert s.vehicle_id_list() == ("gem0",)
    assert set(loop.policy.visits) == set(net.drive_links)
    assert all(v > 0 for v in loop.policy.visits.values())  # least-visited reaches them all
    assert {lk for _w, _v, lk in policy.log} <= set(net.drive_links)


def test_a_dead_end_fails_with_one_line_naming_the_drive_link() -> None:
    chains = dict(SQUARE_CHAINS)
    net, edge_m = _square(chains, [("B->X", "B", "X", [("bx", 30.0)])])
    net.drive_successors["B->X"] = ()  # a one-way stub cut at the map edge
    # drawn starts are inside the shuttle's network; this one is forced onto the stub's way
    policy = RecordingPolicy(net)
    policy.choose = lambda vehicle, link, options, rng: ("B->X" if link == "A->B" else
                                                          options[0])
    with pytest.raises(InputError, match=r"no drive link after 'B->X'") as err:
        _drive_square(net, edge_m, ["A->B"], 500, policy=policy)
    assert "\n" not in str(err.value)


class VanishingSession(ScriptedSession):
    """SUMO removes a vehicle at ``t_s`` (as when it arrives or is removed after a teleport)."""

    def __init__(self, t_s: float, **kw) -> None:
        super().__init__(**kw)
        self.t_remove = t_s

    def step(self) -> float:
        t = super().step()
        if abs(t - self.t_remove) < 1e-9:
            del self.vehicles["gem0"]
            self._arrived_vehicles = ("gem0",)
        return t


def test_a_shuttle_that_leaves_the_simulation_fails_the_run(mini_net) -> None:
    loop, _s, _ = _loop(mini_net, ["1->2"])
    s = VanishingSession(30.0)
    with pytest.raises(InputError, match=r"shuttle gem0 left the simulation at t=30.0 s on "
                       r"drive link '[0-9]->[0-9]'") as err:
        loop.run(s, 200)
    assert "\n" not in str(err.value)
    assert loop.poses[-1][0] == pytest.approx(30.0 - STEP_S)


# -- ground truth on links that are chains of pieces ---------------------------------------------
def _chain_net() -> PedestrianNetwork:
    """A -> B as a chain of three footway pieces ``e1`` (30 m), ``e2`` (0.2 m, squeezed between
    the walkingareas of junctions J1 and J2, as at an OpenStreetMap crossing) and ``e3``
    (40 m), then B -> C on one piece ``bc`` (50 m)."""
    from shapely.geometry import LineString

    from sumo_net.network import Link, LinkPiece

    nodes = {"A": (0.0, 0.0), "B": (80.0, 0.0), "C": (80.0, 50.0)}
    lengths = {"e1_0": 30.0, "e2_0": 0.2, "e3_0": 40.0, "bc_0": 50.0}
    ab = (LinkPiece("path", ("e1",), 0.0, 30.0), LinkPiece("join", ("J1",), 30.0, 3.0),
          LinkPiece("path", ("e2",), 33.0, 0.2), LinkPiece("join", ("J2",), 33.2, 3.0),
          LinkPiece("path", ("e3",), 36.2, 40.0))
    ba = tuple(LinkPiece(p.kind, p.ids, 76.2 - p.start_m - p.length_m, p.length_m)
               for p in reversed(ab))
    line = LineString([(0.0, 0.0), (80.0, 0.0)])
    links = [
        Link("A->B", "A", "B", line, 76.2, ped_lanes=("e1_0", "e2_0", "e3_0"),
             ped_edges=("e1", "e2", "e3"), lane_forward=(True, True, True), pieces=ab,
             lane_piece=(0, 2, 4), walk_path=(("e1", True), ("e2", True), ("e3", True)),
             via_junctions=("J1", "J2")),
        Link("B->A", "B", "A", line.reverse(), 76.2, ped_lanes=("e3_0", "e2_0", "e1_0"),
             ped_edges=("e3", "e2", "e1"), lane_forward=(False, False, False), pieces=ba,
             lane_piece=(0, 2, 4), walk_path=(("e3", False), ("e2", False), ("e1", False)),
             via_junctions=("J2", "J1")),
    ]
    for f, t in (("B", "C"), ("C", "B")):
        g = LineString([nodes[f], nodes[t]])
        links.append(Link(f"{f}->{t}", f, t, g, 50.0, ped_lanes=("bc_0",), ped_edges=("bc",),
                          lane_forward=(f == "B",), pieces=(LinkPiece("path", ("bc",), 0.0,
                                                                     50.0),),
                          lane_piece=(0,), walk_path=(("bc", f == "B"),)))
    return PedestrianNetwork(nodes, links, lane_lengths_m=lengths)


def test_ground_truth_enters_a_chain_link_once_and_leaves_it_after_its_last_piece() -> None:
    net = _chain_net()
    v = 1.2  # speed factor 0.8 of 1.5 m/s
    # A->B: e1 from 2 s (30 m: 25 s), J1's walkingarea, e2 (0.2 m, crossed inside one step and
    # found on it past its middle), J2's walkingarea, e3 (40 m), B's walkingarea, then B->C
    timeline = [(2.0, "e1", 0.0), (27.0, ":J1_w0", 1.0), (28.0, "e2", 0.15),
                (28.5, ":J2_w1", 1.0), (29.5, "e3", 0.0), (63.0, ":B_w0", 1.0),
                (64.0, "bc", 0.1)]
    s = ScriptedSession({"p0": (0.8, v, timeline, 105.5)})
    truth = TruthRecorder(net, {lane_edge(k): x for k, x in net.lane_lengths_m.items()},
                          STEP_S, 1.5, 0.215)
    passed = {}
    while s.time_s < 110.0:
        s.step()
        truth.step(s)
        if s.time_s in (28.0, 29.0, 40.0, 50.0, 63.5, 80.0, 90.0):
            passed[s.time_s] = truth.passed_middle(s)
    e = truth.entries_frame()
    assert list(e["link"]) == ["A->B", "B->C"]  # one entry per link, none per piece
    assert e["t_s"].tolist() == pytest.approx([2.0, 64.0 - 0.1 / v])
    ab, bc = net.link_ids.index("A->B"), net.link_ids.index("B->C")
    # A->B is left at B's walkingarea (not at J1's or J2's, which are inside it), B->C at the
    # arrival; both after their counter pieces (e3, bc)
    assert truth.exits == [("p0", ab, 63.0, True), ("p0", bc, 105.5, True)]
    # its counter stands in the middle of e3 (the piece with the longest lane), 20 m in: the
    # back (0.215 m) passes it 20.215 m / 1.2 m/s after e3 is entered at 29.5 s, at 46.35 s
    assert passed[28.0] == {("p0", ab): False}  # on e2
    assert passed[29.0] == {("p0", ab): False}  # on J2's walkingarea
    assert passed[40.0] == {("p0", ab): False}
    assert passed[50.0] == {("p0", ab): True}
    assert passed[63.5] == {}  # on B's walkingarea: on no link
    # bc's counter (25 m in) is passed by the back at 64 + (25.215 - 0.1) / 1.2 = 84.9 s
    assert passed[80.0] == {("p0", bc): False}
    assert passed[90.0] == {("p0", bc): True}
    assert truth.passed_by({}, 70.0) == {("p0", ab)}


def _seen(pid: str, x: float) -> NearbyPersons:
    return NearbyPersons((pid,), np.array([[x, 0.0]]), np.array([1.0]), np.array([0.0]))


def test_tracker_identity_is_per_shuttle_and_breaks_after_a_gap() -> None:
    o = OraclePerception(ObserverConfig(), identity="tracker", track_gap_s=1.0)
    pose = (0.0, 0.0, 0.0)
    for k in range(5):  # seen by gem0 for 2 s
        o.observe(k * 0.5, "gem0", pose, _seen("p", 5.0))
    o.observe(4.0, "gem0", pose, _seen("p", 5.0))  # 2 s later: out of view too long
    o.observe(4.5, "gem0", pose, _seen("p", 5.0))
    o.observe(4.5, "gem1", pose, _seen("p", 5.0))  # another shuttle: its own id
    df = o.finish()
    ids = df.groupby(["vehicle_id", "track_id"]).size()
    assert list(ids.index) == [("gem0", 0), ("gem0", 1), ("gem1", 2)]
    assert list(ids) == [5, 2, 1]
    assert o.person_of_track == {0: "p", 1: "p", 2: "p"}
    # the plain oracle: one id per person, fleet-wide, no vehicle column
    plain = OraclePerception(ObserverConfig())
    for v, t in (("gem0", 0.0), ("gem0", 4.0), ("gem1", 4.5)):
        plain.observe(t, v, pose, _seen("p", 5.0))
    df = plain.finish()
    assert set(df["track_id"]) == {0} and "vehicle_id" not in df


@pytest.mark.parametrize("identity", ["person", "tracker"])
def test_oracle_batches_and_live_flushes_give_the_tracks_of_one_batch(identity) -> None:
    """Processing the kept steps every few steps (bounded memory) and flushing for a live
    view give exactly the tracks of one batch over the whole run."""
    rng = np.random.default_rng(5)
    steps = []
    for k in range(300):
        ids = [f"p{i}" for i in rng.choice(12, size=int(rng.integers(0, 6)), replace=False)]
        res = {pid: {0x42: (float(rng.uniform(-25, 25)), float(rng.uniform(-25, 25))),
                     0x40: float(rng.uniform(0.5, 2.0)), 0x43: float(rng.uniform(0, 360))}
               for pid in ids}
        steps.append((k * 0.1, f"gem{k % 2}", (0.0, 0.0, float(k % 7)), res))

    def tracks(batch: int, flush_every: int = 0) -> tuple[pd.DataFrame, list[pd.DataFrame]]:
        o = OraclePerception(ObserverConfig(), identity=identity, track_gap_s=0.3)
        o.batch_steps = batch
        live = []
        for k, (t, v, pose, res) in enumerate(steps):
            o.observe(t, v, pose, NearbyPersons.from_context(res) if res else NOBODY)
            if flush_every and k % flush_every == 0:
                live.append(o.flush())
        return o.finish(), live

    whole, _ = tracks(10**9)
    assert len(whole) > 100
    for batch, every in ((7, 0), (1, 0), (13, 5), (13, 40), (3, 10)):
        got, live = tracks(batch, every)
        pd.testing.assert_frame_equal(got, whole, check_exact=True)
        if live:
            seen = pd.concat([d for d in live if len(d)], ignore_index=True)
            pd.testing.assert_frame_equal(seen, whole.iloc[:len(seen)].reset_index(drop=True),
                                          check_exact=True)


@pytest.mark.parametrize("offset", [(0.0, 0.0), (3.0, 4.0), (-2.5, 1.0)])
def test_the_oracles_subscription_reaches_its_whole_sector(offset) -> None:
    # SUMO returns the persons within the radius of the shuttle's position: every point of
    # the sector (sensor at the mount offset) must lie within it, with no margin at all
    from observer.geometry import points_in_sector

    cfg = ObserverConfig(mount_offset_m=offset)
    radius = OraclePerception(cfg, candidate_margin_m=0.0).candidate_radius_m
    g = np.linspace(-30.0, 30.0, 601)
    xy = np.column_stack([a.ravel() for a in np.meshgrid(g, g)])
    for yaw in np.linspace(-np.pi, np.pi, 13):
        inside = points_in_sector(np.array([0.0, 0.0, yaw]), xy, cfg)
        assert inside.any()
        assert np.hypot(*xy[inside].T).max() <= radius + 1e-9
