"""Ray casting against analytic answers, and the culled batch caster against the broadcast."""

import numpy as np
import pytest
from shapely.geometry import box

from fusion.raycast import NO_HIT, cast_rays, cast_scans
from fusion.world import building_segments


def _dirs(angles):
    a = np.asarray(angles, float)
    return np.c_[np.cos(a), np.sin(a)]


def test_segment_and_circle_analytic():
    seg = np.array([[5.0, -1.0, 5.0, 1.0]])
    cir = np.array([[0.0, 10.0, 1.0]])
    o = np.zeros((3, 2))
    r, lab = cast_rays(o, _dirs([0.0, np.pi / 2, np.pi]), seg, cir)
    assert r[0] == pytest.approx(5.0)
    assert lab[0] == 0
    assert r[1] == pytest.approx(9.0)
    assert lab[1] == 1
    assert np.isinf(r[2]) and lab[2] == NO_HIT


def test_oblique_segment_and_tangent_circle():
    # 45 deg ray to the wall x = 3: t = 3 sqrt(2).
    r, _ = cast_rays(np.zeros((1, 2)), _dirs([np.pi / 4]), np.array([[3.0, -10, 3.0, 10]]),
                     np.zeros((0, 3)))
    assert r[0] == pytest.approx(3 * np.sqrt(2))
    # Ray at distance b from a circle centre: t = sqrt(d^2 - b^2) - sqrt(r^2 - b^2).
    d, rad, b = 10.0, 1.0, 0.6
    o = np.array([[0.0, b]])
    r, _ = cast_rays(o, _dirs([0.0]), np.zeros((0, 4)), np.array([[d, 0.0, rad]]))
    assert r[0] == pytest.approx(d - np.sqrt(rad**2 - b**2))


def test_inside_circle_and_max_range():
    r, _ = cast_rays(np.zeros((1, 2)), _dirs([0.3]), np.zeros((0, 4)), np.array([[0, 0, 2.0]]))
    assert r[0] == pytest.approx(2.0)
    r, lab = cast_rays(np.zeros((1, 2)), _dirs([0.0]), np.array([[60.0, -1, 60, 1]]),
                       np.zeros((0, 3)), max_range_m=50.0)
    assert np.isinf(r[0]) and lab[0] == NO_HIT


def test_nearest_primitive_wins():
    seg = np.array([[8.0, -1, 8, 1], [4.0, -1, 4, 1]])
    cir = np.array([[6.0, 0.0, 0.5]])
    r, lab = cast_rays(np.zeros((1, 2)), _dirs([0.0]), seg, cir)
    assert r[0] == pytest.approx(4.0) and lab[0] == 1


@pytest.mark.parametrize("seed", range(5))
def test_cast_scans_equals_broadcast(seed):
    rng = np.random.default_rng(seed)
    seg = np.r_[rng.uniform(-30, 30, (40, 4)), building_segments([box(3, 3, 9, 7),
                                                                  box(-12, -5, -6, 2)])]
    one_sided = np.r_[np.zeros(40, bool), np.ones(len(seg) - 40, bool)]
    cir = np.c_[rng.uniform(-30, 30, (30, 2)), rng.uniform(0.05, 1.0, 30)]
    nf = 6
    sxy = rng.uniform(-2, 2, (nf, 2))
    yaw = np.r_[np.pi - 1e-3, -np.pi + 1e-3, rng.uniform(-np.pi, np.pi, nf - 2)]
    nb, start, step = 541, -np.radians(135), np.radians(0.5)
    cf = rng.integers(-1, nf, len(cir))
    r, lab = cast_scans(sxy, yaw, start, step, nb, 25.0, seg, cir, cf, one_sided)
    for f in range(nf):
        a = yaw[f] + start + step * np.arange(nb)
        use = (cf < 0) | (cf == f)
        cir_f = np.where(use[:, None], cir, np.array([1e6, 1e6, 0.1]))
        r2, l2 = cast_rays(np.repeat(sxy[f:f + 1], nb, 0), _dirs(a), seg, cir_f, 25.0)
        np.testing.assert_allclose(r[f], r2, rtol=0, atol=1e-9)
        np.testing.assert_array_equal(lab[f], l2)
