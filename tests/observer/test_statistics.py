"""Statistical checks of the moving observer on synthetic logs with a known rate (no SUMO)."""

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from observer.synthetic import estimator_study, synthetic_logs


@pytest.fixture(scope="module")
def study():
    # 10 runs x 20 paths x 2 directions = 400 link-runs, 15 min each, moving shuttle
    return estimator_study(seed=2024, runs=10, configs={"default": ObserverConfig()})["default"]


def test_coverage_inside_binomial_band(study):
    n = len(study.covered)
    assert n >= 400
    lo, hi = stats.binom.ppf([0.005, 0.995], n, 0.9) / n
    assert lo <= study.coverage <= hi, (study.coverage, lo, hi)


def test_default_is_unbiased(study):
    assert abs(study.bias) <= 3 * study.bias_se, (study.bias, study.bias_se)


def _stationary_rate(arrivals, link, x_m, t0, t1, length):
    """A counter at arclength x_m of the link counting walkers passing it in [t0, t1]."""
    a = arrivals.loc[arrivals["link"] == link]
    t_pass = a["t_enter_s"] + x_m / a["speed_mps"]
    return int(((t_pass >= t0) & (t_pass < t1)).sum()) / (t1 - t0)


def test_parked_shuttle_is_a_stationary_counter():
    # all walkers at 1.5 m/s: the accepted windows tile the arrival times, so the count is
    # exactly the arrivals inside them and the rate is the counter's up to the tiling gaps
    logs = synthetic_logs(np.random.default_rng(7), n_paths=10, duration_s=3600.0,
                          parked=True, speed_sd_mps=1e-6, rate_per_s=0.05)
    cfg = ObserverConfig(prior_speed_mps=1.5)
    res = estimate_from_logs(logs.network, logs.tracks, logs.poses, cfg)
    obs = res.observations
    for lk in ("a0->b0", "a3->b3"):
        o = obs.loc[obs["link"] == lk]
        a = logs.arrivals.loc[logs.arrivals["link"] == lk, "t_enter_s"].to_numpy()
        inside = ((a[:, None] >= o["t1_s"].to_numpy()) & (a[:, None] < o["t2_s"].to_numpy()))
        row = res.estimates.set_index("link").loc[lk]
        assert row["count"] == int(inside.any(axis=1).sum())
        assert row["exposure_s"] == pytest.approx(3600.0, rel=0.03)
    e = res.estimates
    fwd = e["link"].str.startswith("a")
    mo = e.loc[fwd, "count"].sum() / e.loc[fwd, "exposure_s"].sum()
    x = 50.0 + 20.0  # far end of the parked stretch
    sc = np.mean([_stationary_rate(logs.arrivals, lk, x, 30.0, 3600.0, 100.0)
                  for lk in e.loc[fwd, "link"]])
    assert mo == pytest.approx(sc, rel=0.03)


def _disjoint(obs):
    for _lk, o in obs.groupby("link"):
        o = o.sort_values("t1_s")
        if np.any(o["t1_s"].to_numpy()[1:] < o["t2_s"].to_numpy()[:-1] - 1e-9):
            return False
    return True


def test_fleet_never_counts_a_window_twice():
    logs = synthetic_logs(np.random.default_rng(11), n_paths=4, duration_s=900.0)
    single = estimate_from_logs(logs.network, logs.tracks, logs.poses)
    # a second shuttle exactly on the first one's poses adds nothing
    twin = logs.poses.assign(vehicle_id=logs.poses["vehicle_id"] + "b")
    both = estimate_from_logs(logs.network, logs.tracks, pd.concat([logs.poses, twin]))
    for col in ("count", "observations"):
        np.testing.assert_array_equal(both.estimates[col], single.estimates[col])
    # only the pooled speed moves (the twin's snapshots weigh the prior pseudo-sample less)
    np.testing.assert_allclose(both.estimates["exposure_s"], single.estimates["exposure_s"],
                               rtol=1e-4)
    assert set(both.observations["vehicle_id"]) == set(logs.poses["vehicle_id"])
    # two shuttles sharing the run (one before 450 s, one after) = the single full run
    first = logs.poses.loc[logs.poses["time_s"] < 450.0]
    second = logs.poses.loc[logs.poses["time_s"] >= 450.0]
    second = second.assign(vehicle_id=second["vehicle_id"] + "c")
    fleet = estimate_from_logs(logs.network, logs.tracks, pd.concat([first, second]))
    half = estimate_from_logs(logs.network, logs.tracks, first)
    assert _disjoint(fleet.observations) and _disjoint(single.observations)
    np.testing.assert_allclose(fleet.estimates["exposure_s"], single.estimates["exposure_s"],
                               rtol=0.03)
    assert (fleet.estimates["exposure_s"] > 1.6 * half.estimates["exposure_s"]).all()
    # a second shuttle 20 s behind the first: the arrival-time axis is already covered, so
    # the disjoint windows cannot add exposure beyond it
    lagged = logs.poses.assign(time_s=logs.poses["time_s"] + 20.0,
                               vehicle_id=logs.poses["vehicle_id"] + "d")
    both = estimate_from_logs(logs.network, logs.tracks, pd.concat([logs.poses, lagged]))
    assert _disjoint(both.observations)
    assert (both.estimates["exposure_s"] <= 920.0 + 100.0 / 1.2).all()


@pytest.mark.parametrize("when", ["arrival", "observation"])
def test_time_profile_sums_windows(when):
    logs = synthetic_logs(np.random.default_rng(5), n_paths=2, duration_s=1200.0)
    cfg = ObserverConfig(profile_window_s=600.0, profile_step_s=60.0, profile_time=when)
    res = estimate_from_logs(logs.network, logs.tracks, logs.poses, cfg)
    prof, obs = res.profile, res.observations
    assert set(prof["link"]) == set(logs.network.link_ids)
    row = prof.loc[(prof["link"] == "a0->b0") & (prof["time_s"] == 600.0)].iloc[0]
    t = (obs["t1_s"] + obs["t2_s"]) / 2 if when == "arrival" else obs["t_s"]
    o = obs.loc[(obs["link"] == "a0->b0") & (t >= 300.0) & (t < 900.0)]
    assert row["count"] == o["n"].sum() and row["observations"] == len(o)
    assert row["exposure_s"] == pytest.approx(o["tau_s"].sum())
