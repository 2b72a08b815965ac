r"""Exposure rules: which speed turns an observed stretch into a window's exposure tau.

The rules are :class:`LinkSpeed` (``"link"``), :class:`PooledSpeed` (``"pooled"``) and
:class:`PaperSpeed` (``"paper"``), registered by those names in
:data:`observer.speed_rules.SPEED_RULES`; below is why they are what they are.

Why the paper's exposure is biased, and the unbiased one
--------------------------------------------------------
Walkers enter a link as a Poisson process of rate lambda, each with an independent speed V
of density f (the *arrival* speed distribution), and walk at constant speed. A walker with
speed v is inside [x2, x1] at time t iff it entered in [t - x1/v, t - x2/v], an interval of
length d/v. By the marking theorem, the walkers in the stretch form a Poisson count with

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
(windows with n = 0 take the expected speed, windows with n > 0 their own). (1) and (2)
hold for walkers that pause too, with "moving" walkers only (:mod:`observer.matching`).

The pooled rule
---------------
``"pooled"`` uses ONE speed for every window of every link:

    v_pool = (v0 + sum of all snapshot speeds) / (1 + number of snapshot speeds),
    tau_i = d_i / v_pool,   lambda_hat = N_c / T_c = N_c * v_pool / sum_i d_i.

The snapshot speeds are those of every matched walker at every observation instant, on every
link and vehicle (accepted or not: each instant is a snapshot with density g); v0 =
``prior_speed_mps`` is one pseudo-sample that only matters when almost nothing is seen.
lambda_hat is *linear* in v_pool, so no Jensen term enters; given the counts the snapshot
speeds are i.i.d. g, so E[v_pool | counts] = v_e (up to the one pseudo-sample) and
E[lambda_hat] = lambda. But only if every link has the same f: a link whose walkers are
slower than the campus's gets v_e,l < v_pool and an estimate too high by v_pool / v_e,l
(measured: 1.23 on links walked at 1.15 m/s among links at 1.5 and 1.85 m/s).

The per-link rule and its shrinkage
-----------------------------------
``"link"`` applies (2) per link: v_e,l is estimated from link l's own snapshot speeds over
the whole log (every candidate window of l, never a window's own speeds alone), and the
window keeps no say in its own exposure beyond its share of the link's snapshots. A link
seen a few times has a noisy own mean, so it is shrunk toward the pooled speed by its
*credibility* (Buhlmann-Straub; Buhlmann & Gisler, A Course in Credibility Theory, 2005,
ch. 4):

    v_hat_l = Z_l * vbar_l + (1 - Z_l) * v_pool,   Z_l = m_l / (m_l + k),   k = s2 / t2.

- The unit of independent information is a walker -- more exactly a walking *group*
  (:mod:`observer.dispersion`), whose members share one pace. Unit c of link l contributes
  w_c snapshots with mean speed u_c, and vbar_l = sum_c w_c u_c / W_l (W_l = sum_c w_c) is
  the link's snapshot mean.
- Treating the w_c as fixed, Var(vbar_l | v_e,l) = s2 * sum_c w_c^2 / W_l^2 = s2 / m_l with
  the effective number of units m_l = W_l^2 / sum_c w_c^2 (Kish) and s2 the variance of a
  unit's speed about its link's v_e,l.
- s2 is estimated within links: E[sum_c w_c (u_c - vbar_l)^2] = s2 (W_l - sum_c w_c^2 / W_l),
  so s2_hat = sum_l sum_c w_c (u_c - vbar_l)^2 / sum_l W_l (1 - 1/m_l).
- t2, the variance of v_e,l between links, by Buhlmann-Straub's moment estimator with
  weights m_l: with m = sum_l m_l and the m-weighted mean X of the vbar_l over the L' links
  seen, t2_hat = max(0, (sum_l m_l (vbar_l - X)^2 - (L' - 1) s2_hat) / (m - sum_l m_l^2 / m)).
- Z_l minimises the mean squared error of a linear combination of vbar_l and the collective
  mean; the pooled snapshot mean stands for the collective mean (it weights links by their
  snapshots, so on a uniform log it *is* the collective mean).

When links do not differ (t2_hat = 0) every Z_l is 0 and the rule is the pooled one exactly;
with a long log a link's own mean dominates (Z_l -> 1) and its estimate is unbiased for its
own pace.

Why the default does not shrink
-------------------------------
Credibility minimises the mean squared error over the *collective* of links, not the error
on a given link: E[v_hat_l | v_e,l] = v_e,l + (1 - Z_l)(v_pool - v_e,l), so a link slower
than the campus is estimated too fast and vice versa, by (1 - Z_l) of its difference, and
lambda_hat (linear in the speed) inherits that bias. On 1 h SUMO logs a link has only
m_l ~ 3-4 effective walkers and k_hat ~ 2, so Z_l ~ 0.55: measured on the realistic campus
(paths of 1.15 / 1.5 / 1.85 m/s), the shrunk speeds were 1.21 / 1.42 / 1.56 m/s against
link means of 1.12 / 1.46 / 1.73 m/s and true harmonic mean paces of 1.12 / 1.42 / 1.75, and
the rates 1.07 / 1.01 / 0.87 of the truth. Only Z_l = 1 is unbiased link by link, so the
default ``speed_credibility_k = 0`` uses a seen link's own mean and the pooled speed only
where a link has no own snapshot (then its count is 0 and the speed sets only the
exposure); the speed's own uncertainty goes into the interval instead (below).
``speed_credibility_k = None`` estimates k by Buhlmann-Straub as above (lower mean squared
error, biased by pace); a number is a fixed k, in effective walkers.

The speed's uncertainty
-----------------------
lambda_hat = N_c v_hat_l / sum_i d_i is a product of a count and a speed, given the counts
nearly independent (the snapshot speeds are i.i.d. g given n). On the log scale the two
variances add (delta method): Var(log lambda_hat) ~ Var(log N_c) + Var(log v_hat_l), and
Var(log v_hat_l) ~ MSE(v_hat_l) / v_hat_l^2 with

    MSE(v_hat_l) = Z_l^2 s2 / m_l + (1 - Z_l)^2 t2

(the first term the noise of the link's own mean, the second the pooled speed standing in
for a link that differs from it by t2 in variance; for the Buhlmann-optimal Z_l this is
Z_l s2 / m_l = (1 - Z_l) t2). :attr:`LinkSpeeds.log_var` holds it; the rows widen the
count's interval by it (:func:`observer.rows.rate_columns`). When no link has two units,
s2 is the variance of all units about the pooled mean (which includes the between-link
part, so it errs wide).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from observer.config import ObserverConfig
from observer.speed_rules import ExposureSpeeds
from observer.windows import Windows


@dataclass(frozen=True)
class SpeedUnits:
    """Snapshot speeds summed per (link, walking unit) over every candidate window.

    Attributes
    ----------
    link : ndarray of int, shape (U,)
    weight : ndarray, shape (U,)
        Number of snapshots w_c of the unit.
    sum_speed : ndarray, shape (U,)
        Sum of the unit's snapshot speeds (m/s).
    """

    link: np.ndarray
    weight: np.ndarray
    sum_speed: np.ndarray


@dataclass(frozen=True)
class LinkSpeeds:
    """The ``"link"`` rule's quantities (all per link, shape (L,) unless scalar).

    Attributes
    ----------
    speed_mps : ndarray
        Exposure speed v_hat_l (m/s).
    own_mps : ndarray
        The link's own snapshot mean vbar_l (NaN where unseen).
    effective_units : ndarray
        m_l.
    credibility : ndarray
        Z_l.
    k : float
        Credibility constant used (inf: no link's own mean is trusted).
    within_var : float
        s2_hat ((m/s)^2; NaN when no link has two units).
    between_var : float
        t2_hat ((m/s)^2).
    pooled_mps : float
        v_pool.
    log_var : ndarray
        Approximate variance of log v_hat_l (module docstring, "The speed's uncertainty").
    """

    speed_mps: np.ndarray
    own_mps: np.ndarray
    effective_units: np.ndarray
    credibility: np.ndarray
    k: float
    within_var: float
    between_var: float
    pooled_mps: float
    log_var: np.ndarray


def pooled_speed(cand: Windows, cfg: ObserverConfig) -> float:
    """Arithmetic mean of all snapshot speeds with one pseudo-sample at the prior (m/s)."""
    return float((cfg.prior_speed_mps + cand.sum_speed.sum()) / (1.0 + cand.n.sum()))


def link_speeds(cand: Windows, units: SpeedUnits, n_links: int, cfg: ObserverConfig
                ) -> LinkSpeeds:
    """Per-link snapshot means shrunk toward the pooled speed (module docstring)."""
    pool = pooled_speed(cand, cfg)
    snaps = np.bincount(cand.link, weights=cand.n, minlength=n_links)
    sums = np.bincount(cand.link, weights=cand.sum_speed, minlength=n_links)
    seen = snaps > 0
    own = np.full(n_links, np.nan)
    own[seen] = sums[seen] / snaps[seen]
    w = units.weight.astype(float)
    W = np.bincount(units.link, weights=w, minlength=n_links)
    W2 = np.bincount(units.link, weights=w * w, minlength=n_links)
    m_eff = np.zeros(n_links)
    m_eff[seen] = W[seen] ** 2 / W2[seen]
    u = units.sum_speed / np.maximum(w, 1.0)
    dev = np.bincount(units.link, weights=w * (u - np.nan_to_num(own)[units.link]) ** 2,
                      minlength=n_links)
    denom = float((W[seen] * (1.0 - 1.0 / m_eff[seen])).sum())
    s2 = float(dev[seen].sum() / denom) if denom > 1e-12 else float("nan")
    t2 = 0.0
    n_seen = int(seen.sum())
    if cfg.speed_credibility_k is not None:
        k = float(cfg.speed_credibility_k)
    else:
        if n_seen >= 2 and np.isfinite(s2):
            mw = m_eff[seen]
            m = float(mw.sum())
            xbar = float((mw * own[seen]).sum() / m)
            num = float((mw * (own[seen] - xbar) ** 2).sum()) - (n_seen - 1) * s2
            den = m - float((mw * mw).sum()) / m
            t2 = max(0.0, num / den) if den > 0 else 0.0
        k = s2 / t2 if t2 > 0 else float("inf")
    if np.isinf(k):
        z = np.zeros(n_links)
    else:
        z = np.where(seen, m_eff / (m_eff + k) if k > 0 else 1.0, 0.0)
    speed = np.where(z > 0, z * np.nan_to_num(own) + (1.0 - z) * pool, pool)
    s2_any = s2 if np.isfinite(s2) else _all_units_var(units, pool)
    with np.errstate(divide="ignore", invalid="ignore"):
        own_var = np.where(m_eff > 0, s2_any / m_eff, 0.0)
    mse = z * z * own_var + (1.0 - z) ** 2 * t2
    return LinkSpeeds(speed, own, m_eff, z, k, s2, t2, pool, mse / speed ** 2)


def _all_units_var(units: SpeedUnits, pool: float) -> float:
    """Weighted variance of every unit's mean speed about the pooled speed ((m/s)^2; 0 with
    fewer than two units)."""
    w = units.weight.astype(float)
    if len(w) < 2:
        return 0.0
    u = units.sum_speed / np.maximum(w, 1.0)
    big_w = float(w.sum())
    m = big_w ** 2 / float((w * w).sum())
    return float((w * (u - pool) ** 2).sum() / (big_w * (1.0 - 1.0 / m)))


class LinkSpeed:
    """``"link"``: each link's own snapshot mean speed over the whole log, shrunk toward the
    pooled speed by its credibility (:func:`link_speeds`); with ``ci_speed`` the interval
    includes the speed's uncertainty."""

    def speeds(self, windows: Windows, units: SpeedUnits, n_links: int,
               cfg: ObserverConfig) -> ExposureSpeeds:
        ls = link_speeds(windows, units, n_links, cfg)
        log_var = ls.log_var if cfg.ci_speed else np.zeros(n_links)
        return ExposureSpeeds(ls.speed_mps[windows.link], ls.speed_mps, log_var)


class PooledSpeed:
    """``"pooled"``: the same :func:`pooled_speed` for every window of every link."""

    def speeds(self, windows: Windows, units: SpeedUnits, n_links: int,
               cfg: ObserverConfig) -> ExposureSpeeds:
        pool = pooled_speed(windows, cfg)
        return ExposureSpeeds(np.full(len(windows), pool), np.full(n_links, pool),
                              np.zeros(n_links))


class PaperSpeed:
    """``"paper"``: the harmonic mean of the window's own speeds; when n = 0 the expected
    speed, the arithmetic mean of all speeds seen at earlier instants (prior speed before
    any). No speed per link (NaN)."""

    def speeds(self, windows: Windows, units: SpeedUnits, n_links: int,
               cfg: ObserverConfig) -> ExposureSpeeds:
        return ExposureSpeeds(paper_speed(windows, cfg), np.full(n_links, np.nan),
                              np.zeros(n_links))


def paper_speed(cand: Windows, cfg: ObserverConfig) -> np.ndarray:
    """The paper's exposure speed of each candidate window (m/s; :class:`PaperSpeed`)."""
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
