"""Synthetic logs with a known arrival rate, for tests and the estimator study (no SUMO).

``n_paths`` parallel straight paths, far enough apart that a sensor sees only its own; each
path gives two links (``a{i}->b{i}`` and ``b{i}->a{i}``). Walkers enter each link as a
Poisson process of rate ``rate_per_s`` with speeds from a normal truncated to
[``speed_min_mps``, ``speed_max_mps``], walk at constant speed on a sidewalk chosen at random
(lateral offset +/- ``sidewalk_offset_m``) and leave at the far end. One shuttle per path
(``v{i}``) drives its centre line back and forth at ``shuttle_speed_mps`` (random phase), or
is parked mid-path facing ``a -> b``. Tracks are emitted like an oracle perception: every
walker inside the vehicle's sensing sector at ``sample_hz``, with exact velocities.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from sumo_net.network import PedestrianNetwork


@dataclass(frozen=True)
class SyntheticLogs:
    """Network, logs and truth of one synthetic run.

    Attributes
    ----------
    network : PedestrianNetwork
    tracks, poses : DataFrame
        In the formats of :func:`observer.estimate.estimate_from_logs`.
    arrivals : DataFrame
        Every walker: ``link, t_enter_s, speed_mps, offset_m``.
    rate_per_s : float
        The true arrival rate of every link (1/s).
    """

    network: PedestrianNetwork
    tracks: pd.DataFrame
    poses: pd.DataFrame
    arrivals: pd.DataFrame
    rate_per_s: float


def parallel_paths(n_paths: int, length_m: float = 100.0, spacing_m: float = 200.0
                   ) -> PedestrianNetwork:
    """``n_paths`` straight paths ``a{i}--b{i}`` along +x, ``spacing_m`` apart."""
    nodes = {}
    paths = []
    for i in range(n_paths):
        nodes[f"a{i}"] = (0.0, i * spacing_m)
        nodes[f"b{i}"] = (length_m, i * spacing_m)
        paths.append((f"a{i}", f"b{i}"))
    return PedestrianNetwork.from_polylines(nodes, paths)


def shuttle_track(t: np.ndarray, length_m: float, speed_mps: float, phase_s: float,
                  parked: bool) -> tuple[np.ndarray, np.ndarray]:
    """Arclength (m) and yaw (rad) of a shuttle going back and forth, or parked mid-path."""
    if parked:
        return np.full_like(t, length_m / 2.0), np.zeros_like(t)
    period = 2.0 * length_m / speed_mps
    ph = np.mod(t + phase_s, period) * speed_mps
    out = ph < length_m
    s = np.where(out, ph, 2.0 * length_m - ph)
    return s, np.where(out, 0.0, np.pi)


def synthetic_logs(
    rng: np.random.Generator,
    n_paths: int = 20,
    duration_s: float = 900.0,
    rate_per_s: float = 1.62 / 60.0,
    length_m: float = 100.0,
    speed_mean_mps: float = 1.5,
    speed_sd_mps: float = 0.4,
    speed_min_mps: float = 0.5,
    speed_max_mps: float = 2.5,
    sidewalk_offset_m: float = 3.0,
    parked: bool = False,
    shuttle_speed_mps: float = 3.5,
    sample_hz: float = 10.0,
    range_m: float = 20.0,
    fov_deg: float = 160.0,
    velocities: bool = True,
    spacing_m: float = 200.0,
) -> SyntheticLogs:
    """Simulate one run; see the module docstring. Vectorised over walkers and samples."""
    net = parallel_paths(n_paths, length_m, spacing_m)
    t_start = -length_m / speed_min_mps - 10.0
    # arrivals of all 2 * n_paths links at once
    n_links = 2 * n_paths
    counts = rng.poisson(rate_per_s * (duration_s - t_start), size=n_links)
    lk = np.repeat(np.arange(n_links), counts)
    tp = rng.uniform(t_start, duration_s, size=lk.size)
    a, b = (speed_min_mps - speed_mean_mps) / speed_sd_mps, \
        (speed_max_mps - speed_mean_mps) / speed_sd_mps
    v = stats.truncnorm.rvs(a, b, loc=speed_mean_mps, scale=speed_sd_mps, size=lk.size,
                            random_state=rng)
    off = np.where(rng.random(lk.size) < 0.5, -sidewalk_offset_m, sidewalk_offset_m)
    phase = rng.uniform(0.0, 2.0 * length_m / shuttle_speed_mps, size=n_paths)
    # poses
    tj = np.arange(int(np.floor(duration_s * sample_hz)) + 1) / sample_hz
    rows = []
    for i in range(n_paths):
        s, yaw = shuttle_track(tj, length_m, shuttle_speed_mps, phase[i], parked)
        rows.append(pd.DataFrame({"time_s": tj, "vehicle_id": f"v{i}", "x_m": s,
                                  "y_m": i * spacing_m, "yaw_rad": yaw}))
    poses = pd.concat(rows, ignore_index=True).sort_values(["time_s", "vehicle_id"],
                                                           kind="stable")
    # walker samples while on the link
    j0 = np.ceil(np.maximum(tp, 0.0) * sample_hz).astype(np.int64)
    j1 = np.floor(np.minimum(tp + length_m / v, duration_s) * sample_hz).astype(np.int64)
    nj = np.maximum(j1 - j0 + 1, 0)
    w = np.repeat(np.arange(lk.size), nj)
    j = np.repeat(j0, nj) + (np.arange(nj.sum()) - np.repeat(np.cumsum(nj) - nj, nj))
    t = j / sample_hz
    x_along = v[w] * (t - tp[w])
    path = lk[w] // 2
    forward = (lk[w] % 2) == 0  # links are a->b, b->a per path in network order
    x = np.where(forward, x_along, length_m - x_along)
    y = path * spacing_m + off[w]
    s_v, yaw_v = shuttle_track(t, length_m, shuttle_speed_mps, phase[path], parked)
    dx, dy = x - s_v, y - path * spacing_m
    ang = np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - yaw_v))))
    inside = (np.hypot(dx, dy) <= range_m) & (ang <= np.radians(fov_deg) / 2.0)
    tracks = pd.DataFrame({
        "time_s": t[inside], "track_id": w[inside], "x_m": x[inside], "y_m": y[inside],
    })
    if velocities:
        tracks["vx_mps"] = np.where(forward, v[w], -v[w])[inside]
        tracks["vy_mps"] = 0.0
    tracks = tracks.sort_values(["time_s", "track_id"], kind="stable").reset_index(drop=True)
    ids = np.array(net.link_ids, dtype=object)
    arrivals = pd.DataFrame({"link": ids[lk], "t_enter_s": tp, "speed_mps": v,
                             "offset_m": off})
    return SyntheticLogs(net, tracks, poses.reset_index(drop=True), arrivals, rate_per_s)


@dataclass(frozen=True)
class StudyResult:
    """Bias and coverage of one exposure rule over many link-runs.

    Attributes
    ----------
    ratio : ndarray, shape (R,)
        lambda_hat / lambda per link-run (links with zero exposure excluded).
    covered : ndarray of bool, shape (R,)
        Whether the interval contains lambda.
    """

    ratio: np.ndarray
    covered: np.ndarray

    @property
    def bias(self) -> float:
        """Mean of lambda_hat / lambda, minus 1."""
        return float(self.ratio.mean() - 1.0)

    @property
    def bias_se(self) -> float:
        """Standard error of :attr:`bias`."""
        return float(self.ratio.std(ddof=1) / np.sqrt(len(self.ratio)))

    @property
    def coverage(self) -> float:
        """Fraction of intervals that contain lambda."""
        return float(self.covered.mean())


def estimator_study(
    seed: int, runs: int, configs: dict, **logs_kw
) -> dict[str, StudyResult]:
    """Run ``runs`` synthetic runs and estimate each with every config of ``configs``.

    Parameters
    ----------
    seed : int
        Root seed; run r uses the r-th spawned child generator.
    runs : int
    configs : dict of str to ObserverConfig
    **logs_kw
        Passed to :func:`synthetic_logs`.
    """
    from observer.estimate import estimate_from_logs
    from observer.geometry import link_geometry

    children = np.random.default_rng(seed).spawn(runs)
    ratios: dict[str, list] = {k: [] for k in configs}
    cover: dict[str, list] = {k: [] for k in configs}
    geom = None
    for rng in children:
        logs = synthetic_logs(rng, **logs_kw)
        geom = geom or link_geometry(logs.network)
        lam = logs.rate_per_s * 60.0
        for name, cfg in configs.items():
            e = estimate_from_logs(logs.network, logs.tracks, logs.poses, cfg,
                                   geometry=geom).estimates
            ok = e["exposure_s"].to_numpy() > 0
            ratios[name].append(e["rate_per_min"].to_numpy()[ok] / lam)
            cover[name].append(((e["lower_per_min"] <= lam) & (e["upper_per_min"] >= lam))
                               .to_numpy()[ok])
    return {k: StudyResult(np.concatenate(ratios[k]), np.concatenate(cover[k]))
            for k in configs}


def drive_route(network: PedestrianNetwork, n_links: int, start: str | None = None
                ) -> list[str]:
    """Drivable link sequence: at each link end take the least-visited successor (paper V-B)."""
    succ = network.drive_successors
    cur = start or next(iter(succ))
    visits = {lk: 0 for lk in succ}
    route = [cur]
    visits[cur] += 1
    for _ in range(n_links - 1):
        nxt = succ.get(cur) or ()
        if not nxt:
            break
        cur = min(nxt, key=lambda lk: (visits[lk], list(succ).index(lk)))
        visits[cur] += 1
        route.append(cur)
    return route


def network_logs(
    rng: np.random.Generator,
    network: PedestrianNetwork,
    duration_s: float = 3600.0,
    rate_per_s: float = 1.62 / 60.0,
    vehicles: int = 1,
    speed_mean_mps: float = 1.5,
    speed_sd_mps: float = 0.4,
    speed_min_mps: float = 0.5,
    speed_max_mps: float = 2.5,
    sidewalk_offset_m: float = 3.0,
    shuttle_speed_mps: float = 3.5,
    sample_hz: float = 10.0,
    range_m: float = 20.0,
    fov_deg: float = 160.0,
) -> SyntheticLogs:
    """Oracle-like logs on any network: Poisson walkers on every link, shuttles on routes.

    Each shuttle drives :func:`drive_route` from a different drivable link at constant
    speed, joining consecutive links by straight lines; walkers follow the link's centre
    line at a random lateral offset of +/- ``sidewalk_offset_m``. Tracks hold every walker
    inside any shuttle's sector at ``sample_hz`` (one track per walker, exact velocities).
    """
    from observer.geometry import link_geometry

    geom = link_geometry(network)
    lengths = geom.lengths_m
    n_links = len(lengths)
    tj = np.arange(int(np.floor(duration_s * sample_hz)) + 1) / sample_hz
    drivable = list(network.drive_successors)
    pose_rows = []
    vpos, vyaw = [], []
    need = int(duration_s * shuttle_speed_mps / max(lengths.min(), 1.0)) + 2
    for k in range(vehicles):
        route = drive_route(network, need, drivable[(k * 7) % len(drivable)])
        pts = np.vstack([np.asarray(network.links[lk].geometry.coords)[:, :2] for lk in route])
        seg = np.diff(pts, axis=0)
        sl = np.hypot(seg[:, 0], seg[:, 1])
        keep = sl > 1e-9
        pts = np.vstack([pts[:1], pts[1:][keep]])
        seg, sl = seg[keep], sl[keep]
        cum = np.concatenate([[0.0], np.cumsum(sl)])
        s = np.minimum(tj * shuttle_speed_mps, cum[-1])
        i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(sl) - 1)
        u = (s - cum[i]) / sl[i]
        xy = pts[i] + u[:, None] * seg[i]
        yaw = np.arctan2(seg[i, 1], seg[i, 0])
        vpos.append(xy)
        vyaw.append(yaw)
        pose_rows.append(pd.DataFrame({"time_s": tj, "vehicle_id": f"v{k}", "x_m": xy[:, 0],
                                       "y_m": xy[:, 1], "yaw_rad": yaw}))
    poses = pd.concat(pose_rows, ignore_index=True).sort_values(["time_s", "vehicle_id"],
                                                                kind="stable")
    t_start = -float(lengths.max()) / speed_min_mps - 10.0
    counts = rng.poisson(rate_per_s * (duration_s - t_start), size=n_links)
    lk_of = np.repeat(np.arange(n_links), counts)
    tp = rng.uniform(t_start, duration_s, size=lk_of.size)
    a, b = (speed_min_mps - speed_mean_mps) / speed_sd_mps, \
        (speed_max_mps - speed_mean_mps) / speed_sd_mps
    v = stats.truncnorm.rvs(a, b, loc=speed_mean_mps, scale=speed_sd_mps, size=lk_of.size,
                            random_state=rng)
    off = np.where(rng.random(lk_of.size) < 0.5, -sidewalk_offset_m, sidewalk_offset_m)
    link_off = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    gstart = link_off[geom.seg_link] + geom.seg_s0
    normal = geom.seg_normal
    half = np.radians(fov_deg) / 2.0
    out = []
    for chunk in np.array_split(np.arange(lk_of.size), max(1, lk_of.size // 2000)):
        j0 = np.ceil(np.maximum(tp[chunk], 0.0) * sample_hz).astype(np.int64)
        j1 = np.floor(np.minimum(tp[chunk] + lengths[lk_of[chunk]] / v[chunk], duration_s)
                      * sample_hz).astype(np.int64)
        nj = np.maximum(j1 - j0 + 1, 0)
        w = np.repeat(chunk, nj)
        j = np.repeat(j0, nj) + (np.arange(nj.sum()) - np.repeat(np.cumsum(nj) - nj, nj))
        s = np.clip(v[w] * (j / sample_hz - tp[w]), 0.0, lengths[lk_of[w]])
        gi = np.searchsorted(gstart, link_off[lk_of[w]] + s, side="right") - 1
        gi = np.clip(gi, 0, len(gstart) - 1)
        u = np.clip((s - geom.seg_s0[gi]) / geom.seg_len[gi], 0.0, 1.0)
        xy = geom.seg_a[gi] + u[:, None] * geom.seg_e[gi] + off[w][:, None] * normal[gi]
        inside = np.zeros(len(w), dtype=bool)
        for k in range(vehicles):
            d = xy - vpos[k][j]
            ang = np.abs(np.angle(np.exp(1j * (np.arctan2(d[:, 1], d[:, 0]) - vyaw[k][j]))))
            inside |= (np.hypot(d[:, 0], d[:, 1]) <= range_m) & (ang <= half)
        vel = geom.seg_e[gi] / geom.seg_len[gi][:, None] * v[w][:, None]
        out.append(pd.DataFrame({"time_s": j[inside] / sample_hz, "track_id": w[inside],
                                 "x_m": xy[inside, 0], "y_m": xy[inside, 1],
                                 "vx_mps": vel[inside, 0], "vy_mps": vel[inside, 1]}))
    tracks = pd.concat(out, ignore_index=True).sort_values(["time_s", "track_id"],
                                                           kind="stable")
    ids = np.array(network.link_ids, dtype=object)
    arrivals = pd.DataFrame({"link": ids[lk_of], "t_enter_s": tp, "speed_mps": v,
                             "offset_m": off})
    return SyntheticLogs(network, tracks.reset_index(drop=True), poses.reset_index(drop=True),
                         arrivals, rate_per_s)
