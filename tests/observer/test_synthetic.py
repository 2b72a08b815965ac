"""The synthetic generator's truth: groups, per-link paces and stops as configured."""

import numpy as np
import pytest
from scipy import stats

from observer.synthetic import WalkerModel, draw_walkers, synthetic_logs


@pytest.fixture(scope="module")
def walkers():
    model = WalkerModel(rate_per_s=0.05, link_speed_means_mps=np.array([1.15, 1.5, 1.85] * 4),
                        group_size_probs=[0.6, 0.3, 0.1], stop_prob=0.3,
                        stop_duration_s=(10.0, 60.0))
    return model, draw_walkers(np.random.default_rng(1), model, np.full(12, 100.0), 20000.0,
                               0.0)


def test_group_sizes_follow_the_probabilities(walkers):
    _, w = walkers
    first = np.unique(w.group, return_index=True)[1]
    sizes = np.bincount(w.group_size[first], minlength=4)[1:]
    p = stats.chisquare(sizes, sizes.sum() * np.array([0.6, 0.3, 0.1])).pvalue
    assert p > 1e-3, (sizes, p)
    # members of a group share link, entry, pace and stop
    for col in (w.link, w.t_enter_s, w.speed_mps, w.stop_s):
        assert (col == col[first][np.searchsorted(np.unique(w.group), w.group)]).all()


def test_person_rate_is_lambda(walkers):
    model, w = walkers
    # persons per link: compound Poisson, mean lambda T, variance lambda T E[S^2] / E[S]
    n = np.bincount(w.link, minlength=12)
    mean = model.rate_per_s * 20000.0
    var = mean * (0.6 + 4 * 0.3 + 9 * 0.1) / 1.5
    z = (n.sum() - 12 * mean) / np.sqrt(12 * var)
    assert abs(z) < 4, z


def test_paces_per_link_and_stop_fraction(walkers):
    model, w = walkers
    first = np.unique(w.group, return_index=True)[1]
    for link in range(3):
        mu = model.link_speed_means_mps[link]
        a, b = (0.5 - mu) / 0.4, (2.5 - mu) / 0.4
        dist = stats.truncnorm(a, b, loc=mu, scale=0.4)
        v = w.speed_mps[first][w.link[first] == link]
        assert abs(v.mean() - dist.mean()) < 4 * dist.std() / np.sqrt(len(v))
    stops = (w.stop_s[first] > 0)
    lo, hi = stats.binom.ppf([0.0005, 0.9995], len(stops), 0.3) / len(stops)
    assert lo <= stops.mean() <= hi
    assert w.stop_s[first][stops].min() >= 10 and w.stop_s[first][stops].max() <= 60


def test_a_stopped_walker_stands_still_in_the_tracks():
    lg = synthetic_logs(np.random.default_rng(2), n_paths=2, duration_s=600.0, parked=True,
                        stop_prob=1.0, stop_duration_s=(20.0, 20.0), rate_per_s=0.02)
    tr = lg.tracks
    still = tr.loc[tr["vx_mps"] == 0]
    assert len(still) > 0
    per = still.groupby("track_id")
    # each stopped track keeps its position while its velocity is 0, for at most 20 s
    assert (per["x_m"].nunique() == 1).all()
    span = per["time_s"].max() - per["time_s"].min()
    assert span.max() <= 20.0 + 1e-9 and span.max() >= 19.0
