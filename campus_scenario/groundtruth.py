"""Ground truth: every walker's link-entry events, read from SUMO without polling everyone.

Reading each person's road every step costs more than SUMO's own stepping (measured: 2.7 us
per person and step against ~0.7 us for SUMO), so the recorder is event-driven. A walker on a
lane moves at its (constant) walking speed, so the step at which it can next leave the lane is
known: it is polled then, and every step only while on a walkingarea or crossing (a few
metres). When a poll finds it on a new lane, the entry time is interpolated inside the step
from the distance already walked on the lane: ``t_entry = t - d / v``. Departures are entries
into the route's first link; arrivals end the last.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from campus_scenario.config import WalkerConfig
from campus_scenario.crowd import Crowd, person_speed
from sumo_net.network import PedestrianNetwork, lane_edge

if TYPE_CHECKING:
    from campus_scenario.cosim import Session


#: Speed (m/s) assumed when scheduling the next poll of a (nearly) stopped walker, so that it
#: is still polled at least every lane length / 0.05 m/s.
MIN_POLL_SPEED_MPS = 0.05


@dataclass
class _Walker:
    road: str
    link: int  # index of the link it is on (-1 on a junction)
    speed: float
    entry_t: float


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
    exits: list[tuple[str, int, float]] = field(default_factory=list)
    polls: int = 0
    crowd: Crowd | None = None
    walkers: WalkerConfig | None = None

    def __post_init__(self) -> None:
        self._factor = self.crowd.pace_factor() if self.crowd is not None else {}
        paced = self.crowd is not None and len(np.unique(self.crowd.link_pace_mps)) > 1
        # (edge, walked forward) -> link index
        self._edge_link: dict[tuple[str, bool], int] = {}
        for i, lk in enumerate(self.net.links.values()):
            for lane, fwd in zip(lk.ped_lanes, lk.lane_forward, strict=True):
                self._edge_link[(lane_edge(lane), fwd)] = i
        self._walkers: dict[str, _Walker] = {}
        self._queue: list[tuple[float, str]] = []
        self._paced = paced

    def step(self, s: Session) -> None:
        """Update after one SUMO step (call once per step)."""
        t = s.time_s
        for pid in s.arrived_person_ids():
            w = self._walkers.pop(pid, None)
            if w is not None and w.link >= 0:
                self.exits.append((pid, w.link, t))
        for pid in s.departed_person_ids():
            self._poll(s, pid, t)
        q = self._queue
        while q and q[0][0] <= t + 1e-9:
            _, pid = heapq.heappop(q)
            if pid in self._walkers:
                self._poll(s, pid, t)

    def _poll(self, s: Session, pid: str, t: float) -> None:
        self.polls += 1
        road = s.person_road(pid)
        w = self._walkers.get(pid)
        if w is not None and road == w.road:
            if w.link < 0 and road not in self.lane_lengths:
                heapq.heappush(self._queue, (t + self.step_s, pid))
            else:
                self._schedule_on_lane(s, pid, road, t, w.speed)
            return
        if w is not None and w.link >= 0:
            self.exits.append((pid, w.link, t))
        speed = w.speed if w is not None else self.desired_speed_mps * s.person_speed_factor(pid)
        if road.startswith(":") or not road:
            # on a walkingarea/crossing: poll every step until it is on its next lane
            self._walkers[pid] = _Walker(road, -1, speed, t)
            heapq.heappush(self._queue, (t + self.step_s, pid))
            return
        pos = s.person_lane_position(pid)
        length = self.lane_lengths[road]
        # a poll finds a walker within one step of the end it entered by
        forward = pos < length / 2.0
        done = pos if forward else length - pos
        entry_t = t - done / speed if speed > 0 else t
        link = self._edge_link.get((road, forward), -1)
        if self._paced and w is not None and link >= 0 and pid in self._factor:
            # a new link of its route: the walker takes up that link's pace
            assert self.crowd is not None and self.walkers is not None
            speed = person_speed(self._factor[pid], float(self.crowd.link_pace_mps[link]),
                                 self.walkers)
            s.set_person_speed(pid, speed)
        self._walkers[pid] = _Walker(road, link, speed, entry_t)
        if link >= 0:
            self.entries.append((pid, link, entry_t, speed))
        self._schedule_on_lane(s, pid, road, t, speed, pos=pos, forward=forward)

    def _schedule_on_lane(self, s: Session, pid: str, road: str, t: float, speed: float,
                          pos: float | None = None, forward: bool | None = None) -> None:
        if pos is None:
            pos = s.person_lane_position(pid)
        length = self.lane_lengths[road]
        if forward is None:
            lk = self._walkers[pid].link
            forward = lk < 0 or self._is_forward(road, lk)
        left = (length - pos) if forward else pos
        v = max(speed, MIN_POLL_SPEED_MPS)
        # first step at which it can be off the lane; at least one step ahead
        due = t + max(self.step_s, np.floor(left / v / self.step_s) * self.step_s)
        heapq.heappush(self._queue, (due, pid))

    def _is_forward(self, road: str, link: int) -> bool:
        return self._edge_link.get((road, True)) == link

    def passed_middle(self, s: Session) -> dict[tuple[str, int], bool]:
        """Now: for each walker believed on a link, has its back passed the middle of its lane?

        The walker's road is read afresh: one that has already left its link (not yet polled)
        has passed the middle, and so has one SUMO no longer knows (it arrived at the end of
        its last link in a step whose arrivals were not recorded, e.g. an interrupted one).
        """
        out: dict[tuple[str, int], bool] = {}
        known = set(s.person_ids())
        for pid, w in self._walkers.items():
            if w.link < 0:
                continue
            if pid not in known or s.person_road(pid) != w.road:
                out[(pid, w.link)] = True
                continue
            pos = s.person_lane_position(pid)
            mid, b = self.lane_lengths[w.road] / 2.0, self.person_length_m
            out[(pid, w.link)] = (pos - b >= mid if self._is_forward(w.road, w.link)
                                  else pos + b <= mid)
        return out

    def passed_by(self, snapshot: dict[tuple[str, int], bool], t_s: float) -> set[tuple[str, int]]:
        """(walker, link) pairs that had passed their link's middle at ``t_s``, given the
        :meth:`passed_middle` snapshot taken then."""
        done = {(p, li) for p, li, t in self.exits if t <= t_s + 1e-9}
        done.update(k for k, v in snapshot.items() if v)
        return done

    def entries_frame(self) -> pd.DataFrame:
        """truth.csv rows: person, link, from_node, to_node, t_s, speed_mps (time order)."""
        ids = self.net.link_ids
        df = pd.DataFrame(self.entries, columns=["person", "link_index", "t_s", "speed_mps"])
        df["link"] = [ids[i] for i in df["link_index"]]
        df["from_node"] = [self.net.link(x).from_node for x in df["link"]]
        df["to_node"] = [self.net.link(x).to_node for x in df["link"]]
        df = df.sort_values(["t_s", "person"], kind="stable").reset_index(drop=True)
        return df[["person", "link", "from_node", "to_node", "t_s", "speed_mps"]]
