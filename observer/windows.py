r"""Moving-observer windows, exposure rules and the independence rule (paper IV-B).

Counting
--------
At an observation instant t a vehicle sees the stretch [x2, x1] (d = x1 - x2) of a link;
the n matched walkers whose arclength lies in it are the window's count.

Why the paper's exposure is biased, and the unbiased one
--------------------------------------------------------
Walkers enter the link as a Poisson process of rate lambda, each with an independent
speed V of density f (the *arrival* speed distribution), and walk at constant speed. A
walker with speed v is inside [x2, x1] at time t iff it entered in [t - x1/v, t - x2/v], an
interval of length d/v. By the marking theorem, the walkers in the stretch form a Poisson
count with

    E[n] = lambda * integral f(v) d/v dv = lambda * d * E_f[1/V],                     (1)

and, given n, their speeds are i.i.d. with the *snapshot* density g(v) = f(v)/v / E_f[1/V]:
a spatial snapshot over-represents slow walkers. Hence the unbiased exposure of a window is

    tau* = d * E_f[1/V] = d / v_e,   v_e := 1 / E_f[1/V] (harmonic mean of arrival speeds).

What estimates v_e? Under g the arithmetic mean is

    E_g[V] = integral v f(v)/v dv / E_f[1/V] = 1 / E_f[1/V] = v_e,                     (2)

so the *arithmetic* mean of snapshot speeds (the space-mean speed) is an unbiased estimate
of v_e, while the harmonic mean of snapshot speeds estimates 1/E_g[1/V] =
E_f[1/V] / E_f[1/V^2] < v_e: the paper's rule makes tau too long, lambda too small. Two more
effects bias the paper's per-window rule tau_i = d_i / hm(v_1..v_n): Jensen (tau is convex
in the speeds and at campus rates n is 0, 1 or 2), and the correlation of tau_i with n_i
(windows with n = 0 take the expected speed, windows with n > 0 their own).

The ``"pooled"`` rule uses ONE speed for every window:

    v_hat = (v0 + sum of all snapshot speeds) / (1 + number of snapshot speeds),
    tau_i = d_i / v_hat,   lambda_hat = N_c / T_c = N_c * v_hat / sum_i d_i.

The snapshot speeds are those of every matched walker at every observation instant, on every
link and vehicle (accepted or not: each instant is a snapshot with density g); v0 =
``prior_speed_mps`` is one pseudo-sample that only matters when almost nothing is seen.
lambda_hat is *linear* in v_hat, so no Jensen term enters; by the marking theorem, given the
counts the snapshot speeds are i.i.d. g, so E[v_hat | counts] = v_e (up to the one
pseudo-sample) and E[lambda_hat] = E[N_c] v_e / sum d_i = lambda. What tau may depend
on is the window's geometry and the speed *distribution*, never the window's own count or
speeds; v_hat pools thousands of snapshots, so its dependence on one window is negligible
(measured: ``benchmarks/bench_estimate.py --study``).

Independence
------------
A window's projected observation times are [t1, t2] = [t - x1/v, t - x2/v] with v the
window's exposure speed (so t2 - t1 = tau). Candidate windows of a link, from all vehicles,
are taken in order of (t, vehicle, x2); one that overlaps an earlier *accepted* window of
that link is discarded (paper IV-B3). With the pooled rule the acceptance depends only on
geometry and v_hat, not on counts, so discarding adds no bias. The same rule across the
fleet means an overlapping window is never counted twice.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np

from observer.config import ObserverConfig


@dataclass(frozen=True)
class Windows:
    """Candidate (or accepted) windows, one row per (instant, vehicle, link, piece).

    Attributes
    ----------
    t_s : ndarray, shape (W,)
        Observation time (s).
    vehicle : ndarray of int, shape (W,)
    link : ndarray of int, shape (W,)
    x2_m, x1_m : ndarray, shape (W,)
        Observed stretch (m).
    n : ndarray of int, shape (W,)
        Matched walkers inside the stretch.
    sum_speed : ndarray, shape (W,)
        Sum of their along-link speeds (m/s).
    sum_inv_speed : ndarray, shape (W,)
        Sum of their inverse speeds (s/m).
    """

    t_s: np.ndarray
    vehicle: np.ndarray
    link: np.ndarray
    x2_m: np.ndarray
    x1_m: np.ndarray
    n: np.ndarray
    sum_speed: np.ndarray
    sum_inv_speed: np.ndarray

    def __len__(self) -> int:
        return len(self.t_s)

    def take(self, idx: np.ndarray) -> Windows:
        """Rows ``idx``."""
        return Windows(*(getattr(self, f)[idx] for f in self.__dataclass_fields__))


def count_in_pieces(
    piece_key: np.ndarray, x2: np.ndarray, x1: np.ndarray,
    point_key: np.ndarray, s: np.ndarray, speed: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Count points inside pieces with the same key, and sum their speeds.

    Parameters
    ----------
    piece_key : ndarray of int, shape (Q,)
        Sorted key of each piece (e.g. instant * L + link).
    x2, x1 : ndarray, shape (Q,)
        Piece bounds (m).
    point_key : ndarray of int, shape (P,)
    s, speed : ndarray, shape (P,)
        Point arclength (m) and along-link speed (m/s, > 0).

    Returns
    -------
    n, sum_speed, sum_inv_speed : ndarray, shape (Q,)
    hit_piece, hit_point : ndarray of int, shape (H,)
        Every (piece, point) pair counted.
    """
    q = len(piece_key)
    n = np.zeros(q, dtype=np.int64)
    sv = np.zeros(q)
    siv = np.zeros(q)
    hp: list[np.ndarray] = [np.zeros(0, np.int64)]
    hq: list[np.ndarray] = [np.zeros(0, np.int64)]
    if q == 0 or len(point_key) == 0:
        return n, sv, siv, hp[0], hq[0]
    pidx = np.arange(len(point_key))
    lo = np.searchsorted(piece_key, point_key, side="left")
    hi = np.searchsorted(piece_key, point_key, side="right")
    width = hi - lo
    for j in range(int(width.max(initial=0))):
        idx = lo + j
        valid = j < width
        idx_v = idx[valid]
        inside = (s[valid] >= x2[idx_v]) & (s[valid] <= x1[idx_v])
        hit = idx_v[inside]
        sp = speed[valid][inside]
        np.add.at(n, hit, 1)
        np.add.at(sv, hit, sp)
        np.add.at(siv, hit, 1.0 / sp)
        hp.append(hit)
        hq.append(pidx[valid][inside])
    return n, sv, siv, np.concatenate(hp), np.concatenate(hq)


def dispersion(
    link: np.ndarray, hit_window: np.ndarray, hit_track: np.ndarray, n_links: int
) -> np.ndarray:
    """Per-link overdispersion phi = sum_j m_j^2 / sum_j m_j (>= 1; 1 without counts).

    m_j is the number of accepted windows of the link that counted walker (track) j. The
    independence rule compares windows at one speed, so a walker slower than that speed can
    be counted in two accepted windows (a parked observer counts a walker of speed v
    v_e / v times on average): N_c is then compound Poisson, unbiased but with variance
    sum_j m_j^2 rather than N_c. The interval is computed for N_c / phi counts in
    T_c / phi (quasi-Poisson), which equals the paper's when no walker is counted twice.

    Parameters
    ----------
    link : ndarray of int, shape (W,)
        Link of every window.
    hit_window, hit_track : ndarray of int, shape (H,)
        (accepted window, track) pairs counted.
    n_links : int
    """
    phi = np.ones(n_links)
    if len(hit_window) == 0:
        return phi
    lk = link[hit_window].astype(np.int64)
    key = lk * (int(hit_track.max()) + 1) + hit_track
    uniq, m = np.unique(key, return_counts=True)
    ul = uniq // (int(hit_track.max()) + 1)
    s1 = np.bincount(ul, weights=m, minlength=n_links)
    s2 = np.bincount(ul, weights=m.astype(float) ** 2, minlength=n_links)
    ok = s1 > 0
    phi[ok] = s2[ok] / s1[ok]
    return phi


def pooled_speed(cand: Windows, cfg: ObserverConfig) -> float:
    """Arithmetic mean of all snapshot speeds with one pseudo-sample at the prior (m/s)."""
    return float((cfg.prior_speed_mps + cand.sum_speed.sum()) / (1.0 + cand.n.sum()))


def exposure_speed(cand: Windows, cfg: ObserverConfig) -> np.ndarray:
    """Speed that defines each candidate window's exposure and projection (m/s).

    ``"pooled"``: the same :func:`pooled_speed` for every window. ``"paper"``: the harmonic
    mean of the window's own speeds; when n = 0 the expected speed, the arithmetic mean of
    all speeds seen at earlier instants (prior speed before any).
    """
    if cfg.speed_average == "pooled":
        return np.full(len(cand), pooled_speed(cand, cfg))
    order = np.argsort(cand.t_s, kind="stable")
    t = cand.t_s[order]
    cs_v = np.cumsum(cand.sum_speed[order])
    cs_n = np.cumsum(cand.n[order])
    # totals strictly before each instant
    first = np.searchsorted(t, t, side="left")
    before_v = np.where(first > 0, cs_v[first - 1], 0.0)
    before_n = np.where(first > 0, cs_n[first - 1], 0)
    expected = np.where(before_n > 0, before_v / np.maximum(before_n, 1), cfg.prior_speed_mps)
    exp_c = np.empty(len(cand))
    exp_c[order] = expected
    with np.errstate(divide="ignore", invalid="ignore"):
        own = cand.n / cand.sum_inv_speed
    return np.where(cand.n > 0, own, exp_c)


def accept_independent(
    link: np.ndarray, t1: np.ndarray, t2: np.ndarray, order: np.ndarray, eps: float = 1e-9
) -> np.ndarray:
    """Greedy independence rule: keep a window unless it overlaps an accepted one.

    Parameters
    ----------
    link : ndarray of int, shape (W,)
    t1, t2 : ndarray, shape (W,)
        Projected windows (s), t1 <= t2.
    order : ndarray of int, shape (W,)
        Processing order (earlier first).
    eps : float
        Windows that only touch (within eps s) do not overlap.

    Returns
    -------
    ndarray of bool, shape (W,)
        Accepted.
    """
    keep = np.zeros(len(link), dtype=bool)
    starts: dict[int, list[float]] = {}
    ends: dict[int, list[float]] = {}
    for i in order.tolist():
        li = int(link[i])
        a, b = float(t1[i]), float(t2[i])
        st = starts.setdefault(li, [])
        en = ends.setdefault(li, [])
        pos = bisect.bisect_right(st, a)
        # accepted intervals are disjoint and sorted: check the neighbours only
        if pos > 0 and en[pos - 1] > a + eps:
            continue
        if pos < len(st) and st[pos] < b - eps:
            continue
        st.insert(pos, a)
        en.insert(pos, b)
        keep[i] = True
    return keep
