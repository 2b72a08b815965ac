"""The DF-vs-MLF comparison: tuning on training seeds, held-out intervals, grid edges."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from fusion.comparison import (
    DECAY_S,
    DF_SIGMAS_RAD2,
    MLF_GATES_RAD,
    READINGS,
    Grid,
    GridEdgeError,
    Reading,
    candidates,
    compare,
    tune,
)

SIGMA = Grid("sigma", (0.001, 0.002, 0.004, 0.008, 0.016), "rad^2")
DF = Reading("df", "DF", (SIGMA,))
PAPER = Reading("mlf_paper", "MLF", ())
TUNED = Reading("mlf_tuned", "MLF", (Grid("gate", (0.03, 0.06, 0.12, np.inf), "rad",
                                          closed_hi=True),))


def _rows(seeds, reading, score, grid=None):
    """One row per (seed, parameter value) of ``reading`` with hit rate ``score(seed, v)``."""
    out = []
    values = (grid or (reading.grids[0] if reading.grids else None))
    for s in seeds:
        for v in (values.values if values else [np.nan]):
            row = {"seed": s, "condition": "yaw 2 deg", "reading": reading.name,
                   "sigma": np.nan, "gate": np.inf if reading.family == "MLF" else np.nan,
                   "tau": np.nan, "hit_rate": score(s, v), "false_tracks": 3,
                   "duration_min": 10.0, "threshold": 20.0}
            if values:
                row[values.name] = v
            out.append(row)
    return pd.DataFrame(out)


def _peak(at):
    return lambda s, v: 0.9 - abs(np.log2(v / at)) * 0.05


def test_tunes_on_training_seeds_and_scores_held_out_seeds_with_paired_intervals():
    train = pd.concat([_rows([0, 1], DF, _peak(0.004)), _rows([0, 1], PAPER, lambda s, v: 0.5),
                       _rows([0, 1], TUNED, lambda s, v: 0.8 if v == 0.06 else 0.6)])
    # Held out: the tuned DF scores seed / 10, the paper's MLF seed / 20, the tuned MLF 0.1.
    test = pd.concat([
        _rows([1, 2, 3], DF, lambda s, v: s / 10 if v == 0.004 else 0.99),
        _rows([1, 2, 3], PAPER, lambda s, v: s / 20),
        _rows([1, 2, 3], TUNED, lambda s, v: 0.1 if v == 0.06 else 0.99)])
    t = compare(train, test, [PAPER, TUNED, DF]).set_index("reading")
    assert t.loc["df", "sigma"] == 0.004 and t.loc["mlf_tuned", "gate"] == 0.06
    assert t.loc["df", "hit_rate"] == pytest.approx(0.2)
    assert t.loc["mlf_paper", "hit_rate"] == pytest.approx(0.1)
    # Paired DF - paper's MLF: seed / 20 over seeds 1-3, mean 0.1, sd 0.05, t(2) interval.
    h = stats.t.ppf(0.975, 2) * 0.05 / np.sqrt(3)
    assert t.loc["df", "minus_paper"] == pytest.approx(0.1)
    assert t.loc["df", "minus_paper_lo"] == pytest.approx(0.1 - h)
    assert t.loc["df", "minus_paper_hi"] == pytest.approx(0.1 + h)
    assert t.loc["df", "minus_tuned"] == pytest.approx(0.1)
    assert t.loc["mlf_paper", "minus_paper"] == pytest.approx(0.0)
    assert t.loc["df", "false_per_min"] == pytest.approx(0.3)


def test_a_tuned_value_at_the_edge_of_a_grid_cut_short_fails_loudly():
    train = _rows([0, 1, 2], DF, _peak(0.008))
    assert tune(train, DF, "yaw 2 deg") == {"sigma": 0.008}
    # Planted: the same scores on a grid that stops at the best value.
    short = replace(DF, grids=(Grid("sigma", SIGMA.values[:4], "rad^2"),))
    with pytest.raises(GridEdgeError, match=r"yaw 2 deg: df's tuned sigma = 0.008 rad\^2 is "
                                            r"the largest value of its grid"):
        tune(train[train["sigma"] <= 0.008], short, "yaw 2 deg")
    # ... and at the other end.
    low = replace(DF, grids=(Grid("sigma", (*SIGMA.values[3:], 0.032), "rad^2"),))
    rows = _rows([0, 1, 2], low, _peak(0.008))
    with pytest.raises(GridEdgeError, match="smallest value"):
        tune(rows, low)
    # The whole study refuses such a table too.
    with pytest.raises(GridEdgeError):
        compare(train[train["sigma"] <= 0.008], train[train["sigma"] <= 0.008], [short])


def test_an_end_that_is_the_parameter_s_own_limit_may_be_chosen():
    # No gate is best: a finding (the paper's MLF), not a grid stopped short.
    train = _rows([0, 1], TUNED, lambda s, v: 0.9 if np.isinf(v) else 0.5)
    assert tune(train, TUNED) == {"gate": np.inf}
    train = _rows([0, 1], TUNED, lambda s, v: 0.9 if v == 0.03 else 0.5)
    with pytest.raises(GridEdgeError, match="smallest"):
        tune(train, TUNED)


def test_ties_go_to_the_middle_of_the_grid():
    train = _rows([0, 1], DF, lambda s, v: 0.7)
    assert tune(train, DF) == {"sigma": 0.004}


def test_study_grids_extend_beyond_the_defaults_and_readings_are_all_there():
    assert DF_SIGMAS_RAD2.values[0] < 0.01 < DF_SIGMAS_RAD2.values[-1]
    assert MLF_GATES_RAD.values[0] < 0.06 < MLF_GATES_RAD.values[-2]
    assert np.isinf(MLF_GATES_RAD.values[-1]) and np.isinf(DECAY_S.values[-1])
    names = [r.name for r in READINGS]
    assert names[:2] == ["mlf_paper", "mlf_tuned"]
    assert {"df", "df_shared", "df_centre", "df_centre_shared", "df+decay",
            "df_shared+decay", "df_centre+decay", "df_centre_shared+decay"} <= set(names)
    assoc, table = candidates()
    # Each candidate accumulates an associator of its own reading.
    for _, r in table.iterrows():
        a = assoc[r["source"]]
        if r["reading"].startswith("df"):
            assert a.sigma_rad2 == r["sigma"] and a.share == ("shared" in r["reading"])
            assert a.distance == ("centre" if "centre" in r["reading"] else "width")
        else:
            assert a.gate_rad == r["gate"]
    assert (table.groupby("reading").size()["df+decay"]
            == len(DF_SIGMAS_RAD2.values) * len(DECAY_S.values))


def test_pooled_tuning_takes_one_setting_for_all_conditions_and_pairs_by_seed():
    from fusion.comparison import compare_pooled

    def two(rows_fn):
        a = rows_fn()
        b = rows_fn().assign(condition="yaw 4 deg")
        return a, b

    # Condition 1 prefers sigma 0.004, condition 2 sigma 0.008 (more strongly): pooled 0.008.
    tr1, tr2 = two(lambda: _rows([0, 1], DF, _peak(0.004)))
    tr2 = _rows([0, 1], DF, lambda s, v: 0.9 - abs(np.log2(v / 0.008)) * 0.2).assign(
        condition="yaw 4 deg")
    ref = [_rows([0, 1], TUNED, lambda s, v: 0.5),
           _rows([0, 1], TUNED, lambda s, v: 0.5).assign(condition="yaw 4 deg")]
    train = pd.concat([tr1, tr2, *ref])
    test = pd.concat([
        _rows([5, 6, 7], DF, lambda s, v: s / 10),
        _rows([5, 6, 7], DF, lambda s, v: s / 10 + 0.1).assign(condition="yaw 4 deg"),
        _rows([5, 6, 7], TUNED, lambda s, v: 0.2),
        _rows([5, 6, 7], TUNED, lambda s, v: 0.2).assign(condition="yaw 4 deg")])
    t = compare_pooled(train, test, [TUNED, DF]).set_index("reading")
    assert t.loc["df", "sigma"] == 0.008
    # Per seed: mean of s/10 and s/10 + 0.1 -> 0.55, 0.65, 0.75.
    assert t.loc["df", "hit_rate"] == pytest.approx(0.65)
    assert t.loc["df", "minus_ref"] == pytest.approx(0.45)
    h = stats.t.ppf(0.975, 2) * 0.1 / np.sqrt(3)
    assert t.loc["df", "minus_ref_hi"] == pytest.approx(0.45 + h)
