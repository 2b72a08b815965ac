"""Scoring tracks from recorded scans against labelled persons (the leg_tracker training bags).

The leg_tracker training bags (Leigh et al. 2015, github angusleigh/leg_tracker) hold, per
labelled scan, a ``geometry_msgs/PoseArray`` of the labelled leg positions in the scanner's
frame; their own stamps are empty, so they pair with the scans of the same bag by order. A
person is a group of labelled legs within ``pair_m`` (0.6 m) of each other (connected
components), at the mean of its legs. A labelled person-scan is matched when a confirmed
track at that scan's stamp lies within ``gate_m`` (0.5 m) of it, one track per person
(optimal assignment per scan).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from fusion.bag_reader import BagError, read_pose_arrays, read_scans

#: Labelled legs closer than this are one person (m).
PERSON_PAIR_M = 0.6
#: A track this close to a labelled person matches it (m).
MATCH_GATE_M = 0.5


@dataclass(frozen=True)
class LabelledPersons:
    """Labelled persons per labelled scan: ``t_s`` (n,) stamps, ``scan`` (n,) labelled-scan
    index, ``xy`` (n, 2) person positions, ``n_legs`` (n,); ``scan_t_s`` every labelled scan's
    stamp; ``legs`` the raw leg arrays per labelled scan."""

    t_s: np.ndarray
    scan: np.ndarray
    xy: np.ndarray
    n_legs: np.ndarray
    scan_t_s: np.ndarray
    legs: list[np.ndarray]


def group_legs(legs: np.ndarray, pair_m: float = PERSON_PAIR_M) -> list[np.ndarray]:
    """Indices of the legs of each person: connected components of legs within ``pair_m``."""
    n = len(legs)
    lab = np.arange(n)
    for i in range(n):
        for j in range(i + 1, n):
            if np.hypot(*(legs[i] - legs[j])) < pair_m:
                lab[lab == lab[j]] = lab[i]
    return [np.nonzero(lab == v)[0] for v in np.unique(lab)]


def read_labels(path: str | Path, scan_topic: str = "/training_scan",
                label_topic: str = "/leg_cluster_positions",
                pair_m: float = PERSON_PAIR_M) -> LabelledPersons:
    """The labelled persons of an ``*_extracted.bag``.

    Raises
    ------
    BagError
        Topics missing or of another type, or as many label messages as scans not found.
    """
    scans = read_scans([path], scan_topic)
    legs = read_pose_arrays([path], label_topic)
    if len(legs) != len(scans) + scans.n_duplicate:
        raise BagError(f"{path}: {len(legs)} messages on {label_topic!r} for {len(scans)} "
                       f"scans on {scan_topic!r} (expected one label message per scan)")
    t, k, xy, nl = [], [], [], []
    for i, lg in enumerate(legs[:len(scans)]):
        for g in group_legs(lg, pair_m):
            t.append(scans.t_s[i])
            k.append(i)
            xy.append(lg[g].mean(0))
            nl.append(len(g))
    return LabelledPersons(np.asarray(t, float), np.asarray(k, np.int64),
                           np.asarray(xy, float).reshape(-1, 2), np.asarray(nl, np.int64),
                           scans.t_s, legs[:len(scans)])


@dataclass(frozen=True)
class MatchScore:
    """Matched share, errors and counts of :func:`score_tracks`."""

    n_persons: int
    n_matched: int
    errors_m: np.ndarray

    @property
    def matched_share(self) -> float:
        return self.n_matched / self.n_persons if self.n_persons else float("nan")

    @property
    def median_error_m(self) -> float:
        return float(np.median(self.errors_m)) if len(self.errors_m) else float("nan")


def score_tracks(tracks: pd.DataFrame, labels: LabelledPersons,
                 gate_m: float = MATCH_GATE_M, tol_s: float = 1e-4) -> MatchScore:
    """Labelled person-scans matched by a track at the same stamp within ``gate_m``."""
    from scipy.optimize import linear_sum_assignment

    tt = tracks["time_s"].to_numpy(float)
    txy = tracks[["x_m", "y_m"]].to_numpy(float)
    order = np.argsort(tt, kind="stable")
    tt, txy = tt[order], txy[order]
    matched, errs = 0, []
    for k, ts in enumerate(labels.scan_t_s):
        pm = labels.scan == k
        if not pm.any():
            continue
        a = np.searchsorted(tt, ts - tol_s)
        b = np.searchsorted(tt, ts + tol_s, "right")
        if a == b:
            continue
        d = np.hypot(*(labels.xy[pm][:, None, :] - txy[None, a:b, :]).transpose(2, 0, 1))
        cost = np.where(d <= gate_m, d, 1e6)
        ri, ci = linear_sum_assignment(cost)
        ok = cost[ri, ci] <= gate_m
        matched += int(ok.sum())
        errs.extend(d[ri[ok], ci[ok]].tolist())
    return MatchScore(len(labels.t_s), matched, np.asarray(errs, float))


def false_tracks_per_min(tracks: pd.DataFrame, duration_s: float) -> float:
    """Distinct confirmed tracks per minute (on scans with no person: all are false)."""
    return tracks["track_id"].nunique() / (duration_s / 60.0) if duration_s > 0 else 0.0


def pooled(scores: Sequence[MatchScore]) -> MatchScore:
    """Several bags' scores as one."""
    return MatchScore(sum(s.n_persons for s in scores), sum(s.n_matched for s in scores),
                      np.concatenate([s.errors_m for s in scores]) if scores else np.zeros(0))
