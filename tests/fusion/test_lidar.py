"""LIDAR emulation: exact noise-free scans, occlusion, and the static-map filter."""

import numpy as np
import pytest
from shapely.geometry import box

from fusion.config import LidarConfig, StaticMapConfig
from fusion.lidar import LABEL_BUILDING, LABEL_CLUTTER, Lidar, scan_points
from fusion.static_map import rasterize
from fusion.world import Clutter, StaticWorld


def _scan(world, persons_xy, pose=(0.0, 0.0, 0.0), cfg=None, noise=False, rng=None):
    lid = Lidar(cfg or LidarConfig())
    p = np.asarray(persons_xy, float).reshape(-1, 2)
    return lid.measure(np.array([pose[:2]]), np.array([pose[2]]), world,
                       np.zeros(len(p), int), p, np.zeros_like(p), np.zeros(1), rng, noise)


def test_noise_free_range_to_person_is_exact():
    world = StaticWorld.build([])
    r, lab = _scan(world, [[10.0, 0.0]])
    mid = LidarConfig().n_beams // 2  # beam straight ahead
    assert r[0, mid] == pytest.approx(10.0 - LidarConfig().body_radius_m)
    assert lab[0, mid] == 0
    hit = np.isfinite(r[0])
    # Beams within the circle's half-angle hit it, no others.
    half = np.degrees(np.arcsin(LidarConfig().body_radius_m / 10.0))
    ang = np.degrees(Lidar(LidarConfig()).beam_angles_rad)
    np.testing.assert_array_equal(hit, np.abs(ang) < half)


def test_occlusion_behind_building():
    world = StaticWorld.build([box(4, -2, 6, 2)])
    r, lab = _scan(world, [[10.0, 0.0], [10.0, 8.0]])
    assert not (lab == 0).any()  # hidden behind the building
    assert (lab == 1).sum() > 0  # the other one is in the open
    mid = LidarConfig().n_beams // 2
    assert r[0, mid] == pytest.approx(4.0) and lab[0, mid] == LABEL_BUILDING


def test_occlusion_behind_another_pedestrian():
    world = StaticWorld.build([])
    _, lab = _scan(world, [[5.0, 0.0], [9.0, 0.0]])
    # The far person subtends less than the near one: every beam on it hits the near one.
    assert not (lab == 1).any()
    _, lab = _scan(world, [[5.0, 0.0], [9.0, 0.3]])
    assert (lab == 1).any() and (lab == 0).any()  # partly visible


def test_clutter_label_and_noise_reproducible():
    clutter = Clutter(circles=np.array([[0.0, 6.0, 0.3]]), circle_kind=np.array(["tree"]),
                      lookalike=np.array([True]))
    world = StaticWorld.build([], clutter)
    _, lab = _scan(world, [])
    assert (lab == LABEL_CLUTTER).sum() > 0
    a = _scan(world, [[5, 0]], noise=True, rng=np.random.default_rng(3))[0]
    b = _scan(world, [[5, 0]], noise=True, rng=np.random.default_rng(3))[0]
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("range_sigma", [0.0, 0.02])
def test_static_filter_removes_every_building_return(range_sigma):
    rng = np.random.default_rng(0)
    blds = [box(x, y, x + w, y + h) for x, y, w, h in
            zip(rng.uniform(-40, 30, 15), rng.uniform(-40, 30, 15), rng.uniform(3, 12, 15),
                rng.uniform(3, 12, 15), strict=True)]
    blds = [b for b in blds if not b.buffer(1.0).contains(box(-0.1, -0.1, 0.1, 0.1))]
    world = StaticWorld.build(blds)
    cfg = LidarConfig(range_sigma_m=range_sigma, dropout_prob=0.0)
    lid = Lidar(cfg)
    nf = 20
    sxy = rng.uniform(-1, 1, (nf, 2))
    yaw = rng.uniform(-np.pi, np.pi, nf)
    persons = rng.uniform(-20, 20, (40, 2))
    pf = np.repeat(np.arange(nf), 2)
    r, lab = lid.measure(sxy, yaw, world, pf, persons, np.zeros_like(persons), np.zeros(nf),
                         rng, noise=range_sigma > 0)
    grid = rasterize(blds, StaticMapConfig(resolution_m=0.2, dilation_m=0.3))
    r_b = np.where(lab == LABEL_BUILDING, r, np.inf)
    pts, _, _ = scan_points(r_b, lid.beam_angles_rad, sxy, yaw)
    assert len(pts) > 1000
    assert grid.is_occupied(pts).all()
    # Person returns away from buildings survive.
    r_p = np.where(lab >= 0, r, np.inf)
    pp, _, _ = scan_points(r_p, lid.beam_angles_rad, sxy, yaw)
    far = np.array([min(b.distance(__import__("shapely").Point(p)) for b in blds) > 0.8
                    for p in pp])
    assert not grid.is_occupied(pp[far]).any()
