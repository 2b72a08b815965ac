r"""Sliding-window rates per link over time (paper Fig. 5): the one home of that computation.

A profile point at centre c sums the accepted windows whose *time* lies in [c - W/2, c + W/2)
(W = ``profile_window_s``): count, exposure and the over-dispersion phi of the hits inside,
and turns them into a rate and an interval exactly like the whole-log estimate
(:func:`observer.rows.rate_columns`).

Which time? A window counts the walkers that *entered* the link during its projected window
[t1, t2] = [t - x1/v, t - x2/v]: it measures lambda at arrival times around
(t1 + t2) / 2 = t - (x1 + x2) / (2 v), not at the observation time t. Binning by t delays
the profile by (x1 + x2) / (2 v), on average half a link length over the walking speed
(about 52 s on the campus). ``profile_time="arrival"`` (default) bins by (t1 + t2) / 2.

phi inside a sliding window: with M_c(c) the hits of walking unit c inside the window,
sum_c M_c^2 = S1 + 2 P, where S1 = sum_c M_c is the count and P the number of pairs of
hits of one unit that both lie inside. A pair with times a <= b lies inside exactly for the
centres with b < c + W/2 and c - W/2 <= a, a contiguous run of centres, so P is a
difference-array sum over pairs (units have few hits, pairs are few).

Centres: on the ``profile_step_s`` grid from the first to the last observation instant,
leaving out centres with no observation instant within W/2 (nothing was observed there), so the
profile's size grows with the rows of the log, never with its time span.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from observer.logs import grouped_last_le


@dataclass(frozen=True)
class Sliding:
    """Sums over sliding windows, link-major: every link at every centre.

    Attributes
    ----------
    link : ndarray of int, shape (L * C,)
    centre_s : ndarray, shape (L * C,)
    count : ndarray of int
    exposure_s : ndarray
    observations : ndarray of int
    phi : ndarray
        Over-dispersion (1 where no unit has two hits inside).
    """

    link: np.ndarray
    centre_s: np.ndarray
    count: np.ndarray
    exposure_s: np.ndarray
    observations: np.ndarray
    phi: np.ndarray


def profile_centres(instants_s: np.ndarray, step_s: float, window_s: float) -> np.ndarray:
    """Grid centres with an observation instant within half a window (see module doc)."""
    if len(instants_s) == 0:
        return np.zeros(0)
    t = np.unique(instants_s)
    c0 = np.floor(t.min() / step_s) * step_s
    c1 = np.ceil(t.max() / step_s) * step_s
    n_max = round((c1 - c0) / step_s)
    half = window_s / 2.0
    # runs of instants whose spans [t - h, t + h] overlap
    brk = np.flatnonzero(np.diff(t) > 2 * half)
    a = t[np.concatenate([[0], brk + 1])]
    b = t[np.concatenate([brk, [len(t) - 1]])]
    m_lo = np.clip(np.floor((a - half - c0) / step_s).astype(np.int64), 0, n_max)
    m_hi = np.clip(np.ceil((b + half - c0) / step_s).astype(np.int64), 0, n_max)
    cnt = np.maximum(m_hi - m_lo + 1, 0)
    m = np.repeat(m_lo, cnt) + (np.arange(int(cnt.sum())) - np.repeat(np.cumsum(cnt) - cnt, cnt))
    m = np.unique(m)
    c = c0 + step_s * m
    # keep a centre when an instant lies in [c - h, c + h]
    i = np.searchsorted(t, c - half, side="left")
    ok = (i < len(t)) & (t[np.minimum(i, len(t) - 1)] <= c + half)
    return c[ok]


def sliding_windows(
    link: np.ndarray, time_s: np.ndarray, n: np.ndarray, tau_s: np.ndarray, n_links: int,
    centres_s: np.ndarray, window_s: float,
    hit_window: np.ndarray | None = None, hit_unit: np.ndarray | None = None,
) -> Sliding:
    """Count, exposure, observations and phi of the windows in [c - W/2, c + W/2).

    Parameters
    ----------
    link, time_s, n, tau_s : ndarray, shape (A,)
        Accepted windows: link index, time (s), count, exposure (s).
    n_links : int
    centres_s : ndarray, shape (C,)
        Profile centres (s), sorted.
    window_s : float
        W (s).
    hit_window, hit_unit : ndarray of int, shape (H,), optional
        (accepted window index into the arrays above, walking unit) of every counted hit;
        without them phi is 1.

    Returns
    -------
    Sliding
    """
    half = window_s / 2.0
    nc = len(centres_s)
    li = np.repeat(np.arange(n_links), nc)
    cc = np.tile(centres_s, n_links)
    order = np.lexsort((time_s, link))
    lk, tt, nn, ta = link[order], time_s[order], n[order], tau_s[order]
    cs_n = np.concatenate([[0.0], np.cumsum(nn)])
    cs_t = np.concatenate([[0.0], np.cumsum(ta)])
    # first window of each (link, centre) at or after c - h, resp. c + h (side "left")
    a = _first_ge(lk, tt, li, cc - half)
    b = _first_ge(lk, tt, li, cc + half)
    count = (cs_n[b] - cs_n[a]).round().astype(np.int64)
    expo = np.where(b > a, cs_t[b] - cs_t[a], 0.0)
    phi = np.ones(len(li))
    if hit_window is not None and hit_unit is not None and len(hit_window) and nc:
        pairs = _unit_pairs(hit_unit, time_s[hit_window], link[hit_window])
        if pairs is not None:
            pl, t_lo, t_hi = pairs
            c_plus = centres_s + half
            c_minus = centres_s - half
            first = np.searchsorted(c_plus, t_hi, side="right")  # t_hi < c + h
            last = np.searchsorted(c_minus, t_lo, side="right") - 1  # c - h <= t_lo
            ok = last >= first
            diff = np.zeros((n_links, nc + 1))
            np.add.at(diff, (pl[ok], first[ok]), 1.0)
            np.add.at(diff, (pl[ok], last[ok] + 1), -1.0)
            p = np.cumsum(diff, axis=1)[:, :nc].reshape(-1)
            has = (count > 0) & (p > 0)
            phi[has] = (count[has] + 2.0 * p[has]) / count[has]
    return Sliding(li, cc, count, expo, b - a, phi)


def _first_ge(lk: np.ndarray, tt: np.ndarray, lq: np.ndarray, vq: np.ndarray) -> np.ndarray:
    """Position of the first (link, time) >= (lq, vq) in rows sorted by (link, time)."""
    # last row strictly below (lq, vq), plus one; rows of other links are never inside
    below = grouped_last_le(lk, tt, lq, np.nextafter(vq, -np.inf))
    return below + 1


def _unit_pairs(unit: np.ndarray, t: np.ndarray, link: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(link, earlier time, later time) of every pair of hits of one unit."""
    order = np.lexsort((t, unit))
    u, tt, ll = unit[order], t[order], link[order]
    starts = np.concatenate([[0], np.flatnonzero(u[1:] != u[:-1]) + 1])
    size = np.diff(np.concatenate([starts, [len(u)]]))
    if size.max(initial=0) < 2:
        return None
    own = np.repeat(size, size)
    pos = np.arange(len(u)) - np.repeat(starts, size)
    pl, lo, hi = [], [], []
    for off in range(1, int(size.max())):
        i = np.flatnonzero(pos + off < own)
        pl.append(ll[i])
        lo.append(tt[i])
        hi.append(tt[i + off])
    return np.concatenate(pl), np.concatenate(lo), np.concatenate(hi)
