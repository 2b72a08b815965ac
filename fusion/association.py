"""Association of camera boxes with LIDAR clusters: MLF and DF (paper III-C, eq. 1).

The paper: "the angular distances between the bounding box vectors and a cluster" are summed
into ``d``; MLF gives "the cluster most aligned" with a box a hit, DF gives every cluster the
partial hit ``h = exp(-d^2 / (2 sigma))``. The text leaves open what a cluster's vectors are
and whether a box's partial hits are normalised; each defensible reading is a strategy here
(registered by name in :data:`fusion.association_rules.ASSOCIATIONS`):

distance (``Associator.distance``)
    ``"width"``: a cluster at ``c`` seen from the box origin ``o`` has three vectors like the
    box's, the centre bearing and the two tangents of a circle of the pedestrian half-width
    around ``c``; ``d`` sums the three edge-to-edge differences, so it also compares apparent
    width (range). ``"centre"``: each of the box's three vectors is compared with the one
    bearing of the cluster centre (the literal "between the bounding box vectors and a
    cluster"; the smallest ``d`` is twice the box's half-angle, whatever the cluster).
hits (``DistributedFusion.share``)
    ``False``: every pair's ``h`` as it is (one box may hand out several near-1 hits);
    ``True``: each box's one hit shared among its clusters, ``h / sum_box h``.
gate (``MaximumLikelihoodFusion.gate_rad``)
    The paper's MLF has none ("the cluster most aligned ... receives a hit"): ``inf``.

How hits add up over a track's life (a raw sum, or a decayed sum) is the tracker's
(:class:`fusion.tracker.HitTracker`, ``decay_s``). All rules work on flat (box, cluster) pair
arrays of a whole batch.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from fusion.frames import wrap_angle

#: The alignment distances an associator may ask for (module docstring).
DISTANCES = ("width", "centre")


class Associator(Protocol):
    """Turns alignment distances of (box, cluster) pairs into hits.

    Attributes
    ----------
    name : str
    distance : str
        Which alignment distance of :data:`DISTANCES` :meth:`hits` is given.
    """

    name: str
    distance: str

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
        Largest summed angular distance that still counts (rad); ``inf`` is the paper's MLF
        (no gate).
    distance : str
        Alignment distance, one of :data:`DISTANCES`.
    """

    name = "mlf"

    def __init__(self, gate_rad: float, distance: str = "width") -> None:
        _check_distance(distance)
        self.gate_rad = gate_rad
        self.distance = distance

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
        The variance parameter sigma (rad^2); with ``share``, 0 is allowed (the limit: each
        box's hit to its best-aligned cluster).
    gate_rad : float
        Pairs with larger ``d`` get nothing (rad); a cut-off for speed, not a decision.
    distance : str
        Alignment distance, one of :data:`DISTANCES`.
    share : bool
        Share each box's one hit among its clusters (``h / sum_box h``) instead of giving
        every pair its ``h``.
    """

    name = "df"

    def __init__(self, sigma_rad2: float, gate_rad: float, distance: str = "width",
                 share: bool = False) -> None:
        _check_distance(distance)
        self.sigma_rad2 = sigma_rad2
        self.gate_rad = gate_rad
        self.distance = distance
        self.share = share

    def hits(self, d_rad: np.ndarray, box: np.ndarray, n_boxes: int) -> np.ndarray:
        if not self.share:
            return np.where(d_rad <= self.gate_rad,
                            np.exp(-(d_rad**2) / (2.0 * self.sigma_rad2)), 0.0)
        out = np.zeros(len(d_rad))
        ok = d_rad <= self.gate_rad
        if not ok.any():
            return out
        # h / sum_box h with each box's best pair factored out: the same ratio, without the
        # underflow of exp() that would act as a hidden gate at small sigma. sigma = 0 is its
        # limit: the box's hit goes to its best-aligned clusters (MLF within the gate).
        d2 = np.where(ok, d_rad**2, np.inf)
        best = np.full(n_boxes, np.inf)
        np.minimum.at(best, box, d2)
        excess = np.full(len(d2), np.inf)
        np.subtract(d2, best[box], out=excess, where=ok)
        if self.sigma_rad2 > 0:
            w = np.where(ok, np.exp(-excess / (2.0 * self.sigma_rad2)), 0.0)
        else:
            w = (ok & (excess == 0)).astype(float)
        tot = np.bincount(box, w, n_boxes)[box]
        return np.divide(w, tot, out=out, where=tot > 0)


def _check_distance(distance: str) -> None:
    if distance not in DISTANCES:
        raise ValueError(f"alignment distance must be one of {DISTANCES}, got {distance!r}")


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


def centre_distance(
    origin_xy: np.ndarray,
    bearing_rad: np.ndarray,
    cluster_xy: np.ndarray,
) -> np.ndarray:
    """Summed angular distance between each box vector and the cluster centre's bearing.

    Parameters
    ----------
    origin_xy : (p, 2) float array
        Box origin per pair (m).
    bearing_rad : (p, 3) float array
        Left, middle, right box bearings per pair (rad).
    cluster_xy : (p, 2) float array
        Cluster centre per pair (m).

    Returns
    -------
    (p,) float array
        ``|bl - b| + |bm - b| + |br - b|`` with ``b`` the bearing of the centre (rad).
    """
    v = cluster_xy - origin_xy
    b = np.arctan2(v[:, 1], v[:, 0])
    return (np.abs(wrap_angle(bearing_rad[:, 0] - b)) + np.abs(wrap_angle(bearing_rad[:, 1] - b))
            + np.abs(wrap_angle(bearing_rad[:, 2] - b)))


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
