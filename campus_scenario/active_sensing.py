"""Active sensing: route the shuttles where the estimates are least certain, without bias.

Why exposure, never counts
--------------------------
The moving observer estimates a link's rate as ``lambda_hat = N / T``: N walkers counted in
accepted windows of total exposure T. Given the windows, N is Poisson(lambda T) as long as
*which* windows exist does not depend on the walkers counted in them. A policy that reacts to
counts breaks this (optional stopping: leaving a link after an unusually busy pass, or
returning after an empty one, biases ``N / T``). A policy that reads the observed walkers'
speeds does too, more weakly, through the exposure speed. So this policy reads **only the
shuttles' own trajectories and the map**: the exposure a traversal of a link adds to every
link it sees is computed once, from geometry alone, with the configured mean walking speed
(:func:`exposure_gain`); the policy's state is the sum of those gains over the links driven
so far. Its decisions are then a function of its own random tie-breaks and the map, not of
the walkers, and the estimator stays unbiased under it (measured in ``experiment policy``).
(SUMO's shuttles slow down for pedestrians on crossings, which couples timing to walkers at
second order; the gains do not use it.)

What it maximises
-----------------
A link's 90 % interval has width about ``2 z sqrt(lambda / T)``: with one prior rate for every
link (the counts may not be used), the width is proportional to ``u(T) = (T + T0)^(-1/2)``.
At the end of each link the policy looks ``lookahead`` drivable links ahead (every path
without a U-turn, unless a U-turn is the only way on) and takes the first link of the path
with the largest total width reduction per second of driving,
``sum_l [u(E_l) - u(E_l + G_path,l)] / t_path``, where ``E`` is the exposure expected so far
(fleet-wide) and ``G_path`` what the path adds. Beyond that horizon it also values every
drive link ``d`` reachable without U-turns by the width reduction of ``d``'s own traversal
per second of driving to and along it (``t_to_d + t_d``, shortest drive time); when the best
such link beats every lookahead path, it heads for it (on a large map every link within the
horizon may be seen already, and the lookahead alone would circle them). Shuttles coordinate
through ``E``: each shuttle's committed next link is counted in ``E`` when the others plan, so
two shuttles do not chase the same links. ``T0`` (a pseudo-exposure, an assumption) keeps
``u`` finite for links never seen; the width's steepness at small T makes the policy favour
the least-seen (shortest) links, which bound the largest intervals.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from shapely.geometry import LineString

from observer.config import ObserverConfig
from observer.geometry import link_geometry, observed_pieces, sensor_poses
from observer.windows import accept_independent
from sumo_net.network import PedestrianNetwork

if TYPE_CHECKING:
    from campus_scenario.config import ScenarioConfig

#: Pseudo-exposure (s) of every link before it is seen: an assumption of the order of one
#: traversal's exposure, so that an unseen link is worth about as much as a link seen once.
PRIOR_EXPOSURE_S = 30.0


@dataclass(frozen=True)
class ExposureGain:
    """What one traversal of each drivable link adds to each link's exposure.

    Attributes
    ----------
    drive_ids : tuple of str
        Drivable links (rows).
    gain_s : ndarray, shape (D, L)
        Expected exposure (s) a traversal of drive link d adds to link l (network order).
    drive_time_s : ndarray, shape (D,)
        Time to drive each drive link (s).
    """

    drive_ids: tuple[str, ...]
    gain_s: np.ndarray
    drive_time_s: np.ndarray

    def row(self, drive_id: str) -> int:
        return self.drive_ids.index(drive_id)


def exposure_gain(net: PedestrianNetwork, observer: ObserverConfig, walk_speed_mps: float,
                  shuttle_speed_mps: float) -> ExposureGain:
    """Exposure each link gains when the shuttle drives each drivable link once (geometry
    only: the moving-observer windows of poses along the link at the observer's sampling
    rate, with the projected-window independence rule, at ``walk_speed_mps``).

    Parameters
    ----------
    net : PedestrianNetwork
    observer : ObserverConfig
        The sensing region and observation rate.
    walk_speed_mps : float
        The configured mean walking speed (never an observed one; see the module docstring).
    shuttle_speed_mps : float
    """
    cfg = observer.for_network(net)
    geom = link_geometry(net)
    drive = list(net.drive_successors)
    gain = np.zeros((len(drive), len(net.link_ids)))
    times = np.zeros(len(drive))
    step = shuttle_speed_mps / cfg.obs_rate_hz
    for d, did in enumerate(drive):
        line = _drive_line(net, did)
        n = max(2, int(line.length // step) + 1)
        s = np.linspace(0.0, line.length, n)
        xy = np.array([line.interpolate(x).coords[0] for x in s])
        tangent = np.gradient(xy, axis=0)
        yaw = np.arctan2(tangent[:, 1], tangent[:, 0])
        t = s / shuttle_speed_mps
        times[d] = line.length / shuttle_speed_mps
        pieces = observed_pieces(geom, sensor_poses(xy, yaw, cfg), yaw, cfg)
        if len(pieces.link) == 0:
            continue
        tp = t[pieces.pose]
        t1 = tp - pieces.x1_m / walk_speed_mps
        t2 = tp - pieces.x2_m / walk_speed_mps
        order = np.lexsort((pieces.x2_m, tp))
        keep = accept_independent(pieces.link, t1, t2, order)
        tau = (pieces.x1_m - pieces.x2_m) / walk_speed_mps
        gain[d] = np.bincount(pieces.link[keep], weights=tau[keep],
                              minlength=len(net.link_ids))
    return ExposureGain(tuple(drive), gain, times)


def _drive_line(net: PedestrianNetwork, drive_id: str) -> LineString:
    """The path the shuttle drives along a drive link: its walking link's centre line (the
    road's centre, within a lane width of the shuttle's lane); for a drive link with no
    walking link, its own lanes' centre line (a network read from SUMO), else the straight
    line between its ends (a synthetic network, whose drive links end at nodes). The ends of
    an imported map's drive links are SUMO junctions, not necessarily walking nodes."""
    if drive_id in net.links:
        return net.link(drive_id).geometry
    dl = net.drive_link(drive_id)
    if dl.geometry is not None and dl.geometry.length > 0:
        return dl.geometry
    return LineString([net.node_xy(dl.from_node), net.node_xy(dl.to_node)])


class WidthGain:
    """The active-sensing policy (see the module docstring).

    Parameters
    ----------
    net : PedestrianNetwork
    gain : ExposureGain
    lookahead : int
        Links to look ahead (>= 1).
    prior_exposure_s : float
        ``T0`` of the width model (s).
    """

    def __init__(self, net: PedestrianNetwork, gain: ExposureGain, lookahead: int = 3,
                 prior_exposure_s: float = PRIOR_EXPOSURE_S) -> None:
        if lookahead < 1:
            raise ValueError(f"lookahead must be >= 1, got {lookahead}")
        self.net = net
        self.gain = gain
        self.lookahead = int(lookahead)
        self.prior_exposure_s = float(prior_exposure_s)
        self.visits: dict[str, int] = dict.fromkeys(net.drive_successors, 0)
        self.exposure_s = np.zeros(gain.gain_s.shape[1])
        self._planned: dict[str, str] = {}  # vehicle -> its committed next link
        self._rows = {d: i for i, d in enumerate(gain.drive_ids)}

    @classmethod
    def from_config(cls, cfg: ScenarioConfig, net: PedestrianNetwork) -> WidthGain:
        """The policy's factory (:data:`campus_scenario.policies.POLICIES`): the exposure
        gains of the scenario's sensing region, mean walking speed and shuttle speed, and
        its ``shuttle.lookahead_links``."""
        gain = exposure_gain(net, cfg.observer, cfg.walkers.speed_mean_mps,
                             cfg.shuttle.speed_mps)
        return cls(net, gain, lookahead=cfg.shuttle.lookahead_links)

    def visited(self, vehicle: str, link: str) -> None:
        self.visits[link] = self.visits.get(link, 0) + 1
        self.exposure_s += self.gain.gain_s[self._rows[link]]
        if self._planned.get(vehicle) == link:
            del self._planned[vehicle]

    def _width(self, exposure: np.ndarray) -> np.ndarray:
        return 1.0 / np.sqrt(exposure + self.prior_exposure_s)

    def choose(self, vehicle: str, link: str, options: tuple[str, ...],
               rng: np.random.Generator) -> str:
        if not options:
            raise ValueError(f"the shuttle has no drivable link after {link}")
        base = self.exposure_s.copy()
        for v, planned in self._planned.items():  # the other shuttles' commitments
            if v != vehicle:
                base += self.gain.gain_s[self._rows[planned]]
        w0 = self._width(base).sum()
        best: list[str] = []
        best_value = -np.inf
        for first in self._options(link, options):
            value = self._best_path_value(first, base, w0)
            if value > best_value + 1e-12:
                best, best_value = [first], value
            elif abs(value - best_value) <= 1e-12:
                best.append(first)
        nxt = best[int(rng.integers(len(best)))] if len(best) > 1 else best[0]
        far = self._frontier(link, options, base, w0)
        if far is not None and far[1] > best_value + 1e-12:
            nxt = far[0]
        self._planned[vehicle] = nxt
        return nxt

    def _frontier(self, link: str, options: tuple[str, ...], base: np.ndarray, w0: float
                  ) -> tuple[str, float] | None:
        """Beyond the lookahead: the drive link whose own traversal reduces the widths most
        per second of driving there (shortest drive time to its start, by Dijkstra over the
        drive graph without U-turns) and its value; returns the first link towards it. On a
        large map every link within ``lookahead`` may be seen already, and then the planner
        alone would circle them."""
        import heapq

        start = self._options(link, options)
        dist: dict[str, float] = {}
        first: dict[str, str] = {}
        heap = [(0.0, o, o) for o in sorted(start)]
        heapq.heapify(heap)
        while heap:
            t, cur, hop = heapq.heappop(heap)
            if cur in dist:
                continue
            dist[cur], first[cur] = t, hop
            t_next = t + float(self.gain.drive_time_s[self._rows[cur]])
            for nxt in self._options(cur, self.net.drive_successors[cur]):
                if nxt not in dist:
                    heapq.heappush(heap, (t_next, nxt, hop))
        if not dist:
            return None
        ids = list(dist)
        rows = np.array([self._rows[d] for d in ids])
        widths = self._width(base[None, :] + self.gain.gain_s[rows]).sum(axis=1)
        times = np.array([dist[d] for d in ids]) + self.gain.drive_time_s[rows]
        value = (w0 - widths) / np.maximum(times, 1e-9)
        k = int(np.argmax(value))
        return first[ids[k]], float(value[k])

    def _options(self, link: str, options: tuple[str, ...]) -> list[str]:
        rev = self.net.link(link).reverse_id if link in self.net.links else None
        return [o for o in options if o != rev] or list(options)

    def _best_path_value(self, first: str, base: np.ndarray, w0: float) -> float:
        """Largest width reduction per second over paths of ``lookahead`` links that start
        with ``first`` (depth-first over the drivable graph)."""
        best = -np.inf
        stack = [(first, (first,))]
        while stack:
            cur, path = stack.pop()
            if len(path) == self.lookahead:
                rows = [self._rows[p] for p in path]
                added = self.gain.gain_s[rows].sum(axis=0)
                value = (w0 - self._width(base + added).sum()) / float(
                    self.gain.drive_time_s[rows].sum())
                best = max(best, value)
                continue
            for nxt in self._options(cur, self.net.drive_successors[cur]):
                stack.append((nxt, (*path, nxt)))
        return best
