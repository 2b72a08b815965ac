"""Statistical claims on synthetic logs of a realistic world: per-link paces, walking groups
and stops (observer.synthetic; no SUMO). Tolerances come from the binomial distribution of
coverage and the standard error of the mean ratio."""

import numpy as np
import pytest
from scipy import stats

from observer.config import ObserverConfig
from observer.synthetic import estimator_study

N_PATHS = 20
PATH = np.arange(2 * N_PATHS) // 2
PACE = np.array([1.15, 1.5, 1.85])[PATH % 3]
HEAVY = (PATH // 3) % 2 == 0
CONFIGS = {
    "default": ObserverConfig(),
    "pooled": ObserverConfig(speed_average="pooled"),
    "no groups": ObserverConfig(group_distance_m=0.0),
}


@pytest.fixture(scope="module")
def study():
    # 12 runs x 40 links x 20 min: 480 link-runs; half the paths group-heavy, 30 % stops
    probs = np.where(HEAVY[:, None], np.array([0.6, 0.3, 0.1]), np.array([1.0, 0.0, 0.0]))
    return estimator_study(seed=11, runs=12, configs=CONFIGS, n_paths=N_PATHS,
                           duration_s=1200.0, link_speed_means_mps=PACE,
                           group_size_probs=probs, stop_prob=0.3)


def _band(n, p=0.9, q=0.005):
    return stats.binom.ppf([q, 1 - q], n, p) / n


@pytest.mark.slow
def test_per_link_speeds_unbiased_in_every_speed_class_over_an_hour():
    # 8 runs x 24 links x 1 h. Over 20 min the rule is ~4 % low on fast links: its
    # shrinkage toward the pooled speed and the O(1 / walkers) bias of a per-link ratio
    # (see observer.exposure) both fade with the length of the log.
    path = np.arange(24) // 2
    pace = np.array([1.15, 1.5, 1.85])[path % 3]
    probs = np.where(((path // 3) % 2 == 0)[:, None], np.array([0.6, 0.3, 0.1]),
                     np.array([1.0, 0.0, 0.0]))
    res = estimator_study(seed=12, runs=8, configs={"default": ObserverConfig()}, n_paths=12,
                          duration_s=3600.0, link_speed_means_mps=pace,
                          group_size_probs=probs, stop_prob=0.3)["default"]
    for p in (1.15, 1.5, 1.85):
        r = res.subset(pace == p)
        assert abs(r.bias) <= 3 * r.bias_se, (p, r.bias, r.bias_se)


def test_pooled_speed_is_biased_on_slow_and_fast_links(study):
    # the claim above can fail: one speed for all links is 20 % off on the outer classes
    slow, fast = study["pooled"].subset(PACE == 1.15), study["pooled"].subset(PACE == 1.85)
    assert slow.bias > 0.1 + 3 * slow.bias_se and fast.bias < -0.1 - 3 * fast.bias_se


def test_coverage_with_groups_inside_binomial_band(study):
    for mask in (HEAVY, ~HEAVY):
        r = study["default"].subset(mask)
        lo, hi = _band(len(r))
        assert lo <= r.coverage <= hi, (r.coverage, lo, hi)


def test_ignoring_groups_undercovers_group_heavy_links(study):
    r = study["no groups"].subset(HEAVY)
    lo, _ = _band(len(r))
    assert r.coverage < lo, (r.coverage, lo)

