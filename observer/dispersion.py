r"""Over-dispersion of the counts: walking groups and walkers counted in several windows.

The count N_c of a link sums, over the accepted windows, the walkers each window saw. Two
things make it over-dispersed relative to Poisson (variance > mean):

- *Groups.* Persons arrive in groups (Moussaid et al. 2010, PLoS ONE 5(4) e10047: up to 70 %
  of walkers in commercial streets walk in groups). Groups arrive as a Poisson process of
  rate lambda / E[S] with i.i.d. sizes S and the members walk side by side at one pace, so a
  window sees all of a group or none of it: persons form a compound Poisson process with
  Var = E[S^2] / E[S] * mean.
- *Repeated windows.* The independence rule compares windows at one speed per link, so a
  walker slower than it can be counted in two accepted windows (a parked observer counts a
  walker of speed v about v_e / v times).

Both are clustering: N_c = sum_c M_c over independent *units* c (a group, or a lone walker),
M_c the number of (accepted window, person) hits of unit c. The units arrive as a Poisson
process, so N_c is compound Poisson with E[N_c] = E[sum_c M_c] and
Var(N_c) = E[sum_c M_c^2]. The observed ratio

    phi = sum_c M_c^2 / sum_c M_c   (>= 1; 1 when every unit is counted once)

estimates Var/E, and the interval is computed for N_c / phi counts in T_c / phi
(quasi-Poisson): the point estimate N_c / T_c is unchanged, the interval widens by about
sqrt(phi), and it equals the paper's when no unit is counted twice.

Finding the groups
------------------
A tracker gives one track per person and no group ids. Two tracks of one link are taken to
be one group when they are seen together (in the same candidate window) at two or more
observation instants and are never farther apart along the link than ``group_distance_m``
at any of them; groups are the connected components of that relation. Members walking side
by side at one pace keep their along-link distance; independent walkers have different
paces (sd 0.4 m/s), so they drift apart and are only rarely within the distance at every
shared instant. A wrong merge makes phi larger (the interval conservative), a missed one
smaller. Tracks are units as they are given: a tracker that gives a walker a new id after a
gap hides that repeated count from phi.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from observer.dispersion_rules import DispersionRule, dispersion_rule


@dataclass(frozen=True)
class PairStats:
    """Tracks seen together in one candidate window, summed per (link, track a, track b).

    Attributes
    ----------
    link, a, b : ndarray of int, shape (P,)
        Link and the two tracks (a < b, track indices).
    shared : ndarray of int, shape (P,)
        Windows in which both were counted.
    close : ndarray of int, shape (P,)
        Of those, windows in which they were within the group distance.
    """

    link: np.ndarray
    a: np.ndarray
    b: np.ndarray
    shared: np.ndarray
    close: np.ndarray

    @staticmethod
    def empty() -> PairStats:
        e = np.zeros(0, np.int64)
        return PairStats(e, e, e, e, e)

    def __len__(self) -> int:
        return len(self.link)

    def merge(self, other: PairStats) -> PairStats:
        """Sum of two pair tables."""
        if len(other) == 0:
            return self
        if len(self) == 0:
            return other
        return _reduce(np.concatenate([self.link, other.link]),
                       np.concatenate([self.a, other.a]), np.concatenate([self.b, other.b]),
                       np.concatenate([self.shared, other.shared]),
                       np.concatenate([self.close, other.close]))

    def together(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(link, a, b) of the pairs that are one group."""
        ok = (self.shared >= 2) & (self.close == self.shared)
        return self.link[ok], self.a[ok], self.b[ok]


def _reduce(link, a, b, shared, close) -> PairStats:
    if len(link) == 0:
        return PairStats.empty()
    key = np.stack([link, a, b], axis=1)
    uniq, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    s = np.bincount(inv, weights=shared, minlength=len(uniq)).astype(np.int64)
    c = np.bincount(inv, weights=close, minlength=len(uniq)).astype(np.int64)
    return PairStats(uniq[:, 0], uniq[:, 1], uniq[:, 2], s, c)


def window_pairs(window_link: np.ndarray, hit_window: np.ndarray, hit_track: np.ndarray,
                 hit_s: np.ndarray, distance_m: float) -> PairStats:
    """Every pair of tracks counted in the same window, with whether they were close.

    Parameters
    ----------
    window_link : ndarray of int, shape (W,)
    hit_window, hit_track : ndarray of int, shape (H,)
        (window, track) hits sorted by window.
    hit_s : ndarray, shape (H,)
        Arclength of each hit (m).
    distance_m : float
        Group distance (m).
    """
    h = len(hit_window)
    if h < 2:
        return PairStats.empty()
    starts = np.concatenate([[0], np.flatnonzero(hit_window[1:] != hit_window[:-1]) + 1])
    size = np.diff(np.concatenate([starts, [h]]))
    own_size = np.repeat(size, size)
    pos = np.arange(h) - np.repeat(starts, size)
    ls, as_, bs, cs = [], [], [], []
    for off in range(1, int(size.max())):
        i = np.flatnonzero(pos + off < own_size)
        j = i + off
        ta, tb = hit_track[i], hit_track[j]
        ls.append(window_link[hit_window[i]])
        as_.append(np.minimum(ta, tb))
        bs.append(np.maximum(ta, tb))
        cs.append((np.abs(hit_s[i] - hit_s[j]) <= distance_m).astype(np.int64))
    if not ls:
        return PairStats.empty()
    link = np.concatenate(ls)
    a, b, c = np.concatenate(as_), np.concatenate(bs), np.concatenate(cs)
    ok = a != b  # a track counted twice in one window (two pieces) is no pair
    return _reduce(link[ok], a[ok], b[ok], np.ones(int(ok.sum()), np.int64), c[ok])


_SHIFT = np.int64(1) << np.int64(31)


def unit_labels(hit_link: np.ndarray, hit_track: np.ndarray, pairs: PairStats | None
                ) -> np.ndarray:
    """Walking unit of every hit: a label shared by the (link, track)s of one group.

    Labels are numbered in order of each unit's first hit, so they depend only on the
    order of the hits, not on how tracks are numbered. Without ``pairs`` every
    (link, track) is its own unit.
    """
    h = len(hit_link)
    if h == 0:
        return np.zeros(0, np.int64)
    key = hit_link.astype(np.int64) * _SHIFT + hit_track.astype(np.int64)
    nodes, inv = np.unique(key, return_inverse=True)
    inv = inv.reshape(-1)
    if pairs is None or len(pairs) == 0:
        return _by_first(inv)
    pl, pa, pb = pairs.together()
    if len(pl) == 0:
        return _by_first(inv)
    ka = pl.astype(np.int64) * _SHIFT + pa
    kb = pl.astype(np.int64) * _SHIFT + pb
    ia = np.clip(np.searchsorted(nodes, ka), 0, len(nodes) - 1)
    ib = np.clip(np.searchsorted(nodes, kb), 0, len(nodes) - 1)
    ok = (nodes[ia] == ka) & (nodes[ib] == kb)
    comp = components(len(nodes), ia[ok], ib[ok])
    return _by_first(comp[inv].astype(np.int64))


def components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Connected components of the undirected graph on nodes ``0..n-1`` with edges
    ``(a[i], b[i])``: each node's label is the smallest node of its component, shape (n,).

    Min-label hooking with pointer jumping in numpy (what
    ``scipy.sparse.csgraph.connected_components`` gives up to the numbering, without
    importing scipy.sparse at start-up); the rounds grow with the longest chain of a
    component, a few for walking groups.
    """
    label = np.arange(n, dtype=np.int64)
    a, b = np.asarray(a, np.int64), np.asarray(b, np.int64)
    while True:
        low = np.minimum(label[a], label[b])
        new = label.copy()
        np.minimum.at(new, label[a], low)  # hook each endpoint's root onto the lower root
        np.minimum.at(new, label[b], low)
        while True:  # every node points to its root
            jumped = new[new]
            if np.array_equal(jumped, new):
                break
            new = jumped
        if np.array_equal(new, label):
            return label
        label = new


def _by_first(label: np.ndarray) -> np.ndarray:
    """Relabel 0, 1, ... in order of first occurrence."""
    _, first, inv = np.unique(label, return_index=True, return_inverse=True)
    rank = np.empty(len(first), np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(first))
    return rank[inv.reshape(-1)]


def dispersion(
    link: np.ndarray, hit_window: np.ndarray, hit_unit: np.ndarray, n_links: int,
    scope: str | DispersionRule = "link", prior_hits: float = 10.0,
) -> np.ndarray:
    """Overdispersion phi = sum_c M_c^2 / sum_c M_c of every link (>= 1; 1 without counts).

    Parameters
    ----------
    link : ndarray of int, shape (W,)
        Link of every window.
    hit_window, hit_unit : ndarray of int, shape (H,)
        (accepted window, walking unit) hits counted; a unit belongs to one link.
    n_links : int
    scope : str or DispersionRule
        A name of :data:`observer.dispersion_rules.DISPERSION_RULES` or a rule object.
        ``"link"`` (:class:`LinkScope`): each link's own units. ``"network"``
        (:class:`NetworkScope`): one phi from the units of every link, given to every link
        (the quasi-Poisson model's single dispersion parameter, McCullagh & Nelder,
        Generalized Linear Models, 2nd ed. 1989, sec. 9.2). ``"shrunk"``
        (:class:`ShrunkScope`): the link's own sums with ``prior_hits`` pseudo-hits at the
        network's ratio, (sum_c M_c^2 + kappa phi_net) / (sum_c M_c + kappa).
    prior_hits : float
        kappa of ``"shrunk"`` (hits).

    Notes
    -----
    A link's own phi rests on its few units (on 1 h logs ~5-15), and a link that saw no
    group gets phi = 1 however common groups are; the interval's width grows with phi, so
    that noise makes intervals under-cover (realistic SUMO campus, 30 runs x 1 h: 0.854
    with ``"link"``; see :mod:`observer.exposure` for the speed part). One network phi
    assumes that group sizes and repeat counts do not differ between links, which fails
    where they do (synthetic logs with half the paths group-heavy: 0.879 on those, 0.944
    on the rest). ``"shrunk"`` with kappa = 10 holds both: 0.917 / 0.917 there (kappa 5:
    0.920 / 0.907, 15: 0.917 / 0.917) and 0.92-0.93 on the SUMO campus. kappa is an
    assumption chosen on the synthetic logs, not on the SUMO campus it is reported on.
    """
    rule = dispersion_rule(scope)
    if len(hit_window) == 0:
        return np.ones(n_links)
    _, first, m = np.unique(hit_unit, return_index=True, return_counts=True)
    ul = link[hit_window[first]].astype(np.int64)
    s1 = np.bincount(ul, weights=m, minlength=n_links)
    s2 = np.bincount(ul, weights=m.astype(float) ** 2, minlength=n_links)
    return rule.link_phi(s1, s2, prior_hits)


def _network_phi(s1: np.ndarray, s2: np.ndarray) -> float:
    """sum_c M_c^2 / sum_c M_c over the units of every link."""
    return float(s2.sum() / s1.sum())


class LinkScope:
    """Each link's own units alone (1 for a link without hits)."""

    def link_phi(self, s1: np.ndarray, s2: np.ndarray, prior_hits: float) -> np.ndarray:
        phi = np.ones(len(s1))
        ok = s1 > 0
        phi[ok] = s2[ok] / s1[ok]
        return phi

    def profile_phi(self, log_phi: np.ndarray, window_phi: np.ndarray) -> np.ndarray:
        return window_phi  # a link's own units inside the sliding window


class NetworkScope:
    """One phi from the units of every link, given to every link."""

    def link_phi(self, s1: np.ndarray, s2: np.ndarray, prior_hits: float) -> np.ndarray:
        return np.full(len(s1), _network_phi(s1, s2))

    def profile_phi(self, log_phi: np.ndarray, window_phi: np.ndarray) -> np.ndarray:
        return log_phi  # a window's own units are fewer still than a link's


class ShrunkScope:
    """Each link's own sums with ``prior_hits`` pseudo-hits at the network's phi."""

    def link_phi(self, s1: np.ndarray, s2: np.ndarray, prior_hits: float) -> np.ndarray:
        return (s2 + prior_hits * _network_phi(s1, s2)) / (s1 + prior_hits)

    def profile_phi(self, log_phi: np.ndarray, window_phi: np.ndarray) -> np.ndarray:
        return log_phi  # a window's own units are fewer still than a link's
