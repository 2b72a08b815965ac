"""Association of camera boxes with LIDAR clusters: MLF and DF (paper III-C, eq. 1).

A cluster at map position ``c`` seen from a box's origin ``o`` has three bearing vectors like
the box's: the centre bearing and the two tangents of a circle of the pedestrian half-width
around ``c``. The alignment distance ``d`` is the sum of the three angular differences, so it
also compares apparent width (range). Then

- MLF (:class:`MaximumLikelihoodFusion`): the cluster with the smallest ``d`` gets a hit of 1
  if ``d <= gate``; the others get nothing.
- DF (:class:`DistributedFusion`): every cluster in range with ``d <= gate`` gets the partial
  hit ``h = exp(-d^2 / (2 sigma))``.

Both work on flat (box, cluster) pair arrays of a whole batch.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from fusion.frames import wrap_angle


class Associator(Protocol):
    """Turns alignment distances of (box, cluster) pairs into hits."""

    name: str

    def hits(self, d_rad: np.ndarray, box: np.ndarray, n_boxes: int) -> np.ndarray:
        """Hit of each pair.

        Parameters
        ----------
        d_rad : (p,) float array
            Summed angular distance of each pair (rad).
        box : (p,) int array
            Box of each pair, sorted ascending.
        n_boxes : int
            Number of boxes.

        Returns
        -------
        (p,) float array
            Hits (>= 0).
        """
        ...


class MaximumLikelihoodFusion:
    """MLF: the best-aligned cluster of each box gets one hit, within a gate.

    Parameters
    ----------
    gate_rad : float
        Largest summed angular distance that still counts (rad).
    """

    name = "mlf"

    def __init__(self, gate_rad: float) -> None:
        self.gate_rad = gate_rad

    def hits(self, d_rad: np.ndarray, box: np.ndarray, n_boxes: int) -> np.ndarray:
        out = np.zeros(len(d_rad))
        if len(d_rad) == 0:
            return out
        best = np.full(n_boxes, np.inf)
        np.minimum.at(best, box, d_rad)
        win = (d_rad == best[box]) & (d_rad <= self.gate_rad)
        # One winner per box even on exact ties: the first pair.
        idx = np.nonzero(win)[0]
        if len(idx) == 0:
            return out
        first = np.concatenate([[True], box[idx][1:] != box[idx][:-1]])
        out[idx[first]] = 1.0
        return out


class DistributedFusion:
    """DF: every cluster in range gets ``h = exp(-d^2 / (2 sigma))`` (eq. 1).

    Parameters
    ----------
    sigma_rad2 : float
        The variance parameter sigma (rad^2).
    gate_rad : float
        Pairs with larger ``d`` get nothing (rad); a cut-off for speed, not a decision.
    """

    name = "df"

    def __init__(self, sigma_rad2: float, gate_rad: float) -> None:
        self.sigma_rad2 = sigma_rad2
        self.gate_rad = gate_rad

    def hits(self, d_rad: np.ndarray, box: np.ndarray, n_boxes: int) -> np.ndarray:
        h = np.exp(-(d_rad**2) / (2.0 * self.sigma_rad2))
        return np.where(d_rad <= self.gate_rad, h, 0.0)


def alignment_distance(
    origin_xy: np.ndarray,
    bearing_rad: np.ndarray,
    cluster_xy: np.ndarray,
    halfwidth_m: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Summed angular distance between box vectors and a cluster's vectors, per pair.

    Parameters
    ----------
    origin_xy : (p, 2) float array
        Box origin (camera position) per pair (m).
    bearing_rad : (p, 3) float array
        Left, middle, right box bearings per pair (rad).
    cluster_xy : (p, 2) float array
        Cluster centre per pair (m).
    halfwidth_m : float
        Pedestrian half-width giving the cluster's left/right vectors (m).

    Returns
    -------
    d_rad : (p,) float array
        ``|dl| + |dm| + |dr|`` (rad).
    range_m : (p,) float array
        Distance from origin to cluster (m).
    """
    v = cluster_xy - origin_xy
    r = np.hypot(v[:, 0], v[:, 1])
    b = np.arctan2(v[:, 1], v[:, 0])
    h = np.arcsin(np.minimum(1.0, halfwidth_m / np.maximum(r, 1e-9)))
    d = (np.abs(wrap_angle(bearing_rad[:, 0] - (b + h))) + np.abs(wrap_angle(bearing_rad[:, 1] - b))
         + np.abs(wrap_angle(bearing_rad[:, 2] - (b - h))))
    return d, r


def pair_boxes_with_clusters(
    box_group: np.ndarray,
    cluster_group: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """All (box, cluster) pairs that share a group (the LIDAR frame the box is fused with).

    Parameters
    ----------
    box_group : (m,) int array
        Group of each box.
    cluster_group : (k,) int array
        Group of each cluster row, sorted ascending.

    Returns
    -------
    box, cluster : (p,) int arrays
        Pair indices, sorted by box.
    """
    lo = np.searchsorted(cluster_group, box_group, "left")
    hi = np.searchsorted(cluster_group, box_group, "right")
    cnt = hi - lo
    tot = int(cnt.sum())
    bi = np.repeat(np.arange(len(box_group)), cnt)
    ci = np.repeat(lo, cnt) + np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    return bi, ci
