"""The time profile: binned by projected arrival time, with the estimate's interval."""

import numpy as np
import pandas as pd

from observer.config import ObserverConfig
from observer.estimate import estimate_from_logs
from observer.synthetic import synthetic_logs


def test_a_window_over_the_whole_log_gives_the_estimate():
    logs = synthetic_logs(np.random.default_rng(3), n_paths=3, duration_s=900.0,
                          group_size_probs=[0.5, 0.3, 0.2], parked=True)
    cfg = ObserverConfig(profile_window_s=1e6, profile_step_s=60.0)
    res = estimate_from_logs(logs.network, logs.tracks, logs.poses, cfg)
    assert (res.dispersion > 1.2).all()  # groups and a parked shuttle: phi matters here
    cols = ["rate_per_min", "lower_per_min", "upper_per_min", "count", "exposure_s",
            "observations"]
    est = res.estimates.set_index("link")[cols]
    for _, p in res.profile.groupby("time_s"):
        pd.testing.assert_frame_equal(p.set_index("link")[cols], est, check_dtype=False,
                                      check_names=False)


def _step_logs(seed, t0_s=600.0):
    """Walkers only from t0_s on: the true profile is a step at t0_s."""
    lg = synthetic_logs(np.random.default_rng(seed), n_paths=20, duration_s=1200.0,
                        rate_per_s=0.1)
    late = np.flatnonzero(lg.arrivals["t_enter_s"].to_numpy() >= t0_s)
    return lg, lg.tracks.loc[lg.tracks["track_id"].isin(late)]


def test_arrival_binning_removes_the_profile_lag():
    # mean profile over 40 links; where it reaches half its final level, against t0 = 600 s
    lg, tracks = _step_logs(1)
    t_half = {}
    for when in ("arrival", "observation"):
        cfg = ObserverConfig(profile_window_s=60.0, profile_step_s=5.0, profile_time=when,
                             speed_average="pooled")
        res = estimate_from_logs(lg.network, tracks, lg.poses, cfg)
        p = res.profile.groupby("time_s")[["count", "exposure_s"]].sum()
        rate = p["count"] / p["exposure_s"]
        level = rate[(rate.index > 800) & (rate.index < 1100)].mean()
        t_half[when] = float(rate.index[np.argmax((rate > level / 2).to_numpy())])
    obs = res.observations
    lag = float((obs["t_s"] - (obs["t1_s"] + obs["t2_s"]) / 2).mean())
    assert lag > 10.0  # a moving shuttle sees stretches ~20 m into a link on average
    assert abs(t_half["arrival"] - 600.0) <= 5.0, t_half
    assert abs(t_half["observation"] - 600.0 - lag) <= 10.0, (t_half, lag)
