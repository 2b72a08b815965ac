"""Walkers who stop: not matched while standing, so they enter neither counts nor speeds,
and the estimate stays unbiased (observer.matching's derivation)."""

import pytest

from observer.config import ObserverConfig
from observer.synthetic import estimator_study


@pytest.mark.parametrize("velocities", [True, False])
def test_unbiased_when_half_the_walkers_stop(velocities):
    # 8 runs x 40 links x 15 min; every other walker stops once for 10-60 s
    res = estimator_study(seed=5, runs=8, configs={"default": ObserverConfig()},
                          n_paths=20, duration_s=900.0, stop_prob=0.5,
                          stop_duration_s=(10.0, 60.0), velocities=velocities)["default"]
    assert len(res) >= 300
    assert abs(res.bias) <= 3 * res.bias_se, (res.bias, res.bias_se)
