"""Moving-observer arrival-rate estimation from tracks and poses, batch and online.

:class:`MovingObserver` is the estimator: :meth:`MovingObserver.update` takes the next
chunk of a log (tracks and poses in time order) and returns the current estimates, which
equal :func:`estimate_from_logs` on every row received so far, bit for bit. Per chunk it
samples, matches and counts only the new instants (:class:`observer.stream.WindowStream`);
what depends on the whole log -- the exposure speeds, the projected windows, the
independence rule and the over-dispersion -- is re-solved from the stored candidate
windows with vectorised numpy and one compiled loop, so a chunk costs far less than
re-estimating the history (``benchmarks/bench_estimate.py --online``).

:func:`estimate_from_logs` is the same estimator fed the whole log as one chunk: a
deterministic function of the input rows, used by ``campus-mod run`` and
``campus-mod estimate``.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from observer._kernels import COMPILED_MIN_WINDOWS
from observer.config import ObserverConfig
from observer.detection import RowDetection, exposure_by_bin
from observer.dispersion import dispersion, unit_labels
from observer.dispersion_rules import DISPERSION_FIELDS, dispersion_rule
from observer.exposure import SpeedUnits, pooled_speed
from observer.geometry import LinkGeometry, link_geometry
from observer.profile import profile_centres, sliding_windows
from observer.rows import (
    ESTIMATE_COLUMNS,
    METHOD,
    OBSERVATION_COLUMNS,
    PROFILE_COLUMNS,
    estimate_rows,
    profile_rows,
)
from observer.speed_rules import SPEED_FIELDS, speed_rule
from observer.stream import MAX_FAR_FRACTION, Candidates, WindowStream
from observer.windows import accept_independent
from sumo_net.network import PedestrianNetwork

__all__ = ["ESTIMATE_COLUMNS", "MAX_FAR_FRACTION", "METHOD", "OBSERVATION_COLUMNS",
           "PROFILE_COLUMNS", "SOLVE_FIELDS", "EstimateResult", "MovingObserver", "Solution",
           "estimate_from_logs", "solve"]


@dataclass(frozen=True)
class EstimateResult:
    """Output of :func:`estimate_from_logs` and :meth:`MovingObserver.result_so_far`.

    Attributes
    ----------
    estimates : DataFrame
        One row per link in network order, columns :data:`ESTIMATE_COLUMNS`;
        rates and bounds NaN where the exposure is 0.
    observations : DataFrame
        Every accepted window, columns :data:`OBSERVATION_COLUMNS`, in time order.
    profile : DataFrame
        Columns :data:`PROFILE_COLUMNS`, every link at every profile time.
    notes : list of str
        Repairs made to the input (each with the number of rows concerned), and links whose
        band is capped.
    pooled_speed_mps : float
        The pooled snapshot mean speed (m/s).
    candidates : int
        Windows before the independence rule.
    link_speed_mps : ndarray, shape (L,)
        Exposure speed of every link (m/s; the pooled speed under ``"pooled"``, NaN under
        ``"paper"``, whose speed is per window).
    dispersion : ndarray, shape (L,)
        Over-dispersion phi of every link (1 when not applied).
    """

    estimates: pd.DataFrame
    observations: pd.DataFrame
    profile: pd.DataFrame
    notes: list[str] = field(default_factory=list)
    pooled_speed_mps: float = float("nan")
    candidates: int = 0
    link_speed_mps: np.ndarray = field(default_factory=lambda: np.zeros(0))
    dispersion: np.ndarray = field(default_factory=lambda: np.zeros(0))


@dataclass(frozen=True)
class Solution:
    """Everything :func:`solve` derives from the candidate windows.

    Attributes
    ----------
    speed, tau, t1, t2 : ndarray, shape (W,)
        Exposure speed (m/s), exposure (s) and projected window (s) of every candidate.
    accepted : ndarray of int, shape (A,)
        Accepted candidates in processing (time) order.
    count, exposure_s, observations, phi : ndarray, shape (L,)
        Per link.
    hit_unit : ndarray of int, shape (H,)
        Walking unit of every hit.
    link_speed_mps : ndarray, shape (L,)
    pooled_speed_mps : float
    speed_log_var : ndarray, shape (L,)
        Variance of the log of each link's exposure speed that the interval includes (0 when
        it includes none).
    detection : RowDetection or None
        Each link's detection under a calibration binned by stretch length (None otherwise:
        the rows use ``config.detection`` as it is).
    """

    speed: np.ndarray
    tau: np.ndarray
    t1: np.ndarray
    t2: np.ndarray
    accepted: np.ndarray
    count: np.ndarray
    exposure_s: np.ndarray
    observations: np.ndarray
    phi: np.ndarray
    hit_unit: np.ndarray
    link_speed_mps: np.ndarray
    pooled_speed_mps: float
    speed_log_var: np.ndarray
    detection: RowDetection | None = None


#: Config fields that act only after the candidate windows (in :func:`solve` and the rows):
#: those of the exposure speed and dispersion rules (each rule kind names the fields its
#: rules read, :mod:`observer.speed_rules`, :mod:`observer.dispersion_rules`), the interval
#: rule and its level, the time profile's and the detection calibration.
SOLVE_FIELDS = (*SPEED_FIELDS, *DISPERSION_FIELDS, "interval", "confidence",
                "profile_window_s", "profile_step_s", "profile_time", "detection")


def _stage1(cfg: ObserverConfig) -> ObserverConfig:
    d = ObserverConfig()
    return replace(cfg, **{f: getattr(d, f) for f in SOLVE_FIELDS})


def solve(cand: Candidates, cfg: ObserverConfig, n_links: int,
          compiled_min: int = COMPILED_MIN_WINDOWS) -> Solution:
    """Exposure speeds, projected windows, independence, counts and phi of the candidates.

    Pure: the same candidates and config give the same arrays (``compiled_min`` only
    chooses how the independence loop runs, :mod:`observer._kernels`).
    """
    w = cand.windows
    hit_link = w.link[cand.hit_window]
    pairs = cand.pairs if cfg.group_distance_m > 0 else None
    unit = unit_labels(hit_link, cand.hit_track, pairs)
    n_units = int(unit.max()) + 1 if len(unit) else 0
    first = np.zeros(n_units, np.int64)
    if n_units:
        first[unit[::-1]] = np.arange(len(unit))[::-1]
    units = SpeedUnits(link=hit_link[first] if n_units else np.zeros(0, np.int64),
                       weight=np.bincount(unit, minlength=n_units),
                       sum_speed=np.bincount(unit, weights=cand.hit_speed, minlength=n_units))
    pool = pooled_speed(w, cfg)
    sp = speed_rule(cfg.speed_average).speeds(w, units, n_links, cfg)
    v, link_v, log_var = sp.window_mps, sp.link_mps, sp.log_var
    d = w.x1_m - w.x2_m
    tau = d / v
    t1 = w.t_s - w.x1_m / v
    t2 = w.t_s - w.x2_m / v
    order = np.lexsort((w.x2_m, w.vehicle, w.t_s))
    keep = accept_independent(w.link, t1, t2, order, n_links=n_links,
                              compiled_min=compiled_min)
    acc = order[keep[order]]  # accepted, in processing (time) order
    cnt = np.bincount(w.link[acc], weights=w.n[acc], minlength=n_links).astype(np.int64)
    expo = np.bincount(w.link[acc], weights=tau[acc], minlength=n_links)
    nobs = np.bincount(w.link[acc], minlength=n_links)
    if cfg.ci_overdispersion:
        acc_hit = keep[cand.hit_window] if len(keep) else np.zeros(0, bool)
        phi = dispersion(w.link, cand.hit_window[acc_hit], unit[acc_hit], n_links,
                         dispersion_rule(cfg.dispersion_scope), cfg.dispersion_prior_hits)
    else:
        phi = np.ones(n_links)
    det = None
    if cfg.detection is not None and cfg.detection.binned:
        det = cfg.detection.link_posterior(exposure_by_bin(
            w.link[acc], d[acc], tau[acc], n_links, cfg.detection))
    return Solution(v, tau, t1, t2, acc, cnt, expo, nobs, phi, unit, link_v, pool, log_var,
                    det)


class MovingObserver:
    """The moving-observer estimator of one network, fed a log chunk by chunk.

    Parameters
    ----------
    network : PedestrianNetwork
    config : ObserverConfig, optional
    geometry : LinkGeometry, optional
        Precomputed :func:`observer.geometry.link_geometry` of ``network``.
    compiled_min_windows : int
        From this many candidate windows on, the independence rule runs compiled (numba):
        an online observer re-runs it at every update (:mod:`observer._kernels`).

    Notes
    -----
    Chunks must come in time order: a chunk's rows are not earlier than the latest row of
    the earlier chunks (error otherwise). By default a chunk is taken to hold every row of
    both tables up to its latest time (a time slice of the logs); pass ``horizon_s`` to
    :meth:`update` to say otherwise.

    Examples
    --------
    >>> obs = MovingObserver(net)                       # doctest: +SKIP
    >>> for tracks, poses in chunks:                    # doctest: +SKIP
    ...     current = obs.update(tracks, poses)         # same as the batch estimate so far
    """

    def __init__(self, network: PedestrianNetwork, config: ObserverConfig | None = None,
                 *, geometry: LinkGeometry | None = None, compiled_min_windows: int = 2000
                 ) -> None:
        self.network = network
        self.compiled_min_windows = compiled_min_windows
        self.config = config or ObserverConfig()
        self._geometry = geometry
        self._stream: WindowStream | None = None
        self._solution: Solution | None = None
        self._cand: Candidates | None = None
        self._names = ("tracks", "poses")

    @property
    def geometry(self) -> LinkGeometry:
        """Link geometry of the network (built on first use)."""
        if self._geometry is None:
            self._geometry = link_geometry(self.network)
        return self._geometry

    def reset(self) -> None:
        """Forget every row fed so far."""
        self._stream = None
        self._solution = None
        self._cand = None

    def _new_stream(self) -> WindowStream:
        cfg = self.config
        return WindowStream(self.geometry, cfg.bands(self.network), cfg.tolerances(self.network),
                            cfg)

    def update(self, tracks: pd.DataFrame, poses: pd.DataFrame, *, horizon_s: float | None
               = None, tracks_name: str = "tracks", poses_name: str = "poses"
               ) -> pd.DataFrame:
        """Add the next chunk of the log and return the current estimates.

        Parameters
        ----------
        tracks, poses : DataFrame
            The chunk's rows, in the formats of :func:`estimate_from_logs` (either may be
            empty).
        horizon_s : float, optional
            No later chunk has rows earlier than this (s). Default: the chunk's latest time
            in either table (the chunk is a time slice of both logs).
        tracks_name, poses_name : str
            Names used in error messages and notes.

        Returns
        -------
        DataFrame
            One row per link (:data:`ESTIMATE_COLUMNS`), equal to :func:`estimate_from_logs`
            on every row fed so far.

        Raises
        ------
        observer.errors.ObserverInputError
            Bad rows, or rows earlier than an earlier chunk's.
        """
        if horizon_s is None:
            times = [float(df["time_s"].max()) for df in (tracks, poses)
                     if len(df) and "time_s" in df.columns
                     and pd.api.types.is_numeric_dtype(df["time_s"])]
            finite = [x for x in times if np.isfinite(x)]
            horizon_s = max(finite) if finite else None
        self._feed(tracks, poses, horizon_s, tracks_name, poses_name)
        return self.estimate_table()

    def feed_log(self, tracks: pd.DataFrame, poses: pd.DataFrame, *,
                 tracks_name: str = "tracks", poses_name: str = "poses") -> None:
        """Add a whole log (or its last part): no later rows will come, and the poses must
        not be empty (the rows :func:`estimate_from_logs` takes). Read the outcome with
        :meth:`result_so_far`, :meth:`estimate_table`, :meth:`candidates` or
        :meth:`solution`.

        Raises
        ------
        observer.errors.ObserverInputError
            Bad rows, no poses, or rows earlier than an earlier chunk's.
        """
        self._feed(tracks, poses, np.inf, tracks_name, poses_name, require_poses=True)

    def _feed(self, tracks: pd.DataFrame, poses: pd.DataFrame, horizon_s: float | None,
              tracks_name: str, poses_name: str, require_poses: bool = False) -> None:
        if self._stream is None:
            self._stream = self._new_stream()
        self._names = (tracks_name, poses_name)
        self._solution = None
        self._stream.feed(tracks, poses, tracks_name, poses_name, horizon_s, require_poses)

    def _solve(self) -> tuple[Candidates, Solution]:
        if self._stream is None:
            self._stream = self._new_stream()
        if self._solution is None:
            self._cand = self._stream.snapshot()
            self._solution = solve(self._cand, self.config, len(self.geometry.link_ids),
                                   self.compiled_min_windows)
        assert self._cand is not None
        return self._cand, self._solution

    def estimate_table(self, config: ObserverConfig | None = None) -> pd.DataFrame:
        """The estimates table (``estimates.csv`` rows, :data:`ESTIMATE_COLUMNS`) of every
        row fed so far.

        ``config``: re-solve the same candidate windows under another exposure rule,
        interval or dispersion setting (fields of :data:`SOLVE_FIELDS` may differ; the
        others must equal this observer's).
        """
        if config is not None and config != self.config:
            return self.under(config).estimate_table()
        s = self._solve()[1]
        cfg = self.config
        return estimate_rows(self.network, s.count, s.exposure_s, s.observations, s.phi, cfg,
                             s.speed_log_var, s.detection)

    def candidates(self) -> Candidates:
        """The candidate windows of every row fed so far."""
        return self._solve()[0]

    def solution(self) -> Solution:
        """What :func:`solve` derives from the candidate windows so far (exposures,
        accepted windows, counts, phi)."""
        return self._solve()[1]

    def observations(self) -> pd.DataFrame:
        """Accepted windows so far (:data:`OBSERVATION_COLUMNS`), in time order."""
        cand, s = self._solve()
        w, acc = cand.windows, s.accepted
        link_ids = np.array(self.geometry.link_ids, dtype=object)
        veh_ids = np.array(cand.vehicle_ids, dtype=object)
        return pd.DataFrame({
            "link": link_ids[w.link[acc]], "vehicle_id": veh_ids[w.vehicle[acc]],
            "t_s": w.t_s[acc], "t1_s": s.t1[acc], "t2_s": s.t2[acc],
            "x2_m": w.x2_m[acc], "x1_m": w.x1_m[acc], "n": w.n[acc],
            "speed_mps": s.speed[acc], "tau_s": s.tau[acc],
        }, columns=list(OBSERVATION_COLUMNS))

    def profile(self) -> pd.DataFrame:
        """Sliding-window rates so far (:data:`PROFILE_COLUMNS`; :mod:`observer.profile`)."""
        cand, s = self._solve()
        cfg = self.config
        w, acc = cand.windows, s.accepted
        n_links = len(self.geometry.link_ids)
        centres = profile_centres(cand.instants_s, cfg.profile_step_s, cfg.profile_window_s)
        if len(centres) == 0:
            return pd.DataFrame(columns=list(PROFILE_COLUMNS))
        if cfg.profile_time == "arrival":
            t_bin = 0.5 * (s.t1[acc] + s.t2[acc])
        else:
            t_bin = w.t_s[acc]
        pos = np.full(len(w), -1, np.int64)
        pos[acc] = np.arange(len(acc))
        hw = pos[cand.hit_window] if len(cand.hit_window) else cand.hit_window
        ok = hw >= 0
        sw = sliding_windows(w.link[acc], t_bin, w.n[acc], s.tau[acc], n_links, centres,
                             cfg.profile_window_s, hw[ok], s.hit_unit[ok])
        phi = dispersion_rule(cfg.dispersion_scope).profile_phi(s.phi[sw.link], sw.phi)
        return profile_rows(self.geometry.link_ids, sw.link, sw.centre_s, sw.count,
                            sw.exposure_s, sw.observations, phi, cfg,
                            s.speed_log_var[sw.link],
                            None if s.detection is None else s.detection.take(sw.link))

    def notes(self) -> list[str]:
        """Repairs made to the rows so far, and links whose band is capped."""
        out = [] if self._stream is None else self._stream.notes(*self._names)
        wide = self.config.wide_links(self.network)
        if wide:
            shown = ", ".join(wide[:8]) + (" ..." if len(wide) > 8 else "")
            out.append(f"{len(wide)} link(s) are wider than the sensing band cap "
                       f"({self.config.band_cap:g} m): their band is capped, walkers beyond "
                       f"it may be missed: {shown}")
        return out

    def under(self, config: ObserverConfig) -> MovingObserver:
        """This observer's candidate windows solved under another ``config`` (fields of
        :data:`SOLVE_FIELDS` may differ; the others must equal this observer's): the rows
        fed so far are shared, not fed again, and the result equals a fresh observer's
        under ``config`` fed the same rows.

        Raises
        ------
        ValueError
            ``config`` differs in a field that shapes the candidate windows.
        """
        if _stage1(config) != _stage1(self.config):
            raise ValueError("config differs from the observer's in fields that shape the "
                             f"candidate windows (only {', '.join(SOLVE_FIELDS)} may)")
        cand = self._solve()[0]
        other = copy.copy(self)
        other.config = config
        other._cand = cand
        other._solution = solve(cand, config, len(self.geometry.link_ids),
                                self.compiled_min_windows)
        return other

    def result_so_far(self) -> EstimateResult:
        """Estimates, observations, profile and notes of every row fed so far."""
        cand, s = self._solve()
        return EstimateResult(self.estimate_table(), self.observations(), self.profile(),
                              self.notes(), s.pooled_speed_mps, len(cand.windows),
                              s.link_speed_mps, s.phi)

    def estimate_whole_log(self, tracks: pd.DataFrame, poses: pd.DataFrame, **names: str
                           ) -> EstimateResult:
        """The result of a whole log alone, under this observer's network and config
        (:func:`estimate_from_logs`); the rows fed to this observer are neither used nor
        changed."""
        return estimate_from_logs(self.network, tracks, poses, self.config,
                                  geometry=self.geometry, **names)


def estimate_from_logs(
    network: PedestrianNetwork,
    tracks: pd.DataFrame,
    poses: pd.DataFrame,
    config: ObserverConfig | None = None,
    *,
    geometry: LinkGeometry | None = None,
    tracks_name: str = "tracks",
    poses_name: str = "poses",
) -> EstimateResult:
    """Estimate every link's arrival rate by the moving-observer method.

    Parameters
    ----------
    network : PedestrianNetwork
    tracks : DataFrame
        ``time_s, track_id, x_m, y_m`` [, ``vx_mps, vy_mps``] [, ``vehicle_id``], map frame
        (s, m, m/s). Without ``vehicle_id`` the tracks are the fleet's (one track per person);
        with it, a track counts only in its vehicle's windows.
    poses : DataFrame
        ``time_s, vehicle_id, x_m, y_m, yaw_rad`` (s, m, rad CCW from +x).
    config : ObserverConfig, optional
    geometry : LinkGeometry, optional
        Precomputed :func:`observer.geometry.link_geometry` of ``network`` (for speed).
    tracks_name, poses_name : str
        Names used in error messages and notes (e.g. the file paths).

    Returns
    -------
    EstimateResult

    Raises
    ------
    observer.errors.ObserverInputError
        Bad input (see :mod:`observer.logs`).
    """
    return estimate_many(network, tracks, poses, {"": config or ObserverConfig()},
                         geometry=geometry, tracks_name=tracks_name,
                         poses_name=poses_name)[""]


def estimate_many(
    network: PedestrianNetwork,
    tracks: pd.DataFrame,
    poses: pd.DataFrame,
    configs: Mapping[str, ObserverConfig],
    *,
    geometry: LinkGeometry | None = None,
    tracks_name: str = "tracks",
    poses_name: str = "poses",
) -> dict[str, EstimateResult]:
    """:func:`estimate_from_logs` under each of several configurations, the logs matched to
    the links once for all configurations that differ only in :data:`SOLVE_FIELDS` (e.g.
    the exposure rules of a study); each result equals :func:`estimate_from_logs` under its
    configuration.

    Parameters
    ----------
    network, tracks, poses, geometry, tracks_name, poses_name
        As :func:`estimate_from_logs`.
    configs : mapping of str -> ObserverConfig

    Returns
    -------
    dict of str -> EstimateResult
        In the order of ``configs``.
    """
    fed: list[MovingObserver] = []
    out: dict[str, EstimateResult] = {}
    for key, cfg in configs.items():
        obs = next((o for o in fed if _stage1(o.config) == _stage1(cfg)), None)
        if obs is None:
            # one solve per log: compile the independence loop only for a long log
            obs = MovingObserver(network, cfg, geometry=geometry,
                                 compiled_min_windows=COMPILED_MIN_WINDOWS)
            obs.feed_log(tracks, poses, tracks_name=tracks_name, poses_name=poses_name)
            fed.append(obs)
            out[key] = obs.result_so_far()
        else:
            out[key] = obs.under(cfg).result_so_far()
    return out
