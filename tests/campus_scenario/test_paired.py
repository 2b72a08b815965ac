"""Paired comparison of two network studies: exact values on constructed results."""

from __future__ import annotations

import numpy as np
import pandas as pd

from campus_scenario.experiments.paired import main, paired_table


def _study(path, scale: float, seeds=(1, 2, 3)) -> None:
    rng = np.random.default_rng(4)
    rows = []
    for s in seeds:
        for link in ("a", "b"):
            rate = float(rng.uniform(0.5, 3.0))
            rows.append({"seed": s, "link": link, "method": "moving_observer",
                         "speed_average": "link", "rate_per_min": rate * scale,
                         "truth_per_min": 1.5, "exposure_s": 200.0,
                         "count": rate * 200.0 / 60.0 * scale, "observed_m": 40.0})
    path.mkdir()
    pd.DataFrame(rows).to_csv(path / "results.csv", index=False)


def test_scaled_study_reads_its_scale(tmp_path) -> None:
    _study(tmp_path / "a", 1.0)
    _study(tmp_path / "b", 0.9)
    t = paired_table(tmp_path / "a", tmp_path / "b", "link", ["link"])
    a, b = t.iloc[0], t.iloc[1]
    assert abs(b["length_ratio"] / a["length_ratio"] - 0.9) < 1e-12
    assert b["b_over_a_length"].startswith("0.900 (0.900-0.900)")
    assert abs(b["mean_ratio"] - 0.9 * a["mean_ratio"]) < 1e-12


def test_missing_study_is_exit_2(tmp_path, capsys) -> None:
    _study(tmp_path / "a", 1.0)
    assert main([str(tmp_path / "a"), str(tmp_path / "nope")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no results.csv" in err
    _study(tmp_path / "b", 1.0)
    assert main([str(tmp_path / "a"), str(tmp_path / "b"), "--rule", "lnk"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no moving_observer rows with speed_average 'lnk'" in err


def test_pooled_ratio_of_corrected_rows_sums_count_over_p() -> None:
    """Uncorrected rows: sum of counts (bit for bit); rows whose rate is count / exposure / p:
    sum of count / p."""
    from campus_scenario.experiments.base import _pooled_ratio

    g = pd.DataFrame({"count": [3.0, 5.0, 0.0], "exposure_s": [120.0, 300.0, 0.0],
                      "truth_per_min": [1.5, 1.5, 1.5]})
    g["rate_per_min"] = np.where(g["exposure_s"] > 0, g["count"] / g["exposure_s"] * 60.0,
                                 np.nan)
    expected = 1.5 * 420.0 / 60.0
    assert _pooled_ratio(g) == 8.0 / expected
    g["rate_per_min"] = g["rate_per_min"] / np.array([0.8, 0.5, 1.0])
    assert abs(_pooled_ratio(g) - (3.0 / 0.8 + 5.0 / 0.5) / expected) < 1e-12
