"""Per-link exposure speeds with credibility shrinkage (observer.exposure)."""

import numpy as np
import pytest

from observer.config import ObserverConfig
from observer.exposure import SpeedUnits, link_speeds, pooled_speed
from observer.windows import Windows


def _windows(link, n, sum_speed):
    k = len(link)
    z = np.zeros(k)
    return Windows(t_s=np.arange(k, dtype=float), vehicle=np.zeros(k, int),
                   link=np.asarray(link), x2_m=z, x1_m=z + 10, n=np.asarray(n),
                   sum_speed=np.asarray(sum_speed, float), sum_inv_speed=z)


def test_fixed_credibility_constant_weights_own_mean_by_effective_units():
    # link 0: two units of 2 snapshots each at 1.0 and 1.2 m/s -> own mean 1.1, m = 16/8 = 2
    # link 1: one unit of 4 snapshots at 1.8 m/s -> own mean 1.8, m = 1
    w = _windows([0, 1], [4, 4], [2 * 1.0 + 2 * 1.2, 4 * 1.8])
    units = SpeedUnits(link=np.array([0, 0, 1]), weight=np.array([2, 2, 4]),
                       sum_speed=np.array([2.0, 2.4, 7.2]))
    cfg = ObserverConfig(speed_credibility_k=2.0)
    ls = link_speeds(w, units, 3, cfg)
    pool = (1.4 + 2.0 + 2.4 + 7.2) / 9.0
    assert ls.pooled_mps == pytest.approx(pool)
    np.testing.assert_allclose(ls.effective_units, [2.0, 1.0, 0.0])
    np.testing.assert_allclose(ls.credibility, [0.5, 1 / 3, 0.0])
    np.testing.assert_allclose(ls.speed_mps, [0.5 * 1.1 + 0.5 * pool,
                                              1.8 / 3 + 2 * pool / 3, pool])  # unseen: pool


#: the Buhlmann-Straub estimate of k (the default uses no shrinkage)
BUHLMANN = ObserverConfig(speed_credibility_k=None)


def test_links_that_do_not_differ_get_the_pooled_speed_exactly():
    # every unit of both links at 1.4 or 1.6 in the same mix: no between-link variance
    w = _windows([0, 1], [4, 4], [2 * 1.4 + 2 * 1.6, 2 * 1.4 + 2 * 1.6])
    units = SpeedUnits(link=np.array([0, 0, 1, 1]), weight=np.array([2, 2, 2, 2]),
                       sum_speed=np.array([2.8, 3.2, 2.8, 3.2]))
    ls = link_speeds(w, units, 2, BUHLMANN)
    assert ls.between_var == 0 and np.isinf(ls.k)
    assert (ls.speed_mps == pooled_speed(w, BUHLMANN)).all()


def test_links_that_differ_keep_most_of_their_own_mean():
    rng = np.random.default_rng(4)
    means = np.array([1.15, 1.5, 1.85] * 4)
    link = np.repeat(np.arange(12), 40)
    u = rng.normal(means[link], 0.3)
    w = _windows(link, np.ones(len(link), int), u)
    units = SpeedUnits(link=link, weight=np.ones(len(link), int), sum_speed=u)
    ls = link_speeds(w, units, 12, BUHLMANN)
    assert ls.within_var == pytest.approx(0.09, rel=0.15)
    assert ls.between_var == pytest.approx(np.var(means, ddof=1), rel=0.5)
    assert (ls.credibility > 0.95).all()
    # shrinkage pulls every own mean a little toward the pool, never past it
    pool = pooled_speed(w, BUHLMANN)
    assert (np.abs(ls.speed_mps - pool) <= np.abs(ls.own_mps - pool) + 1e-12).all()


def test_a_link_seen_once_stays_near_the_pooled_speed():
    # 11 links with 40 units each, one link with a single slow unit
    rng = np.random.default_rng(5)
    link = np.concatenate([np.repeat(np.arange(11), 40), [11]])
    u = np.concatenate([rng.normal(1.5 + 0.1 * (np.arange(11) % 3)[np.repeat(np.arange(11), 40)],
                                   0.3), [0.7]])
    w = _windows(link, np.ones(len(link), int), u)
    units = SpeedUnits(link=link, weight=np.ones(len(link), int), sum_speed=u)
    ls = link_speeds(w, units, 12, BUHLMANN)
    assert ls.credibility[11] < 0.5 < ls.credibility[:11].min()
    assert abs(ls.speed_mps[11] - ls.pooled_mps) < abs(0.7 - ls.pooled_mps) / 2


def test_default_uses_each_seen_links_own_mean_and_its_variance():
    # link 0: units at 1.0 and 1.2 m/s (2 snapshots each) -> own 1.1, m = 2
    # link 1: one unit at 1.8 m/s -> own 1.8, m = 1; link 2 unseen -> pooled speed
    w = _windows([0, 1], [4, 4], [2 * 1.0 + 2 * 1.2, 4 * 1.8])
    units = SpeedUnits(link=np.array([0, 0, 1]), weight=np.array([2, 2, 4]),
                       sum_speed=np.array([2.0, 2.4, 7.2]))
    ls = link_speeds(w, units, 3, ObserverConfig())
    pool = (1.4 + 2.0 + 2.4 + 7.2) / 9.0
    np.testing.assert_allclose(ls.credibility, [1.0, 1.0, 0.0])
    np.testing.assert_allclose(ls.speed_mps, [1.1, 1.8, pool])
    # s2 = sum w (u - own)^2 / sum W (1 - 1/m) = (2 * 0.01 + 2 * 0.01) / (4 * 0.5) = 0.02
    assert ls.within_var == pytest.approx(0.02)
    # log variance: Z^2 s2 / m / v^2 on seen links; (1 - Z)^2 t2 / v^2 on the unseen one
    t2 = ls.between_var
    np.testing.assert_allclose(ls.log_var, [0.02 / 2 / 1.1 ** 2, 0.02 / 1 / 1.8 ** 2,
                                            t2 / pool ** 2])


def test_network_dispersion_pools_every_links_units():
    from observer.dispersion import dispersion

    # link 0: a unit counted twice and one counted once; link 1: one unit counted once
    link = np.array([0, 0, 1])                      # link of each accepted window
    hit_window = np.array([0, 1, 0, 2])
    hit_unit = np.array([0, 0, 1, 2])
    np.testing.assert_allclose(dispersion(link, hit_window, hit_unit, 3, "link"),
                               [5 / 3, 1.0, 1.0])
    np.testing.assert_allclose(dispersion(link, hit_window, hit_unit, 3, "network"),
                               [6 / 4] * 3)
    # shrunk: own sums plus kappa pseudo-hits at the network's 1.5
    np.testing.assert_allclose(dispersion(link, hit_window, hit_unit, 3, "shrunk", 10.0),
                               [(5 + 15) / 13, (1 + 15) / 11, 1.5])
