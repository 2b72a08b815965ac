"""The whole pipeline: determinism, step == process, noise-free exactness, DF vs MLF."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from shapely.geometry import box

from fusion.association import DistributedFusion, MaximumLikelihoodFusion
from fusion.camera import Calibration, CameraRig, CameraSensor
from fusion.config import (
    AssociationConfig,
    CameraConfig,
    FusionPerceptionConfig,
    LidarConfig,
    LocalizationConfig,
)
from fusion.dynamic_means import DynamicMeans
from fusion.errors import FusionConfigError
from fusion.evaluation import ground_truth_set, match_tracks
from fusion.lidar import Lidar, LidarSensor
from fusion.localization import LocalizationError
from fusion.perception import FusionPerception, default_associators
from fusion.static_map import rasterize
from fusion.tracker import HitTracker
from fusion.world import Clutter, StaticWorld


def straight_scene(duration_s=20.0, step_s=0.1):
    """Shuttle along +x at 3.5 m/s; walkers on sidewalks at y = +-4 both ways; a building."""
    times = np.arange(int(duration_s / step_s) + 1) * step_s
    poses = np.c_[3.5 * times, np.zeros_like(times), np.zeros_like(times)]
    starts = [(10, 4.0, 1.3), (30, -4.0, -1.5), (45, 4.2, -1.2), (40, -4.0, 1.6)]
    ids, xy, vxy = [], [], []
    for t in times:
        p = np.array([[x0 + v * t, y] for x0, y, v in starts])
        ids.append(np.array([f"p{i}" for i in range(len(starts))]))
        xy.append(p)
        vxy.append(np.array([[v, 0.0] for _, _, v in starts]))
    buildings = [box(0, 9, 30, 20), box(40, -22, 70, -9)]
    clutter = Clutter(circles=np.array([[20.0, 6.0, 0.2], [50.0, -6.5, 0.25]]),
                      circle_kind=np.array(["tree", "tree"]), lookalike=np.array([True, True]))
    return times, poses, ids, xy, vxy, buildings, clutter


def exact_config(**camera):
    """Every error off except what the caller sets on the camera."""
    cam = replace(CameraConfig(), pixel_sigma_px=0.0, false_boxes_per_frame=0.0,
                  lookalike_prob=0.0, detect_prob_near=1.0, detect_range50_m=1e3,
                  calib_yaw_sigma_deg=0.0, calib_xy_sigma_m=0.0, calib_focal_rel_sigma=0.0,
                  **camera)
    return FusionPerceptionConfig(
        lidar=replace(LidarConfig(), range_sigma_m=0.0, dropout_prob=0.0),
        camera=cam,
        localization=LocalizationConfig(sigma_xy_m=0.0, sigma_yaw_deg=0.0),
    )


def run(cfg, seed=0, batched=True):
    times, poses, ids, xy, vxy, bld, clu = straight_scene()
    p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(seed))
    if batched:
        p.process(times, poses, ids, xy, vxy)
    else:
        for i in range(len(times)):
            p.step(times[i], poses[i], ids[i], xy[i], vxy[i])
    return p


def test_same_seed_same_output_and_step_equals_process_without_noise():
    cfg = FusionPerceptionConfig()
    a = run(cfg, 5).history()
    pd.testing.assert_frame_equal(a, run(cfg, 5).history())
    pd.testing.assert_frame_equal(run(cfg, 5, batched=False).history(),
                                  run(cfg, 5, batched=False).history())
    assert not a.equals(run(cfg, 6).history())
    # Random streams are consumed per batch, so step() and process() draw differently with
    # noise; without noise they are the same computation.
    exact = FusionPerceptionConfig(noise=False)
    pd.testing.assert_frame_equal(run(exact, batched=True).history(),
                                  run(exact, batched=False).history())


def test_noise_free_tracks_follow_pedestrians_exactly():
    p = run(FusionPerceptionConfig(noise=False))
    hist, truth = p.history(), p.truth_table()
    gt = ground_truth_set(truth)
    m = match_tracks(hist, truth)
    assert set(gt) == {"p0", "p1", "p2", "p3"}
    assert set(m.dropna()) == set(gt)
    # Positions: the centroid of the visible arc (inside the body radius) plus the lag of the
    # Dynamic Means prior and the alpha-beta filter at walking speed.
    merged = hist.merge(truth, on="time_s")
    d = np.hypot(merged.x_m_x - merged.x_m_y, merged.y_m_x - merged.y_m_y).to_numpy()
    d = d[d < 1.0]
    assert d.max() <= 0.4 and np.median(d) <= LidarConfig().body_radius_m
    # Noise-free perception is deterministic regardless of the seed.
    pd.testing.assert_frame_equal(hist, run(FusionPerceptionConfig(noise=False), seed=9).history())


def _separation(p, method):
    """Smallest total hits of a walker's best track, largest of a track that follows no one."""
    hist, truth = p.history(), p.truth_table()
    m = match_tracks(hist, truth)
    fh = p.final_hits(method)
    walkers = {}
    for tid, pid in m.dropna().items():
        walkers[pid] = max(walkers.get(pid, 0.0), fh[tid])
    others = [fh[t] for t, pid in m.items() if pid is None]
    return min(walkers.values()), max(others, default=0.0), len(walkers)


def test_df_and_mlf_each_separate_walkers_from_clutter_under_calibration_error():
    # Every camera's yaw 2.5 deg off (0.13 rad summed over the three edges), nothing else
    # random. Each method, with a parameter that admits the error, must give every walker's
    # track more hits than any track that follows nobody (trees, wall residue), by a margin:
    # hit-count confirmation then has a threshold with hit rate 1 and no false track.
    assoc = {"df": DistributedFusion(0.01, 0.5), "mlf": MaximumLikelihoodFusion(0.3),
             "mlf_tight": MaximumLikelihoodFusion(0.06)}
    times, poses, ids, xy, vxy, bld, clu = straight_scene()
    cfg = exact_config(calib_yaw_offset_deg=(2.5, -2.5, 2.5))
    # Raw hit sums, confirmed by DF (the readings this test is about).
    cfg = replace(cfg, association=replace(cfg.association, method="df",
                                           hit_decay_s=float("inf")))
    p = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(0), associators=assoc)
    p.process(times, poses, ids, xy, vxy)
    for method in ("df", "mlf"):
        lo_walker, hi_other, n = _separation(p, method)
        assert n == 4, method
        assert lo_walker > 2 * hi_other + 10, (method, lo_walker, hi_other)
    # MLF gives whole hits, at most one per box.
    h = p.final_hits("mlf")
    np.testing.assert_array_equal(h, np.round(h))
    assert h.sum() <= p.n_camera_frames * len(cfg.camera.yaws_deg) * 4
    # A gate narrower than the error starves MLF (what made the old comparison one-sided).
    assert p.final_hits("mlf_tight").sum() < 0.5 * h.sum()


def test_config_errors_are_one_line_and_name_the_field():
    # values a section checks itself (its own error type, naming the field)
    with pytest.raises(FusionConfigError) as exc:
        LidarConfig(rate_hz=-1)
    assert str(exc.value) == "lidar.rate_hz: expected a number > 0 (Hz), got -1"
    assert exc.value.field == "lidar.rate_hz" and "\n" not in str(exc.value)
    with pytest.raises(FusionConfigError) as exc:
        AssociationConfig(method="best")
    assert exc.value.field.endswith("method")
    assert issubclass(FusionConfigError, ValueError)
    with pytest.raises(ValueError, match="rng"):
        FusionPerception.from_config(FusionPerceptionConfig(), [], None, None)


class _EveryPairHits:
    """A stub associator: every (box, cluster) pair in range gets one hit."""

    name = "all"

    def hits(self, d_rad, box, n_boxes):
        return np.ones(len(d_rad))


def test_pipeline_is_composed_of_the_parts_it_is_given():
    times, poses, ids, xy, vxy, bld, clu = straight_scene(duration_s=5.0)
    cfg = FusionPerceptionConfig(noise=False)
    built = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(0))
    # The same parts assembled by hand give the same output.
    by_hand = FusionPerception(
        [LidarSensor(Lidar(cfg.lidar), cfg.dynamic_means.max_range_m),
         CameraSensor(CameraRig(cfg.camera, Calibration.exact(3)))],
        rasterize(bld, cfg.static_map), DynamicMeans(cfg.dynamic_means),
        default_associators(cfg),
        HitTracker(list(default_associators(cfg)), cfg.association.method,
                   cfg.association.hit_threshold, decay_s=cfg.association.hit_decay_s),
        LocalizationError(cfg.localization, np.random.default_rng(1), noise=False),
        StaticWorld.build(bld, clu), noise=False, batch_s=cfg.batch_s)
    for p in (built, by_hand):
        p.process(times, poses, ids, xy, vxy)
    pd.testing.assert_frame_equal(built.history(), by_hand.history())
    # A different associator and tracker plug in: the stub's hits count boxes per cluster.
    stub = FusionPerception.from_config(cfg, bld, clu, np.random.default_rng(0),
                                        associators={"all": _EveryPairHits(), **
                                                     default_associators(cfg)})
    stub.process(times, poses, ids, xy, vxy)
    h = stub.history()
    assert list(h.columns)[-4:] == ["hits_all", "hits_df", "hits_mlf",
                                    f"hits_{cfg.association.method}"]
    assert (h.hits_all >= h.hits_mlf).all() and h.hits_all.max() > h.hits_mlf.max()
    pd.testing.assert_frame_equal(h.drop(columns="hits_all"), built.history())
