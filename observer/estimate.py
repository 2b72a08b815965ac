"""Moving-observer arrival-rate estimation from tracks and poses (the pure entry point).

:func:`estimate_from_logs` is a deterministic function of the input rows: both
``campus-mod run`` (on the tracks and poses it wrote) and ``campus-mod estimate`` call it.
:class:`MovingObserver` is the thin shell that stores a network and a config.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.geometry import LinkGeometry, link_geometry, observed_pieces, sensor_poses
from observer.logs import (
    check_poses,
    check_tracks,
    check_vehicle_ids,
    sample_poses,
    sample_tracks,
)
from observer.matching import match_points
from observer.poisson import poisson_rate_interval
from observer.windows import (
    Windows,
    accept_independent,
    count_in_pieces,
    dispersion,
    exposure_speed,
    pooled_speed,
)
from sumo_net.errors import InputError
from sumo_net.network import PedestrianNetwork

METHOD = "moving_observer"
ESTIMATE_COLUMNS = ("link", "from_node", "to_node", "length_m", "method", "rate_per_min",
                    "lower_per_min", "upper_per_min", "count", "exposure_s", "observations")
#: observations.csv: one accepted window per row. t_s observation time; t1_s, t2_s projected
#: window (s); x2_m, x1_m observed stretch (m); n walkers; speed_mps exposure speed; tau_s.
OBSERVATION_COLUMNS = ("link", "vehicle_id", "t_s", "t1_s", "t2_s", "x2_m", "x1_m", "n",
                       "speed_mps", "tau_s")
#: profile.csv: sliding-window estimate per link centred at time_s.
PROFILE_COLUMNS = ("link", "time_s", "rate_per_min", "lower_per_min", "upper_per_min",
                   "count", "exposure_s", "observations")
#: Error when more than this fraction of sampled track points is far from every link.
MAX_FAR_FRACTION = 0.5


@dataclass(frozen=True)
class EstimateResult:
    """Output of :func:`estimate_from_logs`.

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
        Repairs made to the input (each with the number of rows concerned).
    pooled_speed_mps : float
        The pooled snapshot mean speed (m/s).
    candidates : int
        Windows before the independence rule.
    """

    estimates: pd.DataFrame
    observations: pd.DataFrame
    profile: pd.DataFrame
    notes: list[str] = field(default_factory=list)
    pooled_speed_mps: float = float("nan")
    candidates: int = 0


def candidate_windows(
    geom: LinkGeometry, tracks: pd.DataFrame, poses: pd.DataFrame, cfg: ObserverConfig,
    notes: list[str] | None = None, tracks_name: str = "tracks",
) -> tuple[Windows, tuple[str, ...], np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """Every (instant, vehicle, link, piece) window with its count, before independence.

    ``tracks`` and ``poses`` must already be checked (:func:`observer.logs.check_tracks`).
    Returns the windows, the vehicle ids, the observation instants' times (s) and the
    (window, track) pairs counted.
    """
    notes = [] if notes is None else notes
    ps, pnotes = sample_poses(poses, cfg.obs_rate_hz, cfg.max_pose_gap_s)
    notes.extend(pnotes)
    sxy = sensor_poses(ps.xy, ps.yaw, cfg)
    pieces = observed_pieces(geom, sxy, ps.yaw, cfg)
    ts = sample_tracks(tracks, cfg.obs_rate_hz, cfg.velocity_window_s, cfg.max_track_gap_s,
                       ps.vehicle_ids)
    m = match_points(geom, ts.xy, ts.vel, cfg)
    n_far = int((~m.near).sum())
    if len(m.near) >= 10 and n_far > MAX_FAR_FRACTION * len(m.near):
        raise InputError(f"{tracks_name}: {n_far} of {len(m.near)} track points are farther "
                         f"than {cfg.lateral_tolerance_m:g} m from every link (expected tracks "
                         "on the network's paths, in its map frame)")
    if n_far:
        notes.append(f"{tracks_name}: {n_far} of {len(m.near)} sampled track points are "
                     f"farther than {cfg.lateral_tolerance_m:g} m from every link; not counted")
    n_links = len(geom.link_ids)
    per_vehicle = bool(len(ts.vehicle) and ts.vehicle.max() >= 0)
    n_veh = len(ps.vehicle_ids) if per_vehicle else 1
    kmin = int(min(ps.k.min(initial=0), ts.k.min(initial=0)))
    pk = ps.k[pieces.pose]
    pv = ps.vehicle[pieces.pose]
    piece_key = ((pk - kmin) * n_links + pieces.link) * n_veh + (pv if per_vehicle else 0)
    order = np.argsort(piece_key, kind="stable")
    matched = m.link >= 0
    point_key = ((ts.k[matched] - kmin) * n_links + m.link[matched]) * n_veh + (
        ts.vehicle[matched] if per_vehicle else 0)
    n, sv, siv, hit_w, hit_p = count_in_pieces(
        piece_key[order], pieces.x2_m[order], pieces.x1_m[order],
        point_key, m.s_m[matched], m.speed_mps[matched])
    w = Windows(t_s=pk[order] / cfg.obs_rate_hz, vehicle=pv[order], link=pieces.link[order],
                x2_m=pieces.x2_m[order], x1_m=pieces.x1_m[order], n=n, sum_speed=sv,
                sum_inv_speed=siv)
    hits = (hit_w, ts.track[matched][hit_p])
    return w, ps.vehicle_ids, np.unique(ps.k) / cfg.obs_rate_hz, hits


def _rates(count, exposure, cfg):
    r, lo, hi = poisson_rate_interval(count, exposure, cfg.confidence)
    return r * 60.0, lo * 60.0, hi * 60.0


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
    InputError
        Bad input (see :mod:`observer.logs`).
    """
    cfg = (config or ObserverConfig()).for_network(network)
    geom = geometry or link_geometry(network)
    tracks, notes = check_tracks(tracks, tracks_name)
    poses, pnotes = check_poses(poses, poses_name)
    notes.extend(pnotes)
    check_vehicle_ids(tracks, poses, tracks_name, poses_name)
    cand, vids, instants, (hit_w, hit_t) = candidate_windows(geom, tracks, poses, cfg, notes,
                                                             tracks_name)
    v = exposure_speed(cand, cfg)
    d = cand.x1_m - cand.x2_m
    tau = d / v
    t1 = cand.t_s - cand.x1_m / v
    t2 = cand.t_s - cand.x2_m / v
    order = np.lexsort((cand.x2_m, cand.vehicle, cand.t_s))
    keep = accept_independent(cand.link, t1, t2, order)
    acc = order[keep[order]]  # accepted, in processing (time) order
    n_links = len(geom.link_ids)
    cnt = np.bincount(cand.link[acc], weights=cand.n[acc], minlength=n_links).astype(np.int64)
    expo = np.bincount(cand.link[acc], weights=tau[acc], minlength=n_links)
    nobs = np.bincount(cand.link[acc], minlength=n_links)
    if cfg.ci_overdispersion:
        acc_hit = keep[hit_w]
        phi = dispersion(cand.link, hit_w[acc_hit], hit_t[acc_hit], n_links)
    else:
        phi = np.ones(n_links)
    rate, lo, hi = _rates(cnt / phi, expo / phi, cfg)
    links = list(network.links.values())
    estimates = pd.DataFrame({
        "link": [lk.id for lk in links],
        "from_node": [lk.from_node for lk in links],
        "to_node": [lk.to_node for lk in links],
        "length_m": network.lengths_m,
        "method": METHOD,
        "rate_per_min": rate, "lower_per_min": lo, "upper_per_min": hi,
        "count": cnt, "exposure_s": expo, "observations": nobs,
    }, columns=list(ESTIMATE_COLUMNS))
    link_ids = np.array(geom.link_ids, dtype=object)
    veh_ids = np.array(vids, dtype=object)
    observations = pd.DataFrame({
        "link": link_ids[cand.link[acc]], "vehicle_id": veh_ids[cand.vehicle[acc]],
        "t_s": cand.t_s[acc], "t1_s": t1[acc], "t2_s": t2[acc],
        "x2_m": cand.x2_m[acc], "x1_m": cand.x1_m[acc], "n": cand.n[acc],
        "speed_mps": v[acc], "tau_s": tau[acc],
    }, columns=list(OBSERVATION_COLUMNS))
    profile = time_profile(cand.link[acc], cand.t_s[acc], cand.n[acc], tau[acc], geom.link_ids,
                           instants, cfg)
    return EstimateResult(estimates, observations, profile, notes, pooled_speed(cand, cfg),
                          len(cand))


def time_profile(
    link: np.ndarray, t_s: np.ndarray, n: np.ndarray, tau_s: np.ndarray,
    link_ids: tuple[str, ...], instants_s: np.ndarray, cfg: ObserverConfig,
) -> pd.DataFrame:
    """Sliding-window rates per link (paper Fig. 5): windows with t in [c - W/2, c + W/2).

    Parameters
    ----------
    link, t_s, n, tau_s : ndarray, shape (W,)
        Accepted windows: link index, observation time (s), count, exposure (s).
    link_ids : tuple of str
    instants_s : ndarray
        Observation instants (s); the profile spans them at ``profile_step_s``.
    cfg : ObserverConfig
        Uses profile_window_s, profile_step_s, confidence.

    Returns
    -------
    DataFrame
        Columns :data:`PROFILE_COLUMNS`, link-major, every link at every centre time.
    """
    n_links = len(link_ids)
    if len(instants_s) == 0:
        return pd.DataFrame(columns=list(PROFILE_COLUMNS))
    step = cfg.profile_step_s
    c0 = np.floor(instants_s.min() / step) * step
    c1 = np.ceil(instants_s.max() / step) * step
    centres = c0 + step * np.arange(round((c1 - c0) / step) + 1)
    half = cfg.profile_window_s / 2.0
    order = np.lexsort((t_s, link))
    lk, tt, nn, ta = link[order], t_s[order], n[order], tau_s[order]
    span = float(max(c1 - c0, 1.0)) + 4 * half + 10.0
    key = lk * span + (tt - c0 + 2 * half)
    cs_n = np.concatenate([[0.0], np.cumsum(nn)])
    cs_t = np.concatenate([[0.0], np.cumsum(ta)])
    li = np.repeat(np.arange(n_links), len(centres))
    cc = np.tile(centres, n_links)
    a = np.searchsorted(key, li * span + (cc - half - c0 + 2 * half), side="left")
    b = np.searchsorted(key, li * span + (cc + half - c0 + 2 * half), side="left")
    count = (cs_n[b] - cs_n[a]).round().astype(np.int64)
    expo = cs_t[b] - cs_t[a]
    expo = np.where(b > a, expo, 0.0)
    rate, lo, hi = _rates(count, expo, cfg)
    return pd.DataFrame({
        "link": np.array(link_ids, dtype=object)[li], "time_s": cc,
        "rate_per_min": rate, "lower_per_min": lo, "upper_per_min": hi,
        "count": count, "exposure_s": expo, "observations": b - a,
    }, columns=list(PROFILE_COLUMNS))


class MovingObserver:
    """Thin shell around :func:`estimate_from_logs` holding a network and a config.

    Parameters
    ----------
    network : PedestrianNetwork
    config : ObserverConfig, optional

    The link geometry is built on the first call and reused.
    """

    def __init__(self, network: PedestrianNetwork, config: ObserverConfig | None = None):
        self.network = network
        self.config = config or ObserverConfig()
        self._geometry: LinkGeometry | None = None

    def estimate(self, tracks: pd.DataFrame, poses: pd.DataFrame, **names: str
                 ) -> EstimateResult:
        """Estimate from a whole log (see :func:`estimate_from_logs`)."""
        if self._geometry is None:
            self._geometry = link_geometry(self.network)
        return estimate_from_logs(self.network, tracks, poses, self.config,
                                  geometry=self._geometry, **names)
