"""Rates corrected for detection: exact limits, the Jeffreys posterior, coverage by simulation."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import integrate, optimize, special, stats

from observer.detected_interval import detected_mean_interval, detected_rate_interval
from observer.detection import Detection
from observer.errors import ObserverInputError
from observer.poisson import poisson_rate_interval

#: the built-in interval rules
METHODS = ("garwood", "jeffreys", "midp", "score")

COUNTS = np.array([0.0, 1.0, 3.0, 7.5, 50.0, 400.0])
EXPO = np.array([600.0, 120.0, 0.0, 900.0, 3600.0, 7200.0])


@pytest.mark.parametrize("method", METHODS)
def test_known_p_of_one_is_the_uncorrected_interval_bit_for_bit(method: str) -> None:
    ref = poisson_rate_interval(COUNTS, EXPO, 0.9, method)
    for none_or_one in (None, 1.0):
        got = detected_rate_interval(COUNTS, EXPO, 0.9, method, none_or_one)
        for a, b in zip(got, ref, strict=True):
            assert np.array_equal(a, b, equal_nan=True)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("p0", [1.0, 0.8])
def test_large_calibration_tends_to_the_known_p_interval(method: str, p0: float) -> None:
    """n -> inf with h / n = p0: the posterior of p concentrates (sd ~ 4e-7 here), and the
    bounds converge to the known-p ones, uncorrected / p0."""
    n = 10**12
    det = Detection(round(p0 * n), n)
    r, lo, hi = detected_rate_interval(COUNTS, EXPO, 0.9, method, det)
    r0, lo0, hi0 = poisson_rate_interval(COUNTS, EXPO, 0.9, method)
    np.testing.assert_allclose(r, r0 / p0, rtol=1e-15)
    np.testing.assert_allclose(lo, lo0 / p0, rtol=1e-5)
    np.testing.assert_allclose(hi, hi0 / p0, rtol=1e-5)
    assert np.array_equal(np.isnan(lo), EXPO == 0)


def _posterior_quantile(n: float, h: int, total: int, q: float) -> float:
    """Quantile of lambda T = mu / p, mu ~ Gamma(n + 1/2), p ~ Beta(h + 1/2, total - h + 1/2),
    by adaptive quadrature of P(mu <= x p) over p (independent of the module's rule)."""
    a, b = h + 0.5, total - h + 0.5

    def cdf(x: float) -> float:
        return integrate.quad(lambda p: special.gammainc(n + 0.5, x * p)
                              * stats.beta.pdf(p, a, b), 0.0, 1.0, epsabs=1e-13,
                              epsrel=1e-12, limit=400, points=[a / (a + b)])[0]

    return optimize.brentq(lambda x: cdf(x) - q, 1e-3, 1e4, xtol=1e-12, rtol=1e-13)


@pytest.mark.parametrize("n,h,total", [(50.0, 214, 237), (7.0, 9, 10), (400.0, 900, 1000)])
def test_jeffreys_is_the_equal_tailed_posterior_of_the_rate(n: float, h: int, total: int
                                                             ) -> None:
    lo, hi = detected_mean_interval(np.array([n]), 0.1, "jeffreys", h + 0.5, total - h + 0.5)
    assert lo[0] == pytest.approx(_posterior_quantile(n, h, total, 0.05), rel=1e-9)
    assert hi[0] == pytest.approx(_posterior_quantile(n, h, total, 0.95), rel=1e-9)


@pytest.mark.parametrize("method", METHODS)
def test_calibration_widens_and_never_lowers_the_bounds(method: str) -> None:
    det = Detection(214, 237)
    r, lo, hi = detected_rate_interval(COUNTS, EXPO, 0.9, method, det)
    _, lo0, hi0 = poisson_rate_interval(COUNTS, EXPO, 0.9, method)
    _, lo_k, hi_k = detected_rate_interval(COUNTS, EXPO, 0.9, method, det.p)
    ok = EXPO > 0
    assert np.all(lo[ok] >= lo0[ok]) and np.all(hi[ok] >= hi0[ok])
    assert np.all((hi - lo)[ok] > (hi_k - lo_k)[ok])  # wider than with p known
    assert np.all(lo[ok] <= r[ok]) and np.all(r[ok] <= hi[ok])
    assert lo[0] == 0.0  # no count: lower bound 0


# Scenarios of the coverage test: (expected true walkers lambda T, p, calibration size n).
# Typical counts of a link in an hour (tens to a few hundred) and calibrations of 50 to 1000.
COVERAGE = [(30.0, 0.9, 237), (120.0, 0.7, 50), (300.0, 0.9, 1000), (60.0, 0.5, 100)]
REPS = 3000


@pytest.mark.parametrize("x_true,p,n_cal", COVERAGE)
def test_coverage_of_thinned_counts_with_a_binomial_calibration(x_true: float, p: float,
                                                                n_cal: int) -> None:
    """Simulate N ~ Poisson(x p) and h ~ Binomial(n, p); the 90 % interval of x must cover the
    true x in 0.87-0.93 of the draws. With 3000 draws the binomial sd of the coverage at 0.90
    is 0.0055, so the band is +-5.5 sd: a correct interval fails it with probability < 1e-7,
    while dropping the calibration's uncertainty (p treated as known, = h / n) covers 0.81
    at (120, 0.7, 50) and fails."""
    rng = np.random.default_rng(20260 + int(x_true))
    counts = rng.poisson(x_true * p, REPS).astype(float)
    hits = rng.binomial(n_cal, p, REPS)
    hits = np.clip(hits, 1, None)  # a calibration with no hit is refused; P(h=0) < 1e-15
    lo, hi = detected_mean_interval(counts, 0.1, "jeffreys", hits + 0.5, n_cal - hits + 0.5)
    cover = float(np.mean((lo <= x_true) & (x_true <= hi)))
    assert 0.87 <= cover <= 0.93, cover


def test_ignoring_the_calibration_uncertainty_undercovers() -> None:
    """The check above can fail: the known-p interval at p = h / n (no widening) covers far
    less than 0.87 where the calibration is small."""
    rng = np.random.default_rng(7)
    x_true, p, n_cal = 120.0, 0.7, 50
    counts = rng.poisson(x_true * p, REPS).astype(float)
    hits = rng.binomial(n_cal, p, REPS)
    _, lo, hi = poisson_rate_interval(counts, 1.0, 0.9, "jeffreys")
    lo, hi = lo / (hits / n_cal), hi / (hits / n_cal)
    cover = float(np.mean((lo <= x_true) & (x_true <= hi)))
    assert cover < 0.85, cover


@pytest.mark.parametrize("text,hits,total", [("214/237", 214, 237), (" 5 / 5 ", 5, 5),
                                             ([3, 4], 3, 4), ({"hits": 1, "total": 9}, 1, 9)])
def test_parse(text, hits: int, total: int) -> None:
    d = Detection.parse(text)
    assert (d.hits, d.total) == (hits, total)
    assert d.p == hits / total and d.text == f"{hits}/{total}"


@pytest.mark.parametrize("text", ["0/0", "5/3", "-1/4", "abc", "3/", "0/5", "2.5/4", "",
                                  [1, 2, 3], [True, 2], "1/2/3"])
def test_parse_refuses(text) -> None:
    with pytest.raises(ObserverInputError, match=r"^--detection: expected HITS/TOTAL"):
        Detection.parse(text, "--detection")


@pytest.fixture(scope="module")
def logs(mini_net):
    from observer.synthetic import network_logs

    return network_logs(np.random.default_rng(11), mini_net, duration_s=1200.0,
                        rate_per_s=4.0 / 60.0)


def test_calibration_of_perfect_tracks_is_all_hits(mini_net, logs) -> None:
    from observer.detection_calibration import calibrate_detection
    from observer.estimate import estimate_from_logs

    c = calibrate_detection(mini_net, logs.tracks, logs.tracks, logs.poses)
    est = estimate_from_logs(mini_net, logs.tracks, logs.poses).estimates
    assert c.total == int(est["count"].sum()) > 50
    assert (c.hits, c.surplus) == (c.total, 0)
    assert c.windows == int(est["observations"].sum())


def test_calibration_finds_the_thinning(mini_net, logs) -> None:
    """Tracks of a random 70 % of the walkers: HITS/TOTAL is the kept share of the counted
    walkers, within 5 binomial sd (a walker is in one accepted window of a link, mostly).
    Dropping the truth side instead (calibrating truth against itself) would give 1."""
    from observer.detection_calibration import calibrate_detection

    ids = np.unique(logs.tracks["track_id"].to_numpy())
    keep = np.random.default_rng(5).random(len(ids)) < 0.7
    kept = logs.tracks[logs.tracks["track_id"].isin(ids[keep])].reset_index(drop=True)
    c = calibrate_detection(mini_net, kept, logs.tracks, logs.poses)
    assert c.surplus == 0 and 0 < c.hits < c.total
    sd = np.sqrt(0.7 * 0.3 / c.total)
    assert abs(c.hits / c.total - 0.7) < 5 * sd, (c.hits, c.total)
    assert c.detection.text == f"{c.hits}/{c.total}"
