"""The co-simulation loop's logic without SUMO: a scripted session stands in for libsumo.

The fake implements the part of :class:`sumo_net.session.SumoSession`'s public API that the
loop uses (:class:`campus_scenario.cosim.Session`): vehicles advance one edge every
``EDGE_STEPS`` steps with one junction step between edges, and stop existing when their route
runs out (as SUMO lets a vehicle arrive); persons follow scripted (road, lane position)
timelines. Nothing here starts SUMO.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pytest

from campus_scenario.cosim import CoSimulation
from campus_scenario.groundtruth import TruthRecorder
from campus_scenario.oracle import OraclePerception
from campus_scenario.policy import LeastVisited
from observer.config import ObserverConfig
from sumo_net.network import lane_edge
from sumo_net.session import NOBODY, NearbyPersons

STEP_S = 0.5
EDGE_STEPS = 6  # steps a fake vehicle spends on each edge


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
    """

    def __init__(self, persons: dict | None = None, nearby: NearbyPersons = NOBODY) -> None:
        self.time_s = 0.0
        self.persons = persons or {}
        self.nearby = nearby
        self.vehicles: dict[str, dict] = {}
        self.pending: list[str] = []
        self.calls: list[tuple] = []
        self.subscriptions: dict[str, float] = {}
        self._departed: tuple[str, ...] = ()
        self._arrived: tuple[str, ...] = ()

    # -- stepping
    def step(self) -> float:
        self.time_s = round(self.time_s + STEP_S, 9)
        for vid in self.pending:  # SUMO inserts a vehicle added "now" in the next step
            self.vehicles[vid]["alive"] = True
        self.pending = []
        for vid, v in list(self.vehicles.items()):
            if not v["alive"]:
                continue
            v["k"] += 1
            if v["k"] == EDGE_STEPS:  # leaves the edge: one step inside the junction
                if v["i"] + 1 >= len(v["route"]):
                    del self.vehicles[vid]  # the route ran out: it arrives
                    continue
                v["junction"] = True
            elif v["k"] > EDGE_STEPS:
                v["i"] += 1
                v["k"], v["junction"] = 0, False
        t = self.time_s
        self._departed = tuple(p for p, (_, _, tl, _) in self.persons.items()
                               if abs(tl[0][0] - t) < 1e-9)
        self._arrived = tuple(p for p, (_, _, _, ta) in self.persons.items()
                              if abs(ta - t) < 1e-9)
        return t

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

    def person_lane_position(self, pid: str) -> float:
        return self._where(pid)[1]

    def person_speed_factor(self, pid: str) -> float:
        return self.persons[pid][0]

    # -- vehicles
    def vehicle_id_list(self) -> tuple[str, ...]:
        return tuple(v for v, d in self.vehicles.items() if d["alive"])

    def vehicle_pose(self, vid: str) -> tuple[float, float, float]:
        v = self.vehicles[vid]
        return float(v["i"]), float(v["k"]), 0.25

    def vehicle_road(self, vid: str) -> str:
        v = self.vehicles[vid]
        return ":junction_0" if v["junction"] else v["route"][v["i"]]

    def add_vehicle(self, vid: str, edges: Sequence[str], type_id: str = "DEFAULT_VEHTYPE",
                    depart_pos: float = 0.0, speed_mps: float | None = None) -> None:
        self.calls.append(("add", self.time_s, vid, tuple(edges)))
        self.vehicles[vid] = {"route": list(edges), "i": 0, "k": 0, "junction": False,
                              "alive": False}
        self.pending.append(vid)

    def set_route(self, vid: str, edges: Sequence[str]) -> None:
        v = self.vehicles[vid]
        assert edges[0] == v["route"][v["i"]], "a new route must begin with the current edge"
        self.calls.append(("route", self.time_s, vid, tuple(edges)))
        v["route"], v["i"] = list(edges), 0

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
    loop = CoSimulation(net, LeastVisited(net), perception, truth, starts, 3.5,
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
