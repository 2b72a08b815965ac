import numpy as np
import pytest
from scipy import stats

from observer.poisson import poisson_rate_interval

#: the built-in interval rules
METHODS = ("garwood", "jeffreys", "midp", "score")


@pytest.mark.parametrize(
    ("conf", "lo", "hi"),
    # Garwood's exact limits for N = 5: 90% [1.970, 10.513], 95% [1.623, 11.668]
    [(0.90, 0.197, 1.051), (0.95, 0.162, 1.167)],
)
def test_tabulated_n5_t10min(conf, lo, hi):
    r, a, b = poisson_rate_interval(5, 600.0, conf)
    assert r * 60 == pytest.approx(0.5)
    assert a * 60 == pytest.approx(lo, abs=5e-4)
    assert b * 60 == pytest.approx(hi, abs=5e-4)


def test_jeffreys_is_the_chi2_posterior_interval():
    # Jeffreys prior mu^-1/2: posterior Gamma(N + 1/2), i.e. chi2 with 2N + 1 dof over 2
    n = np.array([1, 5, 17, 60])
    _, lo, hi = poisson_rate_interval(n, np.ones(4), 0.9, "jeffreys")
    np.testing.assert_allclose(lo, stats.chi2.ppf(0.05, 2 * n + 1) / 2, rtol=1e-10)
    np.testing.assert_allclose(hi, stats.chi2.ppf(0.95, 2 * n + 1) / 2, rtol=1e-10)
    _, lo0, _ = poisson_rate_interval(0, 1.0, 0.9, "jeffreys")
    assert lo0 == 0


def test_midp_bounds_solve_the_mid_p_equations():
    # P(X > N) + P(X = N)/2 = alpha/2 at the lower bound, P(X < N) + P(X = N)/2 at the upper
    n = np.array([1, 2, 5, 12, 40])
    _, lo, hi = poisson_rate_interval(n, np.ones(5), 0.9, "midp")
    pois = stats.poisson
    np.testing.assert_allclose(pois.sf(n, lo) + pois.pmf(n, lo) / 2, 0.05, atol=1e-12)
    np.testing.assert_allclose(pois.cdf(n - 1, hi) + pois.pmf(n, hi) / 2, 0.05, atol=1e-12)
    _, lo0, hi0 = poisson_rate_interval(0, 1.0, 0.9, "midp")
    assert lo0 == 0 and hi0 == pytest.approx(-np.log(0.1))  # P(X = 0)/2 = alpha/2


def test_score_bounds_solve_the_score_equation():
    n = np.array([0, 3, 20])
    _, lo, hi = poisson_rate_interval(n, np.ones(3), 0.9, "score")
    z2 = stats.norm.ppf(0.95) ** 2
    np.testing.assert_allclose((n - hi) ** 2 / hi, z2, rtol=1e-10)
    np.testing.assert_allclose((n[1:] - lo[1:]) ** 2 / lo[1:], z2, rtol=1e-10)
    assert lo[0] == 0


def _exact_coverage(method, mu):
    """Coverage at Poisson mean mu, summed over the pmf (no simulation)."""
    n = np.arange(int(mu + 12 * np.sqrt(mu) + 30))
    _, lo, hi = poisson_rate_interval(n, np.ones(len(n)), 0.9, method)
    return float(stats.poisson.pmf(n, mu) @ ((lo <= mu) & (mu <= hi)))


def test_coverage_garwood_never_below_nominal_and_others_near_it_on_average():
    mus = np.linspace(2.0, 40.0, 77)
    cov = {m: np.array([_exact_coverage(m, mu) for mu in mus]) for m in METHODS}
    assert cov["garwood"].min() >= 0.9 - 1e-12  # exact: guaranteed for every mu
    assert cov["garwood"].mean() > 0.92  # and so conservative on average
    for m in ("jeffreys", "midp", "score"):
        assert abs(cov[m].mean() - 0.9) < 0.01, (m, cov[m].mean())


def test_width_order_at_n5():
    # the example of the notes: N = 5 in 10 min; Garwood is the widest
    width = {m: np.subtract(*poisson_rate_interval(5, 600.0, 0.9, m)[2:0:-1]) for m in METHODS}
    assert max(width, key=width.get) == "garwood"
    assert width["jeffreys"] < width["garwood"] * 0.9


def test_zero_count_and_zero_exposure_vectorised():
    r, lo, hi = poisson_rate_interval(np.array([0, 0, 3]), np.array([100.0, 0.0, 60.0]), 0.9)
    assert r[0] == 0 and lo[0] == 0
    # N = 0: upper = -ln(alpha/2) / T
    assert hi[0] == pytest.approx(-np.log(0.05) / 100.0)
    assert np.isnan(r[1]) and np.isnan(lo[1]) and np.isnan(hi[1])
    assert lo[2] < r[2] < hi[2]


@pytest.mark.parametrize("method", METHODS)
def test_quasi_poisson_counts_need_not_be_integers(method):
    _, lo, hi = poisson_rate_interval(np.array([2.5, 3.0, 3.5]), np.ones(3), 0.9, method)
    assert np.all(np.diff(lo) > 0) and np.all(np.diff(hi) > 0)


def test_bad_confidence_and_method():
    with pytest.raises(ValueError):
        poisson_rate_interval(1, 1.0, 1.5)
    with pytest.raises(ValueError, match="method"):
        poisson_rate_interval(1, 1.0, 0.9, "wald")


def test_speed_variance_widens_on_the_log_scale_and_zero_changes_nothing():
    from observer.rows import widen_log

    r = np.array([2.0, 2.0, 0.0, 3.0])
    lo = np.array([1.0, 1.0, 0.0, 1.5])
    hi = np.array([4.0, 4.0, 1.5, 6.0])
    v = np.array([0.0, 0.04, 0.04, 0.01])
    new_lo, new_hi = widen_log(r, lo, hi, v, 0.9)
    z = stats.norm.ppf(0.95)
    # log(r/lo) = log 2 on the second row: widened to sqrt(log(2)^2 + z^2 * 0.04)
    half = np.sqrt(np.log(2.0) ** 2 + z * z * 0.04)
    assert new_lo[0] == lo[0] and new_hi[0] == hi[0]          # bit for bit unchanged
    assert new_lo[1] == pytest.approx(2.0 * np.exp(-half))
    assert new_hi[1] == pytest.approx(2.0 * np.exp(half))
    assert new_lo[2] == 0.0 and new_hi[2] == pytest.approx(1.5 * np.exp(z * 0.2))
    assert new_lo[3] < lo[3] and new_hi[3] > hi[3]
