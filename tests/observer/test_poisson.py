import numpy as np
import pytest

from observer.poisson import poisson_rate_interval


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


def test_zero_count_and_zero_exposure_vectorised():
    r, lo, hi = poisson_rate_interval(np.array([0, 0, 3]), np.array([100.0, 0.0, 60.0]), 0.9)
    assert r[0] == 0 and lo[0] == 0
    # N = 0: upper = -ln(alpha/2) / T
    assert hi[0] == pytest.approx(-np.log(0.05) / 100.0)
    assert np.isnan(r[1]) and np.isnan(lo[1]) and np.isnan(hi[1])
    assert lo[2] < r[2] < hi[2]


def test_bad_confidence():
    with pytest.raises(ValueError):
        poisson_rate_interval(1, 1.0, 1.5)
