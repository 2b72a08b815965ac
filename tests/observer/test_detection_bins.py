"""Detection binned by stretch length: the per-link mixture, its Beta, tables, coverage."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy import stats

from observer.config import ObserverConfig
from observer.detected_interval import detected_mean_interval, detected_rate_interval
from observer.detection import LENGTH_EDGES_M, Detection, RowDetection, merge_bins
from observer.errors import ObserverInputError


def test_one_bin_is_the_pooled_calibration() -> None:
    d = Detection.by_length([0.0], [214], [237])
    assert d == Detection(214, 237, (0.0,), (214,), (237,))
    assert not d.binned and d.p == 214 / 237
    r = d.link_posterior(np.array([[100.0], [0.0]]))
    a, b = Detection(214, 237).posterior
    assert np.array_equal(r.a, [a, a]) and np.array_equal(r.b, [b, b])


def test_a_link_in_one_bin_gets_that_bins_posterior() -> None:
    d = Detection.by_length([0.0, 5.0], [3, 400], [10, 420])
    r = d.link_posterior(np.array([[50.0, 0.0], [0.0, 70.0]]))
    assert r.p[0] == 3 / 10 and r.p[1] == 400 / 420
    np.testing.assert_allclose(r.a, [3.5, 400.5], rtol=1e-12)
    np.testing.assert_allclose(r.b, [7.5, 20.5], rtol=1e-12)


def test_the_matched_beta_has_the_mixtures_mean_and_variance() -> None:
    """Exact moments: E[sum w_b p_b] = sum w_b E[p_b], Var = sum w_b^2 Var[p_b] (independent
    bins), and the rate's divisor is the exposure-weighted MLE sum w_b h_b / n_b."""
    h, n = [3, 10, 400], [15, 18, 420]
    d = Detection.by_length([0.0, 2.5, 10.0], h, n)
    eb = np.array([[30.0, 10.0, 160.0], [1.0, 1.0, 1.0]])
    r = d.link_posterior(eb)
    post = [stats.beta(hb + 0.5, nb - hb + 0.5) for hb, nb in zip(h, n, strict=True)]
    for row in range(2):
        w = eb[row] / eb[row].sum()
        mean = sum(wb * pb.mean() for wb, pb in zip(w, post, strict=True))
        var = sum(wb ** 2 * pb.var() for wb, pb in zip(w, post, strict=True))
        matched = stats.beta(r.a[row], r.b[row])
        assert matched.mean() == pytest.approx(mean, rel=1e-12)
        assert matched.var() == pytest.approx(var, rel=1e-10)
        assert r.p[row] == pytest.approx(float(w @ (np.array(h) / np.array(n))), rel=1e-14)


def test_merge_bins() -> None:
    assert merge_bins([0, 2.5, 5, 7.5, 10], [0, 3, 0, 4, 0], [2, 5, 1, 6, 3]) == \
        ([0, 5], [3, 4], [7, 10])
    assert merge_bins([0, 2.5, 5], [1, 2, 3], [1, 2, 3]) == ([0, 2.5, 5], [1, 2, 3], [1, 2, 3])
    assert merge_bins([0, 2.5], [0, 0], [2, 5]) == ([0], [0], [7])
    d = Detection.by_length(LENGTH_EDGES_M, [0, 1, 0, 0, 50], [3, 4, 0, 2, 60])
    assert d.edges_m == (0.0, 5.0) and d.bin_hits == (1, 50) and d.bin_total == (7, 62)


def test_table_round_trip(tmp_path) -> None:
    d = Detection.by_length([0.0, 2.5, 10.0], [3, 10, 400], [15, 18, 420])
    f = tmp_path / "detection.csv"
    f.write_text(d.table_text())
    assert Detection.parse(str(f)) == d
    table = {"min_length_m": [0.0, 2.5, 10.0], "hits": [3, 10, 400], "total": [15, 18, 420]}
    assert Detection.parse(table) == d
    with pytest.raises(ObserverInputError, match=r"^perception\.detection: expected HITS/TOTAL"):
        Detection.parse(str(f), "perception.detection", files=False)


@pytest.mark.parametrize("text,expected", [
    ("min_length_m,hits\n0,3\n", "expected the header min_length_m,hits,total"),
    ("min_length_m,hits,total\n0,3,x\n", "line 2: expected min_length_m (m), hits and total"),
    ("min_length_m,hits,total\n0,5,3\n", "expected hits <= total"),
    ("min_length_m,hits,total\n2,5,6\n", "expected min_length_m from 0 m, increasing"),
    ("min_length_m,hits,total\n", "expected at least one bin"),
    ("min_length_m,hits,total\n0,0,3\n", "expected HITS/TOTAL with 1 <= HITS <= TOTAL"),
])
def test_bad_table_is_one_line_naming_the_file(tmp_path, text: str, expected: str) -> None:
    f = tmp_path / "detection.csv"
    f.write_text(text)
    with pytest.raises(ObserverInputError) as err:
        Detection.parse(str(f), "--detection")
    msg = str(err.value)
    assert msg.startswith(f"{f}: ") and expected in msg and "\n" not in msg


def test_missing_table_file(tmp_path) -> None:
    with pytest.raises(ObserverInputError, match="no such file"):
        Detection.parse(str(tmp_path / "nope.csv"), "--detection")


# Coverage of the binned correction: windows of two kinds, short ones (p = 0.4) and long ones
# (p = 0.95), links with different shares of short-window exposure. Per draw: a link count
# N ~ Poisson(lambda (T_s p_s + T_l p_l)) and a calibration h_b ~ Binomial(n_b, p_b) per bin.
P_BINS = (0.4, 0.95)
N_CAL = (40, 800)
SHARES = (0.0, 0.3, 0.8)
REPS = 3000


def _draws(share: float, seed: int) -> tuple[np.ndarray, np.ndarray, float]:
    rng = np.random.default_rng(seed)
    x_true = 60.0  # lambda T, walkers the link would have shown a perfect perception
    mean = x_true * (share * P_BINS[0] + (1.0 - share) * P_BINS[1])
    counts = rng.poisson(mean, REPS).astype(float)
    hits = np.stack([np.clip(rng.binomial(n, p, REPS), 1, None)
                     for n, p in zip(N_CAL, P_BINS, strict=True)], axis=1)
    return counts, hits, x_true


def _binned_interval(counts, hits, share):
    eb = np.array([[share, 1.0 - share]])
    rows = [Detection.by_length([0.0, 5.0], list(h), list(N_CAL)).link_posterior(eb)
            for h in hits]
    det = RowDetection(*(np.concatenate([getattr(r, f) for r in rows]) for f in "pab"))
    return detected_rate_interval(counts, 1.0, 0.9, "jeffreys", det)


@pytest.mark.parametrize("share", SHARES)
def test_binned_correction_is_unbiased_and_covers(share: float) -> None:
    """The estimate's mean is within 4 of its standard errors of the truth and the 90 %
    interval covers in 0.87-0.93 (3000 draws: binomial sd of the coverage 0.0055), for every
    share of short windows."""
    counts, hits, x_true = _draws(share, 31 + int(share * 10))
    rate, lo, hi = _binned_interval(counts, hits, share)
    se = rate.std(ddof=1) / np.sqrt(REPS)
    assert abs(rate.mean() - x_true) < 4 * se, (rate.mean(), se)
    cover = float(np.mean((lo <= x_true) & (x_true <= hi)))
    assert 0.87 <= cover <= 0.93, cover


def test_a_pooled_calibration_is_biased_where_short_windows_dominate() -> None:
    """The binned test can fail: one pooled p (the calibration's walkers are mostly in long
    windows) on a link with 80 % short-window exposure reads low and covers far less."""
    counts, hits, x_true = _draws(0.8, 39)
    h, n = hits.sum(axis=1), sum(N_CAL)
    a, b = h + 0.5, n - h + 0.5
    lo, hi = detected_mean_interval(counts, 0.1, "jeffreys", a, b)
    rate = counts / (h / n)
    assert rate.mean() < 0.7 * x_true
    assert float(np.mean((lo <= x_true) & (x_true <= hi))) < 0.5


def test_row_detection_in_the_estimator(mini_net) -> None:
    """A binned calibration through the estimator: each link's rate is its uncorrected rate
    over the exposure-weighted p of its accepted windows' bins (recomputed here from
    observations.csv), and a one-bin table is the pooled calibration exactly."""
    from observer.estimate import MovingObserver
    from observer.synthetic import network_logs

    logs = network_logs(np.random.default_rng(3), mini_net, duration_s=900.0,
                        rate_per_s=4.0 / 60.0)
    table = Detection.by_length([0.0, 5.0], [5, 180], [20, 200])
    cfg = replace(ObserverConfig(), detection=table)
    obs = MovingObserver(mini_net, cfg)
    obs.update(logs.tracks, logs.poses)
    est = obs.estimate_table()
    ob = obs.observations()
    ob["short"] = (ob["x1_m"] - ob["x2_m"]) < 5.0
    seen = est[est["exposure_s"] > 0]
    assert len(seen) >= 3
    for _, row in seen.iterrows():
        o = ob[ob["link"] == row["link"]]
        ts = o.loc[o["short"], "tau_s"].sum()
        tl = o.loc[~o["short"], "tau_s"].sum()
        p = (ts * 5 / 20 + tl * 180 / 200) / (ts + tl)
        assert row["rate_per_min"] == pytest.approx(row["uncorrected_rate_per_min"] / p,
                                                    rel=1e-9)
    one = MovingObserver(mini_net, replace(cfg, detection=Detection.by_length([0.0], [185],
                                                                              [220])))
    one.update(logs.tracks, logs.poses)
    pooled = MovingObserver(mini_net, replace(cfg, detection=Detection(185, 220)))
    pooled.update(logs.tracks, logs.poses)
    assert one.estimate_table().equals(pooled.estimate_table())
    assert one.profile().equals(pooled.profile())
    assert isinstance(obs.solution().detection, RowDetection)
