"""Dynamic Means clustering (Campbell, Liu, Kulis, How, Roy, NeurIPS 2013) for LIDAR points.

Three layers:

- :func:`dynamic_means_reference` is the algorithm as published (Campbell et al. 2013):
  points one by one in random order, a revived old cluster moves at once, iterate
  assignment/update until the objective stops decreasing, keep the best of several random
  restarts. It is the yardstick; it is too slow for 50 Hz x hours.
- :func:`dynamic_means_step` is the variant the pipeline runs: the same objective and the same
  cost terms, with one deterministic assignment order and vectorised cost matrices: every
  point (or blob) first goes to the cheapest old cluster if that beats ``lambda``; the rest
  are born in scan order (joining a cluster born earlier in the frame if cheaper); then
  assignment/update iterations run while the objective decreases. It also accepts *weighted*
  points (blobs of consecutive scan points, :func:`scan_blobs`): a blob of ``n`` points with
  mean ``y`` costs ``n ||y - theta||^2`` to an active cluster,
  ``gamma n / (gamma + n) ||y - phi||^2 + Q dt`` to revive an old one (the exact objective
  increase, which for n = 1 is the published cost) and ``lambda`` to start a new one.
  Measured on the synthetic ROC scene (``benchmarks/bench_fusion.py --dm-quality``): on
  single points it returns the 10-restart reference's partition in 45 of 60 frames at ~1/500
  of its time (149 us vs 75 ms per frame in numpy), so the pipeline runs it on points without
  restarts. On blobs it splits extended objects (benches, wall residue) differently, often at
  a lower objective than the reference, so blobs are opt-in (``DynamicMeansConfig.use_blobs``).
  :class:`CompiledDynamicMeans` runs the same variant over a batch of frames in one compiled
  call (:mod:`fusion.kernels.dynamic_means`), with the same results bit for bit.
- :class:`DynamicMeans` is the thin stateful shell with ``step(t_s, ...)``: cluster ids that
  persist, births, deaths (unobserved for more than ``T_Q`` frames), revivals, and an
  alpha-beta filter on each centre for velocity.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fusion.config import DynamicMeansConfig

#: An iteration must lower the objective by more than this (m^2) to be kept: stops the
#: assignment/update loop on changes that are rounding, not improvement.
_OBJ_TOL = 1e-12
#: Floor of the time between two observations of a cluster in the alpha-beta filter (s).
_MIN_DT_S = 1e-6


@dataclass
class ClusterState:
    """Old clusters carried between frames (arrays of length K).

    Attributes
    ----------
    ids : (K,) int array
        Persistent cluster ids.
    phi : (K, 2) float array
        Last centre (m).
    weight : (K,) float array
        w_k.
    age : (K,) float array
        dt_k: frames since last observed (1 right after an observation).
    """

    ids: np.ndarray
    phi: np.ndarray
    weight: np.ndarray
    age: np.ndarray

    @staticmethod
    def empty() -> ClusterState:
        """No clusters."""
        return ClusterState(np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0), np.zeros(0))

    def __len__(self) -> int:
        return len(self.ids)


def _objective(lab, sums, counts, sse, theta, gamma, phi, age, q, lam, n_old):
    """DM objective of a labelling (labels: 0..n_old-1 old, >= n_old new)."""
    k = len(theta)
    if k == 0:
        return 0.0
    ybar = sums / counts[:, None]
    dd = ybar - theta[lab]
    within = float(np.sum(sse) + np.dot(counts, dd[:, 0] ** 2 + dd[:, 1] ** 2))
    used = np.bincount(lab, minlength=k) > 0
    obj = within + lam * int(used[n_old:].sum())
    if n_old:
        old = used[:n_old]
        if old.any():
            dp = theta[:n_old][old] - phi[old]
            obj += float(np.sum(q * age[old] + gamma[old] * (dp[:, 0] ** 2 + dp[:, 1] ** 2)))
    return obj


def _centres(lab, sums, counts, gamma, phi, n_old, k):
    n = np.bincount(lab, weights=counts, minlength=k)
    sx = np.bincount(lab, weights=sums[:, 0], minlength=k)
    sy = np.bincount(lab, weights=sums[:, 1], minlength=k)
    den = n.copy()
    if n_old:
        den[:n_old] += gamma
        sx[:n_old] += gamma * phi[:, 0]
        sy[:n_old] += gamma * phi[:, 1]
    den = np.where(den > 0, den, 1.0)
    theta = np.empty((k, 2))
    theta[:, 0] = sx / den
    theta[:, 1] = sy / den
    return theta, n


def _sqdist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return (a[:, 0, None] - b[None, :, 0]) ** 2 + (a[:, 1, None] - b[None, :, 1]) ** 2


def dynamic_means_step(
    sums: np.ndarray,
    counts: np.ndarray,
    sse: np.ndarray,
    state: ClusterState,
    config: DynamicMeansConfig,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One Dynamic Means time step on weighted points, deterministic order.

    Parameters
    ----------
    sums : (m, 2) float array
        Sum of the points of each blob (m).
    counts : (m,) float array
        Number of points in each blob (> 0).
    sse : (m,) float array
        Sum of squared distances of each blob's points to its mean (m^2).
    state : ClusterState
        Old clusters (not modified).
    config : DynamicMeansConfig
        lambda, T_Q, k_tau, iterations.

    Returns
    -------
    label : (m,) int array
        Cluster of each blob: ``0..K-1`` old clusters (indices into ``state``), ``>= K`` new.
    theta : (k, 2) float array
        Centre of every cluster (old ones first; unobserved old ones keep ``phi``) (m).
    n_points : (k,) float array
        Points assigned to each cluster this step.
    """
    lam, q, tau = config.lambda_m2, config.q, config.tau
    m, k_old = len(counts), len(state)
    phi, age = state.phi, state.age
    if m == 0:
        return np.zeros(0, np.int64), phi.copy(), np.zeros(k_old)
    gamma = 1.0 / (1.0 / state.weight + age * tau)
    ybar = sums / counts[:, None]
    cn = counts[:, None]
    # Initial assignment: each blob to the cheapest old cluster if cheaper than a new one.
    if k_old:
        g_n = gamma * cn / (gamma + cn)
        d2o = _sqdist(ybar, phi)
        cost = g_n * d2o + q * age
        lab = np.argmin(cost, axis=1)
        born = cost[np.arange(m), lab] >= lam
    else:
        lab = np.zeros(m, np.int64)
        born = np.ones(m, bool)
    # Births in scan order: join a new cluster already started this step, or start one.
    k = k_old
    if born.any():
        nsx: list[float] = []
        nsy: list[float] = []
        ncnt: list[float] = []
        for i in np.nonzero(born)[0].tolist():
            yx, yy = float(ybar[i, 0]), float(ybar[i, 1])
            c = float(counts[i])
            j_best, c_best = -1, lam
            for j in range(len(ncnt)):
                mx, my = nsx[j] / ncnt[j], nsy[j] / ncnt[j]
                cst = c * ((yx - mx) ** 2 + (yy - my) ** 2)
                if cst < c_best:
                    j_best, c_best = j, cst
            if j_best < 0:
                nsx.append(float(sums[i, 0]))
                nsy.append(float(sums[i, 1]))
                ncnt.append(c)
                j_best = len(ncnt) - 1
            else:
                nsx[j_best] += float(sums[i, 0])
                nsy[j_best] += float(sums[i, 1])
                ncnt[j_best] += c
            lab[i] = k_old + j_best
        k = k_old + len(ncnt)
    theta, n = _centres(lab, sums, counts, gamma, phi, k_old, k)
    obj = None
    ar = np.arange(m)
    for _ in range(config.max_iterations - 1):
        # Re-assign with fixed centres: active clusters at n||y - theta||^2, idle old ones at
        # the revival cost; a blob farther than lambda from all of them starts a cluster.
        d2 = _sqdist(ybar, theta)
        cost = cn * d2
        active = n > 0
        if k_old:
            idle = ~active[:k_old]
            if idle.any():
                cost[:, :k_old][:, idle] = (g_n[:, idle] * d2[:, :k_old][:, idle]
                                            + q * age[idle])
        if not active[k_old:].all():
            cost[:, k_old:][:, ~active[k_old:]] = np.inf
        new_lab = np.argmin(cost, axis=1)
        fresh = cost[ar, new_lab] > lam
        if fresh.any():
            new_lab[fresh] = k + np.arange(int(fresh.sum()))
        if np.array_equal(new_lab, lab):
            break
        # Compact new-cluster labels.
        k2 = k + int(fresh.sum())
        used = np.bincount(new_lab, minlength=k2) > 0
        used[:k_old] = True
        remap = np.cumsum(used) - 1
        cand = remap[new_lab]
        kc = int(used.sum())
        th2, n2 = _centres(cand, sums, counts, gamma, phi, k_old, kc)
        if obj is None:
            obj = _objective(lab, sums, counts, sse, theta, gamma, phi, age, q, lam, k_old)
        obj2 = _objective(cand, sums, counts, sse, th2, gamma, phi, age, q, lam, k_old)
        if obj2 >= obj - _OBJ_TOL:
            break
        lab, theta, n, k, obj = cand, th2, n2, kc, obj2
    return lab, theta, n


def end_of_step(
    state: ClusterState,
    theta: np.ndarray,
    n_points: np.ndarray,
    new_ids: np.ndarray,
    config: DynamicMeansConfig,
) -> tuple[ClusterState, np.ndarray, np.ndarray]:
    """Weights, ages and deaths after a step (the paper's end-of-step update).

    Observed old clusters: ``w <- gamma + n``, age 1; new clusters: ``w <- n``, age 1;
    unobserved ones: age + 1. A cluster dies when its age exceeds ``T_Q``.

    Parameters
    ----------
    state : ClusterState
        Old clusters before the step.
    theta, n_points : arrays from :func:`dynamic_means_step`
        Centres and point counts of all clusters (old first).
    new_ids : (k - K,) int array
        Ids for the new clusters.
    config : DynamicMeansConfig

    Returns
    -------
    state : ClusterState
        Clusters alive after the step.
    ids : (k,) int array
        Id of every cluster of the step (old then new), alive or not.
    alive : (k,) bool array
        Which of them are in the returned state.
    """
    k_old = len(state)
    obs = n_points > 0
    if k_old:
        gamma = 1.0 / (1.0 / state.weight + state.age * config.tau)
        w_old = np.where(obs[:k_old], gamma + n_points[:k_old], state.weight)
        w = np.concatenate([w_old, n_points[k_old:]])
        age = np.concatenate([state.age + 1.0, np.ones(len(theta) - k_old)])
        ids = np.concatenate([state.ids, new_ids])
    else:
        w = n_points.astype(float)
        age = np.ones(len(theta))
        ids = np.asarray(new_ids, np.int64)
    age[obs] = 1.0
    phi = theta  # unobserved old clusters kept phi in theta
    alive = (age <= config.t_q_frames) & (w > 0)
    return ClusterState(ids[alive], phi[alive], w[alive], age[alive]), ids, alive


def dynamic_means_reference(
    points: np.ndarray,
    state: ClusterState,
    config: DynamicMeansConfig,
    rng: np.random.Generator,
    restarts: int = 10,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """One Dynamic Means step as published: random point order, restarts, best objective.

    Parameters
    ----------
    points : (p, 2) float array
        This step's points (m).
    state : ClusterState
        Old clusters.
    config : DynamicMeansConfig
    rng : numpy.random.Generator
        Orders of the restarts.
    restarts : int
        Random restarts; the lowest objective wins.

    Returns
    -------
    label, theta, n_points
        As :func:`dynamic_means_step` (one point per blob).
    objective : float
        Objective of the returned labelling.
    """
    lam, q, tau = config.lambda_m2, config.q, config.tau
    y = np.asarray(points, float).reshape(-1, 2)
    p, k_old = len(y), len(state)
    phi, age = state.phi, state.age
    gamma = 1.0 / (1.0 / state.weight + age * tau) if k_old else np.zeros(0)
    ones = np.ones(p)
    zeros = np.zeros(p)
    best = None
    for _ in range(max(1, restarts)):
        order = rng.permutation(p)
        # Sequential pass: clusters as lists of (sum, count); old ones start empty.
        c_sum = [np.zeros(2) for _ in range(k_old)]
        c_cnt = [0.0] * k_old
        lab = np.full(p, -1, np.int64)
        for i in order:
            yi = y[i]
            costs = []
            for j in range(len(c_cnt)):
                if c_cnt[j] > 0:
                    if j < k_old:
                        th = (gamma[j] * phi[j] + c_sum[j]) / (gamma[j] + c_cnt[j])
                    else:
                        th = c_sum[j] / c_cnt[j]
                    costs.append(float(np.sum((yi - th) ** 2)))
                elif j < k_old:
                    costs.append(gamma[j] / (gamma[j] + 1) * float(np.sum((yi - phi[j]) ** 2))
                                 + q * age[j])
                else:
                    costs.append(np.inf)
            j = int(np.argmin(costs)) if costs else -1
            if j < 0 or costs[j] >= lam:
                c_sum.append(yi.copy())
                c_cnt.append(1.0)
                lab[i] = len(c_cnt) - 1
            else:
                c_sum[j] = c_sum[j] + yi
                c_cnt[j] += 1.0
                lab[i] = j
        k = len(c_cnt)
        theta, n = _centres(lab, y, ones, gamma, phi, k_old, k)
        obj = _objective(lab, y, ones, zeros, theta, gamma, phi, age, q, lam, k_old)
        for _ in range(100):
            active = n > 0
            d2 = np.sum((y[:, None, :] - theta[None, :, :]) ** 2, axis=2)
            cost = d2.copy()
            if k_old:
                rev = gamma / (gamma + 1) * d2[:, :k_old] + q * age
                cost[:, :k_old] = np.where(active[None, :k_old], d2[:, :k_old], rev)
            cost[:, k_old:][:, ~active[k_old:]] = np.inf
            cost = np.column_stack([cost, np.full(p, lam)])
            nl = np.argmin(cost, axis=1)
            nl = np.where(nl == cost.shape[1] - 1, k + np.arange(p), nl)
            used = np.zeros(k + p, bool)
            used[nl] = True
            used[:k_old] = True
            remap = np.cumsum(used) - 1
            nl = remap[nl]
            kc = int(used.sum())
            th2, n2 = _centres(nl, y, ones, gamma, phi, k_old, kc)
            o2 = _objective(nl, y, ones, zeros, th2, gamma, phi, age, q, lam, k_old)
            if o2 >= obj - _OBJ_TOL:
                break
            lab, theta, n, k, obj = nl, th2, n2, kc, o2
        if best is None or obj < best[3] - _OBJ_TOL:
            best = (lab, theta, n, obj)
    if best is None or p == 0:
        return np.zeros(0, np.int64), phi.copy(), np.zeros(k_old), 0.0
    return best


def scan_blobs(
    xy: np.ndarray,
    frame: np.ndarray,
    beam: np.ndarray,
    gap_m: float,
    max_extent_m: float,
    sensor_xy: np.ndarray | None = None,
    beam_step_rad: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Group consecutive scan points into small blobs (weighted points for Dynamic Means).

    Consecutive points of the same frame join while closer than
    ``max(gap_m, 2.5 range beam_step)`` (beam spacing grows with range); a blob is cut every
    ``max_extent_m`` from its first point, so no blob approaches ``sqrt(lambda)`` in size.

    Parameters
    ----------
    xy : (p, 2) float array
        Points in scan order, frame-major (m).
    frame, beam : (p,) int arrays
        Frame and beam of each point.
    gap_m, max_extent_m : float
        Join distance and largest blob extent (m).
    sensor_xy : (f, 2) float array, optional
        Sensor positions, for the range-dependent gap.
    beam_step_rad : float
        Beam spacing (rad).

    Returns
    -------
    blob_frame : (m,) int array
    sums : (m, 2) float array
    counts : (m,) float array
    sse : (m,) float array
    point_blob : (p,) int array
        Blob of each point.
    """
    p = len(xy)
    if p == 0:
        z = np.zeros(0)
        return np.zeros(0, np.int64), np.zeros((0, 2)), z, z, np.zeros(0, np.int64)
    step = np.hypot(*(np.diff(xy, axis=0)).T)
    gap = np.full(p - 1, gap_m)
    if sensor_xy is not None and beam_step_rad > 0:
        rr = np.hypot(*(xy[1:] - sensor_xy[frame[1:]]).T)
        db = np.maximum(np.diff(beam), 1)
        gap = np.maximum(gap, 2.5 * rr * beam_step_rad * np.minimum(db, 2))
    cut = np.r_[True, (frame[1:] != frame[:-1]) | (step > gap)]
    first = np.maximum.accumulate(np.where(cut, np.arange(p), 0))
    ext = np.hypot(*(xy - xy[first]).T)
    sub = np.floor(ext / max_extent_m).astype(np.int64)
    cut2 = cut | np.r_[False, sub[1:] != sub[:-1]]
    bid = np.cumsum(cut2) - 1
    m = int(bid[-1]) + 1
    counts = np.bincount(bid, minlength=m).astype(float)
    sx = np.bincount(bid, weights=xy[:, 0], minlength=m)
    sy = np.bincount(bid, weights=xy[:, 1], minlength=m)
    sums = np.c_[sx, sy]
    mean = sums / counts[:, None]
    sse = np.bincount(bid, weights=np.sum((xy - mean[bid]) ** 2, axis=1), minlength=m)
    return frame[cut2], sums, counts, sse, bid


class DynamicMeans:
    """Stateful Dynamic Means over frames, with persistent ids and centre velocities.

    Parameters
    ----------
    config : DynamicMeansConfig
        Parameters.

    Attributes
    ----------
    state : ClusterState
        Clusters alive after the last step.
    """

    def __init__(self, config: DynamicMeansConfig) -> None:
        self.config = config
        self.state = ClusterState.empty()
        self._next_id = 0
        # alpha-beta filter per alive cluster, rows in the order of ``state``.
        self._filt = np.zeros((0, 5))

    @property
    def n_ids(self) -> int:
        """Number of cluster ids handed out so far (ids are 0..n_ids-1)."""
        return self._next_id

    def step(
        self,
        t_s: float,
        sums: np.ndarray,
        counts: np.ndarray,
        sse: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Cluster one frame.

        Parameters
        ----------
        t_s : float
            Frame time (s), for the velocity filter.
        sums, counts, sse : arrays
            Blobs as in :func:`dynamic_means_step`; single points: ``sums = xy``,
            ``counts = 1``, ``sse = 0`` (the default).

        Returns
        -------
        blob_id : (m,) int array
            Persistent cluster id of each blob.
        obs_ids : (j,) int array
            Ids of the clusters observed in this frame (sorted by id).
        obs_xy : (j, 2) float array
            Their filtered centres (m).
        obs_vxy : (j, 2) float array
            Their velocities (m/s).
        obs_n : (j,) float array
            Their point counts.
        """
        cfg = self.config
        counts = np.asarray(counts, float).reshape(-1)
        sums = np.asarray(sums, float).reshape(-1, 2)
        if sse is None:
            sse = np.zeros(len(counts))
        old = self.state
        k_old = len(old)
        if len(counts) == 0:
            # Nothing seen: clusters age and may die.
            age = old.age + 1.0
            alive = age <= cfg.t_q_frames
            self.state = ClusterState(old.ids[alive], old.phi[alive], old.weight[alive],
                                      age[alive])
            self._filt = self._filt[alive]
            z = np.zeros(0, np.int64)
            return z, z, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0)
        lab, theta, n = dynamic_means_step(sums, counts, sse, old, cfg)
        n_new = len(theta) - k_old
        new_ids = np.arange(self._next_id, self._next_id + n_new, dtype=np.int64)
        self._next_id += n_new
        state, ids, alive = end_of_step(old, theta, n, new_ids, cfg)
        obs = n > 0
        # alpha-beta on observed centres; new clusters start at their centre, at rest.
        # _filt columns: x, y, vx, vy, t_last.
        f = np.empty((len(theta), 5))
        f[:k_old] = self._filt
        f[k_old:, 0:2] = theta[k_old:]
        f[k_old:, 2:4] = 0.0
        f[k_old:, 4] = t_s
        if k_old:
            o = obs.copy()
            o[k_old:] = False
            fo = f[o]
            dt = np.maximum(t_s - fo[:, 4], _MIN_DT_S)[:, None]
            pred = fo[:, 0:2] + dt * fo[:, 2:4]
            r = theta[o] - pred
            fo[:, 0:2] = pred + cfg.alpha * r
            fo[:, 2:4] += (cfg.beta / dt) * r
            f[o] = fo
        f[obs, 4] = t_s
        self.state = state
        self._filt = f[alive]
        oi = np.nonzero(obs)[0]
        fo = f[oi]
        return ids[lab], ids[oi], fo[:, 0:2], fo[:, 2:4], n[oi]


    def cluster_frames(
        self,
        frame_t_s: np.ndarray,
        bounds: np.ndarray,
        sums: np.ndarray,
        counts: np.ndarray,
        sse: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`step` over consecutive frames, with the observed clusters of all of them.

        Parameters
        ----------
        frame_t_s : (f,) float array
            Frame times (s), increasing.
        bounds : (f + 1,) int array
            Frame ``i`` has the blobs ``bounds[i]:bounds[i + 1]``.
        sums, counts, sse : arrays
            Blobs of all frames, as in :meth:`step`.

        Returns
        -------
        frame : (r,) int array
            Frame index (into ``frame_t_s``) of each observed cluster, frames in order.
        ids : (r,) int array
            Cluster ids, ascending within a frame.
        xy, vxy : (r, 2) float arrays
            Filtered centres (m) and velocities (m/s).
        n : (r,) float array
            Points of each cluster in its frame.
        """
        c_frame, c_id, c_xy, c_v, c_n = [], [], [], [], []
        for f in range(len(frame_t_s)):
            a, b = bounds[f], bounds[f + 1]
            _, ids, xy, vxy, n = self.step(float(frame_t_s[f]), sums[a:b], counts[a:b], sse[a:b])
            c_frame.append(np.full(len(ids), f, np.int64))
            c_id.append(ids)
            c_xy.append(xy)
            c_v.append(vxy)
            c_n.append(n)
        if not c_frame:
            z = np.zeros(0, np.int64)
            return z, z, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0)
        return (np.concatenate(c_frame), np.concatenate(c_id), np.concatenate(c_xy),
                np.concatenate(c_v), np.concatenate(c_n))


class CompiledDynamicMeans(DynamicMeans):
    """:class:`DynamicMeans` whose :meth:`cluster_frames` runs in one compiled call.

    Same state, same results bit for bit (:mod:`fusion.kernels.dynamic_means`); :meth:`step`
    is inherited (the numpy reference), so both can be mixed on one object.
    """

    def cluster_frames(
        self,
        frame_t_s: np.ndarray,
        bounds: np.ndarray,
        sums: np.ndarray,
        counts: np.ndarray,
        sse: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        from fusion.kernels.dynamic_means import dm_frames

        cfg = self.config
        s = self.state
        f64 = np.float64
        out = dm_frames(
            np.ascontiguousarray(frame_t_s, f64), np.ascontiguousarray(bounds, np.int64),
            np.ascontiguousarray(sums, f64).reshape(-1, 2), np.ascontiguousarray(counts, f64),
            np.ascontiguousarray(sse, f64), np.ascontiguousarray(s.ids, np.int64),
            np.ascontiguousarray(s.phi, f64).reshape(-1, 2), np.ascontiguousarray(s.weight, f64),
            np.ascontiguousarray(s.age, f64), np.ascontiguousarray(self._filt, f64),
            self._next_id, float(cfg.lambda_m2), float(cfg.q), float(cfg.tau),
            float(cfg.t_q_frames), int(cfg.max_iterations), float(cfg.alpha), float(cfg.beta),
            _OBJ_TOL, _MIN_DT_S, 2.0)
        ids, phi, weight, age, filt, next_id, *rows = out
        self.state = ClusterState(ids, phi, weight, age)
        self._filt = filt
        self._next_id = int(next_id)
        return tuple(rows)
