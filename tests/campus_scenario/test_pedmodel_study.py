"""The pedestrian-models study's paired comparison, on synthetic rows (no SUMO)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from campus_scenario.experiments import pedmodel_study as pm

LINKS = [f"{i}->{i + 1}" for i in range(30)]


def _rows(rng: np.random.Generator, seeds: int = 40, scale_ni: float = 1.0,
          travel_ni: float = 1.0) -> pd.DataFrame:
    """Moving-observer, counter and truth rows of ``seeds`` x links under both models: the
    estimates share each (seed, link)'s Poisson count (the paired design) plus a little
    model noise; non-interacting rates times ``scale_ni``, travel times times ``travel_ni``."""
    out = []
    truth = 1.62
    for seed in range(seeds):
        expo = rng.uniform(30, 300, len(LINKS))
        n = rng.poisson(truth / 60 * expo)
        tt = rng.uniform(20, 150, len(LINKS))
        for model in pm.MODELS:
            jitter = rng.poisson(0.3, len(LINKS)) - rng.poisson(0.3, len(LINKS))
            k = np.maximum(n + jitter, 0) * (scale_ni if model == "nonInteracting" else 1.0)
            rate = k / expo * 60
            half = 1.645 * np.sqrt(np.maximum(k, 1)) / expo * 60
            noise = rng.normal(1.0, 0.01, len(LINKS))
            common = {"seed": seed, "link": LINKS, "pedestrian_model": model,
                      "truth_per_min": truth, "run": f"r{seed}", "simulated_s": 3600.0,
                      "wall_s": 1.0, "sumo_step_s": 0.5, "sumo_start_s": 0.1,
                      "realised_walk_speed_mps": 1.5,
                      "travel_time_s": tt * noise * (travel_ni if model == "nonInteracting"
                                                     else 1.0),
                      "truth_rule_count": n}
            out.append(pd.DataFrame({**common, "method": "moving_observer",
                                     "speed_average": "link", "rate_per_min": rate,
                                     "lower_per_min": rate - half, "upper_per_min": rate + half,
                                     "count": k, "exposure_s": expo}))
            out.append(pd.DataFrame({**common, "method": "stationary_counter",
                                     "speed_average": "", "rate_per_min": n / 60.0,
                                     "lower_per_min": 1.0, "upper_per_min": 2.0, "count": n,
                                     "exposure_s": 3600.0}))
            out.append(pd.DataFrame({**common, "method": "ground_truth", "speed_average": "",
                                     "rate_per_min": truth, "lower_per_min": np.nan,
                                     "upper_per_min": np.nan, "count": n,
                                     "exposure_s": 3600.0}))
    return pd.concat(out, ignore_index=True)


def test_same_model_twice_is_rejected_at_the_nominal_rate():
    """With no difference between the models the 95% interval excludes 0 in about 5% of
    studies: over 40 synthetic studies, at most the 99.9% quantile of Binomial(40, 0.05)."""
    rejected = 0
    for seed in range(40):
        df = _rows(np.random.default_rng(seed), seeds=10)
        d = pd.DataFrame(pm.difference_table(pm.paired_rows(df, "moving_observer", "link"),
                                             "mo")).set_index("metric")
        rejected += not d.loc["estimate / truth", "within_mc_error"]
    assert rejected <= stats.binom.ppf(0.999, 40, 0.05)
    _, n, bound = pm.excluding_zero(pm.per_link_differences(
        pm.paired_rows(df, "moving_observer", "link")))
    assert n == len(LINKS) and bound == 4  # Binomial(30, 0.05): P(X <= 4) >= 0.95


def test_a_planted_bias_is_found():
    """Non-interacting estimates 15% high: the paired interval excludes 0 and is near +0.15."""
    df = _rows(np.random.default_rng(7), scale_ni=1.15)
    d = pd.DataFrame(pm.difference_table(pm.paired_rows(df, "moving_observer", "link"), "mo"))
    ratio = d.set_index("metric").loc["estimate / truth"]
    assert not ratio["within_mc_error"]
    assert 0.10 < ratio["difference"] < 0.20 and ratio["ci95_low"] > 0


def test_travel_time_ratio_and_a_planted_slowdown():
    same = pm.travel_time_table(_rows(np.random.default_rng(3)))[1]
    assert same["low"] <= 1.0 <= same["high"]
    slow = pm.travel_time_table(_rows(np.random.default_rng(3), travel_ni=1.05))[1]
    assert slow["low"] > 1.03 and slow["high"] < 1.07
    assert slow["links_excluding_1"] > slow["chance_bound"]


def test_counter_rule_agreement_counts_equal_link_runs():
    df = _rows(np.random.default_rng(1), seeds=3)
    a = pm.counter_rule_agreement(df).set_index("pedestrian_model")
    assert (a["share_equal"] == 1.0).all()
    c = df["method"] == "stationary_counter"
    df.loc[c & (df["pedestrian_model"] == "striping") & (df["link"] == LINKS[0]), "count"] += 1
    a = pm.counter_rule_agreement(df).set_index("pedestrian_model")
    assert a.loc["striping", "equal"] == a.loc["striping", "link_runs"] - 3


def test_report_writes_its_figure(tmp_path):
    from campus_scenario.experiments.base import base_cfg

    df = _rows(np.random.default_rng(2), seeds=4)
    tasks = pm.pedmodel_tasks(4, True, base_cfg())
    text = pm.report_pedmodels(df, tmp_path, tasks, True)
    assert (tmp_path / "pedestrian-models.png").is_file()
    assert "within_mc_error" in text and "counting rule" in text
