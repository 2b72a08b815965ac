"""Ground truth: every walker's link-entry events, read from SUMO without polling everyone.

Reading each person's road every step costs more than SUMO's own stepping (measured: 2.7 us
per person and step against ~0.7 us for SUMO), so the recorder is event-driven. A walker on a
lane moves at its (constant) walking speed, so the step at which it can next leave the lane is
known: it is polled then, and every step only while on a walkingarea or crossing (a few
metres). When a poll finds it on a new lane, the entry time is interpolated inside the step
from the distance already walked on the lane: ``t_entry = t - d / v``. Departures are entries
into the route's first link; arrivals end the last.

A link may be a chain of pieces (:attr:`sumo_net.network.Link.pieces`: SUMO edges joined across
the walkingareas and crossings of the junctions merged into it). An entry is recorded only when
a walker's *link* changes: walking on from one piece to the next, across a walkingarea of a
junction in :attr:`~sumo_net.network.Link.via_junctions`, keeps the link; the walker exits it
after its last piece.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from campus_scenario.config import WalkerConfig
from campus_scenario.counters import counter_piece
from campus_scenario.crowd import Crowd, person_speed
from campus_scenario.demand import is_cyclist
from sumo_net.network import PedestrianNetwork, lane_edge
from sumo_net.session_api import Session

#: Speed (m/s) assumed when scheduling the next poll of a (nearly) stopped walker, so that it
#: is still polled at least every lane length / 0.05 m/s.
MIN_POLL_SPEED_MPS = 0.05


@dataclass(slots=True)
class _Walker:
    road: str
    link: int  # index of the link it is on (-1 on none: a node's walkingarea or glue lane)
    speed: float
    entry_t: float
    piece: int = -1  # index into the link's pieces of the path piece walked last
    forward: bool = True  # it walks its lane in the lane's direction


def _junction_of(road: str) -> str:
    """SUMO junction id of an internal road (``":J_w0"`` -> ``"J"``)."""
    return road[1:].rsplit("_", 1)[0]


@dataclass
class TruthRecorder:
    """Link-entry (and exit) events of every walker.

    Parameters
    ----------
    net : PedestrianNetwork
    lane_lengths : dict
        SUMO edge id -> length of its pedestrian lane (m).
    step_s : float
        SUMO step (s).
    desired_speed_mps : float
        The walkers' vType ``desiredMaxSpeed``; a walker's speed is this times its
        ``speedFactor`` (constant: the striping model runs without dawdling).
    person_length_m : float
        The walkers' vType length (m): an E1 loop counts a walker once its back has passed.
    crowd : Crowd, optional
        Drawn walkers with paths of different pace (:mod:`campus_scenario.crowd`): on entering
        each link after its first, a walker's speed is set to its pace there.
    walkers : WalkerConfig, optional
        The speed bounds, with ``crowd``.
    """

    net: PedestrianNetwork
    lane_lengths: dict[str, float]
    step_s: float
    desired_speed_mps: float
    person_length_m: float = 0.215
    entries: list[tuple[str, int, float, float]] = field(default_factory=list)
    exits: list[tuple[str, int, float, bool]] = field(default_factory=list)
    polls: int = 0
    crowd: Crowd | None = None
    walkers: WalkerConfig | None = None

    def __post_init__(self) -> None:
        self._factor = self.crowd.pace_factor() if self.crowd is not None else {}
        paced = self.crowd is not None and len(np.unique(self.crowd.link_pace_mps)) > 1
        # (edge, walked forward) -> link index, and the index of its piece in that link
        self._edge_link: dict[tuple[str, bool], int] = {}
        self._edge_piece: dict[tuple[str, bool], int] = {}
        #: per link: SUMO junctions inside it, and the piece of its counter (None: no counter)
        self._via: list[frozenset[str]] = []
        self._counter_piece: list[int | None] = []
        lane_len = self.net.lane_lengths_m
        # edges whose pedestrian lanes belong to different links (sidewalks on both sides of
        # a one-way road that end at different sides of a junction): there the walker's lane,
        # not its edge, tells its link
        owners: dict[tuple[str, bool], set[int]] = {}
        for i, lk in enumerate(self.net.links.values()):
            for lane, fwd in zip(lk.ped_lanes, lk.lane_forward, strict=True):
                owners.setdefault((lane_edge(lane), fwd), set()).add(i)
        self._split = {e for (e, _f), links in owners.items() if len(links) > 1}
        #: road key (the edge id, or the lane id on a split edge) -> pedestrian lane length (m)
        self._len = dict(self.lane_lengths)
        for i, lk in enumerate(self.net.links.values()):
            pieces = lk.lane_piece or (0,) * len(lk.ped_lanes)
            for lane, fwd, k in zip(lk.ped_lanes, lk.lane_forward, pieces, strict=True):
                key = lane if lane_edge(lane) in self._split else lane_edge(lane)
                self._edge_link[(key, fwd)] = i
                self._edge_piece[(key, fwd)] = k
                if key == lane:
                    self._len[lane] = lane_len[lane]
            self._via.append(frozenset(j.split("/")[0] for j in lk.via_junctions))
            self._counter_piece.append(counter_piece(lk, lane_len) if lane_len else None)
        self._walkers: dict[str, _Walker] = {}
        self._queue: list[tuple[float, str]] = []
        self._paced = paced
        #: (walker, link) of the passed exits among the first :attr:`_exits_seen` exits
        self._passed_exits: set[tuple[str, int]] = set()
        self._exits_seen = 0

    def step(self, s: Session, arrived: Sequence[str] | None = None,
             departed: Sequence[str] | None = None) -> None:
        """Update after one SUMO step (call once per step); ``arrived`` and ``departed``: the
        step's persons as the session would list them, when already read."""
        t = s.time_s
        for pid in s.arrived_person_ids() if arrived is None else arrived:
            w = self._walkers.pop(pid, None)
            if w is not None and w.link >= 0:
                self._exit(pid, w, t, arrived=True)
        for pid in s.departed_person_ids() if departed is None else departed:
            if not is_cyclist(pid):  # cyclists are not pedestrians: never in the truth
                self._poll(s, pid, t)
        q = self._queue
        while q and q[0][0] <= t + 1e-9:
            _, pid = heapq.heappop(q)
            if pid in self._walkers:
                self._poll(s, pid, t)

    def next_due_s(self) -> float:
        """When the next poll is due (s; infinity when none is scheduled)."""
        return self._queue[0][0] if self._queue else math.inf

    def _road(self, s: Session, pid: str) -> str:
        """Where a walker is: its road, or its lane on an edge of several links' lanes."""
        road = s.person_road(pid)
        return s.person_lane(pid) if road in self._split else road

    def _poll(self, s: Session, pid: str, t: float) -> None:
        self.polls += 1
        road = self._road(s, pid)
        w = self._walkers.get(pid)
        if w is not None and road == w.road:
            if road not in self._len:
                heapq.heappush(self._queue, (t + self.step_s, pid))
            else:
                self._schedule_on_lane(s, pid, road, t, w)
            return
        speed = w.speed if w is not None else self.desired_speed_mps * s.person_speed_factor(pid)
        if road.startswith(":") or not road:
            # on a walkingarea/crossing: poll every step until it is on its next lane
            if w is not None and w.link >= 0 and _junction_of(road) in self._via[w.link]:
                w.road = road  # inside its link, between two pieces
            else:
                if w is not None and w.link >= 0:
                    self._exit(pid, w, t)
                self._walkers[pid] = _Walker(road, -1, speed, t)
            heapq.heappush(self._queue, (t + self.step_s, pid))
            return
        pos = s.person_lane_position(pid)
        length = self._len[road]
        if w is not None and w.link >= 0:
            if self._edge_link.get((road, True)) == w.link:
                fwd: bool | None = True
            elif self._edge_link.get((road, False)) == w.link:
                fwd = False
            else:
                fwd = None
            if fwd is not None:
                # the next piece of the link it is on, walked in the link's direction (a lane
                # of a few tenths of a metre is crossed in one or two steps: its direction
                # cannot be told from where on it the walker is found)
                w.road, w.piece, w.forward = road, self._edge_piece[(road, fwd)], fwd
                self._schedule_on_lane(s, pid, road, t, w, pos=pos)
                return
            self._exit(pid, w, t)
        # a poll finds a walker within one step of the end it entered by
        forward = pos < length / 2.0
        link = self._edge_link.get((road, forward), -1)
        done = pos if forward else length - pos
        entry_t = t - done / speed if speed > 0 else t
        if self._paced and w is not None and link >= 0 and pid in self._factor:
            # a new link of its route: the walker takes up that link's pace
            assert self.crowd is not None and self.walkers is not None
            speed = person_speed(self._factor[pid], float(self.crowd.link_pace_mps[link]),
                                 self.walkers)
            s.set_person_speed(pid, speed)
        w = _Walker(road, link, speed, entry_t,
                    self._edge_piece[(road, forward)] if link >= 0 else -1, forward)
        self._walkers[pid] = w
        if link >= 0:
            self.entries.append((pid, link, entry_t, speed))
        self._schedule_on_lane(s, pid, road, t, w, pos=pos)

    def _exit(self, pid: str, w: _Walker, t: float, arrived: bool = False) -> None:
        """Walker ``pid`` has left its link ``w.link`` (at its end, or arrived there)."""
        k = self._counter_piece[w.link]
        # it passed the counter if it walked the counter piece (an arrival walked the link)
        passed = k is not None and (arrived or w.piece >= k)
        self.exits.append((pid, w.link, t, passed))

    def _schedule_on_lane(self, s: Session, pid: str, road: str, t: float, w: _Walker,
                          pos: float | None = None) -> None:
        if pos is None:
            pos = s.person_lane_position(pid)
        length = self._len[road]
        left = (length - pos) if w.forward else pos
        v = max(w.speed, MIN_POLL_SPEED_MPS)
        # first step at which it can be off the lane; at least one step ahead
        due = t + max(self.step_s, math.floor(left / v / self.step_s) * self.step_s)
        heapq.heappush(self._queue, (due, pid))

    def passed_middle(self, s: Session) -> dict[tuple[str, int], bool]:
        """Now: for each walker believed on a link, has its back passed the middle of its
        link's counter lane (the lane of the link's counter piece it walks)?

        Before the counter piece: no; after it: yes; on it: its lane position against the
        middle. The walker's road is read afresh: one that has left the lane it was last seen
        on (not yet polled) has walked that whole piece, and one SUMO no longer knows has
        walked its whole link (it arrived at the end of its last link in a step whose arrivals
        were not recorded, e.g. an interrupted one). On a link without a counter: no.
        """
        out: dict[tuple[str, int], bool] = {}
        known = set(s.person_ids())
        for pid, w in self._walkers.items():
            if w.link < 0:
                continue
            k = self._counter_piece[w.link]
            if k is None:
                out[(pid, w.link)] = False
                continue
            if pid not in known:
                out[(pid, w.link)] = True
                continue
            if w.road not in self._len or self._road(s, pid) != w.road:
                out[(pid, w.link)] = w.piece >= k  # it has walked piece w.piece to its end
                continue
            if w.piece != k:
                out[(pid, w.link)] = w.piece > k
                continue
            pos = s.person_lane_position(pid)
            mid, b = self._len[w.road] / 2.0, self.person_length_m
            out[(pid, w.link)] = pos - b >= mid if w.forward else pos + b <= mid
        return out

    def passed_by(self, snapshot: dict[tuple[str, int], bool], t_s: float) -> set[tuple[str, int]]:
        """(walker, link) pairs that had passed their link's middle at ``t_s``, given the
        :meth:`passed_middle` snapshot taken then."""
        ex = self.exits
        if ex and ex[-1][2] > t_s + 1e-9:  # asked about the past: from every exit
            done = {(p, li) for p, li, t, passed in ex if passed and t <= t_s + 1e-9}
        else:
            # exits are recorded in time order: those since the last call are added to the
            # set kept (asked every counting period, this stays linear in the exits)
            self._passed_exits.update((p, li) for p, li, _t, passed in ex[self._exits_seen:]
                                      if passed)
            self._exits_seen = len(ex)
            done = set(self._passed_exits)
        done.update(k for k, v in snapshot.items() if v)
        return done

    def exits_frame(self) -> pd.DataFrame:
        """Link exits: person, link, t_s (the step it was found off its link, or arrived),
        passed (it passed the link's counter), in time order."""
        ids = np.array(self.net.link_ids, dtype=object)
        df = pd.DataFrame(self.exits, columns=["person", "link_index", "t_s", "passed"])
        df.insert(1, "link", ids[df.pop("link_index").to_numpy(np.int64)])
        return df

    def entries_frame(self) -> pd.DataFrame:
        """truth.csv rows: person, link, from_node, to_node, t_s, speed_mps (time order)."""
        links = list(self.net.links.values())
        df = pd.DataFrame(self.entries, columns=["person", "link_index", "t_s", "speed_mps"])
        li = df["link_index"].to_numpy(np.int64)
        for col, attr in (("link", "id"), ("from_node", "from_node"), ("to_node", "to_node")):
            df[col] = np.array([getattr(lk, attr) for lk in links], dtype=object)[li]
        df = df.sort_values(["t_s", "person"], kind="stable").reset_index(drop=True)
        return df[["person", "link", "from_node", "to_node", "t_s", "speed_mps"]]


class TruthCounter:
    """Stationary counters by the counting rule (:mod:`campus_scenario.counters`) applied to
    the walkers, for a pedestrian model under which SUMO's E1 loops count no persons.

    A walker who entered link l is counted by l's counter in the period in which its back
    passed the middle of the lane of l's counter piece, during the measurement window: what
    the loop counts under striping. The recorder's :meth:`TruthRecorder.passed_middle` is
    snapshotted at every period boundary (:meth:`snapshot`, called by the loop), and each
    (walker, link) pair counted at the end is assigned to the first period after whose end it
    had passed; so the counts add up, link by link, to what ``truth.csv``'s ``passed_counter``
    column says.

    Parameters
    ----------
    truth : TruthRecorder
    period_s : float
        The counters' period (s).
    """

    def __init__(self, truth: TruthRecorder, period_s: float) -> None:
        self.truth = truth
        self.period_s = float(period_s)
        self._snapshots: list[tuple[float, set[tuple[str, int]]]] = []

    def snapshot(self, s: Session, t_s: float) -> None:
        """At a period boundary ``t_s`` (s): note which (walker, link) pairs have passed."""
        self._snapshots.append((t_s, self.truth.passed_by(self.truth.passed_middle(s), t_s)))

    def counts(self, before: set[tuple[str, int]], after: set[tuple[str, int]],
               start_s: float, end_s: float, n_links: int) -> tuple[np.ndarray, np.ndarray]:
        """Per-link counts over [start_s, end_s), as :func:`campus_scenario.counters.read_counts`
        returns them: the pairs in ``after`` (passed by ``end_s``) and not in ``before``
        (passed by ``start_s``), each in its period.

        Returns
        -------
        total : ndarray of int, shape (L,)
        per_period : ndarray of int, shape (L, P)
        """
        n_per = max(1, int(np.ceil((end_s - start_s) / self.period_s - 1e-9)))
        per = np.zeros((n_links, n_per), dtype=np.int64)
        remaining = after - before
        for t, passed in self._snapshots:
            k = round((t - start_s) / self.period_s) - 1
            if not (0 <= k < n_per - 1) or t >= end_s - 1e-9:
                continue
            hit = remaining & passed
            for _p, li in hit:
                per[li, k] += 1
            remaining -= hit
        for _p, li in remaining:
            per[li, n_per - 1] += 1
        return per.sum(axis=1), per
