"""Synthetic logs with a known arrival rate, for tests and the estimator study (no SUMO).

``n_paths`` parallel straight paths, far enough apart that a sensor sees only its own; each
path gives two links (``a{i}->b{i}`` and ``b{i}->a{i}``). One shuttle per path (``v{i}``)
drives its centre line back and forth at ``shuttle_speed_mps`` (random phase), or is parked
mid-path facing ``a -> b``. Tracks are emitted like an oracle perception: every walker
inside the vehicle's sensing sector at ``sample_hz``, with exact velocities (or none).
:func:`network_logs` does the same on any network with shuttles on routes.

The walkers (:func:`draw_walkers`), with known truth in ``SyntheticLogs.arrivals``:

- *persons* enter each link at rate ``rate_per_s`` (the paper's lambda counts persons), in
  *groups*: groups arrive as a Poisson process of rate ``rate_per_s / E[S]`` with sizes S
  from ``group_size_probs`` (P(S = 1), P(S = 2), ...; one row per link for per-link
  probabilities). Members of a group enter together, walk side by side (lateral spacing
  ``group_spacing_m``, along-link stagger uniform in +/- ``group_stagger_m``) at one pace;
- *pace per link*: speeds are a normal truncated to [``speed_min_mps``, ``speed_max_mps``]
  with sd ``speed_sd_mps`` and mean ``speed_mean_mps``, or the link's own mean from
  ``link_speed_means_mps``;
- *stops*: with probability ``stop_prob`` a group stops once, at a uniform position of the
  link, for a duration uniform in ``stop_duration_s`` (standing still, velocity 0), then
  walks on at its pace;
- on a sidewalk chosen at random (lateral offset +/- ``sidewalk_offset_m``), leaving at the
  far end.

With the defaults (single walkers, one pace, no stops) the random draws are those of the
plain world, so the same seed gives the same logs as before these options existed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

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
        Every person: ``link, t_enter_s, speed_mps, offset_m, group, group_size, stop_at_m,
        stop_s`` (stop_s 0 when it does not stop).
    rate_per_s : float or ndarray
        The true person arrival rate of every link (1/s).
    """

    network: PedestrianNetwork
    tracks: pd.DataFrame
    poses: pd.DataFrame
    arrivals: pd.DataFrame
    rate_per_s: float | np.ndarray

    @property
    def link_rate_per_s(self) -> np.ndarray:
        """True person rate of every link in network order (1/s)."""
        return np.broadcast_to(np.asarray(self.rate_per_s, float),
                               (len(self.network.links),)).copy()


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


@dataclass(frozen=True)
class WalkerModel:
    """How synthetic walkers arrive, walk and stop (module docstring).

    Attributes
    ----------
    rate_per_s : float or ndarray of shape (L,)
        Person arrival rate per link (1/s).
    speed_mean_mps, speed_sd_mps, speed_min_mps, speed_max_mps : float
        Truncated-normal pace (m/s).
    link_speed_means_mps : ndarray of shape (L,), optional
        Per-link mean pace (m/s), replacing ``speed_mean_mps``.
    group_size_probs : sequence of float or ndarray of shape (L, S), optional
        P(S = 1), P(S = 2), ... (all links, or one row per link). None: single walkers.
    group_spacing_m : float
        Lateral distance between neighbours of a group (m).
    group_stagger_m : float
        Members' along-link offsets are uniform in +/- this (m).
    stop_prob : float
        Probability that a group stops once on its link.
    stop_duration_s : (float, float)
        Uniform range of a stop's duration (s).
    sidewalk_offset_m : float
        Lateral offset of the sidewalks (m).
    """

    rate_per_s: float | np.ndarray = 1.62 / 60.0
    speed_mean_mps: float = 1.5
    speed_sd_mps: float = 0.4
    speed_min_mps: float = 0.5
    speed_max_mps: float = 2.5
    link_speed_means_mps: np.ndarray | None = None
    group_size_probs: np.ndarray | tuple | None = None
    group_spacing_m: float = 0.6
    group_stagger_m: float = 0.3
    stop_prob: float = 0.0
    stop_duration_s: tuple[float, float] = field(default=(10.0, 60.0))
    sidewalk_offset_m: float = 3.0

    def size_probs(self, n_links: int) -> np.ndarray | None:
        """Group-size probabilities per link, shape (L, S); None for single walkers."""
        if self.group_size_probs is None:
            return None
        p = np.asarray(self.group_size_probs, float)
        p = np.broadcast_to(p, (n_links, p.shape[-1])) if p.ndim == 1 else p
        if p.shape[0] != n_links or np.any(p < 0) or not np.allclose(p.sum(axis=1), 1.0):
            raise ValueError("group_size_probs: expected probabilities summing to 1 per link")
        return p

    @property
    def max_stop_s(self) -> float:
        return float(self.stop_duration_s[1]) if self.stop_prob > 0 else 0.0


@dataclass(frozen=True)
class Walkers:
    """Every person of a synthetic run (arrays of shape (N,))."""

    link: np.ndarray
    t_enter_s: np.ndarray
    speed_mps: np.ndarray
    offset_m: np.ndarray
    along_m: np.ndarray
    group: np.ndarray
    group_size: np.ndarray
    stop_at_m: np.ndarray
    stop_s: np.ndarray

    def __len__(self) -> int:
        return len(self.link)

    def along(self, w: np.ndarray, t: np.ndarray, length_m: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
        """Arclength (m) and speed (m/s) of persons ``w`` at times ``t`` (s)."""
        v = self.speed_mps[w]
        walked = v * (t - self.t_enter_s[w]) + self.along_m[w]
        dur = self.stop_s[w]
        t_stop = self.stop_at_m[w] / v  # the whole group stops at once
        since = t - self.t_enter_s[w]
        stopped = (dur > 0) & (since >= t_stop) & (since < t_stop + dur)
        after = (dur > 0) & (since >= t_stop + dur)
        s = np.where(stopped, v * t_stop + self.along_m[w],
                     np.where(after, walked - v * dur, walked))
        return np.clip(s, 0.0, length_m), np.where(stopped, 0.0, v)

    def exit_s(self, length_m: np.ndarray) -> np.ndarray:
        """Time each person leaves its link (s)."""
        return self.t_enter_s + (length_m - self.along_m) / self.speed_mps + self.stop_s

    def frame(self, link_ids: tuple[str, ...]) -> pd.DataFrame:
        ids = np.array(link_ids, dtype=object)
        return pd.DataFrame({"link": ids[self.link], "t_enter_s": self.t_enter_s,
                             "speed_mps": self.speed_mps, "offset_m": self.offset_m,
                             "group": self.group, "group_size": self.group_size,
                             "stop_at_m": self.stop_at_m, "stop_s": self.stop_s})


def _draw_groups(rng: np.random.Generator, model: WalkerModel, n_links: int,
                 t_start: float, duration_s: float):
    """Group arrivals: link, entry time, pace, sidewalk (the plain world's draws)."""
    probs = model.size_probs(n_links)
    if probs is None:
        counts = rng.poisson(model.rate_per_s * (duration_s - t_start), size=n_links) \
            if np.ndim(model.rate_per_s) == 0 else \
            rng.poisson(np.asarray(model.rate_per_s) * (duration_s - t_start))
    else:
        mean_size = probs @ np.arange(1, probs.shape[1] + 1)
        counts = rng.poisson(np.broadcast_to(model.rate_per_s, (n_links,)) / mean_size
                             * (duration_s - t_start))
    lk = np.repeat(np.arange(n_links), counts)
    tp = rng.uniform(t_start, duration_s, size=lk.size)
    sd = model.speed_sd_mps
    if model.link_speed_means_mps is None:
        mu = model.speed_mean_mps
        a, b = (model.speed_min_mps - mu) / sd, (model.speed_max_mps - mu) / sd
        v = stats.truncnorm.rvs(a, b, loc=mu, scale=sd, size=lk.size, random_state=rng)
    else:
        mu = np.asarray(model.link_speed_means_mps, float)[lk]
        a, b = (model.speed_min_mps - mu) / sd, (model.speed_max_mps - mu) / sd
        v = stats.truncnorm.rvs(a, b, loc=mu, scale=sd, size=lk.size, random_state=rng)
    off = np.where(rng.random(lk.size) < 0.5, -model.sidewalk_offset_m,
                   model.sidewalk_offset_m)
    return lk, tp, np.asarray(v, float), off, probs


def _expand(rng: np.random.Generator, model: WalkerModel, lk, tp, v, off, probs,
            length_m: np.ndarray) -> Walkers:
    """Groups -> persons, and stops (drawn after the plain world's draws)."""
    n = lk.size
    if probs is None:
        size = np.ones(n, np.int64)
    else:
        cum = np.cumsum(probs[lk], axis=1)
        size = 1 + (rng.random(n)[:, None] > cum).sum(axis=1)
    stop_at = np.zeros(n)
    stop_s = np.zeros(n)
    if model.stop_prob > 0:
        stops = rng.random(n) < model.stop_prob
        stop_at = np.where(stops, rng.uniform(0.0, 1.0, n) * length_m[lk], 0.0)
        lo, hi = model.stop_duration_s
        stop_s = np.where(stops, rng.uniform(lo, hi, n), 0.0)
    g = np.repeat(np.arange(n), size)
    member = np.arange(int(size.sum())) - np.repeat(np.cumsum(size) - size, size)
    along = np.zeros(len(g))
    if probs is not None:
        along = np.where(size[g] > 1, rng.uniform(-1.0, 1.0, len(g)) * model.group_stagger_m,
                         0.0)
    # members side by side toward the path's centre, on the group's sidewalk
    offset = off[g] - np.sign(off[g]) * member * model.group_spacing_m
    return Walkers(lk[g], tp[g], v[g], offset, along, g, size[g], stop_at[g], stop_s[g])


def draw_walkers(rng: np.random.Generator, model: WalkerModel, length_m: np.ndarray,
                 duration_s: float, t_start: float) -> Walkers:
    """Every person entering the links in [t_start, duration_s) (module docstring)."""
    lk, tp, v, off, probs = _draw_groups(rng, model, len(length_m), t_start, duration_s)
    return _expand(rng, model, lk, tp, v, off, probs, np.asarray(length_m, float))


def _model(kw: dict) -> WalkerModel:
    names = set(WalkerModel.__dataclass_fields__)
    return WalkerModel(**{k: kw.pop(k) for k in list(kw) if k in names})


def synthetic_logs(
    rng: np.random.Generator,
    n_paths: int = 20,
    duration_s: float = 900.0,
    length_m: float = 100.0,
    parked: bool = False,
    shuttle_speed_mps: float = 3.5,
    sample_hz: float = 10.0,
    range_m: float = 20.0,
    fov_deg: float = 160.0,
    velocities: bool = True,
    spacing_m: float = 200.0,
    **walkers,
) -> SyntheticLogs:
    """Simulate one run; see the module docstring. Vectorised over walkers and samples.

    ``walkers`` are :class:`WalkerModel` fields (``rate_per_s``, ``group_size_probs``,
    ``link_speed_means_mps``, ``stop_prob``, ...).
    """
    model = _model(dict(walkers))
    unknown = set(walkers) - set(WalkerModel.__dataclass_fields__)
    if unknown:
        raise TypeError(f"unknown synthetic_logs argument(s): {', '.join(sorted(unknown))}")
    net = parallel_paths(n_paths, length_m, spacing_m)
    n_links = 2 * n_paths
    lengths = np.full(n_links, float(length_m))
    t_start = -length_m / model.speed_min_mps - 10.0 - model.max_stop_s
    # arrivals of all 2 * n_paths links at once
    lk, tp, v, off, probs = _draw_groups(rng, model, n_links, t_start, duration_s)
    phase = rng.uniform(0.0, 2.0 * length_m / shuttle_speed_mps, size=n_paths)
    wk = _expand(rng, model, lk, tp, v, off, probs, lengths)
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
    j0 = np.ceil(np.maximum(wk.t_enter_s, 0.0) * sample_hz).astype(np.int64)
    j1 = np.floor(np.minimum(wk.exit_s(lengths[wk.link]), duration_s) * sample_hz
                  ).astype(np.int64)
    nj = np.maximum(j1 - j0 + 1, 0)
    w = np.repeat(np.arange(len(wk)), nj)
    j = np.repeat(j0, nj) + (np.arange(nj.sum()) - np.repeat(np.cumsum(nj) - nj, nj))
    t = j / sample_hz
    if model.stop_prob > 0 or probs is not None:
        x_along, speed = wk.along(w, t, lengths[wk.link[w]])
    else:  # the plain world's arithmetic, so its logs stay the same bits
        x_along, speed = wk.speed_mps[w] * (t - wk.t_enter_s[w]), wk.speed_mps[w]
    lkw = wk.link[w]
    path = lkw // 2
    forward = (lkw % 2) == 0  # links are a->b, b->a per path in network order
    x = np.where(forward, x_along, length_m - x_along)
    y = path * spacing_m + wk.offset_m[w]
    s_v, yaw_v = shuttle_track(t, length_m, shuttle_speed_mps, phase[path], parked)
    dx, dy = x - s_v, y - path * spacing_m
    ang = np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - yaw_v))))
    inside = (np.hypot(dx, dy) <= range_m) & (ang <= np.radians(fov_deg) / 2.0)
    tracks = pd.DataFrame({
        "time_s": t[inside], "track_id": w[inside], "x_m": x[inside], "y_m": y[inside],
    })
    if velocities:
        tracks["vx_mps"] = np.where(forward, speed, -speed)[inside]
        tracks["vy_mps"] = 0.0
    tracks = tracks.sort_values(["time_s", "track_id"], kind="stable").reset_index(drop=True)
    return SyntheticLogs(net, tracks, poses.reset_index(drop=True), wk.frame(net.link_ids),
                         model.rate_per_s)


@dataclass(frozen=True)
class StudyResult:
    """Bias, coverage and width of one estimator config over many link-runs.

    Attributes
    ----------
    ratio : ndarray, shape (R,)
        lambda_hat / lambda per link-run (links with zero exposure excluded).
    covered : ndarray of bool, shape (R,)
        Whether the interval contains lambda.
    width : ndarray, shape (R,)
        Interval width relative to lambda, (upper - lower) / lambda.
    link : ndarray of int, shape (R,)
        Link index of each link-run.
    """

    ratio: np.ndarray
    covered: np.ndarray
    width: np.ndarray
    link: np.ndarray

    def subset(self, links: np.ndarray) -> StudyResult:
        """The link-runs of the links whose mask ``links`` (shape (L,)) is True."""
        m = np.asarray(links, bool)[self.link]
        return StudyResult(self.ratio[m], self.covered[m], self.width[m], self.link[m])

    def __len__(self) -> int:
        return len(self.ratio)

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

    @property
    def coverage_se(self) -> float:
        """Binomial standard error of :attr:`coverage`."""
        c = self.coverage
        return float(np.sqrt(c * (1 - c) / len(self.covered)))

    @property
    def mean_width(self) -> float:
        """Mean relative interval width."""
        return float(self.width.mean())


def estimator_study(
    seed: int, runs: int, configs: dict, network: PedestrianNetwork | None = None,
    vehicles: int = 1, **logs_kw
) -> dict[str, StudyResult]:
    """Run ``runs`` synthetic runs and estimate each with every config of ``configs``.

    Configs that differ only in :data:`observer.estimate.SOLVE_FIELDS` share one pass over
    the logs (the candidate windows are re-solved under each).

    Parameters
    ----------
    seed : int
        Root seed; run r uses the r-th spawned child generator.
    runs : int
    configs : dict of str to ObserverConfig
    network : PedestrianNetwork, optional
        Use :func:`network_logs` on it (with ``vehicles`` shuttles) instead of the parallel
        paths of :func:`synthetic_logs`.
    **logs_kw
        Passed to :func:`synthetic_logs` / :func:`network_logs`.
    """
    from observer.estimate import MovingObserver, _stage1
    from observer.geometry import link_geometry

    children = np.random.default_rng(seed).spawn(runs)
    parts: dict[str, list[tuple]] = {k: [] for k in configs}
    groups: dict = {}
    for name, cfg in configs.items():
        groups.setdefault(_stage1(cfg), []).append(name)
    geom = None
    for rng in children:
        if network is None:
            logs = synthetic_logs(rng, **logs_kw)
        else:
            logs = network_logs(rng, network, vehicles=vehicles, **logs_kw)
        geom = geom or link_geometry(logs.network)
        lam = logs.link_rate_per_s * 60.0
        for names in groups.values():
            obs = MovingObserver(logs.network, configs[names[0]], geometry=geom)
            obs.feed_log(logs.tracks, logs.poses)
            for name in names:
                e = obs.estimate_table(configs[name])
                ok = e["exposure_s"].to_numpy() > 0
                lo, hi = e["lower_per_min"].to_numpy(), e["upper_per_min"].to_numpy()
                parts[name].append((e["rate_per_min"].to_numpy()[ok] / lam[ok],
                                    ((lo <= lam) & (hi >= lam))[ok], ((hi - lo) / lam)[ok],
                                    np.flatnonzero(ok)))
    return {k: StudyResult(*(np.concatenate([p[i] for p in v]) for i in range(4)))
            for k, v in parts.items()}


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
    vehicles: int = 1,
    shuttle_speed_mps: float = 3.5,
    sample_hz: float = 10.0,
    range_m: float = 20.0,
    fov_deg: float = 160.0,
    **walkers,
) -> SyntheticLogs:
    """Oracle-like logs on any network: Poisson walkers on every link, shuttles on routes.

    Each shuttle drives :func:`drive_route` from a different drivable link at constant
    speed, joining consecutive links by straight lines; walkers (:class:`WalkerModel`
    fields in ``walkers``) follow the link's centre line at their lateral offset. Tracks
    hold every walker inside any shuttle's sector at ``sample_hz`` (one track per person,
    exact velocities).
    """
    from observer.geometry import link_geometry

    model = _model(dict(walkers))
    unknown = set(walkers) - set(WalkerModel.__dataclass_fields__)
    if unknown:
        raise TypeError(f"unknown network_logs argument(s): {', '.join(sorted(unknown))}")
    geom = link_geometry(network)
    lengths = geom.lengths_m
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
    t_start = -float(lengths.max()) / model.speed_min_mps - 10.0 - model.max_stop_s
    wk = draw_walkers(rng, model, lengths, duration_s, t_start)
    plain = model.stop_prob == 0 and model.group_size_probs is None
    link_off = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    gstart = link_off[geom.seg_link] + geom.seg_s0
    normal = geom.seg_normal
    half = np.radians(fov_deg) / 2.0
    out = []
    exit_s = wk.exit_s(lengths[wk.link])
    for chunk in np.array_split(np.arange(len(wk)), max(1, len(wk) // 2000)):
        j0 = np.ceil(np.maximum(wk.t_enter_s[chunk], 0.0) * sample_hz).astype(np.int64)
        j1 = np.floor(np.minimum(exit_s[chunk], duration_s) * sample_hz).astype(np.int64)
        nj = np.maximum(j1 - j0 + 1, 0)
        w = np.repeat(chunk, nj)
        j = np.repeat(j0, nj) + (np.arange(nj.sum()) - np.repeat(np.cumsum(nj) - nj, nj))
        lw = lengths[wk.link[w]]
        if plain:  # the plain world's arithmetic, so its logs stay the same bits
            s = np.clip(wk.speed_mps[w] * (j / sample_hz - wk.t_enter_s[w]), 0.0, lw)
            speed = wk.speed_mps[w]
        else:
            s, speed = wk.along(w, j / sample_hz, lw)
        gi = np.searchsorted(gstart, link_off[wk.link[w]] + s, side="right") - 1
        gi = np.clip(gi, 0, len(gstart) - 1)
        u = np.clip((s - geom.seg_s0[gi]) / geom.seg_len[gi], 0.0, 1.0)
        xy = (geom.seg_a[gi] + u[:, None] * geom.seg_e[gi]
              + wk.offset_m[w][:, None] * normal[gi])
        inside = np.zeros(len(w), dtype=bool)
        for k in range(vehicles):
            d = xy - vpos[k][j]
            ang = np.abs(np.angle(np.exp(1j * (np.arctan2(d[:, 1], d[:, 0]) - vyaw[k][j]))))
            inside |= (np.hypot(d[:, 0], d[:, 1]) <= range_m) & (ang <= half)
        vel = geom.seg_e[gi] / geom.seg_len[gi][:, None] * speed[:, None]
        out.append(pd.DataFrame({"time_s": j[inside] / sample_hz, "track_id": w[inside],
                                 "x_m": xy[inside, 0], "y_m": xy[inside, 1],
                                 "vx_mps": vel[inside, 0], "vy_mps": vel[inside, 1]}))
    tracks = pd.concat(out, ignore_index=True).sort_values(["time_s", "track_id"],
                                                           kind="stable")
    return SyntheticLogs(network, tracks.reset_index(drop=True), poses.reset_index(drop=True),
                         wk.frame(network.link_ids), model.rate_per_s)
