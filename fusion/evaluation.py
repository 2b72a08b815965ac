"""Evaluation of confirmed tracks against ground truth: ROC (paper Fig. 4) and CLEAR-MOT/IDF1.

Matching rule (stated once, used everywhere here)
-------------------------------------------------
- Times are the step times of the track history (SUMO step rate).
- A pedestrian is *in the ground-truth set* if it was *sensed* — at least ``min_returns``
  LIDAR beams hit it within ``eval_range_m`` of the LIDAR — during at least ``min_sensed_s``
  (the pedestrians a human labeller would mark as passing the shuttle).
- At each step, tracks and pedestrians within ``match_radius_m`` of each other are paired one
  to one, nearest pairs first (:func:`assign_one_to_one`; with walkers side by side closer
  than the radius, one track cannot stand for two of them).
- A cluster track *follows* pedestrian p if it is paired with p on at least ``min_fraction``
  of the track's own life and for at least ``min_follow_s``; a track follows at most one
  pedestrian (the one it is paired with longest).
- At a hit threshold: a GT pedestrian is *detected* if some confirmed track follows it; a
  *false track* is a confirmed track that follows no pedestrian. Tracks that follow a
  pedestrian outside the GT set count as neither. Hit rate = detected / |GT|; false tracks
  per minute = false tracks / run length.
- Confirmation is retroactive (a cluster whose total hits reach the threshold is a track over
  its whole life), so each cluster's match is independent of the threshold and the ROC is
  exact over all thresholds.

CLEAR-MOT and IDF1 come from py-motmetrics at one threshold, with the GT objects at a time
being the GT-set pedestrians sensed at that time, and a squared-distance gate of
``match_radius_m ** 2``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from fusion.tracker import confirmed_rows

if TYPE_CHECKING:
    from fusion.perception import FusionPerception


@dataclass(frozen=True)
class MatchRule:
    """Parameters of the matching rule (module docstring)."""

    match_radius_m: float = 1.0
    """A track is close to a pedestrian within this distance (m)."""
    min_fraction: float = 0.5
    """Fraction of the track's life it must be close to the pedestrian."""
    min_follow_s: float = 1.0
    """Shortest time a track must be close to follow a pedestrian (s)."""
    eval_range_m: float = 20.0
    """Sensed only within this range of the LIDAR (m)."""
    min_returns: int = 3
    """LIDAR returns in a step that make a pedestrian sensed in that step."""
    min_sensed_s: float = 1.0
    """Sensed time that puts a pedestrian in the ground-truth set (s)."""


#: The matching rule used unless told otherwise.
DEFAULT_RULE = MatchRule()


def _step_s(times: np.ndarray) -> float:
    u = np.unique(times)
    return float(np.median(np.diff(u))) if len(u) > 1 else 1.0


def ground_truth_set(truth: pd.DataFrame, rule: MatchRule = DEFAULT_RULE) -> np.ndarray:
    """Ids of the pedestrians in the ground-truth set.

    Parameters
    ----------
    truth : DataFrame
        ``FusionPerception.truth_table()``: ``time_s, person_id, x_m, y_m, lidar_returns,
        range_m``.
    rule : MatchRule

    Returns
    -------
    (g,) str array
    """
    if len(truth) == 0:
        return np.zeros(0, str)
    dt = _step_s(truth["time_s"].to_numpy())
    s = truth[(truth["lidar_returns"] >= rule.min_returns)
              & (truth["range_m"] <= rule.eval_range_m)]
    n = s.groupby("person_id").size()
    return np.asarray(n.index[n.to_numpy() * dt >= rule.min_sensed_s - 1e-9], dtype=str)


def assign_one_to_one(step: np.ndarray, a: np.ndarray, b: np.ndarray,
                      dist: np.ndarray) -> np.ndarray:
    """Greedy one-to-one pairing per step, nearest first.

    Parameters
    ----------
    step : (p,) int array
        Step of each candidate pair.
    a, b : (p,) int arrays
        The two sides of each pair (e.g. track id and pedestrian code).
    dist : (p,) float array
        Pair distance; ties are broken by input order.

    Returns
    -------
    (p,) bool array
        Kept pairs: in each step no ``a`` and no ``b`` is kept twice, and a pair is dropped
        only for a nearer (or equally near, earlier) pair that shares one of its sides.
    """
    n = len(step)
    keep = np.zeros(n, bool)
    if n == 0:
        return keep
    order = np.lexsort((np.arange(n), dist, step))
    s, x, y = step[order].tolist(), a[order].tolist(), b[order].tolist()
    used_a: set = set()
    used_b: set = set()
    cur = None
    for i in range(n):
        if s[i] != cur:
            cur = s[i]
            used_a.clear()
            used_b.clear()
        if x[i] in used_a or y[i] in used_b:
            continue
        used_a.add(x[i])
        used_b.add(y[i])
        keep[order[i]] = True
    return keep


def match_tracks(history: pd.DataFrame, truth: pd.DataFrame,
                 rule: MatchRule = DEFAULT_RULE) -> pd.Series:
    """The pedestrian each cluster track follows.

    Parameters
    ----------
    history : DataFrame
        ``time_s, track_id, x_m, y_m, ...`` (``FusionPerception.history()``).
    truth : DataFrame
        ``time_s, person_id, x_m, y_m`` at the same step times.
    rule : MatchRule

    Returns
    -------
    Series
        Indexed by every track id in ``history``: followed person id, or None.
    """
    tracks = np.unique(history["track_id"].to_numpy().astype(np.int64))
    out = pd.Series([None] * len(tracks), index=tracks, dtype=object)
    if len(history) == 0 or len(truth) == 0:
        return out
    dt = _step_s(history["time_s"].to_numpy())
    hk = np.round(history["time_s"].to_numpy() / dt).astype(np.int64)
    tk = np.round(truth["time_s"].to_numpy() / dt).astype(np.int64)
    h = pd.DataFrame({"k": hk, "tid": history["track_id"].to_numpy().astype(np.int64),
                      "hx": history["x_m"].to_numpy(), "hy": history["y_m"].to_numpy()})
    g = pd.DataFrame({"k": tk, "pid": truth["person_id"].to_numpy(),
                      "gx": truth["x_m"].to_numpy(), "gy": truth["y_m"].to_numpy()})
    life = h.groupby("tid").size()
    m = h.merge(g, on="k")
    d = np.hypot(m["hx"] - m["gx"], m["hy"] - m["gy"]).to_numpy()
    close = d <= rule.match_radius_m
    m = m[close]
    pcode = pd.factorize(m["pid"])[0]
    paired = assign_one_to_one(m["k"].to_numpy(), m["tid"].to_numpy(), pcode, d[close])
    c = m[paired].groupby(["tid", "pid"]).size().rename("n").reset_index()
    if len(c) == 0:
        return out
    c = c.sort_values(["tid", "n"], ascending=[True, False]).drop_duplicates("tid")
    ok = (c["n"].to_numpy() >= rule.min_fraction * life.loc[c["tid"]].to_numpy()) & (
        c["n"].to_numpy() * dt >= rule.min_follow_s - 1e-9)
    c = c[ok]
    out.loc[c["tid"].to_numpy()] = c["pid"].to_numpy()
    return out


@dataclass(frozen=True)
class RocCurve:
    """Hit rate against false tracks per minute over hit thresholds.

    Attributes
    ----------
    threshold : (k,) float array
        Hit thresholds, increasing.
    hit_rate : (k,) float array
        Detected fraction of the GT set.
    false_per_min : (k,) float array
        False tracks per minute.
    n_detected : (k,) int array
    n_false : (k,) int array
    n_truth : int
        Size of the GT set.
    duration_min : float
    """

    threshold: np.ndarray
    hit_rate: np.ndarray
    false_per_min: np.ndarray
    n_detected: np.ndarray
    n_false: np.ndarray
    n_truth: int
    duration_min: float

    def at_false_rate(self, false_per_min: float) -> tuple[float, int, int, float]:
        """Best operating point with at most ``false_per_min``: (hit rate, detected, false,
        threshold)."""
        ok = self.false_per_min <= false_per_min + 1e-12
        if not ok.any():
            return 0.0, 0, 0, float("inf")
        i = np.nonzero(ok)[0][np.argmax(self.hit_rate[ok])]
        return (float(self.hit_rate[i]), int(self.n_detected[i]), int(self.n_false[i]),
                float(self.threshold[i]))


def roc_curve(
    final_hits: np.ndarray,
    matches: pd.Series,
    gt_ids: np.ndarray,
    duration_s: float,
) -> RocCurve:
    """Exact ROC over all thresholds of one associator.

    Parameters
    ----------
    final_hits : (n_ids,) float array
        Total hits per cluster id.
    matches : Series
        From :func:`match_tracks` (track id -> person id or None).
    gt_ids : (g,) str array
        Ground-truth set.
    duration_s : float
        Run length (s).

    Returns
    -------
    RocCurve
    """
    fh = np.asarray(final_hits, float)
    tid = matches.index.to_numpy().astype(np.int64)
    hits = fh[tid] if len(tid) else np.zeros(0)
    who = matches.to_numpy()
    gt = set(np.asarray(gt_ids).tolist())
    false_h = np.sort(hits[np.array([w is None for w in who], bool)]) if len(who) else np.zeros(0)
    best = {p: 0.0 for p in gt}
    for h, w in zip(hits, who, strict=True):
        if w is not None and w in gt and h > best[w]:
            best[w] = h
    bh = np.sort(np.array(list(best.values()), float))
    th = np.unique(np.r_[bh[bh > 0], false_h[false_h > 0], np.inf])
    n_det = len(bh) - np.searchsorted(bh, th, "left")
    n_false = len(false_h) - np.searchsorted(false_h, th, "left")
    dmin = duration_s / 60.0
    n_t = max(len(gt), 1)
    return RocCurve(th, n_det / n_t, n_false / dmin, n_det.astype(int), n_false.astype(int),
                    len(gt), dmin)


def plot_roc(curves: Mapping[str, RocCurve], path, title: str = "") -> None:
    """Save hit rate vs false tracks per minute for several methods (paper Fig. 4).

    Parameters
    ----------
    curves : mapping of label to RocCurve
    path : str or Path
        Output image file.
    title : str
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    for name, c in curves.items():
        ax.step(c.false_per_min, c.hit_rate, where="post", label=name.upper())
    ax.axvline(1.5, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("false tracks per minute")
    ax.set_ylabel("hit rate")
    ax.set_xlim(0, max([3.0] + [min(float(c.false_per_min.max()), 10.0) for c in curves.values()]))
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def clear_mot(
    tracks: pd.DataFrame,
    truth: pd.DataFrame,
    gt_ids: np.ndarray,
    rule: MatchRule = DEFAULT_RULE,
    every_s: float = 0.5,
    sensor: pd.DataFrame | None = None,
) -> dict[str, float]:
    """CLEAR-MOT (MOTA, MOTP) and IDF1 of confirmed tracks with py-motmetrics.

    Parameters
    ----------
    tracks : DataFrame
        Confirmed tracks ``time_s, track_id, x_m, y_m`` (e.g. ``tracks_table``).
    truth : DataFrame
        ``FusionPerception.truth_table()``.
    gt_ids : (g,) str array
        Ground-truth set; at each frame the GT objects are these pedestrians when sensed.
    rule : MatchRule
        ``match_radius_m`` gates the distance; sensing as in the GT set.
    every_s : float
        Evaluate one frame every this many seconds (s).
    sensor : DataFrame, optional
        ``FusionPerception.sensor_table()``; if given, tracks farther than ``eval_range_m``
        from the LIDAR are left out (they are outside the evaluated area, like the GT).

    Returns
    -------
    dict
        ``mota, motp_m, idf1, num_switches, num_false_positives, num_misses, num_objects``.
    """
    import motmetrics as mm

    dt = _step_s(truth["time_s"].to_numpy())
    stride = max(1, round(every_s / dt))
    gset = set(np.asarray(gt_ids).tolist())
    tr = truth[(truth["lidar_returns"] >= rule.min_returns)
               & (truth["range_m"] <= rule.eval_range_m)
               & truth["person_id"].isin(gset)]
    tk = np.round(tr["time_s"].to_numpy() / dt).astype(np.int64)
    hk = np.round(tracks["time_s"].to_numpy() / dt).astype(np.int64)
    if sensor is not None and len(sensor) and len(tracks):
        sk = np.round(sensor["time_s"].to_numpy() / dt).astype(np.int64)
        o = np.argsort(sk)
        i = np.clip(np.searchsorted(sk[o], hk), 0, len(sk) - 1)
        sxy = sensor[["x_m", "y_m"]].to_numpy()[o][i]
        inside = np.hypot(*(tracks[["x_m", "y_m"]].to_numpy() - sxy).T) <= rule.eval_range_m
        tracks = tracks[inside]
        hk = hk[inside]
    frames = np.unique(np.round(truth["time_s"].to_numpy() / dt).astype(np.int64))
    frames = frames[frames % stride == 0]
    acc = mm.MOTAccumulator(auto_id=False)
    g_sorted = np.argsort(tk, kind="stable")
    h_sorted = np.argsort(hk, kind="stable")
    tks, hks = tk[g_sorted], hk[h_sorted]
    gx = tr[["x_m", "y_m"]].to_numpy()[g_sorted]
    # motmetrics wants numeric object ids.
    codes = {p: i for i, p in enumerate(sorted(gset))}
    gid = np.array([codes[p] for p in tr["person_id"].to_numpy()], np.int64)[g_sorted]
    hx = tracks[["x_m", "y_m"]].to_numpy()[h_sorted]
    hid = tracks["track_id"].to_numpy()[h_sorted]
    for f in frames:
        a, b = np.searchsorted(tks, f, "left"), np.searchsorted(tks, f, "right")
        c, d = np.searchsorted(hks, f, "left"), np.searchsorted(hks, f, "right")
        dist = mm.distances.norm2squared_matrix(gx[a:b], hx[c:d],
                                                max_d2=rule.match_radius_m**2)
        acc.update(list(gid[a:b]), list(hid[c:d]), dist, frameid=int(f))
    mh = mm.metrics.create()
    s = mh.compute(acc, metrics=["mota", "motp", "idf1", "num_switches", "num_false_positives",
                                 "num_misses", "num_objects"], name="run")
    r = s.loc["run"]
    return {"mota": float(r["mota"]), "motp_m": float(np.sqrt(r["motp"])) if r["motp"] == r["motp"]
            else float("nan"), "idf1": float(r["idf1"]), "num_switches": int(r["num_switches"]),
            "num_false_positives": int(r["num_false_positives"]),
            "num_misses": int(r["num_misses"]), "num_objects": int(r["num_objects"])}


def sector_counts(
    tracks: pd.DataFrame,
    truth: pd.DataFrame,
    sensor: pd.DataFrame,
    range_m: float = 20.0,
    fov_deg: float = 160.0,
    match_radius_m: float = 1.0,
    every_s: float = 0.5,
) -> dict[str, float]:
    """What the rate estimator sees: confirmed tracks against true walkers in the sector.

    The sensing sector is the estimator's (radius ``range_m``, field of view ``fov_deg``
    centred on the LIDAR heading, at the LIDAR). At one step every ``every_s``, every true
    pedestrian inside the sector (sensed or occluded) and every confirmed track inside it are
    counted.

    Parameters
    ----------
    tracks : DataFrame
        Confirmed tracks ``time_s, track_id, x_m, y_m`` (e.g. :func:`confirmed_rows`).
    truth : DataFrame
        ``FusionPerception.truth_table()`` (pedestrians only).
    sensor : DataFrame
        ``FusionPerception.sensor_table()``: LIDAR pose per step.
    range_m, fov_deg : float
        Sector radius (m) and field of view (deg).
    match_radius_m : float
        A true pedestrian is *covered* when a confirmed track is within this distance (m).
    every_s : float
        Evaluated step spacing (s).

    Returns
    -------
    dict
        ``true_person_steps``, ``track_steps``, ``tracks_per_person`` (track steps / true
        person steps: the estimator's count ratio, duplicates and false tracks included) and
        ``coverage`` (fraction of true person steps paired one to one with a confirmed track
        within ``match_radius_m``, :func:`assign_one_to_one`).
    """
    dt = _step_s(sensor["time_s"].to_numpy()) if len(sensor) else 1.0
    stride = max(1, round(every_s / dt))
    sk = np.round(sensor["time_s"].to_numpy() / dt).astype(np.int64)
    keep = sk % stride == 0
    sk, pose = sk[keep], sensor[["x_m", "y_m", "yaw_rad"]].to_numpy()[keep]
    half = np.radians(fov_deg) / 2

    def inside(df: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
        k = np.round(df["time_s"].to_numpy() / dt).astype(np.int64)
        j = np.searchsorted(sk, k)
        ok = (j < len(sk)) & (sk[np.minimum(j, len(sk) - 1)] == k) if len(sk) else k < 0
        j = np.minimum(j, max(len(sk) - 1, 0))
        xy = df[["x_m", "y_m"]].to_numpy()
        v = xy - pose[j, :2] if len(sk) else xy
        r = np.hypot(v[:, 0], v[:, 1])
        a = np.abs(np.angle(np.exp(1j * (np.arctan2(v[:, 1], v[:, 0]) - pose[j, 2])))) if len(
            sk) else r
        ok &= (r <= range_m) & (a <= half)
        return ok, k

    g_in, gk = inside(truth)
    h_in, hk = inside(tracks)
    n_true, n_trk = int(g_in.sum()), int(h_in.sum())
    covered = 0
    if n_true and n_trk:
        g = truth[g_in]
        h = tracks[h_in]
        m = (pd.DataFrame({"k": gk[g_in], "pid": pd.factorize(g["person_id"])[0],
                           "gx": g["x_m"].to_numpy(), "gy": g["y_m"].to_numpy()})
             .merge(pd.DataFrame({"k": hk[h_in], "tid": h["track_id"].to_numpy(),
                                  "hx": h["x_m"].to_numpy(), "hy": h["y_m"].to_numpy()}),
                    on="k"))
        d = np.hypot(m["hx"] - m["gx"], m["hy"] - m["gy"]).to_numpy()
        ok = d <= match_radius_m
        covered = int(assign_one_to_one(m["k"].to_numpy()[ok], m["tid"].to_numpy()[ok],
                                        m["pid"].to_numpy()[ok], d[ok]).sum())
    return {"true_person_steps": n_true, "track_steps": n_trk,
            "tracks_per_person": n_trk / n_true if n_true else float("nan"),
            "coverage": covered / n_true if n_true else float("nan")}


def evaluate_perception(
    perception: FusionPerception,
    duration_s: float,
    rule: MatchRule = DEFAULT_RULE,
    at_false_per_min: float = 1.5,
    with_mot: bool = True,
    with_sector: bool = True,
) -> tuple[dict[str, RocCurve], dict]:
    """ROC curves of every associator of a perception that has run, and a summary.

    Parameters
    ----------
    perception : FusionPerception
        After its run: its history, truth table and per-associator final hits are used.
    duration_s : float
        Length of the evaluated run (s), for false tracks per minute.
    rule : MatchRule
        Ground-truth set and matching rule.
    at_false_per_min : float
        Operating point of the summary (false tracks per minute).
    with_mot, with_sector : bool
        Add the CLEAR-MOT/IDF1 metrics and :func:`sector_counts` at the operating point (for
        sweeps over many associators, leave out what is not needed).

    Returns
    -------
    curves : dict of str to RocCurve
        One curve per associator.
    summary : dict
        ``n_truth``, ``duration_min`` and, per associator, the hit rate, detected count, false
        tracks and threshold at the operating point with the CLEAR-MOT/IDF1 metrics there and
        the :func:`sector_counts` (keys prefixed ``sector_``).
    """
    hist = perception.history()
    truth = perception.truth_table()
    gt = ground_truth_set(truth, rule)
    matches = match_tracks(hist, truth, rule)
    curves, summary = {}, {"n_truth": len(gt), "duration_min": duration_s / 60.0}
    for name in perception.associators:
        c = roc_curve(perception.final_hits(name), matches, gt, duration_s)
        curves[name] = c
        hr, nd, nf, th = c.at_false_rate(at_false_per_min)
        rows = confirmed_rows(hist, perception.final_hits(name), th, name, True)
        mot = (clear_mot(rows, truth, gt, rule, sensor=perception.sensor_table())
               if np.isfinite(th) and with_mot else {})
        sec = (sector_counts(rows, truth, perception.sensor_table(),
                             match_radius_m=rule.match_radius_m) if with_sector else {})
        summary[name] = {"hit_rate": hr, "detected": nd, "false_tracks": nf, "threshold": th,
                         **mot, **{f"sector_{k}": v for k, v in sec.items()}}
    return curves, summary


def roc_curves(
    perception: FusionPerception,
    duration_s: float,
    methods: Sequence[str],
    rule: MatchRule = DEFAULT_RULE,
) -> dict[str, RocCurve]:
    """ROC curves of many of the tracker's methods (matching done once).

    Parameters
    ----------
    perception : FusionPerception
        After its run.
    duration_s : float
        Length of the evaluated run (s).
    methods : sequence of str
        Methods of ``perception.tracker`` (their final hits are read).
    rule : MatchRule

    Returns
    -------
    dict of str to RocCurve
    """
    truth = perception.truth_table()
    gt = ground_truth_set(truth, rule)
    matches = match_tracks(perception.history(), truth, rule)
    return {m: roc_curve(perception.final_hits(m), matches, gt, duration_s) for m in methods}
