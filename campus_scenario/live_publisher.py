"""``campus-mod run --live``: the run's estimates on the operator's map while it simulates.

:class:`LivePublisher` is the loop's tick (every :data:`LIVE_EVERY_S` simulated seconds): it
takes the tracks perception has produced since the last tick (the oracle's
:meth:`~campus_scenario.oracle.OraclePerception.flush`), the poses logged since then, feeds
them to the online moving observer (:class:`observer.MovingObserver`, whose estimates equal
the batch ones on the same rows), reads the stationary counters' counts so far from SUMO's E1
loops, and publishes one snapshot to :class:`campus_scenario.live_server.LiveServer`. It only reads
the loop's state, so the run's outputs are the same with and without ``--live``.

With fusion perception, tracks are confirmed retroactively at the end of the run, so the live
page shows the shuttles, the counters and the truth, and the moving observer only at the end.

``--realtime FACTOR`` paces the measured part of the run (the warm-up runs at full speed) to
FACTOR simulated seconds per wall second (:class:`Pacer`; 1 = the wall clock) and publishes
one snapshot per wall second (every FACTOR simulated seconds). Each snapshot carries the
positions every shuttle drove through since the one before (:data:`TRAIL_STEP_S` apart), so
the page's trail follows the driven paths.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from campus_scenario.live_server import LiveServer, build_snapshot
from observer.config import ObserverConfig
from observer.poisson import poisson_rate_interval
from sumo_net.network import PedestrianNetwork

if TYPE_CHECKING:
    from campus_scenario.cosim import CoSimulation
    from sumo_net.session_api import Session

#: Simulated seconds between two live snapshots ...
LIVE_EVERY_S = 5.0
#: ... but never more often than this in wall time (s): a page needs no more than a few
#: updates a second, and each costs the online estimator's update (see ``busy_s``).
MIN_WALL_INTERVAL_S = 0.25
POSE_COLUMNS = ["time_s", "vehicle_id", "x_m", "y_m", "yaw_rad"]
#: Spacing of the trail points a snapshot carries (simulated s): at 3.5 m/s a shuttle drives
#: 3.5 m between two, so the trail bends where the path does.
TRAIL_STEP_S = 1.0


class Pacer:
    """Hold a loop to ``factor`` simulated seconds per wall second.

    The first :meth:`pace` call sets the origin; every later one with simulated time ``t_s``
    sleeps until ``factor x`` the wall time since the origin reaches ``t_s`` minus the
    origin's simulated time (a loop that is slower than that is never made to wait).

    Parameters
    ----------
    factor : float
        Simulated seconds per wall second (> 0); 1 is the wall clock.
    clock, sleep : callable
        Wall clock (s) and sleep (s), replaceable in tests.
    """

    def __init__(self, factor: float, clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], None] = time.sleep) -> None:
        if not factor > 0:
            raise ValueError(f"realtime factor must be > 0, got {factor!r}")
        self.factor = float(factor)
        self.clock, self.sleep = clock, sleep
        self.origin: tuple[float, float] | None = None
        #: wall seconds spent waiting (s)
        self.waited_s = 0.0

    def pace(self, t_s: float) -> float:
        """Wait as needed for simulated time ``t_s``; the seconds waited."""
        now = self.clock()
        if self.origin is None:
            self.origin = (float(t_s), now)
            return 0.0
        t0, w0 = self.origin
        wait = w0 + (float(t_s) - t0) / self.factor - now
        if wait <= 0:
            return 0.0
        self.sleep(wait)
        self.waited_s += wait
        return wait


class LivePublisher:
    """The loop's tick that publishes live snapshots (see the module docstring).

    Parameters
    ----------
    net : PedestrianNetwork
    observer : ObserverConfig
    server : LiveServer
        Started; this publisher never closes it.
    truth_rate_per_min : ndarray, shape (L,)
        The configured rates (ground truth rows).
    t_end_s : float
        The run's last simulated time (progress).
    every_s : float
        Simulated seconds between snapshots.
    realtime : float, optional
        Pace the measurement to this many simulated seconds per wall second and publish one
        snapshot per wall second (see the module docstring).
    warmup_s : float
        Simulated seconds before the measurement (not paced).
    """

    def __init__(self, net: PedestrianNetwork, observer: ObserverConfig, server: LiveServer,
                 truth_rate_per_min: np.ndarray, t_end_s: float,
                 every_s: float = LIVE_EVERY_S, realtime: float | None = None,
                 warmup_s: float = 0.0) -> None:
        from observer import MovingObserver

        self.net = net
        self.realtime = None if realtime is None else float(realtime)
        self.pacer = Pacer(self.realtime) if self.realtime is not None else None
        self.warmup_s = float(warmup_s)
        # paced, a tick every wall second at most (finer when a second is more than
        # every_s simulated seconds), so that the pace is smooth
        self.every_s = float(every_s) if self.realtime is None else min(float(every_s),
                                                                         self.realtime)
        self._last_t = -np.inf
        self.server = server
        self.truth = np.asarray(truth_rate_per_min, float)
        self.t_end_s = float(t_end_s)
        self.confidence = observer.confidence
        self.observer = MovingObserver(net, observer)
        self._pose_i = 0
        self._counted = np.zeros(len(net.link_ids))
        self._period_end = None
        self._wall0 = time.perf_counter()
        self.published = 0
        #: wall time spent publishing (s): the live view's cost to the run
        self.busy_s = 0.0
        self._last_wall = -np.inf
        self._shuttles: list[tuple[str, float, float, float]] = []
        #: (simulated time, wall time) of every snapshot: the live latency is measured on it
        self.log: list[tuple[float, float]] = []

    def __call__(self, loop: CoSimulation, s: Session, t_s: float) -> None:
        paced = self.pacer is not None and t_s >= self.warmup_s - 1e-9
        if paced:
            assert self.pacer is not None and self.realtime is not None
            self.pacer.pace(t_s)
        t0 = time.perf_counter()
        self._bank_counters(loop, s, t_s)  # every tick: an interval may end between snapshots
        if paced:
            if t_s - self._last_t < self.realtime - 1e-6:
                return  # one snapshot per wall second: every `realtime` simulated seconds
        elif t0 - self._last_wall < MIN_WALL_INTERVAL_S:
            return  # too soon: the next snapshot takes everything since the last one
        self._last_t = t_s
        try:
            self._publish(loop, s, t_s)
        finally:
            self._last_wall = time.perf_counter()
            self.busy_s += self._last_wall - t0

    def _publish(self, loop: CoSimulation, s: Session, t_s: float) -> None:
        poses = pd.DataFrame(loop.poses[self._pose_i:], columns=POSE_COLUMNS)
        self._pose_i = len(loop.poses)
        flush = getattr(loop.perception, "flush", None)
        tracks = flush() if callable(flush) else pd.DataFrame(
            columns=["time_s", "track_id", "x_m", "y_m", "vx_mps", "vy_mps"])
        methods = {"ground_truth": {"rate_per_min": self.truth}}
        measure_t = t_s - loop.warmup_steps * loop.truth.step_s
        if self._pose_i:  # the shuttles have driven: the observer has something to see
            est = self.observer.update(tracks, poses, horizon_s=t_s)
            methods["moving_observer"] = {
                k: est[k].to_numpy(float) for k in ("rate_per_min", "lower_per_min",
                                                    "upper_per_min", "count", "exposure_s")}
        if loop.counters is not None and measure_t > 0:
            n = self._counter_counts(loop, s, t_s)
            r, lo, hi = poisson_rate_interval(n, np.full(len(n), measure_t), self.confidence)
            methods["stationary_counter"] = {
                "rate_per_min": r * 60, "lower_per_min": lo * 60, "upper_per_min": hi * 60,
                "count": n, "exposure_s": np.full(len(n), measure_t)}
        trails = trail_points(poses)
        shuttles = [(v, x, y, yaw, trails.get(v)) for _t, v, x, y, yaw in self._last_poses(loop)]
        self._shuttles = [sh[:4] for sh in shuttles]
        wall = time.perf_counter() - self._wall0
        self.server.publish(build_snapshot(t_s, min(1.0, t_s / self.t_end_s), methods,
                                           shuttles=shuttles, n_links=len(self.net.link_ids),
                                           wall_s=wall))
        self.published += 1
        self.log.append((t_s, wall))

    def _last_poses(self, loop: CoSimulation) -> list[tuple]:
        last: dict[str, tuple] = {}
        for row in reversed(loop.poses[-8 * max(1, len(loop.vehicles)):]):
            last.setdefault(row[1], row)
        return list(last.values())

    def _bank_counters(self, loop: CoSimulation, s: Session, t_s: float) -> None:
        """At the first tick after a counting interval ended (ticks are 5 s apart, intervals
        60 s), add its counts to those of the measurement so far."""
        layout = loop.counters
        if layout is None or t_s <= loop.warmup_steps * loop.truth.step_s:
            return
        k_now = int(np.floor(t_s / layout.period_s + 1e-9))
        if self._period_end is None:
            self._period_end = k_now
        elif k_now > self._period_end:
            self._period_end = k_now
            self._counted += self._read(layout, s, last=True)

    def _counter_counts(self, loop: CoSimulation, s: Session, t_s: float) -> np.ndarray:
        """Persons each link's counter has counted since the measurement began: completed
        intervals plus the running one."""
        assert loop.counters is not None
        return self._counted + self._read(loop.counters, s, last=False)

    def _read(self, layout, s: Session, last: bool) -> np.ndarray:
        get = s.loop_last_interval_count if last else s.loop_interval_count
        return np.array([sum(get(d) for d in layout.detectors.get(lid, ()))
                         for lid in self.net.link_ids], dtype=float)

    def finish(self, t_s: float, estimates: pd.DataFrame) -> None:
        """The last snapshot (``done``): the run's final three-method table."""
        methods = {}
        for method, g in estimates.groupby("method", sort=False):
            g = g.set_index("link").reindex(self.net.link_ids)
            methods[str(method)] = {k: g[k].to_numpy(float) for k in (
                "rate_per_min", "lower_per_min", "upper_per_min", "count", "exposure_s")}
        self.server.publish(build_snapshot(t_s, 1.0, methods, shuttles=self._shuttles,
                                           n_links=len(self.net.link_ids),
                                           wall_s=time.perf_counter() - self._wall0,
                                           done=True))


def trail_points(poses: pd.DataFrame, step_s: float = TRAIL_STEP_S) -> dict[str, np.ndarray]:
    """Each vehicle's positions in ``poses`` (rows since the last snapshot), one per
    ``step_s`` of simulated time (the first of each bin) and its last, shape (m, 2) (m)."""
    out: dict[str, np.ndarray] = {}
    if poses.empty:
        return out
    for vid, g in poses.groupby("vehicle_id", sort=False):
        t = g["time_s"].to_numpy(float)
        xy = g[["x_m", "y_m"]].to_numpy(float)
        b = np.floor(t / step_s + 1e-9)
        keep = np.r_[True, b[1:] != b[:-1]]
        keep[-1] = True
        out[str(vid)] = xy[keep]
    return out
